// A bare glTF, no shot (issue 12, "Smaller things that cost time"): `ryanrender model.glb -o
// out/` frames the model from its front (glTF +Z faces the viewer) with its bounds centred,
// and lights it with the default rig when the file has no lights, so the first render is not
// dark. Checked on the shared Khronos samples and on the character tools/make_character writes.
#include "support/image_compare.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "support/cli.h"

namespace fs = std::filesystem;

namespace {

using ryan::test::q;
using ryan::test::runCli;
using ryan::test::RunResult;
using ryan::test::scratch;

// What the first render shows: over the covered pixels (the EXR's alpha > 0.5), the mean
// display luminance (Rec. 709 weights on the PNG's sRGB values, 0..1), and the covered pixels'
// bounding box relative to the image.
struct FirstLook {
  double coverage = 0.0;  // covered / all pixels
  double meanLuminance = 0.0;
  double litFraction = 0.0;  // linear luminance of the render over that of its albedo
  double x0 = 1.0, y0 = 1.0, x1 = 0.0, y1 = 0.0;
};

FirstLook render(const fs::path& model, const fs::path& dir) {
  const fs::path out = dir / model.stem();
  const RunResult r = runCli(q(model) + " -o " + q(out) +
                             " --format both --aov albedo --resolution 160x120 --spp 4 -q");
  EXPECT_EQ(r.exitCode, 0) << model << ": " << r.output;
  FirstLook look;
  const fs::path png = out / (model.stem().string() + ".0001.png");
  const fs::path exr = out / (model.stem().string() + ".0001.exr");
  if (!fs::exists(png) || !fs::exists(exr)) {
    ADD_FAILURE() << model << ": no PNG and EXR written in " << out;
    return look;
  }
  // Coverage from the EXR's alpha; what the user sees from the PNG (8-bit sRGB, read as is).
  OIIO::ImageBuf display(png.string()), linear(exr.string());
  display.read(0, 0, true, OIIO::TypeDesc::FLOAT);
  linear.read(0, 0, true, OIIO::TypeDesc::FLOAT);
  const OIIO::ImageSpec& spec = display.spec();
  const int alpha = linear.spec().channelindex("A");
  const int albedo = linear.spec().channelindex("albedo.R");
  EXPECT_GE(alpha, 0) << exr << " has no alpha";
  EXPECT_GE(albedo, 0) << exr << " has no albedo";
  if (alpha < 0 || albedo < 0) return look;
  auto luminance = [](const float* c) { return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]; };
  double lit = 0.0, reflectance = 0.0;
  std::vector<float> px(std::size_t(spec.nchannels)), lx(std::size_t(linear.spec().nchannels));
  double sum = 0.0;
  std::size_t covered = 0;
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      linear.getpixel(x, y, lx.data(), int(lx.size()));
      if (lx[std::size_t(alpha)] <= 0.5f) continue;
      display.getpixel(x, y, px.data(), spec.nchannels);
      ++covered;
      sum += luminance(px.data());
      lit += luminance(lx.data());
      reflectance += luminance(lx.data() + albedo);
      look.x0 = std::min(look.x0, double(x) / spec.width);
      look.x1 = std::max(look.x1, double(x + 1) / spec.width);
      look.y0 = std::min(look.y0, double(y) / spec.height);
      look.y1 = std::max(look.y1, double(y + 1) / spec.height);
    }
  look.coverage = double(covered) / (double(spec.width) * spec.height);
  look.meanLuminance = covered ? sum / double(covered) : 0.0;
  look.litFraction = reflectance > 0.0 ? lit / reflectance : 0.0;
  return look;
}

// Lit (over the model's pixels the mean display luminance is above 0.2, or the render's linear
// luminance is at least 0.4 of its albedo's: a white Lambertian surface facing the key reads
// 0.8 of it; a dark material stays dark however it is lit), centred (the middle of its covered box
// within 10 % of the image centre) and framed (it spans at least 60 % of the image on its longer
// side).
void expectFirstLook(const fs::path& model, const fs::path& dir) {
  const FirstLook l = render(model, dir);
  const double cx = 0.5 * (l.x0 + l.x1), cy = 0.5 * (l.y0 + l.y1);
  const double span = std::max(l.x1 - l.x0, l.y1 - l.y0);
  std::cout << model.filename().string() << ": coverage " << l.coverage << ", mean luminance "
            << l.meanLuminance << ", lit fraction " << l.litFraction << ", centre (" << cx << ", "
            << cy << "), span " << span << "\n";
  EXPECT_GT(l.coverage, 0.02) << model;
  // Either bar: VertexColorTest's navy material is dark however it is lit (display 0.14, lit
  // fraction 0.72); SimpleSkin's lit fraction reads 0.2 while it displays at 0.48.
  EXPECT_TRUE(l.meanLuminance > 0.2 || l.litFraction > 0.4) << model;
  EXPECT_NEAR(cx, 0.5, 0.1) << model;
  EXPECT_NEAR(cy, 0.5, 0.1) << model;
  EXPECT_GT(span, 0.6) << model;
}

TEST(BareGltf, TheGeneratedCharacterIsFramedFromTheFrontAndLit) {
  const fs::path dir = scratch();
  const fs::path model = dir / "character.glb";
  ASSERT_EQ(std::system((q(RYAN_MAKE_CHARACTER) + " " + q(model)).c_str()), 0);
  expectFirstLook(model, dir);
}

TEST(BareGltf, TheKhronosSamplesAreFramedFromTheFrontAndLit) {
  const fs::path samples(RYAN_GLTF_SAMPLES);
  if (!fs::exists(samples)) GTEST_SKIP() << "glTF samples folder " << samples << " absent";
  const fs::path dir = scratch();
  // The samples without a camera and without lights (Cameras and Duck have a camera,
  // LightsPunctualLamp has lights).
  for (const char* name : {"Box", "BoxAnimated", "BoxTextured", "Avocado", "RiggedSimple",
                           "SimpleSkin", "TextureTransformTest", "VertexColorTest"}) {
    const fs::path folder = samples / name;
    fs::path model;
    for (const char* variant : {"glTF-Binary", "glTF"})
      if (fs::exists(folder / variant))
        for (const auto& e : fs::directory_iterator(folder / variant))
          if (e.path().extension() == ".glb" || e.path().extension() == ".gltf") model = e.path();
    if (model.empty()) {
      ADD_FAILURE() << name << ": not found in " << folder;
      continue;
    }
    expectFirstLook(model, dir);
  }
}

}  // namespace
