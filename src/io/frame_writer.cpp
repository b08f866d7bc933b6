// The job's files (frame_writer.h): images through image_io (OpenImageIO), the exported
// .glb as bytes, the statistics as JSON (docs/cli.md "Statistics file").
#include "io/frame_writer.h"

#include <ryan/error.h>

#include <fmt/format.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cerrno>
#include <fstream>
#include <system_error>

namespace ryan {
namespace fs = std::filesystem;

namespace {

// Created if missing, then probed with a file: a folder we cannot write to fails before the
// first frame renders, not after it.
void checkWritableFolder(const fs::path& dir) {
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
  return jf;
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
                              const std::vector<Aov>& aovs, const FrameMetadata& meta,
                              ViewTransform view) const {
  for (const auto& path : files) {
    if (path.extension() == ".exr")
      writeExr(path, film, aovs, meta);
    else
      writePng(path, film, view);
  }
}

void FrameWriter::writeExported(const fs::path& file, const std::vector<std::uint8_t>& glb) const {
  writeAtomically(file, [&](const fs::path& tmp) {
    std::ofstream out(tmp, std::ios::binary);
    out.write(reinterpret_cast<const char*>(glb.data()), std::streamsize(glb.size()));
    out.close();
    if (!out) throw RenderError(fmt::format("{}: cannot write", file.string()));
  });
}

void FrameWriter::writeStats(const RunReport& report) const {
  if (statsFile_.empty()) return;
  nlohmann::json j;
  j["shot"] = report.shot;
  j["triangles"] = report.triangles;
  j["load_seconds"] = report.loadSeconds;
  j["bvh_build_ms"] = report.bvhBuildMs;
  j["animated"] = report.animated;
  j["frames"] = nlohmann::json::array();
  for (const FrameReport& f : report.frames) j["frames"].push_back(frameJson(f));
  writeAtomically(statsFile_, [&](const fs::path& tmp) {
    std::ofstream out(tmp);
    out << j.dump(2) << "\n";
    out.close();
    if (!out) throw RenderError(fmt::format("{}: cannot write statistics", statsFile_.string()));
  });
}

}  // namespace ryan
