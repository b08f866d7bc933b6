// OpenImageIO's TextureSystem over the scene's in-memory images (module.h; the contracts in
// src/io/oiio_module.h). A custom ImageInput serves each image's 8-bit texels, decoded to
// linear float first when the query asks for sRGB, so that filtering blends linear values
// (glTF 2.0 §3.8.4: base colour and emission are sRGB-encoded). The ImageCache MIP-maps an
// image the first time a lookup needs it ("automip") and keeps its tiles; the TextureSystem
// filters over the query's footprint (anisotropic, as OIIO's MipModeAniso).
#include "io/oiio/module.h"

#include "io/oiio_module.h"

#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace ryan::io::oiio {

namespace {

// sRGB's decoding (IEC 61966-2-1) of the 256 8-bit codes.
const std::array<float, 256> kSrgbToLinear = [] {
  std::array<float, 256> lut{};
  for (int i = 0; i < 256; ++i) {
    const float c = float(i) / 255.0f;
    lut[std::size_t(i)] = c <= 0.04045f ? c / 12.92f : std::pow((c + 0.055f) / 1.055f, 2.4f);
  }
  return lut;
}();

int alphaChannel(int channels) { return channels == 2 || channels == 4 ? channels - 1 : -1; }

// What a registered name serves. ImageInput::Creator is a plain function, so
// MemoryInput::open finds its pixels by name here.
struct Source {
  OiioTextureImage image{};
  bool srgb = false;
};
std::mutex registryMutex;
std::map<std::string, Source>& registry() {
  static std::map<std::string, Source> r;
  return r;
}

class MemoryInput final : public OIIO::ImageInput {
 public:
  const char* format_name() const override { return "ryan-memory"; }
  bool open(const std::string& name, OIIO::ImageSpec& spec) override {
    {
      const std::lock_guard<std::mutex> lock(registryMutex);
      const auto it = registry().find(name);
      if (it == registry().end()) return false;
      source_ = it->second;
    }
    const OiioTextureImage& img = source_.image;
    m_spec = OIIO::ImageSpec(img.width, img.height, img.channels,
                             source_.srgb ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    m_spec.alpha_channel = alphaChannel(img.channels);
    spec = m_spec;
    return true;
  }
  bool close() override { return true; }
  bool read_native_scanline(int subimage, int miplevel, int y, int /*z*/, void* data) override {
    const OiioTextureImage& img = source_.image;
    if (subimage != 0 || miplevel != 0 || y < 0 || y >= img.height) return false;
    const std::size_t n = std::size_t(img.width) * std::size_t(img.channels);
    const std::uint8_t* row = img.pixels + std::size_t(y) * n;
    if (!source_.srgb) {
      std::memcpy(data, row, n);
      return true;
    }
    const int alpha = alphaChannel(img.channels);
    auto* out = static_cast<float*>(data);
    for (std::size_t i = 0; i < n; ++i)
      out[i] = int(i % std::size_t(img.channels)) == alpha ? float(row[i]) / 255.0f
                                                           : kSrgbToLinear[row[i]];
    return true;
  }

 private:
  Source source_;
};

OIIO::ImageInput* createMemoryInput() { return new MemoryInput; }

OIIO::TextureOpt::Wrap wrapOf(int w) {
  switch (w) {
    case kOiioWrapClamp:
      return OIIO::TextureOpt::WrapClamp;
    case kOiioWrapMirror:
      return OIIO::TextureOpt::WrapMirror;
    default:
      return OIIO::TextureOpt::WrapPeriodic;
  }
}

bool usable(const OiioTextureImage& img) {
  return img.pixels && img.width > 0 && img.height > 0 && img.channels >= 1 && img.channels <= 4 &&
         img.size / std::size_t(img.channels) / std::size_t(img.width) >= std::size_t(img.height);
}

// One texture system and image cache for the process, made on first use and never destroyed:
// Debian's OpenImageIO 2.4 frees a TextureSystem through the wrong type in
// TextureSystem::destroy (AddressSanitizer: new-delete-type-mismatch inside the library), and
// one cache keeps the memory bound (max_memory_MB) however many scenes a process renders.
OIIO::TextureSystem& textureSystem() {
  static OIIO::TextureSystem* const ts = [] {
    OIIO::ImageCache* cache = OIIO::ImageCache::create(false);  // ours, not the shared one
    OIIO::TextureSystem* t = OIIO::TextureSystem::create(false, cache);
    t->attribute("automip", 1);
    t->attribute("autotile", 64);
    t->attribute("max_memory_MB", 512.0f);
    return t;
  }();
  return *ts;
}

// A system's images, each registered twice (linear and sRGB-decoded): handles[2 i + srgb].
// Destroying it drops its images from the cache and the registry.
struct System {
  std::vector<OiioTextureImage> images;
  OIIO::TextureSystem* ts = nullptr;
  std::vector<std::string> names;
  std::vector<OIIO::TextureSystem::TextureHandle*> handles;

