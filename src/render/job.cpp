// The render job (job.h): shot + scene in, frames on disk out. Everything that can be checked
// is checked before the first frame, so a bad job fails in a second, not after an hour.
#include "render/job.h"

#include "io/host_memory.h"
#include "render/overview.h"
#include "render/weight_view.h"

#include <ryan/animation.h>
#include <ryan/boss_camera.h>
#include <ryan/error.h>
#include <ryan/gltf_export.h>
#include <ryan/log.h>
#include <ryan/read_policy.h>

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

std::string lackeyNames(const Shot& shot) {
  std::string names;
  for (const auto& l : shot.lackeys)
    names += (names.empty() ? "" : ", ") + ("'" + l.lackey.name + "'");
  return names.empty() ? "the shot has none" : names;
}

// The shot's own range: every frame of `frames:`.
FrameList shotFrames(const Shot& shot) {
  try {
    return FrameRange{shot.frameStart, shot.frameEnd, 1};
  } catch (const InputError& e) {
    throw InputError(fmt::format("{}: key 'frames': {}", shot.file.string(), e.what()));
  }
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

FrameList::FrameList(const FrameRange& range) : FrameList(std::vector<FrameRange>{range}) {}

FrameList::FrameList(const std::vector<FrameRange>& ranges) {
  std::int64_t count = 0;
  for (const FrameRange& r : ranges)
    if (r.last >= r.first && r.step >= 1)
      count += (std::int64_t(r.last) - r.first) / r.step + 1;  // 64-bit: INT_MIN-INT_MAX
  if (count > kMaxFrames)
    throw InputError(
        fmt::format("{} frames in one job; at most {} are allowed", count, kMaxFrames));
  numbers.reserve(std::size_t(count));
  for (const FrameRange& r : ranges)
    for (std::int64_t f = r.first; f <= r.last && r.step >= 1; f += r.step)
      numbers.push_back(int(f));
  std::sort(numbers.begin(), numbers.end());
  numbers.erase(std::unique(numbers.begin(), numbers.end()), numbers.end());
}

Shot loadInput(const fs::path& input) {
  std::error_code ec;
  if (!fs::exists(input, ec)) throw InputError(fmt::format("{}: file not found", input.string()));
  if (const std::string kind = nonRegularKind(input); !kind.empty())  // a FIFO would block
    throw InputError(fmt::format("{}: is {}, not a regular file", input.string(), kind));
  if (hasExtension(input, {".gltf", ".glb"})) return shotForScene(input);
  if (hasExtension(input, {".yaml", ".yml"})) return loadShot(input);
  throw InputError(fmt::format("{}: expected a shot file (.yaml) or a glTF scene (.gltf, .glb)",
                               input.string()));
}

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
      frames_(options.frames ? *options.frames : shotFrames(shot)),
      writer_(options.outputDir, options.exportDeformedDir, options.statsFile),
      source_(std::move(shot)) {
  applyOverrides(options_, source_.render);
  shot_ = source_;
  report_.shot = source_.name;
}

Job::~Job() = default;

RunReport Job::run() {
  preflight();
  for (int index = 0; index < frameCount(); ++index) {
    stopIfAsked();
    runFrame(index);
  }
  return std::move(report_);
}

void Job::ensureScene() {
  if (poser_) return;
  const auto t0 = Clock::now();
  loadScene();
  checkKeyedFrames();
  report_.loadSeconds = secondsSince(t0);
}

int Job::frameCount() const { return int(frames_.numbers.size()); }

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
  const std::vector<int>& f = frames_.numbers;
  if (f.size() > 1 && outputName(source_, f[0]) == outputName(source_, f[1]))
    throw InputError(
        fmt::format("{}: key 'render.output': pattern '{}' has no {{frame}}, so the "
                    "frames of {}-{} would overwrite each other",
                    source_.file.string(), rs.output, f.front(), f.back()));
  writer_.checkExportFolder();
  writer_.checkStatsFile();
  removeStaleTemporaries();
}

