// Subdivider: a base mesh analysed once (subdivision_topology.cpp, stencils.cpp), then
// refined by interpolation alone, every frame (docs/subdivision.md).
#include "ryan/subdivision.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <numeric>
#include <utility>

#include "geometry/subdivision_detail.h"
#include "ryan/error.h"
#include "scene/geometry.h"

namespace ryan {

using geometry_detail::Stencils;
using TopologyLevel = OpenSubdiv::Far::TopologyLevel;

// The stencil loops read GLM vectors as packed float arrays.
static_assert(sizeof(glm::vec2) == 2 * sizeof(float) && sizeof(glm::vec3) == 3 * sizeof(float) &&
              sizeof(glm::vec4) == 4 * sizeof(float));

// The shot file's word for each scheme (OpenSubdiv's names).
constexpr std::pair<SubdivisionScheme, const char*> kSchemeNames[] = {
    {SubdivisionScheme::Catmark, "catmark"},
    {SubdivisionScheme::Loop, "loop"},
    {SubdivisionScheme::Bilinear, "bilinear"},
};

const char* subdivisionSchemeName(SubdivisionScheme scheme) {
  for (const auto& [s, name] : kSchemeNames)
    if (s == scheme) return name;
  return "?";
}

std::optional<SubdivisionScheme> subdivisionSchemeFromName(std::string_view name) {
  for (const auto& [s, word] : kSchemeNames)
    if (name == word) return s;
  return std::nullopt;
}

struct Subdivider::Impl {
  std::string name;
  int level = 1;
  SubdivisionScheme scheme = SubdivisionScheme::Catmark;

  // The base topology refine() checks the posed mesh against.
  std::size_t baseVertexCount = 0;
  std::vector<glm::uvec3> baseTriangles;
  std::size_t weldedCount = 0;

  // Face-varying layout: which attributes the packed rows hold, in this order.
  bool uv[2] = {false, false};
  bool colors = false;
  bool tangents = false;
  bool normals = false;  // Bilinear only: the base normals are interpolated, not recomputed
  std::vector<std::pair<std::string, int>> custom;  // name, components
  std::size_t stride = 0;

  Stencils vertexStencils;  // refined vertex <- posed positions (representative vertices)
  Stencils fvarStencils;    // refined fvar value <- packed rows of the posed vertices
  std::vector<std::uint32_t> outToVertex;   // output vertex -> refined vertex
  std::vector<std::uint32_t> outToFvar;     // output vertex -> refined fvar value
  std::vector<glm::uvec3> triangles;        // output vertices
  std::vector<glm::uvec3> vertexTriangles;  // refined vertices (welded: smooth normals)
  // Triangles around each refined vertex (CSR), so smooth normals are gathered in parallel.
  std::vector<std::uint32_t> ringOffsets, ringTriangles;

  // The constructor's steps, in order.
  void checkBase(const Mesh& base) const;
  void chooseLayout(const Mesh& base);
  std::vector<std::uint32_t> chooseOutputVertices(const TopologyLevel& last);
  void splitFaces(const TopologyLevel& last, const std::vector<std::uint32_t>& outOfFvar,
                  const Mesh& base);
  void buildRings();

  // refine()'s steps.
  void checkPosed(const Mesh& posed) const;
  void refinePositions(const Mesh& posed, std::vector<glm::vec3>& refined, Mesh& out) const;
  void packRows(const Mesh& posed, std::vector<float>& rows) const;
  void refineNormals(const std::vector<glm::vec3>& refined, const std::vector<float>& values,
                     std::size_t normalsAt, Mesh& out) const;
  void unpack(const std::vector<float>& values, std::size_t at, float* dst,
              std::size_t comps) const;
  void smoothNormals(const std::vector<glm::vec3>& p, std::vector<glm::vec3>& out) const;

