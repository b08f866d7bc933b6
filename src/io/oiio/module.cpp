// libryan_oiio.so: the OpenImageIO and OpenColorIO calls of the renderer, behind the C table
// of src/io/oiio_module.h so that only a process that needs them loads them (docs/rendering.md
// "Start-up"). Only the files of this folder and the tests include OpenImageIO or OpenColorIO.
#include "io/oiio/module.h"

#include "io/oiio_module.h"

#include <algorithm>
#include <cstring>

namespace ryan::io::oiio {

int fail(const std::string& message, char* error, std::size_t errorSize) {
  if (error && errorSize > 0) {
    const std::size_t n = std::min(message.size(), errorSize - 1);
    std::memcpy(error, message.data(), n);
    error[n] = '\0';
  }
  return 1;
}

}  // namespace ryan::io::oiio

extern "C" __attribute__((visibility("default"))) const ryan::io::OiioModule* ryan_oiio_module() {
  namespace m = ryan::io::oiio;
  static const ryan::io::OiioModule table = {ryan::io::kOiioModuleAbi, &m::writePng,
                                             &m::displayView,          &m::textureCreate,
                                             &m::textureLookup,        &m::textureDestroy};
  return &table;
}
