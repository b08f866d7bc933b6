// Tiles, packets and layers of camera rays. With a Deformation (paper §3.2) camera rays trace
// the deformed scene and a hit is shaded at the same triangle and barycentrics of the
// undeformed one (docs/rendering.md "The deformed scene").
#include "render/tile_renderer.h"

#include "projection/views.h"
#include "render/sampling.h"
#include "shade/surface.h"
#include "shade/surface_lanes.h"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace ryan::render {

namespace {

constexpr int kMaxLayers = 16;           // BLEND layers a camera ray passes through
constexpr float kOpaque = 0.999f;        // accumulated alpha at which a ray stops
constexpr int kBlockW = 4, kBlockH = 2;  // a packet: 4x2 pixels

}  // namespace

// The per-ray helpers of tracePacket below are defined `inline`: GCC then inlines them into
// it, as when they were one function (without, the render ran 3 % more instructions on the
// bench scene, measured with callgrind).

TileRenderer::TileRenderer(const Inputs& inputs, Film& film)
    : in_(inputs),
      film_(film),
      strata_(strataPerSide(inputs.settings->samples)),
      cameraRays_(*inputs.camera, film.width, film.height, strata_),
      bounds_(inputs.accels->undeformed().bounds()),
      cameraBounds_(inputs.accels->camera().bounds()) {
  if (in_.ghosts) cameraBounds_.extend(in_.accels->ghosts()->bounds());
}

shade::RayCounts TileRenderer::renderTiles(int threads, const ProgressFn& progress,
                                           const std::function<bool()>& cancelled) const {
  const RenderSettings& rs = *in_.settings;
  const int ts = rs.tileSize;
  const int tilesX = (rs.width + ts - 1) / ts, tilesY = (rs.height + ts - 1) / ts;
  const int tiles = tilesX * tilesY;
  int done = 0;
  std::uint64_t primary = 0, shadow = 0, reflection = 0;
#pragma omp parallel num_threads(threads) reduction(+ : primary, shadow, reflection)
  {
    trace::setFlushToZero();
    shade::RayCounts c;
#pragma omp for schedule(dynamic, 1)
    for (int tile = 0; tile < tiles; ++tile) {
      if (cancelled && cancelled()) continue;
      const int x0 = (tile % tilesX) * ts, y0 = (tile / tilesX) * ts;
      renderTile(x0, y0, std::min(x0 + ts, rs.width), std::min(y0 + ts, rs.height), c);
      if (progress) {
#pragma omp critical(ryan_render_progress)
        progress(++done, tiles);
      }
    }
    primary += c.primary;
    shadow += c.shadow;
    reflection += c.reflection;
  }
  shade::RayCounts total;
  total.primary = primary;
  total.shadow = shadow;
  total.reflection = reflection;
  return total;
}

void TileRenderer::renderTile(int x0, int y0, int x1, int y1, shade::RayCounts& c) const {
  const int spp = in_.settings->samples;
  const float inv = 1.0f / float(spp);
  Scratch st;  // reused by every packet of the tile
  for (int by = y0; by < y1; by += kBlockH) {
    for (int bx = x0; bx < x1; bx += kBlockW) {
      int px[8], py[8];
      trace::Valid8 valid;
      for (int k = 0; k < 8; ++k) {
        px[k] = bx + k % kBlockW;
        py[k] = by + k / kBlockW;
        valid.lane[k] = px[k] < x1 && py[k] < y1 ? -1 : 0;
      }
      PixelAccum acc[8];
      for (int s = 0; s < spp; ++s) tracePacket(px, py, s, valid, acc, st, c);
      for (int k = 0; k < 8; ++k)
        if (valid.lane[k]) storePixel(film_, film_.index(px[k], py[k]), acc[k], inv, in_.aovs);
    }
  }
}

inline void TileRenderer::cameraRays(const int px[8], const int py[8], int sample,
                                     const trace::Valid8& valid, trace::Ray8& rays, float x[8],
                                     float y[8]) const {
  cameraRays_.generate(px, py, sample, valid, rays, x, y);
}

