// Golden images: small renders compared with references in tests/golden/refs/ using
// OpenImageIO, at Cycles-like thresholds on the beauty and tight ones on the AOVs.
// `./dev golden-update` (RYAN_GOLDEN_UPDATE=1) rewrites the references; look at each one.
#include "support/golden.h"

#include <ryan/job.h>
#include <ryan/scene.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace {

struct GoldenCase {
  std::string name;   // reference file stem
  std::string input;  // shot or scene, relative to the repo ("@" prefix: the samples folder)
  int width = 160, height = 90, samples = 16;
  // Projection shots: the `weights` channels to compare ("weight_close.V"), with displacement.
  std::string weightChannels = "";
  ryan::ViewSpec view = {};  // --view
};

fs::path resolveInput(const std::string& input) {
  if (input.rfind('@', 0) == 0) return fs::path(RYAN_GLTF_SAMPLES) / input.substr(1);
  return fs::path(RYAN_SOURCE_DIR) / input;
}

class Golden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesReference) {
  const GoldenCase& c = GetParam();
  const fs::path input = resolveInput(c.input);
  if (c.input[0] == '@' && !fs::exists(RYAN_GLTF_SAMPLES))
    GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  ASSERT_TRUE(fs::exists(input)) << input;

  const fs::path out = fs::path(RYAN_BINARY_DIR) / "golden-out" / c.name;
  fs::remove_all(out);
  ryan::RunOptions opt;
  opt.input = input;
  opt.outputDir = out;
  opt.frames = ryan::FrameRange{1, 1, 1};
  opt.width = c.width;
  opt.height = c.height;
  opt.samples = c.samples;
  opt.writeExr = true;
  opt.writePng = true;
  opt.aovs = std::vector<ryan::Aov>{ryan::Aov::Depth, ryan::Aov::Normal, ryan::Aov::Albedo,
                                    ryan::Aov::ObjectId};
  if (!c.weightChannels.empty()) {
    opt.aovs->push_back(ryan::Aov::Weights);
    opt.aovs->push_back(ryan::Aov::Displacement);
  }
  opt.view = c.view;
  ryan::RunReport report = ryan::runJob(opt);
  ASSERT_EQ(report.frames.size(), 1u);
  fs::path png, exr;
  for (const auto& f : report.frames[0].files) (f.extension() == ".png" ? png : exr) = f;

  ryan::test::expectMatchesGolden(
      c.name, png, exr, out, c.weightChannels.empty() ? "" : c.weightChannels + ",displacement.V");
}

INSTANTIATE_TEST_SUITE_P(
    Scenes, Golden,
    ::testing::Values(
        GoldenCase{"demo", "scenes/demo/shot.yaml", 320, 180, 16},
        GoldenCase{"box_textured", "@BoxTextured/glTF/BoxTextured.gltf"},
        GoldenCase{"duck", "@Duck/glTF-Binary/Duck.glb"},
        GoldenCase{"vertex_color", "@VertexColorTest/glTF-Binary/VertexColorTest.glb"},
        GoldenCase{"texture_transform", "@TextureTransformTest/glTF/TextureTransformTest.gltf"},
        GoldenCase{"lamp", "@LightsPunctualLamp/glTF/LightsPunctualLamp.gltf"},
        GoldenCase{"avocado", "@Avocado/glTF/Avocado.gltf"},
        // The non-linear projection (scenes/projection/README.md says what each shows).
        GoldenCase{"projection_coi", "scenes/projection/coi.yaml", 320, 180, 16, "weight_close.V"},
        GoldenCase{"projection_constraint", "scenes/projection/constraint.yaml", 320, 180, 16,
                   "weight_side.V"},
        GoldenCase{"projection_chain", "scenes/projection/chain.yaml", 320, 180, 16,
                   "weight_side.V,weight_close.V"},
        GoldenCase{"projection_painted", "scenes/projection/painted.yaml", 320, 180, 16,
                   "weight_close.V"},
        // --view weights (docs/views.md "Weights"): the crate cyan, the ball magenta fading to
        // grey across the table, the rest grey.
        GoldenCase{"weights_view", "scenes/projection/weights.yaml", 160, 90, 16,
                   "weight_crate.V,weight_ball.V",
                   ryan::ViewSpec{ryan::ViewSpec::Kind::Boss, "", true}}),
    [](const auto& info) { return info.param.name; });

}  // namespace

