// Golden images of the demo rooms (scenes/cafeteria, scenes/bathroom; docs/demo-scenes.md)
// at 320 × 180, and what their lackeys and constraints must do, asserted on the object-id
// AOV of the boss view against the linear view of the same shot.
// `./dev golden-update` (RYAN_GOLDEN_UPDATE=1) rewrites the references; look at each one.
#include "paper_render.h"
#include "support/exr_frame.h"
#include "support/golden.h"

#include <ryan/job.h>

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Frame 1 of `shot` (the shots' cameras are static: frame 1 stands for all) through `view`
// into golden-out/TAG: an EXR with `aovs`, and a PNG if `png`.
std::vector<fs::path> renderFrameOne(const fs::path& shot, ryan::ViewSpec::Kind view,
                                     const std::string& tag, int samples,
                                     std::vector<ryan::Aov> aovs, bool png) {
  ryan::test::FrameOne how;
  how.view.kind = view;
  how.samples = samples;
  how.aovs = std::move(aovs);
  how.png = png;
  return ryan::test::renderFrameOne(shot, tag, how);
}

// The EXR among `files`, read back.
ryan::test::ExrFrame readExr(const std::vector<fs::path>& files) {
  for (const auto& f : files)
    if (f.extension() == ".exr") return ryan::test::readExrFrame(f.string());
  ADD_FAILURE() << "no EXR written";
  return {};
}

struct RoomCase {
  std::string name;  // reference file stem
  std::string shot;  // relative to the repo
  ryan::ViewSpec::Kind view = ryan::ViewSpec::Kind::Boss;
};

class RoomGolden : public ::testing::TestWithParam<RoomCase> {};

TEST_P(RoomGolden, MatchesReference) {
  const RoomCase& c = GetParam();
  const auto files =
      renderFrameOne(fs::path(RYAN_SOURCE_DIR) / c.shot, c.view, c.name, 8,
                     {ryan::Aov::Depth, ryan::Aov::Normal, ryan::Aov::ObjectId}, true);
  ASSERT_EQ(files.size(), 2u);
  fs::path png, exr;
  for (const auto& f : files) (f.extension() == ".png" ? png : exr) = f;
  const fs::path out = exr.parent_path();

  ryan::test::expectMatchesGolden(c.name, png, exr, out);
}

INSTANTIATE_TEST_SUITE_P(
    Rooms, RoomGolden,
    ::testing::Values(RoomCase{"rooms_cafeteria", "scenes/cafeteria/shot.yaml"},
                      RoomCase{"rooms_bathroom", "scenes/bathroom/shot.yaml"},
                      RoomCase{"rooms_cafeteria_overview", "scenes/cafeteria/shot.yaml",
                               ryan::ViewSpec::Kind::Overview},
                      RoomCase{"rooms_bathroom_overview", "scenes/bathroom/shot.yaml",
                               ryan::ViewSpec::Kind::Overview}),
    [](const auto& info) { return info.param.name; });

// The object id of every pixel of frame 1, one sample per pixel (ids need no more).
std::vector<float> renderIds(const std::string& shot, ryan::ViewSpec::Kind view,
                             const std::string& tag) {
  return readExr(renderFrameOne(fs::path(RYAN_SOURCE_DIR) / shot, view, tag, 1,
                                {ryan::Aov::ObjectId}, false))
      .id;
}

using ryan::test::objectId;

// Pixel counts of one id in a, in b, and in both.
struct Overlap {
  long a = 0, b = 0, both = 0;
  double iou() const { return a + b - both > 0 ? double(both) / double(a + b - both) : 0.0; }
};

Overlap overlap(const std::vector<float>& a, const std::vector<float>& b, int id) {
  Overlap o;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    const bool inA = a[i] == float(id), inB = b[i] == float(id);
    o.a += inA;
    o.b += inB;
    o.both += inA && inB;
  }
  return o;
}

double differingFraction(const std::vector<float>& a, const std::vector<float>& b) {
  long n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) n += a[i] != b[i];
  return a.empty() ? 0.0 : double(n) / double(a.size());
}

}  // namespace

