// What a PNG or JPEG may cost before stb_image decodes it. The texture budget is checked on
// the header's size (gltf_materials.cpp), but the header does not bound everything stb_image
// does: it reallocates its PNG data buffer to whatever length a chunk claims (a 60-byte file can
// ask for 4 GiB), inflates however much the compressed stream produces (a 1x1 PNG can inflate
// to gigabytes), and decodes every scan of a progressive JPEG over the whole image. So the
// structure is walked first: PNG chunks inside the file and image data that inflates to no more
// than its pixels need (glTF 2.0 §3.8.2 allows PNG and JPEG only), JPEG scans counted.
#include <fmt/format.h>
#include <stb_image.h>

#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "scene/gltf_detail.h"

namespace ryan::scene_detail {

namespace {

// A progressive JPEG is decoded scan by scan, each over the whole image: encoders write about
// ten; libjpeg-turbo's tools offer a limit for the same reason.
constexpr int kMaxJpegScans = 100;

std::uint32_t be32(const unsigned char* p) {
  return std::uint32_t(p[0]) << 24 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[2]) << 8 |
         std::uint32_t(p[3]);
}

// Bytes of the filtered scanlines (a filter byte per row) of a w x h pass (PNG §7.2).
std::uint64_t passBytes(std::uint64_t w, std::uint64_t h, std::uint64_t bitsPerPixel) {
  if (w == 0 || h == 0) return 0;
  return h * (1 + (w * bitsPerPixel + 7) / 8);
}

// What the image data of a PNG inflates to when it is what the header says (PNG §8: Adam7).
std::uint64_t pngRawBytes(const unsigned char* ihdr) {
  const std::uint64_t w = be32(ihdr), h = be32(ihdr + 4), depth = ihdr[8];
  const int colour = ihdr[9];
  const std::uint64_t channels = colour == 2 ? 3 : colour == 4 ? 2 : colour == 6 ? 4 : 1;
  const std::uint64_t bpp = channels * depth;
  if (ihdr[12] == 0) return passBytes(w, h, bpp);
  static const int pass[7][4] = {{0, 0, 8, 8}, {4, 0, 8, 8}, {0, 4, 4, 8}, {2, 0, 4, 4},
                                 {0, 2, 2, 4}, {1, 0, 2, 2}, {0, 1, 1, 2}};
  std::uint64_t total = 0;
  for (const auto& p : pass) {
    const std::uint64_t pw = w > std::uint64_t(p[0]) ? (w - p[0] + p[2] - 1) / p[2] : 0;
    const std::uint64_t ph = h > std::uint64_t(p[1]) ? (h - p[1] + p[3] - 1) / p[3] : 0;
    total += passBytes(pw, ph, bpp);
  }
  return total;
}

std::string checkPng(const unsigned char* p, std::size_t n) {
  std::vector<char> idat;
  std::uint64_t raw = 0;
  bool header = false;
  for (std::size_t at = 8; at + 12 <= n;) {
    const std::uint32_t length = be32(p + at);
    const unsigned char* type = p + at + 4;
    if (length > n - at - 12) return "a PNG chunk runs past the end of the image";
    if (!header) {
      if (std::memcmp(type, "IHDR", 4) != 0 || length != 13)
        return "the PNG does not start with IHDR";
      raw = pngRawBytes(p + at + 8);
      header = true;
    } else if (std::memcmp(type, "IDAT", 4) == 0) {
      idat.insert(idat.end(), p + at + 8, p + at + 8 + length);
    } else if (std::memcmp(type, "IEND", 4) == 0) {
      break;
    }
    at += 12 + std::size_t(length);
  }
  if (!header || idat.empty()) return "the PNG has no image data";
  if (raw > std::uint64_t(std::numeric_limits<int>::max())) return "the PNG is too large";
  // Inflate into exactly what the pixels need: a stream that produces more fails here, after
  // at most `raw` bytes, instead of growing stb_image's buffer without end.
  std::vector<char> out(raw);
  if (idat.size() > std::size_t(std::numeric_limits<int>::max()) ||
      stbi_zlib_decode_buffer(out.data(), int(raw), idat.data(), int(idat.size())) < 0)
    return "the PNG's image data is corrupt or inflates to more than its pixels need";
  return {};
}

std::string checkJpeg(const unsigned char* p, std::size_t n) {
  int scans = 0;
  for (std::size_t at = 2; at + 4 <= n;) {
    if (p[at] != 0xff) return {};  // not a marker: stb_image reports the corruption
    const unsigned char marker = p[at + 1];
    if (marker == 0xff || marker == 0x01 || (marker >= 0xd0 && marker <= 0xd7)) {
      at += marker == 0xff ? 1 : 2;  // fill byte, or a marker without a length
      continue;
    }
    if (marker == 0xd9) break;  // EOI
    at += 2 + (std::size_t(p[at + 2]) << 8 | p[at + 3]);
    if (marker != 0xda) continue;
    if (++scans > kMaxJpegScans)
      return fmt::format("the JPEG has more than {} scans", kMaxJpegScans);
    // Entropy-coded data up to the next marker that is not a stuffed 0 or a restart.
    while (at + 1 < n &&
           !(p[at] == 0xff && p[at + 1] != 0 && (p[at + 1] < 0xd0 || p[at + 1] > 0xd7)))
      ++at;
  }
  return {};
}

}  // namespace

std::string imageStructureRefusal(const unsigned char* bytes, std::size_t size) {
  return bytes[0] == 0x89 ? checkPng(bytes, size) : checkJpeg(bytes, size);
}

}  // namespace ryan::scene_detail
