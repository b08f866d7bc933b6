// KHR_lights_punctual: point, spot and directional lights placed by their nodes, with the
// extension's values as the file gives them (docs/rendering-model.md, "Lights"), the
// intensity converted to the renderer's radiometric units ("Light units").
#include <fmt/format.h>
#include <ryan/light_units.h>

#include <cmath>

#include "scene/gltf_detail.h"

namespace ryan::scene_detail {

namespace {

LightType lightType(const GltfFile& file, const tinygltf::Light& l, int index) {
  if (l.type == "point") return LightType::Point;
  if (l.type == "spot") return LightType::Spot;
  if (l.type != "directional")
    file.fail(fmt::format("light {} ('{}'): unknown type '{}'", index, l.name, l.type));
  return LightType::Directional;
}

std::string who(const GltfFile& file, std::size_t node) {
  return fmt::format("node {} ('{}') KHR_lights_punctual", node, file.model.nodes[node].name);
}

// The light index the node's KHR_lights_punctual object names, checked; -1 when none.
int lightIndex(const GltfFile& file, std::size_t node) {
  const auto& n = file.model.nodes[node];
  auto it = n.extensions.find("KHR_lights_punctual");
  if (it == n.extensions.end()) return -1;
  if (!it->second.IsObject() || !it->second.Has("light") || !it->second.Get("light").IsInt())
    file.fail(fmt::format("{}: no light index", who(file, node)));
  const int index = it->second.Get("light").GetNumberAsInt();
  if (index < 0 || std::size_t(index) >= file.model.lights.size())
    file.fail(fmt::format("{}: light {} does not exist (the file has {})", who(file, node), index,
                          file.model.lights.size()));
  return index;
}

}  // namespace

std::optional<Light> readLight(const GltfFile& file, std::size_t node, const glm::mat4& world,
                               LightUnits units) {
  const int index = lightIndex(file, node);
  if (index < 0) return std::nullopt;
  const auto& n = file.model.nodes[node];
  const auto& l = file.model.lights[std::size_t(index)];
  Light out;
  out.name = !n.name.empty() ? n.name : !l.name.empty() ? l.name : fmt::format("light{}", index);
  out.type = lightType(file, l, index);
  if (l.color.size() == 3) out.color = {f32(l.color[0]), f32(l.color[1]), f32(l.color[2])};
  out.intensity = f32(l.intensity);  // checked below, then converted
  out.range = f32(l.range);
  out.innerConeAngle = f32(l.spot.innerConeAngle);
  out.outerConeAngle = f32(l.spot.outerConeAngle);
  out.position = glm::vec3(world[3]);
  const glm::vec3 dir = glm::mat3(world) * glm::vec3(0.0f, 0.0f, -1.0f);
  const float len = glm::length(dir);
  if (!(len > 0.0f) || !std::isfinite(len)) {  // e.g. scaled to zero to hide it
    file.warn(who(file, node) + ": the node's transform has no direction; light skipped");
    return std::nullopt;
  }
  out.direction = dir / len;
  const float values[] = {out.color.x, out.color.y,        out.color.z,       out.intensity,
                          out.range,   out.innerConeAngle, out.outerConeAngle};
  for (float v : values)
    if (!std::isfinite(v) || v < 0.0f)
      file.fail(
          fmt::format("light {} ('{}'): a parameter is negative or not finite", index, l.name));
  out.intensity = radiometricIntensity(out.type, l.intensity, units);  // from the double
  return out;
}

}  // namespace ryan::scene_detail
