// Builds small glTF files inside the tests (the scene unit tests and the end-to-end runs):
// JSON via nlohmann, one binary buffer written as a base64 data URI, an external .bin, or the
// BIN chunk of a .glb. Also a minimal PNG encoder (stored deflate blocks) so image tests know
// every pixel.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "ryan/error.h"
#include "ryan/scene.h"

namespace ryan::test {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr int kByte = 5120, kUByte = 5121, kShort = 5122, kUShort = 5123, kUInt = 5125,
              kFloat = 5126;

inline std::string base64(const std::vector<std::uint8_t>& in) {
  static const char* t = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const std::uint32_t v = (in[i] << 16) | (in[i + 1] << 8) | in[i + 2];
    for (int k = 3; k >= 0; --k) out += t[(v >> (6 * k)) & 63];
  }
  if (i + 1 == in.size()) {
    const std::uint32_t v = in[i] << 16;
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == in.size()) {
    const std::uint32_t v = (in[i] << 16) | (in[i + 1] << 8);
    out += t[(v >> 18) & 63];
    out += t[(v >> 12) & 63];
    out += t[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

inline void writeFile(const fs::path& p, const std::string& bytes) {
  std::ofstream f(p, std::ios::binary);
  f.write(bytes.data(), std::streamsize(bytes.size()));
}
inline void writeFile(const fs::path& p, const std::vector<std::uint8_t>& bytes) {
  writeFile(p, std::string(bytes.begin(), bytes.end()));
}

// A PNG (colour type 0 grey, 2 RGB, 4 grey+alpha, 6 RGBA; bit depth 8 or 16, samples given
// as ints, big-endian in the file) with uncompressed deflate blocks.
inline std::vector<std::uint8_t> makePng(int w, int h, int colorType, int bits,
                                         const std::vector<int>& samples) {
  const int channels = colorType == 0 ? 1 : colorType == 2 ? 3 : colorType == 4 ? 2 : 4;
  std::vector<std::uint8_t> raw;
  std::size_t s = 0;
  for (int y = 0; y < h; ++y) {
    raw.push_back(0);  // filter: none
    for (int x = 0; x < w * channels; ++x, ++s) {
      if (bits == 16) raw.push_back(std::uint8_t(samples[s] >> 8));
      raw.push_back(std::uint8_t(samples[s] & 0xff));
    }
  }
  auto crc = [](const std::uint8_t* d, std::size_t n) {
    std::uint32_t c = 0xffffffffu;
    for (std::size_t i = 0; i < n; ++i) {
      c ^= d[i];
      for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
    }
    return c ^ 0xffffffffu;
  };
  auto be32 = [](std::vector<std::uint8_t>& v, std::uint32_t x) {
    for (int k = 3; k >= 0; --k) v.push_back(std::uint8_t(x >> (8 * k)));
  };
  std::vector<std::uint8_t> z = {0x78, 0x01};
  std::uint32_t a = 1, b = 0;
  for (std::size_t pos = 0; pos < raw.size() || pos == 0;) {
    const std::size_t n = std::min<std::size_t>(65535, raw.size() - pos);
    z.push_back(pos + n >= raw.size() ? 1 : 0);
    z.push_back(std::uint8_t(n & 0xff));
    z.push_back(std::uint8_t(n >> 8));
    z.push_back(std::uint8_t(~n & 0xff));
    z.push_back(std::uint8_t((~n >> 8) & 0xff));
    z.insert(z.end(), raw.begin() + long(pos), raw.begin() + long(pos + n));
    pos += n;
    if (n == 0) break;
  }
  for (std::uint8_t c : raw) {
    a = (a + c) % 65521;
    b = (b + a) % 65521;
  }
  be32(z, (b << 16) | a);
  std::vector<std::uint8_t> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  auto chunk = [&](const char* type, const std::vector<std::uint8_t>& data) {
    be32(png, std::uint32_t(data.size()));
    std::vector<std::uint8_t> td(type, type + 4);
    td.insert(td.end(), data.begin(), data.end());
    png.insert(png.end(), td.begin(), td.end());
    be32(png, crc(td.data(), td.size()));
  };
  std::vector<std::uint8_t> ihdr;
  be32(ihdr, std::uint32_t(w));
  be32(ihdr, std::uint32_t(h));
  ihdr.insert(ihdr.end(), {std::uint8_t(bits), std::uint8_t(colorType), 0, 0, 0});
  chunk("IHDR", ihdr);
  chunk("IDAT", z);
  chunk("IEND", {});
  return png;
}

class GltfBuilder {
 public:
  json j = {{"asset", {{"version", "2.0"}}}};
  std::vector<std::uint8_t> bin;

  // Appends bytes (4-byte aligned) and a buffer view over them; returns the view index.
  int view(const void* data, std::size_t bytes, int stride = 0) {
    while (bin.size() % 4) bin.push_back(0);
    json v = {{"buffer", 0}, {"byteOffset", bin.size()}, {"byteLength", bytes}};
    if (stride) v["byteStride"] = stride;
    const auto* p = static_cast<const std::uint8_t*>(data);
    bin.insert(bin.end(), p, p + bytes);
    return add("bufferViews", v);
  }
  template <class T>
  int view(const std::vector<T>& v, int stride = 0) {
    return view(v.data(), v.size() * sizeof(T), stride);
  }

  // An accessor over a fresh view holding `values`; count = values / components.
  template <class T>
  int accessor(const std::vector<T>& values, int componentType, const std::string& type,
               bool normalized = false) {
    const int comps = type == "SCALAR" ? 1 : type == "VEC2" ? 2 : type == "VEC3" ? 3 : 4;
    json a = {{"bufferView", view(values)},
              {"componentType", componentType},
              {"count", values.size() / std::size_t(comps)},
              {"type", type}};
    if (normalized) a["normalized"] = true;
    return add("accessors", a);
  }
  int floats(const std::vector<float>& v, const std::string& type) {
    return accessor(v, kFloat, type);
  }

  int add(const std::string& array, const json& value) {
    j[array].push_back(value);
    return int(j[array].size()) - 1;
  }

  // One mesh with one primitive; returns the mesh index.
  int mesh(const json& attributes, int indices = -1, int mode = 4, int material = -1,
           const std::string& name = "") {
    json prim = {{"attributes", attributes}, {"mode", mode}};
    if (indices >= 0) prim["indices"] = indices;
    if (material >= 0) prim["material"] = material;
    json m = {{"primitives", json::array({prim})}};
    if (!name.empty()) m["name"] = name;
    return add("meshes", m);
  }

  // A node (added to scene 0's roots when `root`).
  int node(const json& n, bool root = true) {
    const int i = add("nodes", n);
    if (root) {
      if (!j.contains("scenes")) j["scenes"] = json::array({json{{"nodes", json::array()}}});
      j["scenes"][0]["nodes"].push_back(i);
    }
    return i;
  }

  // The unit triangle (0,0,0) (1,0,0) (0,1,0), CCW seen from +z, as a mesh.
  int triangleMesh(bool withNormals = true) {
    json attrs = {{"POSITION", floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3")}};
    if (withNormals) attrs["NORMAL"] = floats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
    return mesh(attrs);
  }

  std::string text(const std::string& binUri = "") const {
    json out = j;
    if (!bin.empty() || binUri.size()) {
      out["buffers"] = json::array(
          {{{"byteLength", bin.size()},
            {"uri",
             binUri.empty() ? "data:application/octet-stream;base64," + base64(bin) : binUri}}});
    }
    return out.dump();
  }

  fs::path writeGltf(const fs::path& dir, const std::string& name,
                     const std::string& externalBin = "") const {
    fs::create_directories(dir);
    if (!externalBin.empty()) writeFile(dir / externalBin, bin);
    std::string uri = externalBin;
    const fs::path p = dir / name;
    writeFile(p, text(uri));
    return p;
  }

  std::vector<std::uint8_t> glb() const {
    json out = j;
    if (!bin.empty()) out["buffers"] = json::array({{{"byteLength", bin.size()}}});
    std::string js = out.dump();
    while (js.size() % 4) js += ' ';
    std::vector<std::uint8_t> b = bin;
    while (b.size() % 4) b.push_back(0);
    std::vector<std::uint8_t> f;
    auto le32 = [&](std::uint32_t x) {
      for (int k = 0; k < 4; ++k) f.push_back(std::uint8_t(x >> (8 * k)));
    };
    const std::size_t total = 12 + 8 + js.size() + (b.empty() ? 0 : 8 + b.size());
    le32(0x46546C67);  // "glTF"
    le32(2);
    le32(std::uint32_t(total));
    le32(std::uint32_t(js.size()));
    le32(0x4E4F534A);  // JSON
    f.insert(f.end(), js.begin(), js.end());
    if (!b.empty()) {
      le32(std::uint32_t(b.size()));
      le32(0x004E4942);  // BIN
      f.insert(f.end(), b.begin(), b.end());
    }
    return f;
  }

  fs::path writeGlb(const fs::path& dir, const std::string& name) const {
    fs::create_directories(dir);
    const fs::path p = dir / name;
    writeFile(p, glb());
    return p;
  }
};

// The smallest scene that loads: one triangle, (0,0,0) (1,0,0) (0,1,0), positions only, its
// mesh on node 0 (the hostile-input tests change it one way at a time).
inline GltfBuilder oneTriangle() {
  GltfBuilder b;
  const int pos = b.floats({0, 0, 0, 1, 0, 0, 0, 1, 0}, "VEC3");
  b.mesh({{"POSITION", pos}});
  b.node({{"mesh", 0}});
  return b;
}

// A fresh folder per test under the build tree.
inline fs::path testDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "." + info->name();
  for (char& c : name)
    if (c == '/') c = '_';
  const fs::path dir = fs::path(RYAN_BINARY_DIR) / "test-tmp" / "scene" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// The InputError message of loading `file`, or "" when it loads.
inline std::string loadError(const fs::path& file) {
  try {
    loadScene(file);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace ryan::test
