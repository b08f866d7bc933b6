// Golden images of the paper's figures (scenes/paper/figN/, docs/gallery.md) at 320 × 180,
// and, per figure, the visual property the figure is about, measured on the rendered images:
// Fig. 8 rim pixels brighter with the geometry unchanged, Fig. 9 where the shadow falls,
// Fig. 10 the figure reflected twice in the sphere, Fig. 5 the table, floor, walls and ceiling
// kept in place by constraints, Fig. 6 a pillar with the lackey's look moved over to F_t and
// both constraint frames drawn, Fig. 3 the ghosts trailing where the runner was, fading with
// their opacity. Fig. 4's highlights and blend: paper_fig4_test.cpp.
// `./dev golden-update` (RYAN_GOLDEN_UPDATE=1) rewrites the references; look at each one.
#include "paper_render.h"
#include "support/exr_frame.h"
#include "support/golden.h"

#include <ryan/boss_camera.h>
#include <ryan/job.h>
#include <ryan/srgb.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct PaperCase {
  std::string name;  // reference file stem
  std::string shot;  // relative to the repo
  ryan::ViewSpec::Kind view = ryan::ViewSpec::Kind::Boss;
};

using ryan::test::objectId;
using ryan::test::render;
using ryan::test::Rendered;
using Frame = ryan::test::ExrFrame;
constexpr auto* readRenderedFrame = &ryan::test::readExrFrame;

// The reflected figure's shirt on the sphere: the widths of the runs of image columns holding
// an orange pixel (red well over blue) of object `id`, runs split by gaps of more than 3
// columns; runs of at least 3 columns.
std::vector<int> orangeRuns(const Frame& f, float id) {
  std::vector<char> column(std::size_t(f.w), 0);
  for (std::size_t i = 0; i < f.r.size(); ++i)
    if (f.id[i] == id && f.r[i] > 0.04f && f.r[i] > 1.6f * f.b[i]) column[i % std::size_t(f.w)] = 1;
  std::vector<int> runs;
  int start = -1, last = -100;
  for (int x = 0; x < f.w; ++x) {
    if (!column[std::size_t(x)]) continue;
    if (x - last > 4) {
      if (start >= 0 && last - start + 1 >= 3) runs.push_back(last - start + 1);
      start = x;
    }
    last = x;
  }
  if (start >= 0 && last - start + 1 >= 3) runs.push_back(last - start + 1);
  return runs;
}

// Shadow pixels: object `id` (the floor) darker than `threshold`.
std::vector<char> shadowOn(const Frame& f, float id, float threshold) {
  std::vector<char> mask(f.r.size(), 0);
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = f.id[i] == id && f.lum(i) < threshold;
  return mask;
}

struct SetCompare {
  long a = 0, b = 0, both = 0;
  double iou() const { return a + b - both > 0 ? double(both) / double(a + b - both) : 1.0; }
};

SetCompare compareSets(const std::vector<char>& a, const std::vector<char>& b) {
  SetCompare c;
  for (std::size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    c.a += a[i];
    c.b += b[i];
    c.both += a[i] && b[i];
  }
  return c;
}

// The figure's silhouette band in `f`: pixels of an object other than `floor` (and not the
// background, id 0) with a pixel of the floor, the background or the image border within
// `radius` pixels (Chebyshev).
std::vector<char> silhouetteBand(const Frame& f, float floor, int radius) {
  auto figure = [&](int x, int y) {
    if (x < 0 || y < 0 || x >= f.w || y >= f.h) return false;
    const float id = f.id[std::size_t(y) * std::size_t(f.w) + std::size_t(x)];
    return id != 0.0f && id != floor;
  };
  std::vector<char> band(f.id.size(), 0);
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < f.w; ++x) {
      if (!figure(x, y)) continue;
      bool edge = false;
      for (int dy = -radius; dy <= radius && !edge; ++dy)
        for (int dx = -radius; dx <= radius && !edge; ++dx) edge = !figure(x + dx, y + dy);
      band[std::size_t(y) * std::size_t(f.w) + std::size_t(x)] = edge;
    }
  return band;
}

}  // namespace

class PaperGolden : public ::testing::TestWithParam<PaperCase> {};