  std::string who() const { return fmt::format("mesh '{}'", name); }
  bool hasCustom(const std::string& attr) const {
    return std::any_of(custom.begin(), custom.end(),
                       [&](const auto& c) { return c.first == attr; });
  }
};

Subdivider::Subdivider(const Mesh& base, int level, SubdivisionScheme scheme)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.name = base.name;
  d.level = level;
  d.scheme = scheme;
  d.checkBase(base);
  d.baseVertexCount = base.positions.size();
  d.baseTriangles = base.triangles;
  d.chooseLayout(base);
  const auto welded = geometry_detail::weldBase(base, d.who());
  d.weldedCount = welded.weldedRep.size();
  const auto refiner = geometry_detail::refineTopology(welded, scheme, level, d.who());
  auto stencils = geometry_detail::lastLevelStencils(*refiner, level, welded, d.who());
  d.vertexStencils = std::move(stencils.vertex);
  d.fvarStencils = std::move(stencils.fvar);
  const auto& last = refiner->GetLevel(level);
  d.splitFaces(last, d.chooseOutputVertices(last), base);
  d.buildRings();
}

void Subdivider::Impl::checkBase(const Mesh& base) const {
  if (level < 1 || level > kMaxLevel)
    throw InputError(
        fmt::format("{}: subdivision level {} is outside 1..{}", who(), level, kMaxLevel));
  const std::size_t nv = base.positions.size();
  if (base.triangles.empty())
    throw InputError(who() + ": cannot subdivide a mesh without triangles");
  for (std::size_t t = 0; t < base.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (base.triangles[t][k] >= nv)
        throw InputError(fmt::format("{}: triangle {} uses vertex {} of {}", who(), t,
                                     base.triangles[t][k], nv));
}

// Which attributes the face-varying rows carry: each must have one value per vertex or none.
void Subdivider::Impl::chooseLayout(const Mesh& base) {
  const std::size_t nv = base.positions.size();
  auto attributeSize = [&](std::size_t size, const char* what) {
    if (size != 0 && size != nv)
      throw InputError(fmt::format("{}: {} has {} values for {} vertices", who(), what, size, nv));
    return size == nv;
  };
  attributeSize(base.normals.size(), "NORMAL");
  uv[0] = attributeSize(base.texcoords[0].size(), "TEXCOORD_0");
  uv[1] = attributeSize(base.texcoords[1].size(), "TEXCOORD_1");
  colors = attributeSize(base.colors.size(), "COLOR_0");
  tangents = attributeSize(base.tangents.size(), "TANGENT");
  normals = scheme == SubdivisionScheme::Bilinear && base.normals.size() == nv;
  stride =
      (uv[0] ? 2 : 0) + (uv[1] ? 2 : 0) + (colors ? 4 : 0) + (tangents ? 4 : 0) + (normals ? 3 : 0);
  for (const auto& [attr, a] : base.custom) {
    if (a.components < 1 || a.components > 4 || a.values.size() != nv * std::size_t(a.components))
      throw InputError(
          fmt::format("{}: attribute {} has {} values for {} vertices of {} components", who(),
                      attr, a.values.size(), nv, a.components));
    custom.emplace_back(attr, a.components);
    stride += std::size_t(a.components);
  }
}

// Output vertices are the fvar values the last level's faces use (split where the base was
// split), each with its refined vertex. Returns, per fvar value, its output vertex.
std::vector<std::uint32_t> Subdivider::Impl::chooseOutputVertices(const TopologyLevel& last) {
  const int nFvar = last.GetNumFVarValues(0);
  if (std::size_t(last.GetNumVertices()) != vertexStencils.count() ||
      std::size_t(nFvar) != fvarStencils.count())
    throw RenderError(who() + ": OpenSubdiv stencil and level sizes differ");
  std::vector<std::uint32_t> fvarVertex(std::size_t(nFvar), ~0u);
  for (int f = 0; f < last.GetNumFaces(); ++f) {
    const auto fv = last.GetFaceVertices(f);
    const auto fvv = last.GetFaceFVarValues(f, 0);
    for (int k = 0; k < fv.size(); ++k) fvarVertex[std::size_t(fvv[k])] = std::uint32_t(fv[k]);
  }
  std::vector<std::uint32_t> outOfFvar(std::size_t(nFvar), ~0u);
  for (int i = 0; i < nFvar; ++i)
    if (fvarVertex[std::size_t(i)] != ~0u) {
      outOfFvar[std::size_t(i)] = std::uint32_t(outToFvar.size());
      outToFvar.push_back(std::uint32_t(i));
      outToVertex.push_back(fvarVertex[std::size_t(i)]);
    }
  return outOfFvar;
}

// The last level's faces as triangles, by output vertex and by refined vertex. Quads
// (Catmark, Bilinear) are split along the shorter diagonal of the BASE pose, once: the
// triangle list never changes with the pose, so the BVHs refit (docs/rendering.md).
void Subdivider::Impl::splitFaces(const TopologyLevel& last,
                                  const std::vector<std::uint32_t>& outOfFvar, const Mesh& base) {
  std::vector<glm::vec3> rest(vertexStencils.count());
  vertexStencils.apply(&base.positions[0].x, &rest[0].x, 3);
  auto emit = [&](int a, int b, int c, const OpenSubdiv::Far::ConstIndexArray& fv,
                  const OpenSubdiv::Far::ConstIndexArray& fvv) {
    triangles.emplace_back(outOfFvar[std::size_t(fvv[a])], outOfFvar[std::size_t(fvv[b])],
                           outOfFvar[std::size_t(fvv[c])]);
    vertexTriangles.emplace_back(fv[a], fv[b], fv[c]);
  };
  for (int f = 0; f < last.GetNumFaces(); ++f) {
    const auto fv = last.GetFaceVertices(f);
    const auto fvv = last.GetFaceFVarValues(f, 0);
    if (fv.size() == 3) {
      emit(0, 1, 2, fv, fvv);
    } else if (fv.size() == 4) {
      const float d02 = glm::distance(rest[std::size_t(fv[0])], rest[std::size_t(fv[2])]);
      const float d13 = glm::distance(rest[std::size_t(fv[1])], rest[std::size_t(fv[3])]);
      if (d13 < d02) {
        emit(0, 1, 3, fv, fvv);
        emit(1, 2, 3, fv, fvv);
      } else {
        emit(0, 1, 2, fv, fvv);
        emit(0, 2, 3, fv, fvv);
      }
    } else {
      throw RenderError(fmt::format("{}: refined face with {} vertices", who(), fv.size()));
    }
  }
}

void Subdivider::Impl::buildRings() {
  const std::size_t nr = vertexStencils.count();
  ringOffsets.assign(nr + 1, 0);
  for (const auto& t : vertexTriangles)
    for (int k = 0; k < 3; ++k) ++ringOffsets[t[k] + 1];
  for (std::size_t v = 0; v < nr; ++v) ringOffsets[v + 1] += ringOffsets[v];
  ringTriangles.resize(ringOffsets[nr]);
  std::vector<std::uint32_t> fill(ringOffsets.begin(), ringOffsets.end() - 1);
  for (std::size_t t = 0; t < vertexTriangles.size(); ++t)
    for (int k = 0; k < 3; ++k) ringTriangles[fill[vertexTriangles[t][k]]++] = std::uint32_t(t);
}

Subdivider::~Subdivider() = default;
Subdivider::Subdivider(Subdivider&&) noexcept = default;
Subdivider& Subdivider::operator=(Subdivider&&) noexcept = default;

int Subdivider::level() const { return impl_->level; }
SubdivisionScheme Subdivider::scheme() const { return impl_->scheme; }
std::size_t Subdivider::refinedVertexCount() const { return impl_->outToVertex.size(); }
std::size_t Subdivider::refinedTriangleCount() const { return impl_->triangles.size(); }
std::size_t Subdivider::weldedVertexCount() const { return impl_->weldedCount; }

// scene_detail::smoothNormals' definition (area-weighted face normals summed per vertex, on
// the welded refined vertices; (0,0,1) where there is no area), gathered per vertex over the
// precomputed rings so it runs in parallel: it is the largest per-frame cost otherwise.
// The unit tests check it against scene_detail::smoothNormals.
void Subdivider::Impl::smoothNormals(const std::vector<glm::vec3>& p,
                                     std::vector<glm::vec3>& out) const {
  const Impl& d = *this;
  thread_local std::vector<glm::vec3> faceScratch, vertexScratch;
  // Plain references: inside the parallel region a thread_local name would be each worker's.
  std::vector<glm::vec3>& face = faceScratch;
  std::vector<glm::vec3>& vertex = vertexScratch;
  const auto nt = std::ptrdiff_t(d.vertexTriangles.size());
  const auto nv = std::ptrdiff_t(p.size());
  const auto n = std::ptrdiff_t(out.size());
  face.resize(std::size_t(nt));
  vertex.resize(std::size_t(nv));
#pragma omp parallel if (geometry_detail::worthThreads(std::size_t(nt)))
  {
#pragma omp for schedule(static)
    for (std::ptrdiff_t t = 0; t < nt; ++t) {
      const glm::uvec3 f = d.vertexTriangles[std::size_t(t)];
      face[std::size_t(t)] = glm::cross(p[f.y] - p[f.x], p[f.z] - p[f.x]);  // 2 * area
    }
#pragma omp for schedule(static)
    for (std::ptrdiff_t v = 0; v < nv; ++v) {
      glm::vec3 sum(0.0f);
      for (std::uint32_t k = d.ringOffsets[std::size_t(v)]; k < d.ringOffsets[std::size_t(v) + 1];
           ++k)
        sum += face[d.ringTriangles[k]];
      const float len = glm::length(sum);
      vertex[std::size_t(v)] = (len > 0.0f && std::isfinite(len)) ? sum / len : glm::vec3(0, 0, 1);
    }
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < n; ++i)
      out[std::size_t(i)] = vertex[d.outToVertex[std::size_t(i)]];
  }
}

