// Textures through OpenImageIO's TextureSystem, which lives in the module libryan_oiio.so
// (src/io/oiio_module.h, docs/rendering.md "Start-up"): a job with a textured material loads
// it, one without never does, and a missing module is one clear error before any ray.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "support/cli.h"
#include "support/exr_frame.h"
#include "support/gltf_builder.h"

namespace fs = std::filesystem;
using ::testing::HasSubstr;

namespace {

using ryan::test::GltfBuilder;
using ryan::test::makePng;
using ryan::test::q;
using ryan::test::quote;
using ryan::test::runCommand;
using ryan::test::RunResult;
using ryan::test::scratch;

// A unit quad facing +z, with texture coordinates and, when `textured`, a base colour
// texture: a 64 x 64 checker of 4-texel squares, red and white, embedded as a PNG.
fs::path quadScene(const fs::path& dir, bool textured) {
  GltfBuilder b;
  const int pos = b.floats({-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0}, "VEC3");
  const int nrm = b.floats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  const int uv = b.floats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
  const int idx = b.accessor(std::vector<std::uint16_t>{0, 1, 2, 0, 2, 3}, 5123, "SCALAR");
  ryan::test::json material = {{"pbrMetallicRoughness", {{"metallicFactor", 0.0}}}};
  if (textured) {
    std::vector<int> texels;
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const bool white = ((x / 4) + (y / 4)) % 2 == 0;
        texels.insert(texels.end(), {255, white ? 255 : 0, white ? 255 : 0, 255});
      }
    const std::vector<std::uint8_t> png = makePng(64, 64, 6, 8, texels);
    b.add("images", {{"bufferView", b.view(png)}, {"mimeType", "image/png"}});
    b.add("textures", {{"source", 0}});
    material["pbrMetallicRoughness"]["baseColorTexture"] = {{"index", 0}};
  }
  b.add("materials", material);
  b.mesh({{"POSITION", pos}, {"NORMAL", nrm}, {"TEXCOORD_0", uv}}, idx, 4, 0);
  b.node({{"mesh", 0}});
  return b.writeGlb(dir, textured ? "textured.glb" : "plain.glb");
}

// Renders `scene` to an EXR only (no PNG: writing one loads the module too).
RunResult render(const fs::path& scene, const fs::path& out, const std::string& env,
                 int threads = 2) {
  return runCommand(env + " " + quote(RYAN_CLI) + " " + q(scene) + " -o " + q(out) +
                    " --format exr --resolution 64x48 --spp 4 -q --threads " +
                    std::to_string(threads));
}

fs::path onlyExr(const fs::path& out) {
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.path().extension() == ".exr") return e.path();
  return {};
}

const std::string kNoModule = "RYAN_OIIO_MODULE=/nonexistent/libryan_oiio.so";

TEST(TextureModule, AMissingModuleIsOneClearErrorForATexturedJob) {
  const fs::path dir = scratch();
  const RunResult r = render(quadScene(dir, true), dir / "out", kNoModule);
  EXPECT_EQ(r.exitCode, 1) << r.output;  // a failure of the install, not of the input
  EXPECT_THAT(r.output, HasSubstr("textured materials need OpenImageIO's TextureSystem"));
  EXPECT_THAT(r.output, HasSubstr("cannot load the OpenImageIO module (libryan_oiio.so)"));
  EXPECT_THAT(r.output, HasSubstr("/nonexistent/libryan_oiio.so: not found"));
  EXPECT_TRUE(!fs::exists(dir / "out") || onlyExr(dir / "out").empty()) << "no half frame";
}

// The same job without the texture renders with the module absent: it never loads it.
TEST(TextureModule, AnUntexturedJobNeverLoadsTheModule) {
  const fs::path dir = scratch();
  const RunResult r = render(quadScene(dir, false), dir / "out", kNoModule);
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_FALSE(onlyExr(dir / "out").empty());
}

// The filtered lookups give the same pixels on 1 and 2 threads (the TextureSystem's cache
// fills in whatever order the threads ask), and the texture is seen: red and white texels.
TEST(TextureModule, TexturedFramesAreTheSameOnOneAndTwoThreads) {
  const fs::path dir = scratch();
  const fs::path scene = quadScene(dir, true);
  const RunResult one = render(scene, dir / "one", "", 1);
  const RunResult two = render(scene, dir / "two", "", 2);
  ASSERT_EQ(one.exitCode, 0) << one.output;
  ASSERT_EQ(two.exitCode, 0) << two.output;
  const ryan::test::ExrFrame a = ryan::test::readExrFrame(onlyExr(dir / "one").string());
  const ryan::test::ExrFrame b = ryan::test::readExrFrame(onlyExr(dir / "two").string());
  ASSERT_EQ(a.r.size(), std::size_t(64 * 48));
  EXPECT_EQ(a.r, b.r);
  EXPECT_EQ(a.g, b.g);
  EXPECT_EQ(a.b, b.b);
  float redness = 0.0f;  // r - g: 0 on white texels, r on red ones
  for (std::size_t i = 0; i < a.r.size(); ++i) redness = std::max(redness, a.r[i] - a.g[i]);
  EXPECT_GT(redness, 0.1f);
}

}  // namespace
