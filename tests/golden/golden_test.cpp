// Golden images: small renders compared with references in tests/golden/refs/ using
// OpenImageIO, at Cycles-like thresholds on the beauty and tight ones on the AOVs.
// `./dev golden-update` (RYAN_GOLDEN_UPDATE=1) rewrites the references; look at each one.
#include "support/image_compare.h"

#include <ryan/session.h>

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;

namespace {

struct GoldenCase {
  std::string name;   // reference file stem
  std::string input;  // shot or scene, relative to the repo ("@" prefix: the samples folder)
  int width = 160, height = 90, samples = 16;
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
  ryan::RunReport report = ryan::runJob(opt);
  ASSERT_EQ(report.frames.size(), 1u);
  fs::path png, exr;
  for (const auto& f : report.frames[0].files) (f.extension() == ".png" ? png : exr) = f;

  const fs::path refs = fs::path(RYAN_SOURCE_DIR) / "tests/golden/refs";
  const fs::path refPng = refs / (c.name + ".png");
  const fs::path refExr = refs / (c.name + ".exr");
  if (ryan::test::goldenUpdateRequested()) {
    fs::create_directories(refs);
    fs::copy_file(png, refPng, fs::copy_options::overwrite_existing);
    fs::copy_file(exr, refExr, fs::copy_options::overwrite_existing);
    GTEST_SKIP() << "reference rewritten: " << refPng << " (look at it)";
  }
  ASSERT_TRUE(fs::exists(refPng)) << "no reference " << refPng << "; run ./dev golden-update";

  // Beauty, 8-bit sRGB: idiff --fail 0.016 --failpercent 1 (Cycles' thresholds).
  auto beauty = ryan::test::compareImages(png.string(), refPng.string(), 0.016f, 1.0f,
                                          (out / "diff-beauty.png").string());
  EXPECT_TRUE(beauty.pass) << c.name << " beauty: " << beauty.summary();
  // Debug AOVs are noise-free: tighter. Depth in scene units, relative to the scene's size
  // through the threshold below (every golden scene is metres-sized); normals are unit.
  auto depth = ryan::test::compareImageChannels(exr.string(), refExr.string(), "Z", 1e-3f, 0.5f,
                                                (out / "diff-depth.exr").string());
  EXPECT_TRUE(depth.pass) << c.name << " depth: " << depth.summary();
  auto normal = ryan::test::compareImageChannels(exr.string(), refExr.string(), "N.x,N.y,N.z",
                                                 4e-3f, 0.5f, (out / "diff-normal.exr").string());
  EXPECT_TRUE(normal.pass) << c.name << " normal: " << normal.summary();
  auto id = ryan::test::compareImageChannels(exr.string(), refExr.string(), "id", 0.5f, 0.5f,
                                             (out / "diff-id.exr").string());
  EXPECT_TRUE(id.pass) << c.name << " object id: " << id.summary();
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
        GoldenCase{"avocado", "@Avocado/glTF/Avocado.gltf"}),
    [](const auto& info) { return info.param.name; });

}  // namespace
