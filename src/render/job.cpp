// The render job (job.h): shot + scene in, frames on disk out. Everything that can be checked
// is checked before the first frame, so a bad job fails in a second, not after an hour.
#include "render/job.h"

#include "io/host_memory.h"
#include "render/overview.h"

#include <ryan/animation.h>
#include <ryan/boss_camera.h>
#include <ryan/error.h>
#include <ryan/gltf_export.h>
#include <ryan/log.h>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <system_error>

namespace ryan {
namespace fs = std::filesystem;

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

bool hasExtension(const fs::path& p, std::initializer_list<const char*> exts) {
  std::string e = p.extension().string();
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return std::tolower(c); });
  return std::any_of(exts.begin(), exts.end(), [&](const char* x) { return e == x; });
}

// The shot of the command line's input: a shot file, or a bare glTF with every default.
Shot loadInput(const fs::path& input) {
  std::error_code ec;
  if (!fs::exists(input, ec)) throw InputError(fmt::format("{}: file not found", input.string()));
  if (hasExtension(input, {".gltf", ".glb"})) return shotForScene(input);
  if (hasExtension(input, {".yaml", ".yml"})) return loadShot(input);
  throw InputError(fmt::format("{}: expected a shot file (.yaml) or a glTF scene (.gltf, .glb)",
                               input.string()));
}

std::string lackeyNames(const Shot& shot) {
  std::string names;
  for (const auto& l : shot.lackeys)
    names += (names.empty() ? "" : ", ") + ("'" + l.lackey.name + "'");
  return names.empty() ? "the shot has none" : names;
}

// Command-line overrides of the shot's render settings.
void applyOverrides(const RunOptions& options, RenderSettings& rs) {
  if (options.width) rs.width = *options.width;
  if (options.height) rs.height = *options.height;
  if (options.samples) rs.samples = *options.samples;
  if (options.writeExr) rs.writeExr = *options.writeExr;
  if (options.writePng) rs.writePng = *options.writePng;
  if (options.aovs) rs.aovs = *options.aovs;
}

}  // namespace

RunReport runJob(const RunOptions& options, const RunCallbacks& callbacks) {
  const auto t0 = Clock::now();
  Shot shot = loadInput(options.input);
  const double parseSeconds = secondsSince(t0);
  RunReport report = runShot(std::move(shot), options, callbacks);
  report.loadSeconds += parseSeconds;
  return report;
}

RunReport runShot(Shot shot, const RunOptions& options, const RunCallbacks& callbacks) {
  Job job(std::move(shot), options, callbacks);
  return job.run();
}

Job::Job(Shot shot, const RunOptions& options, const RunCallbacks& callbacks)
    : options_(options),
      callbacks_(callbacks),
      frames_(options.frames.value_or(FrameRange{shot.frameStart, shot.frameEnd, 1})),
      writer_(options.outputDir, options.exportDeformedDir, options.statsFile),
      source_(std::move(shot)) {
  applyOverrides(options_, source_.render);
  shot_ = source_;
  report_.shot = source_.name;
}

Job::~Job() = default;

RunReport Job::run() {
  const auto t0 = Clock::now();
  preflight();
  loadScene();
  checkKeyedFrames();
  report_.loadSeconds = secondsSince(t0);
  for (int index = 0; index < frameCount(); ++index) runFrame(index);
  return std::move(report_);
}

int Job::frameCount() const { return (frames_.last - frames_.first) / frames_.step + 1; }

void Job::preflight() {
  const RenderSettings& rs = source_.render;
  if (std::size_t avail = availableMemoryBytes()) {
    std::size_t need = estimateFrameBytes(rs);
    if (need > avail * 0.8) {
      throw InputError(fmt::format(
          "{}x{} at {} samples per pixel needs about {:.1f} GiB of frame buffers; only {:.1f} GiB "
          "of memory is available",
          rs.width, rs.height, rs.samples, double(need) / (1 << 30), double(avail) / (1 << 30)));
    }
  }
  writer_.checkOutputFolder();
  // The name pattern, once, before rendering: frames must not overwrite each other.
  if (frames_.last > frames_.first &&
      outputName(source_, frames_.first) == outputName(source_, frames_.first + frames_.step))
    throw InputError(
        fmt::format("{}: key 'render.output': pattern '{}' has no {{frame}}, so the "
                    "frames of {}-{} would overwrite each other",
                    source_.file.string(), rs.output, frames_.first, frames_.last));
  writer_.checkExportFolder();
}

