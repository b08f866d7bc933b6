#include "ryan/subdivision.h"
#include "ryan/error.h"
#include "ryan/log.h"
#include "scene/geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

namespace ryan {
namespace {

using Key = std::tuple<float, float, float>;
Key key(const glm::vec3& p) { return {p.x, p.y, p.z}; }

// A cube [-1,1]^3 as glTF exports it: 6 faces of 4 vertices each (24, split at every edge
// for normals and UVs), 2 triangles a face. Every face's diagonal avoids the corner
// (1,1,1), so that corner has valence 3 on the welded topology.
Mesh cube() {
  Mesh m;
  m.name = "cube";
  m.node = 7;
  m.material = 3;
  m.objectId = 5;
  const std::array<glm::vec3, 6> normal = {glm::vec3(1, 0, 0), glm::vec3(-1, 0, 0),
                                           glm::vec3(0, 1, 0), glm::vec3(0, -1, 0),
                                           glm::vec3(0, 0, 1), glm::vec3(0, 0, -1)};
  for (int f = 0; f < 6; ++f) {
    const glm::vec3 n = normal[std::size_t(f)];
    // (u, v) axes with u x v = n, so the corners below run counter-clockwise seen from outside.
    glm::vec3 u = std::abs(n.x) > 0.5f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
    glm::vec3 v = glm::cross(n, u);
    const std::uint32_t b = std::uint32_t(m.positions.size());
    const std::array<glm::vec2, 4> c = {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1),
                                        glm::vec2(-1, 1)};
    for (const auto& q : c) {
      m.positions.push_back(n + q.x * u + q.y * v);
      m.normals.push_back(n);
      // A UV atlas: each face its own island, inset in a cell of a 3x2 grid (islands do
      // not touch, so every seam vertex has a different UV on each side).
      m.texcoords[0].push_back(glm::vec2((float(f % 3) + 0.1f + 0.4f * (q.x + 1)) / 3.0f,
                                         (float(f / 3) + 0.1f + 0.4f * (q.y + 1)) / 2.0f));
      m.colors.push_back(glm::vec4(0.25f, 0.5f, 0.75f, 1.0f));
    }
    // Diagonal 0-2 or 1-3, whichever does not touch (1,1,1).
    const glm::vec3 corner(1, 1, 1);
    if (m.positions[b] == corner || m.positions[b + 2] == corner) {
      m.triangles.emplace_back(b, b + 1, b + 3);
      m.triangles.emplace_back(b + 1, b + 2, b + 3);
    } else {
      m.triangles.emplace_back(b, b + 1, b + 2);
      m.triangles.emplace_back(b, b + 2, b + 3);
    }
  }
  CustomAttribute w;
  w.components = 1;
  w.values.assign(m.positions.size(), 0.625f);
  m.custom["_WEIGHT"] = w;
  return m;
}

// Welded (by exact position) topology of a triangle mesh: vertex ids and edge use counts.
struct Welded {
  std::map<Key, int> ids;
  std::map<std::pair<int, int>, int> edges;  // undirected edge -> number of triangles
  std::set<std::pair<int, int>> directed;    // to check consistent orientation
  bool orientedOnce = true;
};
Welded weld(const Mesh& m) {
  Welded w;
  std::vector<int> id(m.positions.size());
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    id[i] = w.ids.try_emplace(key(m.positions[i]), int(w.ids.size())).first->second;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = id[t[k]], b = id[t[(k + 1) % 3]];
      ++w.edges[{std::min(a, b), std::max(a, b)}];
      if (!w.directed.insert({a, b}).second) w.orientedOnce = false;
    }
  return w;
}

// Per-patch counts on a closed quad/tri mesh: one Catmark step gives V + E + F vertices,
// 2E + sum(face sizes) edges and sum(face sizes) quads.
struct Counts {
  long v, e, f, corners;
};
Counts catmarkStep(Counts c) {
  return {c.v + c.e + c.f, 2 * c.e + c.corners, c.corners, 4 * c.corners};
}

