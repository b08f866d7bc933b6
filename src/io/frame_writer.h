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
#include <string>
#include <vector>

namespace ryan {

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

  // Writes `film` to each of `files`, by extension: EXR with `aovs` and `meta`, else PNG
  // through `view`. Throws RenderError naming the file.
  void writeImages(const std::vector<std::filesystem::path>& files, const Film& film,
                   const std::vector<Aov>& aovs, const FrameMetadata& meta,
                   ViewTransform view) const;
  // The deformed scene's .glb bytes (src/scene's exporter makes them). Throws RenderError.
  void writeExported(const std::filesystem::path& file, const std::vector<std::uint8_t>& glb) const;
  // The statistics file (nothing without one) with every frame of `report` so far: called
  // after each frame. Throws RenderError.
  void writeStats(const RunReport& report) const;

 private:
  std::filesystem::path outputDir_, exportDir_, statsFile_;
};

}  // namespace ryan
