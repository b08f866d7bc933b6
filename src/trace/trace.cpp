// Embree 3 wrapper: the only file of the library that includes Embree (docs/rendering.md
// "Embree").
#include "trace/trace.h"

#include <ryan/error.h>

#include <embree3/rtcore.h>
#include <pmmintrin.h>
#include <xmmintrin.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <string>
#include <thread>

namespace ryan::trace {

// Our packets are Embree's, field for field: the renderer writes them in place.
static_assert(sizeof(Ray8) == sizeof(RTCRay8) && alignof(Ray8) == alignof(RTCRay8));
static_assert(sizeof(RayHit8) == sizeof(RTCRayHit8));
static_assert(offsetof(Ray8, tfar) == offsetof(RTCRay8, tfar));
static_assert(offsetof(Ray8, flags) == offsetof(RTCRay8, flags));
static_assert(offsetof(RayHit8, ngX) == offsetof(RTCRayHit8, hit.Ng_x));
static_assert(offsetof(RayHit8, u) == offsetof(RTCRayHit8, hit.u));
static_assert(offsetof(RayHit8, primID) == offsetof(RTCRayHit8, hit.primID));
static_assert(offsetof(RayHit8, geomID) == offsetof(RTCRayHit8, hit.geomID));
static_assert(RTC_MAX_INSTANCE_LEVEL_COUNT == 1, "RayHit8 mirrors one instance level");

namespace {

// Embree reports errors through a callback; keep the message of the calling thread so the
// exception we throw says what went wrong.
thread_local std::string lastError;

void onEmbreeError(void*, RTCError code, const char* message) {
  lastError = std::string("Embree error ") + std::to_string(int(code)) + ": " +
              (message ? message : "(no message)");
}

// One device for the process, shared by every Accel (the undeformed and the deformed scene
// of a frame share its build threads). The build threads start at once, but are NOT pinned:
// set_affinity=1 also pins the calling thread, and the OpenMP render threads it spawns
// inherit that one-core mask, so 2 threads rendered no faster than 1 (docs/rendering.md).
RTCDevice device() {
  struct Holder {
    RTCDevice dev = nullptr;
    Holder() {
      dev = rtcNewDevice("start_threads=1");
      if (!dev) throw RenderError("cannot create the Embree device: " + lastError);
      rtcSetDeviceErrorFunction(dev, onEmbreeError, nullptr);
    }
    ~Holder() { rtcReleaseDevice(dev); }
  };
  static Holder holder;
  return holder.dev;
}

void check(const char* what) {
  const RTCError err = rtcGetDeviceError(device());
  if (err != RTC_ERROR_NONE)
    throw RenderError(std::string(what) + ": " +
                      (lastError.empty() ? "Embree error " + std::to_string(int(err)) : lastError));
}

double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// Per-geometry data the filter functions read (geometry user pointer).
struct GeomFilter {
  AlphaFilter::Fn alpha = nullptr;
  const void* user = nullptr;
  unsigned geomID = 0;
  float intersectCutoff = 0.0f;
  float occludeCutoff = 0.0f;
};

// Rejects candidate hits whose alpha is below the cutoff (glTF MASK; BLEND for shadows).
template <bool kOcclusion>
void alphaFilter(const RTCFilterFunctionNArguments* args) {
  const auto* f = static_cast<const GeomFilter*>(args->geometryUserPtr);
  const float cutoff = kOcclusion ? f->occludeCutoff : f->intersectCutoff;
  for (unsigned i = 0; i < args->N; ++i) {
    if (args->valid[i] != -1) continue;
    const float u = RTCHitN_u(args->hit, args->N, i);
    const float v = RTCHitN_v(args->hit, args->N, i);
    const unsigned prim = RTCHitN_primID(args->hit, args->N, i);
    if (f->alpha(f->user, f->geomID, prim, u, v) < cutoff) args->valid[i] = 0;
  }
}

RTCIntersectContext context(bool coherent) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags =
      coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  return ctx;
}

// The vertex and index buffers of a triangle geometry: the mesh's own where `options` shares
// them (docs/rendering.md "Memory"), else copies in Embree's padded buffers.
void setBuffers(RTCGeometry geom, const Mesh& mesh, const std::vector<glm::vec3>& points,
                const AccelOptions& options) {
  const std::size_t nv = points.size(), nt = mesh.triangles.size();
  if (options.sharePositions && !options.refittable && points.capacity() > nv) {
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, points.data(), 0,
                               sizeof(glm::vec3), nv);
  } else {
    void* v = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                      sizeof(glm::vec3), nv);
    check("allocating an Embree vertex buffer");
    std::memcpy(v, points.data(), nv * sizeof(glm::vec3));
  }
  if (options.shareIndices) {
    rtcSetSharedGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                               mesh.triangles.data(), 0, sizeof(glm::uvec3), nt);
  } else {
    void* idx = rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                        sizeof(glm::uvec3), nt);
    check("allocating an Embree index buffer");
    std::memcpy(idx, mesh.triangles.data(), nt * sizeof(glm::uvec3));
  }
  check("setting Embree buffers");
}

