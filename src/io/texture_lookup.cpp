// The scene's images as in-memory OpenImageIO images: a custom ImageInput serves the RGBA8
// pixels (decoded to linear float first for sRGB slots, so that filtering blends linear
// values), the ImageCache MIP-maps them on demand ("automip") and the TextureSystem filters
// (anisotropic, over the footprint of the query).
#include "io/texture_lookup.h"

#include <ryan/srgb.h>

#include <OpenImageIO/imagecache.h>
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/texture.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstring>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace ryan::io {

namespace {

namespace OIIO = OIIO_NAMESPACE;

// The decoding of the 256 8-bit codes (ryan/srgb.h).
const std::array<float, 256> kSrgbToLinear = [] {
  std::array<float, 256> lut{};
  for (int i = 0; i < 256; ++i) lut[std::size_t(i)] = srgbToLinear(float(i) / 255.0f);
  return lut;
}();

// What a registered name serves. ImageInput::Creator is a plain function, so ImageInput::open
// finds its pixels by name here.
struct Source {
  const Image* image = nullptr;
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
    const Image& img = *source_.image;
    m_spec = OIIO::ImageSpec(img.width, img.height, 4,
                             source_.srgb ? OIIO::TypeDesc::FLOAT : OIIO::TypeDesc::UINT8);
    m_spec.alpha_channel = 3;
    spec = m_spec;
    return true;
  }
  bool close() override { return true; }
  bool read_native_scanline(int subimage, int miplevel, int y, int /*z*/, void* data) override {
    if (subimage != 0 || miplevel != 0 || y < 0 || y >= source_.image->height) return false;
    const Image& img = *source_.image;
    const std::uint8_t* row = img.rgba.data() + std::size_t(y) * std::size_t(img.width) * 4;
    if (!source_.srgb) {
      std::memcpy(data, row, std::size_t(img.width) * 4);
      return true;
    }
    auto* out = static_cast<float*>(data);
    for (int i = 0; i < img.width * 4; ++i)
      out[i] = (i % 4 == 3) ? float(row[i]) / 255.0f : kSrgbToLinear[row[i]];
    return true;
  }

 private:
  Source source_;
};

OIIO::ImageInput* createMemoryInput() { return new MemoryInput; }

OIIO::TextureOpt::Wrap wrapOf(Wrap w) {
  switch (w) {
    case Wrap::ClampToEdge:
      return OIIO::TextureOpt::WrapClamp;
    case Wrap::MirroredRepeat:
      return OIIO::TextureOpt::WrapMirror;
    case Wrap::Repeat:
    default:
      return OIIO::TextureOpt::WrapPeriodic;
  }
}

bool usable(const Image& img) {
  return img.width > 0 && img.height > 0 &&
         img.rgba.size() >= std::size_t(img.width) * std::size_t(img.height) * 4;
}

}  // namespace

struct TextureLookup::Impl {
  std::span<const Image> images;
  OIIO::ImageCache* cache = nullptr;
  OIIO::TextureSystem* ts = nullptr;
  std::vector<std::string> names;  // per image and decoding: 2 i + srgb
  std::vector<OIIO::TextureSystem::TextureHandle*> handles;

  ~Impl() {
    if (ts) OIIO::TextureSystem::destroy(ts);
    if (cache) OIIO::ImageCache::destroy(cache);
    const std::lock_guard<std::mutex> lock(registryMutex);
    for (const std::string& n : names) registry().erase(n);
  }
};

TextureLookup::TextureLookup(std::span<const Image> images) : impl_(std::make_unique<Impl>()) {
  static std::atomic<unsigned> instances{0};
  const unsigned id = instances++;
  Impl& im = *impl_;
  im.images = images;
  // A private cache (not the process-wide one): its images are this lookup's.
  im.cache = OIIO::ImageCache::create(false);
  im.ts = OIIO::TextureSystem::create(false, im.cache);
  im.ts->attribute("automip", 1);
  im.ts->attribute("autotile", 64);
  im.ts->attribute("max_memory_MB", 512.0f);
  for (std::size_t i = 0; i < images.size(); ++i)
    for (int srgb = 0; srgb < 2; ++srgb) {
      const std::string name = "ryan-texture:" + std::to_string(id) + ":" + std::to_string(i) +
                               (srgb ? ":srgb" : ":linear");
      {
        const std::lock_guard<std::mutex> lock(registryMutex);
        registry()[name] = Source{&images[i], srgb != 0};
      }
      im.names.push_back(name);
      OIIO::TextureSystem::TextureHandle* h = nullptr;
      if (usable(images[i]) && im.cache->add_file(OIIO::ustring(name), createMemoryInput))
        h = im.ts->get_texture_handle(OIIO::ustring(name));
      im.handles.push_back(h);
    }
}

TextureLookup::~TextureLookup() = default;

glm::vec4 TextureLookup::lookup(const Query& q) const {
  const Impl& im = *impl_;
  if (q.image < 0 || std::size_t(q.image) >= im.images.size()) return glm::vec4(1.0f);
  OIIO::TextureSystem::TextureHandle* h = im.handles[std::size_t(q.image) * 2 + (q.srgb ? 1 : 0)];
  if (!h) return glm::vec4(1.0f);
  OIIO::TextureOpt opt;
  opt.swrap = wrapOf(q.wrapS);
  opt.twrap = wrapOf(q.wrapT);
  opt.interpmode = q.nearest ? OIIO::TextureOpt::InterpClosest : OIIO::TextureOpt::InterpBilinear;
  opt.mipmode = OIIO::TextureOpt::MipModeAniso;
  float rgba[4] = {1.0f, 1.0f, 1.0f, 1.0f};
  if (!im.ts->texture(h, nullptr, opt, q.st.x, q.st.y, q.dstdx.x, q.dstdx.y, q.dstdy.x, q.dstdy.y,
                      4, rgba))
    return glm::vec4(1.0f);
  return {rgba[0], rgba[1], rgba[2], rgba[3]};
}

}  // namespace ryan::io
