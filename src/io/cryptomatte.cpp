// Cryptomatte ids, manifests and pixels (cryptomatte.h).
#include "io/cryptomatte.h"

#include <ryan/hash.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <bit>

namespace ryan::io {

std::uint32_t murmurHash3(std::string_view text, std::uint32_t seed) {
  constexpr std::uint32_t c1 = 0xcc9e2d51u, c2 = 0x1b873593u;
  auto mixBlock = [](std::uint32_t k) { return std::rotl(k * c1, 15) * c2; };
  std::uint32_t h = seed;
  const std::size_t blocks = text.size() / 4;
  for (std::size_t b = 0; b < blocks; ++b) {
    std::uint32_t k = 0;
    for (int i = 3; i >= 0; --i) k = (k << 8) | std::uint8_t(text[b * 4 + std::size_t(i)]);
    h = std::rotl(h ^ mixBlock(k), 13) * 5 + 0xe6546b64u;
  }
  std::uint32_t tail = 0;
  for (std::size_t i = text.size() & 3; i > 0; --i)
    tail = (tail << 8) | std::uint8_t(text[blocks * 4 + i - 1]);
  if (text.size() & 3) h ^= mixBlock(tail);
  h ^= std::uint32_t(text.size());
  return finalise(h, kMurmur3Finaliser);  // every input bit reaches every output bit
}

std::uint32_t cryptomatteId(std::string_view name) {
  std::uint32_t id = murmurHash3(name);
  const std::uint32_t exponent = (id >> 23) & 0xffu;
  if (exponent == 0 || exponent == 0xffu) id ^= 1u << 23;
  return id;
}

float cryptomatteFloat(std::uint32_t id) { return std::bit_cast<float>(id); }

std::string CryptoLayer::key() const {
  return fmt::format("{:08x}", murmurHash3(name)).substr(0, 7);
}

std::string CryptoLayer::manifest() const {
  nlohmann::json m = nlohmann::json::object();
  for (const std::string& n : *names)
    if (!n.empty()) m[n] = fmt::format("{:08x}", cryptomatteId(n));
  return m.dump();
}

std::vector<float> CryptoLayer::pixels() const {
  std::vector<float> ids(names->size());
  for (std::size_t i = 0; i < ids.size(); ++i)
    ids[i] = cryptomatteFloat(cryptomatteId((*names)[i]));
  std::vector<float> out(ranks->size() * 2, 0.0f);
  for (std::size_t r = 0; r < ranks->size(); ++r) {
    const CryptoRank& rank = (*ranks)[r];
    if (!(rank.coverage > 0.0f)) continue;  // unused: id 0, coverage 0
    out[2 * r] = rank.id >= 0 && std::size_t(rank.id) < ids.size() ? ids[rank.id] : 0.0f;
    out[2 * r + 1] = rank.coverage;
  }
  return out;
}

}  // namespace ryan::io