Bounds boundsOf(std::span<const glm::vec3> p) {
  Bounds b;
  for (const auto& v : p) b.extend(v);
  return b;
}

}  // namespace

struct Accel::Impl {
  RTCScene scene = nullptr;
  AccelOptions options;
  std::vector<GeomFilter> filters;  // per mesh; stable: geometry user pointers into it
  std::vector<Bounds> geomBounds;
  std::vector<std::size_t> vertexCounts;
  Bounds bounds;
  std::size_t triangles = 0;
  double buildMs = 0.0;
  int refits = 0;
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
  }
};

Accel::Accel(const Scene& scene, const AccelOptions& options, AlphaFilter alpha)
    : impl_(std::make_unique<Impl>()) {
  build(scene, {}, options, std::move(alpha));
}

Accel::Accel(const Scene& scene, std::span<const std::vector<glm::vec3>> positions,
             const AccelOptions& options, AlphaFilter alpha)
    : impl_(std::make_unique<Impl>()) {
  build(scene, positions, options, std::move(alpha));
}

void Accel::build(const Scene& scene, std::span<const std::vector<glm::vec3>> positions,
                  const AccelOptions& options, AlphaFilter alpha) {
  auto& im = *impl_;
  im.options = options;
  const RTCDevice dev = device();
  const auto t0 = std::chrono::steady_clock::now();
  lastError.clear();

  im.scene = rtcNewScene(dev);
  check("creating the Embree scene");
  const RTCBuildQuality quality = options.quality == BuildQuality::High  ? RTC_BUILD_QUALITY_HIGH
                                  : options.quality == BuildQuality::Low ? RTC_BUILD_QUALITY_LOW
                                                                         : RTC_BUILD_QUALITY_MEDIUM;
  if (options.refittable) {
    rtcSetSceneFlags(im.scene, RTC_SCENE_FLAG_DYNAMIC);
    rtcSetSceneBuildQuality(im.scene, RTC_BUILD_QUALITY_LOW);
  } else {
    rtcSetSceneBuildQuality(im.scene, quality);
  }

  const std::size_t n = scene.meshes.size();
  im.filters.resize(n);
  im.geomBounds.resize(n);
  im.vertexCounts.resize(n);
  for (std::size_t g = 0; g < n; ++g) {
    const Mesh& mesh = scene.meshes[g];
    im.vertexCounts[g] = mesh.positions.size();
    const std::vector<glm::vec3>* points = &mesh.positions;
    if (g < positions.size() && !positions[g].empty()) {
      if (positions[g].size() != mesh.positions.size())
        throw RenderError(fmt::format("mesh '{}': {} deformed positions for {} vertices", mesh.name,
                                      positions[g].size(), mesh.positions.size()));
      points = &positions[g];
    }
    if (!hasGeometry(mesh)) continue;
    for (const auto& tri : mesh.triangles)
      if (std::max({tri.x, tri.y, tri.z}) >= mesh.positions.size())
        throw InputError(fmt::format("{}: mesh '{}' has a triangle index out of range",
                                     scene.source.string(), mesh.name));

    RTCGeometry geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
    setBuffers(geom, mesh, *points, options);
    rtcSetGeometryBuildQuality(geom, options.refittable ? RTC_BUILD_QUALITY_REFIT : quality);

    GeomFilter& f = im.filters[g];
    f.alpha = alpha.alpha;
    f.user = alpha.user;
    f.geomID = unsigned(g);
    f.intersectCutoff = g < alpha.intersectCutoff.size() ? alpha.intersectCutoff[g] : 0.0f;
    f.occludeCutoff = g < alpha.occludeCutoff.size() ? alpha.occludeCutoff[g] : 0.0f;
    if (f.alpha && (f.intersectCutoff > 0.0f || f.occludeCutoff > 0.0f)) {
      rtcSetGeometryUserData(geom, &f);
      if (f.intersectCutoff > 0.0f) rtcSetGeometryIntersectFilterFunction(geom, alphaFilter<false>);
      if (f.occludeCutoff > 0.0f) rtcSetGeometryOccludedFilterFunction(geom, alphaFilter<true>);
    }
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(im.scene, geom, unsigned(g));  // geomID == mesh index
    rtcReleaseGeometry(geom);
    check("creating an Embree triangle geometry");

    im.geomBounds[g] = boundsOf(*points);
    im.bounds.extend(im.geomBounds[g]);
    im.triangles += mesh.triangles.size();
  }
  rtcCommitScene(im.scene);
  check("building the BVH");
  im.buildMs = msSince(t0);
}

