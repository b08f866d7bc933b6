// The two forms of `ryanrender inspect` (inspect.h): the JSON of docs/cli.md "inspect"
// (schema 1: keys are only ever added) and the text a reader scans.
#include <ryan/inspect.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <string>

namespace ryan {

namespace {

using nlohmann::json;

json vec(const glm::vec2& v) { return json::array({v.x, v.y}); }
json vec(const glm::vec3& v) { return json::array({v.x, v.y, v.z}); }
json vec(const glm::vec4& v) { return json::array({v.x, v.y, v.z, v.w}); }

json boundsJson(const Bounds& b) {
  if (b.empty()) return nullptr;
  return {{"min", vec(b.min)}, {"max", vec(b.max)}, {"center", vec(b.center())}};
}

json cameraJson(const InspectedCamera& c) {
  return {{"name", c.name},
          {"type", c.type},
          {"eye", vec(c.eye)},
          {"target", vec(c.target)},
          {"up", vec(c.up)},
          {"forward", vec(c.forward)},
          {"fov", c.fovDegrees},
          {"near", c.near},
          {"far", c.far},
          {"filmbox", vec(c.filmbox)},
          {"depth_range", vec(c.depthRange)}};
}

json nodeJson(const InspectedNode& n) {
  json j = {{"index", n.index},         {"name", n.name},
            {"parent", n.parent},       {"depth", n.depth},
            {"mesh", n.mesh},           {"triangles", n.triangles},
            {"vertices", n.vertices},   {"bounds", boundsJson(n.bounds)},
            {"materials", n.materials}, {"camera", n.camera},
            {"light", n.light},         {"joint", n.joint}};
  return j;
}

json skinJson(const InspectedSkin& s) {
  json joints = json::array();
  for (const InspectedJoint& j : s.joints)
    joints.push_back({{"name", j.name},
                      {"node", j.node},
                      {"parent", j.parent.empty() ? json(nullptr) : json(j.parent)},
                      {"position", vec(j.position)}});
  return {{"name", s.name}, {"meshes", s.meshes}, {"joints", joints}};
}

json lackeyJson(const InspectedLackey& l) {
  json terms = json::object();
  for (const TermCount& t : l.terms) terms[t.term] = t.vertices;
  return {{"name", l.name},
          {"parent", l.parent.empty() ? json(nullptr) : json(l.parent)},
          {"deform", l.deform},
          {"path_only", l.pathOnly},
          {"camera", cameraJson(l.camera)},
          {"vertices", terms}};
}

std::string v3(const glm::vec3& v) {
  return fmt::format("({:.4g}, {:.4g}, {:.4g})", v.x, v.y, v.z);
}

std::string cameraLine(const InspectedCamera& c) {
  std::string s = fmt::format("eye {} target {} up {}", v3(c.eye), v3(c.target), v3(c.up));
  if (c.type == "perspective")
    s += fmt::format(" fov {:.4g}", c.fovDegrees);
  else
    s += " orthographic";
  s += fmt::format(" near {:.4g} far {:.4g}", c.near, c.far);
  return s;
}

std::string nodeLine(const InspectedNode& n) {
  std::string s = std::string(std::size_t(2 + 2 * n.depth), ' ') +
                  (n.name.empty() ? fmt::format("(node {})", n.index) : n.name);
  if (n.joint) s += "  [joint]";
  if (n.camera >= 0) s += "  [camera]";
  if (n.light >= 0) s += "  [light]";
  if (n.mesh >= 0) {
    s += fmt::format("  mesh {}, {} triangles", n.mesh, n.triangles);
    std::string mats;
    for (const std::string& m : n.materials)
      mats += (mats.empty() ? "" : ", ") + (m.empty() ? "(default)" : m);
    if (!mats.empty()) s += ", material " + mats;
    if (!n.bounds.empty())
      s += fmt::format("; bounds {} .. {}, centre {}", v3(n.bounds.min), v3(n.bounds.max),
                       v3(n.bounds.center()));
  }
  return s + "\n";
}

}  // namespace

std::string inspectionJson(const Inspection& in) {
  json j;
  j["schema"] = 1;
  j["input"] = in.input.string();
  j["scene"] = in.scene.string();
  j["frame"] = in.frame;
  j["time"] = in.time;
  j["bounds"] = boundsJson(in.bounds);
  j["triangles"] = in.triangles;
  j["vertices"] = in.vertices;
  j["nodes"] = json::array();
  for (const InspectedNode& n : in.nodes) j["nodes"].push_back(nodeJson(n));
  j["cameras"] = json::array();
  for (const InspectedCamera& c : in.cameras) j["cameras"].push_back(cameraJson(c));
  j["lights"] = json::array();
  for (const InspectedLight& l : in.lights)
    j["lights"].push_back({{"name", l.name},
                           {"type", l.type},
                           {"position", vec(l.position)},
                           {"direction", vec(l.direction)},
                           {"color", vec(l.color)},
                           {"intensity", l.intensity}});
  j["animations"] = json::array();
  for (const InspectedAnimation& a : in.animations)
    j["animations"].push_back(
        {{"name", a.name}, {"index", a.index}, {"duration", a.duration}, {"channels", a.channels}});
  j["skins"] = json::array();
  for (const InspectedSkin& s : in.skins) j["skins"].push_back(skinJson(s));
  j["attributes"] = json::array();
  for (const InspectedAttribute& a : in.attributes)
    j["attributes"].push_back(
        {{"name", a.name}, {"components", a.components}, {"meshes", a.meshes}});
  j["boss"] = in.boss ? cameraJson(*in.boss) : json(nullptr);
  j["lackeys"] = json::array();
  for (const InspectedLackey& l : in.lackeys) j["lackeys"].push_back(lackeyJson(l));
  return j.dump(2) + "\n";
}

std::string inspectionText(const Inspection& in) {
  std::string s = fmt::format("{}: frame {} (t = {:.4g} s), {} triangles, {} vertices\n",
                              in.input.string(), in.frame, in.time, in.triangles, in.vertices);
  if (!in.bounds.empty())
    s += fmt::format("bounds {} .. {}, centre {}\n", v3(in.bounds.min), v3(in.bounds.max),
                     v3(in.bounds.center()));
  s += "nodes:\n";
  for (const InspectedNode& n : in.nodes) s += nodeLine(n);
  if (!in.cameras.empty()) s += "cameras:\n";
  for (const InspectedCamera& c : in.cameras) s += fmt::format("  {}: {}\n", c.name, cameraLine(c));
  if (!in.lights.empty()) s += "lights:\n";
  for (const InspectedLight& l : in.lights)
    s += fmt::format("  {}: {} at {} direction {}, intensity {:.4g}\n", l.name, l.type,
                     v3(l.position), v3(l.direction), l.intensity);
  if (!in.animations.empty()) s += "animations:\n";
  for (const InspectedAnimation& a : in.animations)
    s += fmt::format("  {} '{}': {:.4g} s, {} channels\n", a.index, a.name, a.duration, a.channels);
  for (const InspectedSkin& k : in.skins) {
    std::string meshes;
    for (const std::string& m : k.meshes) meshes += (meshes.empty() ? "" : ", ") + m;
    s += fmt::format("skin '{}' (meshes: {}):\n", k.name, meshes.empty() ? "none" : meshes);
    for (const InspectedJoint& j : k.joints)
      s += fmt::format("  {}{} at {}\n", j.name,
                       j.parent.empty() ? std::string() : " (parent " + j.parent + ")",
                       v3(j.position));
  }
  if (!in.attributes.empty()) s += "painted-weight attributes:\n";
  for (const InspectedAttribute& a : in.attributes) {
    std::string meshes;
    for (const std::string& m : a.meshes) meshes += (meshes.empty() ? "" : ", ") + m;
    s += fmt::format("  {} ({} components) on {}\n", a.name, a.components, meshes);
  }
  if (in.boss) s += fmt::format("boss: {}\n", cameraLine(*in.boss));
  for (const InspectedLackey& l : in.lackeys) {
    s += fmt::format("lackey '{}'{}{}: {}\n", l.name, l.deform ? "" : " (shade only)",
                     l.pathOnly ? " (path only)" : "", cameraLine(l.camera));
    std::string terms;
    for (const TermCount& t : l.terms)
      terms += fmt::format("{}{} {}", terms.empty() ? "" : ", ", t.term, t.vertices);
    s += "  vertices: " + terms + "\n";
  }
  return s;
}

}  // namespace ryan
