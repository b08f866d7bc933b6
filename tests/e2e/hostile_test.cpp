// Hostile input through the command line (issue 14): files other people wrote, rendered on a
// farm. Each case asserts the exit code, the message, and (FolderWatch) that no file outside
// the allowed folders was opened, read or written. Every run has a time limit: a case that
// hangs fails instead of stopping the suite.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <string>

#include "support/cli.h"
#include "support/folder_watch.h"
#include "support/gltf_builder.h"

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::IsEmpty;

namespace ryan::test {
namespace {

// ryanrender ARGS under `timeout` (in the folder `cwd` when given): a run past `seconds` is
// killed and reported as exit 124.
RunResult runWithin(int seconds, const std::string& args, const fs::path& cwd = {}) {
  return runCommand((cwd.empty() ? "" : "cd " + q(cwd) + " && ") + "timeout -k 2 " +
                    std::to_string(seconds) + " " + quote(RYAN_CLI) + " " + args);
}

const std::string kSmall = " -q --resolution 16x16 --spp 1 ";

// A job folder: job/shot.yaml naming job/scene.gltf, an output folder, and a folder beside
// the job that the job must not touch.
struct Job {
  fs::path root, job, outside, out;
  Job() {
    root = scratch();
    job = root / "job";
    outside = root / "outside";
    out = root / "out";
    fs::create_directories(job);
    fs::create_directories(outside);
    writeFile(job / "shot.yaml", "scene: scene.gltf\n");
  }
  void gltf(const std::string& text) const { writeFile(job / "scene.gltf", text); }
  std::string args() const { return q(job / "shot.yaml") + " -o " + q(out) + kSmall; }
};

TEST(HostileCli, BufferOutsideTheJobFolderIsRefusedUnlessAllowed) {
  Job j;
  const GltfBuilder b = oneTriangle();
  writeFile(j.outside / "x.bin", b.bin);
  for (const std::string uri : {"../outside/x.bin", "..%2Foutside%2Fx.bin"}) {
    SCOPED_TRACE(uri);
    j.gltf(b.text(uri));
    FolderWatch watch(j.outside);
    const RunResult r = runWithin(60, j.args());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_EQ(r.output, "ryanrender: error: " + (j.job / "scene.gltf").string() +
                            ": URI '../outside/x.bin' is outside the folder of the file that "
                            "names it (only files there and under --allow-read folders are "
                            "read)\n");
    EXPECT_THAT(watch.events(), IsEmpty());
  }
  // The user says so: it renders.
  const RunResult r = runWithin(60, j.args() + "--allow-read " + q(j.outside));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(j.out / "shot.0001.png"));
  // --allow-read must name a folder.
  const RunResult bad = runWithin(60, j.args() + "--allow-read " + q(j.root / "nope"));
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_THAT(bad.output,
              HasSubstr("--allow-read: '" + (j.root / "nope").string() + "' is not a folder"));
}

TEST(HostileCli, AbsoluteAndPasswdUrisSayNothingAboutTheFile) {
  Job j;
  for (const std::string uri : {"/etc/passwd", "../../../../../../../../../../etc/passwd"}) {
    SCOPED_TRACE(uri);
    j.gltf(oneTriangle().text(uri));
    const RunResult r = runWithin(60, j.args());
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_THAT(r.output, HasSubstr("URI '" + uri + "' is outside the folder"));
    EXPECT_THAT(r.output, ::testing::Not(HasSubstr(std::to_string(fs::file_size("/etc/passwd")))));
  }
}

TEST(HostileCli, MissingUriIsNotSearchedForInTheWorkingFolder) {
  Job j;
  const GltfBuilder b = oneTriangle();
  writeFile(j.outside / "x.bin", b.bin);
  j.gltf(b.text("x.bin"));
  FolderWatch watch(j.outside);
  const RunResult r = runWithin(60, j.args(), j.outside);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.output, HasSubstr("cannot read an external buffer"));
  EXPECT_THAT(watch.events(), IsEmpty());
}

TEST(HostileCli, DotAndDotDotBuffersAreClearRefusals) {
  Job j;
  j.gltf(oneTriangle().text("."));
  RunResult r = runWithin(60, j.args());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.output, HasSubstr("URI '.' is a folder, not a regular file"));
  j.gltf(oneTriangle().text(".."));
  r = runWithin(60, j.args());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.output, HasSubstr("URI '..' is outside the folder"));
}

