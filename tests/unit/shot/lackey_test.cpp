// What the projection sections (lackeys, constraints, subdivision, normalize, illumination)
// parse to, and their defaults (docs/shot-format.md "The non-linear projection").
#include "shot_fixture.h"

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace ryan::test {
namespace {

constexpr float kDeg = glm::pi<float>() / 180.0f;

void expectVec(const glm::vec3& got, const glm::vec3& want) {
  EXPECT_FLOAT_EQ(got.x, want.x);
  EXPECT_FLOAT_EQ(got.y, want.y);
  EXPECT_FLOAT_EQ(got.z, want.z);
}

void expectNear(const glm::dvec4& got, const glm::dvec4& want) {
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], 1e-12) << "component " << k;
}

using LackeyParse = ShotFileTest;

TEST_F(LackeyParse, DefaultsWhenAbsent) {
  const Shot s = load("scene: model.glb\n");
  EXPECT_TRUE(s.lackeys.empty());
  EXPECT_TRUE(s.constraints.empty());
  EXPECT_TRUE(s.subdivision.empty());
  EXPECT_FALSE(s.normalize);
  EXPECT_EQ(s.illumination, Illumination::Blend);  // paper §3.3: the default
  EXPECT_TRUE(s.illuminationObjects.empty());
  EXPECT_EQ(s.shadows, ShadowSource::Undeformed);

  const Shot empty = load("scene: model.glb\nlackeys:\nconstraints:\nsubdivision:\n");
  EXPECT_TRUE(empty.lackeys.empty());
  EXPECT_TRUE(empty.constraints.empty());
  EXPECT_TRUE(empty.subdivision.empty());
}

TEST_F(LackeyParse, SmallestLackeyTakesEveryDefault) {
  const Shot s = load(
      "scene: model.glb\n"
      "lackeys:\n"
      "  - name: a\n"
      "    eye: [0, 0, 5]\n"
      "    target: [0, 0, 0]\n");
  ASSERT_EQ(s.lackeys.size(), 1u);
  const LackeySpec& spec = s.lackeys[0];
  const Lackey& l = spec.lackey;
  EXPECT_EQ(l.name, "a");
  EXPECT_TRUE(spec.cameraNode.empty());
  EXPECT_FALSE(spec.yfov.has_value());
  expectVec(l.pose.eye, {0, 0, 5});
  expectVec(l.pose.target, {0, 0, 0});
  expectVec(l.pose.up, {0, 1, 0});
  EXPECT_FLOAT_EQ(l.pose.yfov, 40.0f * kDeg);  // as the boss's default
  EXPECT_FALSE(l.pose.aspect.has_value());     // the boss's x filmbox w/h
  EXPECT_FALSE(l.pose.near.has_value());       // the boss's
  EXPECT_FALSE(l.pose.far.has_value());
  EXPECT_EQ(l.filmbox, glm::vec4(0, 0, 1, 1));
  EXPECT_FALSE(l.depthRange.has_value());
  EXPECT_TRUE(l.deform);
  EXPECT_EQ(l.gain, 1.0f);
  EXPECT_TRUE(l.selection.empty());
  EXPECT_FALSE(l.centreOfInterest || l.direction || l.facing || l.painted);
  EXPECT_TRUE(l.constraints.empty());
  EXPECT_TRUE(spec.constraints.empty());
  EXPECT_TRUE(l.parent.empty());
  EXPECT_EQ(l.inbetweens, 0);
  EXPECT_EQ(l.blend, BlendMode::Linear);
  EXPECT_EQ(spec.where.file, shotPath());
  EXPECT_EQ(spec.where.line, 3);
  EXPECT_EQ(spec.where.column, 5);
  EXPECT_EQ(spec.where.key, "lackeys[0]");
}

