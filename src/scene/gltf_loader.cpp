// glTF 2.0 → ryan::Scene (world-space triangle meshes, materials, images, lights, cameras).
// tinygltf parses the JSON/GLB and reads buffers; every index, range and value it hands us
// is checked here again, because the file is untrusted (docs/scene-loading.md).
#include <tiny_gltf.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>

#include "ryan/animation.h"
#include "ryan/error.h"
#include "ryan/log.h"
#include "ryan/scene.h"
#include "scene/animation_detail.h"
#include "scene/geometry.h"

namespace ryan {
namespace {

using namespace scene_detail;

// Extensions whose meaning we implement; anything else in extensionsRequired is an error.
const std::set<std::string> kImplemented = {"KHR_lights_punctual", "KHR_texture_transform",
                                            "KHR_materials_emissive_strength",
                                            "EXT_mesh_gpu_instancing", "KHR_mesh_quantization"};

// More elements than this in one accessor is refused (an accessor without a buffer view
// would otherwise make us allocate whatever count the file claims).
constexpr std::size_t kMaxCount = std::size_t(1) << 28;
constexpr std::size_t kMaxZeroCount = std::size_t(1) << 24;  // no buffer view: all zeros

// double -> float without the undefined behaviour of an out-of-range conversion: values
// beyond float's range become +-inf, which the finiteness checks then report.
float f32(double d) {
  if (d > double(std::numeric_limits<float>::max())) return std::numeric_limits<float>::infinity();
  if (d < -double(std::numeric_limits<float>::max()))
    return -std::numeric_limits<float>::infinity();
  return static_cast<float>(d);  // NaN stays NaN
}

bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

std::size_t componentSize(int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;  // INT and DOUBLE are not glTF 2.0 component types
  }
}

int typeComponents(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    case TINYGLTF_TYPE_MAT4:
      return 16;  // inverse bind matrices only: vertex attributes never allow it
    default:
      return 0;
  }
}

// One component as float; normalised integers per glTF 2.0 §3.11 (signed: max(c / MAX, -1)).
float readComponent(const std::uint8_t* p, int type, bool normalized) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      std::int8_t v;
      std::memcpy(&v, p, 1);
      return normalized ? std::max(float(v) / 127.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      std::uint8_t v = *p;
      return normalized ? float(v) / 255.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      std::int16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? std::max(float(v) / 32767.0f, -1.0f) : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return normalized ? float(v) / 65535.0f : float(v);
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return float(v);
    }
    default: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

std::uint32_t readIndex(const std::uint8_t* p, int type) {
  switch (type) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return *p;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      std::uint16_t v;
      std::memcpy(&v, p, 2);
      return v;
    }
    default: {
      std::uint32_t v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
}

// A primitive decoded once in its mesh's object space, before any node transform.
struct Decoded {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;   // empty: generate
  std::vector<glm::vec4> tangents;  // empty: generate when needed
  std::vector<glm::vec2> texcoords[2];
  std::vector<glm::vec4> colors;
  std::map<std::string, CustomAttribute> custom;
  std::vector<glm::uvec3> triangles;
  // Kept for posing only (Loader::keepAnimation_): joint influences and morph targets.
  int influences = 0;
  std::vector<glm::uvec4> joints;
  std::vector<glm::vec4> weights;
  std::vector<MorphTarget> targets;
  bool skip = false;
};

// What the image loader callback saw while tinygltf parsed the file.
struct ImageLog {
  std::set<int> attempted;
  std::map<int, std::string> failures;
};

// Called by tinygltf for data-URI and external images. Images in buffer views are decoded
// later by us, after their ranges are checked (tinygltf does not check them).
bool imageCallback(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                   const unsigned char* bytes, int size, void* user) {
  auto* log = static_cast<ImageLog*>(user);
  if (image->bufferView >= 0) return true;
  log->attempted.insert(index);
  std::string err, warn;
  if (!bytes || size <= 0 ||
      !tinygltf::LoadImageData(image, index, &err, &warn, 0, 0, bytes, size, nullptr)) {
    log->failures[index] = "cannot decode it (PNG and JPEG are supported)";
    image->image.clear();
  }
  return true;  // we report the failure ourselves, with the file's name
}

class Loader {
 public:
  Loader(const std::filesystem::path& file, AnimatedScene* keep)
      : path_(file), file_(file.string()), keep_(keep) {}

  Scene load() {
    parse();
    checkExtensions();
    scene_.source = path_;
    loadImages();
    loadMaterials();
    buildNodes();
    // Nothing to pose: exactly loadScene's work (no local-space copies kept).
    if (keep_ && model_.animations.empty() && model_.skins.empty() &&
        std::none_of(model_.meshes.begin(), model_.meshes.end(), [](const tinygltf::Mesh& m) {
          return std::any_of(m.primitives.begin(), m.primitives.end(),
                             [](const tinygltf::Primitive& p) { return !p.targets.empty(); });
        }))
      keep_ = nullptr;
    if (keep_) {
      keepRest();
      keepSkins();
      keepAnimations();
    }
    traverse();
    if (skippedNonTriangles_ > 0)
      warn(fmt::format("{}: skipped {} point/line primitive(s); only triangles are rendered", file_,
                       skippedNonTriangles_));
    return std::move(scene_);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const { throw InputError(file_ + ": " + what); }

  void warnOnce(const std::string& key, const std::string& what) {
    if (warned_.insert(key).second) warn(file_ + ": " + what);
  }

  // ---- parsing -------------------------------------------------------------------------

  void parse() {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path_, ec)) fail("cannot open file (not found)");
    std::ifstream in(path_, std::ios::binary);
    if (!in) fail("cannot open file");
    std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
    if (bytes.empty()) fail("file is empty");

