// The shot file (YAML): what to render, from where, and how. Every key is documented in
// docs/shot-format.md.
#pragma once

#include <ryan/constraint.h>
#include <ryan/error.h>
#include <ryan/keyed.h>
#include <ryan/lackey.h>
#include <ryan/scene.h>
#include <ryan/subdivision.h>

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace ryan {

// Keyframes (docs/shot-format.md "Keyframes"): the values of a shot section that may be keyed,
// as the file gives them (unset: not given). The section's own fields hold their values at the
// shot's frame (Shot::evaluatedFrame); Shot::at evaluates them at another.
struct CameraKeys {
  std::string key;  // the section's dotted key ("camera", "lackeys[0]"): names keys not given
  std::optional<Keyed<glm::vec3>> eye, target, up;
  std::optional<Keyed<float>> fov, near, far;  // fov in degrees
};

// A linear camera as the shot names it: a glTF camera node, or an explicit pose, or neither
// (then the scene's first camera, else one framed on the scene bounds).
struct CameraSpec {
  std::string node;           // glTF node name carrying a camera; empty when not given
  bool explicitPose = false;  // eye/target given
  glm::vec3 eye{0.0f, 0.0f, 5.0f};
  glm::vec3 target{0.0f};
  glm::vec3 up{0.0f, 1.0f, 0.0f};
  std::optional<float> fovDegrees;  // vertical field of view; default: the node's, else 40
  std::optional<float> near;        // default: the node's, else framed on the scene
  std::optional<float> far;         // default: the node's, else framed on the scene
  SourceLocation where;             // of the camera's key, for errors found later
  SourceLocation nodeWhere;         // of `node`'s value ("no camera node named ..." errors)
  CameraKeys keys;
};

// A light of `lights:` as the file gives it (Shot::lights holds its values at the shot's frame).
struct LightKeys {
  std::string key;  // "lights[i]"
  std::optional<Keyed<glm::vec3>> position, direction, target, color;
  std::optional<Keyed<float>> intensity, range;
  std::optional<Keyed<double>> innerCone, outerCone;  // degrees
};

// Weights: one channel per lackey, named after it ("weight_NAME.V"); Displacement: |P' - P|;
// Cryptomatte: the CryptoObject and CryptoMaterial layers with their manifests.
enum class Aov { Depth, Normal, Albedo, ObjectId, Weights, Displacement, Cryptomatte };

// PNG previews (docs/output.md "View transforms"): Standard, the sRGB transfer function of
// the linear values clamped to [0, 1]; Filmic, a log encoding and an S-shaped look that
// rolls highlights off instead of clipping them.
enum class ViewTransform { Standard, Filmic };

struct RenderSettings {
  int width = 640;
  int height = 360;
  int samples = 16;                          // per pixel, stratified
  int tileSize = 16;                         // pixels
  std::string output = "{shot}.{frame:04}";  // file name pattern without extension
  bool writeExr = true;
  bool writePng = true;
  std::vector<Aov> aovs;
  glm::vec3 background{0.0f};  // linear RGB behind the scene (alpha 0 there)
  glm::vec3 ambient{0.03f};    // constant ambient radiance, times albedo and occlusion
  // Mirror bounces of metallic smooth surfaces (`render.max_bounces`, 0 turns reflections
  // off; at most RenderOptions::kMaxBounces).
  int maxBounces = 1;
  // `render.png_alpha`: the PNG keeps alpha (straight); default opaque, background in.
  bool pngAlpha = false;
  // `render.exposure`, in stops: the film's colour is scaled by 2^exposure (EXR and PNG
  // alike). Keyable: this is its value at the shot's frame (Shot::renderKeys).
  float exposure = 0.0f;
  // `render.view_transform`: how the PNG preview maps scene-linear colour to the display
  // (docs/output.md "View transforms"); the EXR stays scene-linear.
  ViewTransform viewTransform = ViewTransform::Standard;
};

// The render values that may be keyed, as the file gives them.
struct RenderKeys {
  std::optional<Keyed<float>> exposure;  // stops
};

enum class DefaultLights { Auto, On, Off };  // Auto: the rig only when there is no light

// Which eye shades a point (paper §3.3): the boss's; the weight-interpolated virtual eye of
// the boss and the lackeys; or `Blend` (the default): shaded from the boss and from every
// contributing lackey, mixed with the normalised weights (docs/rendering-model.md).
enum class Illumination { Boss, Virtual, Blend };

// Per-object illumination (`illumination: {default: .., objects: {GLOB: mode}}`): the first
// rule whose nodes match a mesh's node name applies.
struct IlluminationRule {
  std::vector<std::string> nodes;  // node names / globs
  Illumination mode = Illumination::Blend;
  SourceLocation where;
};

// Which geometry casts shadows (paper §3.2, Fig. 9): the undeformed scene (right, the
// default), or the deformed one from the deformed point (wrong: for comparison only).
enum class ShadowSource { Undeformed, Deformed };

// A constraint frame as the shot gives it: explicit TRS, or a glTF node's world frame
// (`node`, resolved against the scene; then `frame` is unused).
struct CoordinateFrameKeys {  // of an explicit TRS, as the file gives them
  std::optional<Keyed<glm::dvec3>> position, scale, euler;  // a single scale number: splat
  std::optional<Keyed<glm::dvec4>> quaternion;              // [x, y, z, w]
};
struct CoordinateFrameSpec {
  CoordinateFrame frame;
  std::string node;
  SourceLocation where;
  CoordinateFrameKeys keys;
};

// A constraint before its node frames are resolved (docs/shot-format.md "constraints").
struct ConstraintSpec {
  std::string name;                  // default "constraints[i]" / "lackeys[j].constraints[i]"
  CoordinateFrameSpec from;          // F_f, seen through the lackey
  CoordinateFrameSpec to;            // F_t, seen through the boss
  std::vector<std::string> objects;  // node names / globs; empty: all objects
  ConstraintKind kind = ConstraintKind::Frame;
  SourceLocation where;
  SourceLocation objectsWhere;
};

// A lackey's values that may be keyed, as the file gives them; the weight terms' only when the
// lackey has the term.
struct LackeyKeys {
  CameraKeys pose;  // pose.key is the lackey's ("lackeys[i]")
  std::optional<Keyed<float>> aspect, gain;
  std::optional<Keyed<glm::vec4>> filmbox;
  std::optional<Keyed<glm::vec2>> depthRange;
  std::optional<Keyed<glm::vec3>> coiPoint;  // weights.centre_of_interest
  std::optional<Keyed<double>> coiInner, coiOuter;
  std::optional<Keyed<double>> directionInner, directionOuter;  // weights.direction, degrees
  std::optional<Keyed<double>> facingLow, facingHigh;           // weights.facing
  std::optional<Keyed<double>> jointsLow, jointsHigh;           // weights.joints
  std::optional<Keyed<glm::vec3>> orbitPivot;                   // orbit
  std::optional<Keyed<double>> orbitYaw, orbitPitch, orbitRoll, orbitDolly, orbitZoom;
};

// `orbit:` (docs/shot-format.md "orbit"): the lackey is the boss camera turned about a pivot
// (orbitLackey), resolved per frame against the boss and the scene (a node's or joint's
// position follows its animation).
struct OrbitSpec {
  std::string node;  // the pivot's node (`node:` or `joint:`); empty: `pivot`
  bool joint = false;
  glm::vec3 pivot{0.0f};  // at the shot's frame, when no node
  Orbit orbit;            // at the shot's frame, radians
  SourceLocation where;
  SourceLocation nodeWhere;
};

// A lackey as the shot gives it: the projection's description plus what can only be checked
// against the scene (camera node, node names, painted attributes).
// lackey.pose.aspect/near/far hold what the shot gives (unset: the node's, else the boss's);
// with a camera node, lackeyPoseFromNode merges them into the node's pose.
struct LackeySpec {
  Lackey lackey;              // lackey.constraints is filled from `constraints` when resolved
  std::string cameraNode;     // a glTF camera node giving the pose; empty: the explicit pose
  std::optional<float> yfov;  // `fov` as given, radians (lackey.pose.yfov: it, else 40 degrees)
  std::vector<ConstraintSpec> constraints;  // this lackey only
  SourceLocation where;                     // the lackey's map
  SourceLocation cameraNodeWhere;           // of `node`'s value
  SourceLocation selectionWhere;            // of `weights.select`
  SourceLocation paintedWhere;              // of `weights.painted`
  SourceLocation jointsWhere;               // of `weights.joints` (names no joint: errors)
  SourceLocation materialsWhere;            // of `weights.materials`
  std::optional<OrbitSpec> orbit;           // the pose is the boss's, turned (no eye/node)
  SourceLocation parentWhere;               // of `parent`
  SourceLocation blendWhere;                // of `blend` (a log blend excludes a chain)
  LackeyKeys keys;
};

// Refine the meshes of matching nodes before deformation (OpenSubdiv).
struct SubdivisionRule {
  std::vector<std::string> nodes;  // node names / globs; empty: every mesh
  int level = 1;
  SubdivisionScheme scheme = SubdivisionScheme::Loop;
  SourceLocation where;
  SourceLocation nodesWhere;
};

struct GhostKeys {  // of a ghost, as the file gives them
  std::optional<Keyed<double>> offset;
  std::optional<Keyed<float>> opacity;
  std::optional<Keyed<std::vector<double>>> value;
};

// `ghosts:` (paper Fig. 3, docs/shot-format.md "Ghosts"): a copy of the deformed geometry of
// `objects` as it is at another frame (`offset`), or with one lackey value set otherwise
// (`lackey` + `parameter` + `value`), drawn with `opacity` and composited front to back with
// the frame's own geometry. Shade and shadows: the copy is shaded like its objects, casts no
// shadow and is not seen in reflections.
struct GhostSpec {
  std::string name;                  // default "ghosts[i]"
  double offset = 0.0;               // frames (may be fractional); the copy shows frame f + offset
  std::string lackey;                // with `parameter`: the lackey whose value is changed
  std::string parameter;             // a key path inside that lackey, e.g. "weights.gain", "eye"
  std::vector<double> value;         // the parameter's value: 1 number or a vector
  float opacity = 0.5f;              // (0, 1]
  std::vector<std::string> objects;  // node names / globs; empty: every mesh
  SourceLocation where;
  SourceLocation lackeyWhere;     // of `lackey` (no lackey named ... errors)
  SourceLocation parameterWhere;  // of `parameter`
  SourceLocation valueWhere;      // of `value`: where a value the ghost sets is reported
  SourceLocation objectsWhere;    // of `objects`
  GhostKeys keys;
};

// Frame numbers a shot and --frames may use: wide enough for any sequence, narrow enough that
// no frame arithmetic (a range's length, a frame plus its step) overflows an int.
inline constexpr int kMinFrame = -1'000'000'000;
inline constexpr int kMaxFrame = 1'000'000'000;

struct Shot {
  std::filesystem::path file;   // the shot file ("" for a bare glTF)
  std::filesystem::path scene;  // resolved: relative to the shot file's folder
  std::string name;             // output file names use it
  int frameStart = 1;
  int frameEnd = 1;
  double fps = 24.0;
  // Animation time of frame f, in seconds: timeOffset + timeScale * (f - frameStart) / fps.
  double timeOffset = 0.0;
  double timeScale = 1.0;
  // `animation:` the glTF animations to play (names, or indices for unnamed ones); empty:
  // every animation of the file, together.
  std::vector<std::string> animations;
  SourceLocation animationsWhere;
  RenderSettings render;
  RenderKeys renderKeys;
  CameraSpec camera;  // the boss
  // `overview:`: the third-person camera of --view overview (docs/views.md); unset: framed
  // on the scene and every camera's eye.
  std::optional<CameraSpec> overview;
  std::vector<Light> lights;         // extra lights, world space, radiometric (light_units.h)
  std::vector<LightKeys> lightKeys;  // lights[i] as the file gives it
  // `lights.units`: the units of the scene's KHR_lights_punctual intensities and of the
  // shot's own lights' (docs/shot-format.md "lights").
  LightUnits lightUnits = LightUnits::Photometric;
  // `lights.spot_falloff`: the cone of every spot light, the scene's and the shot's.
  SpotFalloff spotFalloff = SpotFalloff::Gltf;
  DefaultLights defaultLights = DefaultLights::Auto;

  // The non-linear projection (docs/projection-model.md).
  std::vector<LackeySpec> lackeys;
  std::vector<ConstraintSpec> constraints;  // shared by every lackey (per object or global)
  bool normalize = false;                   // where the weights sum past 1, scale them to sum to 1
  Illumination illumination = Illumination::Blend;  // for objects no rule names
  std::vector<IlluminationRule> illuminationObjects;
  ShadowSource shadows = ShadowSource::Undeformed;
  bool overlayFrames = false;  // `overlay: frames`: the constraint frames drawn in the boss view
  std::vector<SubdivisionRule> subdivision;  // the first rule matching a node applies
  std::vector<GhostSpec> ghosts;

  // Keyframes (docs/shot-format.md "Keyframes"): some value of the camera, overview, lights,
  // lackeys, constraints or ghosts is a curve {keys: [[frame, value], ...], interp: ...}
  // (the sections' `keys`). The values above are those at `evaluatedFrame`.
  bool keyed = false;
  double evaluatedFrame = 1.0;

  // The shot with its keyed values evaluated at `frame` (fractional frames are allowed:
  // ghosts use them), each checked as when the shot loads. Everything else (scene, frames,
  // render, subdivision, illumination, ghosts' structure) is this shot's own, so command-line
  // overrides applied to `render` stay. Without keys returns the shot unchanged. Throws
  // InputError at the value for one that is invalid at that frame (e.g. the camera's target
  // reaching its eye), naming the frame.
  Shot at(double frame) const;

  // The shot `ghost` shows at `frame`: at(frame + ghost.offset), with ghost.parameter of
  // ghost.lackey set to ghost.value (checked as the lackey's own value is; its errors point at
  // the ghost's `value`). Every message says which ghost. Throws InputError.
  Shot ghostAt(const GhostSpec& ghost, int frame) const;
};

// The pose of a lackey whose shot names a camera node (spec.cameraNode): the node's pose and
// lens (lackeyPoseFromCamera), with the shot's fov, aspect, near and far where it gives them.
// Throws InputError at spec.cameraNodeWhere for an orthographic or degenerate camera, or a
// near (from one) not below a far (from the other).
LackeyPose lackeyPoseFromNode(const LackeySpec& spec, const SceneCamera& camera);

// Parses a shot file. Throws InputError "shot.yaml:LINE:COL: key 'a.b': message" for a YAML
// syntax error, an unknown key (with "did you mean"), a wrong type, a value out of range or a
// missing scene file.
Shot loadShot(const std::filesystem::path& file);

// The shot for a bare glTF on the command line: every default, name from the file's stem.
Shot shotForScene(const std::filesystem::path& gltf);

// render.output expanded for one frame, without extension: "{shot}.{frame:04}" with shot
// "hallway" and frame 7 gives "hallway.0007". Throws InputError for a malformed pattern.
std::string outputName(const Shot& shot, int frame);

// `base` is outputName(shot, f) for a frame f of `frames` (a job's frames, sorted).
bool isOutputName(const Shot& shot, const std::string& base, std::span<const int> frames);

// The glTF animation time of `frame` (seconds): timeOffset + timeScale * (frame - start) / fps.
// Fractional frames (a ghost's f + offset) are not rounded.
double frameTime(const Shot& shot, double frame);

}  // namespace ryan
