// Creating the Embree device must not pin the calling thread: the OpenMP render threads
// inherit its CPU mask, and a one-core mask made 2 threads render no faster than 1.
#include "trace/trace.h"

#include <gtest/gtest.h>
#include <sched.h>

namespace ryan::trace {
namespace {

cpu_set_t currentMask() {
  cpu_set_t set;
  CPU_ZERO(&set);
  sched_getaffinity(0, sizeof set, &set);
  return set;
}

// Taken at load time, before any test can have created the (lazily made) device.
const cpu_set_t gMaskAtStart = currentMask();

TEST(Device, LeavesTheCallingThreadsCpuMaskAlone) {
  Mesh m;
  m.name = "triangle";
  m.positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  m.triangles = {{0, 1, 2}};
  Scene scene;
  scene.meshes.push_back(m);
  scene.bounds.extend(glm::vec3(0));
  scene.bounds.extend(glm::vec3(1, 1, 0));
  Accel accel(scene, {});
  ASSERT_GT(accel.triangles(), 0u);
  cpu_set_t now = currentMask();
  EXPECT_EQ(CPU_COUNT(&now), CPU_COUNT(&gMaskAtStart));
  EXPECT_TRUE(CPU_EQUAL(&now, &gMaskAtStart));
}

}  // namespace
}  // namespace ryan::trace