TEST(RoomsEffect, CafeteriaLackeysEnlargeTheHeadBendTheCounterAndKeepTheTablePinned) {
  const std::string shot = "scenes/cafeteria/shot.yaml", glb = "scenes/cafeteria/cafeteria.glb";
  const auto boss = renderIds(shot, ryan::ViewSpec::Kind::Boss, "rooms-cafeteria-boss");
  const auto linear = renderIds(shot, ryan::ViewSpec::Kind::Linear, "rooms-cafeteria-linear");
  const auto loose = renderIds("scenes/cafeteria/unconstrained.yaml", ryan::ViewSpec::Kind::Boss,
                               "rooms-cafeteria-unconstrained");
  ASSERT_EQ(boss.size(), linear.size());
  const double changed = differingFraction(boss, linear);
  const Overlap head = overlap(boss, linear, objectId(glb, "FigHead"));
  const Overlap counter = overlap(boss, linear, objectId(glb, "Counter"));
  const Overlap pinned = overlap(boss, linear, objectId(glb, "TableB"));
  const Overlap unpinned = overlap(loose, linear, objectId(glb, "TableB"));
  std::printf(
      "cafeteria: %.1f%% of pixels change object; head %ld -> %ld px; counter IoU %.3f; "
      "TableB IoU %.3f pinned, %.3f unpinned\n",
      100.0 * changed, head.b, head.a, counter.iou(), pinned.iou(), unpinned.iou());
  EXPECT_GT(changed, 0.05);
  // FaceCam is at 40 % of the boss's distance: the head would grow 2.5× (6× the area) at full
  // weight; shared half and half with the hero chain (normalize) it still more than doubles.
  EXPECT_GT(head.b, 50);
  EXPECT_GT(head.a, 2 * head.b) << head.a << " vs " << head.b;
  // The counter is redrawn as CounterCam sees it.
  EXPECT_GT(counter.b, 200);
  EXPECT_LT(counter.iou(), 0.8);
  // The constraint holds TableB where the boss sees it; without it the table moves.
  EXPECT_GT(pinned.b, 200);
  EXPECT_GT(pinned.iou(), unpinned.iou() + 0.1);
}

TEST(RoomsEffect, BathroomLackeysOpenTheTubAndTurnTheMirrorWhileTheSinkStaysPinned) {
  const std::string shot = "scenes/bathroom/shot.yaml", glb = "scenes/bathroom/bathroom.glb";
  const auto boss = renderIds(shot, ryan::ViewSpec::Kind::Boss, "rooms-bathroom-boss");
  const auto linear = renderIds(shot, ryan::ViewSpec::Kind::Linear, "rooms-bathroom-linear");
  ASSERT_EQ(boss.size(), linear.size());
  const double changed = differingFraction(boss, linear);
  const Overlap head = overlap(boss, linear, objectId(glb, "FigHead"));
  const Overlap tub = overlap(boss, linear, objectId(glb, "Bathtub"));
  const Overlap mirror = overlap(boss, linear, objectId(glb, "Mirror"));
  const Overlap floor = overlap(boss, linear, objectId(glb, "Floor"));
  const Overlap sink = overlap(boss, linear, objectId(glb, "Sink"));
  std::printf(
      "bathroom: %.1f%% of pixels change object; head %ld -> %ld px; tub IoU %.3f; "
      "mirror %ld -> %ld px, IoU %.3f; sink IoU %.3f; floor IoU %.3f\n",
      100.0 * changed, head.b, head.a, tub.iou(), mirror.b, mirror.a, mirror.iou(), sink.iou(),
      floor.iou());
  EXPECT_GT(changed, 0.05);
  // FaceCam at 55 % of the boss's distance: 1.8× the size, 3.3× the area at full weight.
  EXPECT_GT(head.b, 50);
  EXPECT_GT(head.a, 2 * head.b) << head.a << " vs " << head.b;
  // Seen from above its rim, the tub shows its inside and bottom: it changes shape.
  EXPECT_GT(tub.b, 500);
  EXPECT_LT(tub.iou(), 0.7);
  // MirrorCam sees the mirror square on from 0.77 of the boss's distance: it grows (it is no
  // longer foreshortened, and nearer), inside the cone's falloff.
  EXPECT_GT(mirror.b, 500);
  EXPECT_GT(double(mirror.a), 1.1 * double(mirror.b)) << mirror.a << " vs " << mirror.b;
  // The sink is pinned by the mirror lackey's constraint: it stays where the boss sees it.
  EXPECT_GT(sink.b, 300);
  EXPECT_GT(sink.iou(), 0.85);
  // No lackey selects the floor: only what now stands in front of it changes.
  EXPECT_GT(floor.iou(), 0.7);
}

