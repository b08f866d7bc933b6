#include "ryan/subdivision.h"

#include "ryan/error.h"
#include "ryan/log.h"
#include "scene/geometry.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <mutex>
#include <unordered_map>

namespace ryan {

namespace {

namespace osd = OpenSubdiv;

// The stencil loops read GLM vectors as packed float arrays.
static_assert(sizeof(glm::vec2) == 2 * sizeof(float) && sizeof(glm::vec3) == 3 * sizeof(float) &&
              sizeof(glm::vec4) == 4 * sizeof(float));
using Refiner = osd::Far::TopologyRefiner;
using Factory = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;

// OpenSubdiv reports through process-wide callbacks (stdout by default): collect them while
// one refiner is built, under a lock, so the error message can name the mesh.
std::mutex& osdMutex() {
  static std::mutex m;
  return m;
}
std::string& osdMessages() {
  static std::string s;
  return s;
}
void onOsdError(osd::Far::ErrorType, const char* message) {
  if (!osdMessages().empty()) osdMessages() += "; ";
  osdMessages() += message;
}
void onOsdWarning(const char* message) { ryan::warn(fmt::format("OpenSubdiv: {}", message)); }

// A flattened stencil table: out[i] = sum_k weights[k] * src[indices[k]] over
// k in [offsets[i], offsets[i + 1]). Kept ourselves so the refiner can be freed and the
// control indices can point straight into the posed mesh's arrays.
struct Stencils {
  std::vector<std::uint32_t> offsets;  // count + 1
  std::vector<std::uint32_t> indices;
  std::vector<float> weights;
  std::size_t count() const { return offsets.empty() ? 0 : offsets.size() - 1; }

  static Stencils from(const osd::Far::StencilTableReal<float>& t,
                       const std::vector<std::uint32_t>& remap) {
    Stencils s;
    const int n = t.GetNumStencils();
    s.offsets.resize(std::size_t(n) + 1);
    const auto& sizes = t.GetSizes();
    const auto& idx = t.GetControlIndices();
    const auto& w = t.GetWeights();
    s.indices.reserve(idx.size());
    s.weights.assign(w.begin(), w.end());
    std::uint32_t at = 0;
    for (int i = 0; i < n; ++i) {
      s.offsets[std::size_t(i)] = at;
      at += std::uint32_t(sizes[std::size_t(i)]);
    }
    s.offsets[std::size_t(n)] = at;
    for (int k : idx) s.indices.push_back(remap[std::size_t(k)]);
    return s;
  }

  // `stride` floats per element, in and out. Fixed strides get their own unrolled loop.
  template <std::size_t Stride>
  void applyFixed(const float* src, float* dst) const {
    const auto n = std::ptrdiff_t(count());
#pragma omp parallel for schedule(static) if (n > 8192)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      float acc[Stride] = {};
      for (std::uint32_t k = offsets[std::size_t(i)]; k < offsets[std::size_t(i) + 1]; ++k) {
        const float wk = weights[k];
        const float* in = src + std::size_t(indices[k]) * Stride;
        for (std::size_t c = 0; c < Stride; ++c) acc[c] += wk * in[c];
      }
      std::copy_n(acc, Stride, dst + std::size_t(i) * Stride);
    }
  }
  void apply(const float* src, float* dst, std::size_t stride) const {
    switch (stride) {
      case 2:
        return applyFixed<2>(src, dst);
      case 3:
        return applyFixed<3>(src, dst);
      case 4:
        return applyFixed<4>(src, dst);
      case 6:
        return applyFixed<6>(src, dst);
      case 8:
        return applyFixed<8>(src, dst);
      case 10:
        return applyFixed<10>(src, dst);
      case 12:
        return applyFixed<12>(src, dst);
      default:
        break;
    }
    const auto n = std::ptrdiff_t(count());
#pragma omp parallel for schedule(static) if (n > 8192)
    for (std::ptrdiff_t i = 0; i < n; ++i) {
      float* out = dst + std::size_t(i) * stride;
      std::fill(out, out + stride, 0.0f);
      for (std::uint32_t k = offsets[std::size_t(i)]; k < offsets[std::size_t(i) + 1]; ++k) {
        const float wk = weights[k];
        const float* in = src + std::size_t(indices[k]) * stride;
        for (std::size_t c = 0; c < stride; ++c) out[c] += wk * in[c];
      }
    }
  }
};

// Exact-position key for welding (+0.0f folds -0 into +0; NaN never welds).
struct PosKey {
  std::uint32_t x, y, z;
  bool operator==(const PosKey&) const = default;
};
struct PosKeyHash {
  std::size_t operator()(const PosKey& k) const {
    std::uint64_t h = k.x * 0x9E3779B97F4A7C15ull;
    h ^= (k.y + 0x7F4A7C15ull + (h << 6) + (h >> 2)) * 0xC2B2AE3D27D4EB4Full;
    h ^= (k.z + 0x165667B1ull + (h << 6) + (h >> 2)) * 0x94D049BB133111EBull;
    return std::size_t(h ^ (h >> 31));
  }
};
PosKey keyOf(const glm::vec3& p) {
  return {std::bit_cast<std::uint32_t>(p.x + 0.0f), std::bit_cast<std::uint32_t>(p.y + 0.0f),
          std::bit_cast<std::uint32_t>(p.z + 0.0f)};
}

osd::Sdc::SchemeType sdcScheme(SubdivisionScheme s) {
  switch (s) {
    case SubdivisionScheme::Catmark:
      return osd::Sdc::SCHEME_CATMARK;
    case SubdivisionScheme::Loop:
      return osd::Sdc::SCHEME_LOOP;
    case SubdivisionScheme::Bilinear:
      return osd::Sdc::SCHEME_BILINEAR;
  }
  return osd::Sdc::SCHEME_CATMARK;
}

}  // namespace

