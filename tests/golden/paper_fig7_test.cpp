// Fig. 7 of the paper, camera weight computation (scenes/paper/fig7/README.md): one lackey
// weighted by each of the three terms the figure shows, the direction from the lackey's eye,
// the distance from a centre of interest, and a painted vertex attribute. Per term a golden
// image of `--view weights`, and the term's defining property measured on the rendered
// weights AOV: the weight at each pixel's undeformed point P against the term's formula
// (docs/projection-model.md "Weights") evaluated at P.
// `./dev golden-update` (RYAN_GOLDEN_UPDATE=1) rewrites the references; look at each one.
#include "paper_render.h"
#include "render/sampling.h"
#include "support/exr_frame.h"
#include "support/exr_values.h"
#include "support/golden.h"

#include <ryan/boss_camera.h>
#include <ryan/job.h>
#include <ryan/scene.h>

#include <OpenImageIO/imagebuf.h>
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

const fs::path kFig7 = fs::path(RYAN_SOURCE_DIR) / "scenes/paper/fig7";

// Frame 1 of fig7/<term>.yaml through `view`, tinted by the weights, into golden-out/<tag>:
// an EXR with `aovs`, and a PNG if `png`.
ryan::RunReport renderFig7(const std::string& term, const std::string& tag,
                           ryan::ViewSpec::Kind view, int samples, std::vector<ryan::Aov> aovs,
                           bool png) {
  ryan::test::FrameOne how;
  how.view.kind = view;
  how.view.weights = true;
  how.samples = samples;
  how.aovs = std::move(aovs);
  how.png = png;
  ryan::Shot shot = ryan::loadShot(kFig7 / (term + ".yaml"));
  // The overview from the boss's own pose: the undeformed scene where the boss sees it.
  shot.overview = shot.camera;
  return ryan::runShot(std::move(shot), ryan::test::frameOneOptions(tag, how));
}

class Fig7Golden : public ::testing::TestWithParam<std::string> {};

// The weights view of each term: the lackey's weight as its hue (cyan) over grey.
TEST_P(Fig7Golden, WeightsViewMatchesReference) {
  const std::string name = "paper_fig7_" + GetParam();
  const ryan::RunReport report = renderFig7(
      GetParam(), name, ryan::ViewSpec::Kind::Boss, 16,
      {ryan::Aov::Depth, ryan::Aov::Normal, ryan::Aov::ObjectId, ryan::Aov::Weights}, true);
  ASSERT_EQ(report.frames.size(), 1u);
  fs::path png, exr;
  for (const auto& f : report.frames[0].files) (f.extension() == ".png" ? png : exr) = f;
  ryan::test::expectMatchesGolden(name, png, exr, fs::path(RYAN_BINARY_DIR) / "golden-out" / name,
                                  "weight_side.V");
}

INSTANTIATE_TEST_SUITE_P(Paper, Fig7Golden, ::testing::Values("direction", "coi", "painted"),
                         [](const auto& info) { return info.param; });

// One pixel of the measurement: the undeformed point it sees, its object and its weight.
struct Sample {
  glm::vec3 p{0.0f};
  float id = 0.0f;
  float weight = 0.0f;
};

// The weights of fig7/<term>.yaml on the undeformed scene seen from the boss's pose
// (`--view overview:weights` with the overview camera on the boss, one sample per pixel):
// P from the depth along the pixel's sample ray, the same ray the renderer traced.
std::vector<Sample> undeformedWeights(const std::string& term) {
  const ryan::RunReport report =
      renderFig7(term, "fig7-measure-" + term, ryan::ViewSpec::Kind::Overview, 1,
                 {ryan::Aov::Depth, ryan::Aov::ObjectId, ryan::Aov::Weights}, false);
  std::vector<Sample> out;
  if (report.frames.size() != 1) {
    ADD_FAILURE() << term << ": no frame";
    return out;
  }
  const ryan::Shot shot = ryan::loadShot(kFig7 / (term + ".yaml"));
  const ryan::Camera camera = ryan::resolveBossCamera(shot, ryan::loadScene(kFig7 / "fig7.glb"));
  OIIO::ImageBuf buf(report.frames[0].files.at(0).string());
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    ADD_FAILURE() << buf.geterror();
    return out;
  }
  ryan::test::uintChannelsAsValues(buf);  // id.V is UINT
  const OIIO::ImageSpec& spec = buf.spec();
  const int cz = spec.channelindex("Z"), ci = spec.channelindex("id.V"),
            cw = spec.channelindex("weight_side.V");
  EXPECT_TRUE(cz >= 0 && ci >= 0 && cw >= 0) << "channels missing";
  if (cz < 0 || ci < 0 || cw < 0) return out;
  std::vector<float> px(std::size_t(spec.nchannels));
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      buf.getpixel(x, y, px.data(), int(px.size()));
      const float z = px[std::size_t(cz)];
      if (!std::isfinite(z)) continue;  // the background
      const glm::vec2 o = ryan::render::pixelSample(x, y, 0, 1);
      const ryan::Ray r = camera.generateRay((float(x) + o.x) / float(spec.width),
                                             1.0f - (float(y) + o.y) / float(spec.height));
      const glm::vec3 d = glm::normalize(r.direction);
      const glm::vec3 p = camera.eye() + d * (z / glm::dot(d, camera.forward()));
      out.push_back({p, px[std::size_t(ci)], px[std::size_t(cw)]});
    }
  return out;
}