TEST_P(PaperGolden, MatchesReference) {
  const PaperCase& c = GetParam();
  const Rendered r = render(c.shot, c.name, c.view);
  ASSERT_FALSE(r.png.empty());
  ASSERT_FALSE(r.exr.empty());
  const fs::path out = r.exr.parent_path();
  ryan::test::expectMatchesGolden(c.name, r.png, r.exr, out);
}

INSTANTIATE_TEST_SUITE_P(
    Paper, PaperGolden,
    ::testing::Values(PaperCase{"paper_fig3", "scenes/paper/fig3/shot.yaml"},
                      PaperCase{"paper_fig4b", "scenes/paper/fig4/4b.yaml"},
                      PaperCase{"paper_fig4c", "scenes/paper/fig4/4c.yaml"},
                      PaperCase{"paper_fig4d", "scenes/paper/fig4/4d.yaml"},
                      PaperCase{"paper_fig10", "scenes/paper/fig10/shot.yaml"},
                      PaperCase{"paper_fig9_deformed", "scenes/paper/fig9/deformed.yaml"},
                      PaperCase{"paper_fig9_undeformed", "scenes/paper/fig9/undeformed.yaml"},
                      PaperCase{"paper_fig8_boss", "scenes/paper/fig8/boss.yaml"},
                      PaperCase{"paper_fig8_rim", "scenes/paper/fig8/rim.yaml"},
                      PaperCase{"paper_fig5_constrained", "scenes/paper/fig5/constrained.yaml"},
                      PaperCase{"paper_fig5_unconstrained", "scenes/paper/fig5/unconstrained.yaml"},
                      PaperCase{"paper_fig6", "scenes/paper/fig6/shot.yaml"},
                      PaperCase{"paper_fig6_overview", "scenes/paper/fig6/shot.yaml",
                                ryan::ViewSpec::Kind::Overview}),
    [](const auto& info) { return info.param.name; });

// Fig. 10: the lackey sees the sphere from the other side of the figure; blended, the sphere
// shows the figure's orange shirt in two separate column ranges, the linear view in one.
TEST(PaperFigure, Fig10MirrorSphereShowsTheFigureTwice) {
  const float sphere = float(objectId("scenes/paper/fig10/fig10.glb", "Sphere"));
  const std::string shot = "scenes/paper/fig10/shot.yaml";
  const Frame boss = readRenderedFrame(render(shot, "paper-fig10").exr.string());
  const Frame linear = readRenderedFrame(
      render(shot, "paper-fig10-linear", ryan::ViewSpec::Kind::Linear).exr.string());
  const auto twice = orangeRuns(boss, sphere), once = orangeRuns(linear, sphere);
  std::printf("fig10: reflected shirt in %zu column runs (linear view: %zu)\n", twice.size(),
              once.size());
  EXPECT_EQ(twice.size(), 2u);
  EXPECT_EQ(once.size(), 1u);
}

// Fig. 9: shadows cast by the deformed tower fall elsewhere (and are larger) than those of the
// undeformed tower; the undeformed shadow is the linear view's, but for what the moved tower
// now hides.
TEST(PaperFigure, Fig9DeformedShadowsMoveUndeformedOnesStay) {
  const float floor = float(objectId("scenes/paper/fig9/fig9.glb", "Floor"));
  const Frame def =
      readRenderedFrame(render("scenes/paper/fig9/deformed.yaml", "paper-fig9d").exr.string());
  const Frame und =
      readRenderedFrame(render("scenes/paper/fig9/undeformed.yaml", "paper-fig9u").exr.string());
  const Frame lin = readRenderedFrame(
      render("scenes/paper/fig9/undeformed.yaml", "paper-fig9l", ryan::ViewSpec::Kind::Linear)
          .exr.string());
  const auto sd = shadowOn(def, floor, 0.1f), su = shadowOn(und, floor, 0.1f),
             sl = shadowOn(lin, floor, 0.1f);
  const SetCompare du = compareSets(sd, su), ul = compareSets(su, sl);
  std::printf(
      "fig9: shadow px deformed %ld, undeformed %ld, both %ld (IoU %.3f); "
      "undeformed vs linear IoU %.3f\n",
      du.a, du.b, du.both, du.iou(), ul.iou());
  EXPECT_GT(du.b, 300);
  EXPECT_GT(du.a, 2 * du.b);
  EXPECT_LT(du.iou(), 0.2);
  EXPECT_GT(ul.iou(), 0.75);
}