TEST(HostileCli, FifosAndDevicesNeverHang) {
  Job j;
  ASSERT_EQ(::mkfifo((j.job / "fifo.yaml").c_str(), 0600), 0);
  RunResult r = runWithin(20, q(j.job / "fifo.yaml") + " -o " + q(j.out) + kSmall);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.output, HasSubstr("fifo.yaml: is a FIFO, not a regular file"));

  r = runWithin(20, "/dev/zero -o " + q(j.out) + kSmall);
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.output, HasSubstr("/dev/zero: is a character device, not a regular file"));

  ASSERT_EQ(::mkfifo((j.job / "pipe.gltf").c_str(), 0600), 0);
  writeFile(j.job / "shot.yaml", "scene: pipe.gltf\n");
  r = runWithin(20, j.args());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.output, HasSubstr("pipe.gltf: cannot open file: is a FIFO, not a regular file"));

  writeFile(j.job / "shot.yaml", "scene: scene.gltf\n");
  ASSERT_EQ(::mkfifo((j.job / "pipe.bin").c_str(), 0600), 0);
  j.gltf(oneTriangle().text("pipe.bin"));
  r = runWithin(20, j.args());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.output, HasSubstr("URI 'pipe.bin' is a FIFO, not a regular file"));

  GltfBuilder img = oneTriangle();
  img.add("images", {{"uri", "pipe.png"}});
  ASSERT_EQ(::mkfifo((j.job / "pipe.png").c_str(), 0600), 0);
  j.gltf(img.text());
  r = runWithin(20, j.args());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.output, HasSubstr("URI 'pipe.png' is a FIFO, not a regular file"));

  img.j["images"][0]["uri"] = "/dev/zero";
  j.gltf(img.text());
  r = runWithin(20, j.args() + "--allow-read /dev");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.output, HasSubstr("URI '/dev/zero' is a character device, not a regular file"));
}

TEST(HostileCli, DeeplyNestedGltfIsRefusedNotACrash) {
  Job j;
  const std::string text = oneTriangle().text();
  j.gltf(R"({"extras":)" + std::string(15000, '[') + std::string(15000, ']') + "," +
         text.substr(1));
  const RunResult r = runWithin(60, j.args());
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("scene.gltf: JSON nested deeper than 128 levels"));
}

TEST(HostileCli, TextureMemoryBudget) {
  Job j;
  // 16384 x 16384 claimed by the header: refused before any decoding, by default.
  std::vector<std::uint8_t> big = makePng(1, 1, 6, 8, {0, 0, 0, 0});
  big[16] = big[20] = 0;
  big[17] = big[21] = 0;
  big[18] = big[22] = 0x40;
  big[19] = big[23] = 0;
  writeFile(j.job / "big.png", big);
  GltfBuilder b = oneTriangle();
  b.add("images", {{"uri", "big.png"}});
  j.gltf(b.text());
  RunResult r = runWithin(60, j.args());
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.output, HasSubstr("image 0 ('big.png'): 16384 x 16384 pixels take 1024 MiB "
                                  "decoded, over the texture memory budget (512 MiB"));
  // Settable: a 1024 x 1024 texture (4 MiB) under --texture-memory 3 is refused, under 4 not.
  writeFile(j.job / "big.png", makePng(1024, 1024, 0, 8, std::vector<int>(1024 * 1024, 9)));
  r = runWithin(60, j.args() + "--texture-memory 3");
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_THAT(r.output, HasSubstr("1024 x 1024 pixels take 4 MiB decoded, over the texture "
                                  "memory budget (3 MiB"));
  r = runWithin(60, j.args() + "--texture-memory 4");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  r = runWithin(60, j.args() + "--texture-memory 0");
  EXPECT_EQ(r.exitCode, 2);
}

