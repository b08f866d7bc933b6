// The entries of libryan_oiio.so (src/io/oiio_module.h has their contracts), one file each.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "io/oiio_module.h"

namespace ryan::io::oiio {

// Copies `message` into `error` (truncated, NUL-terminated) and returns 1: every entry's
// failure.
int fail(const std::string& message, char* error, std::size_t errorSize);

int writePng(const char* file, int width, int height, int channels, const std::uint8_t* pixels,
             const char* software, char* error, std::size_t errorSize);

int displayView(const char* configYaml, const char* from, const char* display, const char* view,
                float* rgb, std::size_t pixels, char* error, std::size_t errorSize);

int textureCreate(const OiioTextureImage* images, std::size_t count, void** system, char* error,
                  std::size_t errorSize);
int textureLookup(void* system, const OiioTextureQuery* queries, std::size_t count, float* rgba,
                  char* error, std::size_t errorSize);
void textureDestroy(void* system);

}  // namespace ryan::io::oiio