// Fig. 8: shade-only lackeys move nothing (depth and object id equal without them), and the
// surfaces facing them, the figure's edges as the boss sees it, get brighter: a rim light,
// visible at a glance. Measured in 8-bit sRGB of the linear luminance against the boss-lit
// shot: at least 25 % of the silhouette band's pixels (3 px deep) brighten by 30/255 or more,
// by 20/255 on average, and the rest of the figure at most a third as often (the light is at
// the rim). Measured when written: 38.2 %, +34.6 / 255, the rest 5.5 % (before the glossy
// figure and the lackeys behind it: 0.5 %, +2.3 / 255).
TEST(PaperFigure, Fig8ShadeOnlyLackeysBrightenTheRimAndMoveNothing) {
  const std::string glb = "scenes/paper/fig8/fig8.glb";
  const float floor = float(objectId(glb, "Floor"));
  const Frame boss =
      readRenderedFrame(render("scenes/paper/fig8/boss.yaml", "paper-fig8b").exr.string());
  const Frame rim =
      readRenderedFrame(render("scenes/paper/fig8/rim.yaml", "paper-fig8r").exr.string());
  ASSERT_EQ(boss.r.size(), rim.r.size());
  ASSERT_FALSE(boss.r.empty());
  const std::vector<char> band = silhouetteBand(boss, floor, 3);
  long moved = 0, figure = 0, brighter = 0, darker = 0, edge = 0;
  long inBand = 0, bandLit = 0, inner = 0, innerLit = 0;
  double edgeBoss = 0, edgeRim = 0, bandGain = 0;
  for (std::size_t i = 0; i < boss.r.size(); ++i) {
    moved += boss.z[i] != rim.z[i] || boss.id[i] != rim.id[i];
    if (boss.id[i] == 0.0f || boss.id[i] == floor) continue;
    ++figure;
    brighter += rim.lum(i) > boss.lum(i) + 0.02f;
    darker += rim.lum(i) < boss.lum(i) - 0.02f;
    if (std::abs(boss.nx[i]) > 0.8f) {  // facing sideways: the figure's edges
      ++edge;
      edgeBoss += std::min(boss.lum(i), 1.0f);
      edgeRim += std::min(rim.lum(i), 1.0f);
    }
    const int gain = int(ryan::encodeSrgb8(rim.lum(i))) - int(ryan::encodeSrgb8(boss.lum(i)));
    if (band[i]) {
      ++inBand;
      bandLit += gain >= 30;
      bandGain += gain;
    } else {
      ++inner;
      innerLit += gain >= 30;
    }
  }
  const double bandShare = double(bandLit) / double(std::max(inBand, 1L));
  const double innerShare = double(innerLit) / double(std::max(inner, 1L));
  std::printf(
      "fig8: %ld px moved; figure %ld px, %ld brighter, %ld darker; edges %ld px, "
      "mean luminance %.4f -> %.4f; silhouette band %ld px, %.1f %% brighter by >= 30/255 "
      "(mean %+.1f / 255), the rest %ld px, %.1f %%\n",
      moved, figure, brighter, darker, edge, edgeBoss / double(std::max(edge, 1L)),
      edgeRim / double(std::max(edge, 1L)), inBand, 100.0 * bandShare,
      bandGain / double(std::max(inBand, 1L)), inner, 100.0 * innerShare);
  EXPECT_EQ(moved, 0);
  EXPECT_GT(figure, 2000);
  EXPECT_GT(brighter, 200);
  EXPECT_LT(darker, brighter / 10);
  EXPECT_GT(edge, 300);
  EXPECT_GT(edgeRim, 1.08 * edgeBoss);
  EXPECT_GT(inBand, 1000);
  EXPECT_GE(bandShare, 0.25);
  EXPECT_GE(bandGain / double(std::max(inBand, 1L)), 20.0);
  EXPECT_LE(innerShare, bandShare / 3.0);
}