TEST(Subdivision, CatmarkCubeIsWatertightWithExactCounts) {
  const Mesh base = cube();
  for (int level = 1; level <= 2; ++level) {
    const Subdivider sub(base, level, SubdivisionScheme::Catmark);
    const Mesh r = sub.refine(base);
    EXPECT_EQ(sub.weldedVertexCount(), 8u);
    // Welded topology: V=8, E=18 (12 cube edges + 6 diagonals), F=12 triangles.
    Counts welded{8, 18, 12, 36};
    // Split (face-varying) topology: 6 independent squares of 4 vertices, 5 edges, 2 triangles.
    Counts patch{4, 5, 2, 6};
    for (int l = 0; l < level; ++l) {
      welded = catmarkStep(welded);
      patch = catmarkStep(patch);
    }
    ASSERT_EQ(long(r.positions.size()), 6 * patch.v) << "level " << level;
    EXPECT_EQ(long(r.triangles.size()), 2 * welded.f);
    const Welded w = weld(r);
    EXPECT_EQ(long(w.ids.size()), welded.v);
    for (const auto& [edge, uses] : w.edges) EXPECT_EQ(uses, 2) << "open or non-manifold edge";
    EXPECT_TRUE(w.orientedOnce) << "inconsistent triangle orientation";
    EXPECT_EQ(long(w.edges.size()), 3 * long(r.triangles.size()) / 2);
    // Euler characteristic of a sphere.
    EXPECT_EQ(long(w.ids.size()) - long(w.edges.size()) + long(r.triangles.size()), 2);
    // Duplicated positions only where UVs differ (the seams).
    std::map<Key, std::set<std::pair<float, float>>> uvsAt;
    std::map<Key, int> copies;
    for (std::size_t i = 0; i < r.positions.size(); ++i) {
      ++copies[key(r.positions[i])];
      uvsAt[key(r.positions[i])].insert({r.texcoords[0][i].x, r.texcoords[0][i].y});
    }
    for (const auto& [p, n] : copies) EXPECT_EQ(long(uvsAt[p].size()), n);
    // Inside the cube, and every refined normal points outward.
    for (std::size_t i = 0; i < r.positions.size(); ++i) {
      const glm::vec3 p = r.positions[i];
      EXPECT_LE(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), 1.0f);
      EXPECT_GT(glm::dot(r.normals[i], p), 0.0f);
      EXPECT_NEAR(glm::length(r.normals[i]), 1.0f, 1e-5f);
    }
    EXPECT_EQ(r.name, "cube");
    EXPECT_EQ(r.node, 7);
    EXPECT_EQ(r.material, 3);
    EXPECT_EQ(r.objectId, 5);
  }
}

// Catmull-Clark's vertex rule for an interior vertex of valence n:
// S' = (Q + 2R + (n - 3) S) / n, Q = mean of adjacent face centroids, R = mean of incident
// edge midpoints. At (1,1,1) (valence 3) the three faces are the triangles
// {c, c - 2e_i, c - 2e_j}.
TEST(Subdivision, CatmarkMovesTheValenceThreeCornerByTheVertexRule) {
  const Mesh base = cube();
  const glm::vec3 c(1, 1, 1);
  const std::array<glm::vec3, 3> nb = {glm::vec3(-1, 1, 1), glm::vec3(1, -1, 1),
                                       glm::vec3(1, 1, -1)};
  glm::vec3 q(0), r(0);
  for (int i = 0; i < 3; ++i) {
    q += (c + nb[std::size_t(i)] + nb[std::size_t((i + 1) % 3)]) / 3.0f / 3.0f;
    r += 0.5f * (c + nb[std::size_t(i)]) / 3.0f;
  }
  const glm::vec3 expected = (q + 2.0f * r) / 3.0f;  // (17/27)(1,1,1)
  EXPECT_NEAR(expected.x, 17.0f / 27.0f, 1e-6f);

  const Mesh r1 = Subdivider(base, 1, SubdivisionScheme::Catmark).refine(base);
  // The refined corner is the point closest to (1,1,1) along the diagonal.
  float best = 1e9f;
  glm::vec3 found(0);
  for (const auto& p : r1.positions)
    if (glm::distance(p, c) < best) {
      best = glm::distance(p, c);
      found = p;
    }
  EXPECT_NEAR(found.x, expected.x, 1e-6f);
  EXPECT_NEAR(found.y, expected.y, 1e-6f);
  EXPECT_NEAR(found.z, expected.z, 1e-6f);

  // Towards a sphere: the spread of the points' distances from the centre shrinks from the
  // base surface's (corners at sqrt(3), face centres at 1) with every level.
  auto spread = [](const Mesh& m) {
    float lo = 1e9f, hi = 0.0f;
    for (const auto& p : m.positions) {
      lo = std::min(lo, glm::length(p));
      hi = std::max(hi, glm::length(p));
    }
    return hi / lo;
  };
  float previous = std::sqrt(3.0f);
  for (int level = 1; level <= 3; ++level) {
    const float s = spread(Subdivider(base, level, SubdivisionScheme::Catmark).refine(base));
    EXPECT_LT(s, previous) << "level " << level;
    previous = s;
  }
}