void Subdivider::Impl::checkPosed(const Mesh& posed) const {
  const std::size_t nv = baseVertexCount;
  auto mismatch = [&](const std::string& what) {
    return InputError(
        fmt::format("mesh '{}': {} differs from the topology it was set up for "
                    "(subdivision of mesh '{}')",
                    posed.name, what, name));
  };
  if (posed.positions.size() != nv) throw mismatch("the vertex count");
  if (posed.triangles.size() != baseTriangles.size() ||
      std::memcmp(posed.triangles.data(), baseTriangles.data(),
                  baseTriangles.size() * sizeof(glm::uvec3)) != 0)
    throw mismatch("the triangle list");
  if (uv[0] != (posed.texcoords[0].size() == nv) || uv[1] != (posed.texcoords[1].size() == nv) ||
      colors != (posed.colors.size() == nv) || tangents != (posed.tangents.size() == nv) ||
      (normals && posed.normals.size() != nv))
    throw mismatch("the attribute set");
  for (const auto& [attr, comps] : custom) {
    const auto it = posed.custom.find(attr);
    if (it == posed.custom.end() || it->second.components != comps ||
        it->second.values.size() != nv * std::size_t(comps))
      throw mismatch(fmt::format("attribute {}", attr));
  }
}

// Positions: vertex primvars on the welded topology (`refined`, per refined vertex), then
// one per output vertex.
void Subdivider::Impl::refinePositions(const Mesh& posed, std::vector<glm::vec3>& refined,
                                       Mesh& out) const {
  const std::size_t n = outToVertex.size();
  refined.resize(vertexStencils.count());
  vertexStencils.apply(&posed.positions[0].x, &refined[0].x, 3);
  out.positions.reserve(n + 1);  // slack for Embree's in-place reads (trace::AccelOptions)
  out.positions.resize(n);
  const glm::vec3* src = refined.data();
  glm::vec3* dst = out.positions.data();
#pragma omp parallel for schedule(static) if (geometry_detail::worthThreads(n))
  for (std::size_t i = 0; i < n; ++i) dst[i] = src[outToVertex[i]];
}

