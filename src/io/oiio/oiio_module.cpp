// libryan_oiio.so: the OpenImageIO calls of the renderer, behind a C interface so that only a
// process that needs them loads OpenImageIO (src/io/oiio_module.h, docs/rendering.md
// "Start-up"). Only this file and the tests include OpenImageIO.
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>

namespace {

int fail(const std::string& message, char* error, std::size_t errorSize) {
  if (error && errorSize > 0) {
    const std::size_t n = std::min(message.size(), errorSize - 1);
    std::memcpy(error, message.data(), n);
    error[n] = '\0';
  }
  return 1;
}

}  // namespace

// An sRGB PNG of straight-alpha RGBA8 pixels, written with OpenImageIO's PNG plugin (named
// explicitly: the caller's temporary name has another extension).
extern "C" __attribute__((visibility("default"))) int ryan_oiio_write_png(
    const char* file, int width, int height, const std::uint8_t* rgba, const char* software,
    char* error, std::size_t errorSize) {
  try {
    OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::UINT8);
    spec.alpha_channel = 3;
    spec.attribute("oiio:ColorSpace", "sRGB");
    // The pixels are already straight-alpha: stop OIIO from un-premultiplying them again.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    spec.attribute("Software", software);
    auto out = OIIO::ImageOutput::create("png");
    if (!out) return fail(OIIO::geterror(), error, errorSize);
    if (!out->open(file, spec)) return fail(out->geterror(), error, errorSize);
    if (!out->write_image(OIIO::TypeDesc::UINT8, rgba)) {
      const std::string message = out->geterror();
      out->close();
      return fail(message, error, errorSize);
    }
    if (!out->close()) return fail(out->geterror(), error, errorSize);
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what(), error, errorSize);
  }
}
