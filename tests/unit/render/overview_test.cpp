// --view overview (docs/views.md, paper §3.4): the line overlay lands where the camera
// projects it, the scene hides what is behind it, frustums are the cameras' own, and the CLI
// draws the boss's frustum over coi.yaml.
#include "render/overview.h"
#include "cli/arguments.h"

#include "scenes.h"
#include "support/image_compare.h"

#include <ryan/error.h>
#include <ryan/job.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <limits>

namespace ryan {
namespace {

namespace fs = std::filesystem;
using testing::diffuse;

constexpr glm::vec3 kRed{1.0f, 0.0f, 0.0f};
constexpr glm::vec4 kGrey{0.2f, 0.2f, 0.2f, 1.0f};

// 63 x 63 pixels, 90 degrees, from (0, 0, 5) down -z: at axis distance d the image spans
// x, y in [-d, d], so pixel centre (i + 0.5) sees x = (2 (i + 0.5) / 63 - 1) d.
Camera frontCamera() {
  return Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
}

Film greyFilm(int w, int h) {
  Film f;
  f.width = w;
  f.height = h;
  f.color.assign(std::size_t(w) * h, kGrey);
  return f;
}

bool isLine(const Film& f, int x, int y, const glm::vec3& c = kRed) {
  const glm::vec4 p = f.color[f.index(x, y)];
  return glm::length(glm::vec3(p) - c) < 1e-3f && std::abs(p.w - 1.0f) < 1e-3f;
}
bool untouched(const Film& f, int x, int y) { return f.color[f.index(x, y)] == kGrey; }

glm::dvec3 dehom(const glm::mat4& s, const glm::vec3& p) {
  const glm::dvec4 h = glm::dmat4(s) * glm::dvec4(p, 1.0);
  return glm::dvec3(h) / h.w;
}

TEST(OverviewLines, SegmentLandsOnTheProjectedPixels) {
  const Camera cam = frontCamera();
  Film film = greyFilm(63, 63);
  // Horizontal: y = 0 is row 31's centre; x in [-1, 1] at d = 5 is columns 25.2 .. 37.8.
  // Vertical: x = 1.4285714 (= (81/63 - 1) 5) is column 40's centre, rows 25.2 .. 37.8.
  const float xv = (81.0f / 63.0f - 1.0f) * 5.0f;
  const OverviewLine lines[] = {{{-1, 0, 0}, {1, 0, 0}, kRed}, {{xv, -1, 0}, {xv, 1, 0}, kRed}};
  drawLines(film, cam, lines);
  for (int x = 25; x <= 37; ++x) {
    EXPECT_TRUE(isLine(film, x, 31)) << x;
    EXPECT_TRUE(untouched(film, x, 30)) << x;
    EXPECT_TRUE(untouched(film, x, 32)) << x;
  }
  EXPECT_TRUE(untouched(film, 24, 31));
  EXPECT_TRUE(untouched(film, 38, 31));
  for (int y = 25; y <= 37; ++y) {
    EXPECT_TRUE(isLine(film, 40, y)) << y;
    EXPECT_TRUE(untouched(film, 39, y)) << y;
    EXPECT_TRUE(untouched(film, 41, y)) << y;
  }
  EXPECT_TRUE(untouched(film, 40, 24));
  EXPECT_TRUE(untouched(film, 40, 38));
  int drawn = 0;
  for (const glm::vec4& p : film.color) drawn += p != kGrey;
  EXPECT_EQ(drawn, 26);
}

TEST(OverviewLines, BehindTheNearPlaneIsClippedNotWrapped) {
  const Camera cam = frontCamera();
  Film film = greyFilm(63, 63);
  // Entirely behind the eye: nothing. From behind the eye to the front: only the front part,
  // which projects onto the image centre (the segment runs along the axis).
  const OverviewLine behind[] = {{{-1, 0, 6}, {1, 0, 7}, kRed}};
  drawLines(film, cam, behind);
  for (const glm::vec4& p : film.color) ASSERT_EQ(p, kGrey);
  const OverviewLine through[] = {{{0, 0, 8}, {0, 0, 0}, kRed}};
  drawLines(film, cam, through);
  int drawn = 0;
  for (const glm::vec4& p : film.color) drawn += p != kGrey;
  EXPECT_GE(drawn, 1);
  EXPECT_LE(drawn, 2);
  EXPECT_FALSE(untouched(film, 31, 31));
}

// A grey quad z = 0, x, y in [-1, 1], rendered with the depth AOV: a line in front of it is
// drawn over it, one behind it only beside it, one on it (tolerance) over it.
TEST(OverviewLines, TheSceneHidesLinesBehindIt) {
  Scene scene;
  scene.materials = {diffuse(glm::vec3(0.5f))};
  scene.meshes = {testing::quadZ(-1, -1, 1, 1, 0, 0)};
  testing::finish(scene);
  const Camera cam = frontCamera();
  RenderSettings rs = testing::settings(63, 63, 1);
  rs.aovs = {Aov::Depth};
  const Film base = testing::render(scene, {testing::directional({0, 0, -1}, 2.0f)}, cam, rs);
  ASSERT_EQ(base.depth.size(), base.color.size());
  // Pixel columns 25 .. 37 see the quad (x in [-1, 1] at d = 5).
  ASSERT_NEAR(base.depth[base.index(31, 31)], 5.0f, 1e-4f);
  ASSERT_TRUE(std::isinf(base.depth[base.index(22, 31)]));

  // Behind: z = -0.3 (d = 5.3), x in [-2, 2] spans columns 19.6 .. 43.4.
  Film behind = base;
  const OverviewLine back[] = {{{-2, 0, -0.3f}, {2, 0, -0.3f}, kRed}};
  drawLines(behind, cam, back);
  for (int x = 20; x <= 42; ++x) {
    const bool seesQuad = x >= 25 && x <= 37;
    EXPECT_EQ(isLine(behind, x, 31), !seesQuad) << x;
    if (seesQuad) {
      EXPECT_EQ(behind.color[behind.index(x, 31)], base.color[base.index(x, 31)]);
    }
  }

  for (float z : {0.3f, 0.0f}) {
    Film front = base;
    const OverviewLine line[] = {{{-2, 0, z}, {2, 0, z}, kRed}};
    drawLines(front, cam, line);
    for (int x = 25; x <= 37; ++x) EXPECT_TRUE(isLine(front, x, 31)) << "z " << z << " x " << x;
  }

  // A segment piercing the quad, x from -0.5 (z = +1) to 0.5 (z = -1), crosses z = 0 at x = 0
  // (column 31): only its front half shows.
  Film pierce = base;
  const OverviewLine slant[] = {{{-0.5f, 0, 1}, {0.5f, 0, -1}, kRed}};
  drawLines(pierce, cam, slant);
  EXPECT_TRUE(isLine(pierce, 28, 31));  // x < 0: in front
  EXPECT_FALSE(isLine(pierce, 34, 31));
  EXPECT_EQ(pierce.color[pierce.index(34, 31)], base.color[base.index(34, 31)]);  // behind
}

TEST(OverviewLines, DisplayDistanceIsTheSubjectClampedToTheCamera) {
  const Camera cam = frontCamera();  // far 100
  Bounds b;
  b.extend(glm::vec3(-1));
  b.extend(glm::vec3(1));
  // The axis crosses the bounds from axis distance 4 to 6: the subject is at 5.
  EXPECT_FLOAT_EQ(frustumDisplayDistance(cam, b), 5.0f);
  const Camera shortCam =
      Camera::lookAt({0, 0, 5}, {0, 0, 0}, {0, 1, 0}, glm::radians(90.0f), 1.0f, 0.1f, 4.5f);
  EXPECT_FLOAT_EQ(frustumDisplayDistance(shortCam, b), 4.5f);
  // Aimed past the bounds: the axis distance of their centre (3 here).
  const Camera past =
      Camera::lookAt({0, 0, 5}, {4, 0, 2}, {0, 1, 0}, glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
  EXPECT_NEAR(frustumDisplayDistance(past, b), glm::dot(-past.eye(), past.forward()), 1e-5f);
  // Inside the bounds: half way to where the axis leaves them.
  const Camera inside =
      Camera::lookAt({0, 0, 0.5f}, {0, 0, 0}, {0, 1, 0}, glm::radians(90.0f), 1.0f, 0.1f, 100.0f);
  EXPECT_FLOAT_EQ(frustumDisplayDistance(inside, b), 0.75f);
  Bounds behind;
  behind.extend(glm::vec3(0, 0, 8));
  behind.extend(glm::vec3(1, 1, 9));
  EXPECT_FLOAT_EQ(frustumDisplayDistance(cam, behind), 0.2f);  // 2 x near
}

// A lackey camera with a filmbox: its frustum is the pyramid of its own filmbox corners, and
// drawn from a third-person camera its 4 side edges meet at its eye's pixel.
TEST(OverviewLines, FrustumEdgesConvergeOnTheEye) {
  const Camera boss =
      Camera::lookAt({0, 1, 6}, {0, 0, 0}, {0, 1, 0}, glm::radians(40.0f), 16.0f / 9, 0.1f, 50.0f);
  Lackey l;
  l.name = "side";
  l.pose.eye = {3, 1.5f, 3};
  l.pose.target = {0, 0, 0};
  l.pose.yfov = glm::radians(35.0f);
  l.filmbox = {0.5f, 0.25f, 0.4f, 0.5f};
  const Camera cam = lackeyCamera(l, boss);

  std::vector<OverviewLine> lines;
  appendFrustum(lines, cam, 4.0f, kRed);
  ASSERT_EQ(lines.size(), 12u);
  const glm::vec2 corners[] = {{0.5f, 0.25f}, {0.9f, 0.25f}, {0.9f, 0.75f}, {0.5f, 0.75f}};
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(lines[i].a, cam.eye());
    const glm::dvec3 q = dehom(cam.worldToScreen(), lines[i].b);
    EXPECT_NEAR(q.x, corners[i].x, 1e-4) << i;
    EXPECT_NEAR(q.y, corners[i].y, 1e-4) << i;
    EXPECT_NEAR(glm::dot(lines[i].b - cam.eye(), cam.forward()), 4.0f, 1e-4f) << i;
  }
  // The near and far rectangles are closed loops of those corners.
  for (int rectStart : {4, 8})
    for (int i = 0; i < 4; ++i) EXPECT_EQ(lines[rectStart + i].b, lines[rectStart + (i + 1) % 4].a);

  // The filmbox in the boss image plane: S_b maps its corners onto [x0, y0, w, h].
  std::vector<OverviewLine> rect;
  appendScreenRect(rect, boss, l.filmbox, 2.0f, kRed);
  ASSERT_EQ(rect.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const glm::dvec3 q = dehom(boss.worldToScreen(), rect[i].a);
    EXPECT_NEAR(q.x, corners[i].x, 1e-4);
    EXPECT_NEAR(q.y, corners[i].y, 1e-4);
    EXPECT_NEAR(glm::dot(rect[i].a - boss.eye(), boss.forward()), 2.0f, 1e-4f);
  }

  // Drawn from above and behind: the eye's pixel, projected by hand, is the lines' colour.
  const int w = 160, h = 90;
  const Camera view = Camera::lookAt({-2, 9, 9}, {1, 0, 0}, {0, 1, 0}, glm::radians(50.0f),
                                     float(w) / h, 0.1f, 100.0f);
  Film film = greyFilm(w, h);
  std::vector<OverviewLine> sides(lines.begin(), lines.begin() + 4);
  drawLines(film, view, sides);
  const glm::dvec3 e = dehom(view.worldToScreen(), cam.eye());
  const glm::dvec2 ep(e.x * w, (1.0 - e.y) * h);
  ASSERT_GT(ep.x, 5);
  ASSERT_LT(ep.x, w - 5);
  ASSERT_GT(ep.y, 5);
  ASSERT_LT(ep.y, h - 5);
  EXPECT_GT(film.color[film.index(int(ep.x), int(ep.y))].x, 0.8f);
  // Each edge, 4 pixels away from the eye along its own projected direction, is drawn too.
  for (const OverviewLine& s : sides) {
    const glm::dvec3 b = dehom(view.worldToScreen(), s.b);
    const glm::dvec2 dir = glm::normalize(glm::dvec2(b.x * w, (1.0 - b.y) * h) - ep);
    const glm::dvec2 p = ep + 4.0 * dir;
    float best = 0.0f;  // the nearest of the two pixels the line straddles
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (std::hypot(std::floor(p.x) + dx + 0.5 - p.x, std::floor(p.y) + dy + 0.5 - p.y) < 0.75)
          best = std::max(best, film.color[film.index(int(p.x) + dx, int(p.y) + dy)].x - kGrey.x);
    EXPECT_GT(best, 0.3f);
  }
}

TEST(OverviewLines, EveryCameraAndConstraintFrame) {
  ProjectionSetup setup;
  setup.boss =
      Camera::lookAt({0, 1, 6}, {0, 0, 0}, {0, 1, 0}, glm::radians(40.0f), 16.0f / 9, 0.1f, 50.0f);
  Lackey close;
  close.name = "close";
  close.pose.eye = {1, 1, 3};
  close.pose.yfov = glm::radians(30.0f);
  close.filmbox = {0.1f, 0.1f, 0.5f, 0.5f};
  Lackey chained;
  chained.name = "chained";
  chained.pose.eye = {-3, 2, 3};
  chained.inbetweens = 1;
  setup.lackeys = {close, chained};
  Constraint pin;
  pin.name = "pin";
  pin.from.translation = {0.5, 0.2, 0};
  pin.to.translation = {0.5, 0.2, 0};
  setup.constraints = {pin};
  const FrameProjection frame = FrameProjection::build(setup);
  ASSERT_EQ(frame.terms().size(), 2u);
  ASSERT_EQ(frame.terms()[1].path.size(), 2u);  // the in-between, then the lackey

  Bounds b;
  b.extend(glm::vec3(-1));
  b.extend(glm::vec3(1));
  const std::vector<OverviewLine> lines = overviewLines(frame, b);
  namespace oc = overview_colors;
  auto count = [&](const glm::vec3& c) {
    return std::count_if(lines.begin(), lines.end(),
                         [&](const OverviewLine& l) { return glm::length(l.color - c) < 1e-6f; });
  };
  EXPECT_EQ(count(oc::kBoss), 12);                         // the boss's frustum
  EXPECT_EQ(count(oc::kLackeys[0]), 16);                   // frustum + filmbox
  EXPECT_EQ(count(oc::kLackeys[1]), 16);                   // the chain's lackey
  EXPECT_EQ(count(oc::kLackeys[1] * oc::kInbetween), 16);  // its in-between, dimmer
  // F_t and F_f: red, green, blue axes from the frame origin.
  for (int k = 0; k < 3; ++k) {
    glm::vec3 c(0.0f);
    c[k] = 1.0f;
    EXPECT_EQ(count(c), 1) << k;
    EXPECT_EQ(count(c * oc::kFromAxesScale), 1) << k;
  }
  EXPECT_EQ(lines.size(), 12u + 16 + 32 + 6);
  // The lackey filmbox sits in the boss image: the boss sees it as [0.1, 0.1, 0.5, 0.5].
  const auto rect = std::find_if(lines.begin(), lines.end(), [&](const OverviewLine& l) {
    return l.color == oc::kLackeys[0] &&
           std::abs(dehom(frame.boss().worldToScreen(), l.a).x - 0.1) < 1e-4 &&
           std::abs(dehom(frame.boss().worldToScreen(), l.a).y - 0.1) < 1e-4;
  });
  EXPECT_NE(rect, lines.end());
}

// The automatic overview (no `overview:` camera) holds every camera's eye and every line it
// draws, orbit lackeys' included, and the scene bounds still fill a good part of it.
TEST(OverviewCamera, HoldsEveryCameraAndFrustumAndFillsWithTheScene) {
  Scene scene;
  scene.bounds.extend(glm::vec3(-1.0f, 0.0f, -1.0f));
  scene.bounds.extend(glm::vec3(1.0f, 1.5f, 1.0f));
  ProjectionSetup setup;
  setup.boss = Camera::lookAt({0.5f, 1.2f, 6.0f}, {0, 0.7f, 0}, {0, 1, 0}, glm::radians(40.0f),
                              16.0f / 9, 0.1f, 200.0f);
  Lackey side;
  side.name = "side";
  side.pose.eye = {4.0f, 2.0f, 2.0f};
  side.pose.target = {0, 0.7f, 0};
  side.pose.yfov = glm::radians(30.0f);
  Lackey turned;
  turned.name = "turned";
  orbitLackey(setup.boss, {0.3f, 1.2f, 0.2f}, Orbit{glm::radians(-50.0f), 0, 0, 0.8f, 1.3f}, turned,
              "turned");
  setup.lackeys = {side, turned};
  Shot shot;
  shot.render.width = 320;
  shot.render.height = 180;
  const Camera view = overviewCamera(shot, scene, setup);
  const FrameProjection frame = FrameProjection::build(setup);
  const std::vector<OverviewLine> lines = overviewLines(frame, scene.bounds);

  // The orbit lackey is drawn: its frustum and filmbox in the second lackey colour.
  namespace oc = overview_colors;
  EXPECT_EQ(std::count_if(lines.begin(), lines.end(),
                          [](const OverviewLine& l) { return l.color == oc::kLackeys[1]; }),
            16);
  auto inside = [&](const glm::vec3& p) {
    const glm::dvec3 q = dehom(view.worldToScreen(), p);
    return q.x > 0.0 && q.x < 1.0 && q.y > 0.0 && q.y < 1.0 && q.z > 0.0 && q.z < 1.0;
  };
  EXPECT_TRUE(inside(setup.boss.eye()));
  for (const ProjectionTerm& t : frame.terms()) EXPECT_TRUE(inside(t.path.back().camera.eye()));
  int outside = 0;
  for (const OverviewLine& l : lines) outside += int(!inside(l.a)) + int(!inside(l.b));
  EXPECT_EQ(outside, 0) << "of " << 2 * lines.size() << " line end points";
  // The scene bounds' projection spans at least 30 % of the image's width or height (the
  // cameras stand up to 6 units from a 2-unit scene; 33 % measured).
  glm::dvec2 lo(1e9), hi(-1e9);
  for (int i = 0; i < 8; ++i) {
    const Bounds& b = scene.bounds;
    const glm::dvec3 q = dehom(view.worldToScreen(),
                               glm::vec3((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                                         (i & 4) ? b.max.z : b.min.z));
    lo = glm::min(lo, glm::dvec2(q));
    hi = glm::max(hi, glm::dvec2(q));
  }
  const double fill = std::max(hi.x - lo.x, hi.y - lo.y);
  std::cout << "scene bounds span " << hi.x - lo.x << " x " << hi.y - lo.y << " of the overview\n";
  EXPECT_GT(fill, 0.3);
  // And the drawing is tight: the outermost point (of the lines and the bounds) lies on the
  // 10 % margin of one axis.
  double extent =
      std::max({2.0 * (0.5 - lo.x), 2.0 * (hi.x - 0.5), 2.0 * (0.5 - lo.y), 2.0 * (hi.y - 0.5)});
  for (const OverviewLine& l : lines)
    for (const glm::vec3& p : {l.a, l.b}) {
      const glm::dvec3 q = dehom(view.worldToScreen(), p);
      extent = std::max({extent, 2.0 * std::abs(q.x - 0.5), 2.0 * std::abs(q.y - 0.5)});
    }
  EXPECT_NEAR(extent, 1.0 / 1.1, 1e-3);
}

TEST(OverviewView, ParsesAndNamesItInErrors) {
  EXPECT_EQ(parseView("overview", "--view").kind, ViewSpec::Kind::Overview);
  try {
    parseView("overveiw", "--view");
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("overview"), std::string::npos) << e.what();
  }
}

// The CLI draws the boss's frustum (yellow) and the lackey's (cyan) over coi.yaml; the linear
// view of the same shot has a tenth of those colours at most.
TEST(OverviewView, CliDrawsTheCamerasOverCoi) {
  if (!fs::exists(RYAN_CLI)) GTEST_SKIP() << "ryanrender not built: " << RYAN_CLI;
  const fs::path out = fs::temp_directory_path() / ("ryan_overview_" + std::to_string(::getpid()));
  fs::remove_all(out);
  const std::string shot = std::string(RYAN_SOURCE_DIR) + "/scenes/projection/coi.yaml";
  auto run = [&](const std::string& view, const std::string& dir) {
    const std::string cmd = std::string(RYAN_CLI) + " " + shot + " -o " + (out / dir).string() +
                            " --view " + view + " --spp 2 --format png -q";
    return std::system(cmd.c_str());
  };
  ASSERT_EQ(run("overview", "overview"), 0);
  ASSERT_EQ(run("linear", "linear"), 0);

  // sRGB of the legend's linear colours: yellow (1, 0.8, 0) -> (1, 0.906, 0), cyan (0, 0.8,
  // 1) -> (0, 0.906, 1); anti-aliased line pixels are mixtures of it with what is behind.
  auto countColours = [&](const std::string& dir, int& yellow, int& cyan) {
    OIIO::ImageBuf img;
    std::string error;
    ASSERT_TRUE(ryan::test::detail::readFloat((out / dir / "coi.0001.png").string(), img, error))
        << error;
    const OIIO::ImageSpec& spec = img.spec();
    ASSERT_EQ(spec.width, 320);
    ASSERT_EQ(spec.height, 180);
    yellow = cyan = 0;
    std::vector<float> px(spec.nchannels);
    for (int y = 0; y < spec.height; ++y)
      for (int x = 0; x < spec.width; ++x) {
        img.getpixel(x, y, px.data(), spec.nchannels);
        const glm::vec3 c(px[0], px[1], px[2]);
        // Saturated yellow / cyan: two channels high, the third well under both.
        if (c.x > 0.6f && c.y > 0.5f && c.z < 0.5f * std::min(c.x, c.y)) ++yellow;
        if (c.z > 0.6f && c.y > 0.5f && c.x < 0.5f * std::min(c.y, c.z)) ++cyan;
      }
  };
  int yellow = 0, cyan = 0, linearYellow = 0, linearCyan = 0;
  countColours("overview", yellow, cyan);
  countColours("linear", linearYellow, linearCyan);
  std::cout << "overview: " << yellow << " boss-colour and " << cyan
            << " lackey-colour pixels; linear view: " << linearYellow << ", " << linearCyan << "\n";
  EXPECT_GE(yellow, 150);  // 12 edges, most of them 20+ pixels long
  EXPECT_GE(cyan, 150);
  // The scene alone has few such pixels (the blue ball's highlight is cyan-ish).
  EXPECT_LT(10 * linearYellow, yellow);
  EXPECT_LT(10 * linearCyan, cyan);
  fs::remove_all(out);
}

}  // namespace
}  // namespace ryan