// Fig. 5: under a strong lackey acting on the table, back wall and ceiling (the floor is the
// undeformed rest of the scene), the constraints keep the table about where the boss sees it
// and the back wall and ceiling exactly (object-id overlap with the linear view): each
// of those is two triangles spanned by their anchor frames, and a constraint, affine in screen
// space, puts the triangle its frame spans exactly on the boss's view of it; only what the
// table covers differs. Without them the table flies off and the wall and ceiling cave in.
TEST(PaperFigure, Fig5ConstraintsKeepTheTableAndTheWallsInPlace) {
  const std::string glb = "scenes/paper/fig5/fig5.glb";
  const Frame pinned =
      readRenderedFrame(render("scenes/paper/fig5/constrained.yaml", "paper-fig5c").exr.string());
  const Frame loose =
      readRenderedFrame(render("scenes/paper/fig5/unconstrained.yaml", "paper-fig5u").exr.string());
  const Frame linear = readRenderedFrame(
      render("scenes/paper/fig5/constrained.yaml", "paper-fig5l", ryan::ViewSpec::Kind::Linear)
          .exr.string());
  // The pixels of node `name`, or of its two triangles `nameA` and `nameB`.
  auto mask = [&](const Frame& f, const std::string& name, bool halves) {
    const float a = float(objectId(glb, halves ? name + "A" : name));
    const float b = halves ? float(objectId(glb, name + "B")) : a;
    std::vector<char> m(f.id.size(), 0);
    for (std::size_t i = 0; i < m.size(); ++i) m[i] = f.id[i] == a || f.id[i] == b;
    return m;
  };
  const auto tableLinear = mask(linear, "Table", false), tablePinned = mask(pinned, "Table", false),
             tableLoose = mask(loose, "Table", false);
  // IoU of a surface with the linear view, over the pixels where neither image shows the table
  // (the table in front of it moves in both renders).
  auto surface = [&](const std::string& name) {
    auto lin = mask(linear, name, true), with = mask(pinned, name, true),
         without = mask(loose, name, true), lin2 = lin;
    for (std::size_t i = 0; i < lin.size(); ++i) {
      if (tableLinear[i] || tablePinned[i]) lin[i] = with[i] = 0;
      if (tableLinear[i] || tableLoose[i]) lin2[i] = without[i] = 0;
    }
    return std::pair{compareSets(with, lin), compareSets(without, lin2)};
  };
  const SetCompare tp = compareSets(tablePinned, tableLinear),
                   tl = compareSets(tableLoose, tableLinear);
  const auto [wp, wl] = surface("BackWall");
  const auto [cp, cl] = surface("Ceiling");
  const auto [fp, fl] = surface("Floor");
  std::printf(
      "fig5: IoU with the linear view, constrained vs unconstrained: table %.3f vs %.3f (%ld px "
      "linear); where the table is in neither image: back wall %.3f vs %.3f, ceiling %.3f vs "
      "%.3f, floor %.3f vs %.3f (%.3f of its pixels the linear view's)\n",
      tp.iou(), tl.iou(), tp.b, wp.iou(), wl.iou(), cp.iou(), cl.iou(), fp.iou(), fl.iou(),
      double(fl.both) / double(std::max(fl.a, 1L)));
  EXPECT_GT(tp.b, 800);
  EXPECT_GT(tp.iou(), 0.4);  // about in place, drawn as the lackey sees it
  EXPECT_LT(tl.iou(), 0.2);  // flies off
  for (const auto& [what, with, without] :
       {std::tuple{"back wall", wp, wl}, std::tuple{"ceiling", cp, cl}}) {
    EXPECT_GT(with.b, 3000) << what;
    EXPECT_GT(with.iou(), 0.98) << what;  // exact but for edge pixels
    EXPECT_LT(without.iou(), 0.7) << what;
  }
  // The floor is not influenced by the lackey: undeformed in both, the rest of the scene the
  // wall and ceiling cave into. Without constraints they cover some of it, but every floor
  // pixel left is one of the linear view's.
  EXPECT_GT(fp.b, 3000);
  EXPECT_GT(fp.iou(), 0.98);
  EXPECT_GT(double(fl.both) / double(std::max(fl.a, 1L)), 0.98);
}

// Where the view camera of an EXR (its worldToNDC metadata) puts world point `p`, in pixels.
glm::dvec2 pixelOf(const fs::path& exr, const glm::dvec3& p) {
  const glm::dmat4 clip(ryan::test::readExrMatrix(exr.string(), "ryanrender:worldToClip"));
  const glm::dvec4 q = clip * glm::dvec4(p, 1.0);
  const ryan::test::ExrFrame size = readRenderedFrame(exr.string());
  return {(0.5 * q.x / q.w + 0.5) * size.w, (0.5 - 0.5 * q.y / q.w) * size.h};
}

