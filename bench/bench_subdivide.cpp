// Subdivision cost (issue 3, "Geometry per frame"): refine() runs every frame on the posed
// mesh, the Subdivider is built once. A ~50k-triangle UV sphere (split at its UV seam and
// poles, as glTF exporters write it), level 2, on 1 and 2 threads; and the two ways
// OpenSubdiv offers to evaluate positions repeatedly (stencils versus PrimvarRefiner), the
// measurement behind the choice of stencils in src/geometry/subdivision.cpp.
#include "ryan/subdivision.h"

#include <benchmark/benchmark.h>
#include <omp.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/stencilTable.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <cmath>
#include <memory>

namespace {

using namespace ryan;
namespace osd = OpenSubdiv;

// rings x segments grid on the sphere, every row with segments + 1 vertices (the u = 0 and
// u = 1 columns coincide; the pole rows are segments + 1 copies of the pole).
Mesh uvSphere(int rings, int segments) {
  Mesh m;
  m.name = "sphere";
  const float pi = 3.14159265358979f;
  for (int j = 0; j <= rings; ++j)
    for (int i = 0; i <= segments; ++i) {
      const float u = float(i) / float(segments), v = float(j) / float(rings);
      const float theta = 2.0f * pi * u, phi = pi * v;
      // Exact pole and seam positions, so welding finds them.
      const float s = (j == 0 || j == rings) ? 0.0f : std::sin(phi);
      const float c = j == 0 ? 1.0f : j == rings ? -1.0f : std::cos(phi);
      const float ct = i == segments ? 1.0f : std::cos(theta);
      const float st = i == segments ? 0.0f : std::sin(theta);
      const glm::vec3 p(s * ct, c, s * st);
      m.positions.push_back(p);
      m.normals.push_back(p);
      m.texcoords[0].emplace_back(u, v);
    }
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < segments; ++i) {
      const auto a = std::uint32_t(j * (segments + 1) + i), b = a + 1,
                 c = a + std::uint32_t(segments + 1), d = c + 1;
      if (j != 0) m.triangles.emplace_back(a, b, c);
      if (j != rings - 1) m.triangles.emplace_back(b, d, c);
    }
  return m;
}

const Mesh& sphere() {
  static const Mesh m = uvSphere(158, 160);  // 50,240 triangles
  return m;
}

void BM_SubdividerBuild(benchmark::State& state) {
  const auto scheme = SubdivisionScheme(state.range(0));
  for (auto _ : state) {
    Subdivider sub(sphere(), 2, scheme);
    benchmark::DoNotOptimize(sub);
  }
  state.SetLabel(subdivisionSchemeName(scheme));
  state.counters["base_tris"] = double(sphere().triangles.size());
}
BENCHMARK(BM_SubdividerBuild)
    ->Arg(int(SubdivisionScheme::Catmark))
    ->Arg(int(SubdivisionScheme::Loop))
    ->Unit(benchmark::kMillisecond);