Mesh tetrahedron() {
  Mesh m;
  m.name = "tet";
  m.positions = {{1, 1, 1}, {1, -1, -1}, {-1, 1, -1}, {-1, -1, 1}};
  m.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  return m;
}

TEST(Subdivision, LoopTetrahedronCounts) {
  const Mesh base = tetrahedron();
  long v = 4, e = 6, f = 4;
  for (int level = 1; level <= 3; ++level) {
    v += e;  // Loop: one new vertex per edge
    e = 2 * e + 3 * f;
    f *= 4;
    const Mesh r = Subdivider(base, level, SubdivisionScheme::Loop).refine(base);
    EXPECT_EQ(long(r.positions.size()), v) << "level " << level;
    EXPECT_EQ(long(r.triangles.size()), f) << "level " << level;
    const Welded w = weld(r);
    EXPECT_EQ(long(w.edges.size()), e);
    for (const auto& [edge, uses] : w.edges) EXPECT_EQ(uses, 2);
  }
}

// Distance from p to triangle abc's plane and whether p's barycentrics are all >= -eps.
bool onTriangle(const glm::vec3& p, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 n = glm::cross(b - a, c - a);
  const float area2 = glm::dot(n, n);
  if (std::abs(glm::dot(p - a, n)) > 1e-6f * std::sqrt(area2)) return false;
  const float u = glm::dot(glm::cross(c - b, p - b), n) / area2;
  const float v = glm::dot(glm::cross(a - c, p - c), n) / area2;
  return u >= -1e-6f && v >= -1e-6f && 1.0f - u - v >= -1e-6f;
}

TEST(Subdivision, BilinearPointsLieOnTheBaseTriangles) {
  for (const Mesh& base : {cube(), tetrahedron()}) {
    const Mesh r = Subdivider(base, 2, SubdivisionScheme::Bilinear).refine(base);
    EXPECT_GT(r.positions.size(), base.positions.size());
    for (const auto& p : r.positions) {
      bool on = false;
      for (const auto& t : base.triangles)
        on = on || onTriangle(p, base.positions[t.x], base.positions[t.y], base.positions[t.z]);
      EXPECT_TRUE(on) << p.x << " " << p.y << " " << p.z;
    }
  }
  // The bilinear cube keeps its flat, split normals: each face's own.
  const Mesh base = cube();
  const Mesh r = Subdivider(base, 1, SubdivisionScheme::Bilinear).refine(base);
  for (std::size_t i = 0; i < r.positions.size(); ++i) {
    const glm::vec3 n = r.normals[i];
    EXPECT_FLOAT_EQ(std::abs(n.x) + std::abs(n.y) + std::abs(n.z), 1.0f);
    EXPECT_FLOAT_EQ(glm::dot(n, r.positions[i]), 1.0f);  // on the face of that normal
  }
}

