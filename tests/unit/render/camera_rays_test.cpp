// The packets' camera rays (src/render/camera_rays.h) are Camera::generateRay's, bit for bit.
#include "render/camera_rays.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include <cstring>

namespace ryan::render {
namespace {

bool sameBits(float a, float b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expectSameRays(const Camera& cam, int width, int height, int spp) {
  const int strata = strataPerSide(spp);
  const CameraRays rays(cam, width, height, strata);
  int checked = 0;
  for (int by = 0; by < height; by += 2)
    for (int bx = 0; bx < width; bx += 4)
      for (int s = 0; s < spp; ++s) {
        int px[8], py[8];
        trace::Valid8 valid;
        for (int k = 0; k < 8; ++k) {
          px[k] = bx + k % 4, py[k] = by + k / 4;
          valid.lane[k] = k == 5 ? 0 : -1;  // one inactive lane: an empty ray
        }
        trace::Ray8 r;
        float sx[8], sy[8];
        rays.generate(px, py, s, valid, r, sx, sy);
        EXPECT_LT(r.tfar[5], r.tnear[5]);
        for (int k = 0; k < 8; ++k) {
          if (!valid.lane[k]) continue;
          const glm::vec2 o = pixelSample(px[k], py[k], s, strata);
          const Ray e = cam.generateRay((float(px[k]) + o.x) / float(width),
                                        1.0f - (float(py[k]) + o.y) / float(height));
          EXPECT_EQ(sx[k], (float(px[k]) + o.x) / float(width));
          ASSERT_TRUE(sameBits(r.orgX[k], e.origin.x) && sameBits(r.orgY[k], e.origin.y) &&
                      sameBits(r.orgZ[k], e.origin.z))
              << "pixel " << px[k] << "," << py[k] << " sample " << s;
          ASSERT_TRUE(sameBits(r.dirX[k], e.direction.x) && sameBits(r.dirY[k], e.direction.y) &&
                      sameBits(r.dirZ[k], e.direction.z))
              << "pixel " << px[k] << "," << py[k] << " sample " << s;
          ASSERT_TRUE(sameBits(r.tnear[k], e.tnear) && sameBits(r.tfar[k], e.tfar));
          ++checked;
        }
      }
  EXPECT_EQ(checked, width * height * spp * 7 / 8);
}

TEST(CameraRays, APacketIsGenerateRayBitForBit) {
  const Camera persp =
      Camera::lookAt({1, 5, 13}, {0, 0, -1}, {0, 1, 0}, 0.9f, 16.0f / 9.0f, 0.1f, 100.0f);
  expectSameRays(persp, 64, 36, 4);
  Camera box = persp;  // a filmbox and depth range: S is no longer the plain projection
  box.setFilmbox({0.2f, 0.1f, 0.5f, 0.6f});
  box.setDepthRange({0.1f, 0.9f});
  expectSameRays(box, 32, 18, 3);
  SceneCamera sc;
  sc.type = CameraType::Orthographic;
  sc.xmag = 3.0f, sc.ymag = 2.0f, sc.znear = 0.5f;
  sc.cameraToWorld = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 1.0f, 10.0f));
  expectSameRays(Camera::fromSceneCamera(sc, 1.5f, 50.0f), 24, 16, 1);
}

}  // namespace
}  // namespace ryan::render
