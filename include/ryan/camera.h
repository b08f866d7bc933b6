// A linear camera in the paper's terms (paper §2, docs/projection-model.md): S = V M C.
// Screen space is the boss image in normalised coordinates: x, y in [0, 1], origin
// bottom-left, y up; z is canonical depth in [0, 1] mapped linearly to the depth range.
#pragma once

#include <ryan/scene.h>

#include <glm/glm.hpp>

#include <span>
#include <string>

namespace ryan {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit length
  float tnear = 0.0f;
  float tfar = 0.0f;  // distance along the unit direction to the far plane
};

class Camera {
 public:
  // A perspective camera looking from eye at target. yfov in radians, aspect = width/height.
  // Throws InputError (message prefixed by `what`) if eye == target, up is parallel to the
  // view direction, the fov is not in (0, pi), aspect <= 0, or not 0 < near < far.
  static Camera lookAt(const glm::vec3& eye, const glm::vec3& target, const glm::vec3& up,
                       float yfov, float aspect, float near, float far,
                       const std::string& what = "camera");
  // From a glTF camera's world matrix (looks down -Z). Same checks; the matrix must be
  // invertible with finite entries.
  static Camera fromSceneCamera(const SceneCamera& cam, float imageAspect, float far,
                                const std::string& what = "camera");

  // C: world -> eye (right-handed, looks down -z).
  const glm::mat4& view() const { return view_; }
  // M: eye -> clip, z in [0, 1] after the divide (perspectiveRH_ZO / orthoRH_ZO).
  const glm::mat4& projection() const { return projection_; }
  // V: canonical -> screen, x/y to the filmbox, z to the depth range.
  const glm::mat4& viewport() const { return viewport_; }
  // S = V M C: world -> screen, formed once in double (S is projective and badly scaled,
  // near << far; the deformation's A_i = S_b^-1 Con S_i multiplies these), and its float copy.
  const glm::dmat4& worldToScreenDouble() const { return worldToScreenDouble_; }
  const glm::mat4& worldToScreen() const { return worldToScreen_; }
  const glm::mat4& screenToWorld() const { return screenToWorld_; }
  // M C: world -> clip (for the EXR worldToNDC attribute).
  glm::mat4 worldToClip() const { return projection_ * view_; }

  // [x0, y0, width, height] in the boss image; default the whole image. Throws InputError
  // (prefixed by `what`) for a width or height <= 0 or non-finite values.
  void setFilmbox(const glm::vec4& filmbox, const std::string& what = "camera");
  // [d0, d1]: canonical depth 0..1 maps linearly to d0..d1. Default [0, 1]. d0 > d1 is
  // allowed (reversed depth); d0 == d1 or non-finite values throw InputError.
  void setDepthRange(const glm::vec2& range, const std::string& what = "camera");
  const glm::vec4& filmbox() const { return filmbox_; }
  const glm::vec2& depthRange() const { return depthRange_; }

  glm::vec3 eye() const { return eye_; }
  glm::vec3 forward() const { return forward_; }  // unit optical axis
  CameraType type() const { return type_; }
  float yfov() const { return yfov_; }  // perspective; 0 for orthographic
  float aspect() const { return aspect_; }
  float near() const { return near_; }
  float far() const { return far_; }

  // The primary ray through screen point (x, y) in [0, 1]^2, from the near plane (ortho) or
  // the eye (perspective) to the far plane.
  Ray generateRay(float x, float y) const;

 private:
  void update();

  CameraType type_ = CameraType::Perspective;
  glm::vec3 eye_{0.0f};
  glm::vec3 forward_{0.0f, 0.0f, -1.0f};
  float yfov_ = 0.7f, aspect_ = 1.0f, near_ = 0.1f, far_ = 100.0f;
  float xmag_ = 1.0f, ymag_ = 1.0f;
  glm::vec4 filmbox_{0.0f, 0.0f, 1.0f, 1.0f};
  glm::vec2 depthRange_{0.0f, 1.0f};
  glm::mat4 view_{1.0f}, projection_{1.0f}, viewport_{1.0f};
  glm::dmat4 worldToScreenDouble_{1.0};
  glm::mat4 worldToScreen_{1.0f}, screenToWorld_{1.0f};
};

// Directions frameBounds looks from (towards the bounds' centre, +Y up).
namespace framing {
// A glTF file's front: glTF's +Z faces the viewer (glTF 2.0 §3.4), so a bare model is seen
// as its author modelled it.
inline constexpr glm::vec3 kFront{0.0f, 0.0f, 1.0f};
// Front and above, to the right: shows depth and the cameras' frusta (--view overview).
inline constexpr glm::vec3 kFrontAbove{0.4f, 0.35f, 1.0f};
}  // namespace framing

// A perspective camera that looks at the centre of `bounds` (e.g. Scene::bounds) from
// direction `from`, at the smallest distance that keeps every corner of the bounds inside
// both the vertical and the horizontal fov with a 10% margin (the tightest corner lands at
// 1 / 1.1 of the half-width or half-height from the centre). Near and far leave the bounds'
// radius of slack. Throws InputError "<what>: scene has no geometry to frame" for empty
// bounds.
Camera frameBounds(const Bounds& bounds, float aspect, float yfovRadians, const glm::vec3& from,
                   const std::string& what = "camera");

// The tightest view of `points` looking along -`from` (+Y up): the camera's left, right, top
// and bottom planes, each inset by the same 10% margin as frameBounds, touch the outermost
// points, and the eye is the nearest point where they all hold, so the points' projection is
// centred in the image on its tighter axis (not the centre of their bounds, which a third-
// person view of scattered cameras leaves mostly empty). Near and far as frameBounds. Throws
// InputError "<what>: ..." for no points, a non-finite one or a zero `from`.
Camera framePoints(std::span<const glm::vec3> points, float aspect, float yfovRadians,
                   const glm::vec3& from, const std::string& what = "camera");

}  // namespace ryan