// The same rays against the ghost copies, up to the scene's hit: a nearer copy is this layer
// instead (the scene's hit comes again on the continued ray).
inline void TileRenderer::ghostHits(const trace::Valid8& active, trace::RayHit8& rh, bool ghost[8],
                                    shade::RayCounts& c) const {
  trace::RayHit8 gh;
  gh.ray = rh.ray;
  gh.clearHit();
  in_.accels->ghosts()->intersect8(active, gh, true);
  c.primary += std::uint64_t(active.count());
  for (int k = 0; k < 8; ++k) {
    if (!active.lane[k] || !gh.hit(k) || !(in_.ghosts->copies[gh.geomID[k]].opacity > 0.0f))
      continue;
    // Strictly nearer: where a copy coincides with the frame's own surface (a part that did
    // not move), the surface wins and the copy is not drawn over what lies behind it.
    if (rh.hit(k) && !(gh.ray.tfar[k] < rh.ray.tfar[k] * (1.0f - 1e-6f))) continue;
    ghost[k] = true;
    rh.geomID[k] = gh.geomID[k], rh.primID[k] = gh.primID[k];
    rh.u[k] = gh.u[k], rh.v[k] = gh.v[k];
    rh.ray.tfar[k] = gh.ray.tfar[k];
  }
}

void TileRenderer::tracePacket(const int px[8], const int py[8], int sample,
                               const trace::Valid8& valid, PixelAccum acc[8], Scratch& scratch,
                               shade::RayCounts& c) const {
  shade::ShadePoint* st = scratch.points;
  trace::RayHit8 rh;
  float sx[8], sy[8];
  cameraRays(px, py, sample, valid, rh.ray, sx, sy);
  float tfar0[8];
  for (int k = 0; k < 8; ++k) tfar0[k] = rh.ray.tfar[k];
  glm::vec3 color[8];
  float coverage[8];
  bool aovDone[8];
  for (int k = 0; k < 8; ++k) color[k] = glm::vec3(0.0f), coverage[k] = 0.0f, aovDone[k] = false;

  trace::Valid8 active = valid;
  for (int layer = 0; layer < kMaxLayers; ++layer) {
    const int n = active.count();
    if (n == 0) break;
    rh.clearHit();
    in_.accels->camera().intersect8(active, rh, true);
    c.primary += std::uint64_t(n);
    bool ghost[8] = {false, false, false, false, false, false, false, false};
    if (in_.ghosts) ghostHits(active, rh, ghost, c);

    trace::Valid8 hits;
    for (int k = 0; k < 8; ++k) {
      if (!active.lane[k]) continue;
      if (rh.hit(k))
        hits.lane[k] = -1;
      else
        active.lane[k] = 0;  // background from here on
    }
    if (hits.count() == 0) break;
    // The lanes' triangles interpolated together (their mesh loads overlap), then each lane's
    // views and footprint, then the materials.
    shade::HitLanes lanes;
    lanes.on = hits;
    for (int k = 0; k < 8; ++k) {
      lanes.mesh[k] = hits.lane[k] ? &hitMesh(rh.geomID[k], ghost[k]) : nullptr;
      lanes.prim[k] = rh.primID[k], lanes.u[k] = rh.u[k], lanes.v[k] = rh.v[k];
    }
    shade::SurfaceInputs* surface = scratch.inputs;
    shade::surfaceInputs8(lanes, surface);
    const Material* material[8] = {};
    for (int k = 0; k < 8; ++k)
      if (hits.lane[k])
        material[k] = &surfaceAt(rh, k, ghost[k], {sx[k], sy[k]}, st[k], surface[k]);
    materialsAt(hits, material, surface, st);
    in_.integrator->shade(hits, st, c);

    // Front-to-back "over": this layer covers what the layers before it left uncovered.
    for (int k = 0; k < 8; ++k) {
      if (!hits.lane[k]) continue;
      const shade::ShadePoint& l = st[k];
      const float w = (1.0f - coverage[k]) * l.alpha;
      color[k] += w * l.radiance;
      coverage[k] += w;
      if (in_.aovs.cryptomatte) {
        const Mesh& mesh = in_.scene->meshes[l.mesh];
        acc[k].object.add(mesh.objectId, w);
        acc[k].material.add(mesh.material + 1, w);
      }
      if (!aovDone[k] && l.alpha > 0.0f) {
        aovDone[k] = true;
        firstHitAovs(l, sample, film_.index(px[k], py[k]), acc[k]);
      }
      if (!l.blend || coverage[k] >= kOpaque) {
        active.lane[k] = 0;
      } else {  // continue the same ray just past this hit
        rh.ray.tnear[k] = l.t * (1.0f + 1e-5f) + l.seenEps;
        rh.ray.tfar[k] = tfar0[k];
      }
    }
  }

  const glm::vec3 bg = in_.settings->background;
  for (int k = 0; k < 8; ++k)
    if (valid.lane[k]) acc[k].color += glm::vec4(color[k] + (1.0f - coverage[k]) * bg, coverage[k]);
}

