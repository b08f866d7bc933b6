// End-to-end runs of the non-linear projection through the ryanrender binary (issue 3,
// "Tests that prove the model"): a full-weight lackey seen through the boss is the lackey's
// own view; zero weight is the linear view; the deformed-scene export reloads; bad lackey
// input is an error with the shot's line and key.
#include "support/image_compare.h"

#include <ryan/scene.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/cli.h"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

using ryan::test::q;
using ryan::test::quote;
using ryan::test::runCli;
using ryan::test::RunResult;
using ryan::test::scratch;

fs::path sceneDir() { return fs::path(RYAN_SOURCE_DIR) / "scenes/projection"; }
fs::path sceneFile() { return sceneDir() / "projection.glb"; }

// A shot on the projection scene: the boss from BossCam, then `projection` (YAML lines).
fs::path writeShot(const fs::path& dir, const std::string& name, const std::string& projection) {
  const fs::path file = dir / (name + ".yaml");
  std::ofstream(file) << "scene: " << sceneFile().string() << "\nshot: " << name
                      << "\nrender:\n  resolution: [160, 90]\n  samples: 4\n"
                      << "camera: {node: BossCam}\n"
                      << projection;
  return file;
}

// Renders `shot` with `--view view` into dir/<tag>/ and returns the EXR.
fs::path render(const fs::path& shot, const std::string& view, const fs::path& dir,
                const std::string& tag, const std::string& extra = "") {
  const fs::path out = dir / tag;
  RunResult r =
      runCli(q(shot) + " -o " + q(out) + " --format exr --view " + quote(view) + " -q " + extra);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  const fs::path exr = out / (shot.stem().string() + ".0001.exr");
  EXPECT_TRUE(fs::exists(exr)) << r.output;
  return exr;
}

glm::dmat4 matrixFromJson(const nlohmann::json& a) {
  glm::dmat4 m(1.0);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) m[c][r] = a.at(std::size_t(c * 4 + r)).get<double>();
  return m;
}

glm::dvec3 dehom(const glm::dmat4& s, const glm::vec3& p) {
  const glm::dvec4 h = s * glm::dvec4(glm::dvec3(p), 1.0);
  return glm::dvec3(h) / h.w;
}

}  // namespace

// (1) One lackey, weight 1 everywhere, illumination virtual: through the boss every point sits
// where the lackey sees it and is shaded from the lackey's eye, so the boss render is the
// lackey's render. Measured: max error 4.9e-4 on 0.3% of the pixels, the rest exact. Not zero
// because a deformed hit reuses its barycentrics on the undeformed triangle, and the lackey
// transform is projective (barycentrics are not preserved, only planes), so the shading point,
// normal and shadow-ray origin move by a hair; the EXR's half floats round that to one ulp.
TEST(Projection, FullWeightLackeyIsTheLackeyView) {
  const fs::path dir = scratch();
  const fs::path shot = sceneDir() / "full.yaml";
  const fs::path boss = render(shot, "boss", dir, "boss");
  const fs::path lackey = render(shot, "lackey:side", dir, "lackey");
  const fs::path linear = render(shot, "linear", dir, "linear");

  auto same = ryan::test::compareImages(boss.string(), lackey.string(), 2e-3f, 0.0f,
                                        (dir / "diff-lackey.exr").string());
  EXPECT_TRUE(same.pass) << same.summary();
  EXPECT_LT(same.maxError, 2e-3) << same.summary();
  // And the test can fail: the lackey's view is far from the boss's own.
  auto differs = ryan::test::compareImages(boss.string(), linear.string(), 0.05f, 5.0f, "");
  EXPECT_FALSE(differs.pass) << "boss render looks like the linear view: " << differs.summary();
  EXPECT_GT(differs.failedPercent, 20.0) << differs.summary();
}

// (2) Every weight 0 (gain 0): P' = P, and the deformed scene is the undeformed one: exact.
TEST(Projection, ZeroWeightIsTheLinearView) {
  const fs::path dir = scratch();
  const fs::path shot = writeShot(dir, "zero",
                                  "illumination: virtual\n"
                                  "lackeys:\n"
                                  "  - name: side\n"
                                  "    node: SideCam\n"
                                  "    weights: {gain: 0}\n");
  const fs::path boss = render(shot, "boss", dir, "boss");
  const fs::path linear = render(shot, "linear", dir, "linear");
  auto same = ryan::test::compareImages(boss.string(), linear.string(), 0.0f, 0.0f,
                                        (dir / "diff.exr").string());
  EXPECT_TRUE(same.pass) << same.summary();
  EXPECT_EQ(same.maxError, 0.0) << same.summary();
}

