// Where a job's files go and how they are written (the part Cycles gives an OutputDriver):
// per frame the images (EXR: linear, AOV channels, camera attributes; PNG: the sRGB preview),
// the `--export-deformed` .glb, and the `--stats` JSON. Every file goes to a temporary name
// beside it and is renamed when complete (writeAtomically): a killed job leaves whole files.
#pragma once

#include <ryan/film.h>
#include <ryan/image_io.h>
#include <ryan/job_report.h>
#include <ryan/shot.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ryan {

// The version of the statistics file's layout: its "schema" key (docs/output.md).
inline constexpr int kStatsSchema = 1;

class FrameWriter {
 public:
  // `exportDir`, `statsFile`: empty for none.
  FrameWriter(std::filesystem::path outputDir, std::filesystem::path exportDir,
              std::filesystem::path statsFile);

  // Creates the output folder if missing and checks that it is a writable folder; the same
  // for the export folder. Throws InputError naming the folder.
  void checkOutputFolder() const;
  void checkExportFolder() const;

  // The images of the frame named `base` (render.output expanded): base.exr, base.png, as the
  // settings ask.
  std::vector<std::filesystem::path> imageFiles(const std::string& base,
                                                const RenderSettings& settings) const;
  bool exporting() const { return !exportDir_.empty(); }
  std::filesystem::path exportFile(const std::string& base) const;  // base.glb

  // Writes `film` to each of `files`, by extension: EXR with the settings' AOVs and `meta`,
  // else PNG through the settings' view transform (opaque unless render.png_alpha). Throws
  // RenderError naming the file.
  void writeImages(const std::vector<std::filesystem::path>& files, const Film& film,
                   const RenderSettings& settings, const FrameMetadata& meta) const;
  // The deformed scene's .glb bytes (src/scene's exporter makes them). Throws RenderError.
  void writeExported(const std::filesystem::path& file, const std::vector<std::uint8_t>& glb) const;
  // Removes the temporaries a killed job left of files this job writes: `.NAME.tmp-PID-RANDOM`
  // beside the images of the frame named `base` and its export, and beside the statistics
  // file, when `ours(final file)` and no live process holds them (isStaleTemporary). Returns how
  // many were removed.
  int removeStaleTemporaries(const std::string& base,
                             const std::function<bool(const std::filesystem::path&)>& ours) const;
  // The statistics file, checked like the output folder: not a folder, in a folder that can be
  // created and written. Throws InputError naming the file.
  void checkStatsFile() const;
  // The statistics file (nothing without one) with every frame of `report` so far: called
  // after each frame. The first call writes the whole file (atomically); later ones append the
  // new frames and rewrite only the file's tail, in one write, so a frame costs the same
  // whatever came before and a kill leaves valid JSON (docs/cli.md "Statistics file"). Throws
  // RenderError.
  void writeStats(const RunReport& report);

 private:
  std::filesystem::path outputDir_, exportDir_, statsFile_;
  // What the statistics file holds: its frames, and where its tail (the closing of the frame
  // list and the job's totals) starts and how long it is.
  std::size_t statsFrames_ = 0;
  std::uint64_t statsTailAt_ = 0;
  std::size_t statsTailSize_ = 0;
};

}  // namespace ryan