// The AOVs of the nearest hit that is not fully transparent.
inline void TileRenderer::firstHitAovs(const shade::ShadePoint& l, int sample, std::size_t pixel,
                                       PixelAccum& a) const {
  if (in_.aovs.normal) a.normal += l.s.normal;
  if (in_.aovs.albedo) a.albedo += l.s.baseColor;
  if (sample != 0) return;
  // Depth and displacement of what the view sees: the deformed point.
  if (in_.aovs.depth) a.depth = glm::dot(l.seen - in_.camera->eye(), in_.camera->forward());
  if (in_.aovs.objectId) a.objectId = float(in_.scene->meshes[l.mesh].objectId);
  if (in_.aovs.displacement) a.displacement = glm::length(l.seen - l.position);
  // A ghost's weights are its own projection's: the AOV keeps the frame's.
  if (in_.aovs.weights && !l.ghost) writeWeights(l, pixel);
}

// Aov::Weights at film pixel `i`: the hit triangle's vertex weights interpolated.
void TileRenderer::writeWeights(const shade::ShadePoint& l, std::size_t i) const {
  const std::size_t n = film_.weightNames.size();
  const unsigned g = l.mesh;
  if (n == 0 || g >= in_.deformation->weights.size() || in_.deformation->weights[g].empty()) return;
  const std::vector<float>& w = in_.deformation->weights[g];
  const glm::uvec3 t = in_.scene->meshes[g].triangles[l.prim];
  const float b0 = 1.0f - l.u - l.v;
  float* out = &film_.weights[i * n];
  for (std::size_t j = 0; j < n; ++j)
    out[j] = b0 * w[t.x * n + j] + l.u * w[t.y * n + j] + l.v * w[t.z * n + j];
}

inline Illumination TileRenderer::modeOf(unsigned g) const {
  if (!in_.deformation) return Illumination::Boss;
  if (g < in_.meshIllumination.size()) return in_.meshIllumination[g];
  return in_.illumination;
}

// The undeformed mesh a hit on geometry g shades: a ghost lane hit copy g of the ghosts, at
// the copy's pose.
inline const Mesh& TileRenderer::hitMesh(unsigned g, bool ghost) const {
  return ghost ? in_.ghosts->scene.meshes[g] : in_.scene->meshes[g];
}

// Lane k's hit as a shading point but its material (materialsAt): the undeformed surface at
// the hit's triangle and barycentrics whatever scene the ray hit (same topology; `in`,
// interpolated there by surfaceInputs8), with the pixel's footprint where the material has
// textures. Returns the material.
inline const Material& TileRenderer::surfaceAt(const trace::RayHit8& rh, int k, bool ghost,
                                               const glm::vec2& screen, shade::ShadePoint& l,
                                               shade::SurfaceInputs& in) const {
  const unsigned g = rh.geomID[k], prim = rh.primID[k];
  // A ghost copy is shaded as its source mesh.
  const GhostCopy* copy = ghost ? &in_.ghosts->copies[g] : nullptr;
  const unsigned src = copy ? copy->source : g;
  const Mesh& mesh = hitMesh(g, ghost);
  const Material& mat = *in_.materials[src];
  const float u = rh.u[k], v = rh.v[k];
  if (shade::hasTextures(mat)) {
    // The footprint on the triangle the ray hit: the deformed one where the view sees it.
    const std::vector<glm::vec3>* seen = &mesh.positions;
    if (copy && !in_.ghosts->deformed[g].empty())
      seen = &in_.ghosts->deformed[g];
    else if (!copy && in_.deformation && g < in_.deformation->positions.size() &&
             !in_.deformation->positions[g].empty())
      seen = &in_.deformation->positions[g];
    uvFootprint(*seen, mesh, prim, u, v, screen, in);
  }
  l.mesh = src;
  l.ghost = ghost;
  l.prim = prim, l.u = u, l.v = v;
  l.position = in.position;
  l.seen = in.position;
  l.seenNormal = in.geometricNormal;
  l.t = rh.ray.tfar[k];
  l.views.dir[0] = bossView(*in_.camera, l.position);
  l.views.coef[0] = 1.0f;
  l.views.count = 1;
  if (copy)
    ghostSurface(*copy, g, mesh.triangles[prim], l);
  else if (in_.deformation)
    deformedSurface(g, mesh.triangles[prim], l);
  l.geometricNormal = in.geometricNormal;
  l.eps = trace::rayEpsilon(bounds_, l.position, l.t);
  if (!in_.deformation && !copy) l.seenEps = l.eps;
  // A ghost is a BLEND layer of its opacity times the material's coverage (materialsAt).
  l.blend = copy || mat.alphaMode == AlphaMode::Blend;
  l.alpha = copy ? std::clamp(copy->opacity, 0.0f, 1.0f) : 1.0f;
  return mat;
}

