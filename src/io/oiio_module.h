// OpenImageIO and OpenColorIO behind a module loaded on first use (docs/rendering.md
// "Start-up"). Debian's libOpenImageIO pulls in some 260 shared libraries whose relocation
// costs every process about 0.3 s before main(), so the renderer links neither: src/io/oiio/
// is built as a module (libryan_oiio.so) with a C interface, and dlopen()ed only by a frame
// that calls one of its entries (a PNG preview, the Filmic view). EXR goes through OpenEXR's
// own API (exr_output.cpp), which costs a few milliseconds.
//
// The interface is one table of entry points, versioned as a whole: a new entry (e.g.
// texture lookup through OIIO's TextureSystem) is a new field at the end and a new
// kOiioModuleAbi, so a binary never calls into a module built from other sources.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>

namespace ryan::io {

extern "C" {

// Every entry returns 0 on success, else writes a message (NUL-terminated, truncated to
// errorSize) into `error` and returns non-zero. None throws.
struct OiioModule {
  int abi;  // kOiioModuleAbi of the sources the module was built from

  // An 8-bit PNG of `channels` (3: RGB, 4: RGBA with straight alpha) interleaved, already
  // display-encoded pixels, tagged sRGB, with a Software attribute.
  int (*writePng)(const char* file, int width, int height, int channels, const std::uint8_t* pixels,
                  const char* software, char* error, std::size_t errorSize);

  // OpenColorIO: `pixels` RGB float triplets, in place, from colour space `from` to the
  // display `display` and view `view` of the config given as YAML text. The processor is
  // made once per (config, from, display, view) and kept.
  int (*displayView)(const char* configYaml, const char* from, const char* display,
                     const char* view, float* rgb, std::size_t pixels, char* error,
                     std::size_t errorSize);
};

using OiioModuleEntry = const OiioModule* (*)();
}

inline constexpr const char* kOiioModuleSymbol = "ryan_oiio_module";
inline constexpr int kOiioModuleAbi = 1;

// The module's table, loading the module on the first call (thread-safe). The module is
// looked for beside an installed binary (<bin>/../lib/ryanrender/), then where the build
// tree built it. Throws std::runtime_error naming every path tried when it cannot load.
const OiioModule& oiioModule();

// Runs one entry: throws std::runtime_error with its message when it returns non-zero.
template <class Call>
void callOiio(Call&& call) {
  char error[1024] = "";
  if (call(oiioModule(), error, sizeof error) != 0) throw std::runtime_error(error);
}

}  // namespace ryan::io
