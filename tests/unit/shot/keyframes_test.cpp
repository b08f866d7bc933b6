// Keyframe curves (docs/shot-format.md "Keyframes"): each interpolation mode at and between
// its keys, the properties that define it (step holds, linear is affine per segment, smooth is
// C1 and never leaves the range of its neighbouring keys, bezier honours its slopes), and the
// shot file's keyed values evaluated per frame with their errors.
#include "shot/curve.h"

#include "shot_fixture.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace ryan::shot {
namespace {

std::vector<CurveKey> scalarKeys(std::initializer_list<std::pair<double, double>> kv) {
  std::vector<CurveKey> keys;
  for (auto [f, v] : kv) keys.push_back({f, {v}, std::nullopt, std::nullopt});
  return keys;
}

double at(const std::vector<CurveKey>& keys, Interp interp, double f) {
  return evaluateCurve(keys, interp, f)[0];
}

const auto kKeys = scalarKeys({{1, 0.0}, {5, 2.0}, {9, 1.0}, {13, 1.0}});

TEST(Curve, EveryModePassesThroughEveryKeyAndHoldsOutside) {
  for (Interp m : {Interp::Step, Interp::Linear, Interp::Smooth, Interp::Bezier}) {
    for (const CurveKey& k : kKeys) EXPECT_DOUBLE_EQ(at(kKeys, m, k.frame), k.value[0]);
    EXPECT_DOUBLE_EQ(at(kKeys, m, -20.0), 0.0);  // before the first key: the first value
    EXPECT_DOUBLE_EQ(at(kKeys, m, 40.0), 1.0);   // after the last: the last
  }
}

TEST(Curve, StepHoldsTheLastKeyUntilTheNext) {
  EXPECT_DOUBLE_EQ(at(kKeys, Interp::Step, 4.999), 0.0);
  EXPECT_DOUBLE_EQ(at(kKeys, Interp::Step, 5.0), 2.0);
  EXPECT_DOUBLE_EQ(at(kKeys, Interp::Step, 8.5), 2.0);
}

TEST(Curve, LinearIsAffineWithinASegment) {
  EXPECT_DOUBLE_EQ(at(kKeys, Interp::Linear, 2.0), 0.5);
  EXPECT_DOUBLE_EQ(at(kKeys, Interp::Linear, 3.0), 1.0);
  EXPECT_DOUBLE_EQ(at(kKeys, Interp::Linear, 7.0), 1.5);
}

TEST(Curve, VectorsInterpolatePerComponent) {
  std::vector<CurveKey> keys = {{0, {0, 10, -4}, {}, {}}, {10, {1, 20, 4}, {}, {}}};
  const std::vector<double> v = evaluateCurve(keys, Interp::Linear, 2.5);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_DOUBLE_EQ(v[0], 0.25);
  EXPECT_DOUBLE_EQ(v[1], 12.5);
  EXPECT_DOUBLE_EQ(v[2], -2.0);
}

TEST(Curve, SmoothEasesBetweenTwoKeys) {
  // Two keys: flat at both ends, so the smoothstep 3t^2 - 2t^3.
  const auto keys = scalarKeys({{0, 0.0}, {10, 1.0}});
  for (double t : {0.1, 0.25, 0.5, 0.8})
    EXPECT_NEAR(at(keys, Interp::Smooth, 10 * t), 3 * t * t - 2 * t * t * t, 1e-12) << t;
}

TEST(Curve, SmoothIsContinuousInSlopeAndNeverOvershoots) {
  const auto keys = scalarKeys({{0, 0.0}, {3, 1.0}, {4, 3.0}, {10, 3.5}, {12, 0.0}});
  const double h = 1e-6;
  // Slope from the left equals slope from the right at every interior key.
  for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
    const double f = keys[k].frame, v = keys[k].value[0];
    const double left = (v - at(keys, Interp::Smooth, f - h)) / h;
    const double right = (at(keys, Interp::Smooth, f + h) - v) / h;
    EXPECT_NEAR(left, right, 1e-4) << "key " << k;
  }
  // Within each segment the curve stays between the segment's two keys.
  for (std::size_t k = 0; k + 1 < keys.size(); ++k) {
    const double lo = std::min(keys[k].value[0], keys[k + 1].value[0]);
    const double hi = std::max(keys[k].value[0], keys[k + 1].value[0]);
    for (int i = 1; i < 50; ++i) {
      const double f = keys[k].frame + (keys[k + 1].frame - keys[k].frame) * i / 50.0;
      const double v = at(keys, Interp::Smooth, f);
      EXPECT_GE(v, lo - 1e-12) << f;
      EXPECT_LE(v, hi + 1e-12) << f;
    }
  }
  // A turn (key 3 is a maximum) is flat.
  const double f = keys[3].frame;
  EXPECT_NEAR((at(keys, Interp::Smooth, f + h) - at(keys, Interp::Smooth, f - h)) / (2 * h), 0.0,
              1e-4);
}

