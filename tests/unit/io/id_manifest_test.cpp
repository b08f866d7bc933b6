// The object id channel's OpenEXR IDManifest (docs/output.md "Object names"), read back with
// OpenEXR's own API the way a compositor would: which channel it describes, how ids are
// encoded, and the name of every object id.
#include <ryan/image_io.h>

#include "io_test_util.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIDManifest.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <gtest/gtest.h>

namespace ryan {
namespace {

using test::ScratchDir;

// A 4x2 film whose pixels see objects 0 (background) to 3; object 2 has no name.
Film objectFilm() {
  Film f;
  f.width = 4;
  f.height = 2;
  f.color.assign(8, glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  f.objectId = {0, 1, 1, 3, 3, 2, 1, 0};
  f.cryptoObjectNames = {"", "Lamp", "", "Duck.001"};
  return f;
}

TEST(IdManifest, NamesEveryObjectIdOfTheUintIdChannel) {
  ScratchDir dir;
  const auto file = dir / "ids.exr";
  writeExr(file, objectFilm(), {Aov::ObjectId}, {});

  Imf::InputFile in(file.c_str());
  const Imf::Header& header = in.header();
  const Imf::Channel* channel = header.channels().findChannel("id.V");
  ASSERT_NE(channel, nullptr);
  EXPECT_EQ(channel->type, Imf::UINT);  // the "id" encoding scheme's channel type
  ASSERT_TRUE(Imf::hasIDManifest(header));
  const Imf::IDManifest manifest(Imf::idManifest(header));
  ASSERT_EQ(manifest.size(), 1u);
  const std::size_t g = manifest.find("id.V");
  ASSERT_LT(g, manifest.size());
  const Imf::IDManifest::ChannelGroupManifest& group = manifest[g];
  EXPECT_EQ(group.getChannels(), std::set<std::string>{"id.V"});
  EXPECT_EQ(group.getEncodingScheme(), Imf::IDManifest::ID_SCHEME);
  EXPECT_EQ(group.getHashScheme(), Imf::IDManifest::NOTHASHED);
  EXPECT_EQ(group.getLifetime(), Imf::IDManifest::LIFETIME_SHOT);
  EXPECT_EQ(group.getComponents(), std::vector<std::string>{"object"});
  ASSERT_EQ(group.size(), 2u);  // the named ids: not the background, not the nameless one
  ASSERT_NE(group.find(1), group.end());
  EXPECT_EQ(group.find(1).text(), std::vector<std::string>{"Lamp"});
  ASSERT_NE(group.find(3), group.end());
  EXPECT_EQ(group.find(3).text(), std::vector<std::string>{"Duck.001"});
  EXPECT_EQ(group.find(2), group.end());
  EXPECT_EQ(group.find(0), group.end());
}

TEST(IdManifest, OnlyWithTheObjectIdAov) {
  ScratchDir dir;
  const auto file = dir / "none.exr";
  writeExr(file, objectFilm(), {}, {});
  Imf::InputFile in(file.c_str());
  EXPECT_FALSE(Imf::hasIDManifest(in.header()));
  EXPECT_EQ(in.header().channels().findChannel("id.V"), nullptr);
}

}  // namespace
}  // namespace ryan
