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
    (void)shotAtFrame(s, 5);
    FAIL() << "no InputError at frame 5";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(shotPath() + ":6:"), std::string::npos) << m;
    EXPECT_NE(m.find("key 'camera.target'"), std::string::npos) << m;
    EXPECT_NE(m.find("degenerate camera"), std::string::npos) << m;
    EXPECT_NE(m.find("(at frame 5)"), std::string::npos) << m;
  }
  // Loading (frame 1 is valid) says nothing about frames.
  EXPECT_NO_THROW((void)shotAtFrame(s, 4));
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
  for (int f = 1; f <= 10; ++f) EXPECT_NO_THROW((void)shotAtFrame(s, f)) << f;
  ASSERT_EQ(s.ghosts.size(), 1u);
  EXPECT_NO_THROW((void)ghostShot(s, s.ghosts[0], 3));
  try {
    (void)ghostShot(s, s.ghosts[0], 4);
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

}  // namespace
}  // namespace ryan::test