Accel::~Accel() = default;

void Accel::updateVertices(unsigned geom, std::span<const glm::vec3> positions) {
  auto& im = *impl_;
  if (!im.options.refittable) throw RenderError("updateVertices on a scene built without refit");
  if (geom >= im.vertexCounts.size() || positions.size() != im.vertexCounts[geom])
    throw RenderError(fmt::format("updateVertices: geometry {} expects {} vertices, got {}", geom,
                                  geom < im.vertexCounts.size() ? im.vertexCounts[geom] : 0,
                                  positions.size()));
  RTCGeometry g = rtcGetGeometry(im.scene, geom);
  if (!g) return;  // an empty mesh has no geometry
  auto* v = static_cast<glm::vec3*>(rtcGetGeometryBufferData(g, RTC_BUFFER_TYPE_VERTEX, 0));
  std::memcpy(v, positions.data(), positions.size() * sizeof(glm::vec3));
  rtcUpdateGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0);
  rtcCommitGeometry(g);
  im.geomBounds[geom] = boundsOf(positions);
  check("updating vertices");
}

void Accel::commit() {
  auto& im = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  rtcCommitScene(im.scene);
  check("refitting the BVH");
  im.bounds = Bounds{};
  for (const auto& b : im.geomBounds) im.bounds.extend(b);
  im.buildMs = msSince(t0);
  ++im.refits;
}

double Accel::buildMs() const { return impl_->buildMs; }
int Accel::refits() const { return impl_->refits; }
std::size_t Accel::triangles() const { return impl_->triangles; }
const Bounds& Accel::bounds() const { return impl_->bounds; }

bool Accel::intersect1(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar,
                       Hit& hit) const {
  RTCIntersectContext ctx = context(true);
  RTCRayHit rh;
  rh.ray.org_x = org.x, rh.ray.org_y = org.y, rh.ray.org_z = org.z, rh.ray.tnear = tnear;
  rh.ray.dir_x = dir.x, rh.ray.dir_y = dir.y, rh.ray.dir_z = dir.z, rh.ray.time = 0.0f;
  rh.ray.tfar = tfar, rh.ray.mask = 0xFFFFFFFFu, rh.ray.id = 0, rh.ray.flags = 0;
  rh.hit.geomID = rh.hit.primID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &rh);
  hit.geomID = rh.hit.geomID;
  hit.primID = rh.hit.primID;
  hit.t = hit.valid() ? rh.ray.tfar : kInfinity;
  hit.u = rh.hit.u;
  hit.v = rh.hit.v;
  return hit.valid();
}

bool Accel::occluded1(const glm::vec3& org, const glm::vec3& dir, float tnear, float tfar) const {
  RTCIntersectContext ctx = context(true);
  RTCRay r;
  r.org_x = org.x, r.org_y = org.y, r.org_z = org.z, r.tnear = tnear;
  r.dir_x = dir.x, r.dir_y = dir.y, r.dir_z = dir.z, r.time = 0.0f;
  r.tfar = tfar, r.mask = 0xFFFFFFFFu, r.id = 0, r.flags = 0;
  rtcOccluded1(impl_->scene, &ctx, &r);
  return r.tfar < 0.0f;
}