TEST(Subdivision, FaceVaryingUVsKeepBaseValuesAtBaseVertices) {
  const Mesh base = cube();
  for (auto scheme : {SubdivisionScheme::Catmark, SubdivisionScheme::Loop}) {
    const Mesh r = Subdivider(base, 2, scheme).refine(base);
    // Every base vertex's UV appears in the refined mesh, exactly. With FVAR_LINEAR_ALL each
    // refined UV is a bilinear blend inside its face's atlas cell.
    std::set<std::pair<float, float>> refined;
    for (const auto& uv : r.texcoords[0]) refined.insert({uv.x, uv.y});
    for (const auto& uv : base.texcoords[0]) EXPECT_TRUE(refined.count({uv.x, uv.y}));
    // Seams stay sharp: triangle UVs stay within one atlas cell (no triangle spans cells).
    for (const auto& t : r.triangles) {
      const glm::vec2 a = r.texcoords[0][t.x], b = r.texcoords[0][t.y], c = r.texcoords[0][t.z];
      const glm::vec2 centre = (a + b + c) / 3.0f;
      const glm::vec2 cell(std::floor(centre.x * 3.0f), std::floor(centre.y * 2.0f));
      for (const glm::vec2& p : {a, b, c}) {
        EXPECT_GE(p.x * 3.0f, cell.x - 1e-5f);
        EXPECT_LE(p.x * 3.0f, cell.x + 1.0f + 1e-5f);
        EXPECT_GE(p.y * 2.0f, cell.y - 1e-5f);
        EXPECT_LE(p.y * 2.0f, cell.y + 1.0f + 1e-5f);
      }
    }
  }
}

TEST(Subdivision, RefineIsAffineInvariant) {
  const Mesh base = cube();
  for (auto scheme :
       {SubdivisionScheme::Catmark, SubdivisionScheme::Loop, SubdivisionScheme::Bilinear}) {
    const Subdivider sub(base, 2, scheme);
    Mesh moved = base;
    for (auto& p : moved.positions) p += glm::vec3(1, 2, 3);
    const Mesh a = sub.refine(base);
    const Mesh b = sub.refine(moved);
    ASSERT_EQ(a.positions.size(), b.positions.size());
    EXPECT_EQ(a.triangles, b.triangles);
    for (std::size_t i = 0; i < a.positions.size(); ++i) {
      const glm::vec3 d = b.positions[i] - (a.positions[i] + glm::vec3(1, 2, 3));
      EXPECT_LT(std::max({std::abs(d.x), std::abs(d.y), std::abs(d.z)}), 1e-5f);
      EXPECT_LT(glm::distance(a.normals[i], b.normals[i]), 1e-4f);
    }
  }
}

TEST(Subdivision, ConstantAttributesStayConstant) {
  const Mesh base = cube();
  const Mesh r = Subdivider(base, 2, SubdivisionScheme::Catmark).refine(base);
  ASSERT_EQ(r.colors.size(), r.positions.size());
  ASSERT_EQ(r.custom.count("_WEIGHT"), 1u);
  const auto& w = r.custom.at("_WEIGHT");
  EXPECT_EQ(w.components, 1);
  ASSERT_EQ(w.values.size(), r.positions.size());
  for (std::size_t i = 0; i < r.positions.size(); ++i) {
    EXPECT_NEAR(w.values[i], 0.625f, 1e-6f);
    EXPECT_NEAR(r.colors[i].x, 0.25f, 1e-6f);
    EXPECT_NEAR(r.colors[i].y, 0.5f, 1e-6f);
    EXPECT_NEAR(r.colors[i].z, 0.75f, 1e-6f);
    EXPECT_NEAR(r.colors[i].w, 1.0f, 1e-6f);
  }
  EXPECT_TRUE(r.texcoords[1].empty());
  EXPECT_TRUE(r.tangents.empty());
}