void Job::loadScene() {
  // An animated file is posed per frame (docs/animation.md); a static one is loadScene's.
  poser_ = std::make_unique<ScenePoser>(source_);
  report_.animated = poser_->animated();
  if (poser_->scene().meshes.empty())
    warn(fmt::format("{}: the scene has no triangles", source_.scene.string()));
  // The boss is resolved on the scene as the file has it; then the meshes are refined, before
  // deformation (the per-vertex model moves vertices).
  boss_ = resolveBossCamera(source_, poser_->scene());
  poser_->subdivide(source_.subdivision);
  const Scene& scene = poser_->scene();
  report_.triangles = scene.triangleCount();

  // Lackeys and constraints against the scene's names; a bad name fails here, not mid-job.
  setup_ = resolveProjection(source_, scene, boss_);
  // A boss on a glTF camera node follows the node; one framed on the bounds stays where the
  // t = 0 pose put it (it must not zoom as the scene moves).
  bossOnNode_ =
      !source_.camera.node.empty() || (!source_.camera.explicitPose && !scene.cameras.empty());
  projecting_ = !setup_.lackeys.empty();
  deformView_ = projecting_ && options_.view.kind == ViewSpec::Kind::Boss;
  viewCamera_ = chooseView();

  // The default rig is placed once, from the t = 0 pose: it must not swim with the bounds.
  if (source_.defaultLights == DefaultLights::On ||
      (source_.defaultLights == DefaultLights::Auto && scene.lights.empty() &&
       source_.lights.empty()))
    rig_ = defaultLightRig(scene.bounds, boss_);
  lights_ = frameLights();
}

void Job::checkKeyedFrames() {
  if (!source_.keyed) return;
  const Scene& scene = poser_->scene();
  for (int index = 0; index < frameCount(); ++index) {
    const int f = frameAt(index);
    const Shot at = source_.at(f);
    // A ghost shows another (maybe fractional) frame, or a changed lackey value: checked too,
    // or a keyed eye crossing its target between two frames stops the job half done.
    std::vector<Shot> ghosts;
    if (options_.view.kind == ViewSpec::Kind::Boss)
      for (const GhostSpec& g : at.ghosts) ghosts.push_back(source_.ghostAt(g, f));
    if (poser_->animated()) continue;  // cameras on moving nodes: checked as each frame is posed
    const Camera b = resolveBossCamera(at, scene);
    (void)FrameProjection::build(resolveProjection(at, scene, b), f, false);
    for (std::size_t i = 0; i < ghosts.size(); ++i)
      (void)ghostProjection(at.ghosts[i], ghosts[i], scene, f, bossFor(ghosts[i]));
  }
}

void Job::runFrame(int index) {
  if (callbacks_.frameStarted) callbacks_.frameStarted(frameAt(index), index, frameCount());
  setupFrame(index);
  if (outputsExist(frame_.report.files)) {
    frame_.report.skipped = true;
  } else {
    deformFrame();
    buildFrameGhosts();
    renderFrame();
    writeFrame();
  }
  finishFrame();
}

void Job::setupFrame(int index) {
  frame_ = Frame{};
  frame_.index = index;
  FrameReport& fr = frame_.report;
  fr.frame = frameAt(index);
  frame_.base = outputName(source_, fr.frame);
  fr.files = writer_.imageFiles(frame_.base, source_.render);

  // Frame f is time offset + scale * (f - frameStart) / fps. Cameras, lackeys and lights on
  // animated nodes follow the pose.
  fr.time = frameTime(source_, fr.frame);
  const auto ts = Clock::now();
  if (source_.keyed) shot_ = source_.at(fr.frame);
  if (poser_->animated()) {
    const auto ta = Clock::now();
    poseAt(fr.time, &fr.stages);
    fr.animateSeconds = secondsSince(ta);
  }
  if (poser_->animated() || source_.keyed) resolveCameras();

  // A static shot has the same setup every frame; built per frame all the same (cheap), so
  // animated cameras and keyed gains need no special case. Warnings once, on the first frame.
  frame_.projection = FrameProjection::build(setup_, fr.frame, index == 0);
  fr.stages.shot = secondsSince(ts) - fr.stages.animate - fr.stages.subdivide;
  reportCameras();
}

