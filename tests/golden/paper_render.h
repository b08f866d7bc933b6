// Rendering frame 1 of a shot for the golden tests (tests/golden/paper*_test.cpp, rooms_test.cpp)
// at 320 × 180 into golden-out/TAG, and variants of a shot with a few values changed.
#pragma once

#include <ryan/job.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace ryan::test {

namespace fs = std::filesystem;

// How a golden test renders frame 1: at 320 × 180 through `view`, with `aovs` in an EXR, and
// a PNG if `png`.
struct FrameOne {
  ryan::ViewSpec view{};
  int samples = 16;
  std::vector<ryan::Aov> aovs{ryan::Aov::Depth, ryan::Aov::Normal, ryan::Aov::ObjectId};
  bool png = true;
};

// The job options for `how`, writing into golden-out/TAG (emptied first); the caller sets the
// input (runJob) or passes a Shot (runShot).
inline ryan::RunOptions frameOneOptions(const std::string& tag, const FrameOne& how) {
  const fs::path out = fs::path(RYAN_BINARY_DIR) / "golden-out" / tag;
  fs::remove_all(out);
  ryan::RunOptions opt;
  opt.outputDir = out;
  opt.frames = ryan::FrameRange{1, 1, 1};
  opt.width = 320;
  opt.height = 180;
  opt.samples = how.samples;
  opt.writeExr = true;
  opt.writePng = how.png;
  opt.aovs = how.aovs;
  opt.view = how.view;
  return opt;
}

// The files of the one frame `report` holds; none (and a failure) if it holds another count.
inline std::vector<fs::path> frameOneFiles(const ryan::RunReport& report, const fs::path& shot) {
  if (report.frames.size() != 1) {
    ADD_FAILURE() << shot << ": " << report.frames.size() << " frames rendered";
    return {};
  }
  return report.frames[0].files;
}

// Renders frame 1 of `shot` (a file) as `how` says into golden-out/TAG; returns the files.
inline std::vector<fs::path> renderFrameOne(const fs::path& shot, const std::string& tag,
                                            const FrameOne& how) {
  ryan::RunOptions opt = frameOneOptions(tag, how);
  opt.input = shot;
  return frameOneFiles(ryan::runJob(opt), shot);
}

// Renders frame 1 of `shot` (relative to the repo) at 320 × 180 with the depth, normal and
// object-id AOVs; returns the EXR and PNG written.
struct Rendered {
  fs::path exr, png;
};

inline Rendered render(const std::string& shot, const std::string& tag,
                       ryan::ViewSpec::Kind view = ryan::ViewSpec::Kind::Boss,
                       const std::string& lackey = "") {
  FrameOne how;
  how.view.kind = view;
  how.view.lackey = lackey;
  Rendered r;
  for (const auto& f : renderFrameOne(fs::path(RYAN_SOURCE_DIR) / shot, tag, how))
    (f.extension() == ".png" ? r.png : r.exr) = f;
  return r;
}

// A copy of shot `source` (relative to the repo) in the build tree with each (from, to) text
// replaced once (each must occur), its scene made absolute; returns the copy's path.
inline fs::path variantShot(const std::string& source, const std::string& tag,
                            const std::vector<std::pair<std::string, std::string>>& edits) {
  const fs::path dir = fs::path(RYAN_BINARY_DIR) / "golden-out" / (tag + "-shot");
  fs::create_directories(dir);
  std::ifstream in(fs::path(RYAN_SOURCE_DIR) / source);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::pair<std::string, std::string>> all = edits;
  const std::string scene = (fs::path(RYAN_SOURCE_DIR) / source).parent_path().string() + "/";
  all.emplace_back("\nscene: ", "\nscene: " + scene);
  for (const auto& [from, to] : all) {
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << source << ": no '" << from << "'";
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  const fs::path file = dir / fs::path(source).filename();
  std::ofstream(file) << text;
  return file;
}

}  // namespace ryan::test
