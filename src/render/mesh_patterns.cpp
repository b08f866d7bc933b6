// The one "matches no mesh node" check (mesh_patterns.h).
#include "render/mesh_patterns.h"

#include <ryan/weights.h>

#include <fmt/format.h>

#include <algorithm>

namespace ryan {

namespace {

// Up to eight mesh node names, for the message.
std::string meshNodeNames(const Scene& scene) {
  std::string out;
  int n = 0;
  for (const Mesh& m : scene.meshes) {
    if (m.name.empty()) continue;
    if (n == 8) {
      out += ", ...";
      break;
    }
    out += (n++ ? ", " : "") + ("'" + m.name + "'");
  }
  return out.empty() ? "none" : out;
}

}  // namespace

bool anyMeshMatches(const Scene& scene, const std::string& pattern) {
  return std::any_of(scene.meshes.begin(), scene.meshes.end(),
                     [&](const Mesh& m) { return globMatch(pattern, m.name); });
}

void requireMeshMatches(const std::vector<std::string>& patterns, const Scene& scene,
                        const SourceLocation& where, const std::string& what) {
  for (const std::string& p : patterns) {
    if (anyMeshMatches(scene, p)) continue;
    std::string at = where.str();
    if (where.key.empty()) at = where.file.empty() ? what : at + ": " + what;
    throw InputError(fmt::format("{}: '{}' matches no mesh node in {} (mesh nodes: {})", at, p,
                                 scene.source.filename().string(), meshNodeNames(scene)));
  }
}

}  // namespace ryan
