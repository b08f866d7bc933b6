// OpenImageIO reads an integer channel into floats normalised to [0, 1] (the value divided by
// the type's maximum). The renderer's one UINT channel, id.V, holds ids (docs/output.md: the
// idManifest's "id" encoding needs UINT), so the tests that read a frame as floats turn such
// channels back into the integers stored, as Blender and OpenEXR's own float read give them.
#pragma once

#include <OpenImageIO/imagebuf.h>

#include <cmath>
#include <cstddef>

namespace ryan::test {

// `pixels`: count pixels of `native.nchannels` floats, read from a file whose channel formats
// `native` gives (ImageInput::spec(), ImageBuf::nativespec()).
inline void uintChannelsAsValues(const OIIO::ImageSpec& native, float* pixels, std::size_t count) {
  const int nc = native.nchannels;
  for (int c = 0; c < nc; ++c) {
    if (native.channelformat(c) != OIIO::TypeDesc::UINT) continue;
    for (std::size_t i = 0; i < count; ++i) {
      float& v = pixels[i * std::size_t(nc) + std::size_t(c)];
      v = float(std::round(double(v) * 4294967295.0));
    }
  }
}

// The same for an ImageBuf read as float.
inline void uintChannelsAsValues(OIIO::ImageBuf& image) {
  const OIIO::ImageSpec& native = image.nativespec();
  for (int c = 0; c < native.nchannels; ++c) {
    if (native.channelformat(c) != OIIO::TypeDesc::UINT) continue;
    for (OIIO::ImageBuf::Iterator<float> it(image); !it.done(); ++it)
      it[c] = float(std::round(double(it[c]) * 4294967295.0));
  }
}

}  // namespace ryan::test