// The materials of a layer's hits, seen from the boss (or virtual eye), the BRDF per view
// being the integrator's: the texture lookups of all the lanes in one call, then each
// lane's material and coverage.
inline void TileRenderer::materialsAt(const trace::Valid8& hits, const Material* const mat[8],
                                      const shade::SurfaceInputs in[8],
                                      shade::ShadePoint st[8]) const {
  constexpr int kMax = 8 * shade::kMaterialTextures;
  io::TextureLookup::Query queries[kMax];
  shade::MaterialTexture slots[kMax];
  int lane[kMax];
  int n = 0;
  for (int k = 0; k < 8; ++k) {
    if (!hits.lane[k]) continue;
    const int m = shade::materialQueries(*mat[k], in[k], queries + n, slots + n);
    for (int i = 0; i < m; ++i) lane[n + i] = k;
    n += m;
  }
  shade::MaterialTexels texels[8];
  if (n > 0) {
    glm::vec4 rgba[kMax];
    in_.textures->lookup(std::span(queries, std::size_t(n)), std::span(rgba, std::size_t(n)));
    for (int i = 0; i < n; ++i) texels[lane[i]].texel[slots[i]] = rgba[i];
  }
  for (int k = 0; k < 8; ++k) {
    if (!hits.lane[k]) continue;
    shade::ShadePoint& l = st[k];
    l.s = shade::evaluateMaterial(*mat[k], in[k], texels[k], l.views.dir[0]);
    if (l.views.count > 1) fadeBackFacingViews(l.s.normal, l.views);
    l.alpha *= mat[k]->alphaMode == AlphaMode::Blend ? std::clamp(l.s.alpha, 0.0f, 1.0f) : 1.0f;
  }
}