namespace {

// The shot with its `camera:` block replaced by its `overview:` line (keys alike), written beside
// the test output with the scene's path made absolute: its linear view is the overview
// without the lines.
fs::path overviewAsBoss(const std::string& shot, const std::string& tag) {
  const fs::path src = fs::path(RYAN_SOURCE_DIR) / shot;
  std::ifstream in(src);
  std::string text, line, overview;
  while (std::getline(in, line)) {
    if (line.rfind("overview:", 0) == 0) overview = line.substr(9);
    text += line + "\n";
  }
  EXPECT_FALSE(overview.empty()) << shot << " has no one-line overview:";
  std::string out;
  std::istringstream lines(text);
  bool inCamera = false;  // skipping the (keyed, multi-line) camera block's indented lines
  while (std::getline(lines, line)) {
    if (inCamera && !line.empty() && (line[0] == ' ' || line[0] == '#')) continue;
    inCamera = false;
    if (line.rfind("scene: ", 0) == 0)
      line = "scene: " + (src.parent_path() / line.substr(7)).string();
    if (line.rfind("camera:", 0) == 0) {
      line = "camera:" + overview;
      inCamera = true;
    }
    out += line + "\n";
  }
  const fs::path file = fs::path(RYAN_BINARY_DIR) / "golden-out" / (tag + ".yaml");
  fs::create_directories(file.parent_path());
  std::ofstream(file) << out;
  return file;
}

// The line colours of docs/views.md (linear RGB): the boss, the lackeys in the shot's order,
// a chain's dimmed cameras, the constraint frames' axes (F_t full, F_f half).
struct LineColour {
  const char* what;
  float r, g, b;
};
constexpr LineColour kLineColours[] = {
    {"boss", 1.0f, 0.8f, 0.0f},     {"lackey 1", 0.0f, 0.8f, 1.0f},  {"lackey 2", 1.0f, 0.2f, 0.9f},
    {"lackey 3", 0.2f, 1.0f, 0.3f}, {"chain 3", 0.08f, 0.4f, 0.12f}, {"F_t x", 1.0f, 0.0f, 0.0f},
    {"F_t y", 0.0f, 1.0f, 0.0f},    {"F_t z", 0.0f, 0.0f, 1.0f},     {"F_f x", 0.5f, 0.0f, 0.0f},
    {"F_f y", 0.0f, 0.5f, 0.0f},    {"F_f z", 0.0f, 0.0f, 0.5f},
};
constexpr std::size_t kColours = sizeof(kLineColours) / sizeof(kLineColours[0]);

// Pixels per line colour: each pixel where the overview differs from `base` is put down to
// the colour c that best explains it as a line drawn over the base with coverage a,
// overview = base + a (c − base), if a > 0.5 and the fit is close.
std::array<long, kColours> linePixels(const ryan::test::ExrFrame& overview,
                                      const ryan::test::ExrFrame& base) {
  std::array<long, kColours> count{};
  for (std::size_t i = 0; i < std::min(overview.r.size(), base.r.size()); ++i) {
    const glm::vec3 o(overview.r[i], overview.g[i], overview.b[i]);
    const glm::vec3 s(base.r[i], base.g[i], base.b[i]);
    if (glm::length(o - s) < 0.05f) continue;
    std::size_t best = kColours;
    float bestResidual = 0.05f;
    for (std::size_t k = 0; k < kColours; ++k) {
      const glm::vec3 d = glm::vec3(kLineColours[k].r, kLineColours[k].g, kLineColours[k].b) - s;
      if (glm::dot(d, d) < 1e-6f) continue;
      const float a = glm::dot(o - s, d) / glm::dot(d, d);
      const float residual = glm::length(o - s - a * d);
      if (a > 0.5f && a < 1.05f && residual < bestResidual) {
        best = k;
        bestResidual = residual;
      }
    }
    if (best < kColours) ++count[best];
  }
  return count;
}

void expectEveryCameraDrawn(const std::string& shot, const std::string& tag) {
  const auto overview =
      readExr(renderFrameOne(fs::path(RYAN_SOURCE_DIR) / shot, ryan::ViewSpec::Kind::Overview,
                             tag + "-overview", 8, {}, false));
  const auto base = readExr(renderFrameOne(overviewAsBoss(shot, tag), ryan::ViewSpec::Kind::Linear,
                                           tag + "-base", 8, {}, false));
  ASSERT_EQ(overview.r.size(), base.r.size());
  ASSERT_FALSE(base.r.empty());
  const auto count = linePixels(overview, base);
  std::string line;
  for (std::size_t k = 0; k < kColours; ++k)
    line += std::string(k ? ", " : "") + kLineColours[k].what + " " + std::to_string(count[k]);
  std::printf("%s overview: line pixels by colour: %s\n", tag.c_str(), line.c_str());
  // The boss, the two single lackeys and the chain's terminal each draw a frustum and a
  // filmbox (12 + 4 edges); a third of the image's height is 60 px.
  for (std::size_t k = 0; k < 4; ++k) EXPECT_GT(count[k], 60) << kLineColours[k].what;
  EXPECT_GT(count[4], 20) << "the chain's in-betweens";
}

}  // namespace

// From each room's `overview:` camera (inside the room, high in a corner), the boss's, every
// lackey's and the chain's lines show: the walls no longer hide them.
TEST(RoomsOverview, EveryCameraOfTheCafeteriaIsDrawn) {
  expectEveryCameraDrawn("scenes/cafeteria/shot.yaml", "rooms-cafeteria");
}

TEST(RoomsOverview, EveryCameraOfTheBathroomIsDrawn) {
  expectEveryCameraDrawn("scenes/bathroom/shot.yaml", "rooms-bathroom");
}
