// The job's files (src/io/frame_writer.h): names, folder checks, the exported bytes and the
// --stats JSON (docs/output.md "Statistics file": its keys against that table).
#include "io/frame_writer.h"

#include <ryan/error.h>

#include "io_test_util.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <string>

namespace ryan {
namespace {

namespace fs = std::filesystem;
using test::readText;
using test::ScratchDir;
using test::writeText;
using ::testing::HasSubstr;

TEST(FrameWriter, NamesTheFilesOfAFrame) {
  ScratchDir dir;
  const FrameWriter writer(dir / "out", dir / "glb", "");
  RenderSettings rs;
  EXPECT_EQ(writer.imageFiles("shot.0007", rs),
            (std::vector<fs::path>{dir / "out" / "shot.0007.exr", dir / "out" / "shot.0007.png"}));
  rs.writeExr = false;
  EXPECT_EQ(writer.imageFiles("shot.0007", rs), (std::vector<fs::path>{dir / "out/shot.0007.png"}));
  EXPECT_TRUE(writer.exporting());
  EXPECT_EQ(writer.exportFile("shot.0007"), dir / "glb" / "shot.0007.glb");
  EXPECT_FALSE(FrameWriter(dir / "out", "", "").exporting());
}

TEST(FrameWriter, ChecksItsFoldersBeforeAnythingIsWritten) {
  ScratchDir dir;
  FrameWriter writer(dir / "a" / "b", dir / "file" / "glb", "");
  writer.checkOutputFolder();  // created, nested
  EXPECT_TRUE(fs::is_directory(dir / "a" / "b"));
  EXPECT_EQ(fs::directory_iterator(dir / "a" / "b"), fs::directory_iterator());  // probe removed
  writeText(dir / "file", "x");
  try {
    writer.checkExportFolder();
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(),
                HasSubstr((dir / "file" / "glb").string() + ": cannot create output folder"));
  }
  FrameWriter onFile(dir / "file", "", "");
  EXPECT_THROW(onFile.checkOutputFolder(), InputError);
  EXPECT_NO_THROW(FrameWriter(dir / "a", "", "").checkExportFolder());  // none: nothing checked
}

TEST(FrameWriter, WritesTheExportedBytesAsGiven) {
  ScratchDir dir;
  const FrameWriter writer(dir.path(), dir.path(), "");
  const std::vector<std::uint8_t> glb = {'g', 'l', 'T', 'F', 0, 1, 255};
  writer.writeExported(dir / "s.glb", glb);
  EXPECT_EQ(readText(dir / "s.glb"), std::string("glTF\0\1\xff", 7));
}

TEST(FrameWriter, StatisticsHoldEveryFrameSoFar) {
  ScratchDir dir;
  FrameWriter none(dir.path(), "", "");
  RunReport report;
  none.writeStats(report);  // no --stats: no file
  EXPECT_EQ(dir.entries(), std::vector<std::string>{});

  FrameWriter writer(dir.path(), "", dir / "stats.json");
  report.shot = "demo";
  report.triangles = 12;
  report.animated = true;
  FrameReport f;
  f.frame = 3;
  f.time = 0.125;
  f.bvhRefit = true;
  f.stats.primaryRays = 100;
  f.stats.shadowRays = 20;
  f.stats.deformedRefits = 2;
  f.files = {dir / "demo.0003.exr"};
  f.exported = dir / "demo.0003.glb";
  f.cameras.push_back({"boss", glm::mat4(2.0f), std::nullopt});
  f.cameras.push_back({"side", glm::mat4(1.0f), glm::dmat4(3.0)});
  report.frames.push_back(f);
  writer.writeStats(report);
  FrameReport skipped;
  skipped.frame = 4;
  skipped.skipped = true;
  skipped.bvhBuilt = true;
  report.frames.push_back(skipped);
  writer.writeStats(report);

  const auto j = nlohmann::json::parse(readText(dir / "stats.json"));
  EXPECT_EQ(j["shot"], "demo");
  EXPECT_EQ(j["triangles"], 12);
  EXPECT_EQ(j["animated"], true);
  ASSERT_EQ(j["frames"].size(), 2u);
  const auto& a = j["frames"][0];
  EXPECT_EQ(a["frame"], 3);
  EXPECT_EQ(a["time"], 0.125);
  EXPECT_EQ(a["bvh"], "refit");
  EXPECT_EQ(a["rays"], 120);
  EXPECT_EQ(a["deformed_refits"], 2);
  EXPECT_EQ(a["files"], nlohmann::json::array({(dir / "demo.0003.exr").string()}));
  EXPECT_EQ(a["exported"], (dir / "demo.0003.glb").string());
  ASSERT_EQ(a["cameras"].size(), 2u);
  EXPECT_EQ(a["cameras"][0]["S"][0], 2.0);
  EXPECT_EQ(a["cameras"][0]["S"][1], 0.0);  // column-major, 16 numbers
  EXPECT_EQ(a["cameras"][0]["S"].size(), 16u);
  EXPECT_FALSE(a["cameras"][0].contains("A"));
  EXPECT_EQ(a["cameras"][1]["A"][15], 3.0);
  for (const char* key :
       {"shot", "animate", "subdivide", "deform", "ghosts", "bvh", "render", "write"})
    EXPECT_TRUE(a["stages"].contains(key)) << key;
  EXPECT_EQ(j["frames"][1]["skipped"], true);
  EXPECT_EQ(j["frames"][1]["bvh"], "built");
  EXPECT_FALSE(j["frames"][1].contains("exported"));
}

// Every key path of `j` ("frames[].cameras[].S"): an object's keys below `prefix`, an array
// of objects as `prefix[]`; an array of numbers or strings is one key.
void keyPaths(const nlohmann::json& j, const std::string& prefix, std::set<std::string>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      const std::string path = prefix.empty() ? key : prefix + "." + key;
      out.insert(path);
      keyPaths(value, path, out);
    }
  } else if (j.is_array()) {
    for (const auto& e : j) keyPaths(e, prefix + "[]", out);
  }
}