TEST_F(LackeyParse, EveryFieldOfAFullLackey) {
  const Shot s = load(
      "scene: model.glb\n"                    // 1
      "illumination: virtual\n"               // 2
      "normalize: true\n"                     // 3
      "render:\n"                             // 4
      "  aovs: [weights, displacement]\n"     // 5
      "lackeys:\n"                            // 6
      "  - name: wide\n"                      // 7
      "    eye: [0, 3, 8]\n"                  // 8
      "    target: [0, 1, 0]\n"               // 9
      "  - name: closeup\n"                   // 10
      "    eye: [1, 1.6, 3]\n"                // 11
      "    target: [0, 1, 0]\n"               // 12
      "    up: [0, 0, 1]\n"                   // 13
      "    fov: 30\n"                         // 14
      "    near: 0.1\n"                       // 15
      "    far: 100\n"                        // 16
      "    aspect: 1.5\n"                     // 17
      "    filmbox: [0.25, 0.2, 0.5, 0.4]\n"  // 18
      "    depth_range: [0.1, 0.9]\n"         // 19
      "    deform: false\n"                   // 20
      "    blend: linear\n"                   // 21
      "    parent: wide\n"                    // 22
      "    inbetweens: 2\n"                   // 23
      "    weights:\n"                        // 24
      "      gain: 0.75\n"                    // 25
      "      select: [Table*, Chair]\n"       // 26
      "      centre_of_interest: {point: [0, 1, 0], inner: 0.5, outer: 2, falloff: linear}\n"
      "      direction: {inner: 10, outer: 25, falloff: gaussian}\n"              // 28
      "      facing: {low: 0.2, high: 0.8, relative_to: eye, falloff: smooth}\n"  // 29
      "      painted: {attribute: COLOR_0, channel: b}\n"                         // 30
      "    constraints:\n"                                                        // 31
      "      - name: pin\n"                                                       // 32
      "        objects: [Pillar]\n"                                               // 33
      "        from: {position: [1, 2, 3], rotation: [0, 90, 0], scale: 2}\n"     // 34
      "        to: {node: PillarTarget}\n");                                      // 35
  EXPECT_EQ(s.illumination, Illumination::Virtual);
  EXPECT_TRUE(s.normalize);
  EXPECT_EQ(s.render.aovs, (std::vector<Aov>{Aov::Weights, Aov::Displacement}));
  ASSERT_EQ(s.lackeys.size(), 2u);
  EXPECT_EQ(s.lackeys[0].lackey.name, "wide");

  const LackeySpec& spec = s.lackeys[1];
  const Lackey& l = spec.lackey;
  EXPECT_EQ(l.name, "closeup");
  EXPECT_TRUE(spec.cameraNode.empty());
  expectVec(l.pose.eye, {1.0f, 1.6f, 3.0f});
  expectVec(l.pose.target, {0, 1, 0});
  expectVec(l.pose.up, {0, 0, 1});
  ASSERT_TRUE(spec.yfov.has_value());
  EXPECT_FLOAT_EQ(*spec.yfov, 30.0f * kDeg);
  EXPECT_FLOAT_EQ(l.pose.yfov, 30.0f * kDeg);  // degrees in the shot, radians in Lackey
  EXPECT_EQ(l.pose.near, 0.1f);
  EXPECT_EQ(l.pose.far, 100.0f);
  EXPECT_EQ(l.pose.aspect, 1.5f);
  EXPECT_EQ(l.filmbox, glm::vec4(0.25f, 0.2f, 0.5f, 0.4f));
  ASSERT_TRUE(l.depthRange.has_value());
  EXPECT_EQ(*l.depthRange, glm::vec2(0.1f, 0.9f));
  EXPECT_FALSE(l.deform);
  EXPECT_EQ(l.blend, BlendMode::Linear);
  EXPECT_EQ(l.parent, "wide");
  EXPECT_EQ(l.inbetweens, 2);

  EXPECT_FLOAT_EQ(l.gain, 0.75f);
  EXPECT_EQ(l.selection, (std::vector<std::string>{"Table*", "Chair"}));
  ASSERT_TRUE(l.centreOfInterest.has_value());
  expectVec(l.centreOfInterest->point, {0, 1, 0});
  EXPECT_FLOAT_EQ(l.centreOfInterest->inner, 0.5f);
  EXPECT_FLOAT_EQ(l.centreOfInterest->outer, 2.0f);
  EXPECT_EQ(l.centreOfInterest->falloff, Falloff::Linear);
  ASSERT_TRUE(l.direction.has_value());
  EXPECT_FLOAT_EQ(l.direction->inner, 10.0f * kDeg);
  EXPECT_FLOAT_EQ(l.direction->outer, 25.0f * kDeg);
  EXPECT_EQ(l.direction->falloff, Falloff::Gaussian);
  ASSERT_TRUE(l.facing.has_value());
  EXPECT_FLOAT_EQ(l.facing->low, 0.2f);
  EXPECT_FLOAT_EQ(l.facing->high, 0.8f);
  EXPECT_EQ(l.facing->relativeTo, FacingRelativeTo::Eye);
  EXPECT_EQ(l.facing->falloff, Falloff::Smooth);
  ASSERT_TRUE(l.painted.has_value());
  EXPECT_EQ(l.painted->attribute, "COLOR_0");
  EXPECT_EQ(l.painted->channel, 2);  // b

  // Positions kept for the checks that need the scene (counted from the text above).
  EXPECT_EQ(spec.where.line, 10);
  EXPECT_EQ(spec.where.column, 5);
  EXPECT_EQ(spec.parentWhere.line, 22);
  EXPECT_EQ(spec.parentWhere.column, 13);
  EXPECT_EQ(spec.parentWhere.key, "lackeys[1].parent");
  EXPECT_EQ(spec.selectionWhere.line, 26);
  EXPECT_EQ(spec.selectionWhere.column, 15);
  EXPECT_EQ(spec.selectionWhere.key, "lackeys[1].weights.select");
  EXPECT_EQ(spec.paintedWhere.line, 30);
  EXPECT_EQ(spec.paintedWhere.column, 28);  // the attribute's value
  EXPECT_EQ(spec.paintedWhere.key, "lackeys[1].weights.painted.attribute");

  // The lackey's own constraint; Lackey::constraints stays for the job to fill.
  EXPECT_TRUE(l.constraints.empty());
  ASSERT_EQ(spec.constraints.size(), 1u);
  const ConstraintSpec& c = spec.constraints[0];
  EXPECT_EQ(c.name, "pin");
  EXPECT_EQ(c.objects, (std::vector<std::string>{"Pillar"}));
  EXPECT_EQ(c.objectsWhere.line, 33);
  EXPECT_EQ(c.objectsWhere.column, 18);
  EXPECT_EQ(c.where.line, 32);
  EXPECT_TRUE(c.from.node.empty());
  // from: translation (1, 2, 3), 90 degrees about Y, scale 2: the local x axis goes to -z,
  // twice as long; the local z axis to +x.
  const glm::dmat4 from = c.from.frame.matrix();
  expectNear(from * glm::dvec4(0, 0, 0, 1), {1, 2, 3, 1});
  expectNear(from * glm::dvec4(1, 0, 0, 0), {0, 0, -2, 0});
  expectNear(from * glm::dvec4(0, 0, 1, 0), {2, 0, 0, 0});
  expectNear(from * glm::dvec4(0, 1, 0, 0), {0, 2, 0, 0});
  EXPECT_EQ(c.to.node, "PillarTarget");
  EXPECT_EQ(c.to.where.line, 35);
  EXPECT_EQ(c.to.where.column, 20);
  EXPECT_EQ(c.to.where.key, "lackeys[1].constraints[0].to.node");
}

