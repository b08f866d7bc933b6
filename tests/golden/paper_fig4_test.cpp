// Fig. 4 (scenes/paper/fig4/): the number of highlights under boss, virtual-eye and blended
// illumination, and the blend (paper §3.3) without fireflies or a half-dark side, on the
// figure and with a lackey 100 degrees from the boss. The golden images are in paper_test.cpp.
#include "paper_render.h"
#include "support/exr_frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace {

using ryan::test::objectId;
using ryan::test::render;
using ryan::test::variantShot;
using Frame = ryan::test::ExrFrame;
constexpr auto* readRenderedFrame = &ryan::test::readExrFrame;

// Sizes of the 8-connected components of `mask` (w × h) with at least `minSize` pixels,
// largest first.
std::vector<int> blobs(const std::vector<char>& mask, int w, int h, int minSize) {
  std::vector<char> seen(mask.size(), 0);
  std::vector<int> sizes;
  for (std::size_t s = 0; s < mask.size(); ++s) {
    if (!mask[s] || seen[s]) continue;
    int n = 0;
    std::vector<std::size_t> stack{s};
    seen[s] = 1;
    while (!stack.empty()) {
      const std::size_t i = stack.back();
      stack.pop_back();
      ++n;
      const int x = int(i % std::size_t(w)), y = int(i / std::size_t(w));
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const std::size_t j = std::size_t(ny) * std::size_t(w) + std::size_t(nx);
          if (mask[j] && !seen[j]) {
            seen[j] = 1;
            stack.push_back(j);
          }
        }
    }
    if (n >= minSize) sizes.push_back(n);
  }
  std::sort(sizes.rbegin(), sizes.rend());
  return sizes;
}

// Highlights: pixels of object `id` brighter than `threshold` (linear luminance).
std::vector<int> highlights(const Frame& f, float id, float threshold) {
  std::vector<char> mask(f.r.size(), 0);
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = f.id[i] == id && f.lum(i) > threshold;
  return blobs(mask, f.w, f.h, 2);
}

// The 99.9th percentile of the linear luminance over an image's pixels, and its maximum.
std::pair<float, float> brightest(const Frame& f) {
  std::vector<float> l(f.r.size());
  for (std::size_t i = 0; i < l.size(); ++i) l[i] = f.lum(i);
  std::sort(l.begin(), l.end());
  return {l.empty() ? 0.0f : l[std::size_t(0.999 * double(l.size() - 1))],
          l.empty() ? 0.0f : l.back()};
}

}  // namespace

// Fig. 4: boss illumination and the virtual eye each give two highlights (one per spotlight);
// blending the boss's and the lackey's shading gives four, each attenuated.
TEST(PaperFigure, Fig4BlendedIlluminationShowsFourHighlightsTheOthersTwo) {
  const float ball = float(objectId("scenes/paper/fig4/fig4.glb", "Ball"));
  const Frame b =
      readRenderedFrame(render("scenes/paper/fig4/4b.yaml", "paper-fig4b").exr.string());
  const Frame c =
      readRenderedFrame(render("scenes/paper/fig4/4c.yaml", "paper-fig4c").exr.string());
  const Frame d =
      readRenderedFrame(render("scenes/paper/fig4/4d.yaml", "paper-fig4d").exr.string());
  const auto hb = highlights(b, ball, 0.5f), hc = highlights(c, ball, 0.5f),
             hd = highlights(d, ball, 0.5f);
  std::printf("fig4: highlights (px, luminance > 0.5): 4b %zu, 4c %zu, 4d %zu\n", hb.size(),
              hc.size(), hd.size());
  EXPECT_EQ(hb.size(), 2u);
  EXPECT_EQ(hc.size(), 2u);
  EXPECT_EQ(hd.size(), 4u);
}

// §3.3 without fireflies: the blend of Fig. 4d, and of the same scene with the lackey 100
// degrees round the ball from the boss (the boss sees much of the ball the lackey does not),
// at 16 samples: its 99.9th percentile pixel is no brighter than the brightest pixel of the
// boss-lit (4b) and the virtual-eye (4c) renders; and, at the 100-degree lackey, the side of the
// ball the lackey does not see is as bright as the boss-lit image there, not half as bright.
TEST(PaperFigure, Fig4BlendHasNoFirefliesAndNoHalfDarkSideWithAFarLackey) {
  const float ball = float(objectId("scenes/paper/fig4/fig4.glb", "Ball"));
  const std::string far = "eye: [3.94, 0, -0.69]";  // 100 degrees from the boss's (0, 0, 4)
  for (const bool farLackey : {false, true}) {
    SCOPED_TRACE(farLackey ? "100-degree lackey" : "Fig. 4");
    std::vector<std::pair<std::string, std::string>> lackey;
    if (farLackey) lackey.emplace_back("eye: [3.76, 0, 1.37]", far);
    const std::string tag = farLackey ? "paper-fig4-far" : "paper-fig4-ff";
    auto renderAs = [&](const std::string& shot, const std::string& mode) {
      auto edits = lackey;
      edits.emplace_back("\nillumination: blend", "\nillumination: " + mode);
      return readRenderedFrame(
          render(variantShot(shot, tag + "-" + mode, edits).string(), tag + "-" + mode)
              .exr.string());
    };
    const Frame blend = renderAs("scenes/paper/fig4/4d.yaml", "blend");
    const Frame boss = renderAs("scenes/paper/fig4/4d.yaml", "boss");
    const Frame virt = renderAs("scenes/paper/fig4/4d.yaml", "virtual");
    const auto [pb, mb] = brightest(boss);
    const auto [pv, mv] = brightest(virt);
    const auto [pd, md] = brightest(blend);
    // On the left of the ball as the boss sees it (x < 0.4 w), the side facing away from a
    // lackey on the right: blend / boss-lit, mean over lit ball pixels.
    double ratio = 0.0;
    long n = 0;
    for (std::size_t i = 0; i < blend.r.size(); ++i)
      if (blend.id[i] == ball && boss.id[i] == ball && boss.lum(i) > 0.02f &&
          int(i % std::size_t(blend.w)) < blend.w * 2 / 5) {
        ratio += double(blend.lum(i) / boss.lum(i));
        ++n;
      }
    ratio /= double(std::max(n, 1L));
    std::printf(
        "fig4%s: luminance p99.9 / max: blend %.3f / %.3f, boss %.3f / %.3f, virtual %.3f / "
        "%.3f; blend / boss on the ball's left %.3f (%ld px)\n",
        farLackey ? " (100-degree lackey)" : "", pd, md, pb, mb, pv, mv, ratio, n);
    EXPECT_LE(pd, std::max(mb, mv));
    if (farLackey) {
      EXPECT_GT(n, 300);
      EXPECT_GT(ratio, 0.9);
    }
  }
}