void Job::reportCameras() {
  FrameReport& fr = frame_.report;
  fr.cameras.push_back({"boss", boss_.worldToScreen(), std::nullopt});
  for (std::size_t i = 0; i < setup_.lackeys.size(); ++i) {
    CameraReport cr{setup_.lackeys[i].name, lackeyCamera(setup_.lackeys[i], boss_).worldToScreen(),
                    std::nullopt};
    for (const auto& term : frame_.projection.terms())
      if (term.lackey == int(i) && !term.path.empty()) {
        cr.worldToScreen = glm::mat4(term.path.back().s);
        cr.lackeyTransform = term.path.back().a;
      }
    fr.cameras.push_back(cr);
  }
}

bool Job::outputsExist(const std::vector<fs::path>& files) const {
  return options_.skipExisting &&
         std::all_of(files.begin(), files.end(), [](const fs::path& p) { return fs::exists(p); });
}

void Job::deformFrame() {
  const auto td = Clock::now();
  if (projecting_ && (deformView_ || writer_.exporting()))
    frame_.deformation = deformScene(frame_.projection, poser_->scene());
  frame_.report.stages.deform = secondsSince(td);
}

void Job::buildFrameGhosts() {
  // Ghosts (paper Fig. 3, docs/rendering-model.md "Ghosts"): in the boss view only; the scene
  // is posed at each ghost's time and back to this frame's (that posing counts as ghost time).
  if (!ghosting()) return;
  GhostInputs gi;
  gi.shot = &shot_;
  gi.source = &source_;
  gi.frame = frame_.report.frame;
  gi.scene = &poser_->scene();
  if (poser_->animated()) gi.poseAt = [this](double t) { poseAt(t); };
  gi.frameTime = frame_.report.time;
  gi.frameDeformation = deformView_ ? &frame_.deformation : nullptr;
  gi.boss = [this](const Shot& s) { return bossFor(s); };
  frame_.report.stages.ghosts = buildGhosts(gi, frame_.ghosts);
}

void Job::renderFrame() {
  FrameInput in{.camera = viewCamera_,
                .lights = lights_,
                .posed = poser_->animated(),
                .deformation = deformView_ ? &frame_.deformation : nullptr,
                .ghosts = ghosting() ? &frame_.ghosts : nullptr,
                .options = {}};
  updateRenderer(in);
  FrameReport& fr = frame_.report;
  const RenderSettings& rs = shot_.render;
  const bool overview = options_.view.kind == ViewSpec::Kind::Overview;
  RenderOptions& ro = in.options;
  ro.settings = rs;
  ro.threads = options_.threads;
  ro.progress = callbacks_.tileProgress;
  // The linear and lackey views are plain linear renders: the boss's eye shades.
  ro.illumination = deformView_ ? shot_.illumination : Illumination::Boss;
  if (deformView_) ro.meshIllumination = meshIllumination(shot_, poser_->scene());  // per object
  ro.shadows = shot_.shadows;  // paper Fig. 9's comparison switch
  ro.maxBounces = std::clamp(rs.maxBounces, 0, RenderOptions::kMaxBounces);
  // The overview's lines are depth-tested against the scene (docs/views.md).
  if (overview && std::find(rs.aovs.begin(), rs.aovs.end(), Aov::Depth) == rs.aovs.end())
    ro.settings.aovs.push_back(Aov::Depth);
  frame_.film = renderer_->render(in, fr.stats);
  if (overview)
    drawLines(frame_.film, viewCamera_, overviewLines(frame_.projection, poser_->scene().bounds));
  fr.stats.triangles = report_.triangles;
  fr.stats.bvhBuildMs = frame_.index == 0 ? report_.bvhBuildMs : 0.0;
  fr.stages.render = fr.stats.renderSeconds;
}