// Fig. 6b, the position constraint's defining property measured on the images: the pillar
// in the boss view is the lackey's view of it (Fig. 6a), moved over so that F_f's origin, as
// the lackey sees it, is where the boss sees F_t's. The lackey view's pillar shifted by that
// offset covers the boss view's (IoU), the linear view's shifted the same way does not (its
// look is the boss's). `overlay: frames` draws F_t's axes (full red) at F_t and F_f's
// (half red) where the unconstrained pillar would have been, as the figure does; the
// overview shows both frames too.
TEST(PaperFigure, Fig6PillarKeepsTheLackeysLookMovedOverToTheTargetFrame) {
  const std::string shot = "scenes/paper/fig6/shot.yaml", glb = "scenes/paper/fig6/fig6.glb";
  const float pillar = float(objectId(glb, "Pillar"));
  const Rendered bossR = render(shot, "paper-fig6");
  const Rendered lackeyR = render(shot, "paper-fig6-lackey", ryan::ViewSpec::Kind::Lackey, "high");
  const Rendered linearR = render(shot, "paper-fig6-linear", ryan::ViewSpec::Kind::Linear);
  const Frame boss = readRenderedFrame(bossR.exr.string());
  const Frame lackey = readRenderedFrame(lackeyR.exr.string());
  const Frame linear = readRenderedFrame(linearR.exr.string());
  const Frame overview = readRenderedFrame(
      render(shot, "paper-fig6-overview", ryan::ViewSpec::Kind::Overview).exr.string());
  const ryan::Scene scene = ryan::loadScene(fs::path(RYAN_SOURCE_DIR) / glb);
  glm::dvec3 from(0.0), to(0.0);
  for (const auto& n : scene.nodes) {
    if (n.name == "PillarFrom") from = glm::dvec3(n.world[3]);
    if (n.name == "PillarTo") to = glm::dvec3(n.world[3]);
  }
  const glm::dvec2 target = pixelOf(bossR.exr, to), seen = pixelOf(lackeyR.exr, from),
                   plain = pixelOf(linearR.exr, from);
  // IoU of the boss view's pillar with `f`'s moved by `shift` pixels.
  auto shiftedIoU = [&](const Frame& f, glm::dvec2 shift, long& n) {
    const int dx = int(std::lround(shift.x)), dy = int(std::lround(shift.y));
    SetCompare c;
    for (int y = 0; y < boss.h; ++y)
      for (int x = 0; x < boss.w; ++x) {
        const int sx = x - dx, sy = y - dy;
        const bool a = boss.id[std::size_t(y * boss.w + x)] == pillar;
        const bool b = sx >= 0 && sy >= 0 && sx < f.w && sy < f.h &&
                       f.id[std::size_t(sy * f.w + sx)] == pillar;
        c.a += a;
        c.b += b;
        c.both += a && b;
      }
    n = c.b;
    return c.iou();
  };
  long nLackey = 0, nLinear = 0;
  const double iouLackey = shiftedIoU(lackey, target - seen, nLackey);
  const double iouLinear = shiftedIoU(linear, target - plain, nLinear);
  // Cross hairs: full-red pixels near F_t, half-red ones near where the lackey shows F_f.
  auto reds = [](const Frame& f, glm::dvec2 at, bool full) {
    long n = 0;
    for (int y = 0; y < f.h; ++y)
      for (int x = 0; x < f.w; ++x) {
        if (glm::length(glm::dvec2(x, y) - at) > 30.0) continue;
        const std::size_t i = std::size_t(y * f.w + x);
        const float r = f.r[i], g = f.g[i], b = f.b[i];
        n += full ? r > 0.6f && g < 0.12f && b < 0.12f
                  : r > 0.3f && r < 0.6f && g < 0.08f && b < 0.08f;
      }
    return n;
  };
  const long atTarget = reds(boss, target, true), atFrom = reds(boss, seen, false);
  long bright = 0, dim = 0;
  for (std::size_t i = 0; i < overview.r.size(); ++i) {
    const float r = overview.r[i], g = overview.g[i], b = overview.b[i];
    bright += r > 0.6f && g < 0.12f && b < 0.12f;
    dim += r > 0.3f && r < 0.6f && g < 0.08f && b < 0.08f;
  }
  std::printf(
      "fig6: F_t at px (%.1f, %.1f), F_f through the lackey at (%.1f, %.1f); boss pillar vs "
      "lackey pillar moved over: IoU %.3f (%ld px), vs linear pillar moved over: IoU %.3f (%ld "
      "px); overlay red px at F_t %ld, half-red at F_f %ld; overview %ld full-red, %ld "
      "half-red\n",
      target.x, target.y, seen.x, seen.y, iouLackey, nLackey, iouLinear, nLinear, atTarget, atFrom,
      bright, dim);
  EXPECT_GT(nLackey, 300);
  EXPECT_GT(iouLackey, 0.9);
  EXPECT_LT(iouLinear, iouLackey - 0.15);
  EXPECT_GE(atTarget, 8);
  EXPECT_GE(atFrom, 8);
  EXPECT_GE(bright, 8);
  EXPECT_GE(dim, 4);
}

