// OpenImageIO and OpenColorIO behind a module loaded on first use (docs/rendering.md
// "Start-up"). Debian's libOpenImageIO pulls in some 260 shared libraries whose relocation
// costs every process about 0.3 s before main(), so the renderer links neither: src/io/oiio/
// is built as a module (libryan_oiio.so) with a C interface, and dlopen()ed only by a frame
// that calls one of its entries (a PNG preview, the Filmic view, a textured material). EXR goes
// through OpenEXR's own API (exr_output.cpp), which costs a few milliseconds.
//
// The interface is one table of entry points, versioned as a whole: a new entry is a new
// field at the end and a new kOiioModuleAbi, so a binary never calls into a module built
// from other sources.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>

namespace ryan::io {

extern "C" {

// One image for the TextureSystem: width x height texels of `channels` (1 to 4; 2 and 4 end
// with alpha) 8-bit values, rows from the top. Read in place, never copied: the pixels must
// outlive the texture system made over them.
struct OiioTextureImage {
  const std::uint8_t* pixels;
  std::size_t size;  // bytes at `pixels`, at least width * height * channels
  int width, height, channels;
};

enum OiioTextureFlags : unsigned {
  kOiioTextureSrgb = 1,     // decode colour (not alpha) from sRGB to linear before filtering
  kOiioTextureNearest = 2,  // the closest texel of a MIP level instead of bilinear
};
enum OiioTextureWrap : int { kOiioWrapRepeat = 0, kOiioWrapClamp = 1, kOiioWrapMirror = 2 };

// One filtered lookup: texture coordinates (s, t) with (0, 0) at the image's top-left
// corner, and their change per pixel step in x and y (all 0: a point, the finest level).
struct OiioTextureQuery {
  int image;         // index into the images given to textureCreate
  unsigned flags;    // OiioTextureFlags
  int wrapS, wrapT;  // OiioTextureWrap
  float s, t, dsdx, dtdx, dsdy, dtdy;
};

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

  // ABI 2, OpenImageIO's TextureSystem over in-memory images (docs/rendering-model.md
  // "Textures"): MIP-mapped on first use, cached, filtered over each query's footprint.
  // textureCreate makes a system over `count` images in *system (opaque, for the two calls
  // below and freed by textureDestroy); it reads no pixel yet.
  int (*textureCreate)(const OiioTextureImage* images, std::size_t count, void** system,
                       char* error, std::size_t errorSize);
  // `count` queries, filling 4 floats (linear RGBA) each into `rgba`: the lanes of a packet
  // or the texture slots of a hit in one call. An image index out of range or an unusable
  // image reads (1, 1, 1, 1). Thread-safe.
  int (*textureLookup)(void* system, const OiioTextureQuery* queries, std::size_t count,
                       float* rgba, char* error, std::size_t errorSize);
  void (*textureDestroy)(void* system);
};

using OiioModuleEntry = const OiioModule* (*)();
}

inline constexpr const char* kOiioModuleSymbol = "ryan_oiio_module";
inline constexpr int kOiioModuleAbi = 2;

// The module's table, loading the module on the first call (thread-safe). The module is
// looked for beside an installed binary (<bin>/../lib/ryanrender/), then where the build
// tree built it; with RYAN_OIIO_MODULE set, at that path only (a relocated install, and the
// tests of a missing module). Throws std::runtime_error naming every path tried when it cannot
// load.
const OiioModule& oiioModule();

// Runs one entry: throws std::runtime_error with its message when it returns non-zero.
template <class Call>
void callOiio(Call&& call) {
  char error[1024] = "";
  if (call(oiioModule(), error, sizeof error) != 0) throw std::runtime_error(error);
}

}  // namespace ryan::io
