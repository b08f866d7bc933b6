// The render job: shot + scene in, frames on disk out. Everything that can be checked is
// checked before the first frame, so a bad job fails in a second, not after an hour.
#include "render/ghosts.h"
#include "render/overview.h"
#include "render/projection_setup.h"
#include "render/subdivide_pass.h"

#include <ryan/animation.h>
#include <ryan/error.h>
#include <ryan/gltf_export.h>
#include <ryan/image_io.h>
#include <ryan/log.h>
#include <ryan/read_policy.h>
#include <ryan/session.h>

#include <fmt/format.h>
#include <sys/resource.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <system_error>

namespace ryan {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool parseInt(std::string_view s, int& out) {
  if (s.empty()) return false;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && p == s.data() + s.size();
}

bool hasExtension(const fs::path& p, std::initializer_list<const char*> exts) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::any_of(exts.begin(), exts.end(), [&](const char* x) { return e == x; });
}

std::size_t peakRssBytes() {
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  return std::size_t(ru.ru_maxrss) * 1024;  // Linux reports KiB
}

// MemAvailable from /proc/meminfo, or 0 if unknown.
std::size_t availableMemoryBytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::size_t kib = 0;
  std::string unit;
  while (in >> key >> kib >> unit) {
    if (key == "MemAvailable:") return kib * 1024;
  }
  return 0;
}

// Fits near/far to the scene as seen from `eye`: far beyond the farthest bounding-box corner.
std::pair<float, float> fittedClipRange(const Bounds& b, const glm::vec3& eye) {
  float maxDist = 1.0f;
  if (!b.empty()) {
    for (int i = 0; i < 8; ++i) {
      glm::vec3 c((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y,
                  (i & 4) ? b.max.z : b.min.z);
      maxDist = std::max(maxDist, glm::length(c - eye));
    }
  }
  float far = 2.0f * maxDist;
  return {far * 1e-4f, far};
}

void checkOutputFolder(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw InputError(
        fmt::format("{}: cannot create output folder: {}", dir.string(), ec.message()));
  if (!fs::is_directory(dir, ec))
    throw InputError(fmt::format("{}: output path is not a folder", dir.string()));
  fs::path probe = dir / fmt::format(".ryanrender-probe-{}", ::getpid());
  {
    std::ofstream out(probe);
    if (!out)
      throw InputError(fmt::format("{}: output folder is not writable: {}", dir.string(),
                                   std::generic_category().message(errno)));
  }
  fs::remove(probe, ec);
}

template <class Mat>
nlohmann::json matrixJson(const Mat& m) {
  nlohmann::json a = nlohmann::json::array();
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) a.push_back(m[c][r]);  // column-major
  return a;
}

void writeBytes(const fs::path& file, const std::vector<std::uint8_t>& bytes) {
  writeAtomically(file, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    out.close();
    if (!out) throw RenderError(fmt::format("{}: cannot write", file.string()));
  });
}

std::string lackeyNames(const Shot& shot) {
  std::string names;
  for (const auto& l : shot.lackeys)
    names += (names.empty() ? "" : ", ") + ("'" + l.lackey.name + "'");
  return names.empty() ? "the shot has none" : names;
}

