#include <ryan/error.h>
#include <ryan/image_io.h>

#include <ryan/srgb.h>
#include "io_test_util.h"
#include "support/exr_values.h"

#include <OpenImageIO/imageio.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace ryan {
namespace {

using OIIO::TypeDesc;
using test::ScratchDir;
using ::testing::HasSubstr;
using ::testing::UnorderedElementsAre;

constexpr float kInf = std::numeric_limits<float>::infinity();

// A 16x8 film whose every value is a known function of (x, y).
Film makeFilm(int w = 16, int h = 8) {
  Film f;
  f.width = w;
  f.height = h;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float a = (x % 4) / 3.0f;
      f.color.push_back({0.1f + x / 16.0f, 0.2f + y / 8.0f, 3.5f, a});
      f.depth.push_back(x == 0 ? kInf : 1.0f + x * 100.0f + y * 0.001f);
      f.normal.push_back(glm::normalize(glm::vec3(x - 7.5f, y - 3.5f, 2.0f)));
      f.albedo.push_back({x / 15.0f, y / 7.0f, 0.5f});
      f.objectId.push_back(float(1 + x + y * w));  // exact integers well past half's 2048
    }
  return f;
}

struct ReadImage {
  OIIO::ImageSpec spec;
  std::vector<float> pixels;
  float at(int x, int y, const std::string& channel) const {
    const int c = spec.channelindex(channel);
    EXPECT_GE(c, 0) << channel;
    return pixels[(std::size_t(y) * spec.width + x) * spec.nchannels + c];
  }
};

ReadImage readBack(const std::filesystem::path& file, const OIIO::ImageSpec* config = nullptr) {
  auto in = OIIO::ImageInput::open(file.string(), config);
  EXPECT_TRUE(in) << OIIO::geterror();
  ReadImage r;
  if (!in) return r;
  r.spec = in->spec();
  r.pixels.resize(std::size_t(r.spec.width) * r.spec.height * r.spec.nchannels);
  EXPECT_TRUE(in->read_image(0, 0, 0, r.spec.nchannels, OIIO::TypeDesc::FLOAT, r.pixels.data()))
      << in->geterror();
  test::uintChannelsAsValues(r.spec, r.pixels.data(), std::size_t(r.spec.width) * r.spec.height);
  return r;
}

// Half has an 11-bit significand: relative error at most 2^-11.
void expectHalf(float got, float want, const std::string& what) {
  EXPECT_NEAR(got, want, std::abs(want) * 4.9e-4f + 1e-7f) << what;
}

TEST(WriteExr, ChannelsValuesAndTypesRoundTrip) {
  ScratchDir dir;
  const Film film = makeFilm();
  const auto file = dir / "frame.exr";
  writeExr(file, film, {Aov::Depth, Aov::Normal, Aov::Albedo, Aov::ObjectId}, {});

  const ReadImage img = readBack(file);
  ASSERT_EQ(img.spec.width, 16);
  ASSERT_EQ(img.spec.height, 8);
  EXPECT_THAT(img.spec.channelnames,
              UnorderedElementsAre("R", "G", "B", "A", "Z", "N.X", "N.Y", "N.Z", "albedo.R",
                                   "albedo.G", "albedo.B", "id.V"));
  EXPECT_EQ(img.spec.channelformat(img.spec.channelindex("R")), OIIO::TypeDesc::HALF);
  EXPECT_EQ(img.spec.channelformat(img.spec.channelindex("N.Y")), OIIO::TypeDesc::HALF);
  EXPECT_EQ(img.spec.channelformat(img.spec.channelindex("albedo.B")), OIIO::TypeDesc::HALF);
  EXPECT_EQ(img.spec.channelformat(img.spec.channelindex("Z")), OIIO::TypeDesc::FLOAT);
  // UINT: the type the OpenEXR IDManifest's "id" encoding names (id_manifest_test.cpp).
  EXPECT_EQ(img.spec.channelformat(img.spec.channelindex("id.V")), OIIO::TypeDesc::UINT);

  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) {
      const std::size_t i = film.index(x, y);
      const std::string at = fmt::format(" at ({}, {})", x, y);
      const char* rgba[] = {"R", "G", "B", "A"};
      for (int c = 0; c < 4; ++c) expectHalf(img.at(x, y, rgba[c]), film.color[i][c], rgba[c] + at);
      // Float channels are exact, +inf included.
      EXPECT_EQ(img.at(x, y, "Z"), film.depth[i]) << at;
      EXPECT_EQ(img.at(x, y, "id.V"), film.objectId[i]) << at;
      const char* n[] = {"N.X", "N.Y", "N.Z"};
      const char* alb[] = {"albedo.R", "albedo.G", "albedo.B"};
      for (int c = 0; c < 3; ++c) {
        expectHalf(img.at(x, y, n[c]), film.normal[i][c], n[c] + at);
        expectHalf(img.at(x, y, alb[c]), film.albedo[i][c], alb[c] + at);
      }
    }
  // Row 0 is the top of the image: G grows with y, so the first scanline has the smallest.
  EXPECT_LT(img.at(0, 0, "G"), img.at(0, 7, "G"));
}

