// Orbit lackeys (issue 12): the boss camera turned rigidly about a pivot, dollied and zoomed
// about it; the pivot projects to the same image point through the lackey as through the boss.
#include "render/projection_setup.h"
#include "render/scene_poser.h"

#include <ryan/boss_camera.h>
#include <ryan/error.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

namespace ryan {
namespace {

namespace fs = std::filesystem;

fs::path writeShot(const std::string& name, const std::string& scene, const std::string& lackey) {
  const fs::path dir = fs::temp_directory_path() / ("ryan-orbit-" + name);
  fs::create_directories(dir);
  const fs::path file = dir / "shot.yaml";
  std::ofstream(file) << "scene: " << scene << "\n"
                      << "frames: {start: 1, end: 24}\n"
                      << "camera: {eye: [2, 1, 12], target: [0, 0, 0], fov: 35}\n"
                      << "lackeys:\n"
                      << "  - name: turned\n"
                      << lackey;
  return file;
}

std::string projectionScene() {
  return (fs::path(RYAN_SOURCE_DIR) / "scenes/projection/projection.glb").string();
}

glm::dvec3 screen(const Camera& c, const glm::vec3& p) {
  const glm::dvec4 q = c.worldToScreenDouble() * glm::dvec4(glm::dvec3(p), 1.0);
  return glm::dvec3(q) / q.w;
}

struct Resolved {
  Camera boss;
  Lackey lackey;
};

Resolved resolve(const Shot& shot, ScenePoser& poser, double t) {
  const Scene& scene = poser.at(t);
  Resolved r{resolveBossCamera(shot, scene), {}};
  r.lackey = resolveProjection(shot, scene, r.boss).lackeys.at(0);
  return r;
}

TEST(Orbit, ThePivotStaysWhereTheBossSeesItThroughTurnDollyAndZoom) {
  const glm::vec3 pivot(0.4f, 0.6f, -0.3f);
  const Shot shot = loadShot(writeShot("point", projectionScene(),
                                       "    orbit: {pivot: [0.4, 0.6, -0.3], yaw: 30, pitch: -10, "
                                       "roll: 5, dolly: 0.7, zoom: 1.5}\n"));
  ScenePoser poser(shot);
  const Resolved r = resolve(shot, poser, 0.0);
  const Camera lackey = lackeyCamera(r.lackey, r.boss);
  const glm::dvec3 b = screen(r.boss, pivot), l = screen(lackey, pivot);
  EXPECT_NEAR(l.x, b.x, 1e-5);
  EXPECT_NEAR(l.y, b.y, 1e-5);
  // It is a real turn: the eye moved, at 0.7 of the boss's distance to the pivot.
  const glm::vec3 fromBoss = r.boss.eye() - pivot, fromLackey = lackey.eye() - pivot;
  EXPECT_NEAR(glm::length(fromLackey), 0.7f * glm::length(fromBoss), 1e-4f);
  const float angle = std::acos(glm::dot(glm::normalize(fromBoss), glm::normalize(fromLackey)));
  EXPECT_GT(angle, glm::radians(25.0f));
  EXPECT_LT(angle, glm::radians(40.0f));
  EXPECT_NEAR(r.lackey.filmbox.z, 1.5f, 1e-6f);  // zoomed about the pivot's image point
}

TEST(Orbit, AYawAloneTurnsAboutTheBossUpAxisByTheAngle) {
  const glm::vec3 pivot(0.0f, 0.0f, 0.0f);
  const Shot shot =
      loadShot(writeShot("yaw", projectionScene(), "    orbit: {pivot: [0, 0, 0], yaw: 30}\n"));
  ScenePoser poser(shot);
  const Resolved r = resolve(shot, poser, 0.0);
  const Camera lackey = lackeyCamera(r.lackey, r.boss);
  const glm::vec3 a = glm::normalize(r.boss.eye() - pivot),
                  c = glm::normalize(lackey.eye() - pivot);
  EXPECT_NEAR(std::acos(glm::clamp(glm::dot(a, c), -1.0f, 1.0f)), glm::radians(30.0f), 1e-4f);
  EXPECT_NEAR(lackey.yfov(), r.boss.yfov(), 1e-6f);
  EXPECT_EQ(r.lackey.filmbox, glm::vec4(0, 0, 1, 1));
}

TEST(Orbit, KeyedYawAndAJointPivotFollowTheFrame) {
  const fs::path rigged = fs::path(RYAN_GLTF_SAMPLES) / "RiggedSimple/glTF-Binary/RiggedSimple.glb";
  if (!fs::exists(rigged)) GTEST_SKIP() << "glTF samples folder " << RYAN_GLTF_SAMPLES << " absent";
  const Shot shot = loadShot(
      writeShot("joint", rigged.string(),
                "    orbit: {joint: Bone.001, yaw: {keys: [[1, 0], [24, 40]]}, dolly: 0.8}\n"));
  ScenePoser poser(shot);
  for (int frame : {1, 12, 24}) {
    const Shot at = shot.at(frame);
    const double t = frameTime(at, frame);
    const Resolved r = resolve(at, poser, t);
    const Scene& scene = poser.scene();
    const auto bone = std::find_if(scene.nodes.begin(), scene.nodes.end(),
                                   [](const Node& n) { return n.name == "Bone.001"; });
    ASSERT_NE(bone, scene.nodes.end());
    const glm::vec3 pivot(bone->world[3]);
    const Camera lackey = lackeyCamera(r.lackey, r.boss);
    const glm::dvec3 b = screen(r.boss, pivot), l = screen(lackey, pivot);
    EXPECT_NEAR(l.x, b.x, 1e-5) << frame;
    EXPECT_NEAR(l.y, b.y, 1e-5) << frame;
    const float turned = glm::length(lackey.forward() - r.boss.forward());
    if (frame == 1) {
      EXPECT_NEAR(turned, 0.0f, 1e-5f);
    } else if (frame == 24) {
      EXPECT_GT(turned, 0.3f);
    }
  }
}

TEST(Orbit, ShotErrorsNameTheKey) {
  auto message = [](const std::string& name, const std::string& lackey) {
    try {
      const Shot shot = loadShot(writeShot(name, projectionScene(), lackey));
      ScenePoser poser(shot);
      (void)resolve(shot, poser, 0.0);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(
      message("e1", "    eye: [1, 1, 1]\n    target: [0, 0, 0]\n    orbit: {pivot: [0, 0, 0]}\n")
          .find("key 'lackeys[0].eye': an orbit lackey takes its pose"),
      std::string::npos);
  EXPECT_NE(message("e2", "    orbit: {yaw: 10}\n").find("expected the pivot"), std::string::npos);
  EXPECT_NE(message("e3", "    orbit: {node: Nope}\n").find("shot.yaml:6:"), std::string::npos);
  EXPECT_NE(message("e4", "    orbit: {pivot: [0, 0, 30]}\n").find("not in front of the boss"),
            std::string::npos);
}

}  // namespace
}  // namespace ryan