void writeStats(const fs::path& file, const RunReport& report) {
  nlohmann::json j;
  j["shot"] = report.shot;
  j["triangles"] = report.triangles;
  j["load_seconds"] = report.loadSeconds;
  j["bvh_build_ms"] = report.bvhBuildMs;
  j["animated"] = report.animated;
  j["frames"] = nlohmann::json::array();
  for (const auto& f : report.frames) {
    nlohmann::json jf;
    jf["frame"] = f.frame;
    jf["skipped"] = f.skipped;
    jf["time"] = f.time;
    // The undeformed BVH of this frame: built (the first rendered frame), refitted to the
    // frame's pose (animated), or kept.
    jf["bvh"] = f.bvhBuilt ? "built" : f.bvhRefit ? "refit" : "kept";
    jf["bvh_refit_ms"] = f.bvhRefitMs;
    jf["animate_seconds"] = f.animateSeconds;
    jf["triangles"] = f.stats.triangles;
    jf["bvh_build_ms"] = f.stats.bvhBuildMs;
    jf["deformed_bvh_ms"] = f.stats.deformedBvhMs;
    jf["deformed_refits"] = f.stats.deformedRefits;
    jf["primary_rays"] = f.stats.primaryRays;
    jf["shadow_rays"] = f.stats.shadowRays;
    jf["rays"] = f.stats.primaryRays + f.stats.shadowRays;
    jf["mrays_per_second"] = f.stats.mraysPerSecond();
    jf["render_seconds"] = f.stats.renderSeconds;
    jf["write_seconds"] = f.writeSeconds;
    // Seconds per stage (docs/cli.md "--stats").
    jf["stages"] = {{"shot", f.stages.shot},           {"animate", f.stages.animate},
                    {"subdivide", f.stages.subdivide}, {"deform", f.stages.deform},
                    {"ghosts", f.stages.ghosts},       {"bvh", f.stages.bvh},
                    {"render", f.stages.render},       {"write", f.stages.write}};
    jf["peak_rss_bytes"] = f.peakRssBytes;
    nlohmann::json files = nlohmann::json::array();
    for (const auto& p : f.files) files.push_back(p.string());
    jf["files"] = files;
    nlohmann::json cams = nlohmann::json::array();
    for (const auto& c : f.cameras) {
      nlohmann::json jc = {{"name", c.name}, {"S", matrixJson(c.worldToScreen)}};
      if (c.lackeyTransform) jc["A"] = matrixJson(*c.lackeyTransform);
      cams.push_back(jc);
    }
    if (!f.exported.empty()) jf["exported"] = f.exported.string();
    jf["cameras"] = cams;
    j["frames"].push_back(jf);
  }
  writeAtomically(file, [&](const fs::path& tmp) {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    out.close();
    if (!out) throw RenderError(fmt::format("{}: cannot write statistics", file.string()));
  });
}

}  // namespace

FrameRange parseFrameRange(const std::string& text, const std::string& what) {
  auto bad = [&]() {
    return InputError(fmt::format(
        "{}: expected N, A-B or A-B:STEP with A <= B and STEP >= 1, got '{}'", what, text));
  };
  FrameRange r;
  std::string_view s = text;
  std::string_view stepPart;
  if (auto colon = s.find(':'); colon != std::string_view::npos) {
    stepPart = s.substr(colon + 1);
    s = s.substr(0, colon);
    if (!parseInt(stepPart, r.step) || r.step < 1) throw bad();
  }
  // A leading '-' is a negative frame number, not a range separator.
  auto dash = s.find('-', 1);
  if (dash == std::string_view::npos) {
    if (!stepPart.empty() || !parseInt(s, r.first)) throw bad();
    r.last = r.first;
  } else {
    if (!parseInt(s.substr(0, dash), r.first) || !parseInt(s.substr(dash + 1), r.last)) throw bad();
  }
  if (r.last < r.first) throw bad();
  return r;
}

std::vector<Aov> parseAovList(const std::string& text, const std::string& what) {
  std::vector<Aov> aovs;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(',', start);
    if (end == std::string::npos) end = text.size();
    std::string name = text.substr(start, end - start);
    Aov a;
    if (name == "depth" || name == "Z")
      a = Aov::Depth;
    else if (name == "normal" || name == "N")
      a = Aov::Normal;
    else if (name == "albedo")
      a = Aov::Albedo;
    else if (name == "object_id" || name == "id")
      a = Aov::ObjectId;
    else if (name == "weights")
      a = Aov::Weights;
    else if (name == "displacement")
      a = Aov::Displacement;
    else
      throw InputError(
          fmt::format("{}: unknown AOV '{}' (known: depth, normal, albedo, object_id, "
                      "weights, displacement)",
                      what, name));
    if (std::find(aovs.begin(), aovs.end(), a) == aovs.end()) aovs.push_back(a);
    start = end + 1;
  }
  return aovs;
}

ViewSpec parseView(const std::string& text, const std::string& what) {
  ViewSpec v;
  if (text == "boss") return v;
  if (text == "linear") {
    v.kind = ViewSpec::Kind::Linear;
    return v;
  }
  if (text == "overview") {
    v.kind = ViewSpec::Kind::Overview;
    return v;
  }
  if (text.rfind("lackey:", 0) == 0 && text.size() > 7) {
    v.kind = ViewSpec::Kind::Lackey;
    v.lackey = text.substr(7);
    return v;
  }
  throw InputError(
      fmt::format("{}: expected boss, linear, overview or lackey:NAME, got '{}'", what, text));
}

