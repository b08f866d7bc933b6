// libFuzzer target: the input is a shot file (YAML). It is parsed as the CLI parses it, then
// its keyed values are evaluated at a few frames (Shot::at), its output pattern expanded and its
// ghosts built. The scene it names must exist, so the target's folder has a small glTF under the
// names the seeds use. docs/testing.md, "Fuzzing".
#include <ryan/error.h>
#include <ryan/log.h>
#include <ryan/shot.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace fs = std::filesystem;

namespace {

const fs::path& folder() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("ryan-fuzz-shot-" + std::to_string(::getpid()));
    fs::create_directories(d);
    for (const char* name : {"scene.gltf", "scene.glb"})
      std::ofstream(d / name) << R"({"asset":{"version":"2.0"}})";
    return d;
  }();
  return dir;
}

void exercise(const ryan::Shot& shot) {
  const double first = shot.frameStart, last = shot.frameEnd;
  for (const double f : {first, last, 0.5 * (first + last), first + 0.25}) {
    const ryan::Shot at = shot.at(f);
    (void)ryan::frameTime(at, f);
  }
  (void)ryan::outputName(shot, shot.frameStart);
  (void)ryan::outputName(shot, shot.frameEnd);
  for (const ryan::GhostSpec& g : shot.ghosts) (void)shot.ghostAt(g, shot.frameStart);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const bool quiet = [] {
    ryan::setLogSink([](ryan::LogLevel, const std::string&) {});
    return true;
  }();
  (void)quiet;
  const fs::path file = folder() / "shot.yaml";
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  try {
    exercise(ryan::loadShot(file));
  } catch (const ryan::InputError&) {
  }
  return 0;
}