TEST(WriteExr, OnlyTheAovsAskedFor) {
  ScratchDir dir;
  const auto file = dir / "beauty.exr";
  writeExr(file, makeFilm(), {Aov::Normal}, {});
  EXPECT_THAT(readBack(file).spec.channelnames,
              UnorderedElementsAre("R", "G", "B", "A", "N.X", "N.Y", "N.Z"));
  writeExr(file, makeFilm(), {}, {});
  EXPECT_THAT(readBack(file).spec.channelnames, UnorderedElementsAre("R", "G", "B", "A"));
}

// EXR matrices act on row vectors: p' = p M (Imath's multVecMatrix, which also divides by w).
glm::vec4 rowVectorTimes(const float m[16], glm::vec4 p) {
  glm::vec4 q(0.0f);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) q[c] += p[r] * m[r * 4 + c];
  return q;
}

glm::vec2 toNdc(const float m[16], const glm::vec3& p) {
  const glm::vec4 q = rowVectorTimes(m, glm::vec4(p, 1.0f));
  return glm::vec2(q) / q.w;
}

struct Lens {
  glm::vec3 eye{1.0f, 2.0f, 5.0f}, target{0.5f, 0.0f, -1.0f}, up{0.0f, 1.0f, 0.0f};
  float yfov = glm::radians(40.0f), aspect = 2.0f;
  FrameMetadata meta() const {
    FrameMetadata m;
    m.view = glm::lookAt(eye, target, up);
    m.worldToClip = glm::perspectiveRH_ZO(yfov, aspect, 0.1f, 100.0f) * m.view;
    return m;
  }
  // The camera's axes in the world, as lookAt builds them.
  glm::vec3 forward() const { return glm::normalize(target - eye); }
  glm::vec3 right() const { return glm::normalize(glm::cross(forward(), up)); }
  glm::vec3 trueUp() const { return glm::cross(right(), forward()); }
  // The world point at distance d along the axis, seen at image position (sx, sy) in [-1, 1]
  // (x right, y up): on the frustum's edge where |sx| or |sy| is 1.
  glm::vec3 seenAt(float sx, float sy, float d) const {
    const float h = std::tan(yfov / 2) * d;
    return eye + d * forward() + sx * h * aspect * right() + sy * h * trueUp();
  }
};

TEST(WriteExr, AttributesAndMatrixConvention) {
  ScratchDir dir;
  const Lens lens;
  FrameMetadata meta = lens.meta();
  meta.shot = "boss_test";
  meta.frame = 42;
  const auto file = dir / "attrs.exr";
  writeExr(file, makeFilm(), {}, meta);

  const ReadImage img = readBack(file);
  EXPECT_EQ(img.spec.get_string_attribute("compression"), "zip");
  EXPECT_EQ(img.spec.get_string_attribute("Software"), "ryanrender " RYAN_VERSION);
  EXPECT_EQ(img.spec.get_string_attribute("ryanrender:shot"), "boss_test");
  EXPECT_EQ(img.spec.get_int_attribute("ryanrender:frame", -1), 42);

  // The renderer's own matrices, under the project's names: reading them the EXR way maps
  // points exactly as our column-vector GLM matrices do.
  float eyeM[16], clipM[16];
  ASSERT_TRUE(img.spec.getattribute("ryanrender:worldToEye", OIIO::TypeMatrix44, eyeM));
  ASSERT_TRUE(img.spec.getattribute("ryanrender:worldToClip", OIIO::TypeMatrix44, clipM));
  // The eye goes to the camera origin and the target onto the -Z axis (lookAt's definition).
  EXPECT_NEAR(glm::length(glm::vec3(rowVectorTimes(eyeM, glm::vec4(lens.eye, 1.0f)))), 0.0f, 1e-5f);
  const glm::vec4 targetEye = rowVectorTimes(eyeM, glm::vec4(lens.target, 1.0f));
  EXPECT_NEAR(targetEye.x, 0.0f, 1e-5f);
  EXPECT_NEAR(targetEye.y, 0.0f, 1e-5f);
  EXPECT_NEAR(targetEye.z, -glm::length(lens.target - lens.eye), 1e-5f);
  const glm::vec4 p(3.0f, -2.0f, 0.5f, 1.0f);
  for (int c = 0; c < 4; ++c) {
    EXPECT_NEAR(rowVectorTimes(eyeM, p)[c], (meta.view * p)[c], 1e-5f) << c;
    EXPECT_NEAR(rowVectorTimes(clipM, p)[c], (meta.worldToClip * p)[c], 1e-5f) << c;
  }
}

