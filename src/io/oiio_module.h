// OpenImageIO behind a module loaded on first use (docs/rendering.md "Start-up"). Debian's
// libOpenImageIO pulls in some 260 shared libraries whose relocation cost every process
// about 0.3 s before main(), so the renderer does not link it: src/io/oiio/ is built as a
// module (libryan_oiio.so) with a C interface, and dlopen()ed only by a frame that writes a
// format OpenImageIO writes for us (PNG). EXR goes through OpenEXR's own API (image_io.cpp).
#pragma once

#include <cstddef>
#include <cstdint>

namespace ryan::io {

// The module's C interface (src/io/oiio/oiio_module.cpp). Returns 0 on success, else writes
// a message (NUL-terminated, truncated to errorSize) and returns non-zero.
extern "C" {
using OiioWritePngFn = int (*)(const char* file, int width, int height, const std::uint8_t* rgba,
                               const char* software, char* error, std::size_t errorSize);
}
inline constexpr const char* kOiioWritePngSymbol = "ryan_oiio_write_png";

// The module's writer, loading the module on the first call (thread-safe). The module is
// looked for beside an installed binary (<bin>/../lib/ryanrender/), then where the build
// tree built it. Throws std::runtime_error naming every path tried when it cannot load.
OiioWritePngFn oiioWritePng();

}  // namespace ryan::io