void Job::writeFrame() {
  FrameReport& fr = frame_.report;
  const auto tw = Clock::now();
  FrameMetadata meta;
  meta.worldToCamera = viewCamera_.view();
  meta.worldToNDC = viewCamera_.worldToClip();
  meta.shot = shot_.name;
  meta.frame = fr.frame;
  writer_.writeImages(fr.files, frame_.film, shot_.render.aovs, meta);
  if (writer_.exporting()) {
    const Deformation& d = frame_.deformation;
    fr.exported = writer_.exportFile(frame_.base);
    writer_.writeExported(fr.exported,
                          deformedSceneGlb(poser_->scene(), d.positions, d.weights, d.lackeys));
  }
  fr.writeSeconds = secondsSince(tw);
  fr.stages.write = fr.writeSeconds;
}

void Job::finishFrame() {
  frame_.report.peakRssBytes = peakRssBytes();
  report_.frames.push_back(frame_.report);
  writer_.writeStats(report_);
  if (callbacks_.frameFinished) callbacks_.frameFinished(report_.frames.back());
}

double Job::buildRenderer() {
  // Animated: built on the t = 0 pose, then refitted to each frame's, so that a frame renders
  // the same alone as inside a sequence (the BVH never depends on the range). The posing this
  // needs counts as animation, not BVH time.
  FrameReport& fr = frame_.report;
  const double posed = fr.stages.animate + fr.stages.subdivide;
  const bool animated = poser_->animated();
  if (animated) poseAt(0.0, &fr.stages);
  renderer_ = std::make_unique<Renderer>(poser_->scene(), animated);
  report_.bvhBuildMs = renderer_->bvhBuildMs();
  fr.bvhBuilt = true;
  if (animated) poseAt(fr.time, &fr.stages);
  return fr.stages.animate + fr.stages.subdivide - posed;
}

void Job::updateRenderer(const FrameInput& in) {
  FrameReport& fr = frame_.report;
  const auto tb = Clock::now();
  const double posing = renderer_ ? 0.0 : buildRenderer();
  fr.bvhRefitMs = renderer_->updateBvh(in).sceneRefitMs;
  fr.bvhRefit = in.posed;
  fr.stages.bvh = secondsSince(tb) - posing;
}

const Scene& Job::poseAt(double t, StageSeconds* stages) {
  ScenePoser::Seconds spent;
  const Scene& scene = poser_->at(t, &spent);
  if (stages) {
    stages->animate += spent.animate;
    stages->subdivide += spent.subdivide;
  }
  return scene;
}

Camera Job::bossFor(const Shot& shot) const {
  // Re-resolved when on a node or an explicit pose, else the framed camera of the t = 0 pose.
  return bossOnNode_ || shot.camera.explicitPose ? resolveBossCamera(shot, poser_->scene()) : boss_;
}

void Job::resolveCameras() {
  boss_ = bossFor(shot_);
  setup_ = resolveProjection(shot_, poser_->scene(), boss_);
  viewCamera_ = chooseView();
  lights_ = frameLights();
}

Camera Job::chooseView() const {
  // --view lackey renders the lackey alone over the whole image, so its filmbox is reset
  // (docs/views.md); its default aspect then follows the image.
  switch (options_.view.kind) {
    case ViewSpec::Kind::Lackey: {
      auto it = std::find_if(setup_.lackeys.begin(), setup_.lackeys.end(),
                             [&](const Lackey& l) { return l.name == options_.view.lackey; });
      if (it == setup_.lackeys.end())
        throw InputError(fmt::format("--view: no lackey named '{}' (lackeys: {})",
                                     options_.view.lackey, lackeyNames(shot_)));
      Lackey whole = *it;
      whole.filmbox = glm::vec4(0.0f, 0.0f, 1.0f, 1.0f);
      return lackeyCamera(whole, boss_);
    }
    case ViewSpec::Kind::Overview:
      return overviewCamera(shot_, poser_->scene(), setup_);
    default:
      return boss_;
  }
}

std::vector<Light> Job::frameLights() const {
  std::vector<Light> l = poser_->scene().lights;
  l.insert(l.end(), shot_.lights.begin(), shot_.lights.end());
  l.insert(l.end(), rig_.begin(), rig_.end());
  return l;
}

bool Job::ghosting() const {
  return !shot_.ghosts.empty() && options_.view.kind == ViewSpec::Kind::Boss;
}

}  // namespace ryan