// --export-deformed: a .glb per frame that reloads with POSITION = P', _POSITION_UNDEFORMED = P
// and _WEIGHT_SIDE = 1; with weight 1, dehom(S_b P') == dehom(S_side P) (docs/projection-model.md
// "Spaces and matrices"), using the S matrices that --stats reports.
TEST(Projection, ExportDeformedReloadsWithItsAttributes) {
  const fs::path dir = scratch();
  RunResult r = runCli(q(sceneDir() / "full.yaml") + " -o " + q(dir / "out") +
                       " --format png --spp 1 -q --export-deformed " + q(dir / "deformed") +
                       " --stats " + q(dir / "stats.json"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const fs::path glb = dir / "deformed" / "full.0001.glb";
  ASSERT_TRUE(fs::exists(glb)) << r.output;

  const nlohmann::json stats = nlohmann::json::parse(std::ifstream(dir / "stats.json"));
  const auto& cams = stats["frames"][0]["cameras"];
  ASSERT_EQ(cams.size(), 2u);
  EXPECT_EQ(cams[0]["name"], "boss");
  EXPECT_EQ(cams[1]["name"], "side");
  EXPECT_FALSE(cams[0].contains("A"));
  ASSERT_TRUE(cams[1].contains("A"));
  const glm::dmat4 sBoss = matrixFromJson(cams[0]["S"]);
  const glm::dmat4 sSide = matrixFromJson(cams[1]["S"]);
  // A = S_b^-1 S_i (Con = identity).
  const glm::dmat4 a = matrixFromJson(cams[1]["A"]);
  const glm::dmat4 expectA = glm::inverse(sBoss) * sSide;
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) EXPECT_NEAR(a[c][k], expectA[c][k], 1e-4 * (1 + std::abs(a[c][k])));

  const ryan::Scene original = ryan::loadScene(sceneFile());
  const ryan::Scene exported = ryan::loadScene(glb);
  ASSERT_EQ(exported.meshes.size(), original.meshes.size());
  std::size_t checked = 0;
  for (std::size_t i = 0; i < original.meshes.size(); ++i) {
    const ryan::Mesh& o = original.meshes[i];
    const ryan::Mesh& e = exported.meshes[i];
    EXPECT_EQ(e.name, o.name);
    ASSERT_EQ(e.positions.size(), o.positions.size()) << o.name;
    EXPECT_EQ(e.triangles, o.triangles) << o.name;
    ASSERT_TRUE(e.custom.count("_POSITION_UNDEFORMED")) << o.name;
    ASSERT_TRUE(e.custom.count("_WEIGHT_SIDE")) << o.name;
    const auto& undeformed = e.custom.at("_POSITION_UNDEFORMED");
    const auto& weight = e.custom.at("_WEIGHT_SIDE");
    ASSERT_EQ(undeformed.components, 3);
    ASSERT_EQ(weight.components, 1);
    ASSERT_EQ(undeformed.values.size(), 3 * o.positions.size());
    ASSERT_EQ(weight.values.size(), o.positions.size());
    double moved = 0;
    for (std::size_t v = 0; v < o.positions.size(); ++v) {
      const glm::vec3 p(undeformed.values[3 * v], undeformed.values[3 * v + 1],
                        undeformed.values[3 * v + 2]);
      EXPECT_EQ(p, o.positions[v]) << o.name << " vertex " << v;
      EXPECT_EQ(weight.values[v], 1.0f) << o.name << " vertex " << v;
      const glm::dvec3 throughBoss = dehom(sBoss, e.positions[v]);
      const glm::dvec3 throughLackey = dehom(sSide, o.positions[v]);
      EXPECT_NEAR(throughBoss.x, throughLackey.x, 1e-4) << o.name << " vertex " << v;
      EXPECT_NEAR(throughBoss.y, throughLackey.y, 1e-4) << o.name << " vertex " << v;
      EXPECT_NEAR(throughBoss.z, throughLackey.z, 1e-4) << o.name << " vertex " << v;
      moved = std::max(moved, double(glm::length(e.positions[v] - o.positions[v])));
      ++checked;
    }
    EXPECT_GT(moved, 0.1) << o.name << " did not move";
  }
  EXPECT_EQ(checked, original.vertexCount());
}

// Names the shot gives that the scene does not have: exit 2, the shot's line and key.
TEST(Projection, BadLackeyInputIsAnErrorWithLineAndKey) {
  const fs::path dir = scratch();
  struct Case {
    std::string name, yaml, key, message;
  };
  const std::vector<Case> cases = {
      {"select",
       "lackeys:\n  - name: side\n    node: SideCam\n    weights:\n      select: [Tabel]\n",
       "lackeys[0].weights.select", "'Tabel' matches no mesh node in projection.glb (mesh nodes: "},
      {"camera", "lackeys:\n  - name: side\n    node: SideKam\n", "lackeys[0].node",
       "no camera node named 'SideKam'"},
      {"painted",
       "lackeys:\n  - name: side\n    node: SideCam\n    weights:\n      select: [Table]\n"
       "      painted: _WEIGHT_PAINT\n",
       "lackeys[0].weights.painted", "'_WEIGHT_PAINT'"},
      {"objects",
       "lackeys:\n  - name: side\n    node: SideCam\nconstraints:\n  - objects: [Piller]\n"
       "    from: {node: PillarTarget}\n    to: {node: PillarTarget}\n",
       "constraints[0].objects", "'Piller' matches no mesh node in projection.glb (mesh nodes: "},
      {"frame",
       "lackeys:\n  - name: side\n    node: SideCam\nconstraints:\n  - objects: [Pillar]\n"
       "    from: {node: PillarTarget}\n    to: {node: NoSuchNode}\n",
       "constraints[0].to", "no node named 'NoSuchNode'"},
      {"subdivision",
       "lackeys:\n  - name: side\n    node: SideCam\nsubdivision:\n  - nodes: [Flor]\n"
       "    level: 1\n",
       "subdivision[0].nodes", "'Flor' matches no mesh node in projection.glb (mesh nodes: "},
  };
  for (const auto& c : cases) {
    const fs::path shot = writeShot(dir, c.name, c.yaml);
    RunResult r = runCli(q(shot) + " -o " + q(dir / "out") + " -q");
    EXPECT_EQ(r.exitCode, 2) << c.name << ": " << r.output;
    EXPECT_THAT(r.output, HasSubstr(shot.string() + ":")) << c.name;
    EXPECT_THAT(r.output, HasSubstr("key '" + c.key)) << c.name;
    EXPECT_THAT(r.output, HasSubstr(c.message)) << c.name;
    EXPECT_FALSE(fs::exists(dir / "out" / (c.name + ".0001.exr"))) << c.name;
  }

  // An unknown lackey in --view: exit 2 with the lackeys the shot has.
  RunResult r =
      runCli(q(sceneDir() / "full.yaml") + " -o " + q(dir / "out") + " -q --view lackey:sid");
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("--view: no lackey named 'sid'"));
  EXPECT_THAT(r.output, HasSubstr("'side'"));
  RunResult bad = runCli(q(sceneDir() / "full.yaml") + " -o " + q(dir / "out") + " -q --view top");
  EXPECT_EQ(bad.exitCode, 2) << bad.output;
  EXPECT_THAT(
      bad.output,
      HasSubstr("expected boss, weights, linear, overview, overview:weights or lackey:NAME"));
}

// --view lackey:NAME renders the lackey over the whole image: its filmbox is reset, so a
// lackey with a small filmbox gives the same image as the same lackey with the default one
// (docs/views.md), and that image is not the boss's.
TEST(Projection, LackeyViewResetsTheFilmbox) {
  const fs::path dir = scratch();
  const fs::path boxed = writeShot(dir, "boxed",
                                   "lackeys:\n  - name: close\n    node: CloseCam\n"
                                   "    filmbox: [0.5, 0.5, 0.4, 0.4]\n");
  const fs::path whole = writeShot(dir, "whole", "lackeys:\n  - name: close\n    node: CloseCam\n");
  const fs::path a = render(boxed, "lackey:close", dir, "boxed");
  const fs::path b = render(whole, "lackey:close", dir, "whole");
  const fs::path linear = render(whole, "linear", dir, "linear");
  auto same = ryan::test::compareImages(a.string(), b.string(), 0.0f, 0.0f, "");
  EXPECT_TRUE(same.pass) << same.summary();
  auto differs = ryan::test::compareImages(a.string(), linear.string(), 0.05f, 5.0f, "");
  EXPECT_FALSE(differs.pass) << differs.summary();
}
