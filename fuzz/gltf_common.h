// The glTF fuzz targets' shared step: load the bytes as a file (in memory; external URIs are
// looked up in an empty folder, so nothing outside is read) and pose what loaded.
#pragma once

#include <ryan/animation.h>
#include <ryan/error.h>
#include <ryan/log.h>

#include <filesystem>
#include <string>
#include <vector>

#include "scene/gltf_detail.h"

namespace ryan::fuzz {

inline const std::filesystem::path& emptyFolder() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / "ryan-fuzz-empty";
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// InputError is the loader's answer to bad input; anything else escaping (another exception,
// a sanitizer report, a crash, a timeout) is a bug.
inline void loadAndPose(const std::vector<unsigned char>& bytes, const std::string& name) {
  static const bool quiet = [] {
    setLogSink([](LogLevel, const std::string&) {});
    return true;
  }();
  (void)quiet;
  LoadOptions options;
  options.textureBytes = std::uint64_t(64) << 20;  // the fuzzer's memory limit is 2 GiB
  try {
    AnimatedScene anim =
        scene_detail::loadAnimatedGltf(scene_detail::GltfFile(name, bytes, emptyFolder(), options));
    if (!anim.animated()) return;
    Scene posed = anim.scene;
    for (const double t : {0.0, 0.37, anim.duration * 0.5, anim.duration, anim.duration + 1.0})
      poseScene(anim, t, posed);
  } catch (const InputError&) {
  }
}

}  // namespace ryan::fuzz