// The sample's footprint in texture space (pbrt's ray differentials): the camera rays a
// step right and down (a pixel, shrunk by the samples per pixel) meet the plane of the
// triangle hit (positions `seen`); the change of their barycentrics there times the
// triangle's texture coordinates is each TEXCOORD_n's change per step ((u, v): the hit's own
// barycentrics). Left zero (a point lookup) where a ray runs along the plane.
void TileRenderer::uvFootprint(const std::vector<glm::vec3>& seen, const Mesh& mesh, unsigned prim,
                               float u, float v, const glm::vec2& screen,
                               shade::SurfaceInputs& in) const {
  const glm::uvec3 t = mesh.triangles[prim];
  const glm::vec3 p0 = seen[t.x], e1 = seen[t.y] - p0, e2 = seen[t.z] - p0;
  const glm::vec3 n = glm::cross(e1, e2);
  const float d00 = glm::dot(e1, e1), d01 = glm::dot(e1, e2), d11 = glm::dot(e2, e2);
  const float denom = d00 * d11 - d01 * d01;
  if (!(std::abs(denom) > 0.0f)) return;
  glm::vec2 bary[2];  // (u, v) where the offset rays meet the plane
  // A sample stands for 1/spp of the pixel: the offsets shrink by 1/sqrt(spp), at least 1/8
  // of a pixel (pbrt-v4's camera-ray differential scale), so the pixel's samples together
  // filter over about one pixel.
  const float scale = std::max(0.125f, 1.0f / std::sqrt(float(in_.settings->samples)));
  const glm::vec2 offsets[2] = {{scale * cameraRays_.pixelWidth(), 0.0f},
                                {0.0f, -scale * cameraRays_.pixelHeight()}};
  for (int i = 0; i < 2; ++i) {
    const glm::vec2 s = screen + offsets[i];
    const Ray r = cameraRays_.camera().generateRay(s.x, s.y);
    const float nd = glm::dot(n, r.direction);
    if (!(std::abs(nd) > 1e-12f * glm::length(n))) return;
    const glm::vec3 w = r.origin + (glm::dot(n, p0 - r.origin) / nd) * r.direction - p0;
    const float we1 = glm::dot(w, e1), we2 = glm::dot(w, e2);
    bary[i] = {(d11 * we1 - d01 * we2) / denom, (d00 * we2 - d01 * we1) / denom};
  }
  for (int set = 0; set < 2; ++set) {
    const std::vector<glm::vec2>& uv = mesh.texcoords[set];
    if (uv.empty()) continue;
    const glm::vec2 du = uv[t.y] - uv[t.x], dv = uv[t.z] - uv[t.x];
    in.duvdx[set] = (bary[0].x - u) * du + (bary[0].y - v) * dv;
    in.duvdy[set] = (bary[1].x - u) * du + (bary[1].y - v) * dv;
  }
}

// A ghost copy's point: seen where its own projection put it, its views from its own
// projection's terms (and its virtual eyes' offset from its own boss eye).
void TileRenderer::ghostSurface(const GhostCopy& copy, unsigned g, const glm::uvec3& tri,
                                shade::ShadePoint& l) const {
  const Deformation& d = in_.ghosts->views[std::size_t(copy.ghost)];
  const std::vector<glm::vec3>& q = in_.ghosts->deformed[g];
  if (!q.empty()) l.seen = shade::interpolate(q, tri, l.u, l.v);
  const Illumination mode = modeOf(copy.source);
  if (mode == Illumination::Virtual && !copy.virtualEyes.empty())
    l.views.dir[0] = virtualEyeView(copy.virtualEyes, tri, l.u, l.v, d.bossEye, in_.camera->eye(),
                                    l.position, l.views.dir[0]);
  else if (mode == Illumination::Blend)
    blendViews(copy.weights, d.lackeys.size(), d.terms, tri, l.u, l.v, l.position, l.views);
  l.seenEps = trace::rayEpsilon(cameraBounds_, l.seen, l.t);
}

// A point of mesh g under the frame's deformation: seen at P', shaded with the views of the
// mesh's illumination mode.
void TileRenderer::deformedSurface(unsigned g, const glm::uvec3& tri, shade::ShadePoint& l) const {
  const Deformation& d = *in_.deformation;
  if (g < d.positions.size() && !d.positions[g].empty()) {
    const std::vector<glm::vec3>& q = d.positions[g];
    l.seen = shade::interpolate(q, tri, l.u, l.v);
    if (in_.deformedShadows) {
      const glm::vec3 ng = glm::cross(q[tri.y] - q[tri.x], q[tri.z] - q[tri.x]);
      const float len = glm::length(ng);
      if (len > 0.0f && std::isfinite(len)) l.seenNormal = ng / len;
    }
  }
  const Illumination mode = modeOf(g);
  if (mode == Illumination::Virtual && g < d.virtualEyes.size() && !d.virtualEyes[g].empty()) {
    // The eyes' offset from the view's eye (the boss's, which the frame's eyes were built
    // with: Deformation::bossEye).
    const glm::vec3 eye = in_.camera->eye();
    l.views.dir[0] =
        virtualEyeView(d.virtualEyes[g], tri, l.u, l.v, eye, eye, l.position, l.views.dir[0]);
  } else if (mode == Illumination::Blend && g < d.weights.size()) {
    blendViews(d.weights[g], d.lackeys.size(), d.terms, tri, l.u, l.v, l.position, l.views);
  }
  l.seenEps = trace::rayEpsilon(cameraBounds_, l.seen, l.t);
}

}  // namespace ryan::render