namespace {

// The 99.9th percentile of `l` (sorted copy).
float percentile999(std::vector<float> l) {
  std::sort(l.begin(), l.end());
  return l.empty() ? 0.0f : l[std::size_t(0.999 * double(l.size() - 1))];
}

// Per pixel, the larger linear luminance of `a` and `b`.
std::vector<float> brighterOf(const Frame& a, const Frame& b) {
  std::vector<float> m(a.r.size());
  for (std::size_t i = 0; i < m.size(); ++i) m[i] = std::max(a.lum(i), b.lum(i));
  return m;
}

}  // namespace

// §3.3's blend against the views it blends, per pixel, on Fig. 4 and with the 100-degree
// lackey (docs/projection-model.md "Blended illumination: how bright"). "Lackey-lit" is the
// same deformed ball shaded from the lackey's eye alone: a shade-only lackey at that eye takes
// the boss's share (weights 0.5 + 0.5), so nothing moves and every point sees only that eye.
// - The strict reading, p99.9(blend) <= p99.9 of the per-pixel max of the boss-lit and
//   virtual-eye renders, holds with the far lackey. On Fig. 4 it cannot: the lackey sees the
//   front of the ball at 78 degrees from its normal, where GGX's grazing peak (Smith's
//   1 / (4 N.L N.V) and Schlick's Fresnel) is 14x the boss's; neither the boss nor the virtual
//   eye has a highlight there. Measured, not asserted (printed).
// - On both: the blend's bright tail is the views' own. p99.9(blend) <= p99.9 of the per-pixel
//   max of boss-lit and lackey-lit, and at most 0.1 % of the pixels exceed that max by more
//   than 1 % + 0.01 (a convex blend of two shadings exceeds neither, but for antialiasing
//   where their order swaps inside a pixel).
// Measured when written (p99.9 of blend; of max(boss, virtual); of max(boss, lackey-lit), pixels
// above it): Fig. 4 2.79; 1.65; 5.46, 0. 100-degree lackey 0.50; 1.13; 0.62, 0.
TEST(PaperFigure, Fig4BlendIsNoBrighterThanTheViewsItBlends) {
  for (const bool farLackey : {false, true}) {
    SCOPED_TRACE(farLackey ? "100-degree lackey" : "Fig. 4");
    const std::string eye = farLackey ? "eye: [3.94, 0, -0.69]" : "eye: [3.76, 0, 1.37]";
    const std::string tag = farLackey ? "paper-fig4-far-max" : "paper-fig4-max";
    auto renderAs = [&](const std::string& mode, const std::string& extraLackey) {
      std::vector<std::pair<std::string, std::string>> edits;
      if (farLackey) edits.emplace_back("eye: [3.76, 0, 1.37]", eye);
      edits.emplace_back("\nillumination: blend", extraLackey + "\nillumination: " + mode);
      const std::string t = tag + "-" + mode + (extraLackey.empty() ? "" : "-lackey-lit");
      return readRenderedFrame(
          render(variantShot("scenes/paper/fig4/4d.yaml", t, edits).string(), t).exr.string());
    };
    const std::string shadeOnly = "\n  - {name: lackey_lit, " + eye +
                                  ", target: [0, 0, 0], deform: false, weights: {gain: 0.5}}";
    const Frame blend = renderAs("blend", ""), boss = renderAs("boss", ""),
                virt = renderAs("virtual", ""), lit = renderAs("blend", shadeOnly);
    ASSERT_EQ(blend.z, lit.z);  // the shade-only lackey moves nothing
    std::vector<float> b(blend.r.size());
    for (std::size_t i = 0; i < b.size(); ++i) b[i] = blend.lum(i);
    const std::vector<float> eyes = brighterOf(boss, virt), views = brighterOf(boss, lit);
    long over = 0, overEyes = 0;
    for (std::size_t i = 0; i < b.size(); ++i) {
      over += b[i] > 1.01f * views[i] + 0.01f;
      overEyes += b[i] > 1.01f * eyes[i] + 0.01f;
    }
    const float pd = percentile999(b), pe = percentile999(eyes), pv = percentile999(views);
    std::printf(
        "fig4%s: p99.9 luminance: blend %.3f; max(boss, virtual) %.3f (%ld px above it); "
        "max(boss, lackey-lit) %.3f (%ld px above it, of %zu)\n",
        farLackey ? " (100-degree lackey)" : "", pd, pe, overEyes, pv, over, b.size());
    if (farLackey) {
      EXPECT_LE(pd, pe);
    }
    EXPECT_LE(pd, pv);
    EXPECT_LE(double(over), 0.001 * double(b.size()));
  }
}