TEST_F(LackeyParse, CameraNodeLackeyAndItsOverrides) {
  const Shot s = load(
      "scene: model.glb\n"
      "lackeys:\n"
      "  - name: side\n"
      "    node: SideCam\n"
      "    fov: 25\n"
      "    near: 0.5\n");
  ASSERT_EQ(s.lackeys.size(), 1u);
  const LackeySpec& spec = s.lackeys[0];
  EXPECT_EQ(spec.cameraNode, "SideCam");
  EXPECT_EQ(spec.cameraNodeWhere.line, 4);
  EXPECT_EQ(spec.cameraNodeWhere.column, 11);
  EXPECT_EQ(spec.cameraNodeWhere.key, "lackeys[0].node");
  ASSERT_TRUE(spec.yfov.has_value());
  EXPECT_FLOAT_EQ(*spec.yfov, 25.0f * kDeg);

  // The node's camera: at (1, 2, 3) looking down its -Z; lens yfov 0.9, aspect 2, far 40.
  SceneCamera cam;
  cam.type = CameraType::Perspective;
  cam.yfov = 0.9f;
  cam.aspectRatio = 2.0f;
  cam.znear = 0.2f;
  cam.zfar = 40.0f;
  cam.cameraToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(1, 2, 3));
  const LackeyPose p = lackeyPoseFromNode(spec, cam);
  expectVec(p.eye, {1, 2, 3});
  expectVec(glm::normalize(p.target - p.eye), {0, 0, -1});
  expectVec(p.up, {0, 1, 0});
  EXPECT_FLOAT_EQ(p.yfov, 25.0f * kDeg);  // the shot's fov wins
  EXPECT_EQ(p.aspect, 2.0f);              // the node's
  EXPECT_EQ(p.near, 0.5f);                // the shot's
  EXPECT_EQ(p.far, 40.0f);                // the node's

  // A near from the shot beyond the node's far is an error at the node's value.
  const Shot bad = load(
      "scene: model.glb\nlackeys:\n  - name: side\n    node: SideCam\n"
      "    near: 50\n");
  try {
    lackeyPoseFromNode(bad.lackeys[0], cam);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              shotPath() +
                  ":4:11: key 'lackeys[0].node': camera node 'SideCam': near 50 is not below far "
                  "40 (one from the shot, one from the node)");
  }
  cam.type = CameraType::Orthographic;
  try {
    lackeyPoseFromNode(spec, cam);
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind(shotPath() + ":4:11: key 'lackeys[0].node': ", 0), 0u)
        << e.what();
  }
}