TEST(WriteExr, WorldToCameraIsOpenExrsLeftHandedPlusZForwardSpace) {
  ScratchDir dir;
  const Lens lens;
  const auto file = dir / "camera.exr";
  writeExr(file, makeFilm(), {}, lens.meta());
  float m[16];
  ASSERT_TRUE(readBack(file).spec.getattribute("worldToCamera", OIIO::TypeMatrix44, m));
  auto cam = [&](const glm::vec3& p) { return glm::vec3(rowVectorTimes(m, glm::vec4(p, 1.0f))); };
  // Origin at the eye; x right, y up in the image; objects in front have positive z.
  const auto near = [](glm::vec3 got, glm::vec3 want) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(got[c], want[c], 1e-5f) << c;
  };
  near(cam(lens.eye), glm::vec3(0.0f));
  near(cam(lens.target), glm::vec3(0.0f, 0.0f, glm::length(lens.target - lens.eye)));
  near(cam(lens.eye + lens.right()), glm::vec3(1.0f, 0.0f, 0.0f));
  near(cam(lens.eye + lens.trueUp()), glm::vec3(0.0f, 1.0f, 0.0f));
  // Left-handed: the rotation part is a reflection of the right-handed world.
  const glm::mat3 r(glm::vec3(m[0], m[1], m[2]), glm::vec3(m[4], m[5], m[6]),
                    glm::vec3(m[8], m[9], m[10]));
  EXPECT_NEAR(glm::determinant(r), -1.0f, 1e-5f);
}

TEST(WriteExr, WorldToNdcPutsTheTopLeftCornerAtZeroAndTheBottomRightAtOne) {
  ScratchDir dir;
  const Lens lens;
  const auto file = dir / "ndc.exr";
  writeExr(file, makeFilm(), {}, lens.meta());
  float m[16];
  ASSERT_TRUE(readBack(file).spec.getattribute("worldToNDC", OIIO::TypeMatrix44, m));
  const auto near = [](glm::vec2 got, glm::vec2 want, const char* what) {
    EXPECT_NEAR(got.x, want.x, 1e-5f) << what;
    EXPECT_NEAR(got.y, want.y, 1e-5f) << what;
  };
  for (float d : {0.5f, 7.0f, 60.0f}) {  // the divide by w makes every depth agree
    near(toNdc(m, lens.seenAt(0.0f, 0.0f, d)), {0.5f, 0.5f}, "centre");
    near(toNdc(m, lens.seenAt(-1.0f, 1.0f, d)), {0.0f, 0.0f}, "top left");
    near(toNdc(m, lens.seenAt(1.0f, -1.0f, d)), {1.0f, 1.0f}, "bottom right");
    near(toNdc(m, lens.seenAt(1.0f, 1.0f, d)), {1.0f, 0.0f}, "top right");
    near(toNdc(m, lens.seenAt(-0.5f, -0.25f, d)), {0.25f, 0.625f}, "inside");
  }
}