TEST(Curve, BezierHonoursTheGivenSlopes) {
  std::vector<CurveKey> keys = {{0, {0.0}, std::vector<double>{0.0}, std::vector<double>{2.0}},
                                {10, {1.0}, std::vector<double>{-1.0}, std::vector<double>{0.0}}};
  const double h = 1e-6;
  EXPECT_NEAR(at(keys, Interp::Bezier, h) / h, 2.0, 1e-4);                // leaves at slope 2
  EXPECT_NEAR((1.0 - at(keys, Interp::Bezier, 10 - h)) / h, -1.0, 1e-4);  // arrives at -1
  // The Hermite segment at its middle: (v0 + v1) / 2 + h (m0 - m1) / 8.
  EXPECT_NEAR(at(keys, Interp::Bezier, 5.0), 0.5 + 10 * (2.0 - -1.0) / 8, 1e-12);
  // Without slopes a bezier key takes smooth's.
  const auto plain = scalarKeys({{0, 0.0}, {4, 1.0}, {8, 3.0}});
  for (double f : {1.0, 3.0, 5.5, 7.0})
    EXPECT_DOUBLE_EQ(at(plain, Interp::Bezier, f), at(plain, Interp::Smooth, f));
}

// A keyed value as the parser makes it: each component constant or one component of a curve.
TEST(Keyed, EvaluatesEachComponentAndKeepsWhereItWasWritten) {
  const auto curve =
      std::make_shared<const Curve>(Curve{scalarKeys({{1, 0.0}, {5, 4.0}}), Interp::Linear, false});
  const SourceLocation y{"s.yaml", 3, 12, "camera.eye[1]"};
  const Keyed<glm::vec3> eye({KeyedNumber::constant(2.0, "2", {}), KeyedNumber::keyed(curve, 0, y),
                              KeyedNumber::constant(5.0, "5.0", {})},
                             SourceLocation{"s.yaml", 3, 8, "camera.eye"}, false);
  EXPECT_TRUE(eye.animated());
  EXPECT_FALSE(eye.curve());  // keyed per component, not as a whole
  EXPECT_EQ(eye.at(3), glm::vec3(2, 2, 5));
  EXPECT_EQ(eye.at(0), glm::vec3(2, 0, 5));  // before the first key: the first value
  EXPECT_EQ(eye.at(9), glm::vec3(2, 4, 5));  // after the last: the last
  EXPECT_EQ(eye.components()[1].where().str(), "s.yaml:3:12: key 'camera.eye[1]'");
  EXPECT_EQ(eye.components()[2].describe(5.0), "5.0");  // a constant as written
  EXPECT_EQ(eye.components()[1].describe(2.5), "2.5");  // a keyed value in full
  const Keyed<float> still({KeyedNumber::constant(0.5, "0.5", {})}, {}, false);
  EXPECT_FALSE(still.animated());
  EXPECT_EQ(still.at(100), 0.5f);
}

}  // namespace
}  // namespace ryan::shot

