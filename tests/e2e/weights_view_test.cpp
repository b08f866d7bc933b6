// End-to-end runs of the weights view (issue 12, docs/views.md "Weights") through the
// ryanrender binary on scenes/projection/weights.yaml: lackey `crate` moves only the crate
// (weight 1), `ball` the ball and the table around it; the floor and the pillar no lackey.
// `--view weights` tints each lackey's surfaces with its hue and the rest grey, the legend in
// the EXR header and in the log; `--view overview:weights` tints the undeformed scene alike.
#include "support/cli.h"
#include "support/exr_values.h"

#include <ryan/scene.h>

#include <OpenImageIO/imagebuf.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

using ryan::test::q;
using ryan::test::runCli;
using ryan::test::RunResult;
using ryan::test::scratch;

const fs::path kShot = fs::path(RYAN_SOURCE_DIR) / "scenes/projection/weights.yaml";

int objectId(const std::string& node) {
  const ryan::Scene s = ryan::loadScene(kShot.parent_path() / "projection.glb");
  for (const auto& m : s.meshes)
    if (m.name == node) return m.objectId;
  ADD_FAILURE() << "no mesh " << node;
  return -1;
}

// A rendered frame: RGB, object id and the two lackeys' weights per pixel (a channel the file
// lacks reads 0), and the header's legend.
struct Frame {
  std::vector<float> r, g, b, id, crate, ball;
  std::string legend;
  std::size_t size() const { return r.size(); }
};

Frame renderView(const std::string& view, const fs::path& dir, const std::string& aovs,
                 const std::string& resolution, std::string* log = nullptr) {
  // A folder per view: OpenImageIO's image cache would hand back an earlier read of the
  // same file name.
  std::string folder = view;
  std::replace(folder.begin(), folder.end(), ':', '_');
  const fs::path out = dir / folder;
  const RunResult run = runCli(q(kShot) + " -o " + q(out) + " --format exr --resolution " +
                               resolution + " --aov " + aovs + " --view " + view);
  EXPECT_EQ(run.exitCode, 0) << run.output;
  if (log) *log = run.output;
  Frame f;
  const std::string file = (out / "weights.0001.exr").string();
  OIIO::ImageBuf buf(file);
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    ADD_FAILURE() << file << ": " << buf.geterror();
    return f;
  }
  ryan::test::uintChannelsAsValues(buf);  // id.V is UINT
  const OIIO::ImageSpec& spec = buf.spec();
  f.legend = spec.get_string_attribute("ryanrender:weightLegend");
  const int ci = spec.channelindex("id.V"), cc = spec.channelindex("weight_crate.V"),
            cb = spec.channelindex("weight_ball.V");
  std::vector<float> px(std::size_t(spec.nchannels));
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      buf.getpixel(x, y, px.data(), int(px.size()));
      auto at = [&](int c) { return c >= 0 ? px[std::size_t(c)] : 0.0f; };
      f.r.push_back(px[0]);
      f.g.push_back(px[1]);
      f.b.push_back(px[2]);
      f.id.push_back(at(ci));
      f.crate.push_back(at(cc));
      f.ball.push_back(at(cb));
    }
  return f;
}

// Pixel i has the chromaticity of `hue` (linear RGB, max 1): its colour is hue times one
// scalar, to half-float precision (and exactly 0 where the hue is 0).
bool hasHue(const Frame& f, std::size_t i, const glm::vec3& hue) {
  const glm::vec3 c(f.r[i], f.g[i], f.b[i]);
  const float m = std::max({c.x, c.y, c.z});
  if (!(m > 0.01f)) return false;
  for (int k = 0; k < 3; ++k)
    if (std::abs(c[k] / m - hue[k]) > 0.01f) return false;
  return true;
}

bool isGrey(const Frame& f, std::size_t i) { return f.r[i] == f.g[i] && f.g[i] == f.b[i]; }

constexpr glm::vec3 kCyan{0.0f, 0.8f, 1.0f}, kMagenta{1.0f, 0.2f, 0.9f};

}  // namespace