TEST_F(LackeyParse, WeightTermDefaultsAndShortForms) {
  const Shot s = load(
      "scene: model.glb\n"
      "lackeys:\n"
      "  - name: a\n"
      "    eye: [0, 0, 5]\n"
      "    target: [0, 0, 0]\n"
      "    weights:\n"
      "      select: Table\n"
      "      centre_of_interest: {point: [1, 2, 3]}\n"
      "      direction: {}\n"
      "      facing: {}\n"
      "      painted: _WEIGHT_TABLE\n"
      "  - name: b\n"
      "    eye: [0, 0, 5]\n"
      "    target: [0, 0, 0]\n"
      "    weights: {painted: {}}\n");
  ASSERT_EQ(s.lackeys.size(), 2u);
  const Lackey& a = s.lackeys[0].lackey;
  EXPECT_EQ(a.selection, (std::vector<std::string>{"Table"}));
  const CentreOfInterest coi;  // lackey.h's defaults are the shot's
  ASSERT_TRUE(a.centreOfInterest.has_value());
  expectVec(a.centreOfInterest->point, {1, 2, 3});
  EXPECT_EQ(a.centreOfInterest->inner, coi.inner);
  EXPECT_EQ(a.centreOfInterest->outer, coi.outer);
  EXPECT_EQ(a.centreOfInterest->falloff, Falloff::Smooth);
  ASSERT_TRUE(a.direction.has_value());
  EXPECT_FLOAT_EQ(a.direction->inner, DirectionCone{}.inner);
  EXPECT_FLOAT_EQ(a.direction->outer, DirectionCone{}.outer);
  ASSERT_TRUE(a.facing.has_value());
  EXPECT_EQ(a.facing->low, 0.0f);
  EXPECT_EQ(a.facing->high, 1.0f);
  EXPECT_EQ(a.facing->relativeTo, FacingRelativeTo::Axis);
  ASSERT_TRUE(a.painted.has_value());
  EXPECT_EQ(a.painted->attribute, "_WEIGHT_TABLE");
  EXPECT_EQ(a.painted->channel, 0);
  EXPECT_EQ(s.lackeys[0].paintedWhere.line, 11);
  EXPECT_EQ(s.lackeys[0].paintedWhere.column, 16);
  const Lackey& b = s.lackeys[1].lackey;
  ASSERT_TRUE(b.painted.has_value());
  EXPECT_EQ(b.painted->attribute, "_WEIGHT");
  EXPECT_EQ(b.painted->channel, 0);
}

TEST_F(LackeyParse, FilmboxMayExtendOutsideTheImage) {
  const Shot s = load(
      "scene: model.glb\n"
      "lackeys:\n"
      "  - {name: a, eye: [0, 0, 5], target: [0, 0, 0], filmbox: [-0.5, 0.75, 2, 1]}\n");
  EXPECT_EQ(s.lackeys[0].lackey.filmbox, glm::vec4(-0.5f, 0.75f, 2.0f, 1.0f));
}