namespace ryan::test {
namespace {

class Keyframes : public ShotFileTest {};

const char* kHeader = "scene: model.glb\nframes: {start: 1, end: 10}\n";

TEST_F(Keyframes, CameraAndGainFollowTheirKeysFrameByFrame) {
  const Shot s = load(std::string(kHeader) + R"(
camera:
  eye: {keys: [[1, [0, 1, 5]], [10, [9, 1, 5]]]}
  target: [0, 0, 0]
  fov: {keys: [[1, 30], [10, 60]], interp: step}
lackeys:
  - name: side
    eye: [5, 0, 0]
    target: [0, 0, 0]
    filmbox: {keys: [[1, [0, 0, 1, 1]], [5, [0.5, 0, 0.5, 1]]]}
    weights:
      gain: {keys: [[1, 0], [4, 1]], interp: smooth}
)");
  EXPECT_TRUE(s.keyed);
  EXPECT_EQ(s.evaluatedFrame, 1.0);
  EXPECT_EQ(s.camera.eye, glm::vec3(0, 1, 5));  // loadShot gives the first frame
  const Shot f4 = s.at(4);
  EXPECT_FLOAT_EQ(f4.camera.eye.x, 3.0f);  // linear by default: 9 * 3 / 9
  EXPECT_FLOAT_EQ(*f4.camera.fovDegrees, 30.0f);
  EXPECT_FLOAT_EQ(f4.lackeys[0].lackey.gain, 1.0f);
  EXPECT_FLOAT_EQ(s.at(2.5).lackeys[0].lackey.gain, 0.5f);  // the middle of smooth
  EXPECT_EQ(s.at(3).lackeys[0].lackey.filmbox, glm::vec4(0.25f, 0, 0.75f, 1));
  EXPECT_FLOAT_EQ(*s.at(10).camera.fovDegrees, 60.0f);
  // Static parts stay the caller's (command-line overrides).
  Shot overridden = s;
  overridden.render.samples = 3;
  EXPECT_EQ(overridden.at(7).render.samples, 3);
}

TEST_F(Keyframes, OneComponentOfAVectorCanBeKeyedAlone) {
  const Shot s = load(std::string(kHeader) +
                      "camera: {eye: [0, {keys: [[1, 1], [3, 3]], interp: step}, 5], target: [0, "
                      "0, 0]}\n");
  EXPECT_TRUE(s.keyed);
  EXPECT_EQ(s.at(2).camera.eye, glm::vec3(0, 1, 5));
  EXPECT_EQ(s.at(3).camera.eye, glm::vec3(0, 3, 5));
}

TEST_F(Keyframes, AShotWithoutKeysIsNotKeyed) {
  const Shot s = load(std::string(kHeader) + "camera: {eye: [0, 0, 5], target: [0, 0, 0]}\n");
  EXPECT_FALSE(s.keyed);
  EXPECT_EQ(s.at(7).camera.eye, s.camera.eye);
}

TEST_F(Keyframes, LightsAndConstraintFramesCanBeKeyed) {
  const Shot s = load(std::string(kHeader) + R"(
lights:
  - {type: point, position: {keys: [[1, [0, 2, 0]], [10, [0, 11, 0]]]}, intensity: {keys: [[1, 3415], [10, 34150]]}}
constraints:
  - from: {position: {keys: [[1, [0, 0, 0]], [10, [9, 0, 0]]]}}
    to: {position: [0, 0, 0]}
)");
  const Shot f = s.at(4);
  EXPECT_FLOAT_EQ(f.lights[0].position.y, 5.0f);
  EXPECT_FLOAT_EQ(f.lights[0].intensity, 20.0f);  // 13660 cd: 20 W/sr
  EXPECT_DOUBLE_EQ(f.constraints[0].from.frame.translation.x, 3.0);
}

TEST_F(Keyframes, OnlyAnimatableSectionsTakeCurves) {
  const std::string e =
      errorOf(std::string(kHeader) + "render:\n  ambient: {keys: [[1, 0.1], [5, 0.2]]}\n");
  EXPECT_NE(e.find(shotPath() + ":4:"), std::string::npos) << e;
  EXPECT_NE(e.find("key 'render.ambient'"), std::string::npos) << e;
  EXPECT_NE(e.find("only values under camera, boss, overview, lights, lackeys, constraints and "
                   "ghosts can be keyed"),
            std::string::npos)
      << e;
}

TEST_F(Keyframes, NamesAndIntegersCannotBeKeyed) {
  const std::string e = errorOf(std::string(kHeader) + R"(
lackeys:
  - name: side
    eye: [5, 0, 0]
    target: [0, 0, 0]
    inbetweens: {keys: [[1, 0], [5, 2]], interp: step}
)");
  EXPECT_NE(e.find("key 'lackeys[0].inbetweens'"), std::string::npos) << e;
  EXPECT_NE(e.find("cannot be keyed: integer values are not animatable"), std::string::npos) << e;
}

TEST_F(Keyframes, MalformedCurvesFailAtTheKey) {
  struct Case {
    const char* curve;
    const char* key;
    const char* message;
  } cases[] = {
      {"{keys: []}", "camera.fov.keys", "expected a list of [frame, value] keys"},
      {"{keys: [[5, 30], [5, 40]]}", "camera.fov.keys[1][0]", "expected a frame > 5"},
      {"{keys: [[1, 30], [5, [1, 2]]]}", "camera.fov.keys[1][1]", "expected a number, like the"},
      {"{keys: [[1, 30, 0]]}", "camera.fov.keys[0][2]", "slopes are for 'interp: bezier'"},
      {"{keys: [[1, 30]], interp: cubic}", "camera.fov.interp", "expected one of 'step'"},
      {"{keys: [[1, 30]], tangent: 1}", "camera.fov.tangent", "unknown key"},
      {"{keys: [[1]]}", "camera.fov.keys[0]", "expected a key [frame, value]"},
  };
  for (const Case& c : cases) {
    const std::string e =
        errorOf(std::string(kHeader) +
                "camera:\n  eye: [0, 0, 5]\n  target: [0, 0, 0]\n  fov: " + c.curve + "\n");
    EXPECT_NE(e.find(std::string("key '") + c.key + "'"), std::string::npos) << c.curve << "\n"
                                                                             << e;
    EXPECT_NE(e.find(c.message), std::string::npos) << c.curve << "\n" << e;
  }
}

TEST_F(Keyframes, AValueInvalidAtOneFrameFailsThereWithTheFrame) {
  // The eye reaches the target at frame 5 only.
  const Shot s = load(std::string(kHeader) + R"(
camera:
  eye: {keys: [[1, [0, 0, 4]], [5, [0, 0, 0]], [9, [0, 0, -4]]]}
  target: [0, 0, 0]
)");
  EXPECT_NO_THROW(s.at(4));
  try {
    s.at(5);
    FAIL() << "no InputError at frame 5";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(shotPath() + ":6:"), std::string::npos) << m;
    EXPECT_NE(m.find("degenerate camera: target equals eye"), std::string::npos) << m;
  }
  // A range check on a keyed value names the frame.
  const Shot g = load(std::string(kHeader) +
                      "camera: {eye: [0, 0, 5], target: [0, 0, 0], fov: {keys: [[1, 40], [9, "
                      "-40]]}}\n");
  try {
    g.at(8);
    FAIL() << "no InputError at frame 8";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(the keyed value at frame 8)"), std::string::npos)
        << e.what();
  }
}

const char* kGhostLackey = R"(
lackeys:
  - name: side
    eye: [5, 0, 0]
    target: [0, 0, 0]
    weights: {gain: {keys: [[1, 0], [10, 1]]}}
)";

