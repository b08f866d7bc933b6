// Filtered texture lookups (docs/rendering-model.md "Textures"): OpenImageIO's TextureSystem
// over the scene's decoded images, through the module of io/oiio_module.h so that a process
// that shades no texture never loads OpenImageIO. An image is MIP-mapped the first time a
// lookup reads it and a lookup filters over a footprint in texture space (the ray
// differentials of a camera ray), so a minified texture averages instead of aliasing; the
// library caches the tiles and their levels.
#pragma once

#include <ryan/scene.h>

#include <glm/glm.hpp>

#include <mutex>
#include <span>
#include <string>

namespace ryan::io {

class TextureLookup {
 public:
  // One lookup: texture coordinates (0, 0) at the image's top-left corner, their change
  // per pixel step in x and y (0: a point, the finest level's filter), and the sampler.
  struct Query {
    int image = -1;     // index into the images given
    bool srgb = false;  // decode RGB from sRGB to linear before filtering (alpha stays)
    Wrap wrapS = Wrap::Repeat, wrapT = Wrap::Repeat;
    bool nearest = false;  // Filter::Nearest: the closest texel of a level
    glm::vec2 st{0.0f}, dstdx{0.0f}, dstdy{0.0f};
  };

  // The images (RGBA8, Scene::images) are read by reference when a lookup first needs them:
  // they must outlive this object. Loads nothing: the module is loaded by prepare().
  explicit TextureLookup(std::span<const Image> images);
  ~TextureLookup();
  TextureLookup(const TextureLookup&) = delete;
  TextureLookup& operator=(const TextureLookup&) = delete;

  // Loads the OpenImageIO module and makes the texture system, once; a lookup calls it
  // itself, a renderer before its threads start, so that a missing module is one error
  // (std::runtime_error naming the paths tried) before any ray. Thread-safe.
  void prepare() const;

  // The filtered RGBA of each query ((1, 1, 1, 1) for an image index out of range or an
  // unusable image), in one call into the module. rgba.size() >= queries.size().
  // Thread-safe; throws as prepare().
  void lookup(std::span<const Query> queries, std::span<glm::vec4> rgba) const;
  glm::vec4 lookup(const Query& q) const;

 private:
  std::span<const Image> images_;
  mutable std::once_flag once_;
  mutable void* system_ = nullptr;  // the module's, made by prepare()
  mutable std::string failure_;     // why prepare() could not make it
};

}  // namespace ryan::io