// A band term (docs/projection-model.md "Weights"), `smooth` falloff: 1 at x <= inner, 0 at
// x >= outer, 1 - (3t² - 2t³) between.
float smoothBand(float x, float inner, float outer) {
  const float t = std::clamp((x - inner) / (outer - inner), 0.0f, 1.0f);
  return 1.0f - t * t * (3.0f - 2.0f * t);
}

// How the measured weights follow a term `expected(P)` of the property `x(P)` (an angle, a
// distance): the mean and the 99th percentile of |w - expected|, and the mean weight per bin of
// x of width `bin`, from 0 to `last`.
struct Fit {
  double meanError = 0.0, p99Error = 0.0;
  std::vector<double> binMeans;
  std::vector<int> binCounts;
};

Fit fit(const std::vector<Sample>& s, const std::function<float(const Sample&)>& x,
        const std::function<float(const Sample&)>& expected, float bin, float last) {
  Fit f;
  const int bins = int(std::ceil(last / bin));
  f.binMeans.assign(std::size_t(bins), 0.0);
  f.binCounts.assign(std::size_t(bins), 0);
  std::vector<double> errors;
  for (const Sample& v : s) {
    const double e = std::abs(double(v.weight) - double(expected(v)));
    errors.push_back(e);
    f.meanError += e;
    const int b = int(x(v) / bin);
    if (b >= 0 && b < bins) f.binMeans[std::size_t(b)] += v.weight, ++f.binCounts[std::size_t(b)];
  }
  if (errors.empty()) return f;
  f.meanError /= double(errors.size());
  std::sort(errors.begin(), errors.end());
  f.p99Error = errors[errors.size() * 99 / 100];
  for (std::size_t b = 0; b < f.binMeans.size(); ++b)
    if (f.binCounts[b] > 0) f.binMeans[b] /= f.binCounts[b];
  return f;
}

// Bins with at least `minCount` pixels: their means never rise by more than `slack` from one to
// the next (the weight falls off with x); printed as "x: mean (count)".
void expectFallsOff(const Fit& f, float bin, int minCount, double slack, const char* unit) {
  double previous = 2.0;
  std::string line;
  for (std::size_t b = 0; b < f.binMeans.size(); ++b) {
    if (f.binCounts[b] < minCount) continue;
    line +=
        fmt::format(" {:g}{}: {:.3f} ({})", double(b) * bin, unit, f.binMeans[b], f.binCounts[b]);
    EXPECT_LE(f.binMeans[b], previous + slack) << "bin " << b;
    previous = f.binMeans[b];
  }
  std::printf("mean weight by bin:%s\n", line.c_str());
}

// The lackey of the three shots: eye and target (scenes/paper/fig7/*.yaml).
const glm::vec3 kEye{2.2f, 1.4f, 3.2f}, kTarget{0.0f, 1.0f, 0.0f};

}  // namespace