TEST_F(Keyframes, GhostsAtOffsetsAndAtParameterValues) {
  const Shot s = load(std::string(kHeader) + kGhostLackey + R"(
ghosts:
  - {offset: -2, opacity: 0.4, objects: [Ball*]}
  - {name: half, lackey: side, parameter: weights.gain, value: 0.5}
  - {lackey: side, parameter: eye, value: [0, 5, 5], offset: 1}
)");
  ASSERT_EQ(s.ghosts.size(), 3u);
  EXPECT_EQ(s.ghosts[0].name, "ghosts[0]");
  EXPECT_DOUBLE_EQ(s.ghosts[0].offset, -2.0);
  EXPECT_FLOAT_EQ(s.ghosts[0].opacity, 0.4f);
  EXPECT_EQ(s.ghosts[0].objects, std::vector<std::string>{"Ball*"});
  EXPECT_FLOAT_EQ(s.ghosts[1].opacity, 0.5f);  // the default
  // An offset ghost shows the keyed gain two frames earlier.
  EXPECT_NEAR(s.ghostAt(s.ghosts[0], 7).lackeys[0].lackey.gain, 4.0f / 9.0f, 1e-6);
  // A parameter ghost replaces the curve with its value at every frame.
  EXPECT_FLOAT_EQ(s.ghostAt(s.ghosts[1], 2).lackeys[0].lackey.gain, 0.5f);
  EXPECT_FLOAT_EQ(s.ghostAt(s.ghosts[1], 9).lackeys[0].lackey.gain, 0.5f);
  const Shot g = s.ghostAt(s.ghosts[2], 3);
  EXPECT_EQ(g.lackeys[0].lackey.pose.eye, glm::vec3(0, 5, 5));
  EXPECT_NEAR(g.lackeys[0].lackey.gain, 3.0f / 9.0f, 1e-6);  // and the offset: frame 4
}