// An n x n grid of quads in z = 0, each split into two triangles, with a linear attribute.
Mesh plane(int n) {
  Mesh m;
  m.name = "plane";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const glm::vec3 p(float(i) / float(n), float(j) / float(n), 0.0f);
      m.positions.push_back(p);
      m.normals.emplace_back(0, 0, 1);
      m.tangents.emplace_back(1, 0, 0, -1);
      m.texcoords[1].push_back(glm::vec2(p));
      m.custom["_RAMP"].components = 2;
      m.custom["_RAMP"].values.insert(m.custom["_RAMP"].values.end(), {p.x, 3.0f * p.y});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = std::uint32_t(j * (n + 1) + i), b = a + 1,
                          c = a + std::uint32_t(n + 1), d = c + 1;
      // Alternating diagonals: each of the 4 grid corners lies in one triangle only, the
      // topological corner that "edges and corners" keeps fixed.
      if ((i + j) % 2 == 1) {
        m.triangles.emplace_back(a, b, d);
        m.triangles.emplace_back(a, d, c);
      } else {
        m.triangles.emplace_back(a, b, c);
        m.triangles.emplace_back(b, d, c);
      }
    }
  return m;
}

TEST(Subdivision, FlatPlaneStaysFlat) {
  const Mesh base = plane(4);
  for (auto scheme :
       {SubdivisionScheme::Catmark, SubdivisionScheme::Loop, SubdivisionScheme::Bilinear}) {
    const Mesh r = Subdivider(base, 2, scheme).refine(base);
    Bounds b;
    for (std::size_t i = 0; i < r.positions.size(); ++i) {
      EXPECT_EQ(r.positions[i].z, 0.0f);
      EXPECT_EQ(r.normals[i], glm::vec3(0, 0, 1));
      EXPECT_EQ(r.tangents[i], glm::vec4(1, 0, 0, -1));
      b.extend(r.positions[i]);
      // A linear attribute is reproduced exactly up to rounding by linear fvar interpolation.
      EXPECT_NEAR(r.custom.at("_RAMP").values[2 * i], r.texcoords[1][i].x, 1e-6f);
      EXPECT_NEAR(r.custom.at("_RAMP").values[2 * i + 1], 3.0f * r.texcoords[1][i].y, 1e-6f);
    }
    // Boundary interpolation "edges and corners": the corners stay where they are ("edges
    // only" would round them off).
    EXPECT_EQ(b.min, glm::vec3(0, 0, 0));
    EXPECT_EQ(b.max, glm::vec3(1, 1, 0));
    for (const glm::vec3 corner :
         {glm::vec3(0, 0, 0), glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(1, 1, 0)})
      EXPECT_NE(std::find(r.positions.begin(), r.positions.end(), corner), r.positions.end())
          << subdivisionSchemeName(scheme);
  }
}

TEST(Subdivision, TopologyIsFixedAcrossPoses) {
  const Mesh base = cube();
  const Subdivider sub(base, 1, SubdivisionScheme::Catmark);
  Mesh posed = base;
  for (auto& p : posed.positions) p *= glm::vec3(3.0f, 0.2f, 1.0f);
  const Mesh r = sub.refine(posed);
  EXPECT_EQ(r.triangles, sub.refine(base).triangles);
  // The stretch makes the other diagonal the shorter one in some quads (triangles come in
  // pairs, one pair per refined quad): a per-pose choice would have changed the topology.
  int flips = 0;
  for (std::size_t q = 0; q + 1 < r.triangles.size(); q += 2) {
    const glm::uvec3 a = r.triangles[q], b = r.triangles[q + 1];
    std::vector<unsigned> shared, other;
    for (unsigned v : {a.x, a.y, a.z})
      (v == b.x || v == b.y || v == b.z ? shared : other).push_back(v);
    for (unsigned v : {b.x, b.y, b.z})
      if (v != a.x && v != a.y && v != a.z) other.push_back(v);
    ASSERT_EQ(shared.size(), 2u);
    ASSERT_EQ(other.size(), 2u);
    const float used = glm::distance(r.positions[shared[0]], r.positions[shared[1]]);
    const float alternative = glm::distance(r.positions[other[0]], r.positions[other[1]]);
    if (alternative < used * 0.999f) ++flips;
  }
  EXPECT_GT(flips, 0);
  EXPECT_EQ(sub.refine(posed).positions.size(), sub.refinedVertexCount());
  EXPECT_EQ(sub.refine(posed).triangles.size(), sub.refinedTriangleCount());
}