// Fig. 3: ghosting. The shot's three ghosts (offsets -2, -4, -6 frames, opacity 0.5, 0.3,
// 0.15) against the same shot without them (cleared in code). The runner is at x = -3 + 6 t;
// frame f is t = 0.6 + (f - 1) / 24.
namespace {

ryan::Shot fig3Shot() {
  return ryan::loadShot(fs::path(RYAN_SOURCE_DIR) / "scenes/paper/fig3/shot.yaml");
}

Rendered renderFig3WithoutGhosts(const std::string& tag) {
  const fs::path out = fs::path(RYAN_BINARY_DIR) / "golden-out" / tag;
  fs::remove_all(out);
  ryan::RunOptions opt;
  opt.outputDir = out;
  opt.frames = ryan::FrameRange{1, 1, 1};
  opt.aovs = std::vector<ryan::Aov>{ryan::Aov::Depth, ryan::Aov::Normal, ryan::Aov::ObjectId};
  ryan::Shot shot = fig3Shot();
  shot.ghosts.clear();
  const ryan::RunReport report = ryan::runShot(shot, opt);
  Rendered r;
  if (report.frames.size() != 1) {
    ADD_FAILURE() << "fig3: " << report.frames.size() << " frames rendered";
    return r;
  }
  for (const auto& f : report.frames[0].files) (f.extension() == ".png" ? r.png : r.exr) = f;
  return r;
}

double runnerX(double frame) { return -3.0 + 6.0 * (0.6 + (frame - 1.0) / 24.0); }

}  // namespace

// The ghosts' feet (painted weight 0 below y = 0.2: the lackey moves nothing there) are where
// the runner was 2, 4 and 6 frames ago, and each ghost is fainter than the one before it.
TEST(PaperFigure, Fig3GhostsTrailAtTheEarlierPositionsFadingWithTheirOpacity) {
  const float runner = float(objectId("scenes/paper/fig3/fig3.glb", "Runner"));
  const Frame ghosts =
      readRenderedFrame(render("scenes/paper/fig3/shot.yaml", "paper-fig3").exr.string());
  const Frame plain = readRenderedFrame(renderFig3WithoutGhosts("paper-fig3-plain").exr.string());
  ASSERT_EQ(ghosts.w, 320);
  ASSERT_EQ(plain.w, 320);
  const ryan::Shot shot = fig3Shot();
  ASSERT_EQ(shot.ghosts.size(), 3u);
  const ryan::Scene scene = ryan::loadScene(shot.scene);
  const ryan::Camera boss = ryan::resolveBossCamera(shot, scene);
  auto column = [&](double x, double y) {
    glm::vec4 q = boss.worldToScreen() * glm::vec4(float(x), float(y), 0.0f, 1.0f);
    return glm::vec2(q.x / q.w * 320.0f, (1.0f - q.y / q.w) * 180.0f);
  };
  // Per ghost: runner pixels among the feet rows within 0.2 m of where it was, and how much
  // more orange than the plain render they are (R - B over the floor's grey).
  const double offsets[4] = {0.0, -2.0, -4.0, -6.0};
  long count[4] = {0, 0, 0, 0}, plainCount[4] = {0, 0, 0, 0};
  double orange[4] = {0, 0, 0, 0};
  for (int k = 0; k < 4; ++k) {
    const double x = runnerX(1.0 + offsets[k]);
    const glm::vec2 a = column(x - 0.2, 0.2), b = column(x + 0.2, 0.05);
    for (int py = int(a.y); py <= int(b.y); ++py)
      for (int px = int(a.x); px <= int(b.x); ++px) {
        const std::size_t i = std::size_t(py) * 320 + std::size_t(px);
        if (plain.id[i] == runner) ++plainCount[k];
        if (ghosts.id[i] != runner) continue;
        ++count[k];
        orange[k] += (ghosts.r[i] - ghosts.b[i]) - (plain.r[i] - plain.b[i]);
      }
    if (count[k] > 0) orange[k] /= double(count[k]);
  }
  std::printf(
      "fig3: feet pixels now / -2 / -4 / -6: %ld / %ld / %ld / %ld (plain render: %ld / %ld / "
      "%ld / %ld); extra orange %.4f / %.4f / %.4f\n",
      count[0], count[1], count[2], count[3], plainCount[0], plainCount[1], plainCount[2],
      plainCount[3], orange[1], orange[2], orange[3]);
  EXPECT_GT(plainCount[0], 20);  // the runner itself, in both
  for (int k = 1; k < 4; ++k) {
    EXPECT_GT(count[k], 20) << "ghost at offset " << offsets[k];
    EXPECT_EQ(plainCount[k], 0) << "no runner there without ghosts, offset " << offsets[k];
  }
  EXPECT_GT(orange[1], orange[2]);
  EXPECT_GT(orange[2], orange[3]);
  EXPECT_GT(orange[3], 0.0);
  // Composited over the same floor: the extra colour scales with the opacity (0.5 : 0.3 : 0.15).
  EXPECT_NEAR(orange[2] / orange[1], 0.3 / 0.5, 0.12);
  EXPECT_NEAR(orange[3] / orange[1], 0.15 / 0.5, 0.08);
}