void Accel::intersect8(const Valid8& valid, RayHit8& rays, bool coherent) const {
  RTCIntersectContext ctx = context(coherent);
  rtcIntersect8(valid.lane, impl_->scene, &ctx, reinterpret_cast<RTCRayHit8*>(&rays));
}

void Accel::occluded8(const Valid8& valid, Ray8& rays, bool coherent) const {
  RTCIntersectContext ctx = context(coherent);
  rtcOccluded8(valid.lane, impl_->scene, &ctx, reinterpret_cast<RTCRay8*>(&rays));
}

void setFlushToZero() {
  _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
  _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
}

float rayEpsilon(const Bounds& sceneBounds, const glm::vec3& p, float t) {
  // Float rounding of a point is ~6e-8 of its magnitude; 1e-5 leaves a wide margin for the
  // hit computation while staying far below any modelled feature.
  const glm::vec3 e = sceneBounds.empty() ? glm::vec3(0.0f) : sceneBounds.extent();
  const float scene = std::max({e.x, e.y, e.z});
  const float mag = std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  return 1e-5f * (mag + (std::isfinite(t) ? t : 0.0f)) + 1e-6f * scene + 1e-7f;
}

BaselineResult baselineTrace(const Accel& accel, const std::vector<Light>& lights,
                             std::size_t packetCount, MakePacketFn makePacket, const void* user,
                             int threads, bool shadows) {
  if (threads <= 0) threads = int(std::max(1u, std::thread::hardware_concurrency()));
  std::atomic<std::size_t> next{0};
  std::atomic<std::uint64_t> primary{0}, shadow{0};
  const Bounds& sceneBounds = accel.bounds();

  auto worker = [&] {
    setFlushToZero();
    std::uint64_t nPrimary = 0, nShadow = 0;
    RayHit8 rh;
    Valid8 valid;
    Ray8 sr;
    Valid8 sv;
    glm::vec3 p[8], n[8];
    for (std::size_t i; (i = next.fetch_add(1, std::memory_order_relaxed)) < packetCount;) {
      makePacket(user, i, rh.ray, valid);
      rh.clearHit();
      accel.intersect8(valid, rh, true);
      nPrimary += unsigned(valid.count());
      if (!shadows) continue;
      for (int k = 0; k < 8; ++k) {
        if (!valid.lane[k] || !rh.hit(k)) continue;
        const glm::vec3 d(rh.ray.dirX[k], rh.ray.dirY[k], rh.ray.dirZ[k]);
        p[k] = glm::vec3(rh.ray.orgX[k], rh.ray.orgY[k], rh.ray.orgZ[k]) + rh.ray.tfar[k] * d;
        n[k] = glm::normalize(glm::vec3(rh.ngX[k], rh.ngY[k], rh.ngZ[k]));
        if (glm::dot(n[k], d) > 0.0f) n[k] = -n[k];  // the side the ray came from
      }
      for (const Light& light : lights) {
        for (int k = 0; k < 8; ++k) {
          sv.lane[k] = 0;
          if (!valid.lane[k] || !rh.hit(k)) continue;
          glm::vec3 l = -light.direction;
          float dist = kInfinity;
          if (light.type != LightType::Directional) {
            l = light.position - p[k];
            dist = glm::length(l);
            l /= dist;
          }
          if (glm::dot(n[k], l) <= 0.0f) continue;
          const float eps = rayEpsilon(sceneBounds, p[k], rh.ray.tfar[k]);
          sr.set(k, p[k] + eps * n[k], glm::normalize(l), 0.0f, dist - eps);
          sv.lane[k] = -1;
        }
        const int count = sv.count();
        if (count == 0) continue;
        accel.occluded8(sv, sr, true);
        nShadow += unsigned(count);
      }
    }
    primary += nPrimary;
    shadow += nShadow;
  };

  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  BaselineResult r;
  r.seconds = msSince(t0) * 1e-3;
  r.primaryRays = primary;
  r.shadowRays = shadow;
  return r;
}

}  // namespace ryan::trace
