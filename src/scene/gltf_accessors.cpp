// Buffer views and accessors (glTF 2.0 §3.6): every range is checked against its buffer
// before a byte is read, and sparse substitution (§3.6.2.3) is applied.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "scene/gltf_detail.h"

namespace ryan::scene_detail {

namespace {

// More elements than this in one accessor is refused (an accessor without a buffer view
// would otherwise make us allocate whatever count the file claims).
constexpr std::size_t kMaxCount = std::size_t(1) << 28;
constexpr std::size_t kMaxZeroCount = std::size_t(1) << 24;  // no buffer view: all zeros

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

bool unsignedIntegerType(int type) {
  return type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE ||
         type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT ||
         type == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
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

// Element `i` of a strided range is at data + offset + stride * i, for i < count: check
// that the last byte of the last element is inside `size`.
bool fits(std::size_t offset, std::size_t stride, std::size_t count, std::size_t elementSize,
          std::size_t size) {
  if (count == 0) return offset <= size;
  const unsigned __int128 end =
      (unsigned __int128)offset + (unsigned __int128)stride * (count - 1) + elementSize;
  return end <= size;
}

const tinygltf::Accessor& accessor(const GltfFile& file, int index, const std::string& what) {
  const auto& accessors = file.model.accessors;
  if (index < 0 || std::size_t(index) >= accessors.size())
    file.fail(fmt::format("accessor {} ({}) does not exist (the file has {})", index, what,
                          accessors.size()));
  return accessors[std::size_t(index)];
}

// The accessor's own elements (it has a buffer view): element i at data + stride * i.
struct Dense {
  const std::uint8_t* data = nullptr;
  std::size_t stride = 0;
};

Dense denseElements(const GltfFile& file, const tinygltf::Accessor& acc, const std::string& who,
                    std::size_t elementSize) {
  const Bytes view = viewBytes(file, acc.bufferView, who);
  const auto& bv = file.model.bufferViews[std::size_t(acc.bufferView)];
  const std::size_t stride = bv.byteStride ? bv.byteStride : elementSize;
  if (stride < elementSize)
    file.fail(
        fmt::format("{}: byteStride {} of buffer view {} is smaller than the element ({} bytes)",
                    who, stride, acc.bufferView, elementSize));
  if (!fits(acc.byteOffset, stride, acc.count, elementSize, view.size))
    file.fail(
        fmt::format("{}: count {} past the end of buffer view {} (byteOffset {}, stride {}, "
                    "view length {})",
                    who, acc.count, acc.bufferView, acc.byteOffset, stride, view.size));
  return {view.data + acc.byteOffset, stride};
}

// The sparse substitution: entry k replaces element targets[k] by the k-th value, packed
// `elementSize` bytes apart from `values`. Every target is checked < the accessor's count.
struct Sparse {
  std::vector<std::uint32_t> targets;
  const std::uint8_t* values = nullptr;
};

Sparse sparseEntries(const GltfFile& file, const tinygltf::Accessor& acc, const std::string& who,
                     std::size_t elementSize) {
  const auto& sp = acc.sparse;
  const std::string swho = who + " sparse";
  if (sp.count <= 0 || std::size_t(sp.count) > acc.count)
    file.fail(fmt::format("{}: count {} is not in [1, {}]", swho, sp.count, acc.count));
  const std::size_t n = std::size_t(sp.count);
  const int itype = sp.indices.componentType;
  if (!unsignedIntegerType(itype))
    file.fail(
        fmt::format("{}: indices componentType {} is not an unsigned integer type", swho, itype));
  if (sp.indices.byteOffset < 0 || sp.values.byteOffset < 0)
    file.fail(fmt::format("{}: negative byteOffset", swho));
  const std::size_t isize = componentSize(itype);
  const Bytes iv = viewBytes(file, sp.indices.bufferView, swho + " indices");
  const Bytes vv = viewBytes(file, sp.values.bufferView, swho + " values");
  if (!fits(std::size_t(sp.indices.byteOffset), isize, n, isize, iv.size))
    file.fail(fmt::format("{} indices: count {} past the end of buffer view {}", swho, n,
                          sp.indices.bufferView));
  if (!fits(std::size_t(sp.values.byteOffset), elementSize, n, elementSize, vv.size))
    file.fail(fmt::format("{} values: count {} past the end of buffer view {}", swho, n,
                          sp.values.bufferView));
  Sparse out;
  out.targets.resize(n);
  out.values = vv.data + std::size_t(sp.values.byteOffset);
  const std::uint8_t* indices = iv.data + std::size_t(sp.indices.byteOffset);
  for (std::size_t k = 0; k < n; ++k) {
    out.targets[k] = readIndex(indices + isize * k, itype);
    if (out.targets[k] >= acc.count)
      file.fail(fmt::format("{}: index {} (entry {}) is past the accessor's count {}", swho,
                            out.targets[k], k, acc.count));
  }
  return out;
}

// The count we would allocate for: bounded, and tighter without a buffer view (all zeros and
// sparse values: a few bytes of JSON would otherwise claim gigabytes).
void checkCount(const GltfFile& file, const tinygltf::Accessor& acc, const std::string& who) {
  if (acc.count > kMaxCount || (acc.bufferView < 0 && acc.count > kMaxZeroCount))
    file.fail(fmt::format("{}: count {} is too large", who, acc.count));
}

// The type checks of a float accessor; returns its component count.
int floatComponents(const GltfFile& file, const tinygltf::Accessor& acc, const std::string& who,
                    unsigned allowedComponents) {
  const int comps = typeComponents(acc.type);
  if (comps == 0 || !(allowedComponents & (1u << comps)))
    file.fail(fmt::format("{}: type {} is not allowed here", who, acc.type));
  if (componentSize(acc.componentType) == 0)
    file.fail(fmt::format("{}: invalid componentType {}", who, acc.componentType));
  if (acc.normalized && acc.componentType == TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)
    file.fail(fmt::format("{}: normalized UNSIGNED_INT is not allowed", who));
  if (acc.normalized && acc.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
    file.fail(fmt::format("{}: normalized FLOAT is not allowed", who));
  if (acc.count == 0) file.fail(fmt::format("{}: count is 0", who));
  checkCount(file, acc, who);
  return comps;
}

}  // namespace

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

Bytes viewBytes(const GltfFile& file, int view, const std::string& who) {
  const auto& model = file.model;
  if (view < 0 || std::size_t(view) >= model.bufferViews.size())
    file.fail(fmt::format("{}: buffer view {} does not exist (the file has {})", who, view,
                          model.bufferViews.size()));
  const auto& bv = model.bufferViews[std::size_t(view)];
  if (bv.buffer < 0 || std::size_t(bv.buffer) >= model.buffers.size())
    file.fail(fmt::format("buffer view {}: buffer {} does not exist (the file has {})", view,
                          bv.buffer, model.buffers.size()));
  const auto& buf = model.buffers[std::size_t(bv.buffer)];
  if (bv.byteOffset > buf.data.size() || bv.byteLength > buf.data.size() - bv.byteOffset)
    file.fail(fmt::format(
        "buffer view {} (byteOffset {} + byteLength {}) is past the end of buffer {} ({} bytes)",
        view, bv.byteOffset, bv.byteLength, bv.buffer, buf.data.size()));
  return {buf.data.data() + bv.byteOffset, bv.byteLength};
}

std::vector<float> readFloats(const GltfFile& file, int index, const std::string& what,
                              unsigned allowedComponents, int* componentsOut) {
  const auto& acc = accessor(file, index, what);
  const std::string who = fmt::format("accessor {} ({})", index, what);
  const int comps = floatComponents(file, acc, who, allowedComponents);
  if (componentsOut) *componentsOut = comps;
  const std::size_t csize = componentSize(acc.componentType);
  const std::size_t elementSize = csize * std::size_t(comps);
  std::vector<float> out(acc.count * std::size_t(comps), 0.0f);  // no view: zeros
  auto element = [&](std::size_t i, const std::uint8_t* e) {
    for (int c = 0; c < comps; ++c)
      out[i * std::size_t(comps) + std::size_t(c)] =
          readComponent(e + csize * std::size_t(c), acc.componentType, acc.normalized);
  };
  if (acc.bufferView >= 0) {
    const Dense dense = denseElements(file, acc, who, elementSize);
    for (std::size_t i = 0; i < acc.count; ++i) element(i, dense.data + dense.stride * i);
  }
  if (acc.sparse.isSparse) {
    const Sparse sparse = sparseEntries(file, acc, who, elementSize);
    for (std::size_t k = 0; k < sparse.targets.size(); ++k)
      element(sparse.targets[k], sparse.values + elementSize * k);
  }
  return out;
}

std::vector<std::uint32_t> readIndices(const GltfFile& file, int index, const std::string& what,
                                       std::size_t vertexCount) {
  const auto& acc = accessor(file, index, what);
  const std::string who = fmt::format("accessor {} ({})", index, what);
  if (acc.type != TINYGLTF_TYPE_SCALAR) file.fail(fmt::format("{}: indices must be SCALAR", who));
  if (!unsignedIntegerType(acc.componentType))
    file.fail(
        fmt::format("{}: componentType {} is not allowed for indices", who, acc.componentType));
  // Not through readFloats: u32 index values do not all fit a float exactly.
  checkCount(file, acc, who);
  std::vector<std::uint32_t> out(acc.count, 0u);
  const std::size_t csize = componentSize(acc.componentType);
  if (acc.bufferView >= 0) {
    const Dense dense = denseElements(file, acc, who, csize);
    for (std::size_t i = 0; i < acc.count; ++i)
      out[i] = readIndex(dense.data + dense.stride * i, acc.componentType);
  }
  if (acc.sparse.isSparse) {
    const Sparse sparse = sparseEntries(file, acc, who, csize);
    for (std::size_t k = 0; k < sparse.targets.size(); ++k)
      out[sparse.targets[k]] = readIndex(sparse.values + csize * k, acc.componentType);
  }
  for (std::size_t i = 0; i < out.size(); ++i)
    if (out[i] >= vertexCount)
      file.fail(fmt::format("{}: index {} at position {} is not less than the vertex count {}", who,
                            out[i], i, vertexCount));
  return out;
}

}  // namespace ryan::scene_detail
