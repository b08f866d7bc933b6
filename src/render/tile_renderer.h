// The tiles of one render (pbrt's ImageTileIntegrator::Render; docs/rendering.md "Tiles and
// threads"): OpenMP tiles, coherent packets of 8 camera rays (4x2 pixels, one sample),
// front-to-back compositing through BLEND surfaces and ghost copies. A hit becomes a
// shade::ShadePoint here (the undeformed surface, the deformed point, the views of its
// illumination mode); the integrator lights it.
#pragma once

#include "render/camera_rays.h"
#include "render/film.h"
#include "shade/integrator.h"
#include "trace/scene_accels.h"
#include "trace/trace.h"

#include <ryan/render.h>

#include <span>
#include <vector>

namespace ryan::render {

class TileRenderer {
 public:
  // What every tile of one render reads.
  struct Inputs {
    const Scene* scene = nullptr;
    std::span<const Material* const> materials;  // per Scene mesh
    const Camera* camera = nullptr;              // the view rendered
    const RenderSettings* settings = nullptr;
    const trace::SceneAccels* accels = nullptr;
    const shade::Integrator* integrator = nullptr;
    const Deformation* deformation = nullptr;         // nullptr: the linear view
    const GhostSet* ghosts = nullptr;                 // nullptr: none visible
    Illumination illumination = Illumination::Blend;  // for meshes meshIllumination leaves
    std::span<const Illumination> meshIllumination;   // per Scene mesh, or empty
    bool deformedShadows = false;  // ShadowSource::Deformed with a moved deformation
    AovSet aovs;
    const io::TextureLookup* textures = nullptr;  // over scene->images
  };

  TileRenderer(const Inputs& inputs, Film& film);

  // Renders every tile into the film on `threads` threads (OpenMP, dynamic schedule),
  // calling `progress` (serialised) after each. Returns the rays traced.
  // `cancelled`, when set and true, skips the tiles not yet started.
  shade::RayCounts renderTiles(int threads, const ProgressFn& progress,
                               const std::function<bool()>& cancelled = {}) const;

 private:
  void renderTile(int x0, int y0, int x1, int y1, shade::RayCounts& c) const;
  // A packet's lanes: their interpolated surfaces, then their shading points.
  struct Scratch {
    shade::SurfaceInputs inputs[8];
    shade::ShadePoint points[8];
  };

  void tracePacket(const int px[8], const int py[8], int sample, const trace::Valid8& valid,
                   PixelAccum acc[8], Scratch& scratch, shade::RayCounts& c) const;
  void cameraRays(const int px[8], const int py[8], int sample, const trace::Valid8& valid,
                  trace::Ray8& rays, float x[8], float y[8]) const;
  void ghostHits(const trace::Valid8& active, trace::RayHit8& rh, bool ghost[8],
                 shade::RayCounts& c) const;
  const Mesh& hitMesh(unsigned g, bool ghost) const;
  const Material& surfaceAt(const trace::RayHit8& rh, int k, bool ghost, const glm::vec2& screen,
                            shade::ShadePoint& l, shade::SurfaceInputs& in) const;
  void materialsAt(const trace::Valid8& hits, const Material* const mat[8],
                   const shade::SurfaceInputs in[8], shade::ShadePoint st[8]) const;
  void uvFootprint(const std::vector<glm::vec3>& seen, const Mesh& mesh, unsigned prim, float u,
                   float v, const glm::vec2& screen, shade::SurfaceInputs& in) const;
  void ghostSurface(const GhostCopy& copy, unsigned g, const glm::uvec3& tri,
                    shade::ShadePoint& l) const;
  void deformedSurface(unsigned g, const glm::uvec3& tri, shade::ShadePoint& l) const;
  void firstHitAovs(const shade::ShadePoint& l, int sample, std::size_t pixel, PixelAccum& a) const;
  void writeWeights(const shade::ShadePoint& l, std::size_t pixel) const;
  Illumination modeOf(unsigned mesh) const;

  Inputs in_;
  Film& film_;
  int strata_ = 1;
  CameraRays cameraRays_;  // the packets' camera rays
  Bounds bounds_;          // of the undeformed scene (shadow-ray offsets)
  Bounds cameraBounds_;    // of the scene camera rays trace, and of the ghosts
};

}  // namespace ryan::render
