// The job's files (frame_writer.h): images through image_io (OpenImageIO), the exported
// .glb as bytes, the statistics as JSON (docs/output.md "Statistics file").
#include "io/frame_writer.h"

#include <ryan/error.h>

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <regex>
#include <system_error>

namespace ryan {
namespace fs = std::filesystem;

namespace {

// Created if missing, then probed with a file: a folder we cannot write to fails before the
// first frame renders, not after it. `what` names it in messages ("output").
void checkWritableFolder(const fs::path& dir, const std::string& what = "output") {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw InputError(
        fmt::format("{}: cannot create {} folder: {}", dir.string(), what, ec.message()));
  if (!fs::is_directory(dir, ec))
    throw InputError(fmt::format("{}: {} path is not a folder", dir.string(), what));
  fs::path probe = dir / fmt::format(".ryanrender-probe-{}", ::getpid());
  {
    std::ofstream out(probe);
    if (!out)
      throw InputError(fmt::format("{}: {} folder is not writable: {}", dir.string(), what,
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

// One frame's entry of the statistics file.
nlohmann::json frameJson(const FrameReport& f) {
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
  jf["reflection_rays"] = f.stats.reflectionRays;
  // Every ray traced: what mrays_per_second counts.
  jf["rays"] = f.stats.primaryRays + f.stats.shadowRays + f.stats.reflectionRays;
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
  return jf;
}

// One frame's entry as it sits in the file's frame list.
std::string indented(const nlohmann::json& frame) {
  std::string text = "    " + frame.dump(2);
  for (std::size_t at = 0; (at = text.find('\n', at)) != std::string::npos; at += 5)
    text.replace(at, 1, "\n    ");
  return text;
}

// The end of the statistics file: the close of the frame list, then the job's totals.
std::string statsTail(const RunReport& report) {
  const nlohmann::json totals = {{"shot", report.shot},
                                 {"triangles", report.triangles},
                                 {"load_seconds", report.loadSeconds},
                                 {"bvh_build_ms", report.bvhBuildMs},
                                 {"animated", report.animated}};
  std::string text = "\n  ]";
  for (const auto& [key, value] : totals.items())
    text += fmt::format(",\n  {}: {}", nlohmann::json(key).dump(), value.dump());
  return text + "\n}\n";
}

// Writes `bytes` at `offset` of the existing `file`, in one write where the system allows.
void writeAt(const fs::path& file, std::uint64_t offset, const std::string& bytes) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0)
    throw RenderError(fmt::format("cannot write {}: {}", file.string(), std::strerror(errno)));
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::pwrite(fd, bytes.data() + done, bytes.size() - done, off_t(offset + done));
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int err = errno;
      ::close(fd);
      throw RenderError(fmt::format("cannot write {}: {}", file.string(), std::strerror(err)));
    }
    done += std::size_t(n);
  }
  ::close(fd);
}

// A pattern may name a sub-folder of the output folder ("renders/{shot}.{frame}"; never one
// outside it: the shot's parser refuses '..' and absolute patterns): created on first use.
void createParent(const fs::path& file) {
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec)
    throw RenderError(
        fmt::format("cannot create folder {}: {}", file.parent_path().string(), ec.message()));
}

}  // namespace

FrameWriter::FrameWriter(fs::path outputDir, fs::path exportDir, fs::path statsFile)
    : outputDir_(std::move(outputDir)),
      exportDir_(std::move(exportDir)),
      statsFile_(std::move(statsFile)) {}

void FrameWriter::checkOutputFolder() const { checkWritableFolder(outputDir_); }

void FrameWriter::checkExportFolder() const {
  if (exporting()) checkWritableFolder(exportDir_);
}

std::vector<fs::path> FrameWriter::imageFiles(const std::string& base,
                                              const RenderSettings& settings) const {
  std::vector<fs::path> files;
  if (settings.writeExr) files.push_back(outputDir_ / (base + ".exr"));
  if (settings.writePng) files.push_back(outputDir_ / (base + ".png"));
  return files;
}

