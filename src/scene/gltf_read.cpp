// How the glTF file and what it refers to are read: the file's bytes, tinygltf's JSON/GLB
// parser (which reads external buffers and images itself, through our file callbacks), and the
// messages its failures become. Images in buffer views are decoded later (gltf_materials.cpp),
// after their ranges are checked.
//
// The file is untrusted. tinygltf's own file callbacks would open any path a URI spells
// (`../`, absolute), search the working folder for a URI missing beside the file, and read a
// FIFO or a device forever; ours resolve each URI with ryan::resolveInput (the glTF's folder and
// the --allow-read folders only, symlinks resolved, regular files only) and never search.
// tinygltf's JSON value parser recurses once per nesting level, so the depth is bounded before
// it sees the text.
#include <fmt/format.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <map>
#include <sstream>

#include "ryan/error.h"
#include "ryan/log.h"
#include "scene/gltf_detail.h"

namespace ryan::scene_detail {

namespace {

namespace fs = std::filesystem;

// Called by tinygltf for data-URI and external images. Images in buffer views are decoded
// later by us, after their ranges are checked (tinygltf does not check them).
bool imageCallback(tinygltf::Image* image, const int index, std::string*, std::string*, int, int,
                   const unsigned char* bytes, int size, void* user) {
  auto* log = static_cast<ImageLog*>(user);
  if (image->bufferView >= 0) return true;
  log->attempted.insert(index);
  const std::string failure =
      decodeImageBytes(*image, index, bytes, size > 0 ? std::size_t(size) : 0, *log);
  if (!failure.empty()) {
    log->failures[index] = failure;
    image->image.clear();
  }
  return true;  // we report the failure ourselves, with the file's name
}

// tinygltf's file callbacks. tinygltf joins the base folder we give it and the (decoded) URI,
// then asks FileExists, then ReadWholeFile; it also tries "./URI", which we never allow.
struct FileAccess {
  fs::path folder;     // the glTF's folder, absolute
  std::string prefix;  // what tinygltf puts before the URI: folder + '/'
  const ReadPolicy* policy = nullptr;
  std::map<std::string, fs::path> resolved;  // tinygltf's path -> the checked file
  std::string refusal;                       // the first URI refused, and why
};

bool fileExists(const std::string& joined, void* user) {
  auto* access = static_cast<FileAccess*>(user);
  if (joined.compare(0, access->prefix.size(), access->prefix) != 0) return false;
  const std::string uri = joined.substr(access->prefix.size());
  const ResolvedInput in = resolveInput(access->folder, uri, *access->policy);
  if (!in.refusal.empty() && access->refusal.empty())
    access->refusal = fmt::format("URI '{}' {}", uri, in.refusal);
  if (!in.found) return false;
  access->resolved[joined] = in.path;
  return true;
}

std::string expandFilePath(const std::string& path, void*) { return path; }

bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& joined,
                   void* user) {
  auto* access = static_cast<FileAccess*>(user);
  const auto it = access->resolved.find(joined);
  std::string why = "not looked up";
  if (it != access->resolved.end() && readRegularFile(it->second, *out, why)) return true;
  if (err) *err = why;
  return false;
}

bool writeWholeFile(std::string* err, const std::string&, const std::vector<unsigned char>&,
                    void*) {
  if (err) *err = "the loader writes no files";
  return false;
}

// The first byte at which JSON arrays and objects nest deeper than `limit`, or npos. Strings
// are skipped as JSON defines them, so this agrees with a parser up to its first syntax error.
std::size_t tooDeep(const unsigned char* p, std::size_t n, int limit) {
  int depth = 0;
  bool inString = false;
  for (std::size_t i = 0; i < n; ++i) {
    const unsigned char c = p[i];
    if (inString) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        inString = false;
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string::npos;
}

std::uint32_t le32(const unsigned char* p) {
  return std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 |
         std::uint32_t(p[3]) << 24;
}

// The JSON text of the file: all of a .gltf, the JSON chunk of a .glb (glTF 2.0 §4.4).
std::pair<std::size_t, std::size_t> jsonRange(const std::vector<unsigned char>& bytes,
                                              bool binary) {
  if (!binary) return {0, bytes.size()};
  if (bytes.size() < 20) return {0, 0};
  return {20, std::min<std::size_t>(le32(&bytes[12]), bytes.size() - 20)};
}

}  // namespace

GltfFile::GltfFile(const fs::path& file, const LoadOptions& options)
    : path(file), name(file.string()) {
  images.budget = options.textureBytes;
  lightUnits = options.lightUnits;
  std::error_code ec;
  if (!fs::exists(path, ec)) fail("cannot open file (not found)");
  std::vector<unsigned char> bytes;
  std::string why;
  if (!readRegularFile(path, bytes, why)) fail("cannot open file: " + why);
  const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
  parse(bytes, fs::absolute(folder, ec), options.read);
}

GltfFile::GltfFile(std::string fileName, const std::vector<unsigned char>& bytes,
                   const fs::path& folder, const LoadOptions& options)
    : path(fileName), name(std::move(fileName)) {
  images.budget = options.textureBytes;
  lightUnits = options.lightUnits;
  parse(bytes, folder, options.read);
}

void GltfFile::fail(const std::string& what) const { throw InputError(name + ": " + what); }

void GltfFile::warn(const std::string& what) const { ryan::warn(name + ": " + what); }

void GltfFile::warnOnce(const std::string& key, const std::string& what) {
  if (warned_.insert(key).second) warn(what);
}

void GltfFile::parse(const std::vector<unsigned char>& bytes, const fs::path& folder,
                     const ReadPolicy& policy) {
  if (bytes.empty()) fail("file is empty");
  if (bytes.size() > std::numeric_limits<unsigned int>::max()) fail("file too large");
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  const auto [jsonStart, jsonSize] = jsonRange(bytes, binary);
  if (const std::size_t at = tooDeep(bytes.data() + jsonStart, jsonSize, kMaxJsonDepth);
      at != std::string::npos)
    fail(fmt::format("JSON nested deeper than {} levels (at byte {}); refused", kMaxJsonDepth,
                     jsonStart + at));

  FileAccess access;
  access.folder = folder.lexically_normal();
  const std::string base = access.folder.string();
  access.prefix = !base.empty() && base.back() == '/' ? base : base + "/";
  access.policy = &policy;
  tinygltf::TinyGLTF gltf;
  gltf.SetImageLoader(&imageCallback, &images);
  gltf.SetFsCallbacks({&fileExists, &expandFilePath, &readWholeFile, &writeWholeFile, &access});
  std::string err, warnings;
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
  // A refused URI is the error, whatever tinygltf made of the file it did not get.
  if (!access.refusal.empty()) fail(access.refusal);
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
