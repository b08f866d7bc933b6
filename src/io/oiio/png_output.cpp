// The PNG preview through OpenImageIO's PNG plugin (module.h).
#include "io/oiio/module.h"

#include <OpenImageIO/imageio.h>

#include <exception>

namespace ryan::io::oiio {

// Named explicitly: the caller's temporary name has another extension.
int writePng(const char* file, int width, int height, int channels, const std::uint8_t* pixels,
             const char* software, char* error, std::size_t errorSize) {
  try {
    if (channels != 3 && channels != 4) return fail("a PNG has 3 or 4 channels", error, errorSize);
    OIIO::ImageSpec spec(width, height, channels, OIIO::TypeDesc::UINT8);
    spec.alpha_channel = channels == 4 ? 3 : -1;
    spec.attribute("oiio:ColorSpace", "sRGB");
    // The pixels are already straight-alpha: stop OIIO from un-premultiplying them again.
    if (channels == 4) spec.attribute("oiio:UnassociatedAlpha", 1);
    spec.attribute("Software", software);
    auto out = OIIO::ImageOutput::create("png");
    if (!out) return fail(OIIO::geterror(), error, errorSize);
    if (!out->open(file, spec)) return fail(out->geterror(), error, errorSize);
    if (!out->write_image(OIIO::TypeDesc::UINT8, pixels)) {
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

}  // namespace ryan::io::oiio
