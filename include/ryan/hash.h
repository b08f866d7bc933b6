// 32-bit integer finalisers: xor-shift-multiply rounds that spread every input bit over every
// output bit. One definition for the two users: Cryptomatte's MurmurHash3 (its fmix32, which
// the Cryptomatte specification fixes) and the sampler's per-pixel seeds (lowbias32).
#pragma once

#include <cstdint>

namespace ryan {

struct Finaliser {
  unsigned shift0, shift1, shift2;
  std::uint32_t multiply0, multiply1;
};

inline constexpr Finaliser kMurmur3Finaliser{16, 13, 16, 0x85ebca6bu, 0xc2b2ae35u};
inline constexpr Finaliser kLowbias32Finaliser{16, 15, 16, 0x7feb352du, 0x846ca68bu};

constexpr std::uint32_t finalise(std::uint32_t h, const Finaliser& f) {
  h ^= h >> f.shift0;
  h *= f.multiply0;
  h ^= h >> f.shift1;
  h *= f.multiply1;
  h ^= h >> f.shift2;
  return h;
}

}  // namespace ryan
