// Finding and loading libryan_oiio.so (oiio_module.h).
#include "io/oiio_module.h"

#include <fmt/format.h>

#include <dlfcn.h>

#include <filesystem>
#include <mutex>
#include <stdexcept>
#include <string>
#include <system_error>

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

OiioWritePngFn load() {
  std::string tried;
  for (const fs::path& path : {installedPath(), fs::path(kBuildTreePath)}) {
    std::error_code ec;
    if (path.empty() || !fs::exists(path, ec)) {
      tried += fmt::format("\n  {}: not found", path.string());
      continue;
    }
    // RTLD_LOCAL: OpenImageIO's symbols stay out of the renderer's namespace. Never closed.
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      tried += fmt::format("\n  {}: {}", path.string(), ::dlerror());
      continue;
    }
    if (void* fn = ::dlsym(handle, kOiioWritePngSymbol))
      return reinterpret_cast<OiioWritePngFn>(fn);
    tried += fmt::format("\n  {}: no symbol {}", path.string(), kOiioWritePngSymbol);
  }
  throw std::runtime_error("cannot load the OpenImageIO module (libryan_oiio.so); tried:" + tried);
}

}  // namespace

OiioWritePngFn oiioWritePng() {
  static std::once_flag once;
  static OiioWritePngFn fn = nullptr;
  static std::string failure;
  std::call_once(once, [] {
    try {
      fn = load();
    } catch (const std::exception& e) {
      failure = e.what();
    }
  });
  if (!fn) throw std::runtime_error(failure);
  return fn;
}

}  // namespace ryan::io