fs::path FrameWriter::exportFile(const std::string& base) const {
  return exportDir_ / (base + ".glb");
}

void FrameWriter::writeImages(const std::vector<fs::path>& files, const Film& film,
                              const RenderSettings& settings, const FrameMetadata& meta) const {
  for (const auto& path : files) {
    createParent(path);
    if (path.extension() == ".exr")
      writeExr(path, film, settings.aovs, meta);
    else
      writePng(path, film, settings.pngAlpha, settings.viewTransform);
  }
}

void FrameWriter::writeExported(const fs::path& file, const std::vector<std::uint8_t>& glb) const {
  createParent(file);
  writeAtomically(file, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out.write(reinterpret_cast<const char*>(glb.data()), std::streamsize(glb.size()));
    out.close();
    if (!out) throw RenderError(fmt::format("{}: cannot write", file.string()));
  });
}

int FrameWriter::removeStaleTemporaries(const std::string& base,
                                        const std::function<bool(const fs::path&)>& ours) const {
  std::vector<fs::path> folders{(outputDir_ / base).parent_path()};
  if (exporting()) folders.push_back(exportFile(base).parent_path());
  if (!statsFile_.empty())
    folders.push_back(statsFile_.has_parent_path() ? statsFile_.parent_path() : fs::path("."));
  static const std::regex temporary(R"(\.(.+)\.tmp-[0-9]+-[0-9a-f]{8})");
  int removed = 0;
  std::error_code ec;
  for (const fs::path& dir : folders) {
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      std::smatch m;
      if (!std::regex_match(name, m, temporary) || !ours(dir / m[1].str()) ||
          !isStaleTemporary(it->path()))
        continue;
      std::error_code ignored;
      if (fs::remove(it->path(), ignored)) ++removed;
    }
  }
  return removed;
}

void FrameWriter::checkStatsFile() const {
  if (statsFile_.empty()) return;
  std::error_code ec;
  if (fs::is_directory(statsFile_, ec))
    throw InputError(fmt::format("{}: --stats names a folder; give the statistics file's name",
                                 statsFile_.string()));
  checkWritableFolder(statsFile_.has_parent_path() ? statsFile_.parent_path() : fs::path("."),
                      "statistics file's");
}

void FrameWriter::writeStats(const RunReport& report) {
  if (statsFile_.empty()) return;
  // The tail never gets shorter (padded with spaces, which JSON ignores): one write of the new
  // frames and the tail replaces the old tail exactly, leaving no stale bytes after it.
  std::string tail = statsTail(report);
  if (tail.size() < statsTailSize_) tail.insert(tail.size() - 2, statsTailSize_ - tail.size(), ' ');
  std::string frames;
  for (std::size_t k = statsFrames_; k < report.frames.size(); ++k)
    frames += (k == 0 ? "\n" : ",\n") + indented(frameJson(report.frames[k]));
  const bool first = statsFrames_ == 0 || report.frames.size() < statsFrames_;
  if (first) {
    // `schema` first (docs/output.md "Statistics file"): raised when a key changes meaning or
    // goes; a key that is added leaves it.
    const std::string head = fmt::format("{{\n  \"schema\": {},\n  \"frames\": [", kStatsSchema);
    writeAtomically(statsFile_, [&](const fs::path& tmp) {
      std::ofstream out(tmp);
      out << head << frames << tail;
      out.close();
      if (!out) throw RenderError(fmt::format("{}: cannot write statistics", statsFile_.string()));
    });
    statsTailAt_ = head.size() + frames.size();
  } else {
    writeAt(statsFile_, statsTailAt_, frames + tail);
    statsTailAt_ += frames.size();
  }
  statsFrames_ = report.frames.size();
  statsTailSize_ = tail.size();
}

}  // namespace ryan