// A parameter ghost (paper §3.4: "as non-linear projection parameters are varied"): Fig. 3's
// runner with a ghost at the same frame whose lackey gain is 0, at opacity 1, is the unbent
// runner drawn over the bent one: every pixel where the linear view (gain 0 everywhere) or
// the plain boss view sees the runner sees it here too, and the union is larger than either.
TEST(PaperFigure, Fig3ParameterGhostDrawsTheUnbentRunnerOverTheBentOne) {
  const fs::path dir = fs::path(RYAN_BINARY_DIR) / "golden-out" / "paper-fig3-param-shot";
  fs::create_directories(dir);
  const fs::path shotFile = dir / "param.yaml";
  {
    std::ifstream in(fs::path(RYAN_SOURCE_DIR) / "scenes/paper/fig3/shot.yaml");
    std::ofstream out(shotFile);
    std::string line;
    while (std::getline(in, line)) {
      if (line.rfind("ghosts:", 0) == 0) break;  // the trail is replaced
      if (line.rfind("scene:", 0) == 0)
        line = "scene: " + (fs::path(RYAN_SOURCE_DIR) / "scenes/paper/fig3/fig3.glb").string();
      out << line << "\n";
    }
    out << "ghosts:\n  - {lackey: high, parameter: weights.gain, value: 0, opacity: 1, "
           "objects: [Runner]}\n";
  }
  const float runner = float(objectId("scenes/paper/fig3/fig3.glb", "Runner"));
  const Frame ghost = readRenderedFrame(render(shotFile.string(), "paper-fig3-param").exr.string());
  const Frame boss =
      readRenderedFrame(renderFig3WithoutGhosts("paper-fig3-param-boss").exr.string());
  const Frame linear = readRenderedFrame(
      render("scenes/paper/fig3/shot.yaml", "paper-fig3-param-linear", ryan::ViewSpec::Kind::Linear)
          .exr.string());
  ASSERT_EQ(ghost.id.size(), boss.id.size());
  ASSERT_EQ(ghost.id.size(), linear.id.size());
  long nGhost = 0, nBoss = 0, nLinear = 0, missing = 0;
  for (std::size_t i = 0; i < ghost.id.size(); ++i) {
    nGhost += ghost.id[i] == runner;
    nBoss += boss.id[i] == runner;
    nLinear += linear.id[i] == runner;
    missing += (boss.id[i] == runner || linear.id[i] == runner) && ghost.id[i] != runner;
  }
  std::printf("fig3 parameter ghost: runner px %ld (boss %ld, linear %ld), %ld missing\n", nGhost,
              nBoss, nLinear, missing);
  EXPECT_EQ(missing, 0);
  EXPECT_GT(nGhost, nBoss + 20);
  EXPECT_GT(nGhost, nLinear + 20);
}