// The per-frame cost: a posed copy (moved positions) refined with every attribute.
void BM_Refine(benchmark::State& state) {
  const auto scheme = SubdivisionScheme(state.range(0));
  const int threads = int(state.range(1));
  const Subdivider sub(sphere(), 2, scheme);
  Mesh posed = sphere();
  for (auto& p : posed.positions) p = p * 1.5f + glm::vec3(0.1f, 0.2f, 0.3f);
  omp_set_num_threads(threads);
  Mesh r;  // reused, as a frame loop does
  for (auto _ : state) {
    sub.refine(posed, r);
    benchmark::DoNotOptimize(r.positions.data());
  }
  state.SetLabel(subdivisionSchemeName(scheme));
  state.counters["threads"] = threads;
  state.counters["refined_tris"] = double(sub.refinedTriangleCount());
  state.counters["refined_verts"] = double(sub.refinedVertexCount());
  state.counters["verts/s"] = benchmark::Counter(double(sub.refinedVertexCount()),
                                                 benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Refine)
    ->Args({int(SubdivisionScheme::Catmark), 1})
    ->Args({int(SubdivisionScheme::Catmark), 2})
    ->Args({int(SubdivisionScheme::Loop), 1})
    ->Args({int(SubdivisionScheme::Loop), 2})
    ->Args({int(SubdivisionScheme::Bilinear), 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// Positions only, OpenSubdiv's own evaluation, single thread: stencil table versus
// PrimvarRefiner level by level, on the same welded Catmark level-2 refiner.
struct Welded {
  std::vector<glm::vec3> points;
  std::vector<int> sizes, indices;
};
Welded weldSphere() {
  const Mesh& m = sphere();
  Welded w;
  std::vector<int> id(m.positions.size());
  const int segments = 160, rings = 158;
  // Columns 0 and `segments` coincide; each pole row is one point.
  for (std::size_t v = 0; v < m.positions.size(); ++v) {
    const int j = int(v) / (segments + 1), i = int(v) % (segments + 1);
    if (j == 0 && i > 0)
      id[v] = id[0];
    else if (j == rings && i > 0)
      id[v] = id[std::size_t(rings * (segments + 1))];
    else if (i == segments)
      id[v] = id[v - std::size_t(segments)];
    else {
      id[v] = int(w.points.size());
      w.points.push_back(m.positions[v]);
    }
  }
  for (const auto& t : m.triangles) {
    w.sizes.push_back(3);
    for (int k = 0; k < 3; ++k) w.indices.push_back(id[t[k]]);
  }
  return w;
}
std::unique_ptr<osd::Far::TopologyRefiner> catmark(const Welded& w, int level) {
  osd::Far::TopologyDescriptor d;
  d.numVertices = int(w.points.size());
  d.numFaces = int(w.sizes.size());
  d.numVertsPerFace = w.sizes.data();
  d.vertIndicesPerFace = w.indices.data();
  osd::Sdc::Options o;
  o.SetVtxBoundaryInterpolation(osd::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using F = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;
  std::unique_ptr<osd::Far::TopologyRefiner> r(
      F::Create(d, F::Options(osd::Sdc::SCHEME_CATMARK, o)));
  r->RefineUniform(osd::Far::TopologyRefiner::UniformOptions(level));
  return r;
}
struct Point {
  float x, y, z;
  void Clear() { x = y = z = 0.0f; }
  void AddWithWeight(const Point& p, float w) {
    x += w * p.x;
    y += w * p.y;
    z += w * p.z;
  }
};

void BM_OsdPositionsStencils(benchmark::State& state) {
  const Welded w = weldSphere();
  const auto r = catmark(w, 2);
  osd::Far::StencilTableFactoryReal<float>::Options so;
  so.generateIntermediateLevels = false;
  so.generateOffsets = true;
  std::unique_ptr<const osd::Far::StencilTableReal<float>> st(
      osd::Far::StencilTableFactoryReal<float>::Create(*r, so));
  std::vector<Point> in(w.points.size()), out(std::size_t(st->GetNumStencils()));
  for (std::size_t i = 0; i < w.points.size(); ++i)
    in[i] = {w.points[i].x, w.points[i].y, w.points[i].z};
  for (auto _ : state) {
    st->UpdateValues(in.data(), out.data());
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["stencils"] = st->GetNumStencils();
  state.counters["weights"] = double(st->GetWeights().size());
}

// The stencil-table part of the Subdivider's construction alone (vertex stencils, Catmark
// level 2, factorised onto the base), on an already refined topology.
void BM_OsdStencilBuild(benchmark::State& state) {
  const Welded w = weldSphere();
  const auto r = catmark(w, 2);
  osd::Far::StencilTableFactoryReal<float>::Options so;
  so.generateIntermediateLevels = false;
  so.generateOffsets = true;
  for (auto _ : state) {
    std::unique_ptr<const osd::Far::StencilTableReal<float>> st(
        osd::Far::StencilTableFactoryReal<float>::Create(*r, so));
    benchmark::DoNotOptimize(st.get());
  }
}

// Topology refiner creation and uniform refinement alone, Catmark level 2.
void BM_OsdRefinerBuild(benchmark::State& state) {
  const Welded w = weldSphere();
  for (auto _ : state) {
    const auto r = catmark(w, 2);
    benchmark::DoNotOptimize(r.get());
  }
}

void BM_OsdPositionsPrimvarRefiner(benchmark::State& state) {
  const Welded w = weldSphere();
  const auto r = catmark(w, 2);
  osd::Far::PrimvarRefiner pr(*r);
  std::vector<Point> l0(w.points.size()), l1(std::size_t(r->GetLevel(1).GetNumVertices())),
      l2(std::size_t(r->GetLevel(2).GetNumVertices()));
  for (std::size_t i = 0; i < w.points.size(); ++i)
    l0[i] = {w.points[i].x, w.points[i].y, w.points[i].z};
  Point *p0 = l0.data(), *p1 = l1.data(), *p2 = l2.data();
  for (auto _ : state) {
    pr.Interpolate(1, p0, p1);
    pr.Interpolate(2, p1, p2);
    benchmark::DoNotOptimize(l2.data());
  }
}

}  // namespace

BENCHMARK(BM_OsdRefinerBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OsdStencilBuild)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OsdPositionsStencils)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OsdPositionsPrimvarRefiner)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
