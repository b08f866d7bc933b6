// Filtered texture lookups through OpenImageIO's TextureSystem (docs/rendering-model.md
// "Textures"): the scene's decoded images are handed to the library as in-memory images,
// MIP-mapped on first use, and a lookup filters over a footprint in texture space (ray
// differentials or the pixel spread), so a minified texture averages instead of aliasing.
// The library caches the tiles and their MIP levels. Only src/io/ calls OpenImageIO.
#pragma once

#include <ryan/scene.h>

#include <glm/glm.hpp>

#include <memory>
#include <span>

namespace ryan::io {

class TextureLookup {
 public:
  // One lookup: texture coordinates (0, 0) at the image's top-left corner, their change
  // per pixel step in x and y (0: a point, the magnification filter), and the sampler.
  struct Query {
    int image = -1;     // index into the images given
    bool srgb = false;  // decode RGB from sRGB to linear before filtering (alpha stays)
    Wrap wrapS = Wrap::Repeat, wrapT = Wrap::Repeat;
    bool nearest = false;  // Filter::Nearest: the closest texel of a level
    glm::vec2 st{0.0f}, dstdx{0.0f}, dstdy{0.0f};
  };

  // The images (RGBA8, Scene::images) are read by reference when a lookup first needs them:
  // they must outlive this object.
  explicit TextureLookup(std::span<const Image> images);
  ~TextureLookup();
  TextureLookup(const TextureLookup&) = delete;
  TextureLookup& operator=(const TextureLookup&) = delete;

  // The filtered RGBA; (1, 1, 1, 1) for an image index out of range or an empty image.
  // Thread-safe.
  glm::vec4 lookup(const Query& q) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ryan::io