TEST(Subdivision, DegenerateTrianglesAreDroppedWithAWarning) {
  std::vector<std::string> warnings;
  setLogSink([&](LogLevel, const std::string& m) { warnings.push_back(m); });
  Mesh base = tetrahedron();
  const Mesh clean = Subdivider(base, 2, SubdivisionScheme::Loop).refine(base);
  EXPECT_TRUE(warnings.empty());
  base.triangles.push_back({0, 1, 0});
  base.positions.push_back(base.positions[2]);  // a split copy: degenerate once welded
  base.triangles.push_back({2, 4, 3});
  const Mesh r = Subdivider(base, 2, SubdivisionScheme::Loop).refine(base);
  setLogSink(nullptr);
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("'tet'"), std::string::npos);
  EXPECT_NE(warnings[0].find("2 degenerate"), std::string::npos);
  EXPECT_EQ(r.positions, clean.positions);
  EXPECT_EQ(r.triangles, clean.triangles);
}

// Catmark/Loop normals are the loader's smooth normals (scene_detail::smoothNormals) of the
// refined surface welded by position, so the split copies at a seam share one normal.
TEST(Subdivision, NormalsAreSmoothNormalsOfTheWeldedRefinedSurface) {
  Mesh base = cube();
  base.positions[0] *= 1.3f;  // break the symmetry
  for (auto scheme : {SubdivisionScheme::Catmark, SubdivisionScheme::Loop}) {
    const Mesh r = Subdivider(base, 2, scheme).refine(base);
    std::map<Key, std::uint32_t> ids;
    std::vector<glm::vec3> points;
    std::vector<std::uint32_t> id(r.positions.size());
    for (std::size_t i = 0; i < r.positions.size(); ++i) {
      const auto [it, fresh] = ids.try_emplace(key(r.positions[i]), std::uint32_t(points.size()));
      if (fresh) points.push_back(r.positions[i]);
      id[i] = it->second;
    }
    std::vector<glm::uvec3> tris;
    for (const auto& t : r.triangles) tris.emplace_back(id[t.x], id[t.y], id[t.z]);
    const auto expected = scene_detail::smoothNormals(points, tris);
    for (std::size_t i = 0; i < r.positions.size(); ++i)
      EXPECT_LT(glm::distance(r.normals[i], expected[id[i]]), 1e-5f);
  }
}

TEST(Subdivision, RefineIntoAReusedMeshEqualsAFreshOne) {
  const Mesh base = cube();
  const Subdivider sub(base, 2, SubdivisionScheme::Catmark);
  Mesh out = Subdivider(plane(3), 1, SubdivisionScheme::Loop).refine(plane(3));  // stale data
  Mesh posed = base;
  posed.positions[0] += glm::vec3(0.1f, 0.0f, 0.0f);
  posed.positions[9] += glm::vec3(0.0f, 0.3f, 0.0f);
  sub.refine(posed, out);
  const Mesh fresh = sub.refine(posed);
  EXPECT_EQ(out.positions, fresh.positions);
  EXPECT_EQ(out.normals, fresh.normals);
  EXPECT_EQ(out.triangles, fresh.triangles);
  EXPECT_EQ(out.texcoords[0], fresh.texcoords[0]);
  EXPECT_TRUE(out.texcoords[1].empty());
  EXPECT_TRUE(out.tangents.empty());
  EXPECT_EQ(out.colors, fresh.colors);
  ASSERT_EQ(out.custom.size(), 1u);
  EXPECT_EQ(out.custom.at("_WEIGHT").values, fresh.custom.at("_WEIGHT").values);
  EXPECT_EQ(out.name, "cube");
}