Camera resolveBossCamera(const Shot& shot, const Scene& scene) {
  const RenderSettings& rs = shot.render;
  const float aspect = float(rs.width) / float(rs.height);
  const CameraSpec& spec = shot.camera;
  const std::string what = spec.where.file.empty() ? "boss camera" : spec.where.str();
  const std::string nodeWhat = spec.nodeWhere.file.empty() ? what : spec.nodeWhere.str();
  constexpr float kDefaultFovDegrees = 40.0f;

  const SceneCamera* node = nullptr;
  if (!spec.node.empty()) {
    for (const auto& c : scene.cameras)
      if (c.name == spec.node) node = &c;
    if (!node) {
      std::string names;
      for (const auto& c : scene.cameras)
        names += (names.empty() ? "" : ", ") + ("'" + c.name + "'");
      throw InputError(fmt::format("{}: no camera node named '{}' in {} (cameras: {})", nodeWhat,
                                   spec.node, scene.source.string(),
                                   names.empty() ? "none" : names));
    }
  } else if (!spec.explicitPose && !scene.cameras.empty()) {
    node = &scene.cameras.front();
  }

  if (node) {
    SceneCamera cam = *node;
    if (spec.fovDegrees) cam.yfov = glm::radians(*spec.fovDegrees);
    if (spec.near) cam.znear = *spec.near;
    glm::vec3 eye(cam.cameraToWorld[3]);
    float far = spec.far       ? *spec.far
                : cam.zfar > 0 ? cam.zfar
                               : fittedClipRange(scene.bounds, eye).second;
    cam.zfar = far;
    return Camera::fromSceneCamera(cam, aspect, far, what);
  }
  if (spec.explicitPose) {
    auto [autoNear, autoFar] = fittedClipRange(scene.bounds, spec.eye);
    return Camera::lookAt(spec.eye, spec.target, spec.up,
                          glm::radians(spec.fovDegrees.value_or(kDefaultFovDegrees)), aspect,
                          spec.near.value_or(autoNear), spec.far.value_or(autoFar), what);
  }
  Camera framed =
      frameBounds(scene.bounds, aspect, glm::radians(spec.fovDegrees.value_or(kDefaultFovDegrees)),
                  scene.source.string());
  if (spec.near || spec.far) {
    framed = Camera::lookAt(framed.eye(), framed.eye() + framed.forward(), glm::vec3(0, 1, 0),
                            framed.yfov(), aspect, spec.near.value_or(framed.near()),
                            spec.far.value_or(framed.far()), what);
  }
  return framed;
}

RunReport runJob(const RunOptions& options, const RunCallbacks& callbacks) {
  const auto t0 = Clock::now();
  const fs::path& input = options.input;
  std::error_code ec;
  if (!fs::exists(input, ec)) throw InputError(fmt::format("{}: file not found", input.string()));
  if (const std::string kind = nonRegularKind(input); !kind.empty())  // a FIFO would block
    throw InputError(fmt::format("{}: is {}, not a regular file", input.string(), kind));
  Shot shot;
  if (hasExtension(input, {".gltf", ".glb"})) {
    shot = shotForScene(input);
  } else if (hasExtension(input, {".yaml", ".yml"})) {
    shot = loadShot(input);
  } else {
    throw InputError(fmt::format("{}: expected a shot file (.yaml) or a glTF scene (.gltf, .glb)",
                                 input.string()));
  }
  const double parseSeconds = secondsSince(t0);
  RunReport report = runShot(std::move(shot), options, callbacks);
  report.loadSeconds += parseSeconds;
  return report;
}

