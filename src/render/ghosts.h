// Ghosting (paper §3.4, Fig. 3; docs/rendering-model.md "Ghosts"): per frame, the deformed
// geometry of each ghost's objects as it is at frame + offset, gathered into the GhostSet the
// renderer composites with the frame's own geometry.
#pragma once

#include <ryan/camera.h>
#include <ryan/render.h>
#include <ryan/shot.h>

#include "render/projection_setup.h"

#include <functional>

namespace ryan {

struct GhostInputs {
  const Shot* shot = nullptr;  // evaluated at `frame`: its ghosts are drawn
  // The shot as loaded, which Shot::ghostAt evaluates at each ghost's frame; nullptr: `shot`.
  const Shot* source = nullptr;
  int frame = 0;
  const Scene* scene = nullptr;  // posed at `frame`; by poseAt at each ghost's time, then back
  // Poses `scene` at a time in seconds; empty for a static scene (nothing to pose).
  std::function<void(double)> poseAt;
  double frameTime = 0.0;                         // the time `scene` is posed at
  const Deformation* frameDeformation = nullptr;  // this frame's; nullptr: undeformed
  // The boss camera of a ghost's shot in the scene as posed for it.
  std::function<Camera(const Shot&)> boss;
};

// Fills `out` with one copy per (ghost, mesh its `objects` match; empty: every mesh with
// triangles), in ghost order then mesh order, so the list (and the BVH over it) is the same
// every frame. A copy whose deformed positions equal this frame's is hidden (opacity 0):
// static geometry never doubles up. Returns the seconds spent. Throws InputError at a ghost's
// `objects` for a pattern that matches no mesh, and whatever the ghost's projection throws.
double buildGhosts(const GhostInputs& in, GhostSet& out);

// The projection of `ghost`'s shot `gshot` at `frame`, resolved against `scene` with `boss`
// (what buildGhosts deforms the copies with). An InputError from it (a name a parameter ghost
// set that matches nothing, a degenerate lackey) says which ghost caused it.
ProjectionSetup ghostProjection(const GhostSpec& ghost, const Shot& gshot, const Scene& scene,
                                int frame, const Camera& boss);

}  // namespace ryan