TEST(WriteExr, FramesPerSecondAndChromaticities) {
  ScratchDir dir;
  const auto file = dir / "rate.exr";
  auto rate = [&](double fps) {
    FrameMetadata meta;
    meta.fps = fps;
    writeExr(file, makeFilm(), {}, meta);
    int r[2] = {0, 0};
    EXPECT_TRUE(readBack(file).spec.getattribute("framesPerSecond", OIIO::TypeRational, r));
    return std::pair<int, int>(r[0], r[1]);
  };
  EXPECT_EQ(rate(24.0), std::make_pair(24, 1));
  EXPECT_EQ(rate(24000.0 / 1001.0), std::make_pair(24000, 1001));  // NTSC film
  EXPECT_EQ(rate(30000.0 / 1001.0), std::make_pair(30000, 1001));
  EXPECT_EQ(rate(12.5), std::make_pair(25, 2));

  float chroma[8] = {};
  ASSERT_TRUE(
      readBack(file).spec.getattribute("chromaticities", TypeDesc(TypeDesc::FLOAT, 8), chroma));
  // ITU-R BT.709 primaries and the D65 white point (x, y): R, G, B, W.
  const float want[8] = {0.64f, 0.33f, 0.30f, 0.60f, 0.15f, 0.06f, 0.3127f, 0.3290f};
  for (int i = 0; i < 8; ++i) EXPECT_FLOAT_EQ(chroma[i], want[i]) << i;
}

TEST(WriteExr, MissingAovIsARenderErrorAndLeavesNothing) {
  ScratchDir dir;
  Film film = makeFilm();
  film.albedo.clear();
  const auto file = dir / "frame.exr";
  try {
    writeExr(file, film, {Aov::Albedo}, {});
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr(file.string()));
    EXPECT_THAT(e.what(), HasSubstr("albedo"));
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(WriteExr, WeightChannelsPerLackeyAndDisplacementRoundTripExactly) {
  ScratchDir dir;
  Film film = makeFilm();
  film.weightNames = {"key", "fill light", "rim.2"};
  for (std::size_t i = 0; i < film.color.size(); ++i) {
    film.weights.push_back(float(i) / 128.0f);
    film.weights.push_back(1.0f / 3.0f + float(i) * 1e-4f);  // not a half value
    film.weights.push_back(i % 2 ? 0.0f : 1.0f);
    film.displacement.push_back(0.125f + float(i) * 1e-3f);
  }
  const auto file = dir / "frame.exr";
  writeExr(file, film, {Aov::Weights, Aov::Displacement}, {});
  const ReadImage img = readBack(file);
  EXPECT_THAT(img.spec.channelnames,
              UnorderedElementsAre("R", "G", "B", "A", "weight_key.V", "weight_fill_light.V",
                                   "weight_rim_2.V", "displacement.V"));
  EXPECT_EQ(img.spec.channelformat(img.spec.channelindex("weight_key.V")), OIIO::TypeDesc::FLOAT);
  EXPECT_EQ(img.spec.channelformat(img.spec.channelindex("displacement.V")), OIIO::TypeDesc::FLOAT);
  const char* names[] = {"weight_key.V", "weight_fill_light.V", "weight_rim_2.V"};
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x) {
      const std::size_t i = film.index(x, y);
      for (std::size_t j = 0; j < 3; ++j)
        EXPECT_EQ(img.at(x, y, names[j]), film.weights[i * 3 + j]) << names[j];
      EXPECT_EQ(img.at(x, y, "displacement.V"), film.displacement[i]);
    }
  // Without lackeys (no deformation) the weights AOV writes no channel.
  Film none = makeFilm();
  writeExr(file, none, {Aov::Weights}, {});
  EXPECT_THAT(readBack(file).spec.channelnames, UnorderedElementsAre("R", "G", "B", "A"));
  // Names that sanitise alike stay distinct; a buffer of the wrong size is an error.
  film.weightNames = {"a b", "a-b", "c"};
  writeExr(file, film, {Aov::Weights}, {});
  EXPECT_THAT(
      readBack(file).spec.channelnames,
      UnorderedElementsAre("R", "G", "B", "A", "weight_a_b.V", "weight_a_b_1.V", "weight_c.V"));
  film.weights.pop_back();
  EXPECT_THROW(writeExr(file, film, {Aov::Weights}, {}), RenderError);
}

// Independent of the code under test: the sRGB decode, used to check the encode inverts it.
float referenceSrgbDecode(float s) {
  return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
}