const char* subdivisionSchemeName(SubdivisionScheme scheme) {
  switch (scheme) {
    case SubdivisionScheme::Catmark:
      return "catmark";
    case SubdivisionScheme::Loop:
      return "loop";
    case SubdivisionScheme::Bilinear:
      return "bilinear";
  }
  return "?";
}

std::optional<SubdivisionScheme> subdivisionSchemeFromName(std::string_view name) {
  for (auto s : {SubdivisionScheme::Catmark, SubdivisionScheme::Loop, SubdivisionScheme::Bilinear})
    if (name == subdivisionSchemeName(s)) return s;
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
  if (level < 1 || level > kMaxLevel)
    throw InputError(
        fmt::format("{}: subdivision level {} is outside 1..{}", d.who(), level, kMaxLevel));
  const std::size_t nv = base.positions.size();
  d.baseVertexCount = nv;
  d.baseTriangles = base.triangles;
  if (base.triangles.empty())
    throw InputError(d.who() + ": cannot subdivide a mesh without triangles");
  for (std::size_t t = 0; t < base.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      if (base.triangles[t][k] >= nv)
        throw InputError(fmt::format("{}: triangle {} uses vertex {} of {}", d.who(), t,
                                     base.triangles[t][k], nv));
  auto attributeSize = [&](std::size_t size, const char* what) {
    if (size != 0 && size != nv)
      throw InputError(
          fmt::format("{}: {} has {} values for {} vertices", d.who(), what, size, nv));
    return size == nv;
  };
  attributeSize(base.normals.size(), "NORMAL");
  d.uv[0] = attributeSize(base.texcoords[0].size(), "TEXCOORD_0");
  d.uv[1] = attributeSize(base.texcoords[1].size(), "TEXCOORD_1");
  d.colors = attributeSize(base.colors.size(), "COLOR_0");
  d.tangents = attributeSize(base.tangents.size(), "TANGENT");
  d.normals = scheme == SubdivisionScheme::Bilinear && base.normals.size() == nv;
  d.stride = (d.uv[0] ? 2 : 0) + (d.uv[1] ? 2 : 0) + (d.colors ? 4 : 0) + (d.tangents ? 4 : 0) +
             (d.normals ? 3 : 0);
  for (const auto& [attr, a] : base.custom) {
    if (a.components < 1 || a.components > 4 || a.values.size() != nv * std::size_t(a.components))
      throw InputError(
          fmt::format("{}: attribute {} has {} values for {} vertices of {} components", d.who(),
                      attr, a.values.size(), nv, a.components));
    d.custom.emplace_back(attr, a.components);
    d.stride += std::size_t(a.components);
  }

  // Weld by exact position: the vertex topology.
  std::vector<int> weldOf(nv, -1), fvarOf(nv, -1);
  std::vector<std::uint32_t> weldedRep, fvarRep;  // welded / fvar value -> base vertex
  std::unordered_map<PosKey, int, PosKeyHash> byPosition;
  byPosition.reserve(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const auto [it, fresh] =
        byPosition.try_emplace(keyOf(base.positions[v]), int(weldedRep.size()));
    if (fresh) weldedRep.push_back(std::uint32_t(v));
    weldOf[v] = it->second;
  }
  // Triangles with a repeated welded vertex (zero-length edges, common in strips) have no
  // area and would only confuse the refinement rules: they are dropped. OpenSubdiv takes
  // non-manifold edges and vertices itself (it tags them and refines them as creases).
  std::vector<glm::uvec3> kept;
  kept.reserve(base.triangles.size());
  for (const auto& t : base.triangles) {
    const int a = weldOf[t.x], b = weldOf[t.y], c = weldOf[t.z];
    if (a != b && b != c && a != c) kept.push_back(t);
  }
  if (kept.empty())
    throw InputError(d.who() + ": every triangle is degenerate, nothing to subdivide");
  if (kept.size() < base.triangles.size())
    ryan::warn(fmt::format("{}: {} degenerate triangle(s) dropped before subdivision", d.who(),
                           base.triangles.size() - kept.size()));
  // Only vertices the triangles use take part (glTF allows unused ones; OpenSubdiv would
  // keep them as isolated points): renumber the welded vertices in order of use.
  std::vector<int> usedWeld(weldedRep.size(), -1);
  std::vector<std::uint32_t> usedRep;
  for (const auto& t : kept)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = t[k];
      int& w = usedWeld[std::size_t(weldOf[v])];
      if (w < 0) {
        w = int(usedRep.size());
        usedRep.push_back(weldedRep[std::size_t(weldOf[v])]);
      }
      if (fvarOf[v] < 0) {
        fvarOf[v] = int(fvarRep.size());
        fvarRep.push_back(v);
      }
    }
  weldedRep = std::move(usedRep);
  d.weldedCount = weldedRep.size();

  std::vector<int> faceSizes(kept.size(), 3), faceVerts, faceValues;
  faceVerts.reserve(kept.size() * 3);
  faceValues.reserve(kept.size() * 3);
  for (const auto& t : kept)
    for (int k = 0; k < 3; ++k) {
      faceVerts.push_back(usedWeld[std::size_t(weldOf[t[k]])]);
      faceValues.push_back(fvarOf[t[k]]);
    }
  // A single face-varying channel whose values are the base vertices themselves: every
  // attribute shares the split pattern glTF already has, and one stencil table refines all.
  osd::Far::TopologyDescriptor::FVarChannel channel;
  channel.numValues = int(fvarRep.size());
  channel.valueIndices = faceValues.data();
  osd::Far::TopologyDescriptor desc;
  desc.numVertices = int(weldedRep.size());
  desc.numFaces = int(kept.size());
  desc.numVertsPerFace = faceSizes.data();
  desc.vertIndicesPerFace = faceVerts.data();
  desc.numFVarChannels = 1;
  desc.fvarChannels = &channel;

  osd::Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(osd::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  // Linear everywhere: base vertices keep their exact UVs and UV atlases do not swim
  // (docs/subdivision.md).
  sdc.SetFVarLinearInterpolation(osd::Sdc::Options::FVAR_LINEAR_ALL);

  std::unique_ptr<Refiner> refiner;
  {
    std::lock_guard lock(osdMutex());
    osdMessages().clear();
    osd::Far::SetErrorCallback(onOsdError);
    osd::Far::SetWarningCallback(onOsdWarning);
    refiner.reset(Factory::Create(desc, Factory::Options(sdcScheme(scheme), sdc)));
    if (refiner) {
      Refiner::UniformOptions uniform(level);
      uniform.fullTopologyInLastLevel = true;
      refiner->RefineUniform(uniform);
    }
    const std::string messages = osdMessages();
    osd::Far::SetErrorCallback(nullptr);
    osd::Far::SetWarningCallback(nullptr);
    if (!refiner || !messages.empty())
      throw InputError(fmt::format("{}: OpenSubdiv cannot subdivide this topology ({} scheme){}{}",
                                   d.who(), subdivisionSchemeName(scheme),
                                   messages.empty() ? "" : ": ", messages));
  }

  // The Real<float> factory: the plain StencilTableFactory downcasts its result to
  // StencilTable, which UBSan reports as an invalid downcast.
  osd::Far::StencilTableFactoryReal<float>::Options so;
  so.generateOffsets = true;
  so.generateControlVerts = false;
  so.generateIntermediateLevels = false;  // only the last level, factorised onto the base
  so.factorizeIntermediateLevels = true;
  so.maxLevel = unsigned(level);
  so.interpolationMode = osd::Far::StencilTableFactoryReal<float>::INTERPOLATE_VERTEX;
  std::unique_ptr<const osd::Far::StencilTableReal<float>> vst(
      osd::Far::StencilTableFactoryReal<float>::Create(*refiner, so));
  so.interpolationMode = osd::Far::StencilTableFactoryReal<float>::INTERPOLATE_FACE_VARYING;
  so.fvarChannel = 0;
  std::unique_ptr<const osd::Far::StencilTableReal<float>> fst(
      osd::Far::StencilTableFactoryReal<float>::Create(*refiner, so));
  if (!vst || !fst) throw RenderError(d.who() + ": OpenSubdiv built no stencil table");
  d.vertexStencils = Stencils::from(*vst, weldedRep);
  d.fvarStencils = Stencils::from(*fst, fvarRep);

  // The last level's faces, by refined vertex and by refined fvar value. Output vertices are
  // the fvar values the faces use (split where the base was split).
  const auto& last = refiner->GetLevel(level);
  const int nFvar = last.GetNumFVarValues(0);
  if (std::size_t(last.GetNumVertices()) != d.vertexStencils.count() ||
      std::size_t(nFvar) != d.fvarStencils.count())
    throw RenderError(d.who() + ": OpenSubdiv stencil and level sizes differ");
  std::vector<std::uint32_t> fvarVertex(std::size_t(nFvar), ~0u);
  for (int f = 0; f < last.GetNumFaces(); ++f) {
    const auto fv = last.GetFaceVertices(f);
    const auto fvv = last.GetFaceFVarValues(f, 0);
    for (int k = 0; k < fv.size(); ++k) fvarVertex[std::size_t(fvv[k])] = std::uint32_t(fv[k]);
  }
  std::vector<std::uint32_t> outOfFvar(std::size_t(nFvar), ~0u);
  for (int i = 0; i < nFvar; ++i)
    if (fvarVertex[std::size_t(i)] != ~0u) {
      outOfFvar[std::size_t(i)] = std::uint32_t(d.outToFvar.size());
      d.outToFvar.push_back(std::uint32_t(i));
      d.outToVertex.push_back(fvarVertex[std::size_t(i)]);
    }

  // Quads (Catmark, Bilinear) are split along the shorter diagonal of the BASE pose, once:
  // the triangle list never changes with the pose, so the BVHs refit (DESIGN.md §2).
  std::vector<glm::vec3> rest(d.vertexStencils.count());
  d.vertexStencils.apply(&base.positions[0].x, &rest[0].x, 3);
  auto emit = [&](int a, int b, int c, const osd::Far::ConstIndexArray& fv,
                  const osd::Far::ConstIndexArray& fvv) {
    d.triangles.emplace_back(outOfFvar[std::size_t(fvv[a])], outOfFvar[std::size_t(fvv[b])],
                             outOfFvar[std::size_t(fvv[c])]);
    d.vertexTriangles.emplace_back(fv[a], fv[b], fv[c]);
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
      throw RenderError(fmt::format("{}: refined face with {} vertices", d.who(), fv.size()));
    }
  }

  const std::size_t nr = d.vertexStencils.count();
  d.ringOffsets.assign(nr + 1, 0);
  for (const auto& t : d.vertexTriangles)
    for (int k = 0; k < 3; ++k) ++d.ringOffsets[t[k] + 1];
  for (std::size_t v = 0; v < nr; ++v) d.ringOffsets[v + 1] += d.ringOffsets[v];
  d.ringTriangles.resize(d.ringOffsets[nr]);
  std::vector<std::uint32_t> fill(d.ringOffsets.begin(), d.ringOffsets.end() - 1);
  for (std::size_t t = 0; t < d.vertexTriangles.size(); ++t)
    for (int k = 0; k < 3; ++k) d.ringTriangles[fill[d.vertexTriangles[t][k]]++] = std::uint32_t(t);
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
#pragma omp parallel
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

Mesh Subdivider::refine(const Mesh& posed) const {
  Mesh out;
  refine(posed, out);
  return out;
}

void Subdivider::refine(const Mesh& posed, Mesh& out) const {
  const Impl& d = *impl_;
  const std::size_t nv = d.baseVertexCount;
  auto mismatch = [&](const std::string& what) {
    return InputError(
        fmt::format("mesh '{}': {} differs from the topology it was set up for "
                    "(subdivision of mesh '{}')",
                    posed.name, what, d.name));
  };
  if (posed.positions.size() != nv) throw mismatch("the vertex count");
  if (posed.triangles.size() != d.baseTriangles.size() ||
      std::memcmp(posed.triangles.data(), d.baseTriangles.data(),
                  d.baseTriangles.size() * sizeof(glm::uvec3)) != 0)
    throw mismatch("the triangle list");
  if (d.uv[0] != (posed.texcoords[0].size() == nv) ||
      d.uv[1] != (posed.texcoords[1].size() == nv) || d.colors != (posed.colors.size() == nv) ||
      d.tangents != (posed.tangents.size() == nv) || (d.normals && posed.normals.size() != nv))
    throw mismatch("the attribute set");
  for (const auto& [attr, comps] : d.custom) {
    const auto it = posed.custom.find(attr);
    if (it == posed.custom.end() || it->second.components != comps ||
        it->second.values.size() != nv * std::size_t(comps))
      throw mismatch(fmt::format("attribute {}", attr));
  }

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

  // Positions: vertex primvars on the welded topology.
  refined.resize(d.vertexStencils.count());
  d.vertexStencils.apply(&posed.positions[0].x, &refined[0].x, 3);
  out.positions.resize(n);
  {
    const glm::vec3* src = refined.data();
    glm::vec3* dst = out.positions.data();
#pragma omp parallel for schedule(static) if (n > 8192)
    for (std::size_t i = 0; i < n; ++i) dst[i] = src[d.outToVertex[i]];
  }

  // Everything else: one packed face-varying row per base vertex.
  if (d.stride > 0) {
    rows.resize(nv * d.stride);
    std::size_t at = 0;
    auto pack = [&](const float* src, std::size_t comps) {
      for (std::size_t v = 0; v < nv; ++v)
        std::copy_n(src + v * comps, comps, &rows[v * d.stride + at]);
      at += comps;
    };
    for (int s = 0; s < 2; ++s)
      if (d.uv[s]) pack(&posed.texcoords[s][0].x, 2);
    if (d.colors) pack(&posed.colors[0].x, 4);
    if (d.tangents) pack(&posed.tangents[0].x, 4);
    if (d.normals) pack(&posed.normals[0].x, 3);
    for (const auto& [attr, comps] : d.custom)
      pack(posed.custom.at(attr).values.data(), std::size_t(comps));
    values.resize(d.fvarStencils.count() * d.stride);
    d.fvarStencils.apply(rows.data(), values.data(), d.stride);
  }
  std::size_t at = 0;
  auto unpack = [&](float* dst, std::size_t comps) {
    const float* src = values.data() + at;
#pragma omp parallel for schedule(static) if (n > 8192)
    for (std::size_t i = 0; i < n; ++i)
      std::copy_n(src + d.outToFvar[i] * d.stride, comps, dst + i * comps);
    at += comps;
  };
  for (int s = 0; s < 2; ++s) {
    out.texcoords[s].resize(d.uv[s] ? n : 0);
    if (d.uv[s]) unpack(&out.texcoords[s][0].x, 2);
  }
  out.colors.resize(d.colors ? n : 0);
  if (d.colors) unpack(&out.colors[0].x, 4);
  out.tangents.resize(d.tangents ? n : 0);
  if (d.tangents) unpack(&out.tangents[0].x, 4);

  // Normals. Catmark and Loop smooth the surface across the base's seams, so the normals are
  // recomputed from the refined points (area weighted over the welded vertices, shared by the
  // split copies). Bilinear keeps the base surface, and with it the base's shading: its
  // normals are interpolated and renormalised.
  out.normals.resize(n);
  if (d.normals) {
    unpack(&out.normals[0].x, 3);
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
  } else {
    d.smoothNormals(refined, out.normals);
  }

  // Tangents: the base's (which the loader derived from the UV set and texture transform the
  // normal map uses) interpolated, then made perpendicular to the new normal.
  for (std::size_t i = 0; i < out.tangents.size(); ++i) {
    const glm::vec3 nn = out.normals[i], t0(out.tangents[i]);
    const glm::vec3 t = t0 - nn * glm::dot(nn, t0);
    const float len = glm::length(t);
    out.tangents[i] = glm::vec4(
        (len > 1e-20f && std::isfinite(len)) ? t / len : scene_detail::anyPerpendicular(nn),
        out.tangents[i].w < 0.0f ? -1.0f : 1.0f);
  }

  for (auto it = out.custom.begin(); it != out.custom.end();)
    it = d.hasCustom(it->first) ? std::next(it) : out.custom.erase(it);
  for (const auto& [attr, comps] : d.custom) {
    CustomAttribute& a = out.custom[attr];
    a.components = comps;
    a.values.resize(n * std::size_t(comps));
    unpack(a.values.data(), std::size_t(comps));
  }
}

}  // namespace ryan