// One packed face-varying row per base vertex, in the layout's order.
void Subdivider::Impl::packRows(const Mesh& posed, std::vector<float>& rows) const {
  const std::size_t nv = baseVertexCount;
  rows.resize(nv * stride);
  std::size_t at = 0;
  auto pack = [&](const float* src, std::size_t comps) {
    for (std::size_t v = 0; v < nv; ++v)
      std::copy_n(src + v * comps, comps, &rows[v * stride + at]);
    at += comps;
  };
  for (int s = 0; s < 2; ++s)
    if (uv[s]) pack(&posed.texcoords[s][0].x, 2);
  if (colors) pack(&posed.colors[0].x, 4);
  if (tangents) pack(&posed.tangents[0].x, 4);
  if (normals) pack(&posed.normals[0].x, 3);
  for (const auto& [attr, comps] : custom)
    pack(posed.custom.at(attr).values.data(), std::size_t(comps));
}

// The `comps` floats at `at` of each output vertex's refined row.
void Subdivider::Impl::unpack(const std::vector<float>& values, std::size_t at, float* dst,
                              std::size_t comps) const {
  const std::size_t n = outToFvar.size();
  const float* src = values.data() + at;
#pragma omp parallel for schedule(static) if (geometry_detail::worthThreads(n))
  for (std::size_t i = 0; i < n; ++i)
    std::copy_n(src + outToFvar[i] * stride, comps, dst + i * comps);
}

