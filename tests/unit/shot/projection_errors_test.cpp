// Errors in the projection sections (lackeys, weights, constraints, chains, subdivision): one
// InputError "file:LINE:COL: key 'a.b': message" each, before the scene is loaded. Positions
// are counted by hand from the text.
#include "shot_fixture.h"

namespace ryan::test {
namespace {

class ProjectionErrors : public ShotFileTest {
 protected:
  std::string at(int line, int col, const std::string& rest) const {
    return shotPath() + ":" + std::to_string(line) + ":" + std::to_string(col) + ": " + rest;
  }
  // Lines 1-5: one lackey `a` with an explicit pose; tests append lines from line 6.
  static std::string lackey(const std::string& more = "") {
    return "scene: model.glb\n"
           "lackeys:\n"
           "  - name: a\n"
           "    eye: [0, 0, 5]\n"
           "    target: [0, 0, 0]\n" +
           more;
  }
};

TEST_F(ProjectionErrors, FovOutsideZeroTo180) {
  EXPECT_EQ(errorOf(lackey("    fov: 0\n")),
            at(6, 10, "key 'lackeys[0].fov': expected a number > 0, got 0"));
  EXPECT_EQ(errorOf(lackey("    fov: 180\n")),
            at(6, 10, "key 'lackeys[0].fov': expected a number < 180, got 180"));
}

TEST_F(ProjectionErrors, UpParallelToTheViewDirection) {
  EXPECT_EQ(errorOf(lackey("    up: [0, 0, 2]\n")),
            at(6, 9,
               "key 'lackeys[0].up': degenerate camera: up [0, 0, 2] is parallel to the view "
               "direction [0, 0, -1]"));
  // The default up, looking straight down: the error is at the target, naming the key to add.
  EXPECT_EQ(errorOf("scene: model.glb\nlackeys:\n  - name: a\n    eye: [0, 5, 0]\n"
                    "    target: [0, 0, 0]\n"),
            at(5, 13,
               "key 'lackeys[0].target': degenerate camera: up [0, 1, 0] is parallel to the view "
               "direction [0, -1, 0]; give 'lackeys[0].up'"));
  EXPECT_EQ(errorOf(lackey("    up: [0, 0, 0]\n")),
            at(6, 9, "key 'lackeys[0].up': degenerate camera: up is the zero vector"));
}

TEST_F(ProjectionErrors, EyeEqualToTarget) {
  EXPECT_EQ(errorOf("scene: model.glb\nlackeys:\n  - name: a\n    eye: [1, 1, 1]\n"
                    "    target: [1, 1, 1]\n"),
            at(5, 13, "key 'lackeys[0].target': degenerate camera: target equals eye [1, 1, 1]"));
}

TEST_F(ProjectionErrors, NodeTogetherWithAPoseOrNoPoseAtAll) {
  EXPECT_EQ(errorOf("scene: model.glb\n"
                    "lackeys:\n"
                    "  - name: a\n"
                    "    node: Cam\n"
                    "    eye: [0, 0, 5]\n"
                    "    target: [0, 0, 0]\n"),
            at(5, 5,
               "key 'lackeys[0].eye': conflicts with 'lackeys[0].node' (line 4): give a glTF "
               "camera node or an explicit eye and target, not both"));
  EXPECT_EQ(errorOf("scene: model.glb\nlackeys:\n  - name: a\n    fov: 30\n"),
            at(3, 5,
               "key 'lackeys[0].eye': missing required key (a lackey needs a camera 'node', or an "
               "'eye' and a 'target')"));
  EXPECT_EQ(errorOf("scene: model.glb\nlackeys:\n  - name: a\n    eye: [0, 0, 5]\n"),
            at(4, 5, "key 'lackeys[0].eye': given without 'lackeys[0].target'"));
}

TEST_F(ProjectionErrors, DegenerateFilmbox) {
  EXPECT_EQ(errorOf(lackey("    filmbox: [0, 0, 0, 0.5]\n")),
            at(6, 21, "key 'lackeys[0].filmbox[2]': expected a number > 0, got 0"));
  EXPECT_EQ(errorOf(lackey("    filmbox: [0, 0, 1, -1]\n")),
            at(6, 24, "key 'lackeys[0].filmbox[3]': expected a number > 0, got -1"));
  EXPECT_EQ(errorOf(lackey("    filmbox: [0, 0, .inf, 1]\n")),
            at(6, 21, "key 'lackeys[0].filmbox[2]': expected a finite number, got .inf"));
  EXPECT_EQ(errorOf(lackey("    filmbox: [0, 0, 1]\n")),
            at(6, 14,
               "key 'lackeys[0].filmbox': expected a list of 4 numbers [x0, y0, w, h], got a list "
               "of 3"));
}

TEST_F(ProjectionErrors, DegenerateDepthRange) {
  EXPECT_EQ(errorOf(lackey("    depth_range: [0.5, 0.5]\n")),
            at(6, 24,
               "key 'lackeys[0].depth_range[1]': degenerate depth range: d1 equals d0 (0.5); give "
               "two different values"));
  EXPECT_EQ(errorOf(lackey("    depth_range: 1\n")),
            at(6, 18, "key 'lackeys[0].depth_range': expected a list of 2 numbers, got 1"));
}

TEST_F(ProjectionErrors, NearNotBelowFarAndAspect) {
  EXPECT_EQ(errorOf(lackey("    near: 10\n    far: 10\n")),
            at(7, 10, "key 'lackeys[0].far': expected a number > 10 ('lackeys[0].near'), got 10"));
  EXPECT_EQ(errorOf(lackey("    near: 0\n")),
            at(6, 11, "key 'lackeys[0].near': expected a number > 0, got 0"));
  EXPECT_EQ(errorOf(lackey("    aspect: -1\n")),
            at(6, 13, "key 'lackeys[0].aspect': expected a number > 0, got -1"));
}

TEST_F(ProjectionErrors, InnerBeyondOuter) {
  EXPECT_EQ(errorOf(lackey("    weights:\n"
                           "      centre_of_interest: {point: [0, 0, 0], inner: 2, outer: 1}\n")),
            at(7, 63,
               "key 'lackeys[0].weights.centre_of_interest.outer': expected a number >= 2 "
               "('lackeys[0].weights.centre_of_interest.inner'), got 1"));
  // Only inner given, beyond the default outer (1).
  EXPECT_EQ(errorOf(lackey("    weights:\n"
                           "      centre_of_interest: {point: [0, 0, 0], inner: 3}\n")),
            at(7, 53,
               "key 'lackeys[0].weights.centre_of_interest.inner': expected a number <= 1 (the "
               "default 'lackeys[0].weights.centre_of_interest.outer'), got 3"));
  EXPECT_EQ(errorOf(lackey("    weights:\n      direction: {inner: 30, outer: 20}\n")),
            at(7, 37,
               "key 'lackeys[0].weights.direction.outer': expected a number >= 30 "
               "('lackeys[0].weights.direction.inner'), got 20"));
  EXPECT_EQ(
      errorOf(lackey("    weights:\n      direction: {outer: 200}\n")),
      at(7, 26, "key 'lackeys[0].weights.direction.outer': expected a number <= 180, got 200"));
  EXPECT_EQ(errorOf(lackey("    weights:\n      centre_of_interest: {inner: 1}\n")),
            at(7, 27,
               "key 'lackeys[0].weights.centre_of_interest.point': missing required key ([x, y, "
               "z], world space)"));
  EXPECT_EQ(errorOf(lackey("    weights:\n      centre_of_interest: {point: [0, 0, 0], outer: "
                           "-1}\n")),
            at(7, 53,
               "key 'lackeys[0].weights.centre_of_interest.outer': expected a number >= 0, got "
               "-1"));
}

TEST_F(ProjectionErrors, FalloffNames) {
  EXPECT_EQ(errorOf(lackey("    weights:\n      direction: {falloff: smoth}\n")),
            at(7, 28,
               "key 'lackeys[0].weights.direction.falloff': expected one of 'linear', 'smooth', "
               "'gaussian', got \"smoth\"; did you mean 'smooth'?"));
  EXPECT_EQ(errorOf(lackey("    weights:\n      facing: {falloff: cubic}\n")),
            at(7, 25,
               "key 'lackeys[0].weights.facing.falloff': expected one of 'linear', 'smooth', "
               "'gaussian', got \"cubic\""));
}

TEST_F(ProjectionErrors, FacingLowNotBelowHighAndRelativeTo) {
  EXPECT_EQ(errorOf(lackey("    weights:\n      facing: {low: 0.5, high: 0.5}\n")),
            at(7, 32,
               "key 'lackeys[0].weights.facing.high': expected a number > 0.5 "
               "('lackeys[0].weights.facing.low'), got 0.5"));
  EXPECT_EQ(errorOf(lackey("    weights:\n      facing: {low: 1}\n")),
            at(7, 21,
               "key 'lackeys[0].weights.facing.low': expected a number < 1 (the default "
               "'lackeys[0].weights.facing.high'), got 1"));
  EXPECT_EQ(errorOf(lackey("    weights:\n      facing: {low: -2}\n")),
            at(7, 21, "key 'lackeys[0].weights.facing.low': expected a number >= -1, got -2"));
  EXPECT_EQ(errorOf(lackey("    weights:\n      facing: {relative_to: camera}\n")),
            at(7, 29,
               "key 'lackeys[0].weights.facing.relative_to': expected one of 'axis', 'eye', got "
               "\"camera\""));
}

TEST_F(ProjectionErrors, NegativeGain) {
  EXPECT_EQ(errorOf(lackey("    weights:\n      gain: -1\n")),
            at(7, 13, "key 'lackeys[0].weights.gain': expected a number >= 0, got -1"));
}

TEST_F(ProjectionErrors, PaintedAttributeAndChannel) {
  EXPECT_EQ(errorOf(lackey("    weights:\n      painted: {attribute: COLOR_0, channel: x}\n")),
            at(7, 46,
               "key 'lackeys[0].weights.painted.channel': expected one of 'r', 'g', 'b', 'a', got "
               "\"x\""));
  EXPECT_EQ(errorOf(lackey("    weights:\n      painted: {attribute: _W, channel: r}\n")),
            at(7, 32,
               "key 'lackeys[0].weights.painted.channel': only COLOR_0 has channels; '_W' is read "
               "from its first component"));
  EXPECT_EQ(errorOf(lackey("    weights:\n      painted: WEIGHT\n")),
            at(7, 16,
               "key 'lackeys[0].weights.painted': expected a custom vertex attribute (a name "
               "starting with '_', e.g. _WEIGHT_TABLE) or COLOR_0, got \"WEIGHT\""));
}

TEST_F(ProjectionErrors, LackeyNames) {
  const std::string two =
      "scene: model.glb\n"
      "lackeys:\n"
      "  - {name: a, eye: [0, 0, 5], target: [0, 0, 0]}\n"
      "  - {name: a, eye: [0, 0, 5], target: [0, 0, 0]}\n";
  EXPECT_EQ(errorOf(two),
            at(4, 12, "key 'lackeys[1].name': duplicate lackey name (first given at line 3)"));
  EXPECT_EQ(errorOf("scene: model.glb\nlackeys:\n  - name: boss\n"),
            at(3, 11,
               "key 'lackeys[0].name': 'boss' is the boss camera's name; give the lackey another"));
  EXPECT_EQ(errorOf("scene: model.glb\nlackeys:\n  - name: a.b\n"),
            at(3, 11,
               "key 'lackeys[0].name': expected a name of letters, digits, '_' and '-' (it names "
               "AOV channels), got \"a.b\""));
  EXPECT_EQ(errorOf("scene: model.glb\nlackeys:\n  - eye: [0, 0, 5]\n    target: [0, 0, 0]\n"),
            at(3, 5, "key 'lackeys[0].name': missing required key"));
  EXPECT_EQ(errorOf("scene: model.glb\nlackeys: {name: a}\n"),
            at(2, 10, "key 'lackeys': expected a list, got a map"));
  EXPECT_EQ(errorOf("scene: model.glb\nlackeys:\n  - a\n"),
            at(3, 5, "key 'lackeys[0]': expected a map (a lackey camera), got \"a\""));
}

TEST_F(ProjectionErrors, ParentThatNamesNoLackeyOrItself) {
  const std::string first =
      "scene: model.glb\n"
      "lackeys:\n"
      "  - {name: wide, eye: [0, 0, 5], target: [0, 0, 0]}\n";
  EXPECT_EQ(errorOf(first + "  - {name: b, parent: wdie, eye: [0, 0, 5], target: [0, 0, 0]}\n"),
            at(4, 23, "key 'lackeys[1].parent': no lackey named 'wdie'; did you mean 'wide'?"));
  EXPECT_EQ(errorOf(first + "  - {name: b, parent: zzz, eye: [0, 0, 5], target: [0, 0, 0]}\n"),
            at(4, 23,
               "key 'lackeys[1].parent': no lackey named 'zzz' (leave 'parent' out to link to the "
               "boss)"));
  EXPECT_EQ(errorOf(first + "  - {name: b, parent: b, eye: [0, 0, 5], target: [0, 0, 0]}\n"),
            at(4, 23, "key 'lackeys[1].parent': a lackey cannot be its own parent"));
}

TEST_F(ProjectionErrors, ParentChainCycle) {
  EXPECT_EQ(errorOf("scene: model.glb\n"
                    "lackeys:\n"
                    "  - {name: c, parent: a, eye: [0, 0, 5], target: [0, 0, 0]}\n"
                    "  - {name: a, parent: b, eye: [0, 0, 5], target: [0, 0, 0]}\n"
                    "  - {name: b, parent: a, eye: [0, 0, 5], target: [0, 0, 0]}\n"),
            // c only leads into the cycle: reported at the first member, a.
            at(4, 23, "key 'lackeys[1].parent': the parent chain is a cycle: a -> b -> a"));
}

TEST_F(ProjectionErrors, InbetweensOutOfRange) {
  EXPECT_EQ(errorOf(lackey("    inbetweens: -1\n")),
            at(6, 17, "key 'lackeys[0].inbetweens': expected an integer >= 0, got -1"));
  EXPECT_EQ(errorOf(lackey("    inbetweens: 65\n")),
            at(6, 17, "key 'lackeys[0].inbetweens': expected an integer <= 64, got 65"));
  EXPECT_EQ(errorOf(lackey("    inbetweens: 1.5\n")),
            at(6, 17, "key 'lackeys[0].inbetweens': expected an integer in [0, 64], got 1.5"));
}

TEST_F(ProjectionErrors, LogBlendWithAChain) {
  EXPECT_EQ(errorOf("scene: model.glb\n"
                    "lackeys:\n"
                    "  - {name: a, eye: [0, 0, 5], target: [0, 0, 0]}\n"
                    "  - name: b\n"
                    "    parent: a\n"
                    "    blend: log\n"
                    "    eye: [0, 0, 5]\n"
                    "    target: [0, 0, 0]\n"),
            at(6, 12,
               "key 'lackeys[1].blend': log blend and chains are alternatives: drop 'log' or the "
               "chain ('lackeys[1].parent' at line 5)"));
  EXPECT_EQ(errorOf(lackey("    inbetweens: 2\n    blend: log\n")),
            at(7, 12,
               "key 'lackeys[0].blend': log blend and chains are alternatives: drop 'log' or the "
               "chain ('lackeys[0].inbetweens' at line 6)"));
  EXPECT_EQ(errorOf(lackey("    blend: lin\n")),
            at(6, 12, "key 'lackeys[0].blend': expected one of 'linear', 'log', got \"lin\""));
}

TEST_F(ProjectionErrors, QuaternionScaleAndRotationShape) {
  const std::string head = "scene: model.glb\nconstraints:\n";
  EXPECT_EQ(errorOf(head + "  - from: {rotation: {quaternion: [0, 0, 0, 0]}}\n    to: {}\n"),
            at(3, 35,
               "key 'constraints[0].from.rotation.quaternion': expected a non-zero quaternion, got "
               "[0, 0, 0, 0]"));
  EXPECT_EQ(errorOf(head + "  - from: {rotation: {quaternion: [0, 0, 1]}}\n    to: {}\n"),
            at(3, 35,
               "key 'constraints[0].from.rotation.quaternion': expected a list of 4 numbers, got a "
               "list of 3"));
  EXPECT_EQ(errorOf(head + "  - from: {rotation: 90}\n    to: {}\n"),
            at(3, 22,
               "key 'constraints[0].from.rotation': expected Euler angles [x, y, z] in degrees or "
               "{quaternion: [x, y, z, w]}, got 90"));
  EXPECT_EQ(errorOf(head + "  - from: {}\n    to: {scale: 0}\n"),
            at(4, 17, "key 'constraints[0].to.scale': expected a number > 0, got 0"));
  EXPECT_EQ(errorOf(head + "  - from: {}\n    to: {scale: [1, -1, 1]}\n"),
            at(4, 21, "key 'constraints[0].to.scale[1]': expected a number > 0, got -1"));
}

TEST_F(ProjectionErrors, ConstraintWithoutFromOrToAndNodeWithTrs) {
  EXPECT_EQ(errorOf("scene: model.glb\nconstraints:\n  - to: {}\n"),
            at(3, 5,
               "key 'constraints[0].from': missing required key (F_f: the frame seen through the "
               "lackey)"));
  EXPECT_EQ(errorOf(lackey("    constraints:\n      - from: {}\n")),
            at(7, 9,
               "key 'lackeys[0].constraints[0].to': missing required key (F_t: where the boss "
               "sees it)"));
  EXPECT_EQ(errorOf("scene: model.glb\nconstraints:\n  - from: {}\n"
                    "    to: {node: T, position: [0, 0, 0]}\n"),
            at(4, 19,
               "key 'constraints[0].to.position': conflicts with 'constraints[0].to.node' (line "
               "4): a frame is a glTF node's or an explicit one, not both"));
  EXPECT_EQ(errorOf("scene: model.glb\nconstraints:\n  - from: {}\n    to: T\n"),
            at(4, 9,
               "key 'constraints[0].to': expected a map of position, rotation, scale, or of node, "
               "got \"T\""));
}

TEST_F(ProjectionErrors, UnknownKeysEverywhereSuggestTheClosest) {
  EXPECT_EQ(errorOf("scene: model.glb\nlackey:\n"),
            at(2, 1, "key 'lackey': unknown key; did you mean 'lackeys'?"));
  EXPECT_EQ(errorOf(lackey("    fovy: 30\n")),
            at(6, 5, "key 'lackeys[0].fovy': unknown key; did you mean 'fov'?"));
  EXPECT_EQ(errorOf(lackey("    weights:\n      center_of_interest: {point: [0, 0, 0]}\n")),
            at(7, 7,
               "key 'lackeys[0].weights.center_of_interest': unknown key; did you mean "
               "'centre_of_interest'?"));
  EXPECT_EQ(errorOf(lackey("    weights:\n      facing: {hi: 1}\n")),
            at(7, 16, "key 'lackeys[0].weights.facing.hi': unknown key; did you mean 'high'?"));
  EXPECT_EQ(errorOf("scene: model.glb\nconstraints:\n  - form: {}\n    to: {}\n"),
            at(3, 5, "key 'constraints[0].form': unknown key; did you mean 'from'?"));
  EXPECT_EQ(errorOf("scene: model.glb\nconstraints:\n  - from: {postion: [0, 0, 0]}\n"
                    "    to: {}\n"),
            at(3, 12, "key 'constraints[0].from.postion': unknown key; did you mean 'position'?"));
  EXPECT_EQ(errorOf("scene: model.glb\nsubdivision:\n  - levle: 2\n"),
            at(3, 5, "key 'subdivision[0].levle': unknown key; did you mean 'level'?"));
}

TEST_F(ProjectionErrors, SubdivisionLevelAndScheme) {
  EXPECT_EQ(errorOf("scene: model.glb\nsubdivision:\n  - level: 0\n"),
            at(3, 12, "key 'subdivision[0].level': expected an integer >= 1, got 0"));
  EXPECT_EQ(errorOf("scene: model.glb\nsubdivision:\n  - level: 5\n"),
            at(3, 12, "key 'subdivision[0].level': expected an integer <= 4, got 5"));
  EXPECT_EQ(errorOf("scene: model.glb\nsubdivision:\n  - scheme: lop\n"),
            at(3, 13,
               "key 'subdivision[0].scheme': expected one of 'catmark', 'loop', 'bilinear', got "
               "\"lop\"; did you mean 'loop'?"));
  EXPECT_EQ(errorOf("scene: model.glb\nsubdivision: {level: 2}\n"),
            at(2, 14, "key 'subdivision': expected a list, got a map"));
}

TEST_F(ProjectionErrors, IlluminationNormalizeAndDeform) {
  EXPECT_EQ(errorOf("scene: model.glb\nillumination: blended\n"),
            at(2, 15,
               "key 'illumination': expected one of 'boss', 'virtual', 'blend', got \"blended\"; "
               "did you mean 'blend'?"));
  EXPECT_EQ(errorOf("scene: model.glb\nnormalize: yes\n"),
            at(2, 12, "key 'normalize': expected true or false, got \"yes\""));
  EXPECT_EQ(errorOf(lackey("    deform: 1\n")),
            at(6, 13, "key 'lackeys[0].deform': expected true or false, got 1"));
  EXPECT_EQ(
      errorOf("scene: model.glb\nrender:\n  aovs: [weight]\n"),
      at(3, 10,
         "key 'render.aovs[0]': expected one of 'depth', 'normal', 'albedo', 'object_id', "
         "'weights', 'displacement', 'cryptomatte', got \"weight\"; did you mean 'weights'?"));
}

}  // namespace
}  // namespace ryan::test
