// Resolving the shot's projection against the scene (docs/projection-model.md): everything the shot
// can only name (nodes, cameras, attributes) is checked here, before the first frame.
#include "render/projection_setup.h"

#include "render/mesh_patterns.h"

#include <ryan/error.h>
#include <ryan/weights.h>

#include <fmt/format.h>

#include <algorithm>
#include <string>

namespace ryan {
namespace {

// `where` when the parser gave one, else a plain description (shots built in code).
SourceLocation orDescribed(const SourceLocation& where, const std::string& what) {
  if (!where.file.empty()) return where;
  SourceLocation s;
  s.file = what;
  return s;
}

// Up to eight names for "did you mean" style messages.
template <class Range, class Name>
std::string listNames(const Range& items, Name name) {
  std::string out;
  int n = 0;
  for (const auto& item : items) {
    const std::string s = name(item);
    if (s.empty()) continue;
    if (n == 8) {
      out += ", ...";
      break;
    }
    out += (n++ ? ", " : "") + ("'" + s + "'");
  }
  return out.empty() ? "none" : out;
}

CoordinateFrame resolveCoordinateFrame(const CoordinateFrameSpec& spec, const Scene& scene,
                                       const std::string& what) {
  if (spec.node.empty()) return spec.frame;
  const SourceLocation where = orDescribed(spec.where, what);
  auto it = std::find_if(scene.nodes.begin(), scene.nodes.end(),
                         [&](const Node& n) { return n.name == spec.node; });
  if (it == scene.nodes.end())
    throw InputError(where, fmt::format("no node named '{}' in {}", spec.node,
                                        scene.source.filename().string()));
  return CoordinateFrame::fromMatrix(glm::dmat4(it->world), where.str());
}

Constraint resolveConstraint(const ConstraintSpec& spec, const Scene& scene,
                             const std::string& what) {
  requireMeshMatches(spec.objects, scene, spec.objectsWhere, what + " objects");
  Constraint c;
  c.name = spec.name.empty() ? what : spec.name;
  c.from = resolveCoordinateFrame(spec.from, scene, what + ".from");
  c.to = resolveCoordinateFrame(spec.to, scene, what + ".to");
  c.objects = spec.objects;
  c.kind = spec.kind;
  c.where = spec.where;
  return c;
}

bool meshHasPainted(const Mesh& m, const PaintedWeight& p) {
  if (p.attribute == "COLOR_0") return !m.colors.empty();
  return m.custom.count(p.attribute) != 0;
}

// weights.materials: each pattern names the material of some mesh (a typo selects nothing).
void requireMaterialMatches(const std::vector<std::string>& patterns, const Scene& scene,
                            const SourceLocation& where) {
  for (const std::string& p : patterns)
    if (std::none_of(scene.meshes.begin(), scene.meshes.end(),
                     [&](const Mesh& m) { return globMatch(p, scene.materialName(m)); }))
      throw InputError(
          where, fmt::format("'{}' matches no mesh's material in {} (materials: {})", p,
                             scene.source.filename().string(),
                             listNames(scene.materials, [](const Material& m) { return m.name; })));
}

// An orbit lackey's pose at this frame: the boss turned about the pivot, which is a point or a
// node's world position (following its animation).
void resolveOrbit(const OrbitSpec& orbit, const Scene& scene, const Camera& boss, Lackey& lackey,
                  const SourceLocation& where) {
  glm::vec3 pivot = orbit.pivot;
  if (!orbit.node.empty()) {
    const SourceLocation at = orDescribed(orbit.nodeWhere, where.str());
    const auto it = std::find_if(scene.nodes.begin(), scene.nodes.end(),
                                 [&](const Node& n) { return n.name == orbit.node; });
    if (it == scene.nodes.end())
      throw InputError(at, fmt::format("no {} named '{}' in {} (`ryanrender inspect` lists them)",
                                       orbit.joint ? "joint" : "node", orbit.node,
                                       scene.source.filename().string()));
    pivot = glm::vec3(it->world[3]);
  }
  try {
    orbitLackey(boss, pivot, orbit.orbit, lackey, "orbit");
  } catch (const InputError& e) {
    throw InputError(where, e.what());
  }
}

}  // namespace

ProjectionSetup resolveProjection(const Shot& shot, const Scene& scene, const Camera& boss) {
  ProjectionSetup setup;
  setup.boss = boss;
  setup.normalize = shot.normalize;

  for (std::size_t i = 0; i < shot.constraints.size(); ++i)
    setup.constraints.push_back(
        resolveConstraint(shot.constraints[i], scene, fmt::format("constraints[{}]", i)));

  for (std::size_t j = 0; j < shot.lackeys.size(); ++j) {
    const LackeySpec& spec = shot.lackeys[j];
    Lackey lackey = spec.lackey;
    lackey.where = spec.where;
    lackey.blendWhere = spec.blendWhere;
    const std::string what = fmt::format("lackey '{}'", lackey.name);

    if (!spec.cameraNode.empty()) {
      const SourceLocation where = orDescribed(spec.cameraNodeWhere, what);
      auto it = std::find_if(scene.cameras.begin(), scene.cameras.end(),
                             [&](const SceneCamera& c) { return c.name == spec.cameraNode; });
      if (it == scene.cameras.end())
        throw InputError(
            where,
            fmt::format("no camera node named '{}' in {} (cameras: {})", spec.cameraNode,
                        scene.source.filename().string(),
                        listNames(scene.cameras, [](const SceneCamera& c) { return c.name; })));
      lackey.pose = lackeyPoseFromNode(spec, *it);  // the shot's lens overrides the node's
    }

    if (spec.orbit)
      resolveOrbit(*spec.orbit, scene, boss, lackey, orDescribed(spec.orbit->where, what));
    requireMeshMatches(lackey.selection, scene, spec.selectionWhere, what + " weights.select");
    requireMaterialMatches(lackey.materials, scene, orDescribed(spec.materialsWhere, what));

    if (lackey.painted) {
      const bool found = std::any_of(scene.meshes.begin(), scene.meshes.end(), [&](const Mesh& m) {
        return selected(lackey, m.name, scene.materialName(m)) &&
               meshHasPainted(m, *lackey.painted);
      });
      if (!found)
        throw InputError(
            orDescribed(spec.paintedWhere, what),
            fmt::format("no {}mesh has the vertex attribute '{}'",
                        lackey.selection.empty() ? "" : "selected ", lackey.painted->attribute));
    }

    lackey.constraints.clear();
    for (std::size_t i = 0; i < spec.constraints.size(); ++i)
      lackey.constraints.push_back(resolveConstraint(
          spec.constraints[i], scene, fmt::format("lackeys[{}].constraints[{}]", j, i)));
    setup.lackeys.push_back(std::move(lackey));
  }
  return setup;
}

}  // namespace ryan