// The first column of docs/output.md's "Statistics file" table.
std::set<std::string> documentedKeys() {
  std::ifstream in(fs::path(RYAN_SOURCE_DIR) / "docs/output.md");
  std::set<std::string> keys;
  bool inSection = false;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) inSection = line == "## Statistics file";
    if (!inSection || line.rfind("| `", 0) != 0) continue;
    keys.insert(line.substr(3, line.find('`', 3) - 3));
  }
  return keys;
}

// The file of a job with every optional part (an exported frame, a lackey's A, a skipped
// frame) has exactly the keys docs/output.md lists, and says its schema.
TEST(FrameWriter, StatisticsKeysAreTheDocumentedOnes) {
  ScratchDir dir;
  FrameWriter writer(dir.path(), dir / "export", dir / "stats.json");
  RunReport report;
  report.shot = "demo";
  FrameReport f;
  f.files = {dir / "demo.0001.exr"};
  f.exported = dir / "export" / "demo.0001.glb";
  f.cameras.push_back({"boss", glm::mat4(1.0f), std::nullopt});
  f.cameras.push_back({"side", glm::mat4(1.0f), glm::dmat4(1.0)});
  report.frames.push_back(f);
  FrameReport skipped;
  skipped.skipped = true;
  report.frames.push_back(skipped);
  writer.writeStats(report);
  const auto j = nlohmann::json::parse(readText(dir / "stats.json"));
  EXPECT_EQ(j["schema"], kStatsSchema);
  EXPECT_EQ(kStatsSchema, 1);

  std::set<std::string> written;
  keyPaths(j, "", written);
  const std::set<std::string> documented = documentedKeys();
  ASSERT_GT(documented.size(), 30u) << "the table was found";
  for (const std::string& key : written)
    EXPECT_EQ(documented.count(key), 1u) << key << " is written but not documented";
  for (const std::string& key : documented)
    EXPECT_EQ(written.count(key), 1u) << key << " is documented but not written";
}

}  // namespace
TEST(FrameWriter, StatisticsAreAppendedInPlaceAndValidAfterEveryFrame) {
  // Whole once, then each frame appended where the old tail was: the file is never replaced
  // (same inode), so a frame costs the same however many came before, and it parses each time.
  ScratchDir dir;
  FrameWriter writer(dir.path(), "", dir / "stats.json");
  RunReport report;
  report.shot = "a-much-longer-shot-name-first";
  std::uint64_t inode = 0;
  for (int k = 1; k <= 40; ++k) {
    FrameReport f;
    f.frame = k;
    f.stats.primaryRays = std::uint64_t(k) * 1000003;
    report.frames.push_back(f);
    if (k == 20) report.shot = "short";  // the tail gets shorter: padded, still valid
    writer.writeStats(report);
    const auto j = nlohmann::json::parse(readText(dir / "stats.json"));
    ASSERT_EQ(j["frames"].size(), std::size_t(k));
    EXPECT_EQ(j["frames"][k - 1]["frame"], k);
    EXPECT_EQ(j["frames"][k - 1]["primary_rays"], std::uint64_t(k) * 1000003);
    EXPECT_EQ(j["shot"], k < 20 ? "a-much-longer-shot-name-first" : "short");
    struct stat st {};
    ASSERT_EQ(::stat((dir / "stats.json").c_str(), &st), 0);
    const std::uint64_t now = st.st_ino;
    if (k == 1) inode = now;
    EXPECT_EQ(now, inode) << "frame " << k << " rewrote the whole file";
  }
}

}  // namespace ryan