void Job::removeStaleTemporaries() const {
  const auto ours = [this](const fs::path& file) {
    if (!options_.statsFile.empty() &&
        file.lexically_normal() == options_.statsFile.lexically_normal())
      return true;
    const std::string ext = file.extension().string();
    if (ext != ".exr" && ext != ".png" && ext != ".glb") return false;
    const fs::path dir = ext == ".glb" ? options_.exportDeformedDir : options_.outputDir;
    const std::string base = file.lexically_relative(dir).replace_extension().string();
    return isOutputName(source_, base, frames_.numbers);
  };
  if (const int n = writer_.removeStaleTemporaries(outputName(source_, frameAt(0)), ours))
    info(fmt::format("removed {} temporary file(s) a killed render of these frames left", n));
}

void Job::loadScene() {
  // An animated file is posed per frame (docs/animation.md); a static one is loadScene's.
  LoadOptions load = options_.load;
  load.lightUnits = source_.lightUnits;  // lights.units (docs/rendering-model.md)
  poser_ = std::make_unique<ScenePoser>(source_, load);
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
    stopIfAsked();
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
  startFrame(index);
  if (outputsExist()) {
    frame_.report.skipped = true;
  } else {
    ensureScene();
    setupFrame();
    deformFrame();
    buildFrameGhosts();
    renderFrame();
    stopIfAsked();  // the film may be missing tiles: abandon the frame, write nothing of it
    writeFrame();
  }
  finishFrame();
}

void Job::startFrame(int index) {
  frame_ = Frame{};
  frame_.index = index;
  FrameReport& fr = frame_.report;
  fr.frame = frameAt(index);
  frame_.base = outputName(source_, fr.frame);
  fr.files = writer_.imageFiles(frame_.base, source_.render);
  // Frame f is time offset + scale * (f - frameStart) / fps.
  fr.time = frameTime(source_, fr.frame);
}