  ~System() {
    for (const std::string& n : names) ts->imagecache()->invalidate(OIIO::ustring(n));
    const std::lock_guard<std::mutex> lock(registryMutex);
    for (const std::string& n : names) registry().erase(n);
  }
};

// The filtered texel of `q` (4 floats: a grey image repeats its value, a missing alpha is 1).
void lookupOne(const System& sys, OIIO::TextureSystem::Perthread* thread, const OiioTextureQuery& q,
               float* rgba) {
  rgba[0] = rgba[1] = rgba[2] = rgba[3] = 1.0f;
  if (q.image < 0 || std::size_t(q.image) >= sys.images.size()) return;
  OIIO::TextureSystem::TextureHandle* h =
      sys.handles[std::size_t(q.image) * 2 + ((q.flags & kOiioTextureSrgb) ? 1 : 0)];
  if (!h) return;
  const int channels = sys.images[std::size_t(q.image)].channels;
  OIIO::TextureOpt opt;
  opt.swrap = wrapOf(q.wrapS);
  opt.twrap = wrapOf(q.wrapT);
  opt.interpmode = (q.flags & kOiioTextureNearest) ? OIIO::TextureOpt::InterpClosest
                                                   : OIIO::TextureOpt::InterpBilinear;
  opt.mipmode = OIIO::TextureOpt::MipModeAniso;
  float texel[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  if (!sys.ts->texture(h, thread, opt, q.s, q.t, q.dsdx, q.dtdx, q.dsdy, q.dtdy, channels, texel))
    return;
  if (channels <= 2) {
    rgba[0] = rgba[1] = rgba[2] = texel[0];
    if (channels == 2) rgba[3] = texel[1];
  } else {
    for (int c = 0; c < channels; ++c) rgba[c] = texel[c];
  }
}

}  // namespace

int textureCreate(const OiioTextureImage* images, std::size_t count, void** system, char* error,
                  std::size_t errorSize) {
  try {
    static std::atomic<unsigned> instances{0};
    const unsigned id = instances++;
    auto sys = std::make_unique<System>();
    sys->images.assign(images, images + count);
    sys->ts = &textureSystem();
    for (std::size_t i = 0; i < count; ++i)
      for (int srgb = 0; srgb < 2; ++srgb) {
        const std::string name = "ryan-texture:" + std::to_string(id) + ":" + std::to_string(i) +
                                 (srgb ? ":srgb" : ":linear");
        {
          const std::lock_guard<std::mutex> lock(registryMutex);
          registry()[name] = Source{images[i], srgb != 0};
        }
        sys->names.push_back(name);
        OIIO::TextureSystem::TextureHandle* h = nullptr;
        if (usable(images[i]) &&
            sys->ts->imagecache()->add_file(OIIO::ustring(name), createMemoryInput))
          h = sys->ts->get_texture_handle(OIIO::ustring(name));
        sys->handles.push_back(h);
      }
    *system = sys.release();
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what(), error, errorSize);
  }
}

int textureLookup(void* system, const OiioTextureQuery* queries, std::size_t count, float* rgba,
                  char* error, std::size_t errorSize) {
  try {
    const System& sys = *static_cast<const System*>(system);
    OIIO::TextureSystem::Perthread* thread = sys.ts->get_perthread_info();
    for (std::size_t i = 0; i < count; ++i) lookupOne(sys, thread, queries[i], rgba + 4 * i);
    return 0;
  } catch (const std::exception& e) {
    return fail(e.what(), error, errorSize);
  }
}

void textureDestroy(void* system) { delete static_cast<System*>(system); }

}  // namespace ryan::io::oiio
