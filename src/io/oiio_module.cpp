// Finding and loading libryan_oiio.so (oiio_module.h).
#include "io/oiio_module.h"

#include <fmt/format.h>

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <system_error>
#include <vector>

namespace ryan::io {

namespace fs = std::filesystem;

namespace {

// Both set by CMakeLists.txt: the install layout relative to the binary's folder, and the
// module as built.
constexpr const char* kInstalledRelative = RYAN_OIIO_MODULE_INSTALLED;
constexpr const char* kBuildTreePath = RYAN_OIIO_MODULE_BUILT;

fs::path installedPath() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  return (exe.parent_path() / kInstalledRelative).lexically_normal();
}

// The table of the module at `path`, or null with the reason appended to `tried`.
const OiioModule* open(const fs::path& path, std::string& tried) {
  std::error_code ec;
  if (path.empty() || !fs::exists(path, ec)) {
    tried += fmt::format("\n  {}: not found", path.string());
    return nullptr;
  }
  // RTLD_LOCAL: OpenImageIO's symbols stay out of the renderer's namespace. Never closed.
  void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    tried += fmt::format("\n  {}: {}", path.string(), ::dlerror());
    return nullptr;
  }
  void* entry = ::dlsym(handle, kOiioModuleSymbol);
  if (!entry) {
    tried += fmt::format("\n  {}: no symbol {}", path.string(), kOiioModuleSymbol);
    return nullptr;
  }
  const OiioModule* table = reinterpret_cast<OiioModuleEntry>(entry)();
  if (!table || table->abi != kOiioModuleAbi) {
    tried += fmt::format("\n  {}: interface version {}, this binary needs {}", path.string(),
                         table ? table->abi : 0, kOiioModuleAbi);
    return nullptr;
  }
  return table;
}

const OiioModule& load() {
  std::string tried;
  std::vector<fs::path> paths = {installedPath(), fs::path(kBuildTreePath)};
  if (const char* only = std::getenv("RYAN_OIIO_MODULE"); only && *only) paths = {fs::path(only)};
  for (const fs::path& path : paths)
    if (const OiioModule* table = open(path, tried)) return *table;
  throw std::runtime_error("cannot load the OpenImageIO module (libryan_oiio.so); tried:" + tried);
}

}  // namespace

const OiioModule& oiioModule() {
  static std::once_flag once;
  static const OiioModule* table = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    try {
      table = &load();
    } catch (const std::exception& e) {
      failure = e.what();
    }
  });
  if (!table) throw std::runtime_error(failure);
  return *table;
}

}  // namespace ryan::io
