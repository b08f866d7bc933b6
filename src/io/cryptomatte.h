// Cryptomatte (Friedman & Jones, "Cryptomatte", 2015; the specification at
// github.com/Psyop/Cryptomatte): ids as the hash of a name, stored as float bits, ranked by
// coverage, with the names in a manifest in the header. docs/output.md "Cryptomatte".
#pragma once

#include <ryan/film.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace ryan::io {

// MurmurHash3_x86_32 of the bytes of `text`.
std::uint32_t murmurHash3(std::string_view text, std::uint32_t seed = 0);

// A name's Cryptomatte id: its MurmurHash3 with bit 23 flipped where the exponent bits are
// all 0 or all 1, so that read as a float it is neither denormal, infinite nor NaN (which a
// compositor's filtering or half conversion would not keep).
std::uint32_t cryptomatteId(std::string_view name);
float cryptomatteFloat(std::uint32_t id);

// One Cryptomatte layer of the film (CryptoObject, CryptoMaterial).
struct CryptoLayer {
  std::string name;                       // the layer: channels NAME00.R ... NAME02.A
  const std::vector<std::string>* names;  // by id
  const std::vector<CryptoRank>* ranks;   // Film::kCryptoRanks per pixel
  // The 7 hex digits naming the layer's header attributes (cryptomatte/KEY/name, ...).
  std::string key() const;
  // {"name": "8 hex digits of its id", ...} of every named id.
  std::string manifest() const;
  // Per pixel, 2 * Film::kCryptoRanks floats: rank r's id (as float bits) then its coverage.
  // Channel NAME0L.RGBA reads floats 4L ... 4L + 3.
  std::vector<float> pixels() const;
};

}  // namespace ryan::io
