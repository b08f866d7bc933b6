// docs/authoring.md's walkthrough runs as written: tools/authoring_images.sh generates the
// character, renders every step's image from scenes/character/*.yaml, and each image shows
// what the page says it shows. The page quotes each shot file in full, and names each image.
#include "support/image_compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "support/cli.h"

namespace fs = std::filesystem;

namespace {

using ryan::test::q;
using ryan::test::runCli;
using ryan::test::runCommand;
using ryan::test::RunResult;
using ryan::test::scratch;

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Image {
  int width = 0, height = 0;
  std::vector<float> rgb;  // display values, 0..1
  float at(int x, int y, int c) const { return rgb[(std::size_t(y) * width + x) * 3 + c]; }
};

Image load(const fs::path& p) {
  Image img;
  OIIO::ImageBuf buf(p.string());
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    ADD_FAILURE() << p << ": " << buf.geterror();
    return img;
  }
  const OIIO::ImageSpec& spec = buf.spec();
  img.width = spec.width;
  img.height = spec.height;
  std::vector<float> px(std::size_t(spec.nchannels));
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      buf.getpixel(x, y, px.data(), spec.nchannels);
      for (int c = 0; c < 3; ++c)
        img.rgb.push_back(px[std::size_t(std::min(c, spec.nchannels - 1))]);
    }
  return img;
}

// Mean absolute difference over the pixels of a's [x0, x0 + w) columns and b's [bx0, ...).
double meanDifference(const Image& a, const Image& b, int ax0 = 0, int bx0 = 0, int w = -1) {
  if (w < 0) w = a.width;
  double sum = 0.0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(a.at(ax0 + x, y, c) - b.at(bx0 + x, y, c));
  return sum / (double(a.height) * w * 3);
}

TEST(Authoring, TheWalkthroughImagesAreGeneratedAndShowEachStep) {
  const fs::path out = scratch();
  const RunResult r = runCommand(q(fs::path(RYAN_SOURCE_DIR) / "tools/authoring_images.sh") + " " +
                                 q(RYAN_BINARY_DIR) + " " + q(out));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const Image first = load(out / "authoring-1-first-look.png");
  const Image boss = load(out / "authoring-2-boss.png");
  const Image face = load(out / "authoring-3-face.png");
  const Image overview = load(out / "authoring-3-overview.png");
  const Image weights = load(out / "authoring-3-weights.png");
  const Image aimed = load(out / "authoring-4-aimed.png");
  const Image pinned = load(out / "authoring-4-pinned.png");
  const Image keyed = load(out / "authoring-5-keyed.png");
  for (const Image* i : {&first, &boss, &face, &overview, &weights, &aimed, &pinned}) {
    EXPECT_EQ(i->width, 480);
    EXPECT_EQ(i->height, 360);
  }
  ASSERT_EQ(keyed.width, 3 * 480);
  ASSERT_EQ(keyed.height, 360);

  // Each lackey changes the boss's image; pinning changes the aimed one; the overview is
  // another camera altogether.
  const double dFace = meanDifference(face, boss), dAimed = meanDifference(aimed, boss),
               dPinned = meanDifference(pinned, aimed), dOverview = meanDifference(overview, boss);
  // Gain 0 at frame 1 is the boss view (the head is not turned yet at t = 0); frame 24 is
  // the full lackey on a turned head.
  const double dKeyed1 = meanDifference(boss, keyed, 0, 0, 480);
  const double dKeyed24 = meanDifference(boss, keyed, 0, 2 * 480, 480);
  std::cout << "mean |difference| vs the boss view: face " << dFace << ", aimed " << dAimed
            << ", overview " << dOverview << "; pinned vs aimed " << dPinned << "; keyed frame 1 "
            << dKeyed1 << ", frame 24 " << dKeyed24 << "\n";
  // Rendering is deterministic (frame 1 of the keyed shot is the boss view to the bit), so a
  // head-sized change (about 0.003 over the whole image, measured) is far above noise.
  EXPECT_GT(dFace, 0.001);
  EXPECT_GT(dAimed, 0.001);
  EXPECT_GT(dPinned, 0.001);
  EXPECT_GT(dOverview, 0.02);
  EXPECT_LT(dKeyed1, 1e-4);
  EXPECT_GT(dKeyed24, 0.001);

  // The weights view: the head (the face lackey's weight, its hue cyan) is a patch of cyan,
  // and most of the image (the body, the floor, the background) is grey.
  int cyan = 0, grey = 0;
  for (int y = 0; y < weights.height; ++y)
    for (int x = 0; x < weights.width; ++x) {
      const float r = weights.at(x, y, 0), g = weights.at(x, y, 1), b = weights.at(x, y, 2);
      cyan += r < 0.05f && b > 0.1f && g > 0.6f * b && g < b;
      grey += std::abs(r - g) < 0.01f && std::abs(g - b) < 0.01f;
    }
  const double pixels = double(weights.width) * weights.height;
  std::cout << "weights view: " << 100.0 * cyan / pixels << " % cyan, " << 100.0 * grey / pixels
            << " % grey\n";
  EXPECT_GT(cyan / pixels, 0.003) << "the head should be cyan";
  EXPECT_LT(cyan / pixels, 0.1) << "only the head should be cyan";
  EXPECT_GT(grey / pixels, 0.8);

  // The page quotes every shot in full and names every image.
  const std::string page = readText(fs::path(RYAN_SOURCE_DIR) / "docs/authoring.md");
  for (const auto& e : fs::directory_iterator(fs::path(RYAN_SOURCE_DIR) / "scenes/character")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NE(page.find(readText(e.path())), std::string::npos)
        << e.path().filename() << " is not quoted in full in docs/authoring.md";
  }
  for (const auto& e : fs::directory_iterator(out)) {
    const std::string name = e.path().filename().string();
    EXPECT_NE(page.find("images/" + name), std::string::npos) << name << " not on the page";
    EXPECT_TRUE(fs::exists(fs::path(RYAN_SOURCE_DIR) / "docs/images" / name))
        << name << " not committed under docs/images (run tools/authoring_images.sh)";
  }
}

// The step the page's inspect excerpt comes from: the character's skin lists the head joint.
TEST(Authoring, InspectListsTheCharactersJoints) {
  const fs::path dir = scratch();
  const fs::path model = dir / "character.glb";
  ASSERT_EQ(runCommand(q(RYAN_MAKE_CHARACTER) + " " + q(model)).exitCode, 0);
  const RunResult r = runCli("inspect " + q(model));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  for (const char* joint : {"Hips", "Spine", "Neck", "Head", "Arm.L", "Arm.R", "Leg.L", "Leg.R"})
    EXPECT_NE(r.output.find(joint), std::string::npos) << joint << " in:\n" << r.output;
  EXPECT_NE(r.output.find("Look"), std::string::npos) << "the animation";
}

}  // namespace