TEST_F(Keyframes, AParameterGhostChangesOnlyItsLackeyThroughYamlAliases) {
  // `b` shares `a`'s weights (and its gain scalar) through anchors: a ghost setting a's gain
  // must leave b's as written (yaml-cpp aliases share one node, even in a Clone).
  const Shot s = load(std::string(kHeader) + R"(
lackeys:
  - name: a
    eye: [5, 0, 0]
    target: [0, 0, 0]
    weights: &w {gain: &g 0.25}
  - name: b
    eye: [0, 5, 1]
    target: [0, 0, 0]
    weights: *w
  - name: c
    eye: [0, 0, 5]
    target: [0, 0, 0]
    weights: {gain: *g}
ghosts:
  - {lackey: a, parameter: weights.gain, value: 0.75}
)");
  const Shot g = s.ghostAt(s.ghosts[0], 1);
  ASSERT_EQ(g.lackeys.size(), 3u);
  EXPECT_FLOAT_EQ(g.lackeys[0].lackey.gain, 0.75f);
  EXPECT_FLOAT_EQ(g.lackeys[1].lackey.gain, 0.25f);
  EXPECT_FLOAT_EQ(g.lackeys[2].lackey.gain, 0.25f);
  // The shot itself is unchanged.
  EXPECT_FLOAT_EQ(s.at(1).lackeys[0].lackey.gain, 0.25f);
}

TEST_F(Keyframes, GhostErrorsNameTheGhost) {
  struct Case {
    const char* ghost;
    const char* message;
  } cases[] = {
      {"{opacity: 0.5}", "a ghost needs an 'offset'"},
      {"{offset: 1, opacity: 0}", "expected a number > 0"},
      {"{lackey: front, parameter: eye, value: [0, 0, 1]}", "no lackey named 'front'"},
      {"{lackey: side, value: 1}", "missing required key (a key inside the lackey"},
      {"{lackey: side, parameter: weights.gian, value: 1}", "did you mean 'gain'?"},
      {"{lackey: side, parameter: weights.gain, value: -1}", "expected a number >= 0"},
  };
  for (const Case& c : cases) {
    const std::string e =
        errorOf(std::string(kHeader) + kGhostLackey + "ghosts:\n  - " + c.ghost + "\n");
    EXPECT_NE(e.find(shotPath() + ":"), std::string::npos) << c.ghost << "\n" << e;
    EXPECT_NE(e.find(c.message), std::string::npos) << c.ghost << "\n" << e;
  }
}

TEST_F(Keyframes, MaxBouncesIsARenderKey) {
  EXPECT_EQ(load(std::string(kHeader) + "render: {max_bounces: 0}\n").render.maxBounces, 0);
  EXPECT_EQ(load(kHeader).render.maxBounces, 1);
  EXPECT_NE(errorOf(std::string(kHeader) + "render: {max_bounces: 3}\n")
                .find("key 'render.max_bounces': expected an integer <= 2"),
            std::string::npos);
}

}  // namespace
}  // namespace ryan::test
