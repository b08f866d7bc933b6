// Writing frames with OpenImageIO. Every write goes to a temporary file in the same folder
// and is renamed over the final name: a killed render never leaves a partial frame.
#pragma once

#include <ryan/film.h>
#include <ryan/shot.h>

#include <glm/glm.hpp>

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace ryan {

struct FrameMetadata {
  glm::mat4 worldToCamera{1.0f};  // C (EXR standard attribute worldToCamera)
  glm::mat4 worldToNDC{1.0f};     // M C (EXR standard attribute worldToNDC)
  std::string shot;
  int frame = 0;
};

// Linear half RGBA plus the AOV channels asked for: Z (float), N.x N.y N.z, albedo.R/G/B,
// id (float), weight.<LACKEY> per Film::weightNames (float, name sanitised to
// [A-Za-z0-9_]), displacement (float). Throws RenderError naming the file on failure.
void writeExr(const std::filesystem::path& file, const Film& film, const std::vector<Aov>& aovs,
              const FrameMetadata& meta);

// 8-bit sRGB RGBA (alpha straight, not premultiplied). Throws RenderError on failure.
void writePng(const std::filesystem::path& file, const Film& film);

// Writes `write(tempPath)` then renames the temporary file onto `file`, holding an flock on the
// temporary meanwhile. Removes the temporary on failure. Shared by every writer.
void writeAtomically(const std::filesystem::path& file,
                     const std::function<void(const std::filesystem::path&)>& write);

// `temp` (a `.NAME.tmp-PID-RANDOM` file) is a temporary no live process is writing: its
// writer locks it until the rename (writeAtomically), so an unlocked one older than a few
// seconds was left by a process killed mid-write.
bool isStaleTemporary(const std::filesystem::path& temp);

}  // namespace ryan
