// Writing frames: EXR through OpenEXR, PNG through OpenImageIO (loaded only when a PNG is
// written: src/io/oiio_module.h). Every write goes to a temporary file in the same folder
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

// The camera a frame was rendered with, in the renderer's (OpenGL) conventions, and what the
// EXR header says about the frame. writeExr converts the camera to OpenEXR's conventions.
struct FrameMetadata {
  glm::mat4 view{1.0f};         // C: world -> eye, right-handed, the camera looks down -z
  glm::mat4 worldToClip{1.0f};  // M C: world -> clip; x, y in [-1, 1] (y up) after the divide
  double fps = 24.0;            // the shot's frames.fps (EXR framesPerSecond)
  std::string shot;
  int frame = 0;
  // The weights view's legend (docs/output.md): the `ryanrender:weightLegend` attribute's
  // JSON; empty: none.
  std::string weightLegend;
};

// Linear half RGBA plus the AOV channels asked for, every AOV named `pass.channel` so that
// compositors (Blender, Nuke) see it as a pass (docs/output.md has the table): Z (float),
// N.X N.Y N.Z, albedo.R/G/B, id.V (UINT), weight_<LACKEY>.V per Film::weightNames (float,
// the name sanitised to [A-Za-z0-9_]), displacement.V (float). The header carries the
// OpenEXR standard camera attributes (worldToCamera, worldToNDC), framesPerSecond and the
// Rec.709 chromaticities, Cryptomatte's manifests and, with id.V, the OpenEXR idManifest of
// the object names. Throws RenderError naming the file on failure.
void writeExr(const std::filesystem::path& file, const Film& film, const std::vector<Aov>& aovs,
              const FrameMetadata& meta);

// 8-bit sRGB through the view transform `view` (Standard: sRGB). Opaque RGB by default: the
// film's RGB already has the background composited in. `keepAlpha` (render.png_alpha) writes
// RGBA with straight (not premultiplied) alpha. Throws RenderError on failure.
void writePng(const std::filesystem::path& file, const Film& film, bool keepAlpha,
              ViewTransform view = ViewTransform::Standard);

// Writes `write(tempPath)` then renames the temporary file onto `file`, holding an flock on the
// temporary meanwhile. Removes the temporary on failure. Shared by every writer.
void writeAtomically(const std::filesystem::path& file,
                     const std::function<void(const std::filesystem::path&)>& write);

// `temp` (a `.NAME.tmp-PID-RANDOM` file) is a temporary no live process is writing: its
// writer locks it until the rename (writeAtomically), so an unlocked one older than a few
// seconds was left by a process killed mid-write.
bool isStaleTemporary(const std::filesystem::path& temp);

}  // namespace ryan