TEST(HostileCli, ShotYamlThatYamlCppLoopsOnIsASyntaxError) {
  // yaml-cpp 0.7.0 loops forever on these (its issue 1040): each must end within the limit.
  Job j;
  // yaml-cpp recurses per nesting level: deep flows are refused, not a stack overflow.
  const std::string deep = "scene: " + std::string(100000, '[');
  for (const std::string& text :
       std::vector<std::string>{",", "scene: scene.gltf\n,\n", "[a, b]\n,", "}", "[:", deep}) {
    SCOPED_TRACE(text.substr(0, 20));
    writeFile(j.job / "shot.yaml", text);
    const RunResult r = runWithin(20, j.args());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr((j.job / "shot.yaml").string() + ":"));
    EXPECT_THAT(r.output, HasSubstr("YAML syntax error"));
    if (text == deep) {
      EXPECT_THAT(r.output, HasSubstr("nested deeper than 2000 levels"));
    }
  }
}

TEST(HostileCli, FrameNumbersOutsideTheirRangeAreExit2) {
  const fs::path keyed = fs::path(RYAN_SOURCE_DIR) / "scenes/projection/keyed.yaml";
  const fs::path out = scratch() / "out";
  for (const std::string frames : {"2147483647-2147483647", "=-2147483648-2147483647", "1000000001",
                                   "-1000000001-1", "1-2:2147483647", "99999999999"}) {
    SCOPED_TRACE(frames);
    const std::string arg = frames[0] == '=' ? "--frames" + frames : "--frames " + frames;
    const RunResult r = runWithin(20, q(keyed) + " -o " + q(out) + kSmall + arg);
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr("--frames: "));
    EXPECT_FALSE(fs::exists(out) && !fs::is_empty(out));
  }
  // The ends of the range are frames like any other.
  const RunResult r =
      runWithin(60, q(keyed) + " -o " + q(out) + kSmall + "--format png --frames 1000000000");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(out / "keyed.1000000000.png"));
  // A shot's own frames are checked the same way, with the line and key.
  Job j;
  writeFile(j.job / "shot.yaml", "scene: scene.gltf\nframes: {start: 2147483647}\n");
  j.gltf(oneTriangle().text());
  const RunResult s = runWithin(20, j.args());
  EXPECT_EQ(s.exitCode, 2) << s.output;
  EXPECT_THAT(s.output, HasSubstr("shot.yaml:2:"));
  EXPECT_THAT(s.output, HasSubstr("key 'frames.start'"));
}

TEST(HostileCli, OutputPatternsStayUnderTheOutputFolder) {
  Job j;
  j.gltf(oneTriangle().text());
  for (const std::string pattern :
       {"../outside/x.{frame:04d}", "../../x", "/tmp/ryan-abs-{frame}", "a/../../x"}) {
    SCOPED_TRACE(pattern);
    writeFile(j.job / "shot.yaml", "scene: scene.gltf\nrender: {output: \"" + pattern + "\"}\n");
    FolderWatch watch(j.outside);
    FolderWatch rootWatch(j.root);
    const RunResult r = runWithin(20, j.args());
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_THAT(r.output, HasSubstr("shot.yaml:2:"));
    EXPECT_THAT(r.output, HasSubstr("key 'render.output'"));
    EXPECT_THAT(r.output, HasSubstr("outside the output folder (-o)"));
    EXPECT_THAT(watch.events(), IsEmpty());
    for (const std::string& e : rootWatch.events()) EXPECT_THAT(e, ::testing::EndsWith("out"));
  }
  EXPECT_FALSE(fs::exists("/tmp/ryan-abs-1"));
  // A sub-folder of -o is fine.
  writeFile(j.job / "shot.yaml", "scene: scene.gltf\nrender: {output: \"sub/x.{frame}\"}\n");
  const RunResult r = runWithin(60, j.args() + "--format png");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  EXPECT_TRUE(fs::exists(j.out / "sub" / "x.1.png"));
}

TEST(HostileCli, StatsPathIsCheckedBeforeAnyFrame) {
  Job j;
  j.gltf(oneTriangle().text());
  fs::create_directories(j.root / "folder.json");
  RunResult r = runWithin(20, j.args() + "--stats " + q(j.root / "folder.json"));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("folder.json: --stats names a folder"));
  EXPECT_FALSE(fs::exists(j.out / "shot.0001.png")) << "a frame was written";
  writeFile(j.root / "file", "x");
  r = runWithin(20, j.args() + "--stats " + q(j.root / "file" / "stats.json"));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr((j.root / "file").string() + ": cannot create statistics"));
  EXPECT_FALSE(fs::exists(j.out / "shot.0001.png")) << "a frame was written";
}

}  // namespace
}  // namespace ryan::test
