// Ghost copies (paper §3.4, Fig. 3): "duplicating the deformed geometry as non-linear
// projection parameters are varied and then rendering the multiple instances of geometry in
// the scene with varying opacity". Here a ghost is the scene posed and projected at another
// frame; the renderer traces the copies with camera rays only (render.h GhostSet).
#include "render/ghosts.h"

#include "render/mesh_patterns.h"
#include "render/projection_setup.h"

#include <ryan/error.h>
#include <ryan/projection.h>
#include <ryan/weights.h>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <chrono>

namespace ryan {

namespace {

// The meshes a ghost copies: its `objects` matched against node names, else every mesh.
std::vector<unsigned> ghostMeshes(const GhostSpec& ghost, const Scene& scene) {
  std::vector<unsigned> out;
  for (std::size_t g = 0; g < scene.meshes.size(); ++g) {
    const Mesh& m = scene.meshes[g];
    if (m.triangles.empty() || m.positions.empty()) continue;
    bool match = ghost.objects.empty();
    for (const std::string& p : ghost.objects) match = match || globMatch(p, m.name);
    if (match) out.push_back(unsigned(g));
  }
  requireMeshMatches(ghost.objects, scene, ghost.objectsWhere,
                     fmt::format("ghost '{}' objects", ghost.name));
  return out;
}

}  // namespace

ProjectionSetup ghostProjection(const GhostSpec& ghost, const Shot& gshot, const Scene& scene,
                                int frame, const Camera& boss) {
  try {
    ProjectionSetup setup = resolveProjection(gshot, scene, boss);
    (void)FrameProjection::build(setup, frame, false);
    return setup;
  } catch (const InputError& e) {
    // A parameter ghost's own values come from no line of the file: name the ghost's.
    std::string what = fmt::format("ghost '{}' ({})", ghost.name, ghost.where.str());
    if (!ghost.parameter.empty())
      what += fmt::format(", setting '{}' of lackey '{}' to [{}]", ghost.parameter, ghost.lackey,
                          fmt::join(ghost.value, ", "));
    throw InputError(fmt::format("{} (for {}, at frame {})", e.what(), what, frame));
  }
}

double buildGhosts(const GhostInputs& in, GhostSet& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const Shot& shot = *in.shot;
  const Scene& scene = *in.scene;
  out = GhostSet{};
  out.scene.source = scene.source;

  // What the frame's own camera rays see, per mesh: ghosts equal to it are hidden.
  auto frameSeen = [&](unsigned g) -> const std::vector<glm::vec3>& {
    const Deformation* d = in.frameDeformation;
    if (d && g < d->positions.size() && !d->positions[g].empty()) return d->positions[g];
    return scene.meshes[g].positions;
  };
  std::vector<std::vector<unsigned>> meshes;
  std::vector<std::vector<glm::vec3>> seen(scene.meshes.size());
  for (const GhostSpec& ghost : shot.ghosts) {
    meshes.push_back(ghostMeshes(ghost, scene));
    for (unsigned g : meshes.back())
      if (seen[g].empty()) seen[g] = frameSeen(g);
  }

  bool posed = false;
  for (std::size_t i = 0; i < shot.ghosts.size(); ++i) {
    const GhostSpec& ghost = shot.ghosts[i];
    const double frame = double(in.frame) + ghost.offset;
    // Keyed values at frame + offset, or the ghost's lackey parameter set (shot.h).
    const Shot gshot = (in.source ? *in.source : shot).ghostAt(ghost, in.frame);
    if (in.poseAt) {
      in.poseAt(frameTime(shot, frame));
      posed = true;
    }
    Deformation d;
    if (!gshot.lackeys.empty()) {
      const ProjectionSetup setup = ghostProjection(ghost, gshot, scene, in.frame, in.boss(gshot));
      d = deformScene(FrameProjection::build(setup, in.frame, false), scene);
    }
    Deformation view;
    view.lackeys = d.lackeys;
    view.bossEye = d.bossEye;
    view.terms = d.terms;
    out.views.push_back(std::move(view));
    for (unsigned g : meshes[i]) {
      const Mesh& m = scene.meshes[g];
      const bool deformed = g < d.positions.size() && !d.positions[g].empty();
      const std::vector<glm::vec3>& q = deformed ? d.positions[g] : m.positions;
      GhostCopy c;
      c.source = g;
      c.ghost = int(i);
      c.opacity = q == seen[g] ? 0.0f : ghost.opacity;
      if (g < d.weights.size()) c.weights = d.weights[g];
      if (g < d.virtualEyes.size()) c.virtualEyes = d.virtualEyes[g];
      out.scene.meshes.push_back(m);
      out.deformed.push_back(deformed ? d.positions[g] : std::vector<glm::vec3>{});
      out.copies.push_back(std::move(c));
    }
  }
  if (posed) in.poseAt(in.frameTime);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace ryan
