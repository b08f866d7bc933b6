// Golden images of the demo rooms (scenes/cafeteria, scenes/bathroom; docs/demo-scenes.md)
// at 320 × 180, and what their lackeys and constraints must do, asserted on the object-id
// AOV of the boss view against the linear view of the same shot.
// `./dev golden-update` (RYAN_GOLDEN_UPDATE=1) rewrites the references; look at each one.
#include "support/golden.h"

#include <ryan/scene.h>
#include <ryan/session.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct RoomCase {
  std::string name;  // reference file stem
  std::string shot;  // relative to the repo
};

class RoomGolden : public ::testing::TestWithParam<RoomCase> {};

TEST_P(RoomGolden, MatchesReference) {
  const RoomCase& c = GetParam();
  const fs::path out = fs::path(RYAN_BINARY_DIR) / "golden-out" / c.name;
  fs::remove_all(out);
  ryan::RunOptions opt;
  opt.input = fs::path(RYAN_SOURCE_DIR) / c.shot;
  opt.outputDir = out;
  opt.frames = ryan::FrameRange{1, 1, 1};  // the shots' cameras are static: frame 1 stands for all
  opt.width = 320;
  opt.height = 180;
  opt.samples = 8;
  opt.writeExr = true;
  opt.writePng = true;
  opt.aovs = std::vector<ryan::Aov>{ryan::Aov::Depth, ryan::Aov::Normal, ryan::Aov::ObjectId};
  const ryan::RunReport report = ryan::runJob(opt);
  ASSERT_EQ(report.frames.size(), 1u);
  fs::path png, exr;
  for (const auto& f : report.frames[0].files) (f.extension() == ".png" ? png : exr) = f;

  ryan::test::expectMatchesGolden(c.name, png, exr, out);
}

INSTANTIATE_TEST_SUITE_P(Rooms, RoomGolden,
                         ::testing::Values(RoomCase{"rooms_cafeteria",
                                                    "scenes/cafeteria/shot.yaml"},
                                           RoomCase{"rooms_bathroom", "scenes/bathroom/shot.yaml"}),
                         [](const auto& info) { return info.param.name; });

// The object id of every pixel of frame 1, one sample per pixel (ids need no more).
std::vector<float> renderIds(const std::string& shot, ryan::ViewSpec::Kind view,
                             const std::string& tag) {
  const fs::path out = fs::path(RYAN_BINARY_DIR) / "golden-out" / tag;
  fs::remove_all(out);
  ryan::RunOptions opt;
  opt.input = fs::path(RYAN_SOURCE_DIR) / shot;
  opt.outputDir = out;
  opt.frames = ryan::FrameRange{1, 1, 1};
  opt.width = 320;
  opt.height = 180;
  opt.samples = 1;
  opt.writeExr = true;
  opt.writePng = false;
  opt.aovs = std::vector<ryan::Aov>{ryan::Aov::ObjectId};
  opt.view.kind = view;
  const ryan::RunReport report = ryan::runJob(opt);
  OIIO::ImageBuf buf(report.frames.at(0).files.at(0).string());
  EXPECT_TRUE(buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << buf.geterror();
  const int c = buf.spec().channelindex("id");
  EXPECT_GE(c, 0);
  std::vector<float> ids;
  std::vector<float> px(std::size_t(buf.spec().nchannels));
  for (int y = 0; y < buf.spec().height; ++y)
    for (int x = 0; x < buf.spec().width; ++x) {
      buf.getpixel(x, y, px.data(), int(px.size()));
      ids.push_back(c >= 0 ? px[std::size_t(c)] : 0.0f);
    }
  return ids;
}

int objectId(const std::string& scene, const std::string& node) {
  const ryan::Scene s = ryan::loadScene(fs::path(RYAN_SOURCE_DIR) / scene);
  for (const auto& m : s.meshes)
    if (m.name == node) return m.objectId;
  ADD_FAILURE() << "no mesh node " << node << " in " << scene;
  return -1;
}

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
