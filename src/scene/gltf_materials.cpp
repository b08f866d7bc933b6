// Images (PNG/JPEG, expanded to 8-bit RGBA), textures with their samplers and
// KHR_texture_transform, and metallic-roughness materials (+ KHR_materials_emissive_strength).
#include <fmt/format.h>
#include <stb_image.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "scene/geometry.h"
#include "scene/gltf_detail.h"

namespace ryan::scene_detail {

namespace {

constexpr const char* kCannotDecode = "cannot decode it (PNG and JPEG are supported)";

std::string imageLabel(const tinygltf::Image& img, std::size_t i) {
  std::string label = img.uri.empty() || tinygltf::IsDataURI(img.uri) ? img.name : img.uri;
  return label.empty() ? fmt::format("image {}", i) : fmt::format("image {} ('{}')", i, label);
}

bool pngOrJpeg(const unsigned char* p, std::size_t n) {
  static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  return (n >= 8 && std::memcmp(p, png, 8) == 0) ||
         (n >= 3 && p[0] == 0xff && p[1] == 0xd8 && p[2] == 0xff);
}

std::string mib(std::uint64_t bytes) {
  return fmt::format("{:.0f} MiB", double(bytes) / 1048576.0);
}

// Decodes the images tinygltf left to us (those in buffer views) and reports the ones that
// could not be read or decoded.
void decodeImage(GltfFile& file, std::size_t i, const std::string& label) {
  auto& img = file.model.images[i];
  if (auto f = file.images.failures.find(int(i)); f != file.images.failures.end())
    file.fail(fmt::format("{}: {}", label, f->second));
  if (img.bufferView >= 0) {
    const Bytes b = viewBytes(file, img.bufferView, label);
    const std::string failure = decodeImageBytes(img, int(i), b.data, b.size, file.images);
    if (!failure.empty()) file.fail(fmt::format("{}: {}", label, failure));
  } else if (img.image.empty()) {
    const bool attempted = file.images.attempted.count(int(i)) > 0;
    if (img.uri.empty()) file.fail(fmt::format("{}: has neither a uri nor a bufferView", label));
    file.fail(fmt::format(
        "{}: {}", label,
        attempted ? kCannotDecode
                  : fmt::format("cannot read '{}'", (file.path.parent_path() / img.uri).string())));
  }
}

}  // namespace

// stb_image (inside tinygltf) decodes whatever it recognises, in memory proportional to the
// pixel count: a 261 KB PNG can claim 16384 x 16384 pixels, 1 GiB decoded. So the header is
// read first (stbi_info reads no pixels), and only PNG and JPEG, the two formats glTF 2.0
// allows, reach the decoder.
std::string decodeImageBytes(tinygltf::Image& image, int index, const unsigned char* bytes,
                             std::size_t size, ImageLog& log) {
  int w = 0, h = 0, comps = 0;
  if (!bytes || size == 0 || size > std::size_t(std::numeric_limits<int>::max()) ||
      !pngOrJpeg(bytes, size) || !stbi_info_from_memory(bytes, int(size), &w, &h, &comps) ||
      w <= 0 || h <= 0)
    return kCannotDecode;
  const std::uint64_t need = std::uint64_t(w) * std::uint64_t(h) * 4u;
  if (need > log.budget || log.used > log.budget - need)
    return fmt::format(
        "{} x {} pixels take {} decoded, over the texture memory budget ({} for the file's "
        "images, {} used by the ones before; --texture-memory MIB raises it)",
        w, h, mib(need), mib(log.budget), mib(log.used));
  if (std::string why = imageStructureRefusal(bytes, size); !why.empty()) return why;
  std::string err, warn;
  if (!tinygltf::LoadImageData(&image, index, &err, &warn, 0, 0, bytes, int(size), nullptr))
    return kCannotDecode;
  log.used += need;
  return {};
}

namespace {

Image toImage(const GltfFile& file, const tinygltf::Image& img, const std::string& label) {
  Image out;
  out.name = img.uri.empty() || tinygltf::IsDataURI(img.uri) ? img.name : img.uri;
  if (out.name.empty()) out.name = label;
  out.width = img.width;
  out.height = img.height;
  const int comps = img.component;
  const int bytesPer = img.bits == 16 ? 2 : 1;
  if (img.width <= 0 || img.height <= 0 || comps < 1 || comps > 4 ||
      (img.bits != 8 && img.bits != 16))
    file.fail(
        fmt::format("{}: unsupported pixel layout ({} channels, {} bits)", label, comps, img.bits));
  const std::size_t pixels = std::size_t(img.width) * std::size_t(img.height);
  if (img.image.size() < pixels * std::size_t(comps * bytesPer))
    file.fail(fmt::format("{}: decoded data is truncated", label));
  out.rgba.resize(pixels * 4);
  for (std::size_t p = 0; p < pixels; ++p) {
    std::uint8_t v[4] = {0, 0, 0, 255};
    for (int c = 0; c < comps; ++c) {
      const std::size_t at = (p * std::size_t(comps) + std::size_t(c)) * std::size_t(bytesPer);
      if (bytesPer == 2) {
        std::uint16_t s;
        std::memcpy(&s, &img.image[at], 2);
        v[c] = std::uint8_t((std::uint32_t(s) * 255u + 32767u) / 65535u);
      } else {
        v[c] = img.image[at];
      }
    }
    if (comps <= 2) {  // grey (+ alpha)
      const std::uint8_t a = comps == 2 ? v[1] : 255;
      v[1] = v[2] = v[0];
      v[3] = a;
    }
    std::memcpy(&out.rgba[p * 4], v, 4);
  }
  return out;
}

Wrap wrapMode(int w) {
  switch (w) {
    case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
      return Wrap::ClampToEdge;
    case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
      return Wrap::MirroredRepeat;
    default:
      return Wrap::Repeat;
  }
}

Filter filterMode(int f) {
  switch (f) {
    case TINYGLTF_TEXTURE_FILTER_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
    case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
      return Filter::Nearest;
    default:
      return Filter::Linear;
  }
}

double number(const tinygltf::Value& v, double fallback) {
  return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
}

// A two-number array of the extension object `t`, else `fallback`.
glm::vec2 vec2Of(const tinygltf::Value& t, const char* key, float fallback) {
  if (!t.Has(key) || !t.Get(key).IsArray() || t.Get(key).ArrayLen() != 2)
    return glm::vec2(fallback);
  const auto& v = t.Get(key);
  return {f32(number(v.Get(0), fallback)), f32(number(v.Get(1), fallback))};
}

// KHR_texture_transform of one texture slot, when it has one.
void readTextureTransform(const GltfFile& file, const tinygltf::ExtensionMap& ext,
                          const std::string& who, TextureRef& ref) {
  auto it = ext.find("KHR_texture_transform");
  if (it == ext.end() || !it->second.IsObject()) return;
  const auto& t = it->second;
  const glm::vec2 offset = vec2Of(t, "offset", 0.0f), scale = vec2Of(t, "scale", 1.0f);
  const float rotation = t.Has("rotation") ? f32(number(t.Get("rotation"), 0.0)) : 0.0f;
  if (t.Has("texCoord") && t.Get("texCoord").IsInt())
    ref.texCoord = t.Get("texCoord").GetNumberAsInt();
  ref.transform = textureTransform(offset, rotation, scale);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      if (!std::isfinite(ref.transform[c][r]))
        file.fail(fmt::format("{}: KHR_texture_transform is not finite", who));
}

void readSampler(const GltfFile& file, int texture, int index, TextureRef& ref) {
  if (index < 0) return;
  if (std::size_t(index) >= file.model.samplers.size())
    file.fail(fmt::format("texture {}: sampler {} does not exist (the file has {})", texture, index,
                          file.model.samplers.size()));
  const auto& s = file.model.samplers[std::size_t(index)];
  ref.wrapS = wrapMode(s.wrapS);
  ref.wrapT = wrapMode(s.wrapT);
  ref.magFilter = filterMode(s.magFilter);
  ref.minFilter = filterMode(s.minFilter);
}

// One material slot's textureInfo: `info` is a tinygltf TextureInfo, NormalTextureInfo or
// OcclusionTextureInfo (index, texCoord, extensions).
template <class Info>
TextureRef textureRef(GltfFile& file, const Info& info, const std::string& who) {
  TextureRef ref;
  const int index = info.index;
  if (index < 0) return ref;
  const auto& model = file.model;
  if (std::size_t(index) >= model.textures.size())
    file.fail(fmt::format("{}: texture {} does not exist (the file has {})", who, index,
                          model.textures.size()));
  const auto& tex = model.textures[std::size_t(index)];
  if (tex.source < 0) {
    file.warnOnce(fmt::format("tex src {}", index),
                  fmt::format("texture {} has no PNG/JPEG source; ignored", index));
    return ref;
  }
  if (std::size_t(tex.source) >= model.images.size())
    file.fail(fmt::format("texture {}: image {} does not exist (the file has {})", index,
                          tex.source, model.images.size()));
  ref.image = tex.source;
  readSampler(file, index, tex.sampler, ref);
  ref.texCoord = info.texCoord;
  readTextureTransform(file, info.extensions, who, ref);
  if (ref.texCoord < 0 || ref.texCoord > 1) {
    file.warnOnce(
        "texcoord",
        fmt::format("{} uses TEXCOORD_{}; only TEXCOORD_0/1 are read, using 0", who, ref.texCoord));
    ref.texCoord = 0;
  }
  return ref;
}

AlphaMode alphaMode(const GltfFile& file, const std::string& mode, const std::string& who) {
  if (mode == "MASK") return AlphaMode::Mask;
  if (mode == "BLEND") return AlphaMode::Blend;
  if (mode != "OPAQUE") file.fail(fmt::format("{}: unknown alphaMode '{}'", who, mode));
  return AlphaMode::Opaque;
}

Material readMaterial(GltfFile& file, std::size_t i) {
  const auto& m = file.model.materials[i];
  const std::string who = fmt::format("material {} ('{}')", i, m.name);
  Material out;
  out.name = m.name;
  const auto& pbr = m.pbrMetallicRoughness;
  if (pbr.baseColorFactor.size() == 4)
    out.baseColorFactor = {f32(pbr.baseColorFactor[0]), f32(pbr.baseColorFactor[1]),
                           f32(pbr.baseColorFactor[2]), f32(pbr.baseColorFactor[3])};
  out.baseColorTexture = textureRef(file, pbr.baseColorTexture, who + " baseColor");
  out.metallicFactor = f32(pbr.metallicFactor);
  out.roughnessFactor = f32(pbr.roughnessFactor);
  out.metallicRoughnessTexture =
      textureRef(file, pbr.metallicRoughnessTexture, who + " metallicRoughness");
  out.normalTexture = textureRef(file, m.normalTexture, who + " normal");
  out.normalTexture.scale = f32(m.normalTexture.scale);
  out.occlusionTexture = textureRef(file, m.occlusionTexture, who + " occlusion");
  out.occlusionTexture.scale = f32(m.occlusionTexture.strength);
  if (m.emissiveFactor.size() == 3)
    out.emissiveFactor = {f32(m.emissiveFactor[0]), f32(m.emissiveFactor[1]),
                          f32(m.emissiveFactor[2])};
  out.emissiveTexture = textureRef(file, m.emissiveTexture, who + " emissive");
  if (auto it = m.extensions.find("KHR_materials_emissive_strength");
      it != m.extensions.end() && it->second.Has("emissiveStrength"))
    out.emissiveStrength = f32(number(it->second.Get("emissiveStrength"), 1.0));
  out.alphaMode = alphaMode(file, m.alphaMode, who);
  out.alphaCutoff = f32(m.alphaCutoff);
  out.doubleSided = m.doubleSided;
  const float values[] = {out.baseColorFactor.x,     out.baseColorFactor.y, out.baseColorFactor.z,
                          out.baseColorFactor.w,     out.metallicFactor,    out.roughnessFactor,
                          out.emissiveFactor.x,      out.emissiveFactor.y,  out.emissiveFactor.z,
                          out.emissiveStrength,      out.alphaCutoff,       out.normalTexture.scale,
                          out.occlusionTexture.scale};
  for (float v : values)
    if (!std::isfinite(v)) file.fail(fmt::format("{}: a factor is not finite", who));
  return out;
}

}  // namespace

std::vector<Image> readImages(GltfFile& file) {
  std::vector<Image> images;
  for (std::size_t i = 0; i < file.model.images.size(); ++i) {
    const std::string label = imageLabel(file.model.images[i], i);
    decodeImage(file, i, label);
    images.push_back(toImage(file, file.model.images[i], label));
  }
  return images;
}

std::vector<Material> readMaterials(GltfFile& file) {
  std::vector<Material> materials;
  for (std::size_t i = 0; i < file.model.materials.size(); ++i)
    materials.push_back(readMaterial(file, i));
  return materials;
}

}  // namespace ryan::scene_detail