// Catmark and Loop smooth the surface across the base's seams, so the normals are recomputed
// from the refined points (area weighted over the welded vertices, shared by the split
// copies). Bilinear keeps the base surface, and with it the base's shading: its normals
// (at `normalsAt` of the rows) are interpolated and renormalised.
void Subdivider::Impl::refineNormals(const std::vector<glm::vec3>& refined,
                                     const std::vector<float>& values, std::size_t normalsAt,
                                     Mesh& out) const {
  const std::size_t n = outToVertex.size();
  out.normals.resize(n);
  if (!normals) return smoothNormals(refined, out.normals);
  unpack(values, normalsAt, &out.normals[0].x, 3);
  std::vector<glm::vec3> fallback;
  for (std::size_t i = 0; i < n; ++i) {
    const float len = glm::length(out.normals[i]);
    if (len > 1e-20f && std::isfinite(len)) {
      out.normals[i] /= len;
    } else {  // opposite normals averaged away: the geometry's normal instead
      if (fallback.empty()) fallback = scene_detail::smoothNormals(out.positions, out.triangles);
      out.normals[i] = fallback[i];
    }
  }
}

namespace {

// Tangents: the base's (which the loader derived from the UV set and texture transform the
// normal map uses) interpolated, then made perpendicular to the new normal.
void orthogonaliseTangents(Mesh& out) {
  for (std::size_t i = 0; i < out.tangents.size(); ++i) {
    const glm::vec3 nn = out.normals[i], t0(out.tangents[i]);
    const glm::vec3 t = t0 - nn * glm::dot(nn, t0);
    const float len = glm::length(t);
    out.tangents[i] = glm::vec4(
        (len > 1e-20f && std::isfinite(len)) ? t / len : scene_detail::anyPerpendicular(nn),
        out.tangents[i].w < 0.0f ? -1.0f : 1.0f);
  }
}

}  // namespace

Mesh Subdivider::refine(const Mesh& posed) const {
  Mesh out;
  refine(posed, out);
  return out;
}

