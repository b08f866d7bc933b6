// The Embree wrapper (docs/rendering.md "Embree"): every Embree call of the library
// lives in src/trace/. Nothing here exposes an RTC* type; the packet structs below mirror
// Embree's RTCRayHit8 / RTCRay8 field for field (trace.cpp static_asserts the layout), so
// the renderer fills them in place and no copy is made per packet.
#pragma once

#include <ryan/scene.h>

#include <glm/glm.hpp>

#include <cstdint>
#include <limits>
#include <memory>
#include <span>
#include <vector>

namespace ryan::trace {

inline constexpr unsigned kInvalidId = 0xFFFFFFFFu;  // RTC_INVALID_GEOMETRY_ID
inline constexpr float kInfinity = std::numeric_limits<float>::infinity();

// Eight rays, structure of arrays (RTCRay8).
struct alignas(32) Ray8 {
  float orgX[8], orgY[8], orgZ[8], tnear[8];
  float dirX[8], dirY[8], dirZ[8], time[8];
  float tfar[8];  // after occluded8: -inf where the ray is occluded
  unsigned mask[8], id[8], flags[8];

  // Lane i from an origin, a direction, and the interval [tnear, tfar].
  void set(int i, const glm::vec3& o, const glm::vec3& d, float t0, float t1) {
    orgX[i] = o.x, orgY[i] = o.y, orgZ[i] = o.z, tnear[i] = t0;
    dirX[i] = d.x, dirY[i] = d.y, dirZ[i] = d.z, time[i] = 0.0f;
    tfar[i] = t1, mask[i] = 0xFFFFFFFFu, id[i] = unsigned(i), flags[i] = 0;
  }
  bool occluded(int i) const { return tfar[i] < 0.0f; }
};

// Eight rays and their nearest hits (RTCRayHit8). u, v: barycentric weights of the
// triangle's second and third vertex; the point is (1-u-v) v0 + u v1 + v v2.
struct alignas(32) RayHit8 {
  Ray8 ray;
  float ngX[8], ngY[8], ngZ[8];  // Embree's unnormalised geometric normal (unused by us)
  float u[8], v[8];
  unsigned primID[8], geomID[8], instID[8];

  void clearHit() {
    for (int i = 0; i < 8; ++i) geomID[i] = primID[i] = instID[i] = kInvalidId;
  }
  bool hit(int i) const { return geomID[i] != kInvalidId; }
};

// A single ray's nearest hit.
struct Hit {
  unsigned geomID = kInvalidId;  // == index of the ryan::Mesh
  unsigned primID = kInvalidId;  // == index into Mesh::triangles
  float t = kInfinity;
  float u = 0.0f, v = 0.0f;
  bool valid() const { return geomID != kInvalidId; }
};

// Valid mask of a packet: -1 active lane, 0 inactive (Embree's convention).
struct alignas(32) Valid8 {
  int lane[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  int count() const {
    int n = 0;
    for (int v : lane) n += v != 0;
    return n;
  }
};

enum class BuildQuality { Low, Medium, High };

struct AccelOptions {
  // MEDIUM by default: on 2 M triangles HIGH (spatial splits) took 2.5x the build time for
  // no measurable gain in trace speed (docs/rendering.md "Speed").
  BuildQuality quality = BuildQuality::Medium;
  // A dynamic scene with refit geometries: updateVertices() + commit() refit the BVH in
  // place instead of rebuilding (the deformed scene of a frame sequence, docs/rendering.md
  // "Per-frame geometry").
  bool refittable = false;
  // The Scene outlives the Accel and its meshes' triangle lists never change: Embree reads
  // them in place (a shared buffer) instead of a copy (docs/rendering.md "Memory").
  bool shareIndices = false;
  // Likewise the positions (the mesh's own, or the deformed ones given to the constructor,
  // which must then outlive the Accel unchanged), where the scene is not refittable (refits
  // write the vertex buffer) and the vector has capacity for one vertex more than it holds
  // (Embree's 16-byte loads read 4 bytes past the last vertex); otherwise they are copied.
  bool sharePositions = false;
};

// Alpha testing in Embree filter functions. The tracer knows nothing of materials: the
// caller gives, per geometry, the cutoff below which a hit is ignored (<= 0: no filter) for
// nearest-hit queries and for occlusion queries, and a plain function (no std::function:
// it runs inside traversal) that returns the alpha at a hit.
struct AlphaFilter {
  using Fn = float (*)(const void* user, unsigned geomID, unsigned primID, float u, float v);
  Fn alpha = nullptr;
  const void* user = nullptr;
  std::vector<float> intersectCutoff;  // per mesh, or empty: none
  std::vector<float> occludeCutoff;    // per mesh, or empty: none
};

// Whether a mesh becomes an Embree geometry: one without triangles or positions has none
// (it is never hit, and refits skip it).
inline bool hasGeometry(const Mesh& mesh) {
  return !mesh.triangles.empty() && !mesh.positions.empty();
}

// One Embree scene: one triangle geometry per ryan::Mesh, geomID == mesh index. Vertices and
// indices are copied into Embree's buffers unless AccelOptions shares them; without sharing
// `scene` need not outlive the Accel.
class Accel {
 public:
  // Builds the BVH (timed: buildMs()). Throws InputError for a triangle whose index is out
  // of range, RenderError for an Embree failure.
  Accel(const Scene& scene, const AccelOptions& options = {}, AlphaFilter alpha = {});
  // The same topology with other vertex positions (the deformed scene of a frame):
  // positions[g], where present and non-empty, replaces mesh g's (same count, else
  // RenderError); the others keep the mesh's own.
  Accel(const Scene& scene, std::span<const std::vector<glm::vec3>> positions,
        const AccelOptions& options, AlphaFilter alpha = {});
  ~Accel();
  Accel(const Accel&) = delete;
  Accel& operator=(const Accel&) = delete;

