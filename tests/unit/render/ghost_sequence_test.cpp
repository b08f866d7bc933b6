// Ghosts through the render job (Fig. 3's shot): a frame alone is byte-identical to the same
// frame inside a sequence (the copies' BVH is refitted frame to frame, never depending on the
// range), the time is reported, and only the boss view draws ghosts.
#include <ryan/job.h>
#include <ryan/shot.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include "support/files.h"

namespace ryan {
namespace {

using ryan::test::fileBytes;

namespace fs = std::filesystem;

Shot fig3() { return loadShot(fs::path(RYAN_SOURCE_DIR) / "scenes/paper/fig3/shot.yaml"); }

RunReport run(const Shot& shot, const std::string& tag, FrameRange frames,
              ViewSpec::Kind view = ViewSpec::Kind::Boss) {
  RunOptions opt;
  opt.outputDir = fs::path(RYAN_BINARY_DIR) / "ghost-sequence-out" / tag;
  fs::remove_all(opt.outputDir);
  opt.frames = frames;
  opt.width = 96;
  opt.height = 54;
  opt.samples = 2;
  opt.writeExr = false;
  opt.view.kind = view;
  return runShot(shot, opt);
}

fs::path png(const RunReport& r, std::size_t i) { return r.frames.at(i).files.at(0); }

TEST(GhostSequence, AFrameAloneEqualsTheFrameInASequence) {
  const Shot shot = fig3();
  ASSERT_EQ(shot.ghosts.size(), 3u);
  const RunReport seq = run(shot, "seq", {1, 3, 1});
  const RunReport alone = run(shot, "alone", {3, 3, 1});
  ASSERT_EQ(seq.frames.size(), 3u);
  ASSERT_EQ(alone.frames.size(), 1u);
  const std::string a = fileBytes(png(alone, 0));
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(fileBytes(png(seq, 2)) == a) << "frame 3 differs between the sequence and alone";
  EXPECT_NE(fileBytes(png(seq, 0)), fileBytes(png(seq, 2)));  // the runner and its trail move
  for (const FrameReport& f : seq.frames) EXPECT_GT(f.stages.ghosts, 0.0) << f.frame;

  // Without ghosts: no ghost time, and a different image.
  Shot plain = shot;
  plain.ghosts.clear();
  const RunReport none = run(plain, "none", {3, 3, 1});
  EXPECT_EQ(none.frames.at(0).stages.ghosts, 0.0);
  EXPECT_NE(fileBytes(png(none, 0)), a);
}

TEST(GhostSequence, TheLinearViewDrawsNoGhosts) {
  Shot plain = fig3();
  plain.ghosts.clear();
  const RunReport with = run(fig3(), "linear-ghosts", {1, 1, 1}, ViewSpec::Kind::Linear);
  const RunReport without = run(plain, "linear-plain", {1, 1, 1}, ViewSpec::Kind::Linear);
  const std::string w = fileBytes(png(with, 0));
  ASSERT_FALSE(w.empty());
  EXPECT_TRUE(w == fileBytes(png(without, 0)));
  EXPECT_EQ(with.frames.at(0).stages.ghosts, 0.0);
}

}  // namespace
}  // namespace ryan