// Every crate pixel (weight_crate 1, weight_ball 0) is cyan, every ball pixel at weight 1
// magenta, every pixel no lackey moves (the floor, the pillar, the background) grey; the
// crate's faces keep their shading (luminance spread); the legend is in the header and the log.
TEST(WeightsView, EachLackeysPartsHaveItsHueTheRestIsGrey) {
  const fs::path dir = scratch();
  std::string log;
  const Frame f = renderView("weights", dir, "object_id,weights", "160x90", &log);
  ASSERT_EQ(f.size(), 160u * 90u);
  const float crate = float(objectId("Crate")), ball = float(objectId("Ball"));
  const float floor = float(objectId("Floor")), pillar = float(objectId("Pillar"));
  int crates = 0, cyan = 0, balls = 0, magenta = 0, unmoved = 0, grey = 0;
  float lo = 1e9f, hi = 0.0f;
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.id[i] == crate) {
      ++crates;
      EXPECT_NEAR(f.crate[i], 1.0f, 1e-5f) << i;  // barycentric interpolation of 1s
      EXPECT_EQ(f.ball[i], 0.0f) << i;
      cyan += hasHue(f, i, kCyan);
      const float lum = 0.2126f * f.r[i] + 0.7152f * f.g[i] + 0.0722f * f.b[i];
      lo = std::min(lo, lum), hi = std::max(hi, lum);
    } else if (f.id[i] == ball && f.ball[i] > 1.0f - 1e-5f) {
      ++balls;
      magenta += hasHue(f, i, kMagenta);
    } else if (f.id[i] == floor || f.id[i] == pillar || f.id[i] == 0.0f) {
      if (f.crate[i] != 0.0f || f.ball[i] != 0.0f) continue;
      ++unmoved;
      grey += isGrey(f, i);
    }
  }
  std::printf(
      "crate %d px (%d cyan, luminance %.3f..%.3f), ball %d px at w = 1 (%d magenta), "
      "%d unmoved px (%d grey)\n",
      crates, cyan, lo, hi, balls, magenta, unmoved, grey);
  EXPECT_GT(crates, 150);
  EXPECT_EQ(cyan, crates);
  EXPECT_GT(balls, 200);
  EXPECT_EQ(magenta, balls);
  EXPECT_GT(unmoved, 5000);
  EXPECT_EQ(grey, unmoved);
  EXPECT_GT(hi, 1.5f * lo) << "the crate's faces should keep their shading";

  // The legend: the header's JSON and the log's line.
  const nlohmann::json legend = nlohmann::json::parse(f.legend);
  ASSERT_EQ(legend.at("lackeys").size(), 2u) << f.legend;
  EXPECT_EQ(legend["lackeys"][0]["lackey"], "crate");
  EXPECT_EQ(legend["lackeys"][0]["color"], "cyan");
  EXPECT_EQ(legend["lackeys"][0]["channel"], 0);
  EXPECT_EQ(legend["lackeys"][0]["rgb"], nlohmann::json::parse("[0.0, 0.8, 1.0]"));
  EXPECT_EQ(legend["lackeys"][1]["lackey"], "ball");
  EXPECT_EQ(legend["lackeys"][1]["color"], "magenta");
  EXPECT_EQ(legend["zero"]["color"], "grey");
  EXPECT_THAT(log, HasSubstr("weights view: crate = cyan (0, 0.8, 1), ball = magenta (1, 0.2, "
                             "0.9), weight 0 = grey (0.55)"));
}

// The overview with `:weights`: the same undeformed geometry (object ids identical to the
// plain overview's), the crate cyan where the plain overview has it red, the floor grey, the
// legend in the header; the plain overview has no legend.
TEST(WeightsView, OverviewTintsTheUndeformedGeometryWithTheSameHues) {
  const fs::path dir = scratch();
  const Frame tinted = renderView("overview:weights", dir, "object_id", "320x180");
  const Frame plain = renderView("overview", dir, "object_id", "320x180");
  ASSERT_EQ(tinted.size(), plain.size());
  ASSERT_EQ(tinted.size(), 320u * 180u);
  EXPECT_EQ(tinted.id, plain.id);
  const float crate = float(objectId("Crate")), floor = float(objectId("Floor"));
  int crates = 0, cyan = 0, plainCyan = 0, floors = 0, grey = 0, plainGrey = 0;
  for (std::size_t i = 0; i < tinted.size(); ++i) {
    if (tinted.id[i] == crate) {
      ++crates;
      cyan += hasHue(tinted, i, kCyan);
      plainCyan += hasHue(plain, i, kCyan);
    } else if (tinted.id[i] == floor) {
      ++floors;
      grey += isGrey(tinted, i);
      plainGrey += isGrey(plain, i);
    }
  }
  std::printf("overview: crate %d px, %d cyan (plain %d); floor %d px, %d grey (plain %d)\n",
              crates, cyan, plainCyan, floors, grey, plainGrey);
  EXPECT_GT(crates, 200);
  // Lines drawn over the geometry keep their own colours (about 9 % of these pixels): most,
  // not all, pixels.
  EXPECT_GE(cyan, crates * 8 / 10);
  EXPECT_EQ(plainCyan, 0);
  EXPECT_GT(floors, 500);
  EXPECT_GE(grey, floors * 8 / 10);
  EXPECT_LT(plainGrey, floors / 10);
  const nlohmann::json legend = nlohmann::json::parse(tinted.legend);
  EXPECT_EQ(legend.at("lackeys").at(0).at("color"), "cyan");
  EXPECT_EQ(plain.legend, "");
}