  // Replaces the vertex positions of geometry `geom` (same count); takes effect at commit().
  // Requires options.refittable; throws RenderError otherwise or on a count mismatch.
  void updateVertices(unsigned geom, std::span<const glm::vec3> positions);
  // Refits (refittable scenes) the BVH over the updated vertices; timed into buildMs().
  void commit();

  double buildMs() const;  // of the last build or commit
  int refits() const;      // commit() calls since the build (refittable scenes refit there)
  std::size_t triangles() const;
  const Bounds& bounds() const;  // of the vertices as last committed

  // Coherent: Embree's RTC_INTERSECT_CONTEXT_FLAG_COHERENT (camera rays, shadow rays of
  // adjacent hits towards one light).
  bool intersect1(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar,
                  Hit& hit) const;
  bool occluded1(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar) const;
  // Nearest hits of the valid lanes; call rays.clearHit() first.
  void intersect8(const Valid8& valid, RayHit8& rays, bool coherent = true) const;
  // Sets tfar = -inf on the valid lanes that are occluded.
  void occluded8(const Valid8& valid, Ray8& rays, bool coherent = true) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  void build(const Scene& scene, std::span<const std::vector<glm::vec3>> positions,
             const AccelOptions& options, AlphaFilter alpha);
};

// The bare-Embree baseline of bench/bench_trace.cpp: traces `packetCount` primary packets
// made by `makePacket` with rtcIntersect8 and, from every hit, one shadow ray per light with
// rtcOccluded8 (the renderer's offsets), no shading; std::threads take packets from an
// atomic counter (dynamic scheduling, like the renderer's OpenMP tiles). Lives
// here so bench/ never includes Embree.
struct BaselineResult {
  std::uint64_t primaryRays = 0;
  std::uint64_t shadowRays = 0;
  double seconds = 0.0;
};
using MakePacketFn = void (*)(const void* user, std::size_t index, Ray8& rays, Valid8& valid);
BaselineResult baselineTrace(const Accel& accel, const std::vector<Light>& lights,
                             std::size_t packetCount, MakePacketFn makePacket, const void* user,
                             int threads, bool shadows = true);

// Flush-to-zero and denormals-are-zero for the calling thread (Embree's advice for every
// render thread).
void setFlushToZero();

// The shadow-ray origin offset at a hit at distance t from the ray origin at point p: a
// small multiple of the float precision of |p|, t and the scene size (docs/rendering.md).
float rayEpsilon(const Bounds& sceneBounds, const glm::vec3& p, float t);

}  // namespace ryan::trace
