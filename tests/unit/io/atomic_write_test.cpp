#include <ryan/error.h>
#include <ryan/image_io.h>

#include "io_test_util.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace ryan {
namespace {

namespace fs = std::filesystem;
using test::readText;
using test::ScratchDir;
using test::writeText;
using ::testing::HasSubstr;
using ::testing::StartsWith;

TEST(WriteAtomically, WritesBesideTheFinalFileThenRenames) {
  ScratchDir dir;
  const auto file = dir / "frame.0001.exr";
  fs::path seen;
  writeAtomically(file, [&](const fs::path& temp) {
    seen = temp;
    EXPECT_FALSE(fs::exists(file)) << "final name must not appear before the write ends";
    writeText(temp, "pixels");
  });
  // Same folder (rename is atomic only within one filesystem), hidden, named after the file.
  EXPECT_EQ(seen.parent_path(), file.parent_path());
  EXPECT_THAT(seen.filename().string(), StartsWith(".frame.0001.exr.tmp-"));
  EXPECT_EQ(readText(file), "pixels");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"frame.0001.exr"});
}

TEST(WriteAtomically, FailureMidWayLeavesNoFileAndNoTemporary) {
  ScratchDir dir;
  const auto file = dir / "frame.png";
  try {
    writeAtomically(file, [&](const fs::path& temp) {
      writeText(temp, "half a fr");
      throw std::runtime_error("disk on fire");
    });
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot write " + file.string()));
    EXPECT_THAT(e.what(), HasSubstr("disk on fire"));
  }
  EXPECT_TRUE(dir.entries().empty());
}

TEST(WriteAtomically, ReplacesAnExistingFileOnlyOnSuccess) {
  ScratchDir dir;
  const auto file = dir / "frame.exr";
  writeText(file, "old");
  EXPECT_THROW(writeAtomically(file,
                               [&](const fs::path& temp) {
                                 writeText(temp, "new but broken");
                                 throw RenderError("encoder failed");
                               }),
               RenderError);
  EXPECT_EQ(readText(file), "old");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"frame.exr"});

  writeAtomically(file, [&](const fs::path& temp) {
    EXPECT_EQ(readText(file), "old") << "the old frame stays readable during the write";
    writeText(temp, "new");
  });
  EXPECT_EQ(readText(file), "new");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"frame.exr"});
}

// Tests run as root, for whom permission bits stop nothing: a path through a regular file
// (ENOTDIR) and a missing folder (ENOENT) fail for everybody.
TEST(WriteAtomically, UnwritableFolderIsARenderErrorNamingTheFile) {
  ScratchDir dir;
  writeText(dir / "plain_file", "x");
  const auto underFile = dir / "plain_file" / "frame.exr";
  bool called = false;
  try {
    writeAtomically(underFile, [&](const fs::path&) { called = true; });
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot write " + underFile.string() + ": Not a directory"));
  }
  EXPECT_FALSE(called) << "the writer must not run when no temporary can be made";

  const auto missing = dir / "no_such_folder" / "frame.exr";
  try {
    writeAtomically(missing, [&](const fs::path& temp) { writeText(temp, "x"); });
    FAIL() << "no error";
  } catch (const RenderError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot write " + missing.string() + ": No such file"));
  }
}

TEST(WriteAtomically, RenameFailureRemovesTheTemporary) {
  ScratchDir dir;
  // A non-empty folder at the final name: rename(2) cannot replace it with a file.
  fs::create_directories(dir / "frame.exr" / "inside");
  EXPECT_THROW(
      writeAtomically(dir / "frame.exr", [&](const fs::path& temp) { writeText(temp, "x"); }),
      RenderError);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"frame.exr"});
  EXPECT_TRUE(fs::is_directory(dir / "frame.exr"));
}

TEST(WriteExr, FormatComesFromTheWriterNotTheTemporaryName) {
  // The temporary's extension is ".tmp-…": the EXR must still be an EXR, named .exr.
  ScratchDir dir;
  Film film;
  film.width = 2;
  film.height = 2;
  film.color.assign(4, glm::vec4(0.5f));
  writeExr(dir / "a.exr", film, {}, {});
  writePng(dir / "a.png", film, false);
  const std::string exr = readText(dir / "a.exr");
  const std::string png = readText(dir / "a.png");
  ASSERT_GE(exr.size(), 4u);
  ASSERT_GE(png.size(), 8u);
  EXPECT_EQ(exr.substr(0, 4), std::string("\x76\x2f\x31\x01", 4));  // OpenEXR magic
  EXPECT_EQ(png.substr(1, 3), "PNG");
}

}  // namespace
}  // namespace ryan