TEST(Srgb, PiecewiseCurveIsContinuousAndInvertsEveryCode) {
  const float knee = 0.0031308f;
  EXPECT_NEAR(12.92f * knee, 1.055f * std::pow(knee, 1.0f / 2.4f) - 0.055f, 1e-6f);
  EXPECT_EQ(linearToSrgb(0.0f), 0.0f);
  EXPECT_EQ(linearToSrgb(1.0f), 1.0f);
  for (int code = 0; code < 256; ++code)
    EXPECT_EQ(encodeSrgb8(referenceSrgbDecode(code / 255.0f)), code) << code;
}

TEST(WritePng, WithAlphaSrgbCodesAndStraightAlpha) {
  ScratchDir dir;
  Film film;
  film.width = 4;
  film.height = 2;
  film.color = {
      {0.5f, 0.0f, 1.0f, 1.0f},     // 0.5 linear -> 0.7354 sRGB -> 188
      {0.18f, 2.0f, -1.0f, 1.0f},   // 18% grey -> 118; clamped above and below
      {0.25f, 0.09f, 0.0f, 0.5f},   // premultiplied by 0.5: straight 0.5, 0.18, 0
      {0.002f, 0.0f, 0.0f, 0.25f},  // straight 0.008 -> 0.0861 -> 22 (above the knee)
      {0.0015f, 0.0f, 0.0f, 1.0f},  // linear segment: 12.92 * 0.0015 * 255 = 4.94 -> 5
      {0.5f, 0.5f, 0.5f, 0.0f},     // background only: colour kept, alpha 0
      {0.0f, 0.0f, 0.0f, 0.0f},    {1.0f, 1.0f, 1.0f, 1.0f},
  };
  const auto file = dir / "preview.png";
  writePng(file, film, true);

  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // the raw stored codes, please
  auto in = OIIO::ImageInput::open(file.string(), &config);
  ASSERT_TRUE(in) << OIIO::geterror();
  ASSERT_EQ(in->spec().nchannels, 4);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT8);
  std::vector<unsigned char> px(4 * 2 * 4);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, px.data()));
  const std::vector<unsigned char> want = {
      188, 0,   255, 255,  //
      118, 255, 0,   255,  //
      188, 118, 0,   128,  //
      22,  0,   0,   64,   //
      5,   0,   0,   255,  //
      188, 188, 188, 0,    //
      0,   0,   0,   0,    //
      255, 255, 255, 255,
  };
  EXPECT_EQ(px, want);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"preview.png"});
}

TEST(WritePng, OpaqueByDefaultWithTheFilmsRgbAsItIs) {
  ScratchDir dir;
  Film film;
  film.width = 3;
  film.height = 2;
  // The film's RGB has the background composited in: the opaque PNG shows it as it is,
  // neither divided by alpha nor darkened where coverage is partial.
  film.color = {
      {0.5f, 0.0f, 1.0f, 1.0f},    {0.25f, 0.09f, 0.0f, 0.5f},    // 188 0 255; 137 85 0
      {0.5f, 0.5f, 0.5f, 0.0f},                                   // background only: 188
      {0.002f, 0.0f, 0.0f, 0.25f}, {0.0015f, 2.0f, -1.0f, 1.0f},  // 7 0 0; 5 255 0
      {0.18f, 0.18f, 0.18f, 0.0f},                                // 118
  };
  const auto file = dir / "opaque.png";
  writePng(file, film, false);
  auto in = OIIO::ImageInput::open(file.string());
  ASSERT_TRUE(in) << OIIO::geterror();
  ASSERT_EQ(in->spec().nchannels, 3);  // no alpha channel at all
  EXPECT_EQ(in->spec().alpha_channel, -1);
  std::vector<unsigned char> px(3 * 3 * 2);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, px.data()));
  const std::vector<unsigned char> want = {188, 0, 255, 137, 85,  0, 188, 188, 188,  //
                                           7,   0, 0,   5,   255, 0, 118, 118, 118};
  EXPECT_EQ(px, want);
}

TEST(WritePng, UnwritableFolderNamesTheFile) {
  ScratchDir dir;
  test::writeText(dir / "plain_file", "not a folder");
  const auto file = dir / "plain_file" / "preview.png";
  try {
    writePng(file, makeFilm(), false);
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot write " + file.string()));
    EXPECT_THAT(e.what(), HasSubstr("Not a directory"));
  }
}

}  // namespace
}  // namespace ryan