TEST_F(LackeyParse, ReversedDepthRangeAndLogBlend) {
  const Shot s = load(
      "scene: model.glb\n"
      "lackeys:\n"
      "  - {name: a, eye: [0, 0, 5], target: [0, 0, 0], depth_range: [1, 0], blend: log}\n");
  EXPECT_EQ(*s.lackeys[0].lackey.depthRange, glm::vec2(1.0f, 0.0f));
  EXPECT_EQ(s.lackeys[0].lackey.blend, BlendMode::Log);
}

TEST_F(LackeyParse, SharedConstraintsAndFrameForms) {
  const Shot s = load(
      "scene: model.glb\n"
      "constraints:\n"
      "  - objects: Pillar*\n"
      "    from: {}\n"
      "    to: {rotation: {quaternion: [0, 0, 2, 0]}, scale: [1, 2, 3]}\n"
      "  - from: {node: A}\n"
      "    to: {position: [0, 0, 1]}\n");
  ASSERT_EQ(s.constraints.size(), 2u);
  const ConstraintSpec& c0 = s.constraints[0];
  EXPECT_EQ(c0.name, "constraints[0]");  // the default name
  EXPECT_EQ(c0.objects, (std::vector<std::string>{"Pillar*"}));
  // from {}: the identity frame.
  expectNear(c0.from.frame.matrix() * glm::dvec4(1, 2, 3, 1), {1, 2, 3, 1});
  // to: the quaternion [x, y, z, w] = [0, 0, 2, 0] normalised: 180 degrees about Z.
  const glm::dmat4 to = c0.to.frame.matrix();
  expectNear(to * glm::dvec4(1, 0, 0, 0), {-1, 0, 0, 0});
  expectNear(to * glm::dvec4(0, 1, 0, 0), {0, -2, 0, 0});
  expectNear(to * glm::dvec4(0, 0, 1, 0), {0, 0, 3, 0});

  const ConstraintSpec& c1 = s.constraints[1];
  EXPECT_EQ(c1.name, "constraints[1]");
  EXPECT_TRUE(c1.objects.empty());  // every object: global
  EXPECT_EQ(c1.objectsWhere.line, 6);
  EXPECT_EQ(c1.from.node, "A");
  EXPECT_EQ(c1.from.where.line, 6);
  EXPECT_EQ(c1.from.where.column, 18);
  EXPECT_TRUE(c1.to.node.empty());
  expectNear(c1.to.frame.matrix() * glm::dvec4(0, 0, 0, 1), {0, 0, 1, 1});
}

TEST_F(LackeyParse, SubdivisionRules) {
  const Shot s = load(
      "scene: model.glb\n"
      "subdivision:\n"
      "  - nodes: [Figure*, Head]\n"
      "    level: 4\n"
      "    scheme: catmark\n"
      "  - {nodes: Floor, scheme: bilinear}\n"
      "  - {}\n");
  ASSERT_EQ(s.subdivision.size(), 3u);
  EXPECT_EQ(s.subdivision[0].nodes, (std::vector<std::string>{"Figure*", "Head"}));
  EXPECT_EQ(s.subdivision[0].level, 4);
  EXPECT_EQ(s.subdivision[0].scheme, SubdivisionScheme::Catmark);
  EXPECT_EQ(s.subdivision[0].nodesWhere.line, 3);
  EXPECT_EQ(s.subdivision[0].nodesWhere.column, 12);
  EXPECT_EQ(s.subdivision[1].nodes, (std::vector<std::string>{"Floor"}));
  EXPECT_EQ(s.subdivision[1].level, 1);
  EXPECT_EQ(s.subdivision[1].scheme, SubdivisionScheme::Bilinear);
  EXPECT_TRUE(s.subdivision[2].nodes.empty());  // every mesh
  EXPECT_EQ(s.subdivision[2].level, 1);
  EXPECT_EQ(s.subdivision[2].scheme, SubdivisionScheme::Loop);
}

}  // namespace
}  // namespace ryan::test
