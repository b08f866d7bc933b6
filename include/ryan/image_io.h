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

// 8-bit RGBA through the view transform `view` (alpha straight, not premultiplied; Standard:
// sRGB). Throws RenderError on failure.
void writePng(const std::filesystem::path& file, const Film& film,
              ViewTransform view = ViewTransform::Standard);

// Writes `write(tempPath)` then renames the temporary file onto `file`. Removes the temporary
// on failure. Shared by every writer.
void writeAtomically(const std::filesystem::path& file,
                     const std::function<void(const std::filesystem::path&)>& write);

}  // namespace ryan