RunReport runShot(Shot shot, const RunOptions& options, const RunCallbacks& callbacks) {
  const auto t0 = Clock::now();
  RunReport report;
  report.shot = shot.name;

  // Command-line overrides.
  RenderSettings& rs = shot.render;
  if (options.width) rs.width = *options.width;
  if (options.height) rs.height = *options.height;
  if (options.samples) rs.samples = *options.samples;
  if (options.writeExr) rs.writeExr = *options.writeExr;
  if (options.writePng) rs.writePng = *options.writePng;
  if (options.aovs) rs.aovs = *options.aovs;
  FrameRange frames = options.frames.value_or(FrameRange{shot.frameStart, shot.frameEnd, 1});

  // Checks that need no scene: memory and the output folder.
  if (std::size_t avail = availableMemoryBytes()) {
    std::size_t need = estimateFrameBytes(rs);
    if (need > avail * 0.8) {
      throw InputError(fmt::format(
          "{}x{} at {} samples per pixel needs about {:.1f} GiB of frame buffers; only {:.1f} GiB "
          "of memory is available",
          rs.width, rs.height, rs.samples, double(need) / (1 << 30), double(avail) / (1 << 30)));
    }
  }
  checkOutputFolder(options.outputDir);
  // Validate the name pattern once, before rendering; frames must not overwrite each other.
  if (frames.last > frames.first &&
      outputName(shot, frames.first) == outputName(shot, frames.first + frames.step))
    throw InputError(
        fmt::format("{}: key 'render.output': pattern '{}' has no {{frame}}, so the "
                    "frames of {}-{} would overwrite each other",
                    shot.file.string(), rs.output, frames.first, frames.last));

  if (!options.exportDeformedDir.empty()) checkOutputFolder(options.exportDeformedDir);

  // An animated file is posed per frame (docs/animation.md); a static one is loadScene's.
  AnimatedScene anim = loadAnimatedScene(shot.scene, options.load);
  if (!shot.animations.empty()) selectAnimations(anim, shot.animations, shot.animationsWhere);
  const bool animated = anim.animated();
  report.animated = animated;
  Scene scene = animated ? anim.scene : std::move(anim.scene);
  if (scene.meshes.empty())
    warn(fmt::format("{}: the scene has no triangles", shot.scene.string()));
  Camera boss = resolveBossCamera(shot, scene);

  // The undeformed scene: subdivided before deformation (the per-vertex model moves
  // vertices). The pass keeps its Subdividers so an animated pose only re-interpolates.
  const SubdividePass subdivide(shot.subdivision, scene);
  Scene posedBase;  // animated and subdivided: the pose before refinement
  if (animated && subdivide.active()) posedBase = scene;
  if (subdivide.active()) scene = subdivide.apply(scene);
  // Poses `scene` at t seconds in place: same meshes, vertex order and topology (the renderer
  // refits); with subdivision the base pose is refined again (the Subdividers only
  // interpolate). `stages`, when given, gets the seconds of posing and of refining.
  auto poseAt = [&](double t, StageSeconds* stages = nullptr) {
    const auto ta = Clock::now();
    if (!subdivide.active()) {
      poseScene(anim, t, scene);
      if (stages) stages->animate += secondsSince(ta);
      return;
    }
    poseScene(anim, t, posedBase);
    const auto tr = Clock::now();
    if (stages) stages->animate += std::chrono::duration<double>(tr - ta).count();
    Scene refined = subdivide.apply(posedBase);
    if (stages) stages->subdivide += secondsSince(tr);
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
      scene.meshes[i].positions = std::move(refined.meshes[i].positions);
      scene.meshes[i].normals = std::move(refined.meshes[i].normals);
      scene.meshes[i].tangents = std::move(refined.meshes[i].tangents);
    }
    scene.nodes = posedBase.nodes;
    scene.cameras = posedBase.cameras;
    scene.lights = posedBase.lights;
    scene.bounds = refined.bounds;
  };
  report.triangles = scene.triangleCount();

  // Lackeys and constraints against the scene's names; a bad name fails here, not mid-job.
  ProjectionSetup setup = resolveProjection(shot, scene, boss);
  // A boss on a glTF camera node follows the node; one framed on the bounds stays where the
  // t = 0 pose put it (it must not zoom as the scene moves).
  const bool bossOnNode =
      !shot.camera.node.empty() || (!shot.camera.explicitPose && !scene.cameras.empty());
  // The boss of a (keyed, ghost's) shot in the scene's current pose: re-resolved when it is on
  // a node or an explicit pose, else the framed camera of the t = 0 pose.
  auto bossFor = [&](const Shot& s) {
    return bossOnNode || s.camera.explicitPose ? resolveBossCamera(s, scene) : boss;
  };
  const bool projecting = !setup.lackeys.empty();

  // The camera of this view: --view lackey renders the lackey alone over the whole image, so
  // its filmbox is reset (docs/views.md); its default aspect then follows the image.
  const bool overview = options.view.kind == ViewSpec::Kind::Overview;
  auto chooseView = [&]() {
    Camera view = boss;
    if (options.view.kind == ViewSpec::Kind::Lackey) {
      auto it = std::find_if(setup.lackeys.begin(), setup.lackeys.end(),
                             [&](const Lackey& l) { return l.name == options.view.lackey; });
      if (it == setup.lackeys.end())
        throw InputError(fmt::format("--view: no lackey named '{}' (lackeys: {})",
                                     options.view.lackey, lackeyNames(shot)));
      Lackey whole = *it;
      whole.filmbox = glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
      view = lackeyCamera(whole, boss);
    }
    if (overview) view = overviewCamera(shot, scene, setup);
    return view;
  };
  Camera viewCamera = chooseView();
  const bool deformView = projecting && options.view.kind == ViewSpec::Kind::Boss;
  const bool exporting = !options.exportDeformedDir.empty();

  // The default rig is placed once, from the t = 0 pose: it must not swim with the bounds.
  std::vector<Light> rig;
  if (shot.defaultLights == DefaultLights::On ||
      (shot.defaultLights == DefaultLights::Auto && scene.lights.empty() && shot.lights.empty()))
    rig = defaultLightRig(scene.bounds, boss);
  auto frameLights = [&]() {
    std::vector<Light> l = scene.lights;
    l.insert(l.end(), shot.lights.begin(), shot.lights.end());
    l.insert(l.end(), rig.begin(), rig.end());
    return l;
  };
  std::vector<Light> lights = frameLights();

  // Keyed shots (docs/shot-format.md "Keyframes"): every frame of the job is evaluated now, so
  // a value that turns invalid at frame 200 fails before frame 1 renders. `source` keeps the
  // command-line overrides; each frame's shot is evaluated from it.
  const Shot source = shot;
  if (shot.keyed) {
    for (int f = frames.first; f <= frames.last; f += frames.step) {
      const Shot at = shotAtFrame(source, f);
      // A ghost shows another (maybe fractional) frame, or a changed lackey value: checked too,
      // or a keyed eye crossing its target between two frames stops the job half done.
      std::vector<Shot> ghosts;
      if (options.view.kind == ViewSpec::Kind::Boss)
        for (const GhostSpec& g : at.ghosts) ghosts.push_back(ghostShot(source, g, f));
      if (animated) continue;  // cameras on moving nodes: checked as each frame is posed
      const Camera b = resolveBossCamera(at, scene);
      (void)ProjectionFrame::build(resolveProjection(at, scene, b), f, false);
      for (std::size_t i = 0; i < ghosts.size(); ++i)
        (void)ghostProjection(at.ghosts[i], ghosts[i], scene, f, bossFor(ghosts[i]));
    }
  }
  report.loadSeconds = secondsSince(t0);

  std::unique_ptr<Renderer> renderer;  // built on the first frame that is not skipped
  const int count = (frames.last - frames.first) / frames.step + 1;
  for (int index = 0; index < count; ++index) {
    const int frame = frames.first + index * frames.step;
    if (callbacks.frameStarted) callbacks.frameStarted(frame, index, count);
    FrameReport fr;
    fr.frame = frame;
    const std::string base = outputName(shot, frame);
    std::vector<fs::path> targets;
    if (rs.writeExr) targets.push_back(options.outputDir / (base + ".exr"));
    if (rs.writePng) targets.push_back(options.outputDir / (base + ".png"));
    fr.files = targets;

    // Frame f is time offset + scale * (f - frameStart) / fps. Cameras, lackeys and lights on
    // animated nodes follow the pose.
    fr.time = frameTime(shot, frame);
    const auto ts = Clock::now();
    if (source.keyed) shot = shotAtFrame(source, frame);
    if (animated) {
      const auto ta = Clock::now();
      poseAt(fr.time, &fr.stages);
      fr.animateSeconds = secondsSince(ta);
    }
    if (animated || source.keyed) {
      // Cameras, lackeys and lights follow the pose and the keys.
      boss = bossFor(shot);
      setup = resolveProjection(shot, scene, boss);
      viewCamera = chooseView();
      lights = frameLights();
    }

    // A static shot has the same setup every frame; built per frame all the same (cheap), so
    // animated cameras and keyed gains need no special case. Warnings once, on the first frame.
    const ProjectionFrame projection = ProjectionFrame::build(setup, frame, index == 0);
    fr.stages.shot = secondsSince(ts) - fr.stages.animate - fr.stages.subdivide;
    fr.cameras.push_back({"boss", boss.worldToScreen(), std::nullopt});
    for (std::size_t i = 0; i < setup.lackeys.size(); ++i) {
      CameraReport cr{setup.lackeys[i].name, lackeyCamera(setup.lackeys[i], boss).worldToScreen(),
                      std::nullopt};
      for (const auto& term : projection.terms())
        if (term.lackey == int(i) && !term.path.empty()) {
          cr.worldToScreen = glm::mat4(term.path.back().s);
          cr.lackeyTransform = term.path.back().a;
        }
      fr.cameras.push_back(cr);
    }

    if (options.skipExisting && std::all_of(targets.begin(), targets.end(),
                                            [](const fs::path& p) { return fs::exists(p); })) {
      fr.skipped = true;
    } else {
      Deformation deformation;
      const auto td = Clock::now();
      if (projecting && (deformView || exporting)) deformation = deformScene(projection, scene);
      fr.stages.deform = secondsSince(td);

      const auto tb = Clock::now();
      double bvhPosing = 0.0;
      if (!renderer) {
        // Animated: built on the t = 0 pose, then refitted to each frame's, so that a frame
        // renders the same alone as inside a sequence (the BVH never depends on the range).
        // The posing this needs counts as animation, not BVH time.
        const double posed = fr.stages.animate + fr.stages.subdivide;
        if (animated) poseAt(0.0, &fr.stages);
        renderer = std::make_unique<Renderer>(scene, lights, animated);
        report.bvhBuildMs = renderer->bvhBuildMs();
        fr.bvhBuilt = true;
        if (animated) poseAt(fr.time, &fr.stages);
        bvhPosing = fr.stages.animate + fr.stages.subdivide - posed;
      }
      if (animated) {
        fr.bvhRefitMs = renderer->updateScene(lights);
        fr.bvhRefit = true;
      } else if (source.keyed) {
        renderer->setLights(lights);
      }
      renderer->setDeformation(deformView ? &deformation : nullptr);
      fr.stages.bvh = secondsSince(tb) - bvhPosing;
      // Ghosts (paper Fig. 3, docs/rendering-model.md "Ghosts"): in the boss view only; the
      // scene is posed at each ghost's time and back to this frame's (that posing counts as
      // ghost time).
      GhostSet ghostSet;
      const bool ghosting = !shot.ghosts.empty() && options.view.kind == ViewSpec::Kind::Boss;
      if (ghosting) {
        GhostInputs gi;
        gi.shot = &shot;
        gi.source = &source;
        gi.frame = frame;
        gi.scene = &scene;
        if (animated) gi.poseAt = [&](double t) { poseAt(t); };
        gi.frameTime = fr.time;
        gi.frameDeformation = deformView ? &deformation : nullptr;
        gi.boss = bossFor;
        fr.stages.ghosts = buildGhosts(gi, ghostSet);
      }
      fr.stages.bvh += renderer->setGhosts(ghosting ? &ghostSet : nullptr) * 1e-3;
      RenderOptions ro;
      ro.settings = rs;
      ro.threads = options.threads;
      ro.progress = callbacks.tileProgress;
      // The linear and lackey views are plain linear renders: the boss's eye shades.
      ro.illumination = deformView ? shot.illumination : Illumination::Boss;
      if (deformView) ro.meshIllumination = meshIllumination(shot, scene);  // per object
      ro.shadows = shot.shadows;  // paper Fig. 9's comparison switch
      ro.maxBounces = std::clamp(rs.maxBounces, 0, RenderOptions::kMaxBounces);
      // The overview's lines are depth-tested against the scene (docs/views.md).
      if (overview && std::find(rs.aovs.begin(), rs.aovs.end(), Aov::Depth) == rs.aovs.end())
        ro.settings.aovs.push_back(Aov::Depth);
      Film film = renderer->render(viewCamera, ro, fr.stats);
      if (overview) drawLines(film, viewCamera, overviewLines(projection, scene.bounds));
      fr.stats.triangles = report.triangles;
      fr.stats.bvhBuildMs = index == 0 ? report.bvhBuildMs : 0.0;

      const auto tw = Clock::now();
      FrameMetadata meta;
      meta.worldToCamera = viewCamera.view();
      meta.worldToNDC = viewCamera.worldToClip();
      meta.shot = shot.name;
      meta.frame = frame;
      for (const auto& path : targets) {
        if (path.extension() == ".exr")
          writeExr(path, film, rs.aovs, meta);
        else
          writePng(path, film);
      }
      if (exporting) {
        fr.exported = options.exportDeformedDir / (base + ".glb");
        writeBytes(fr.exported, deformedSceneGlb(scene, deformation.positions, deformation.weights,
                                                 deformation.lackeys));
      }
      fr.writeSeconds = secondsSince(tw);
      fr.stages.render = fr.stats.renderSeconds;
      fr.stages.write = fr.writeSeconds;
    }
    fr.peakRssBytes = peakRssBytes();
    report.frames.push_back(fr);
    if (!options.statsFile.empty()) writeStats(options.statsFile, report);
    if (callbacks.frameFinished) callbacks.frameFinished(report.frames.back());
  }
  return report;
}

}  // namespace ryan
