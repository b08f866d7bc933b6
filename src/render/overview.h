// --view overview (paper §3.4, the "global view"; docs/views.md): a third-person camera that
// renders the undeformed scene, with every camera's frustum, every lackey's filmbox and the
// constraint frames F_f / F_t drawn over it as depth-tested lines.
#pragma once

#include <ryan/camera.h>
#include <ryan/film.h>
#include <ryan/projection.h>
#include <ryan/scene.h>
#include <ryan/shot.h>

#include <glm/glm.hpp>

#include <iterator>
#include <span>
#include <vector>

namespace ryan {

// A world-space segment and its linear RGB colour.
struct OverviewLine {
  glm::vec3 a{0.0f};
  glm::vec3 b{0.0f};
  glm::vec3 color{1.0f};
};

// The legend of docs/views.md (linear RGB).
namespace overview_colors {
inline constexpr glm::vec3 kBoss{1.0f, 0.8f, 0.0f};  // yellow
// Lackeys, by term (the shot's lackey order, path-only lackeys skipped), cycling; the weights
// view tints each lackey's surfaces with the same colour (render/weight_view.h). Eight hues at
// least 30° apart (HSV hue 192, 308, 128, 251, 27, 160, 346, 78), the first four the most
// distinct; the names are the legend's (docs/views.md).
inline constexpr glm::vec3 kLackeys[] = {
    {0.0f, 0.8f, 1.0f},    // cyan
    {1.0f, 0.2f, 0.9f},    // magenta
    {0.2f, 1.0f, 0.3f},    // green
    {0.55f, 0.45f, 1.0f},  // violet
    {1.0f, 0.45f, 0.0f},   // orange
    {0.0f, 1.0f, 0.67f},   // teal
    {1.0f, 0.15f, 0.35f},  // rose
    {0.7f, 1.0f, 0.0f},    // lime
};
inline constexpr const char* kLackeyNames[] = {"cyan",   "magenta", "green", "violet",
                                               "orange", "teal",    "rose",  "lime"};
static_assert(std::size(kLackeys) == std::size(kLackeyNames));
inline constexpr float kInbetween = 0.4f;      // chain in-betweens: the lackey's colour times this
inline constexpr float kFromAxesScale = 0.5f;  // F_f axes: RGB times this (F_t: full RGB)
}  // namespace overview_colors

// How far a camera's frustum is drawn along its axis: to its subject, the middle of the part of
// its optical axis inside the bounds (the axis distance of the bounds' centre when the axis
// misses them); at least 2 x near and at most far (a far plane fitted to the scene is often
// huge, and a frustum drawn past its subject only widens the overview).
float frustumDisplayDistance(const Camera& camera, const Bounds& bounds);

// The point of screen position (x, y) of `camera` (its S, so inside its filmbox) at eye-space
// distance `distance` along its optical axis.
glm::vec3 unprojectAtDistance(const Camera& camera, float x, float y, float distance);

// The 12 edges of a frustum: eye (perspective; the near rectangle for orthographic) to the 4
// far corners, the near rectangle and the far rectangle at `displayDistance`. The corners
// are those of the camera's filmbox in screen space.
void appendFrustum(std::vector<OverviewLine>& out, const Camera& camera, float displayDistance,
                   const glm::vec3& color);

// The rectangle [x0, y0, w, h] of `boss`'s screen space at eye-space distance `distance`:
// a lackey's filmbox where it sits in the boss image.
void appendScreenRect(std::vector<OverviewLine>& out, const Camera& boss, const glm::vec4& rect,
                      float distance, const glm::vec3& color);

// A frame's three axes from its origin, `length` long (the frame's scale ignored), red, green
// and blue times `brightness`.
void appendCoordinateFrameAxes(std::vector<OverviewLine>& out, const CoordinateFrame& frame,
                               float length, float brightness);

// Every line of the overview for one frame: the boss (frustum), each term's path cameras
// (frustum and filmbox; in-betweens dimmer), each constraint's F_t and F_f.
std::vector<OverviewLine> overviewLines(const FrameProjection& projection, const Bounds& bounds);

// The constraint frames' axis length: 8 % of the scene's bounds diagonal (0.5 when empty).
float frameAxisLength(const Bounds& bounds);

// `overlay: frames` in the boss view (paper Fig. 6b, "R_t, R_f (boss view)"): each constraint's
// F_t in full RGB where the boss sees it, and F_f half-bright and longer where each lackey it
// applies to would show it without the constraint (its axes through that term's A, Con = I).
std::vector<OverviewLine> bossFrameLines(const FrameProjection& projection, const Bounds& bounds);

// The shot's `overview:` camera (node or eye/target), else the tightest view from the front
// above (framePoints, framing::kFrontAbove) of the scene bounds' corners, every camera's eye
// and every line overviewLines draws for the setup's frame (frusta to their subjects,
// filmboxes, constraint frames).
Camera overviewCamera(const Shot& shot, const Scene& scene, const ProjectionSetup& setup);

// Draws anti-aliased one-pixel lines into film.color through `camera`'s S, clipped to its
// near plane. Where film.depth is present a line pixel is drawn only if its eye-space axis
// distance is not behind the surface there (relative tolerance 1e-3), so the scene occludes
// lines; without depth every line pixel is drawn. Alpha becomes 1 under a line.
void drawLines(Film& film, const Camera& camera, std::span<const OverviewLine> lines);

}  // namespace ryan
