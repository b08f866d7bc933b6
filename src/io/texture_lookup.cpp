// The TextureSystem's entries of the OpenImageIO module (io/oiio_module.h), over
// Scene::images; the filtering itself is in src/io/oiio/texture_system.cpp.
#include "io/texture_lookup.h"

#include "io/oiio_module.h"

#include <algorithm>
#include <array>
#include <stdexcept>
#include <vector>

namespace ryan::io {

namespace {

int wrapOf(Wrap w) {
  switch (w) {
    case Wrap::ClampToEdge:
      return kOiioWrapClamp;
    case Wrap::MirroredRepeat:
      return kOiioWrapMirror;
    case Wrap::Repeat:
    default:
      return kOiioWrapRepeat;
  }
}

OiioTextureQuery toModule(const TextureLookup::Query& q) {
  OiioTextureQuery m{};
  m.image = q.image;
  m.flags = (q.srgb ? kOiioTextureSrgb : 0u) | (q.nearest ? kOiioTextureNearest : 0u);
  m.wrapS = wrapOf(q.wrapS);
  m.wrapT = wrapOf(q.wrapT);
  m.s = q.st.x, m.t = q.st.y;
  m.dsdx = q.dstdx.x, m.dtdx = q.dstdx.y;
  m.dsdy = q.dstdy.x, m.dtdy = q.dstdy.y;
  return m;
}

}  // namespace

TextureLookup::TextureLookup(std::span<const Image> images) : images_(images) {}

TextureLookup::~TextureLookup() {
  if (system_) oiioModule().textureDestroy(system_);
}

void TextureLookup::prepare() const {
  std::call_once(once_, [this] {
    try {
      std::vector<OiioTextureImage> images;
      images.reserve(images_.size());
      for (const Image& img : images_)
        images.push_back({img.rgba.data(), img.rgba.size(), img.width, img.height, 4});
      void* system = nullptr;
      callOiio([&](const OiioModule& m, char* error, std::size_t size) {
        return m.textureCreate(images.data(), images.size(), &system, error, size);
      });
      system_ = system;
    } catch (const std::exception& e) {
      failure_ = e.what();
    }
  });
  if (!system_) throw std::runtime_error(failure_);
}

void TextureLookup::lookup(std::span<const Query> queries, std::span<glm::vec4> rgba) const {
  prepare();
  // Converted in chunks on the stack: a call is a packet's or a hit's lookups.
  constexpr std::size_t kChunk = 64;
  std::array<OiioTextureQuery, kChunk> chunk;
  for (std::size_t start = 0; start < queries.size(); start += kChunk) {
    const std::size_t n = std::min(kChunk, queries.size() - start);
    for (std::size_t i = 0; i < n; ++i) chunk[i] = toModule(queries[start + i]);
    static_assert(sizeof(glm::vec4) == 4 * sizeof(float));
    callOiio([&](const OiioModule& m, char* error, std::size_t size) {
      return m.textureLookup(system_, chunk.data(), n, &rgba[start].x, error, size);
    });
  }
}

glm::vec4 TextureLookup::lookup(const Query& q) const {
  glm::vec4 rgba(1.0f);
  lookup(std::span<const Query>(&q, 1), std::span<glm::vec4>(&rgba, 1));
  return rgba;
}

}  // namespace ryan::io