void Subdivider::refine(const Mesh& posed, Mesh& out) const {
  const Impl& d = *impl_;
  d.checkPosed(posed);
  out.name = posed.name;
  out.node = posed.node;
  out.gltfMesh = posed.gltfMesh;
  out.primitive = posed.primitive;
  out.instance = posed.instance;
  out.objectId = posed.objectId;
  out.material = posed.material;
  out.triangles = d.triangles;  // into existing capacity when `out` is reused
  const std::size_t n = d.outToVertex.size();

  // Scratch kept per thread: refine() runs every frame, and fresh buffers of this size cost
  // more in page faults than the interpolation itself (bench/bench_subdivide.cpp).
  thread_local std::vector<glm::vec3> refined;
  thread_local std::vector<float> rows, values;

  d.refinePositions(posed, refined, out);

  // Everything else: the packed face-varying rows, refined, then read back in their order.
  if (d.stride > 0) {
    d.packRows(posed, rows);
    values.resize(d.fvarStencils.count() * d.stride);
    d.fvarStencils.apply(rows.data(), values.data(), d.stride);
  }
  std::size_t at = 0;
  auto next = [&](float* dst, std::size_t comps) {
    d.unpack(values, at, dst, comps);
    at += comps;
  };
  for (int s = 0; s < 2; ++s) {
    out.texcoords[s].resize(d.uv[s] ? n : 0);
    if (d.uv[s]) next(&out.texcoords[s][0].x, 2);
  }
  out.colors.resize(d.colors ? n : 0);
  if (d.colors) next(&out.colors[0].x, 4);
  out.tangents.resize(d.tangents ? n : 0);
  if (d.tangents) next(&out.tangents[0].x, 4);
  d.refineNormals(refined, values, at, out);
  if (d.normals) at += 3;

  orthogonaliseTangents(out);

  for (auto it = out.custom.begin(); it != out.custom.end();)
    it = d.hasCustom(it->first) ? std::next(it) : out.custom.erase(it);
  for (const auto& [attr, comps] : d.custom) {
    CustomAttribute& a = out.custom[attr];
    a.components = comps;
    a.values.resize(n * std::size_t(comps));
    next(a.values.data(), std::size_t(comps));
  }
}

Scene refineScene(const Scene& posed, std::span<const std::optional<Subdivider>> subdividers) {
  Scene out{.source = posed.source,
            .nodes = posed.nodes,
            .meshes = std::vector<Mesh>(posed.meshes.size()),
            .materials = posed.materials,
            .images = posed.images,
            .lights = posed.lights,
            .cameras = posed.cameras,
            .bounds = {}};
  const std::size_t nm = posed.meshes.size();
  auto subdivided = [&](std::size_t i) { return i < subdividers.size() && subdividers[i]; };
  // Largest refinement first, so the dynamic schedule below ends with the small ones.
  std::vector<std::size_t> order(nm);
  std::iota(order.begin(), order.end(), std::size_t(0));
  auto cost = [&](std::size_t i) {
    return subdivided(i) ? subdividers[i]->refinedVertexCount() : std::size_t(0);
  };
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return cost(a) > cost(b); });
  // Two or more meshes to refine: one task per mesh, shared out between the threads in a
  // single region, each mesh refined whole by the thread that took it (its own loops then
  // run on that thread alone). The per-mesh loops each end in a barrier, and a barrier waits
  // for a descheduled thread: on a machine where another process holds a core, a region per
  // loop per mesh made two threads slower than one (issue 10). One mesh alone keeps its
  // loops over every thread. Each value is computed the same way on any thread: the result
  // does not depend on the schedule.
  const auto refining = std::count_if(order.begin(), order.end(), subdivided);
  std::vector<std::exception_ptr> failures(nm);  // the first mesh's is rethrown, as serially
#pragma omp parallel for schedule(dynamic, 1) if (refining > 1)
  for (std::size_t k = 0; k < nm; ++k) {
    const std::size_t i = order[k];
    try {
      if (subdivided(i))
        subdividers[i]->refine(posed.meshes[i], out.meshes[i]);
      else
        out.meshes[i] = posed.meshes[i];
    } catch (...) {
      failures[i] = std::current_exception();
    }
  }
  for (const auto& failure : failures)
    if (failure) std::rethrow_exception(failure);
  for (const Mesh& m : out.meshes)
    for (const auto& p : m.positions) out.bounds.extend(p);
  return out;
}

}  // namespace ryan
