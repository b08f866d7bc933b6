// The object id channel's names as a compositor finds them (docs/output.md "Object names:
// the idManifest"): a rendered frame's idManifest, read with OpenEXR's own API, names every
// object id the pixels hold with the scene's node name.
#include <gtest/gtest.h>

#include <ryan/scene.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIDManifest.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "support/cli.h"
#include "support/files.h"

namespace fs = std::filesystem;

namespace {

using ryan::test::q;
using ryan::test::runCli;
using ryan::test::RunResult;
using ryan::test::scratch;

TEST(ExrIdManifest, NamesEveryObjectIdTheDemoFrameHolds) {
  const fs::path dir = scratch();
  const fs::path demo = fs::path(RYAN_SOURCE_DIR) / "scenes/demo";
  const RunResult r = runCli(q(demo / "shot.yaml") + " -o " + q(dir) +
                             " --resolution 96x54 --spp 1 --format exr -q --aov object_id");
  ASSERT_EQ(r.exitCode, 0) << r.output;

  Imf::InputFile in((dir / "demo.0001.exr").c_str());
  const Imf::Header& header = in.header();
  const Imf::Channel* channel = header.channels().findChannel("id.V");
  ASSERT_NE(channel, nullptr);
  ASSERT_EQ(channel->type, Imf::UINT);
  ASSERT_TRUE(Imf::hasIDManifest(header));
  const Imf::IDManifest manifest(Imf::idManifest(header));
  const std::size_t g = manifest.find("id.V");
  ASSERT_LT(g, manifest.size());
  const Imf::IDManifest::ChannelGroupManifest& group = manifest[g];
  EXPECT_EQ(group.getEncodingScheme(), Imf::IDManifest::ID_SCHEME);

  // The ids the pixels hold, read as OpenEXR stores them.
  const Imath::Box2i box = header.dataWindow();
  const int w = box.max.x - box.min.x + 1, h = box.max.y - box.min.y + 1;
  std::vector<std::uint32_t> ids(std::size_t(w) * h);
  Imf::FrameBuffer frame;
  frame.insert("id.V", Imf::Slice(Imf::UINT, reinterpret_cast<char*>(ids.data()),
                                  sizeof(std::uint32_t), sizeof(std::uint32_t) * w));
  in.setFrameBuffer(frame);
  in.readPixels(box.min.y, box.max.y);
  const std::set<std::uint32_t> seen(ids.begin(), ids.end());

  // The scene's node name per object id (the names CryptoObject hashes).
  std::map<std::uint32_t, std::string> names;
  for (const ryan::Mesh& m : ryan::loadScene(demo / "demo.glb").meshes) names[m.objectId] = m.name;
  ASSERT_GT(seen.size(), 5u) << "the demo's BossCam sees the room's objects";
  for (std::uint32_t id : seen) {
    if (id == 0) continue;  // the background
    const auto entry = group.find(id);
    ASSERT_NE(entry, group.end()) << "id " << id << " has no name in the manifest";
    ASSERT_EQ(entry.text().size(), 1u);
    EXPECT_EQ(entry.text()[0], names.at(id)) << "id " << id;
  }
  // And no id the scene does not have.
  for (auto it = group.begin(); it != group.end(); ++it) EXPECT_EQ(names.count(it.id()), 1u);
}

}  // namespace
