// The camera rays of a packet, eight lanes at once (docs/rendering.md "Tiles and threads"):
// the jittered screen points, then, for a perspective camera, the unprojection through S^-1
// as one loop over the lanes' float arrays that the compiler vectorises. Each lane repeats
// Camera::generateRay's arithmetic in its order (glm's M v is (m0 x + m1 y) + (m2 z + m3 w),
// normalize is v * (1 / sqrt(dot)), dot is (x + y) + z), so the rays are bit for bit the
// same (tested).
#pragma once

#include "render/sampling.h"
#include "trace/trace.h"

#include <ryan/camera.h>

#include <cmath>

namespace ryan::render {

class CameraRays {
 public:
  CameraRays(const Camera& camera, int width, int height, int strata)
      : camera_(&camera),
        perspective_(camera.type() == CameraType::Perspective),
        width_(float(width)),
        height_(float(height)),
        strata_(strata),
        depth_(camera.depthRange().y),
        near_(camera.near()),
        far_(camera.far()),
        eye_(camera.eye()),
        forward_(camera.forward()),
        s_(camera.screenToWorld()) {}

  // Sample `sample` of pixels (px[k], py[k]) on the valid lanes; the others get an empty ray
  // (tfar < tnear). x, y: the lanes' screen points.
  void generate(const int px[8], const int py[8], int sample, const trace::Valid8& valid,
                trace::Ray8& rays, float x[8], float y[8]) const {
    for (int k = 0; k < 8; ++k) {
      const glm::vec2 o = pixelSample(px[k], py[k], sample, strata_);
      // Row 0 is the top of the image; screen y goes up.
      x[k] = (float(px[k]) + o.x) / width_;
      y[k] = 1.0f - (float(py[k]) + o.y) / height_;
    }
    if (perspective_) {
      perspectiveRays(x, y, rays);
    } else {
      for (int k = 0; k < 8; ++k) {
        const Ray r = camera_->generateRay(x[k], y[k]);
        rays.set(k, r.origin, r.direction, r.tnear, r.tfar);
      }
    }
    for (int k = 0; k < 8; ++k)
      if (!valid.lane[k]) rays.set(k, glm::vec3(0.0f), glm::vec3(0.0f, 0.0f, -1.0f), 0.0f, -1.0f);
  }

  // The screen step of one pixel in x and y.
  float pixelWidth() const { return 1.0f / width_; }
  float pixelHeight() const { return 1.0f / height_; }
  const Camera& camera() const { return *camera_; }

 private:
  // Camera::generateRay's perspective branch over the 8 lanes.
  void perspectiveRays(const float* x, const float* y, trace::Ray8& rays) const {
    const glm::mat4& m = s_;
    for (int k = 0; k < 8; ++k) {
      // farPoint = S^-1 (x, y, d1, 1)
      const float px = (m[0].x * x[k] + m[1].x * y[k]) + (m[2].x * depth_ + m[3].x);
      const float py = (m[0].y * x[k] + m[1].y * y[k]) + (m[2].y * depth_ + m[3].y);
      const float pz = (m[0].z * x[k] + m[1].z * y[k]) + (m[2].z * depth_ + m[3].z);
      const float pw = (m[0].w * x[k] + m[1].w * y[k]) + (m[2].w * depth_ + m[3].w);
      const float dx = px / pw - eye_.x, dy = py / pw - eye_.y, dz = pz / pw - eye_.z;
      const float inv = 1.0f / std::sqrt((dx * dx + dy * dy) + dz * dz);
      const float nx = dx * inv, ny = dy * inv, nz = dz * inv;
      const float cosAxis = (nx * forward_.x + ny * forward_.y) + nz * forward_.z;
      rays.orgX[k] = eye_.x, rays.orgY[k] = eye_.y, rays.orgZ[k] = eye_.z;
      rays.dirX[k] = nx, rays.dirY[k] = ny, rays.dirZ[k] = nz;
      rays.tnear[k] = near_ / cosAxis;
      rays.tfar[k] = far_ / cosAxis;
      rays.time[k] = 0.0f, rays.mask[k] = 0xFFFFFFFFu, rays.id[k] = unsigned(k), rays.flags[k] = 0;
    }
  }

  const Camera* camera_;
  bool perspective_;
  float width_, height_;
  int strata_;
  float depth_, near_, far_;
  glm::vec3 eye_, forward_;
  glm::mat4 s_;
};

}  // namespace ryan::render
