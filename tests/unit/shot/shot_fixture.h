// A temp folder per test with a dummy scene file, so `scene: model.glb` exists.
#pragma once

#include <ryan/shot.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace ryan::test {

class ShotFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ =
        std::filesystem::temp_directory_path() / ("ryan_shot_" + std::to_string(::getpid()) + "_" +
                                                  info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    writeText(dir_ / "model.glb", "not parsed by the shot loader");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  static void writeText(const std::filesystem::path& file, const std::string& text) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file, std::ios::binary) << text;
  }

  // Writes `yaml` as shot.yaml (or `name`) in the test's folder and returns its path.
  std::filesystem::path write(const std::string& yaml, const std::string& name = "shot.yaml") {
    const std::filesystem::path file = dir_ / name;
    writeText(file, yaml);
    return file;
  }

  Shot load(const std::string& yaml) { return loadShot(write(yaml)); }

  // The InputError message loading `yaml` gives, or a note that it gave none.
  std::string errorOf(const std::string& yaml) {
    const std::filesystem::path file = write(yaml);
    try {
      loadShot(file);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no InputError)";
  }

  // "<dir>/shot.yaml", the prefix of every message about the test's shot file.
  std::string shotPath() const { return (dir_ / "shot.yaml").string(); }

  std::filesystem::path dir_;
};

}  // namespace ryan::test
