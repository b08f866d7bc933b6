// Reading a rendered frame back for property tests (tests/golden/*): a mesh node's object id
// in a scene, and an EXR's beauty, depth, normal-x and object-id channels per pixel.
#pragma once

#include <ryan/scene.h>

#include <OpenImageIO/imagebuf.h>

#include "support/exr_values.h"

#include <gtest/gtest.h>
#include <glm/glm.hpp>

#include <filesystem>
#include <string>
#include <vector>

namespace ryan::test {

// The object id (the `id` AOV's value) of mesh node `node` in `scene` (relative to the repo).
inline int objectId(const std::string& scene, const std::string& node) {
  const ryan::Scene s = ryan::loadScene(std::filesystem::path(RYAN_SOURCE_DIR) / scene);
  for (const auto& m : s.meshes)
    if (m.name == node) return m.objectId;
  ADD_FAILURE() << "no mesh node " << node << " in " << scene;
  return -1;
}

// A frame read back from its EXR, row-major from the top: linear RGB, depth (Z), normal x
// (N.X) and object id (id.V); a channel the file lacks reads 0.
struct ExrFrame {
  int w = 0, h = 0;
  std::vector<float> r, g, b, z, id, nx;
  float lum(std::size_t i) const { return 0.2126f * r[i] + 0.7152f * g[i] + 0.0722f * b[i]; }
};

inline ExrFrame readExrFrame(const std::string& file) {
  ExrFrame f;
  OIIO::ImageBuf buf(file);
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    ADD_FAILURE() << file << ": " << buf.geterror();
    return f;
  }
  uintChannelsAsValues(buf);
  const auto& spec = buf.spec();
  f.w = spec.width;
  f.h = spec.height;
  const int cr = spec.channelindex("R"), cg = spec.channelindex("G"), cb = spec.channelindex("B");
  const int cz = spec.channelindex("Z"), ci = spec.channelindex("id.V");
  const int cn = spec.channelindex("N.X");
  std::vector<float> px(std::size_t(spec.nchannels));
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < f.w; ++x) {
      buf.getpixel(x, y, px.data(), int(px.size()));
      auto at = [&](int c) { return c >= 0 ? px[std::size_t(c)] : 0.0f; };
      f.r.push_back(at(cr));
      f.g.push_back(at(cg));
      f.b.push_back(at(cb));
      f.z.push_back(at(cz));
      f.id.push_back(at(ci));
      f.nx.push_back(at(cn));
    }
  return f;
}

// A 4x4 matrix attribute of an EXR's header (worldToNDC, worldToCamera); identity if absent.
inline glm::mat4 readExrMatrix(const std::string& file, const std::string& name) {
  glm::mat4 m(1.0f);
  OIIO::ImageBuf buf(file);
  if (!buf.init_spec(file, 0, 0) || !buf.spec().getattribute(name, OIIO::TypeMatrix44, &m[0][0]))
    ADD_FAILURE() << file << ": no " << name << " attribute";
  return m;
}

}  // namespace ryan::test