    tinygltf::TinyGLTF gltf;
    gltf.SetImageLoader(&imageCallback, &images_);
    std::string err, warnings;
    const std::string base =
        path_.has_parent_path() ? path_.parent_path().string() : std::string(".");
    const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    if (bytes.size() > std::numeric_limits<unsigned int>::max()) fail("file too large");
    bool ok = false;
    try {  // tinygltf's JSON layer may throw (e.g. out of memory on absurd sizes)
      if (binary)
        ok = gltf.LoadBinaryFromMemory(&model_, &err, &warnings, bytes.data(),
                                       static_cast<unsigned int>(bytes.size()), base);
      else
        ok = gltf.LoadASCIIFromString(&model_, &err, &warnings,
                                      reinterpret_cast<const char*>(bytes.data()),
                                      static_cast<unsigned int>(bytes.size()), base);
    } catch (const std::exception& e) {
      fail(std::string("cannot parse the file: ") + e.what());
    }
    if (!ok) {
      std::string msg = err;
      while (!msg.empty() && (msg.back() == '\n' || msg.back() == ' ')) msg.pop_back();
      std::replace(msg.begin(), msg.end(), '\n', ';');
      if (msg.find("File not found") != std::string::npos ||
          msg.find("File read error") != std::string::npos)
        fail("cannot read an external buffer: " + msg);
      fail(fmt::format("not a valid glTF 2.0 {} file: {}", binary ? "binary (.glb)" : "JSON",
                       msg.empty() ? "parse error" : msg));
    }
    std::istringstream lines(warnings);
    for (std::string line; std::getline(lines, line);) {
      // Image problems are reported below as errors; the rest passes on.
      if (!line.empty() && line.find("for image[") == std::string::npos &&
          line.rfind("File not found", 0) == std::string::npos)
        warn(file_ + ": " + line);
    }
  }

  void checkExtensions() {
    for (const auto& ext : model_.extensionsRequired)
      if (!kImplemented.count(ext))
        fail(fmt::format("requires extension '{}', which ryanrender does not support", ext));
    for (const auto& ext : model_.extensionsUsed)
      if (!kImplemented.count(ext))
        warnOnce("ext " + ext, fmt::format("extension '{}' is not supported and is ignored", ext));
  }

  // ---- buffers and accessors ---------------------------------------------------------------

  struct Bytes {
    const std::uint8_t* data = nullptr;
    std::size_t size = 0;
  };

  // A buffer view's bytes, checked to lie inside its buffer.
  Bytes viewBytes(int view, const std::string& who) const {
    if (view < 0 || std::size_t(view) >= model_.bufferViews.size())
      fail(fmt::format("{}: buffer view {} does not exist (the file has {})", who, view,
                       model_.bufferViews.size()));
    const auto& bv = model_.bufferViews[std::size_t(view)];
    if (bv.buffer < 0 || std::size_t(bv.buffer) >= model_.buffers.size())
      fail(fmt::format("buffer view {}: buffer {} does not exist (the file has {})", view,
                       bv.buffer, model_.buffers.size()));
    const auto& buf = model_.buffers[std::size_t(bv.buffer)];
    if (bv.byteOffset > buf.data.size() || bv.byteLength > buf.data.size() - bv.byteOffset)
      fail(fmt::format(
          "buffer view {} (byteOffset {} + byteLength {}) is past the end of buffer {} ({} "
          "bytes)",
          view, bv.byteOffset, bv.byteLength, bv.buffer, buf.data.size()));
    return {buf.data.data() + bv.byteOffset, bv.byteLength};
  }

  const tinygltf::Accessor& accessor(int index, const std::string& what) const {
    if (index < 0 || std::size_t(index) >= model_.accessors.size())
      fail(fmt::format("accessor {} ({}) does not exist (the file has {})", index, what,
                       model_.accessors.size()));
    return model_.accessors[std::size_t(index)];
  }

  // Element `i` of a strided range is at data + offset + stride * i, for i < count: check
  // that the last byte of the last element is inside `size`.
  static bool fits(std::size_t offset, std::size_t stride, std::size_t count,
                   std::size_t elementSize, std::size_t size) {
    if (count == 0) return offset <= size;
    const unsigned __int128 end =
        (unsigned __int128)offset + (unsigned __int128)stride * (count - 1) + elementSize;
    return end <= size;
  }

  // Reads an accessor as floats (count * components), sparse substitution applied.
  // `allowedComponents` is a bit set of the accepted component counts (1 << n).
  std::vector<float> readFloats(int index, const std::string& what, unsigned allowedComponents,
                                int* componentsOut = nullptr) const {
    const auto& acc = accessor(index, what);
    const std::string who = fmt::format("accessor {} ({})", index, what);
    const int comps = typeComponents(acc.type);
    const std::size_t csize = componentSize(acc.componentType);
    if (comps == 0 || !(allowedComponents & (1u << comps)))
      fail(fmt::format("{}: type {} is not allowed here", who, acc.type));
    if (csize == 0) fail(fmt::format("{}: invalid componentType {}", who, acc.componentType));
    if (acc.normalized && acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail(fmt::format("{}: normalized UNSIGNED_INT is not allowed", who));
    if (acc.normalized && acc.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
      fail(fmt::format("{}: normalized FLOAT is not allowed", who));
    if (acc.count == 0) fail(fmt::format("{}: count is 0", who));
    if (acc.count > kMaxCount || (acc.bufferView < 0 && acc.count > kMaxZeroCount))
      fail(fmt::format("{}: count {} is too large", who, acc.count));
    if (componentsOut) *componentsOut = comps;

    const std::size_t elementSize = csize * std::size_t(comps);
    std::vector<float> out(acc.count * std::size_t(comps), 0.0f);  // no view: zeros
    if (acc.bufferView >= 0) {
      const Bytes view = viewBytes(acc.bufferView, who);
      const auto& bv = model_.bufferViews[std::size_t(acc.bufferView)];
      const std::size_t stride = bv.byteStride ? bv.byteStride : elementSize;
      if (stride < elementSize)
        fail(
            fmt::format("{}: byteStride {} of buffer view {} is smaller than the element ({} "
                        "bytes)",
                        who, stride, acc.bufferView, elementSize));
      if (!fits(acc.byteOffset, stride, acc.count, elementSize, view.size))
        fail(
            fmt::format("{}: count {} past the end of buffer view {} (byteOffset {}, stride "
                        "{}, view length {})",
                        who, acc.count, acc.bufferView, acc.byteOffset, stride, view.size));
      for (std::size_t i = 0; i < acc.count; ++i) {
        const std::uint8_t* e = view.data + acc.byteOffset + stride * i;
        for (int c = 0; c < comps; ++c)
          out[i * std::size_t(comps) + std::size_t(c)] =
              readComponent(e + csize * std::size_t(c), acc.componentType, acc.normalized);
      }
    }
    if (acc.sparse.isSparse) {
      const auto& sp = acc.sparse;
      const std::string swho = who + " sparse";
      if (sp.count <= 0 || std::size_t(sp.count) > acc.count)
        fail(fmt::format("{}: count {} is not in [1, {}]", swho, sp.count, acc.count));
      const std::size_t n = std::size_t(sp.count);
      const std::size_t isize = componentSize(sp.indices.componentType);
      if (isize == 0 || sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
          sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
          sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
        fail(fmt::format("{}: indices componentType {} is not an unsigned integer type", swho,
                         sp.indices.componentType));
      if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0)
        fail(fmt::format("{}: negative byteOffset", swho));
      const Bytes iv = viewBytes(sp.indices.bufferView, swho + " indices");
      const Bytes vv = viewBytes(sp.values.bufferView, swho + " values");
      if (!fits(std::size_t(sp.indices.byteOffset), isize, n, isize, iv.size))
        fail(fmt::format("{} indices: count {} past the end of buffer view {}", swho, n,
                         sp.indices.bufferView));
      if (!fits(std::size_t(sp.values.byteOffset), elementSize, n, elementSize, vv.size))
        fail(fmt::format("{} values: count {} past the end of buffer view {}", swho, n,
                         sp.values.bufferView));
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t target = readIndex(
            iv.data + std::size_t(sp.indices.byteOffset) + isize * k, sp.indices.componentType);
        if (target >= acc.count)
          fail(fmt::format("{}: index {} (entry {}) is past the accessor's count {}", swho, target,
                           k, acc.count));
        const std::uint8_t* e = vv.data + std::size_t(sp.values.byteOffset) + elementSize * k;
        for (int c = 0; c < comps; ++c)
          out[target * std::size_t(comps) + std::size_t(c)] =
              readComponent(e + csize * std::size_t(c), acc.componentType, acc.normalized);
      }
    }
    return out;
  }

  // Reads an index accessor (SCALAR u8/u16/u32), each value checked < vertexCount.
  std::vector<std::uint32_t> readIndices(int index, const std::string& what,
                                         std::size_t vertexCount) const {
    const auto& acc = accessor(index, what);
    const std::string who = fmt::format("accessor {} ({})", index, what);
    if (acc.type != TINYGLTF_TYPE_SCALAR) fail(fmt::format("{}: indices must be SCALAR", who));
    if (acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        acc.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
      fail(fmt::format("{}: componentType {} is not allowed for indices", who, acc.componentType));
    // Not through readFloats: u32 index values do not all fit a float exactly.
    if (acc.count > kMaxCount) fail(fmt::format("{}: count {} is too large", who, acc.count));
    std::vector<std::uint32_t> out(acc.count, 0u);
    const std::size_t csize = componentSize(acc.componentType);
    if (acc.bufferView >= 0) {
      const Bytes view = viewBytes(acc.bufferView, who);
      const auto& bv = model_.bufferViews[std::size_t(acc.bufferView)];
      const std::size_t stride = bv.byteStride ? bv.byteStride : csize;
      if (stride < csize) fail(fmt::format("{}: byteStride {} too small", who, stride));
      if (!fits(acc.byteOffset, stride, acc.count, csize, view.size))
        fail(
            fmt::format("{}: count {} past the end of buffer view {} (byteOffset {}, stride "
                        "{}, view length {})",
                        who, acc.count, acc.bufferView, acc.byteOffset, stride, view.size));
      for (std::size_t i = 0; i < acc.count; ++i)
        out[i] = readIndex(view.data + acc.byteOffset + stride * i, acc.componentType);
    }
    if (acc.sparse.isSparse) {
      const auto& sp = acc.sparse;
      const std::string swho = who + " sparse";
      if (sp.count <= 0 || std::size_t(sp.count) > acc.count)
        fail(fmt::format("{}: count {} is not in [1, {}]", swho, sp.count, acc.count));
      const std::size_t n = std::size_t(sp.count);
      const int itype = sp.indices.componentType;
      if (itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
          itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
          itype != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
        fail(fmt::format("{}: indices componentType {} is not an unsigned integer type", swho,
                         itype));
      if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0)
        fail(fmt::format("{}: negative byteOffset", swho));
      const std::size_t isize = componentSize(itype);
      const Bytes iv = viewBytes(sp.indices.bufferView, swho + " indices");
      const Bytes vv = viewBytes(sp.values.bufferView, swho + " values");
      if (!fits(std::size_t(sp.indices.byteOffset), isize, n, isize, iv.size))
        fail(fmt::format("{} indices: count {} past the end of buffer view {}", swho, n,
                         sp.indices.bufferView));
      if (!fits(std::size_t(sp.values.byteOffset), csize, n, csize, vv.size))
        fail(fmt::format("{} values: count {} past the end of buffer view {}", swho, n,
                         sp.values.bufferView));
      for (std::size_t k = 0; k < n; ++k) {
        const std::uint32_t target =
            readIndex(iv.data + std::size_t(sp.indices.byteOffset) + isize * k, itype);
        if (target >= acc.count)
          fail(fmt::format("{}: index {} (entry {}) is past the accessor's count {}", swho, target,
                           k, acc.count));
        out[target] =
            readIndex(vv.data + std::size_t(sp.values.byteOffset) + csize * k, acc.componentType);
      }
    }
    for (std::size_t i = 0; i < out.size(); ++i)
      if (out[i] >= vertexCount)
        fail(fmt::format("{}: index {} at position {} is not less than the vertex count {}", who,
                         out[i], i, vertexCount));
    return out;
  }

  // ---- images, textures, materials ---------------------------------------------------------

  std::string imageLabel(std::size_t i) const {
    const auto& img = model_.images[i];
    std::string label = img.uri.empty() || tinygltf::IsDataURI(img.uri) ? img.name : img.uri;
    return label.empty() ? fmt::format("image {}", i) : fmt::format("image {} ('{}')", i, label);
  }

  void loadImages() {
    for (std::size_t i = 0; i < model_.images.size(); ++i) {
      auto& img = model_.images[i];
      const std::string label = imageLabel(i);
      if (auto f = images_.failures.find(int(i)); f != images_.failures.end())
        fail(fmt::format("{}: {}", label, f->second));
      if (img.bufferView >= 0) {
        const Bytes b = viewBytes(img.bufferView, label);
        std::string err, w;
        if (b.size == 0 || b.size > std::size_t(std::numeric_limits<int>::max()) ||
            !tinygltf::LoadImageData(&img, int(i), &err, &w, 0, 0, b.data, int(b.size), nullptr))
          fail(fmt::format("{}: cannot decode it (PNG and JPEG are supported)", label));
      } else if (img.image.empty()) {
        const bool attempted = images_.attempted.count(int(i)) > 0;
        if (img.uri.empty()) fail(fmt::format("{}: has neither a uri nor a bufferView", label));
        fail(fmt::format(
            "{}: {}", label,
            attempted ? "cannot decode it (PNG and JPEG are supported)"
                      : fmt::format("cannot read '{}'", (path_.parent_path() / img.uri).string())));
      }
      scene_.images.push_back(toImage(img, label));
    }
  }

  Image toImage(const tinygltf::Image& img, const std::string& label) const {
    Image out;
    out.name = img.uri.empty() || tinygltf::IsDataURI(img.uri) ? img.name : img.uri;
    if (out.name.empty()) out.name = label;
    out.width = img.width;
    out.height = img.height;
    const int comps = img.component;
    const int bytesPer = img.bits == 16 ? 2 : 1;
    if (img.width <= 0 || img.height <= 0 || comps < 1 || comps > 4 ||
        (img.bits != 8 && img.bits != 16))
      fail(fmt::format("{}: unsupported pixel layout ({} channels, {} bits)", label, comps,
                       img.bits));
    const std::size_t pixels = std::size_t(img.width) * std::size_t(img.height);
    if (img.image.size() < pixels * std::size_t(comps * bytesPer))
      fail(fmt::format("{}: decoded data is truncated", label));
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

  static Wrap wrapMode(int w) {
    switch (w) {
      case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
        return Wrap::ClampToEdge;
      case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
        return Wrap::MirroredRepeat;
      default:
        return Wrap::Repeat;
    }
  }

  static Filter filterMode(int f) {
    switch (f) {
      case TINYGLTF_TEXTURE_FILTER_NEAREST:
      case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
      case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
        return Filter::Nearest;
      default:
        return Filter::Linear;
    }
  }

  static double number(const tinygltf::Value& v, double fallback) {
    return v.IsNumber() ? v.GetNumberAsDouble() : fallback;
  }

  TextureRef textureRef(int index, int texCoord, const tinygltf::ExtensionMap& ext,
                        const std::string& who) {
    TextureRef ref;
    if (index < 0) return ref;
    if (std::size_t(index) >= model_.textures.size())
      fail(fmt::format("{}: texture {} does not exist (the file has {})", who, index,
                       model_.textures.size()));
    const auto& tex = model_.textures[std::size_t(index)];
    if (tex.source < 0) {
      warnOnce(fmt::format("tex src {}", index),
               fmt::format("texture {} has no PNG/JPEG source; ignored", index));
      return ref;
    }
    if (std::size_t(tex.source) >= model_.images.size())
      fail(fmt::format("texture {}: image {} does not exist (the file has {})", index, tex.source,
                       model_.images.size()));
    ref.image = tex.source;
    if (tex.sampler >= 0) {
      if (std::size_t(tex.sampler) >= model_.samplers.size())
        fail(fmt::format("texture {}: sampler {} does not exist (the file has {})", index,
                         tex.sampler, model_.samplers.size()));
      const auto& s = model_.samplers[std::size_t(tex.sampler)];
      ref.wrapS = wrapMode(s.wrapS);
      ref.wrapT = wrapMode(s.wrapT);
      ref.magFilter = filterMode(s.magFilter);
      ref.minFilter = filterMode(s.minFilter);
    }
    ref.texCoord = texCoord;
    if (auto it = ext.find("KHR_texture_transform"); it != ext.end() && it->second.IsObject()) {
      const auto& t = it->second;
      glm::vec2 offset(0.0f), scale(1.0f);
      if (t.Has("offset") && t.Get("offset").IsArray() && t.Get("offset").ArrayLen() == 2)
        offset = {f32(number(t.Get("offset").Get(0), 0.0)),
                  f32(number(t.Get("offset").Get(1), 0.0))};
      if (t.Has("scale") && t.Get("scale").IsArray() && t.Get("scale").ArrayLen() == 2)
        scale = {f32(number(t.Get("scale").Get(0), 1.0)), f32(number(t.Get("scale").Get(1), 1.0))};
      const float rotation = t.Has("rotation") ? f32(number(t.Get("rotation"), 0.0)) : 0.0f;
      if (t.Has("texCoord") && t.Get("texCoord").IsInt())
        ref.texCoord = t.Get("texCoord").GetNumberAsInt();
      ref.transform = textureTransform(offset, rotation, scale);
      for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r)
          if (!std::isfinite(ref.transform[c][r]))
            fail(fmt::format("{}: KHR_texture_transform is not finite", who));
    }
    if (ref.texCoord < 0 || ref.texCoord > 1) {
      warnOnce("texcoord", fmt::format("{} uses TEXCOORD_{}; only TEXCOORD_0/1 are read, using 0",
                                       who, ref.texCoord));
      ref.texCoord = 0;
    }
    return ref;
  }

  void loadMaterials() {
    for (std::size_t i = 0; i < model_.materials.size(); ++i) {
      const auto& m = model_.materials[i];
      const std::string who = fmt::format("material {} ('{}')", i, m.name);
      Material out;
      out.name = m.name;
      const auto& pbr = m.pbrMetallicRoughness;
      if (pbr.baseColorFactor.size() == 4)
        out.baseColorFactor = {f32(pbr.baseColorFactor[0]), f32(pbr.baseColorFactor[1]),
                               f32(pbr.baseColorFactor[2]), f32(pbr.baseColorFactor[3])};
      out.baseColorTexture = textureRef(pbr.baseColorTexture.index, pbr.baseColorTexture.texCoord,
                                        pbr.baseColorTexture.extensions, who + " baseColor");
      out.metallicFactor = f32(pbr.metallicFactor);
      out.roughnessFactor = f32(pbr.roughnessFactor);
      out.metallicRoughnessTexture =
          textureRef(pbr.metallicRoughnessTexture.index, pbr.metallicRoughnessTexture.texCoord,
                     pbr.metallicRoughnessTexture.extensions, who + " metallicRoughness");
      out.normalTexture = textureRef(m.normalTexture.index, m.normalTexture.texCoord,
                                     m.normalTexture.extensions, who + " normal");
      out.normalTexture.scale = f32(m.normalTexture.scale);
      out.occlusionTexture = textureRef(m.occlusionTexture.index, m.occlusionTexture.texCoord,
                                        m.occlusionTexture.extensions, who + " occlusion");
      out.occlusionTexture.scale = f32(m.occlusionTexture.strength);
      if (m.emissiveFactor.size() == 3)
        out.emissiveFactor = {f32(m.emissiveFactor[0]), f32(m.emissiveFactor[1]),
                              f32(m.emissiveFactor[2])};
      out.emissiveTexture = textureRef(m.emissiveTexture.index, m.emissiveTexture.texCoord,
                                       m.emissiveTexture.extensions, who + " emissive");
      if (auto it = m.extensions.find("KHR_materials_emissive_strength");
          it != m.extensions.end() && it->second.Has("emissiveStrength"))
        out.emissiveStrength = f32(number(it->second.Get("emissiveStrength"), 1.0));
      if (m.alphaMode == "MASK")
        out.alphaMode = AlphaMode::Mask;
      else if (m.alphaMode == "BLEND")
        out.alphaMode = AlphaMode::Blend;
      else if (m.alphaMode != "OPAQUE")
        fail(fmt::format("{}: unknown alphaMode '{}'", who, m.alphaMode));
      out.alphaCutoff = f32(m.alphaCutoff);
      out.doubleSided = m.doubleSided;
      const float values[] = {
          out.baseColorFactor.x,     out.baseColorFactor.y, out.baseColorFactor.z,
          out.baseColorFactor.w,     out.metallicFactor,    out.roughnessFactor,
          out.emissiveFactor.x,      out.emissiveFactor.y,  out.emissiveFactor.z,
          out.emissiveStrength,      out.alphaCutoff,       out.normalTexture.scale,
          out.occlusionTexture.scale};
      for (float v : values)
        if (!std::isfinite(v)) fail(fmt::format("{}: a factor is not finite", who));
      scene_.materials.push_back(std::move(out));
    }
  }

  // ---- nodes ---------------------------------------------------------------------------------

  glm::mat4 localMatrix(std::size_t i) const {
    const auto& n = model_.nodes[i];
    const std::string who = fmt::format("node {} ('{}')", i, n.name);
    auto allFinite = [](const std::vector<double>& v) {
      return std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); });
    };
    if (!allFinite(n.matrix) || !allFinite(n.translation) || !allFinite(n.rotation) ||
        !allFinite(n.scale))
      fail(fmt::format("{}: transform is not finite", who));
    if (!n.matrix.empty()) {
      if (n.matrix.size() != 16)
        fail(fmt::format("{}: matrix has {} numbers, not 16", who, n.matrix.size()));
      glm::mat4 m;
      for (int k = 0; k < 16; ++k) glm::value_ptr(m)[k] = f32(n.matrix[std::size_t(k)]);
      return m;  // glTF matrices are column-major, like GLM
    }
    glm::vec3 t(0.0f), s(1.0f);
    glm::quat q(1.0f, 0.0f, 0.0f, 0.0f);
    if (!n.translation.empty()) {
      if (n.translation.size() != 3) fail(fmt::format("{}: translation needs 3 numbers", who));
      t = {f32(n.translation[0]), f32(n.translation[1]), f32(n.translation[2])};
    }
    if (!n.rotation.empty()) {
      if (n.rotation.size() != 4) fail(fmt::format("{}: rotation needs 4 numbers", who));
      // glTF quaternions are (x, y, z, w); glm::quat's constructor takes w first.
      q = glm::quat(f32(n.rotation[3]), f32(n.rotation[0]), f32(n.rotation[1]), f32(n.rotation[2]));
      const float len = glm::length(q);
      if (!(len > 1e-6f)) fail(fmt::format("{}: rotation is a zero quaternion", who));
      q = q / len;
    }
    if (!n.scale.empty()) {
      if (n.scale.size() != 3) fail(fmt::format("{}: scale needs 3 numbers", who));
      s = {f32(n.scale[0]), f32(n.scale[1]), f32(n.scale[2])};
    }
    return glm::translate(glm::mat4(1.0f), t) * glm::mat4_cast(q) * glm::scale(glm::mat4(1.0f), s);
  }

  void buildNodes() {
    const std::size_t count = model_.nodes.size();
    scene_.nodes.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      const auto& n = model_.nodes[i];
      auto& out = scene_.nodes[i];
      out.name = n.name;
      out.local = localMatrix(i);
      if (!finite(out.local))
        fail(fmt::format("node {} ('{}'): transform is not finite", i, n.name));
      if (n.mesh >= 0 && std::size_t(n.mesh) >= model_.meshes.size())
        fail(fmt::format("node {} ('{}'): mesh {} does not exist (the file has {})", i, n.name,
                         n.mesh, model_.meshes.size()));
      if (n.mesh < -1) fail(fmt::format("node {}: invalid mesh index {}", i, n.mesh));
      out.mesh = n.mesh;
      for (int c : n.children) {
        if (c < 0 || std::size_t(c) >= count)
          fail(fmt::format("node {} ('{}'): child {} does not exist (the file has {} nodes)", i,
                           n.name, c, count));
        auto& child = scene_.nodes[std::size_t(c)];
        if (std::size_t(c) == i) fail(fmt::format("node {} is its own child (a cycle)", i));
        if (child.parent == int(i))
          fail(fmt::format("node {} is listed twice as a child of node {}", c, i));
        if (child.parent >= 0)
          fail(fmt::format("node {} has several parents (nodes {} and {})", c, child.parent, i));
        child.parent = int(i);
        out.children.push_back(c);
      }
    }
    // World matrices top-down from the parentless nodes; with one parent each, any node not
    // reached that way sits on a cycle.
    std::vector<bool> reached(count, false);
    std::vector<int> stack;
    for (std::size_t i = 0; i < count; ++i)
      if (scene_.nodes[i].parent < 0) stack.push_back(int(i));
    while (!stack.empty()) {
      const auto i = std::size_t(stack.back());
      stack.pop_back();
      reached[i] = true;
      auto& n = scene_.nodes[i];
      n.world = n.parent < 0 ? n.local : scene_.nodes[std::size_t(n.parent)].world * n.local;
      if (!finite(n.world))
        fail(fmt::format("node {} ('{}'): world transform is not finite", i, n.name));
      for (int c : n.children) stack.push_back(c);
    }
    for (std::size_t i = 0; i < count; ++i)
      if (!reached[i]) fail(fmt::format("the node graph has a cycle through node {}", i));
  }

  std::vector<int> sceneRoots() const {
    std::vector<int> roots;
    if (model_.scenes.empty()) {
      for (std::size_t i = 0; i < scene_.nodes.size(); ++i)
        if (scene_.nodes[i].parent < 0) roots.push_back(int(i));
      return roots;
    }
    int s = model_.defaultScene;
    if (s >= 0 && std::size_t(s) >= model_.scenes.size())
      fail(fmt::format("default scene {} does not exist (the file has {})", s,
                       model_.scenes.size()));
    if (s < 0) s = 0;
    std::set<int> seen;
    for (int r : model_.scenes[std::size_t(s)].nodes) {
      if (r < 0 || std::size_t(r) >= scene_.nodes.size())
        fail(fmt::format("scene {}: node {} does not exist (the file has {} nodes)", s, r,
                         scene_.nodes.size()));
      if (!seen.insert(r).second) fail(fmt::format("scene {}: node {} is listed twice", s, r));
      if (scene_.nodes[std::size_t(r)].parent >= 0)
        fail(fmt::format("scene {}: root node {} is also a child of node {}", s, r,
                         scene_.nodes[std::size_t(r)].parent));
      roots.push_back(r);
    }
    return roots;
  }

  // ---- meshes --------------------------------------------------------------------------------

  const Decoded& decode(int meshIndex, int primIndex) {
    const auto key = std::make_pair(meshIndex, primIndex);
    if (auto it = decoded_.find(key); it != decoded_.end()) return it->second;
    Decoded& d = decoded_[key];
    const auto& mesh = model_.meshes[std::size_t(meshIndex)];
    const auto& prim = mesh.primitives[std::size_t(primIndex)];
    const std::string where =
        fmt::format("of mesh '{}' primitive {}",
                    mesh.name.empty() ? fmt::format("{}", meshIndex) : mesh.name, primIndex);
    const int mode = prim.mode < 0 ? TINYGLTF_MODE_TRIANGLES : prim.mode;
    if (mode > TINYGLTF_MODE_TRIANGLE_FAN)
      fail(fmt::format("mesh {} primitive {}: unknown mode {}", meshIndex, primIndex, mode));
    if (mode < TINYGLTF_MODE_TRIANGLES) {
      ++skippedNonTriangles_;
      d.skip = true;
      return d;
    }
    auto pos = prim.attributes.find("POSITION");
    if (pos == prim.attributes.end()) {
      warnOnce("noposition",
               fmt::format("mesh {} primitive {} has no POSITION; skipped", meshIndex, primIndex));
      d.skip = true;
      return d;
    }
    if (prim.material >= 0 && std::size_t(prim.material) >= model_.materials.size())
      fail(fmt::format("mesh {} primitive {}: material {} does not exist (the file has {})",
                       meshIndex, primIndex, prim.material, model_.materials.size()));
    if (!prim.targets.empty() && !keep_)
      warnOnce("morph", "morph targets are not supported; the base shape is used");

    constexpr unsigned kScalar = 1u << 1, kVec2 = 1u << 2, kVec3 = 1u << 3, kVec4 = 1u << 4;
    const auto p = readFloats(pos->second, "POSITION " + where, kVec3);
    const std::size_t nv = p.size() / 3;
    d.positions.resize(nv);
    for (std::size_t i = 0; i < nv; ++i) {
      d.positions[i] = {p[3 * i], p[3 * i + 1], p[3 * i + 2]};
      if (!std::isfinite(p[3 * i]) || !std::isfinite(p[3 * i + 1]) || !std::isfinite(p[3 * i + 2]))
        fail(fmt::format("accessor {} (POSITION {}): vertex {} is not finite", pos->second, where,
                         i));
    }
    auto attribute = [&](const std::string& name, unsigned allowed, int* comps) {
      auto it = prim.attributes.find(name);
      if (it == prim.attributes.end()) return std::vector<float>{};
      auto v = readFloats(it->second, name + " " + where, allowed, comps);
      if (v.size() / std::size_t(*comps) != nv)
        fail(fmt::format("accessor {} ({} {}): count {} differs from POSITION's {}", it->second,
                         name, where, v.size() / std::size_t(*comps), nv));
      return v;
    };
    int comps = 0;
    if (auto v = attribute("NORMAL", kVec3, &comps); !v.empty()) {
      d.normals.resize(nv);
      for (std::size_t i = 0; i < nv; ++i) d.normals[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
      if (auto t = attribute("TANGENT", kVec4, &comps); !t.empty()) {
        d.tangents.resize(nv);
        for (std::size_t i = 0; i < nv; ++i)
          d.tangents[i] = {t[4 * i], t[4 * i + 1], t[4 * i + 2], t[4 * i + 3] < 0 ? -1.0f : 1.0f};
      }
    }  // without NORMAL the spec says provided tangents are ignored
    for (int set = 0; set < 2; ++set) {
      if (auto v = attribute(fmt::format("TEXCOORD_{}", set), kVec2, &comps); !v.empty()) {
        d.texcoords[set].resize(nv);
        for (std::size_t i = 0; i < nv; ++i) d.texcoords[set][i] = {v[2 * i], v[2 * i + 1]};
      }
    }
    if (auto v = attribute("COLOR_0", kVec3 | kVec4, &comps); !v.empty()) {
      d.colors.resize(nv);
      for (std::size_t i = 0; i < nv; ++i) {
        const float* c = &v[i * std::size_t(comps)];
        d.colors[i] = {c[0], c[1], c[2], comps == 4 ? c[3] : 1.0f};
      }
    }
    for (const auto& [name, index] : prim.attributes) {
      if (!name.empty() && name[0] == '_') {
        CustomAttribute ca;
        ca.values = attribute(name, kScalar | kVec2 | kVec3 | kVec4, &ca.components);
        d.custom[name] = std::move(ca);
      }
    }

    std::vector<std::uint32_t> indices;
    if (prim.indices >= 0) {
      indices = readIndices(prim.indices, "indices " + where, nv);
    } else {
      indices.resize(nv);
      for (std::size_t i = 0; i < nv; ++i) indices[i] = std::uint32_t(i);
    }
    d.triangles = triangulate(mode, indices);
    if (keep_) decodeAnimated(prim, where, d);
    return d;
  }

  // Puts one decoded primitive into the scene under `world`.
  void emit(const Decoded& d, const glm::mat4& world, const glm::mat4& instanceMatrix, int node,
            int meshIndex, int primIndex, int instance, int objectId, const std::string& name) {
    const auto& prim = model_.meshes[std::size_t(meshIndex)].primitives[std::size_t(primIndex)];
    Mesh m;
    m.name = name;
    m.node = node;
    m.gltfMesh = meshIndex;
    m.primitive = primIndex;
    m.instance = instance;
    m.objectId = objectId;
    m.material = prim.material;
    const glm::mat3 linear(world);
    const float det = glm::determinant(linear);
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(linear));
    m.positions.resize(d.positions.size());
    Bounds b;
    for (std::size_t i = 0; i < d.positions.size(); ++i) {
      const glm::vec3 w = glm::vec3(world * glm::vec4(d.positions[i], 1.0f));
      if (!std::isfinite(w.x) || !std::isfinite(w.y) || !std::isfinite(w.z))
        fail(fmt::format("node {} ('{}'): world-space vertex {} of mesh {} is not finite", node,
                         name, i, meshIndex));
      m.positions[i] = w;
      b.extend(w);
    }
    m.triangles = d.triangles;
    if (det < 0.0f)  // a mirroring transform turns CCW into CW: swap to keep fronts CCW
      for (auto& t : m.triangles) std::swap(t.y, t.z);

    bool regenerateTangents = false;
    if (d.normals.empty()) {
      m.normals = smoothNormals(m.positions, m.triangles);
    } else {
      m.normals.resize(d.normals.size());
      std::vector<glm::vec3> fallback;
      for (std::size_t i = 0; i < d.normals.size(); ++i) {
        const glm::vec3 n = normalMatrix * d.normals[i];
        const float len = glm::length(n);
        if (len > 1e-20f && std::isfinite(len)) {
          m.normals[i] = n / len;
        } else {  // a zero or broken normal: use the geometry's instead
          if (fallback.empty()) fallback = smoothNormals(m.positions, m.triangles);
          m.normals[i] = fallback[i];
          regenerateTangents = true;
        }
      }
    }
    if (!d.tangents.empty() && !regenerateTangents) {
      m.tangents.resize(d.tangents.size());
      for (std::size_t i = 0; i < d.tangents.size(); ++i) {
        glm::vec3 t = linear * glm::vec3(d.tangents[i]);
        const float len = glm::length(t);
        t = (len > 1e-20f && std::isfinite(len)) ? t / len : anyPerpendicular(m.normals[i]);
        // Mirroring flips the bitangent relative to cross(N, T): flip the handedness too.
        m.tangents[i] = glm::vec4(t, det < 0.0f ? -d.tangents[i].w : d.tangents[i].w);
      }
    } else if (prim.material >= 0 &&
               scene_.materials[std::size_t(prim.material)].normalTexture.valid()) {
      const auto& nt = scene_.materials[std::size_t(prim.material)].normalTexture;
      const auto& uv = d.texcoords[nt.texCoord];
      if (uv.empty())
        warnOnce("tangent uv", fmt::format("mesh {} has a normal map but no TEXCOORD_{}; "
                                           "its tangents are arbitrary",
                                           meshIndex, nt.texCoord));
      // Derivatives of the uv the normal map is sampled with (after KHR_texture_transform).
      std::vector<glm::vec2> sampled(uv.size());
      for (std::size_t i = 0; i < uv.size(); ++i)
        sampled[i] = glm::vec2(nt.transform * glm::vec3(uv[i], 1.0f));
      m.tangents = generateTangents(m.positions, m.normals, sampled, m.triangles);
    }
    m.texcoords[0] = d.texcoords[0];
    m.texcoords[1] = d.texcoords[1];
    m.colors = d.colors;
    m.custom = d.custom;
    scene_.bounds.extend(b);
    if (keep_) keepSource(d, m, linear, det, instanceMatrix, node);
    scene_.meshes.push_back(std::move(m));
  }

  // EXT_mesh_gpu_instancing: per-instance local TRS, or empty when the node has none.
  std::vector<glm::mat4> instances(std::size_t node) const {
    const auto& n = model_.nodes[node];
    auto it = n.extensions.find("EXT_mesh_gpu_instancing");
    if (it == n.extensions.end() || !it->second.IsObject() || !it->second.Has("attributes"))
      return {};
    const auto& attrs = it->second.Get("attributes");
    const std::string who = fmt::format("node {} ('{}') EXT_mesh_gpu_instancing", node, n.name);
    std::size_t count = 0;
    std::vector<float> t, r, s;
    auto read = [&](const char* name, unsigned allowed, std::size_t comps) {
      if (!attrs.Has(name)) return std::vector<float>{};
      const auto& v = attrs.Get(name);
      if (!v.IsInt()) fail(fmt::format("{}: {} is not an accessor index", who, name));
      auto values = readFloats(v.GetNumberAsInt(), who + " " + name, allowed);
      const std::size_t c = values.size() / comps;
      if (count && c != count)
        fail(fmt::format("{}: {} has {} instances, another attribute {}", who, name, c, count));
      count = c;
      for (float x : values)
        if (!std::isfinite(x)) fail(fmt::format("{}: {} is not finite", who, name));
      return values;
    };
    t = read("TRANSLATION", 1u << 3, 3);
    r = read("ROTATION", 1u << 4, 4);
    s = read("SCALE", 1u << 3, 3);
    std::vector<glm::mat4> out(count, glm::mat4(1.0f));
    for (std::size_t i = 0; i < count; ++i) {
      glm::mat4 m(1.0f);
      if (!t.empty()) m = glm::translate(m, glm::vec3(t[3 * i], t[3 * i + 1], t[3 * i + 2]));
      if (!r.empty()) {
        glm::quat q(r[4 * i + 3], r[4 * i], r[4 * i + 1], r[4 * i + 2]);
        const float len = glm::length(q);
        if (!(len > 1e-6f)) fail(fmt::format("{}: rotation {} is a zero quaternion", who, i));
        m = m * glm::mat4_cast(q / len);
      }
      if (!s.empty()) m = glm::scale(m, glm::vec3(s[3 * i], s[3 * i + 1], s[3 * i + 2]));
      out[i] = m;
    }
    return out;
  }

  void addCamera(std::size_t node) {
    const auto& n = model_.nodes[node];
    if (n.camera < 0) return;
    if (std::size_t(n.camera) >= model_.cameras.size())
      fail(fmt::format("node {} ('{}'): camera {} does not exist (the file has {})", node, n.name,
                       n.camera, model_.cameras.size()));
    const auto& c = model_.cameras[std::size_t(n.camera)];
    const std::string who = fmt::format("camera {} ('{}')", n.camera, c.name);
    SceneCamera out;
    out.name = !n.name.empty()   ? n.name
               : !c.name.empty() ? c.name
                                 : fmt::format("camera{}", n.camera);
    out.node = int(node);
    if (c.type == "perspective") {
      out.type = CameraType::Perspective;
      out.yfov = f32(c.perspective.yfov);
      out.aspectRatio = f32(c.perspective.aspectRatio);
      out.znear = f32(c.perspective.znear);
      out.zfar = f32(c.perspective.zfar);
      if (!(out.yfov > 0.0f && out.yfov < 3.14159f) || !(out.znear > 0.0f) ||
          !std::isfinite(out.znear) || !(out.aspectRatio >= 0.0f) || !(out.zfar >= 0.0f) ||
          !std::isfinite(out.zfar) || !std::isfinite(out.aspectRatio) ||
          (out.zfar > 0.0f && out.zfar <= out.znear))
        fail(fmt::format("{}: invalid perspective parameters", who));
    } else if (c.type == "orthographic") {
      out.type = CameraType::Orthographic;
      out.xmag = f32(c.orthographic.xmag);
      out.ymag = f32(c.orthographic.ymag);
      out.znear = f32(c.orthographic.znear);
      out.zfar = f32(c.orthographic.zfar);
      if (!(out.xmag != 0.0f) || !(out.ymag != 0.0f) || !std::isfinite(out.xmag) ||
          !std::isfinite(out.ymag) || !(out.znear >= 0.0f) || !(out.zfar > out.znear) ||
          !std::isfinite(out.zfar))
        fail(fmt::format("{}: invalid orthographic parameters", who));
    } else {
      fail(fmt::format("{}: unknown type '{}'", who, c.type));
    }
    out.cameraToWorld = scene_.nodes[node].world;  // as is, scale included (docs)
    scene_.nodes[node].camera = int(scene_.cameras.size());
    scene_.cameras.push_back(out);
  }

  void addLight(std::size_t node) {
    const auto& n = model_.nodes[node];
    auto it = n.extensions.find("KHR_lights_punctual");
    if (it == n.extensions.end()) return;
    const std::string who = fmt::format("node {} ('{}') KHR_lights_punctual", node, n.name);
    if (!it->second.IsObject() || !it->second.Has("light") || !it->second.Get("light").IsInt())
      fail(fmt::format("{}: no light index", who));
    const int index = it->second.Get("light").GetNumberAsInt();
    if (index < 0 || std::size_t(index) >= model_.lights.size())
      fail(fmt::format("{}: light {} does not exist (the file has {})", who, index,
                       model_.lights.size()));
    const auto& l = model_.lights[std::size_t(index)];
    Light out;
    out.name = !n.name.empty() ? n.name : !l.name.empty() ? l.name : fmt::format("light{}", index);
    if (l.type == "point")
      out.type = LightType::Point;
    else if (l.type == "spot")
      out.type = LightType::Spot;
    else if (l.type == "directional")
      out.type = LightType::Directional;
    else
      fail(fmt::format("light {} ('{}'): unknown type '{}'", index, l.name, l.type));
    if (l.color.size() == 3) out.color = {f32(l.color[0]), f32(l.color[1]), f32(l.color[2])};
    out.intensity = f32(l.intensity);
    out.range = f32(l.range);
    out.innerConeAngle = f32(l.spot.innerConeAngle);
    out.outerConeAngle = f32(l.spot.outerConeAngle);
    const glm::mat4& w = scene_.nodes[node].world;
    out.position = glm::vec3(w[3]);
    const glm::vec3 dir = glm::mat3(w) * glm::vec3(0.0f, 0.0f, -1.0f);
    const float len = glm::length(dir);
    if (!(len > 0.0f) || !std::isfinite(len)) {  // e.g. scaled to zero to hide it
      warn(fmt::format("{}: {}: the node's transform has no direction; light skipped", file_, who));
      return;
    }
    out.direction = dir / len;
    const float values[] = {out.color.x, out.color.y,        out.color.z,       out.intensity,
                            out.range,   out.innerConeAngle, out.outerConeAngle};
    for (float v : values)
      if (!std::isfinite(v) || v < 0.0f)
        fail(fmt::format("light {} ('{}'): a parameter is negative or not finite", index, l.name));
    scene_.nodes[node].light = int(scene_.lights.size());
    scene_.lights.push_back(out);
  }

  void traverse() {
    if (!model_.animations.empty() && !keep_)
      warnOnce("anim", "animations are not supported yet; the static pose is used");
    int nextObjectId = 1;
    std::vector<int> stack;
    const auto roots = sceneRoots();
    for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.push_back(*it);
    while (!stack.empty()) {  // depth-first, in file order
      const auto i = std::size_t(stack.back());
      stack.pop_back();
      const auto& n = model_.nodes[i];
      const auto& node = scene_.nodes[i];
      for (auto c = node.children.rbegin(); c != node.children.rend(); ++c) stack.push_back(*c);
      addCamera(i);
      addLight(i);
      if (n.mesh < 0) continue;
      if (n.skin >= 0 && !keep_)
        warnOnce("skin", "skins are not supported yet; meshes use the node pose");
      if (n.skin >= 0 && std::size_t(n.skin) >= model_.skins.size())
        fail(fmt::format("node {} ('{}'): skin {} does not exist (the file has {})", i, n.name,
                         n.skin, model_.skins.size()));
      const auto& mesh = model_.meshes[std::size_t(n.mesh)];
      const std::string name = !n.name.empty()      ? n.name
                               : !mesh.name.empty() ? mesh.name
                                                    : fmt::format("node{}", i);
      const auto inst = instances(i);
      const std::size_t count = inst.empty() ? 1 : inst.size();
      for (std::size_t k = 0; k < count; ++k) {
        const glm::mat4 world = inst.empty() ? node.world : node.world * inst[k];
        if (!finite(world))
          fail(fmt::format("node {} ('{}'): instance {} transform is not finite", i, n.name, k));
        const int id = nextObjectId++;
        for (std::size_t p = 0; p < mesh.primitives.size(); ++p) {
          const Decoded& d = decode(n.mesh, int(p));
          if (!d.skip)
            emit(d, world, inst.empty() ? glm::mat4(1.0f) : inst[k], int(i), n.mesh, int(p), int(k),
                 id, name);
        }
      }
    }
  }

  // ---- animation (loadAnimatedScene only; docs/animation.md) -------------------------------

  // Node TRS as the file gives it (localMatrix has checked it) and the default morph weights.
  void keepRest() {
    auto& rest = keep_->rest;
    rest.resize(model_.nodes.size());
    for (std::size_t i = 0; i < model_.nodes.size(); ++i) {
      const auto& n = model_.nodes[i];
      NodeRest& r = rest[i];
      if (!n.matrix.empty()) {
        r.hasMatrix = true;
        r.matrix = scene_.nodes[i].local;
      } else {
        if (n.translation.size() == 3)
          r.translation = {f32(n.translation[0]), f32(n.translation[1]), f32(n.translation[2])};
        if (n.rotation.size() == 4) {
          const glm::quat q(f32(n.rotation[3]), f32(n.rotation[0]), f32(n.rotation[1]),
                            f32(n.rotation[2]));
          r.rotation = q / glm::length(q);
        }
        if (n.scale.size() == 3) r.scale = {f32(n.scale[0]), f32(n.scale[1]), f32(n.scale[2])};
      }
      if (n.mesh < 0) continue;
      const auto& mesh = model_.meshes[std::size_t(n.mesh)];
      std::size_t targets = 0;
      for (const auto& prim : mesh.primitives) targets = std::max(targets, prim.targets.size());
      r.weights.assign(targets, 0.0f);
      const std::vector<double>& w = !n.weights.empty() ? n.weights : mesh.weights;
      if (w.empty()) continue;
      if (w.size() != targets)
        fail(fmt::format("node {} ('{}'): {} morph weights for {} morph targets", i, n.name,
                         w.size(), targets));
      for (std::size_t k = 0; k < targets; ++k) {
        r.weights[k] = f32(w[k]);
        if (!std::isfinite(r.weights[k]))
          fail(fmt::format("node {} ('{}'): a morph weight is not finite", i, n.name));
      }
    }
  }

  void keepSkins() {
    for (std::size_t s = 0; s < model_.skins.size(); ++s) {
      const auto& sk = model_.skins[s];
      const std::string who = fmt::format("skin {} ('{}')", s, sk.name);
      Skin out;
      if (sk.joints.empty()) fail(who + ": no joints");
      for (int j : sk.joints)
        if (j < 0 || std::size_t(j) >= model_.nodes.size())
          fail(fmt::format("{}: joint node {} does not exist (the file has {} nodes)", who, j,
                           model_.nodes.size()));
      out.joints = sk.joints;
      out.skeleton = sk.skeleton;
      out.inverseBind.assign(sk.joints.size(), glm::mat4(1.0f));
      if (sk.inverseBindMatrices >= 0) {
        const auto v = readFloats(sk.inverseBindMatrices, who + " inverseBindMatrices", 1u << 16);
        if (v.size() / 16 < sk.joints.size())
          fail(fmt::format("{}: {} inverse bind matrices for {} joints", who, v.size() / 16,
                           sk.joints.size()));
        for (std::size_t j = 0; j < sk.joints.size(); ++j) {
          std::memcpy(glm::value_ptr(out.inverseBind[j]), &v[16 * j], 16 * sizeof(float));
          if (!finite(out.inverseBind[j]))
            fail(fmt::format("{}: inverse bind matrix {} is not finite", who, j));
        }
      }
      keep_->skins.push_back(std::move(out));
    }
  }

  void keepAnimations() {
    constexpr unsigned kScalar = 1u << 1, kVec3 = 1u << 3, kVec4 = 1u << 4;
    for (std::size_t a = 0; a < model_.animations.size(); ++a) {
      const auto& an = model_.animations[a];
      const std::string who = fmt::format("animation {} ('{}')", a, an.name);
      Animation out;
      out.name = an.name;
      std::vector<int> accessorComponents;
      for (std::size_t k = 0; k < an.samplers.size(); ++k) {
        const auto& s = an.samplers[k];
        const std::string sw = fmt::format("{} sampler {}", who, k);
        AnimationSampler o;
        if (s.interpolation == "STEP")
          o.interpolation = Interpolation::Step;
        else if (s.interpolation == "CUBICSPLINE")
          o.interpolation = Interpolation::CubicSpline;
        else if (s.interpolation == "LINEAR" || s.interpolation.empty())
          o.interpolation = Interpolation::Linear;
        else
          fail(fmt::format("{}: unknown interpolation '{}'", sw, s.interpolation));
        o.input = readFloats(s.input, sw + " input", kScalar);
        for (std::size_t i = 0; i < o.input.size(); ++i)
          if (!std::isfinite(o.input[i]) || (i > 0 && !(o.input[i] > o.input[i - 1])))
            fail(fmt::format("{} input: key times are not finite and strictly increasing", sw));
        o.output = readFloats(s.output, sw + " output", kScalar | kVec3 | kVec4, &o.components);
        for (float v : o.output)
          if (!std::isfinite(v)) fail(fmt::format("{} output: a value is not finite", sw));
        accessorComponents.push_back(o.components);
        out.samplers.push_back(std::move(o));
      }
      for (std::size_t c = 0; c < an.channels.size(); ++c) {
        const auto& ch = an.channels[c];
        const std::string cw = fmt::format("{} channel {}", who, c);
        if (ch.target_node < 0) {
          warnOnce("anim no node", cw + ": no target node (an extension's target?); ignored");
          continue;
        }
        if (std::size_t(ch.target_node) >= model_.nodes.size())
          fail(fmt::format("{}: node {} does not exist (the file has {})", cw, ch.target_node,
                           model_.nodes.size()));
        if (ch.sampler < 0 || std::size_t(ch.sampler) >= out.samplers.size())
          fail(fmt::format("{}: sampler {} does not exist (the animation has {})", cw, ch.sampler,
                           out.samplers.size()));
        AnimationChannel o;
        o.node = ch.target_node;
        o.sampler = ch.sampler;
        int comps = 0;
        if (ch.target_path == "translation")
          o.path = AnimationPath::Translation, comps = 3;
        else if (ch.target_path == "rotation")
          o.path = AnimationPath::Rotation, comps = 4;
        else if (ch.target_path == "scale")
          o.path = AnimationPath::Scale, comps = 3;
        else if (ch.target_path == "weights")
          o.path = AnimationPath::Weights, comps = 1;
        else {
          warnOnce("anim path " + ch.target_path,
                   fmt::format("{}: path '{}' is not supported; ignored", cw, ch.target_path));
          continue;
        }
        if (keep_->rest[std::size_t(o.node)].hasMatrix) {
          warnOnce(fmt::format("anim matrix {}", o.node),
                   fmt::format("{}: node {} has a matrix, which glTF forbids animating; ignored",
                               cw, o.node));
          continue;
        }
        AnimationSampler& s = out.samplers[std::size_t(o.sampler)];
        const int given = accessorComponents[std::size_t(o.sampler)];
        const std::size_t perKey = s.interpolation == Interpolation::CubicSpline ? 3 : 1;
        std::size_t expected = s.input.size() * perKey * std::size_t(comps);
        if (o.path == AnimationPath::Weights) {
          const std::size_t targets = keep_->rest[std::size_t(o.node)].weights.size();
          if (targets == 0) fail(fmt::format("{}: node {} has no morph targets", cw, o.node));
          expected = s.input.size() * perKey * targets;
          s.components = int(targets);  // one element per key holds every target's weight
        }
        if (given != comps || s.output.size() != expected)
          fail(fmt::format("{}: output of sampler {} does not fit its {} keys for '{}'", cw,
                           o.sampler, s.input.size(), ch.target_path));
        out.channels.push_back(o);
      }
      keep_->animations.push_back(std::move(out));
    }
  }

  // JOINTS_n/WEIGHTS_n (n = 0, 1) and morph targets of one primitive.
  void decodeAnimated(const tinygltf::Primitive& prim, const std::string& where, Decoded& d) {
    constexpr unsigned kVec3 = 1u << 3, kVec4 = 1u << 4;
    const std::size_t nv = d.positions.size();
    auto read = [&](const std::string& name, unsigned allowed) {
      auto it = prim.attributes.find(name);
      if (it == prim.attributes.end()) return std::vector<float>{};
      auto v = readFloats(it->second, name + " " + where, allowed);
      const std::size_t comps = allowed == kVec4 ? 4 : 3;
      if (v.size() != nv * comps)
        fail(fmt::format("accessor {} ({} {}): count {} differs from POSITION's {}", it->second,
                         name, where, v.size() / comps, nv));
      for (float x : v)
        if (!std::isfinite(x))
          fail(fmt::format("accessor {} ({} {}): a value is not finite", it->second, name, where));
      return v;
    };
    std::vector<float> joints[2], weights[2];
    int sets = 0;
    for (; sets < 2; ++sets) {
      joints[sets] = read(fmt::format("JOINTS_{}", sets), kVec4);
      weights[sets] = read(fmt::format("WEIGHTS_{}", sets), kVec4);
      if (joints[sets].empty() != weights[sets].empty())
        fail(fmt::format("JOINTS_{0} and WEIGHTS_{0} {1}: one is missing", sets, where));
      if (joints[sets].empty()) break;
      for (float j : joints[sets])
        if (j < 0.0f || j != std::floor(j))
          fail(fmt::format("JOINTS_{} {}: a joint index is not a non-negative integer", sets,
                           where));
    }
    d.influences = 4 * sets;
    d.joints.resize(nv * std::size_t(sets));
    d.weights.resize(nv * std::size_t(sets));
    for (std::size_t v = 0; v < nv; ++v)
      for (int k = 0; k < sets; ++k) {
        const float* j = &joints[k][4 * v];
        const float* w = &weights[k][4 * v];
        d.joints[v * std::size_t(sets) + std::size_t(k)] = {j[0], j[1], j[2], j[3]};
        d.weights[v * std::size_t(sets) + std::size_t(k)] = {w[0], w[1], w[2], w[3]};
      }
    for (std::size_t t = 0; t < prim.targets.size(); ++t) {
      const auto& target = prim.targets[t];
      MorphTarget mt;
      auto delta = [&](const char* name, bool wanted) {
        std::vector<glm::vec3> out;
        auto it = target.find(name);
        if (!wanted || it == target.end()) return out;
        const std::string what = fmt::format("morph target {} {} {}", t, name, where);
        const auto v = readFloats(it->second, what, kVec3);
        if (v.size() != 3 * nv)
          fail(fmt::format("accessor {} ({}): count {} differs from POSITION's {}", it->second,
                           what, v.size() / 3, nv));
        out.resize(nv);
        for (std::size_t i = 0; i < nv; ++i) {
          out[i] = {v[3 * i], v[3 * i + 1], v[3 * i + 2]};
          if (!std::isfinite(out[i].x) || !std::isfinite(out[i].y) || !std::isfinite(out[i].z))
            fail(fmt::format("accessor {} ({}): a delta is not finite", it->second, what));
        }
        return out;
      };
      mt.positions = delta("POSITION", true);
      mt.normals = delta("NORMAL", !d.normals.empty());
      mt.tangents = delta("TANGENT", !d.tangents.empty());
      d.targets.push_back(std::move(mt));
    }
  }

  // The local-space source of the Scene mesh `m` just emitted (same index).
  void keepSource(const Decoded& d, const Mesh& m, const glm::mat3& linear, float det,
                  const glm::mat4& instance, int node) {
    MeshSource s;
    s.node = node;
    s.instance = instance;
    s.skin = model_.nodes[std::size_t(node)].skin;
    s.positions = d.positions;
    s.normals = d.normals;
    if (!m.tangents.empty() && det != 0.0f) {
      // Tangents as the renderer has them (the file's, or generated for a normal map), back
      // in local space: posing transforms them like the file's.
      const glm::mat3 inv = glm::inverse(linear);
      s.tangents.resize(m.tangents.size());
      for (std::size_t i = 0; i < m.tangents.size(); ++i) {
        glm::vec3 t = inv * glm::vec3(m.tangents[i]);
        const float len = glm::length(t);
        t = len > 1e-20f && std::isfinite(len) ? t / len : glm::vec3(m.tangents[i]);
        s.tangents[i] = glm::vec4(t, det < 0.0f ? -m.tangents[i].w : m.tangents[i].w);
      }
    }
    s.targets = d.targets;
    if (s.skin >= 0) {
      const Skin& skin = keep_->skins[std::size_t(s.skin)];
      if (d.influences == 0) {
        warnOnce("skin no joints",
                 fmt::format("node {}: skinned mesh {} has no JOINTS_0/WEIGHTS_0; posed rigidly",
                             node, m.gltfMesh));
        s.skin = -1;
      }
      for (std::size_t i = 0; i < d.joints.size(); ++i)
        for (int k = 0; k < 4; ++k)
          if (d.weights[i][k] != 0.0f && d.joints[i][k] >= skin.joints.size())
            fail(fmt::format("mesh {}: joint {} of vertex {} is not in skin {} ({} joints)",
                             m.gltfMesh, d.joints[i][k], i / std::size_t(d.influences / 4), s.skin,
                             skin.joints.size()));
      s.influences = s.skin >= 0 ? d.influences : 0;
      if (s.skin >= 0) {
        s.joints = d.joints;
        s.weights = d.weights;
      }
    }
    keep_->sources.push_back(std::move(s));
  }

  std::filesystem::path path_;
  std::string file_;               // as the user named it: every message starts with it
  AnimatedScene* keep_ = nullptr;  // loadAnimatedScene: also keep what posing needs
  tinygltf::Model model_;
  ImageLog images_;
  Scene scene_;
  std::map<std::pair<int, int>, Decoded> decoded_;
  std::set<std::string> warned_;
  int skippedNonTriangles_ = 0;
};

}  // namespace

Scene loadScene(const std::filesystem::path& file) { return Loader(file, nullptr).load(); }

AnimatedScene loadAnimatedScene(const std::filesystem::path& file) {
  AnimatedScene anim;
  anim.scene = Loader(file, &anim).load();
  finishAnimatedScene(anim);
  return anim;
}

}  // namespace ryan