TEST(Subdivision, RefineSceneRefinesTheChosenMeshesAndCopiesTheRest) {
  Scene posed;
  posed.source = "scene.glb";
  posed.meshes = {cube(), tetrahedron(), plane(3)};
  posed.meshes[1].positions[0] += glm::vec3(0.0f, 0.0f, 40.0f);  // the bounds' top
  posed.nodes.resize(2);
  posed.nodes[1].name = "lamp";
  posed.materials.resize(4);
  posed.images.resize(1);
  posed.lights.resize(1);
  posed.lights[0].intensity = 7.0f;
  posed.cameras.resize(1);
  posed.cameras[0].name = "boss";
  std::vector<std::optional<Subdivider>> subdividers(2);  // shorter than the mesh list
  subdividers[0].emplace(posed.meshes[0], 1, SubdivisionScheme::Catmark);

  const Scene out = refineScene(posed, subdividers);
  ASSERT_EQ(out.meshes.size(), 3u);
  const Mesh refined = subdividers[0]->refine(posed.meshes[0]);
  EXPECT_EQ(out.meshes[0].positions, refined.positions);
  EXPECT_EQ(out.meshes[0].triangles, refined.triangles);
  EXPECT_GT(out.meshes[0].positions.size(), posed.meshes[0].positions.size());
  for (std::size_t i : {1u, 2u}) {  // no Subdivider, or past the end of the list: as they are
    EXPECT_EQ(out.meshes[i].positions, posed.meshes[i].positions);
    EXPECT_EQ(out.meshes[i].triangles, posed.meshes[i].triangles);
    EXPECT_EQ(out.meshes[i].name, posed.meshes[i].name);
  }
  EXPECT_EQ(out.source, posed.source);
  ASSERT_EQ(out.nodes.size(), 2u);
  EXPECT_EQ(out.nodes[1].name, "lamp");
  EXPECT_EQ(out.materials.size(), 4u);
  EXPECT_EQ(out.images.size(), 1u);
  ASSERT_EQ(out.lights.size(), 1u);
  EXPECT_EQ(out.lights[0].intensity, 7.0f);
  ASSERT_EQ(out.cameras.size(), 1u);
  EXPECT_EQ(out.cameras[0].name, "boss");
  Bounds expected;
  for (const Mesh& m : out.meshes)
    for (const glm::vec3& p : m.positions) expected.extend(p);
  EXPECT_EQ(out.bounds.min, expected.min);
  EXPECT_EQ(out.bounds.max, expected.max);
  EXPECT_FLOAT_EQ(out.bounds.max.z, posed.meshes[1].positions[0].z);
}

TEST(Subdivision, SchemeNamesRoundTrip) {
  for (auto s : {SubdivisionScheme::Catmark, SubdivisionScheme::Loop, SubdivisionScheme::Bilinear})
    EXPECT_EQ(subdivisionSchemeFromName(subdivisionSchemeName(s)), s);
  EXPECT_EQ(subdivisionSchemeFromName("catmark"), SubdivisionScheme::Catmark);
  EXPECT_FALSE(subdivisionSchemeFromName("Catmark").has_value());
  EXPECT_FALSE(subdivisionSchemeFromName("").has_value());
}

template <class F>
std::string inputError(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Subdivision, ErrorsNameTheMesh) {
  const Mesh base = cube();
  for (int level : {0, 5, -1}) {
    const std::string e = inputError([&] { Subdivider(base, level, SubdivisionScheme::Catmark); });
    EXPECT_NE(e.find("'cube'"), std::string::npos) << e;
    EXPECT_NE(e.find("level"), std::string::npos) << e;
  }
  Mesh flat = tetrahedron();
  flat.triangles.push_back({0, 1, 0});
  flat.triangles.push_back({2, 2, 2});
  EXPECT_NE(inputError([&] {
              Mesh none = flat;
              none.triangles.erase(none.triangles.begin(), none.triangles.begin() + 4);
              Subdivider(none, 1, SubdivisionScheme::Loop);
            }).find("'tet'"),
            std::string::npos);

  Mesh outOfRange = tetrahedron();
  outOfRange.triangles.push_back({0, 1, 9});
  EXPECT_NE(inputError([&] { Subdivider(outOfRange, 1, SubdivisionScheme::Loop); }).find("'tet'"),
            std::string::npos);

  const Subdivider sub(base, 1, SubdivisionScheme::Catmark);
  Mesh other = base;
  other.triangles.pop_back();
  EXPECT_NE(inputError([&] { sub.refine(other); }).find("'cube'"), std::string::npos);
  other = base;
  other.custom.clear();
  EXPECT_NE(inputError([&] { sub.refine(other); }).find("_WEIGHT"), std::string::npos);
}

}  // namespace
}  // namespace ryan