// Direction (inner 6°, outer 16°, smooth): the weight is the band of the angle between P − eye
// and the lackey's optical axis, so it is 1 on the axis and falls off with the angle.
TEST(PaperFigure, Fig7DirectionWeightFallsOffWithTheAngleFromTheLackeysAxis) {
  const std::vector<Sample> s = undeformedWeights("direction");
  ASSERT_GT(s.size(), 40000u);
  const glm::vec3 axis = glm::normalize(kTarget - kEye);
  auto angle = [&](const Sample& v) {
    return glm::degrees(
        std::acos(std::clamp(glm::dot(glm::normalize(v.p - kEye), axis), -1.0f, 1.0f)));
  };
  const Fit f = fit(
      s, angle, [&](const Sample& v) { return smoothBand(angle(v), 6.0f, 16.0f); }, 1.0f, 30.0f);
  std::printf("direction: %zu px, |w - band(angle)| mean %.4f, p99 %.4f\n", s.size(), f.meanError,
              f.p99Error);
  EXPECT_LT(f.meanError, 0.01);
  EXPECT_LT(f.p99Error, 0.05);
  expectFallsOff(f, 1.0f, 20, 0.01, "deg");
  EXPECT_GT(f.binMeans[2], 0.99);   // 2-3°: inside inner
  EXPECT_LT(f.binMeans[18], 0.01);  // 18-19°: beyond outer
  EXPECT_GT(f.binCounts[2], 50);
  EXPECT_GT(f.binCounts[18], 50);
}

// Centre of interest ([0, 1.33, 0], the head; inner 0.3 m, outer 1.3 m, smooth): the band of
// |P − point|, falling off with the distance from the centre.
TEST(PaperFigure, Fig7CentreOfInterestWeightFallsOffWithTheDistanceFromTheCentre) {
  const std::vector<Sample> s = undeformedWeights("coi");
  ASSERT_GT(s.size(), 40000u);
  const glm::vec3 centre(0.0f, 1.33f, 0.0f);
  auto distance = [&](const Sample& v) { return glm::length(v.p - centre); };
  const Fit f = fit(
      s, distance, [&](const Sample& v) { return smoothBand(distance(v), 0.3f, 1.3f); }, 0.1f,
      2.0f);
  std::printf("centre of interest: %zu px, |w - band(distance)| mean %.4f, p99 %.4f\n", s.size(),
              f.meanError, f.p99Error);
  EXPECT_LT(f.meanError, 0.01);
  EXPECT_LT(f.p99Error, 0.05);
  expectFallsOff(f, 0.1f, 20, 0.01, "m");
  EXPECT_GT(f.binMeans[1], 0.99);   // 0.1-0.2 m: inside inner (the head)
  EXPECT_LT(f.binMeans[14], 0.01);  // 1.4-1.5 m: beyond outer
  EXPECT_GT(f.binCounts[1], 50);
  EXPECT_GT(f.binCounts[14], 50);
}

// Painted (the figure's _WEIGHT, smoothstep of x from -0.25 to 0.25, tools/make_paper_figures
// .cpp): on the figure the weight is the attribute at P; on the wall and floor, which have no
// attribute, exactly 0.
TEST(PaperFigure, Fig7PaintedWeightFollowsThePaintedAttribute) {
  const std::vector<Sample> s = undeformedWeights("painted");
  ASSERT_GT(s.size(), 40000u);
  const float body = float(ryan::test::objectId("scenes/paper/fig7/fig7.glb", "FigBody"));
  const float head = float(ryan::test::objectId("scenes/paper/fig7/fig7.glb", "FigHead"));
  std::vector<Sample> figure;
  int elsewhere = 0, zero = 0;
  for (const Sample& v : s) {
    if (v.id == body || v.id == head) {
      figure.push_back(v);
    } else {
      ++elsewhere;
      zero += v.weight == 0.0f;
    }
  }
  auto paint = [](const Sample& v) { return 1.0f - smoothBand(v.p.x, -0.25f, 0.25f); };
  // Binned by 0.5 - x (the distance from x = 0.5, right of the figure): the weight falls off
  // with it, 1 on the right arm (x > 0.25, bin 4), 0 on the left one (x < -0.25, bin 15).
  const Fit f = fit(
      figure, [](const Sample& v) { return 0.5f - v.p.x; }, paint, 0.05f, 1.0f);
  std::printf("painted: %zu figure px, |w - paint(P)| mean %.4f, p99 %.4f; %d other px, %d at 0\n",
              figure.size(), f.meanError, f.p99Error, elsewhere, zero);
  EXPECT_GT(figure.size(), 1500u);
  EXPECT_LT(f.meanError, 0.01);
  EXPECT_LT(f.p99Error, 0.05);
  EXPECT_EQ(zero, elsewhere);
  expectFallsOff(f, 0.05f, 10, 0.01, " m from x = 0.5");
  EXPECT_GT(f.binMeans[4], 0.99);   // x in (0.25, 0.3]
  EXPECT_LT(f.binMeans[15], 0.01);  // x in (-0.3, -0.25]
  EXPECT_GT(f.binCounts[4], 10);
  EXPECT_GT(f.binCounts[15], 10);
}