void Job::setupFrame() {
  // Cameras, lackeys and lights on animated nodes follow the pose.
  FrameReport& fr = frame_.report;
  const auto ts = Clock::now();
  if (source_.keyed) shot_ = source_.at(fr.frame);
  if (poser_->animated()) {
    const auto ta = Clock::now();
    poseAt(fr.time, &fr.stages);
    fr.animateSeconds = secondsSince(ta);
  }
  if (poser_->animated() || source_.keyed) resolveCameras();

  // A static shot has the same setup every frame; built per frame all the same (cheap), so
  // animated cameras and keyed gains need no special case. Warnings once, on the first frame set
  // up.
  frame_.projection = FrameProjection::build(setup_, fr.frame, !warned_);
  warned_ = true;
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

bool Job::outputsExist() const {
  if (!options_.skipExisting) return false;
  const auto exists = [](const fs::path& p) {
    std::error_code ec;
    return fs::exists(p, ec);
  };
  const std::vector<fs::path>& files = frame_.report.files;
  return std::all_of(files.begin(), files.end(), exists) &&
         (!writer_.exporting() || exists(writer_.exportFile(frame_.base)));
}

void Job::deformFrame() {
  const auto td = Clock::now();
  if (projecting_ && (deformView_ || writer_.exporting() || options_.view.weights))
    frame_.deformation = deformScene(frame_.projection, poser_->scene());
  if (projecting_ && options_.view.weights && !deformView_) {
    frame_.weightsOnly = Deformation{};
    frame_.weightsOnly.lackeys = frame_.deformation.lackeys;
    frame_.weightsOnly.weights = frame_.deformation.weights;
    frame_.weightsOnly.terms = frame_.deformation.terms;  // the legend's order
  }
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
  const bool weightsOnly = projecting_ && options_.view.weights && !deformView_;
  FrameInput in{.camera = viewCamera_,
                .lights = lights_,
                .posed = poser_->animated(),
                .deformation = deformView_   ? &frame_.deformation
                               : weightsOnly ? &frame_.weightsOnly
                                             : nullptr,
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
  if (callbacks_.stopRequested) ro.cancelled = [this] { return callbacks_.stopRequested() != 0; };
  // The linear and lackey views are plain linear renders: the boss's eye shades.
  ro.illumination = deformView_ ? shot_.illumination : Illumination::Boss;
  if (deformView_) ro.meshIllumination = meshIllumination(shot_, poser_->scene());  // per object
  ro.shadows = shot_.shadows;  // paper Fig. 9's comparison switch
  ro.maxBounces = std::clamp(rs.maxBounces, 0, RenderOptions::kMaxBounces);
  // The overview's lines are depth-tested against the scene (docs/views.md).
  if (overview && std::find(rs.aovs.begin(), rs.aovs.end(), Aov::Depth) == rs.aovs.end())
    ro.settings.aovs.push_back(Aov::Depth);
  // The weights view reads the weights AOV (the EXR still holds only the AOVs asked for).
  if (options_.view.weights &&
      std::find(rs.aovs.begin(), rs.aovs.end(), Aov::Weights) == rs.aovs.end())
    ro.settings.aovs.push_back(Aov::Weights);
  frame_.film = renderer_->render(in, fr.stats);
  tintFrame();
  if (overview)
    drawLines(frame_.film, viewCamera_, overviewLines(frame_.projection, poser_->scene().bounds));
  if (deformView_ && shot_.overlayFrames) {
    // Cross hairs over everything, as the paper's Fig. 6b draws them: no depth test.
    std::vector<float> depth;
    depth.swap(frame_.film.depth);
    drawLines(frame_.film, viewCamera_, bossFrameLines(frame_.projection, poser_->scene().bounds));
    depth.swap(frame_.film.depth);
  }
  fr.stats.triangles = report_.triangles;
  fr.stats.bvhBuildMs = fr.bvhBuilt ? report_.bvhBuildMs : 0.0;
  fr.stages.render = fr.stats.renderSeconds;
}

void Job::tintFrame() {
  if (!options_.view.weights) return;
  const std::vector<WeightLegendEntry> legend = weightLegend(frame_.deformation);
  tintByWeights(frame_.film, legend);
  if (const std::string text = weightLegendText(legend); text != weightLegend_) {
    weightLegend_ = text;
    info(text);
  }
}

void Job::writeFrame() {
  FrameReport& fr = frame_.report;
  const auto tw = Clock::now();
  FrameMetadata meta;
  meta.view = viewCamera_.view();
  meta.worldToClip = viewCamera_.worldToClip();
  meta.fps = shot_.fps;
  meta.shot = shot_.name;
  meta.frame = fr.frame;
  if (options_.view.weights) meta.weightLegend = weightLegendJson(weightLegend(frame_.deformation));
  writer_.writeImages(fr.files, frame_.film, shot_.render, meta);
  if (writer_.exporting()) {
    const Deformation& d = frame_.deformation;
    fr.exported = writer_.exportFile(frame_.base);
    writer_.writeExported(fr.exported,
                          deformedSceneGlb(poser_->scene(), d.positions, d.weights, d.lackeys));
  }
  fr.writeSeconds = secondsSince(tw);
  fr.stages.write = fr.writeSeconds;
}

void Job::stopIfAsked() const {
  if (const int signal = callbacks_.stopRequested ? callbacks_.stopRequested() : 0)
    throw JobStopped(signal, int(report_.frames.size()));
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
  renderer_ = std::make_unique<Renderer>(poser_->scene(), animated, frameCount() == 1);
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
  // `lights.spot_falloff` is the job's: the scene's spots and the shot's fade alike.
  for (Light& light : l) light.spotFalloff = source_.spotFalloff;
  l.insert(l.end(), rig_.begin(), rig_.end());
  return l;
}

bool Job::ghosting() const {
  // Not in the weights view: a ghost has no weights of the frame (it would show grey).
  return !shot_.ghosts.empty() && options_.view.kind == ViewSpec::Kind::Boss &&
         !options_.view.weights;
}

}  // namespace ryan
