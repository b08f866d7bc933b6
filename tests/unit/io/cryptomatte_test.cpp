// Cryptomatte ids and pixels (src/io/cryptomatte.h): the hash is MurmurHash3_x86_32 (its
// published test values), an id is never a denormal, infinite or NaN float, and a layer's
// pixels hold each rank's id and coverage where the specification puts them.
#include "io/cryptomatte.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <bit>
#include <cmath>

namespace ryan::io {
namespace {

TEST(Cryptomatte, MurmurHash3MatchesItsPublishedValues) {
  EXPECT_EQ(murmurHash3(""), 0u);
  EXPECT_EQ(murmurHash3("", 1), 0x514e28b7u);
  EXPECT_EQ(murmurHash3("hello"), 0x248bfa47u);
  EXPECT_EQ(murmurHash3("Hello, world!", 1234), 0xfaf6cdb3u);
  EXPECT_EQ(murmurHash3("The quick brown fox jumps over the lazy dog"), 0x2e4ff723u);
}

TEST(Cryptomatte, IdsAreOrdinaryFloats) {
  int flipped = 0;
  for (int i = 0; i < 4000; ++i) {
    const std::string name = "object_" + std::to_string(i);
    const std::uint32_t hash = murmurHash3(name), id = cryptomatteId(name);
    const std::uint32_t exponent = (hash >> 23) & 0xffu;
    if (exponent == 0 || exponent == 0xffu) {
      ++flipped;
      EXPECT_EQ(id, hash ^ (1u << 23)) << name;
    } else {
      EXPECT_EQ(id, hash) << name;
    }
    EXPECT_TRUE(std::isnormal(cryptomatteFloat(id))) << name;
  }
  // 2 of the 256 exponents are moved: about 31 of 4000 names.
  EXPECT_GT(flipped, 5);
}

TEST(Cryptomatte, LayerPixelsHoldIdThenCoveragePerRank) {
  const std::vector<std::string> names = {"", "Cube", "Sphere"};
  std::vector<CryptoRank> ranks(2 * Film::kCryptoRanks);
  ranks[0] = {2, 0.75f};
  ranks[1] = {1, 0.25f};
  ranks[Film::kCryptoRanks] = {1, 1.0f};
  const CryptoLayer layer{"CryptoObject", &names, &ranks};
  const std::vector<float> px = layer.pixels();
  ASSERT_EQ(px.size(), 4u * Film::kCryptoRanks);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(px[0]), cryptomatteId("Sphere"));
  EXPECT_EQ(px[1], 0.75f);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(px[2]), cryptomatteId("Cube"));
  EXPECT_EQ(px[3], 0.25f);
  for (int r = 2; r < Film::kCryptoRanks; ++r) EXPECT_EQ(px[2 * r] + px[2 * r + 1], 0.0f);
  EXPECT_EQ(std::bit_cast<std::uint32_t>(px[2 * Film::kCryptoRanks]), cryptomatteId("Cube"));
  EXPECT_EQ(px[2 * Film::kCryptoRanks + 1], 1.0f);
  // The manifest names every named id with its 8 hex digits; the key is the layer name's.
  EXPECT_EQ(layer.manifest(), fmt::format("{{\"Cube\":\"{:08x}\",\"Sphere\":\"{:08x}\"}}",
                                          cryptomatteId("Cube"), cryptomatteId("Sphere")));
  EXPECT_EQ(layer.key(), fmt::format("{:08x}", murmurHash3("CryptoObject")).substr(0, 7));
}

}  // namespace
}  // namespace ryan::io
