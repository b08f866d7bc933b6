// Keyframe errors found by adversarial QA (docs/shot-format.md "Keyframes", "Ghosts"): a curve
// where a map or a list is expected says it is a curve (not only what it evaluated to); a
// constant value made invalid by a keyed neighbour names the frame; a ghost showing a
// fractional frame where a keyed value is invalid says which ghost.
#include "shot_fixture.h"

#include <gtest/gtest.h>

namespace ryan::test {
namespace {

class KeyframesErrors : public ShotFileTest {};

const char* kHeader = "scene: model.glb\nframes: {start: 1, end: 10}\n";

TEST_F(KeyframesErrors, ACurveWhereAMapOrAListIsExpectedSaysItIsACurve) {
  struct Case {
    const char* yaml;
    const char* key;
    const char* expected;
  } cases[] = {
      {"lights:\n  - {keys: [[1, 0], [5, 1]]}\n", "lights[0]", "expected a map"},
      {"lackeys:\n  - {keys: [[1, 0], [5, 1]]}\n", "lackeys[0]", "expected a map"},
      {"lackeys: {keys: [[1, 0], [5, 1]]}\n", "lackeys", "expected a list"},
      {"constraints:\n  - {keys: [[1, 0]]}\n", "constraints[0]", "expected a map"},
      {"ghosts:\n  - {keys: [[1, 0]]}\n", "ghosts[0]", "expected a map"},
      {"lackeys:\n  - name: side\n    eye: [5, 0, 0]\n    target: [0, 0, 0]\n"
       "    weights: {keys: [[1, 0], [5, 1]]}\n",
       "lackeys[0].weights", "expected a map"},
  };
  for (const Case& c : cases) {
    const std::string e = errorOf(std::string(kHeader) + c.yaml);
    EXPECT_EQ(e.rfind(shotPath() + ":", 0), 0u) << e;
    EXPECT_NE(e.find(std::string("key '") + c.key + "'"), std::string::npos) << c.yaml << e;
    EXPECT_NE(e.find(std::string(c.expected) + ", got keyframes"), std::string::npos)
        << c.yaml << e;
    EXPECT_NE(e.find("only numbers and vectors can be keyed"), std::string::npos) << e;
  }
}

TEST_F(KeyframesErrors, AConstantMadeInvalidByAKeyedNeighbourNamesTheFrame) {
  // The target is constant; the keyed eye reaches it at frame 5.
  const Shot s = load(std::string(kHeader) + R"(
camera:
  eye: {keys: [[1, [0, 0, 4]], [5, [0, 0, 0]], [9, [0, 0, -4]]]}
  target: [0, 0, 0]
)");
  try {
    (void)s.at(5);
    FAIL() << "no InputError at frame 5";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(shotPath() + ":6:"), std::string::npos) << m;
    EXPECT_NE(m.find("key 'camera.target'"), std::string::npos) << m;
    EXPECT_NE(m.find("degenerate camera"), std::string::npos) << m;
    EXPECT_NE(m.find("(at frame 5)"), std::string::npos) << m;
  }
  // Loading (frame 1 is valid) says nothing about frames.
  EXPECT_NO_THROW((void)s.at(4));
}

TEST_F(KeyframesErrors, AGhostShowingAnInvalidFractionalFrameIsNamed) {
  // The eye reaches the target at frame 4.5: valid at every whole frame, not at the ghost's.
  const Shot s = load(std::string(kHeader) + R"(
camera:
  eye: {keys: [[1, [0, 0, 4]], [4, [0, 0, 1]], [5, [0, 0, -1]]]}
  target: [0, 0, 0]
ghosts:
  - {name: ahead, offset: 0.5}
)");
  for (int f = 1; f <= 10; ++f) EXPECT_NO_THROW((void)s.at(f)) << f;
  ASSERT_EQ(s.ghosts.size(), 1u);
  EXPECT_NO_THROW((void)s.ghostAt(s.ghosts[0], 3));
  try {
    (void)s.ghostAt(s.ghosts[0], 4);
    FAIL() << "no InputError for the ghost at frame 4";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_EQ(m.rfind(shotPath() + ":6:", 0), 0u) << m;  // the target's line
    EXPECT_NE(m.find("degenerate camera"), std::string::npos) << m;
    EXPECT_NE(m.find("ghost 'ahead'"), std::string::npos) << m;
    EXPECT_NE(m.find(shotPath() + ":8:"), std::string::npos) << m;  // the ghost's line
    EXPECT_NE(m.find("frame 4.5"), std::string::npos) << m;
  }
}

TEST_F(KeyframesErrors, AParameterGhostsErrorsPointIntoTheFile) {
  // Lines: 4 lackeys, 6 eye, 7 target, 9 the ghost.
  const std::string head = std::string(kHeader) + R"(
lackeys:
  - name: side
    eye: [5, 0, 0]
    target: [0, 0, 0]
ghosts:
)";
  auto ghostError = [&](const std::string& item) { return errorOf(head + item + "\n"); };
  // The ghost's own value out of range: at its `value`, under the lackey key it sets.
  const std::string gain = "  - {name: g, lackey: side, parameter: weights.gain, value: -1}";
  std::string e = ghostError(gain);
  const std::string at = shotPath() + ":9:" + std::to_string(gain.find("-1") + 1) + ": ";
  EXPECT_EQ(e.rfind(at +
                        "key 'lackeys[0].weights.gain': expected a number >= 0, got -1 (for "
                        "ghost 'g' (" +
                        shotPath() +
                        ":9:5: key 'ghosts[0]'), setting 'weights.gain' of lackey "
                        "'side' to [-1])",
                    0),
            0u)
      << e;
  // A value of the lackey the ghost's makes invalid: at that value's own line.
  e = ghostError("  - {name: g, lackey: side, parameter: eye, value: [0, 0, 0]}");
  EXPECT_EQ(e.rfind(shotPath() + ":7:", 0), 0u) << e;
  EXPECT_NE(e.find("key 'lackeys[0].target': degenerate camera: target equals eye [0, 0, 0]"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("(for ghost 'g' (" + shotPath() + ":9:"), std::string::npos) << e;
  // A key that takes no number: at the ghost's `parameter`, when the shot loads.
  const std::string deform = "  - {name: g, lackey: side, parameter: deform, value: 0}";
  e = ghostError(deform);
  EXPECT_EQ(e.rfind(shotPath() + ":9:" + std::to_string(deform.find("deform") + 1) +
                        ": key 'lackeys[0].deform': takes true or false",
                    0),
            0u)
      << e;
}

}  // namespace
}  // namespace ryan::test
