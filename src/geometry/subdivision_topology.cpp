// The base mesh's topology for OpenSubdiv: welded by exact position, degenerate and unused
// parts left out, refined uniformly (docs/subdivision.md, "glTF seams").
#include <opensubdiv/far/error.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <fmt/format.h>

#include <bit>
#include <mutex>
#include <unordered_map>

#include "geometry/subdivision_detail.h"
#include "ryan/error.h"
#include "ryan/log.h"

namespace ryan::geometry_detail {

namespace {

namespace osd = OpenSubdiv;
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

// Per base vertex, its welded vertex; `rep` gets one base vertex per welded vertex.
std::vector<int> weldByPosition(const Mesh& base, std::vector<std::uint32_t>& rep) {
  const std::size_t nv = base.positions.size();
  std::vector<int> weldOf(nv, -1);
  std::unordered_map<PosKey, int, PosKeyHash> byPosition;
  byPosition.reserve(nv);
  for (std::size_t v = 0; v < nv; ++v) {
    const auto [it, fresh] = byPosition.try_emplace(keyOf(base.positions[v]), int(rep.size()));
    if (fresh) rep.push_back(std::uint32_t(v));
    weldOf[v] = it->second;
  }
  return weldOf;
}

// Triangles with a repeated welded vertex (zero-length edges, common in strips) have no
// area and would only confuse the refinement rules: they are dropped. OpenSubdiv takes
// non-manifold edges and vertices itself (it tags them and refines them as creases).
std::vector<glm::uvec3> trianglesWithArea(const Mesh& base, const std::vector<int>& weldOf,
                                          const std::string& who) {
  std::vector<glm::uvec3> kept;
  kept.reserve(base.triangles.size());
  for (const auto& t : base.triangles) {
    const int a = weldOf[t.x], b = weldOf[t.y], c = weldOf[t.z];
    if (a != b && b != c && a != c) kept.push_back(t);
  }
  if (kept.empty()) throw InputError(who + ": every triangle is degenerate, nothing to subdivide");
  if (kept.size() < base.triangles.size())
    ryan::warn(fmt::format("{}: {} degenerate triangle(s) dropped before subdivision", who,
                           base.triangles.size() - kept.size()));
  return kept;
}

}  // namespace

WeldedBase weldBase(const Mesh& base, const std::string& who) {
  WeldedBase out;
  std::vector<std::uint32_t> weldedRep;  // every welded vertex, used or not
  const std::vector<int> weldOf = weldByPosition(base, weldedRep);
  const std::vector<glm::uvec3> kept = trianglesWithArea(base, weldOf, who);
  // Only vertices the triangles use take part (glTF allows unused ones; OpenSubdiv would
  // keep them as isolated points): renumber the welded vertices in order of use.
  std::vector<int> usedWeld(weldedRep.size(), -1), fvarOf(base.positions.size(), -1);
  out.faceVerts.reserve(kept.size() * 3);
  out.faceValues.reserve(kept.size() * 3);
  for (const auto& t : kept)
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t v = t[k];
      int& w = usedWeld[std::size_t(weldOf[v])];
      if (w < 0) {
        w = int(out.weldedRep.size());
        out.weldedRep.push_back(weldedRep[std::size_t(weldOf[v])]);
      }
      if (fvarOf[v] < 0) {
        fvarOf[v] = int(out.fvarRep.size());
        out.fvarRep.push_back(v);
      }
      out.faceVerts.push_back(w);
      out.faceValues.push_back(fvarOf[v]);
    }
  return out;
}

std::unique_ptr<Refiner> refineTopology(const WeldedBase& welded, SubdivisionScheme scheme,
                                        int level, const std::string& who) {
  // A single face-varying channel whose values are the base vertices themselves: every
  // attribute shares the split pattern glTF already has, and one stencil table refines all.
  std::vector<int> faceSizes(welded.faceCount(), 3);
  osd::Far::TopologyDescriptor::FVarChannel channel;
  channel.numValues = int(welded.fvarRep.size());
  channel.valueIndices = welded.faceValues.data();
  osd::Far::TopologyDescriptor desc;
  desc.numVertices = int(welded.weldedRep.size());
  desc.numFaces = int(welded.faceCount());
  desc.numVertsPerFace = faceSizes.data();
  desc.vertIndicesPerFace = welded.faceVerts.data();
  desc.numFVarChannels = 1;
  desc.fvarChannels = &channel;

  osd::Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(osd::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  // Linear everywhere: base vertices keep their exact UVs and UV atlases do not swim
  // (docs/subdivision.md).
  sdc.SetFVarLinearInterpolation(osd::Sdc::Options::FVAR_LINEAR_ALL);

  std::lock_guard lock(osdMutex());
  osdMessages().clear();
  osd::Far::SetErrorCallback(onOsdError);
  osd::Far::SetWarningCallback(onOsdWarning);
  std::unique_ptr<Refiner> refiner(Factory::Create(desc, Factory::Options(sdcScheme(scheme), sdc)));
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
                                 who, subdivisionSchemeName(scheme), messages.empty() ? "" : ": ",
                                 messages));
  return refiner;
}

}  // namespace ryan::geometry_detail
