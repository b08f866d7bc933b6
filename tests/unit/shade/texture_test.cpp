// Texture sampling through OpenImageIO's TextureSystem (io/texture_lookup.h, in the module):
// texel centres, bilinear magnification in linear space, wrap modes, Filter::Nearest,
// KHR_texture_transform, and minification averaging over the footprint.
#include "io/texture_lookup.h"
#include "shade/shading.h"

#include <ryan/srgb.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace ryan::shade {
namespace {

// A scene with one w x h image whose texel (x, y) (row 0 = top) is value(x, y).
template <class F>
Scene sceneWithImage(int w, int h, F value) {
  Scene scene;
  Image img;
  img.name = "test";
  img.width = w;
  img.height = h;
  img.rgba.resize(static_cast<std::size_t>(w) * h * 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::u8vec4 v = value(x, y);
      for (int c = 0; c < 4; ++c) img.rgba[(y * w + x) * 4 + c] = v[c];
    }
  scene.images.push_back(img);
  return scene;
}

glm::u8vec4 distinct(int x, int y) {
  return glm::u8vec4(10 + 40 * x, 20 + 50 * y, 200 - 30 * x - 7 * y, 255 - 60 * y);
}

glm::vec4 linear(glm::u8vec4 v) { return glm::vec4(v) / 255.0f; }
glm::vec4 decoded(glm::u8vec4 v) {
  return {srgbToLinear(v.x / 255.0f), srgbToLinear(v.y / 255.0f), srgbToLinear(v.z / 255.0f),
          v.w / 255.0f};
}

void expectNear(const glm::vec4& a, const glm::vec4& b, float tol, const std::string& what) {
  for (int c = 0; c < 4; ++c) EXPECT_NEAR(a[c], b[c], tol) << what << " channel " << c;
}

// A point lookup (no footprint: the finest level's filter, as at magnification).
glm::vec4 sample(const Scene& s, const TextureRef& slot, glm::vec2 uv, bool srgb) {
  SurfaceInputs in;
  in.uv[0] = uv;
  in.uv[1] = glm::vec2(-7.0f);
  return sampleTexture(io::TextureLookup(s.images), slot, in, srgb);
}

// The reference the magnified lookups are checked against: glTF's bilinear filter by hand
// (texel centres at half-integers, wrapped per glTF's sampler, sRGB decoded first).
int wrapped(int i, int n, Wrap mode) {
  if (mode == Wrap::ClampToEdge) return std::clamp(i, 0, n - 1);
  if (mode == Wrap::MirroredRepeat) {
    const int m = ((i % (2 * n)) + 2 * n) % (2 * n);
    return m < n ? m : 2 * n - 1 - m;
  }
  return ((i % n) + n) % n;
}
glm::vec4 bilinear(const Image& img, const TextureRef& slot, glm::vec2 uv, bool srgb) {
  const float fx = uv.x * float(img.width) - 0.5f, fy = uv.y * float(img.height) - 0.5f;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  const float ax = fx - std::floor(fx), ay = fy - std::floor(fy);
  auto texel = [&](int x, int y) {
    const std::uint8_t* p =
        &img.rgba[(std::size_t(wrapped(y, img.height, slot.wrapT)) * std::size_t(img.width) +
                   std::size_t(wrapped(x, img.width, slot.wrapS))) *
                  4];
    const glm::u8vec4 v(p[0], p[1], p[2], p[3]);
    return srgb ? decoded(v) : linear(v);
  };
  return glm::mix(glm::mix(texel(x0, y0), texel(x0 + 1, y0), ax),
                  glm::mix(texel(x0, y0 + 1), texel(x0 + 1, y0 + 1), ax), ay);
}

TEST(Texture, ExactTexelsAtCentres) {
  const Scene scene = sceneWithImage(4, 3, distinct);
  TextureRef slot;
  slot.image = 0;
  for (Filter f : {Filter::Linear, Filter::Nearest}) {
    slot.magFilter = slot.minFilter = f;
    for (int y = 0; y < 3; ++y)
      for (int x = 0; x < 4; ++x) {
        const glm::vec2 uv((x + 0.5f) / 4.0f, (y + 0.5f) / 3.0f);
        const std::string at = "texel " + std::to_string(x) + "," + std::to_string(y);
        expectNear(sample(scene, slot, uv, false), linear(distinct(x, y)), 1e-6f, at);
        expectNear(sample(scene, slot, uv, true), decoded(distinct(x, y)), 1e-6f, at);
      }
  }
}

TEST(Texture, VPicksRowsFromTheTop) {
  // Row 0 (the top) red, row 1 blue: v = 0.25 is the top half.
  const Scene scene = sceneWithImage(1, 2, [](int, int y) {
    return y == 0 ? glm::u8vec4(255, 0, 0, 255) : glm::u8vec4(0, 0, 255, 255);
  });
  TextureRef slot;
  slot.image = 0;
  EXPECT_FLOAT_EQ(sample(scene, slot, {0.5f, 0.25f}, false).x, 1.0f);
  EXPECT_FLOAT_EQ(sample(scene, slot, {0.5f, 0.75f}, false).z, 1.0f);
}

TEST(Texture, BilinearMidpointIsTheLinearAverage) {
  const Scene scene = sceneWithImage(4, 3, distinct);
  TextureRef slot;
  slot.image = 0;
  // Halfway between the centres of texels (1, 1) and (2, 1); and the centre of 4 texels.
  const glm::vec2 mid(2.0f / 4.0f, 1.5f / 3.0f);
  const glm::vec2 quad(2.0f / 4.0f, 2.0f / 3.0f);
  for (bool srgb : {false, true}) {
    auto texel = [&](int x, int y) {
      return srgb ? decoded(distinct(x, y)) : linear(distinct(x, y));
    };
    expectNear(sample(scene, slot, mid, srgb), 0.5f * (texel(1, 1) + texel(2, 1)), 1e-6f, "mid");
    expectNear(sample(scene, slot, quad, srgb),
               0.25f * (texel(1, 1) + texel(2, 1) + texel(1, 2) + texel(2, 2)), 1e-6f, "quad");
  }
  // Filtering in linear space differs from decoding a filtered sRGB value.
  const glm::vec4 s = sample(scene, slot, mid, true);
  const float naive = srgbToLinear(0.5f * (distinct(1, 1).x + distinct(2, 1).x) / 255.0f);
  EXPECT_GT(std::abs(s.x - naive), 1e-3f);
}

TEST(Texture, WrapModes) {
  // 2 x 2: texel centres at 0.25 and 0.75, so u = -0.25 is the centre of virtual texel -1
  // and u = 1.25 of virtual texel 2.
  const Scene scene = sceneWithImage(2, 2, distinct);
  struct Case {
    Wrap wrap;
    int atMinus;  // the texel u = -0.25 reads
    int atPlus;   // the texel u = 1.25 reads
  };
  for (const Case& c : {Case{Wrap::Repeat, 1, 0}, Case{Wrap::ClampToEdge, 0, 1},
                        Case{Wrap::MirroredRepeat, 0, 1}}) {
    for (Filter f : {Filter::Linear, Filter::Nearest}) {
      TextureRef slot;
      slot.image = 0;
      slot.magFilter = f;
      slot.wrapS = c.wrap;
      slot.wrapT = Wrap::ClampToEdge;
      const std::string what = "wrap " + std::to_string(static_cast<int>(c.wrap));
      expectNear(sample(scene, slot, {-0.25f, 0.75f}, false), linear(distinct(c.atMinus, 1)), 1e-6f,
                 what + " u=-0.25");
      expectNear(sample(scene, slot, {1.25f, 0.75f}, false), linear(distinct(c.atPlus, 1)), 1e-6f,
                 what + " u=1.25");
      // The same along v with wrapT.
      slot.wrapS = Wrap::ClampToEdge;
      slot.wrapT = c.wrap;
      expectNear(sample(scene, slot, {0.25f, -0.25f}, false), linear(distinct(0, c.atMinus)), 1e-6f,
                 what + " v=-0.25");
      expectNear(sample(scene, slot, {0.25f, 1.25f}, false), linear(distinct(0, c.atPlus)), 1e-6f,
                 what + " v=1.25");
    }
  }
  // Repeat blends across the seam: u = 0 is halfway between texel 1 (wrapped) and texel 0.
  TextureRef slot;
  slot.image = 0;
  expectNear(sample(scene, slot, {0.0f, 0.25f}, false),
             0.5f * (linear(distinct(0, 0)) + linear(distinct(1, 0))), 1e-6f, "seam");
  // Huge and non-finite coordinates do not crash (no int overflow) and give a texel's colour.
  const glm::vec4 huge = sample(scene, slot, {3.0e9f, -1.0e12f}, false);
  EXPECT_TRUE(std::isfinite(huge.x));
  const glm::vec4 nan = sample(scene, slot, {NAN, 0.25f}, false);
  EXPECT_TRUE(std::isfinite(nan.x));
}

TEST(Texture, KhrTextureTransform) {
  const Scene scene =
      sceneWithImage(8, 8, [](int x, int y) { return glm::u8vec4(x * 30, y * 30, 0, 255); });
  // The extension's matrix T * R * S, with the rotation as implemented by the sample viewers
  // (glTF issue #1563): u' = cos*u + sin*v, v' = -sin*u + cos*v, before the offset.
  const float rot = 0.5f;
  const glm::vec2 offset(0.125f, 0.25f), scale(0.5f, 1.5f);
  const glm::mat3 t(1, 0, 0, 0, 1, 0, offset.x, offset.y, 1);
  const glm::mat3 r(std::cos(rot), -std::sin(rot), 0, std::sin(rot), std::cos(rot), 0, 0, 0, 1);
  const glm::mat3 s(scale.x, 0, 0, 0, scale.y, 0, 0, 0, 1);
  TextureRef slot;
  slot.image = 0;
  slot.magFilter = Filter::Nearest;
  slot.transform = t * r * s;
  const glm::vec2 uv(0.4f, 0.3f);
  // By hand: scale, rotate, offset.
  const glm::vec2 scaled(0.4f * 0.5f, 0.3f * 1.5f);  // (0.2, 0.45)
  const glm::vec2 rotated(std::cos(rot) * scaled.x + std::sin(rot) * scaled.y,
                          -std::sin(rot) * scaled.x + std::cos(rot) * scaled.y);
  const glm::vec2 expected = rotated + offset;
  const int ex = static_cast<int>(std::floor(expected.x * 8.0f));
  const int ey = static_cast<int>(std::floor(expected.y * 8.0f));
  ASSERT_GE(ex, 0);
  ASSERT_GE(ey, 0);
  expectNear(sample(scene, slot, uv, false), glm::vec4(ex * 30, ey * 30, 0, 255) / 255.0f, 1e-6f,
             "transformed");
  // Sanity: the untransformed lookup reads a different texel.
  slot.transform = glm::mat3(1.0f);
  EXPECT_NE(sample(scene, slot, uv, false), glm::vec4(ex * 30, ey * 30, 0, 255) / 255.0f);
}

TEST(Texture, TexCoordPicksTheSet) {
  const Scene scene = sceneWithImage(2, 1, distinct);
  TextureRef slot;
  slot.image = 0;
  slot.magFilter = Filter::Nearest;
  SurfaceInputs in;
  in.uv[0] = glm::vec2(0.25f, 0.5f);
  in.uv[1] = glm::vec2(0.75f, 0.5f);
  const io::TextureLookup textures(scene.images);
  expectNear(sampleTexture(textures, slot, in, false), linear(distinct(0, 0)), 1e-6f, "set 0");
  slot.texCoord = 1;
  expectNear(sampleTexture(textures, slot, in, false), linear(distinct(1, 0)), 1e-6f, "set 1");
}

TEST(Texture, InvalidSlotIsWhite) {
  const Scene scene = sceneWithImage(1, 1, distinct);
  TextureRef slot;
  EXPECT_EQ(sample(scene, slot, {0.5f, 0.5f}, true), glm::vec4(1.0f));
  slot.image = 3;  // out of range
  EXPECT_EQ(sample(scene, slot, {0.5f, 0.5f}, true), glm::vec4(1.0f));
}

TEST(Srgb, KnownValuesAndRoundTrip) {
  EXPECT_NEAR(srgbToLinear(0.5f), 0.21404f, 1e-5f);
  EXPECT_FLOAT_EQ(srgbToLinear(0.0f), 0.0f);
  EXPECT_NEAR(srgbToLinear(1.0f), 1.0f, 1e-6f);
  EXPECT_NEAR(linearToSrgb(0.21404114f), 0.5f, 1e-5f);
  EXPECT_NEAR(srgbToLinear(0.04045f), 0.04045f / 12.92f, 1e-9f);  // the linear segment
  for (int i = 0; i <= 1000; ++i) {
    const float v = i / 1000.0f;
    EXPECT_NEAR(linearToSrgb(srgbToLinear(v)), v, 2e-6f) << v;
    EXPECT_NEAR(srgbToLinear(linearToSrgb(v)), v, 2e-6f) << v;
  }
  // Continuous at the breakpoints.
  EXPECT_NEAR(linearToSrgb(0.0031308f), linearToSrgb(0.00313081f), 1e-6f);
}

// A 64 x 64 checker of single black and white texels, seen 16 texels to a pixel: what a
// pixel covers averages to mid grey (in linear values, sRGB decoded first: black and white
// decode to 0 and 1). Without the footprint each lookup lands on one texel (black or white:
// the aliasing of the former bilinear lookup at every scale); with it, the TextureSystem's
// MIP-mapped filter gives the grey.
TEST(Texture, AMinifiedCheckerAveragesToItsMeanWhereAPointLookupAliases) {
  const int n = 64;
  const Scene scene = sceneWithImage(n, n, [](int x, int y) {
    const std::uint8_t v = (x + y) % 2 ? 255 : 0;
    return glm::u8vec4(v, v, v, 255);
  });
  const io::TextureLookup textures(scene.images);
  TextureRef slot;
  slot.image = 0;
  const float texel = 1.0f / float(n), pixel = 16.0f * texel;
  float pointMin = 1.0f, pointMax = 0.0f;
  for (int i = 0; i < 16; ++i) {
    SurfaceInputs in;
    // Texel centres along a diagonal walk, off the MIP levels' texel grid.
    in.uv[0] = glm::vec2((float(3 * i) + 0.5f) * texel, (float(2 * i) + 0.5f) * texel);
    const float point = sampleTexture(textures, slot, in, false).x;
    pointMin = std::min(pointMin, point);
    pointMax = std::max(pointMax, point);
    in.duvdx[0] = {pixel, 0.0f};
    in.duvdy[0] = {0.0f, pixel};
    for (bool srgb : {false, true}) {
      const glm::vec4 f = sampleTexture(textures, slot, in, srgb);
      EXPECT_NEAR(f.x, 0.5f, 0.02f) << "lookup " << i << (srgb ? " srgb" : " linear");
      EXPECT_NEAR(f.y, f.x, 1e-6f);
      EXPECT_NEAR(f.w, 1.0f, 1e-6f);
    }
    // Anisotropic: 16 texels across, one along, still the mean.
    in.duvdy[0] = {0.0f, texel};
    EXPECT_NEAR(sampleTexture(textures, slot, in, false).x, 0.5f, 0.05f) << "aniso " << i;
  }
  EXPECT_EQ(pointMin, 0.0f);  // the point lookups alias: pure black and pure white
  EXPECT_EQ(pointMax, 1.0f);
}

// Magnified (a footprint under a texel: the finest level), the lookup is glTF's bilinear
// filter within 1e-4 (OIIO filters in float; 8-bit texels), for every wrap mode, sRGB
// decoded before filtering; Filter::Nearest is the closest texel.
TEST(Texture, MagnificationIsBilinearWithinATenThousandth) {
  const Scene scene = sceneWithImage(4, 3, distinct);
  const io::TextureLookup textures(scene.images);
  for (Wrap wrap : {Wrap::Repeat, Wrap::ClampToEdge, Wrap::MirroredRepeat})
    for (bool srgb : {false, true})
      for (const glm::vec2 uv : {glm::vec2(0.3f, 0.4f), glm::vec2(0.55f, 0.9f),
                                 glm::vec2(1.3f, -0.2f), glm::vec2(-0.6f, 1.7f)}) {
        TextureRef slot;
        slot.image = 0;
        slot.wrapS = slot.wrapT = wrap;
        SurfaceInputs in;
        in.uv[0] = uv;
        in.duvdx[0] = {1e-3f, 0.0f};
        in.duvdy[0] = {0.0f, 1e-3f};
        const std::string what = "wrap " + std::to_string(int(wrap)) + (srgb ? " srgb" : "");
        expectNear(sampleTexture(textures, slot, in, srgb),
                   bilinear(scene.images[0], slot, uv, srgb), 1e-4f, what);
        slot.magFilter = Filter::Nearest;
        const int x = wrapped(int(std::floor(uv.x * 4.0f)), 4, wrap);
        const int y = wrapped(int(std::floor(uv.y * 3.0f)), 3, wrap);
        expectNear(sampleTexture(textures, slot, in, srgb),
                   srgb ? decoded(distinct(x, y)) : linear(distinct(x, y)), 1e-6f,
                   what + " nearest");
      }
}

}  // namespace
}  // namespace ryan::shade