// What the projection golden images must show, asserted on the object-id AOV rather than
// only looked at: the boss view against the linear view of the same shot.
namespace {

struct Masks {
  std::vector<float> id;  // per pixel
  int width = 0, height = 0;
};

Masks renderIds(const std::string& shot, ryan::ViewSpec::Kind view, const std::string& tag) {
  const fs::path out = fs::path(RYAN_BINARY_DIR) / "golden-out" / tag;
  fs::remove_all(out);
  ryan::RunOptions opt;
  opt.input = fs::path(RYAN_SOURCE_DIR) / shot;
  opt.outputDir = out;
  opt.width = 160;
  opt.height = 90;
  opt.samples = 1;
  opt.writeExr = true;
  opt.writePng = false;
  opt.aovs = std::vector<ryan::Aov>{ryan::Aov::ObjectId};
  opt.view.kind = view;
  const ryan::RunReport report = ryan::runJob(opt);
  Masks m;
  OIIO::ImageBuf buf(report.frames.at(0).files.at(0).string());
  EXPECT_TRUE(buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << buf.geterror();
  ryan::test::uintChannelsAsValues(buf);
  const int c = buf.spec().channelindex("id.V");
  EXPECT_GE(c, 0);
  m.width = buf.spec().width;
  m.height = buf.spec().height;
  for (int y = 0; y < m.height; ++y)
    for (int x = 0; x < m.width; ++x) {
      float px[8] = {};
      buf.getpixel(x, y, px, std::min(8, buf.spec().nchannels));
      m.id.push_back(px[c]);
    }
  return m;
}

int objectId(const std::string& meshName) {
  const ryan::Scene scene =
      ryan::loadScene(fs::path(RYAN_SOURCE_DIR) / "scenes/projection/projection.glb");
  for (const auto& m : scene.meshes)
    if (m.name == meshName) return m.objectId;
  ADD_FAILURE() << "no mesh " << meshName;
  return -1;
}

// Pixel counts of `id` in a, in b, and in both.
struct Overlap {
  long a = 0, b = 0, both = 0;
  double iou() const { return a + b - both > 0 ? double(both) / double(a + b - both) : 0.0; }
};

Overlap overlap(const Masks& a, const Masks& b, int id) {
  Overlap o;
  for (std::size_t i = 0; i < a.id.size(); ++i) {
    const bool inA = a.id[i] == float(id), inB = b.id[i] == float(id);
    o.a += inA;
    o.b += inB;
    o.both += inA && inB;
  }
  return o;
}

}  // namespace

TEST(ProjectionEffect, ConstraintKeepsThePillarInPlaceWhileTheRestMoves) {
  const auto boss = renderIds("scenes/projection/constraint.yaml", ryan::ViewSpec::Kind::Boss,
                              "effect-constraint-boss");
  const auto linear = renderIds("scenes/projection/constraint.yaml", ryan::ViewSpec::Kind::Linear,
                                "effect-constraint-linear");
  const Overlap pillar = overlap(boss, linear, objectId("Pillar"));
  const Overlap table = overlap(boss, linear, objectId("Table"));
  std::printf("pillar IoU %.3f (%ld px), table IoU %.3f\n", pillar.iou(), pillar.a, table.iou());
  EXPECT_GT(pillar.a, 100);
  EXPECT_GT(pillar.iou(), 0.7) << pillar.a << " " << pillar.b << " " << pillar.both;
  EXPECT_LT(table.iou(), 0.4) << table.a << " " << table.b << " " << table.both;
}

TEST(ProjectionEffect, CentreOfInterestEnlargesTheBall) {
  const auto boss =
      renderIds("scenes/projection/coi.yaml", ryan::ViewSpec::Kind::Boss, "effect-coi-boss");
  const auto linear =
      renderIds("scenes/projection/coi.yaml", ryan::ViewSpec::Kind::Linear, "effect-coi-linear");
  const Overlap ball = overlap(boss, linear, objectId("Ball"));
  const Overlap crate = overlap(boss, linear, objectId("Crate"));
  // CloseCam is about half as far from the ball as the boss: about twice the size, four
  // times the area.
  std::printf("ball %ld px in the boss view, %ld in the linear view\n", ball.a, ball.b);
  EXPECT_GT(ball.a, 2.5 * double(ball.b)) << ball.a << " vs " << ball.b;
  // Far from the centre of interest (weight 0) the crate stays exactly where it was.
  EXPECT_GT(crate.b, 50);
  EXPECT_EQ(crate.a, crate.b);
  EXPECT_EQ(crate.both, crate.b);
}
