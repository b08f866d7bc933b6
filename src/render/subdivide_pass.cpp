// Subdivision before deformation: the per-vertex projection moves vertices, so coarse meshes
// are refined first (docs/subdivision.md). The Subdividers are kept: refining again for an
// animated pose only interpolates.
#include "render/subdivide_pass.h"

#include "render/mesh_patterns.h"

#include <ryan/weights.h>

#include <algorithm>

namespace ryan {

SubdividePass::SubdividePass(const std::vector<SubdivisionRule>& rules, const Scene& base) {
  for (const auto& rule : rules)
    requireMeshMatches(rule.nodes, base, rule.nodesWhere, "subdivision.nodes");

  subdividers_.resize(base.meshes.size());
  for (std::size_t i = 0; i < base.meshes.size(); ++i) {
    const Mesh& m = base.meshes[i];
    auto rule = std::find_if(rules.begin(), rules.end(), [&](const SubdivisionRule& r) {
      return r.nodes.empty() || std::any_of(r.nodes.begin(), r.nodes.end(),
                                            [&](const auto& p) { return globMatch(p, m.name); });
    });
    if (rule == rules.end()) continue;
    subdividers_[i].emplace(m, rule->level, rule->scheme);
    active_ = true;
  }
}

Scene SubdividePass::apply(const Scene& posed) const { return refineScene(posed, subdividers_); }

}  // namespace ryan
