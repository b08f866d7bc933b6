// The shot-file parser: docs/shot-format.md is the reference for every key read here.
#include <ryan/read_policy.h>
#include <ryan/shot.h>

#include "shot/camera_spec.h"
#include "shot/constraint_spec.h"
#include "shot/evaluation.h"
#include "shot/ghost_spec.h"
#include "shot/light_spec.h"
#include "shot/output_pattern.h"
#include "shot/projection_spec.h"
#include "shot/schema.h"
#include "shot/yaml_syntax.h"

#include <fmt/format.h>
#include <yaml-cpp/depthguard.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <regex>
#include <system_error>

namespace ryan {

namespace {

using shot::Field;
using shot::IntRange;
using shot::Map;
using shot::NumberRange;

SourceLocation location(const std::string& file, int line = 0, int column = 0) {
  SourceLocation where;
  where.file = file;
  where.line = line;
  where.column = column;
  return where;
}

// A yaml-cpp mark (0-based, or null) as a 1-based location.
SourceLocation location(const std::string& file, const YAML::Mark& mark) {
  return mark.is_null() ? location(file) : location(file, mark.line + 1, mark.column + 1);
}

// Regular files only: a FIFO or a device as the shot would block or never end.
std::string readFile(const std::filesystem::path& file) {
  const SourceLocation where = location(file.string());
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(where, fmt::format("cannot read: {}", std::strerror(EISDIR)));
  std::vector<unsigned char> bytes;
  std::string why;
  if (!readRegularFile(file, bytes, why))
    throw InputError(where, fmt::format("cannot open: {}", why));
  return std::string(bytes.begin(), bytes.end());
}

// Frame numbers have a range (docs/shot-format.md "frames") so no frame arithmetic overflows.
int frameNumber(const Field& f) {
  const int n = f.asInt();
  if (n < kMinFrame || n > kMaxFrame)
    f.fail(fmt::format("expected a frame number from {} to {}, got {}", kMinFrame, kMaxFrame, n));
  return n;
}

void readFrames(const Field& f, Shot& s) {
  if (!f) return;
  if (f.isScalar()) {  // `frames: 12`: that one frame
    s.frameStart = s.frameEnd = frameNumber(f);
    return;
  }
  if (!f.isMap() && !f.isNull())
    f.fail(fmt::format("expected an integer or a map of start, end, fps, got {}", f.describe()));
  const Map m = f.asMap({"start", "end", "fps", "time_offset", "time_scale"});
  if (const Field start = m["start"]) s.frameStart = frameNumber(start);
  s.frameEnd = s.frameStart;  // a lone start renders that frame
  if (const Field end = m["end"]) {
    s.frameEnd = frameNumber(end);
    if (s.frameEnd < s.frameStart)
      end.fail(fmt::format("expected an integer >= {} ('{}'), got {}", s.frameStart,
                           m["start"].key(), end.describe()));
  }
  if (const Field fps = m["fps"]) s.fps = fps.asNumber(NumberRange::above(0));
  if (const Field offset = m["time_offset"]) s.timeOffset = offset.asNumber();
  if (const Field scale = m["time_scale"]) s.timeScale = scale.asNumber(NumberRange::above(0));
}

// A list of distinct names from `choices`, as their indices.
std::vector<std::size_t> readChoiceSet(const Field& f,
                                       const std::vector<std::string_view>& choices) {
  std::vector<std::size_t> out;
  for (const Field& item : f.asList()) {
    const std::size_t c = item.asChoice(choices);
    for (std::size_t earlier : out)
      if (earlier == c) item.fail(fmt::format("'{}' is listed twice", choices[c]));
    out.push_back(c);
  }
  return out;
}

void readRender(const Field& f, Shot& s, RenderSettings& r) {
  const Map m =
      f.asMap({"resolution", "samples", "tile_size", "output", "formats", "aovs", "background",
               "ambient", "max_bounces", "exposure", "view_transform", "png_alpha"});
  // The one keyable render value: exposure may follow the light through a shot.
  if (const Field v = m["exposure"].animatable())
    s.renderKeys.exposure = v.asKeyed<float>(shot::kExposureStops);
  if (const Field v = m["view_transform"])
    r.viewTransform =
        v.asChoice({"standard", "filmic"}) == 0 ? ViewTransform::Standard : ViewTransform::Filmic;
  if (const Field v = m["max_bounces"]) r.maxBounces = v.asInt(IntRange{0, 2});
  if (const Field v = m["png_alpha"]) r.pngAlpha = v.asBool();
  if (const Field res = m["resolution"]) {
    const std::vector<int> wh = res.asInts(2, IntRange{1, 16384});
    r.width = wh[0];
    r.height = wh[1];
  }
  if (const Field v = m["samples"]) r.samples = v.asInt(IntRange{1, 4096});
  if (const Field v = m["tile_size"]) r.tileSize = v.asInt(IntRange{4, 256});
  const Field output = m["output"];
  if (output) r.output = output.asString();
  const shot::PatternInfo pattern = shot::checkOutputPattern(r.output);
  if (!pattern.error.empty()) output.fail(pattern.error);
  if (!pattern.hasFrame && s.frameEnd > s.frameStart)
    (output ? output : f)
        .fail(fmt::format("the pattern \"{}\" has no {{frame}}, so frames {}..{} would overwrite "
                          "each other",
                          r.output, s.frameStart, s.frameEnd));
  if (const Field v = m["formats"]) {
    r.writeExr = r.writePng = false;
    for (std::size_t c : readChoiceSet(v, {"exr", "png"}))
      (c == 0 ? r.writeExr : r.writePng) = true;
    if (!r.writeExr && !r.writePng) v.fail("expected at least one of 'exr', 'png', got none");
  }
  if (const Field v = m["aovs"]) {
    static const Aov aovs[] = {Aov::Depth,   Aov::Normal,       Aov::Albedo,     Aov::ObjectId,
                               Aov::Weights, Aov::Displacement, Aov::Cryptomatte};
    r.aovs.clear();
    for (std::size_t c : readChoiceSet(v, {"depth", "normal", "albedo", "object_id", "weights",
                                           "displacement", "cryptomatte"}))
      r.aovs.push_back(aovs[c]);
  }
  if (const Field v = m["background"]) r.background = v.asVec3OrSplat(NumberRange::atLeast(0));
  if (const Field v = m["ambient"]) r.ambient = v.asVec3OrSplat(NumberRange::atLeast(0));
}

// `illumination:` a mode, or {default: MODE, objects: {GLOB: MODE} or [{nodes, mode}]}.
Illumination readIlluminationMode(const Field& f) {
  static const Illumination modes[] = {Illumination::Boss, Illumination::Virtual,
                                       Illumination::Blend};
  return modes[f.asChoice({"boss", "virtual", "blend"})];
}

void readIllumination(const Field& f, Shot& s) {
  if (!f || f.isNull()) return;
  if (!f.isMap()) {
    s.illumination = readIlluminationMode(f);
    return;
  }
  const Map m = f.asMap({"default", "objects"});
  if (const Field v = m["default"]) s.illumination = readIlluminationMode(v);
  const Field objects = m["objects"];
  if (!objects || objects.isNull()) return;
  if (objects.isMap()) {
    // Any key is a glob: allow exactly the keys given (asMap still rejects duplicates and
    // non-scalar keys), in document order.
    std::vector<std::string> names;
    for (const auto& kv : objects.node())
      if (kv.first.IsScalar()) names.push_back(kv.first.Scalar());
    const std::vector<std::string_view> allowed(names.begin(), names.end());
    const Map om = objects.asMap(allowed);
    for (const std::string& glob : names) {
      const Field v = om[glob];
      s.illuminationObjects.push_back({{glob}, readIlluminationMode(v), v.keyWhere()});
    }
    return;
  }
  if (!objects.isList())
    objects.fail(
        fmt::format("expected a map of node names to modes or a list of {{nodes, mode}}, "
                    "got {}",
                    objects.describe()));
  for (const Field& item : objects.asList()) {
    if (!item.isMap())
      item.fail(fmt::format("expected a map of nodes, mode, got {}", item.describe()));
    const Map im = item.asMap({"nodes", "mode"});
    IlluminationRule rule;
    rule.where = item.where();
    const Field nodes = im.require("nodes");
    if (nodes.isScalar()) {
      rule.nodes.push_back(nodes.asString());
    } else {
      if (!nodes.isList())
        nodes.fail(fmt::format("expected a name or a list of names, got {}", nodes.describe()));
      for (const Field& n : nodes.asList()) rule.nodes.push_back(n.asString());
    }
    rule.mode = readIlluminationMode(im.require("mode"));
    s.illuminationObjects.push_back(std::move(rule));
  }
}

// The shot file's one document. yaml-cpp reads it first (its messages are the ones the docs
// show), one document only: YAML::LoadAll can loop forever (yaml_syntax.h). Then libyaml checks
// what yaml-cpp accepted.
YAML::Node loadYaml(const std::filesystem::path& file, const std::string& text) {
  const std::string name = file.string();
  YAML::Node doc;
  try {
    doc = YAML::Load(text);
  } catch (const YAML::DeepRecursion& e) {  // its own message is "bad file"
    throw InputError(location(name, e.mark),
                     "YAML syntax error: nested deeper than 2000 levels; refused");
  } catch (const YAML::Exception& e) {
    throw InputError(location(name, e.mark), "YAML syntax error: " + e.msg);
  }
  if (const auto problem = shot::yamlProblem(text))
    throw InputError(location(name, problem->line, problem->column), problem->message);
  if (doc.IsNull())
    throw InputError(location(name, 1, 1), "the shot file is empty; it needs at least 'scene'");
  return doc;
}

// The shot as the file gives it, its keyed values evaluated at the first frame.
Shot parse(const std::filesystem::path& file, const YAML::Node& node) {
  const std::string name = file.string();
  const Field root = Field::root(node, name);
  if (!root.isMap())
    root.fail(fmt::format("expected a map of shot keys at the top, got {}", root.describe()));
  const Map top =
      root.asMap({"scene", "shot", "frames", "render", "camera", "boss", "lights", "default_lights",
                  "illumination", "shadows", "normalize", "lackeys", "constraints", "subdivision",
                  "overview", "overlay", "ghosts", "animation"});

  Shot s;
  s.file = file;
  const Field scene = top.require("scene");
  std::filesystem::path scenePath = scene.asString();
  if (scenePath.is_relative()) scenePath = file.parent_path() / scenePath;
  scenePath = scenePath.lexically_normal();
  std::error_code ec;
  const auto status = std::filesystem::status(scenePath, ec);
  if (!std::filesystem::exists(status)) scene.fail("file not found: " + scenePath.string());
  if (std::filesystem::is_directory(status))
    scene.fail("is a folder, not a glTF file: " + scenePath.string());
  s.scene = scenePath;

  s.name = file.stem().string();
  if (const Field v = top["shot"]) {
    s.name = v.asString();
    if (s.name.find_first_of("/\\") != std::string::npos)
      v.fail(fmt::format("expected a name without '/' or '\\' (it names output files), got {}",
                         v.describe()));
  }

  readFrames(top["frames"], s);
  if (const Field v = top["animation"]) {
    s.animationsWhere = v.where();
    if (v.isScalar()) {
      s.animations.push_back(v.asString());
    } else {
      for (const Field& n : v.asList()) s.animations.push_back(n.asString());
      if (s.animations.empty()) v.fail("expected an animation name or a non-empty list of them");
    }
  }
  root.setFrame(double(s.frameStart));
  readRender(top["render"], s, s.render);

  // `boss:` is the paper's name for the same camera (paper §2).
  const Field camera = top["camera"];
  const Field boss = top["boss"];
  if (camera && boss)
    boss.failAtKey(
        fmt::format("is an alias of 'camera' (line {}): give one of them", camera.keyWhere().line));
  const Field cam = (boss ? boss : camera).animatable();
  s.camera = shot::readCameraSpec(cam.asMap(shot::cameraKeys()));
  if (!cam) s.camera.where = SourceLocation{name, 0, 0, "camera"};
  // The camera of --view overview: the same keys as the boss's.
  if (const Field ov = top["overview"])
    s.overview = shot::readCameraSpec(ov.animatable().asMap(shot::cameraKeys()));

  shot::readLights(top["lights"].animatable(), s);

  if (const Field v = top["default_lights"]) {
    static const DefaultLights modes[] = {DefaultLights::Auto, DefaultLights::On,
                                          DefaultLights::Off};
    s.defaultLights = modes[v.asChoice({"auto", "on", "off"})];
  }

  // The non-linear projection (docs/shot-format.md "Lackeys").
  readIllumination(top["illumination"], s);
  // Drawn over the boss view (docs/views.md "Overlays"): a name or a list of names.
  if (const Field v = top["overlay"]) {
    const std::vector<Field> items = v.isList() ? v.asList() : std::vector<Field>{v};
    for (const Field& item : items)
      if (item.asChoice({"frames"}) == 0) s.overlayFrames = true;
  }
  if (const Field v = top["shadows"])
    s.shadows = v.asChoice({"undeformed", "deformed"}) == 0 ? ShadowSource::Undeformed
                                                            : ShadowSource::Deformed;
  if (const Field v = top["normalize"]) s.normalize = v.asBool();
  s.lackeys = shot::readLackeys(top["lackeys"].animatable());
  s.constraints = shot::readConstraints(top["constraints"].animatable());
  s.subdivision = shot::readSubdivision(top["subdivision"]);
  s.ghosts = shot::readGhosts(top["ghosts"].animatable(), s.lackeys);
  s.keyed = root.sawCurve();
  // Every value checked at the first frame; the job checks its others before the first one.
  shot::evaluateShot(s, shot::Evaluation{double(s.frameStart), false, ""});
  return s;
}

// A yaml-cpp exception must never escape without the file name.
template <class F>
auto guarded(const std::filesystem::path& file, F&& f) {
  try {
    return f();
  } catch (const YAML::Exception& e) {
    throw InputError(location(file.string(), e.mark), "YAML error: " + e.msg);
  }
}

}  // namespace

Shot loadShot(const std::filesystem::path& file) {
  const std::string text = readFile(file);
  Shot s = guarded(file, [&] { return parse(file, loadYaml(file, text)); });
  // A ghost's parameter is checked now, at the first frame, not when a frame shows it.
  for (const GhostSpec& g : s.ghosts)
    if (!g.parameter.empty()) (void)shot::shotForGhost(s, g, s.frameStart, false);
  return s;
}

Shot shotForScene(const std::filesystem::path& gltf) {
  Shot s;
  s.file.clear();
  s.scene = gltf;
  s.name = gltf.stem().string();
  if (s.name.empty()) s.name = "shot";
  s.camera.where = location(gltf.string());
  return s;
}

std::string outputName(const Shot& shot, int frame) {
  const shot::PatternInfo info = shot::checkOutputPattern(shot.render.output);
  if (!info.error.empty())
    throw InputError(SourceLocation{shot.file.string(), 0, 0, "render.output"}, info.error);
  return fmt::format(fmt::runtime(shot.render.output), fmt::arg("shot", shot.name),
                     fmt::arg("frame", frame));
}

bool isOutputName(const Shot& shot, const std::string& base, std::span<const int> frames) {
  const shot::PatternInfo info = shot::checkOutputPattern(shot.render.output);
  if (!info.error.empty() || frames.empty()) return false;
  if (!info.hasFrame) return base == outputName(shot, frames.front());
  std::smatch m;
  const std::regex re(shot::outputNameRegex(shot.render.output, shot.name));
  if (!std::regex_match(base, m, re)) return false;
  int frame = 0;
  const std::string digits = m[1].str();
  const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), frame);
  return ec == std::errc() && end == digits.data() + digits.size() &&
         std::binary_search(frames.begin(), frames.end(), frame) && outputName(shot, frame) == base;
}

double frameTime(const Shot& shot, double frame) {
  return shot.timeOffset + shot.timeScale * (frame - double(shot.frameStart)) / shot.fps;
}

}  // namespace ryan
