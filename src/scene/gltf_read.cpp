// How the glTF file and what it refers to are read: the file's bytes, tinygltf's JSON/GLB
// parser (which reads external buffers and images itself), and the messages its failures
// become. Images in buffer views are decoded later (gltf_materials.cpp), after their ranges
// are checked.
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>

#include "ryan/error.h"
#include "ryan/log.h"
#include "scene/gltf_detail.h"

namespace ryan::scene_detail {

namespace {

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

}  // namespace

GltfFile::GltfFile(const std::filesystem::path& file) : path(file), name(file.string()) { parse(); }

void GltfFile::fail(const std::string& what) const { throw InputError(name + ": " + what); }

void GltfFile::warn(const std::string& what) const { ryan::warn(name + ": " + what); }

void GltfFile::warnOnce(const std::string& key, const std::string& what) {
  if (warned_.insert(key).second) warn(what);
}

void GltfFile::parse() {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) fail("cannot open file (not found)");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail("cannot open file");
  std::vector<unsigned char> bytes((std::istreambuf_iterator<char>(in)),
                                   std::istreambuf_iterator<char>());
  if (bytes.empty()) fail("file is empty");

  tinygltf::TinyGLTF gltf;
  gltf.SetImageLoader(&imageCallback, &images);
  std::string err, warnings;
  const std::string base = path.has_parent_path() ? path.parent_path().string() : std::string(".");
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) fail("file too large");
  bool ok = false;
  try {  // tinygltf's JSON layer may throw (e.g. out of memory on absurd sizes)
    if (binary)
      ok = gltf.LoadBinaryFromMemory(&model, &err, &warnings, bytes.data(),
                                     static_cast<unsigned int>(bytes.size()), base);
    else
      ok = gltf.LoadASCIIFromString(&model, &err, &warnings,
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
    // Image problems are reported as errors (readImages); the rest passes on.
    if (!line.empty() && line.find("for image[") == std::string::npos &&
        line.rfind("File not found", 0) == std::string::npos)
      warn(line);
  }
}

}  // namespace ryan::scene_detail
