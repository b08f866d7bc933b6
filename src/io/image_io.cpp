// Frame output (docs/output.md), every file written atomically: EXR with AOV channels, the
// standard camera attributes and the object ids' manifest through OpenEXR's own API; the PNG
// preview through the view transform and OpenImageIO (loaded on first use: io/oiio_module.h).
#include <ryan/error.h>
#include <ryan/image_io.h>
#include <ryan/srgb.h>

#include "io/cryptomatte.h"
#include "io/oiio_module.h"
#include "io/view_transform.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfChromaticities.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIDManifest.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>
#include <glm/gtc/matrix_transform.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <random>
#include <stdexcept>
#include <system_error>
#include <thread>
#include <tuple>

namespace ryan {
namespace {

namespace fs = std::filesystem;
using io::CryptoLayer;

// Reserves a unique temporary name beside `file` by creating it (O_EXCL), so a folder we
// cannot write to fails here with the system's reason, before any library is involved. The
// returned descriptor holds an flock on it until the temporary is renamed or removed: a later job
// tells a live writer's temporary from one a killed process left (isStaleTemporary).
std::pair<fs::path, int> createTemp(const fs::path& file) {
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::random_device rd;
  std::mt19937_64 rng((std::uint64_t(rd()) << 32) ^ rd());
  for (int attempt = 0;; ++attempt) {
    const fs::path temp = dir / fmt::format(".{}.tmp-{}-{:08x}", file.filename().string(),
                                            ::getpid(), std::uint32_t(rng()));
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::flock(fd, LOCK_EX | LOCK_NB);  // just created: nobody else holds it
      return {temp, fd};
    }
    if (errno != EEXIST || attempt > 16) throw std::runtime_error(std::strerror(errno));
  }
}

void checkFilm(const Film& film) {
  if (film.width <= 0 || film.height <= 0)
    throw std::runtime_error(fmt::format("empty film {}x{}", film.width, film.height));
  if (film.color.size() != std::size_t(film.width) * film.height)
    throw std::runtime_error("film colour buffer does not match its size");
}

template <class T>
void checkAov(const Film& film, const std::vector<T>& buffer, const char* name) {
  if (buffer.size() != film.color.size())
    throw std::runtime_error(fmt::format("the {} AOV was asked for but the film has none", name));
}

// EXR channel names are free text, but compositors split them on '.' into pass and channel,
// and choke on spaces: keep [A-Za-z0-9_], replace the rest with '_'.
std::string sanitizeChannel(const std::string& name) {
  std::string out = name.empty() ? std::string("_") : name;
  for (char& c : out)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
      c = '_';
  return out;
}

// The Cryptomatte layers of the film, when asked for: objects, then materials.
std::vector<CryptoLayer> cryptoLayers(const Film& film, const std::vector<Aov>& aovs) {
  if (std::find(aovs.begin(), aovs.end(), Aov::Cryptomatte) == aovs.end()) return {};
  const std::size_t ranks = film.color.size() * Film::kCryptoRanks;
  if (film.cryptoObject.size() != ranks || film.cryptoMaterial.size() != ranks)
    throw std::runtime_error("the cryptomatte AOV was asked for but the film has none");
  return {{"CryptoObject", &film.cryptoObjectNames, &film.cryptoObject},
          {"CryptoMaterial", &film.cryptoMaterialNames, &film.cryptoMaterial}};
}

// One channel of the file: its name and type, and where its value for pixel i sits in the
// film (base[i * stride]).
struct Channel {
  std::string name;
  Imf::PixelType type;
  const float* base;
  std::size_t stride;
};

// The channel of the object id AOV (its IDManifest names it).
constexpr const char* kObjectIdChannel = "id.V";

// The channels of `film` for `aovs`, in the table of docs/output.md. Every AOV is a
// `pass.channel` name: Blender's EXR reader takes the last '.'-token as the channel and
// accepts only one letter (or R/G/B/A-style names) there, so a single-token name such as
// `id` would be dropped ("unknown channel token"); single-value passes use `.V`. `Z` alone
// is the depth channel every reader knows (Blender's Depth pass, Nuke's depth.Z).
// `crypto`: the Cryptomatte layers' pixels, which the channels point into.
std::vector<Channel> exrChannels(const Film& film, const std::vector<Aov>& aovs,
                                 const std::vector<std::vector<float>>& crypto) {
  auto wants = [&](Aov a) { return std::find(aovs.begin(), aovs.end(), a) != aovs.end(); };
  std::vector<Channel> out;
  auto add = [&](std::string name, Imf::PixelType type, const float* base, std::size_t stride) {
    out.push_back({std::move(name), type, base, stride});
  };
  const float* color = &film.color.data()->x;
  for (int c = 0; c < 4; ++c) add(std::string(1, "RGBA"[c]), Imf::HALF, color + c, 4);
  if (wants(Aov::Depth)) {
    checkAov(film, film.depth, "depth");
    add("Z", Imf::FLOAT, film.depth.data(), 1);  // float: depth needs more than 11 bits
  }
  if (wants(Aov::Normal)) {
    checkAov(film, film.normal, "normal");
    for (int c = 0; c < 3; ++c)
      add(std::string("N.") + "XYZ"[c], Imf::HALF, &film.normal.data()->x + c, 3);
  }
  if (wants(Aov::Albedo)) {
    checkAov(film, film.albedo, "albedo");
    for (int c = 0; c < 3; ++c)
      add(std::string("albedo.") + "RGB"[c], Imf::HALF, &film.albedo.data()->x + c, 3);
  }
  if (wants(Aov::ObjectId)) {
    checkAov(film, film.objectId, "object id");
    // UINT: the IDManifest's "id" encoding stores ids in a UINT channel (ImfIDManifest.h).
    add(kObjectIdChannel, Imf::UINT, film.objectId.data(), 1);
  }
  if (wants(Aov::Weights)) {
    const std::size_t n = film.weightNames.size();
    if (film.weights.size() != film.color.size() * n)
      throw std::runtime_error("the weights AOV does not match the film's size and lackeys");
    // Weights in [0, 1] would fit half, but float keeps w = 0 exact against tiny weights.
    for (std::size_t j = 0; j < n; ++j) {
      std::string pass = "weight_" + sanitizeChannel(film.weightNames[j]);
      // Two lackeys whose names sanitise alike: suffix the later one with its index.
      auto taken = [&](const std::string& p) {
        return std::any_of(out.begin(), out.end(), [&](const Channel& c) { return c.name == p; });
      };
      if (taken(pass + ".V")) pass += fmt::format("_{}", j);
      add(pass + ".V", Imf::FLOAT, film.weights.data() + j, n);
    }
  }
  if (wants(Aov::Displacement)) {
    checkAov(film, film.displacement, "displacement");
    add("displacement.V", Imf::FLOAT, film.displacement.data(), 1);
  }
  // Cryptomatte: NAME00, NAME01, NAME02, each R, G, B, A = id, coverage, id, coverage.
  const std::vector<CryptoLayer> layers = cryptoLayers(film, aovs);
  for (std::size_t l = 0; l < layers.size(); ++l)
    for (int part = 0; part < Film::kCryptoRanks / 2; ++part)
      for (int c = 0; c < 4; ++c)
        add(fmt::format("{}{:02}.{}", layers[l].name, part, "RGBA"[c]), Imf::FLOAT,
            crypto[l].data() + part * 4 + c, 2 * Film::kCryptoRanks);
  return out;
}

// The header of each layer, as the Cryptomatte specification names it.
void setCryptoAttributes(Imf::Header& header, const std::vector<CryptoLayer>& layers) {
  for (const CryptoLayer& layer : layers) {
    const std::string prefix = "cryptomatte/" + layer.key() + "/";
    header.insert(prefix + "name", Imf::StringAttribute(layer.name));
    header.insert(prefix + "hash", Imf::StringAttribute("MurmurHash3_32"));
    header.insert(prefix + "conversion", Imf::StringAttribute("uint32_to_float32"));
    header.insert(prefix + "manifest", Imf::StringAttribute(layer.manifest()));
  }
}

// OpenEXR's IDManifest (ImfIDManifest.h) of the object id channel: every object id of the
// scene and its name (Film::cryptoObjectNames), so that a compositor maps the id under the
// cursor to the object. Ids are assigned per node instance when the scene loads, so the
// mapping holds for the whole shot.
void setIdManifest(Imf::Header& header, const Film& film) {
  Imf::IDManifest manifest;
  Imf::IDManifest::ChannelGroupManifest& group = manifest.add(kObjectIdChannel);
  group.setLifetime(Imf::IDManifest::LIFETIME_SHOT);
  group.setHashScheme(Imf::IDManifest::NOTHASHED);
  group.setEncodingScheme(Imf::IDManifest::ID_SCHEME);
  group.setComponent("object");
  for (std::size_t id = 1; id < film.cryptoObjectNames.size(); ++id)
    if (!film.cryptoObjectNames[id].empty()) group.insert(id, film.cryptoObjectNames[id]);
  Imf::addIDManifest(header, Imf::CompressedIDManifest(manifest));
}

// OpenEXR's camera conventions (ImfStandardAttributes.h): camera space is left-handed, +z
// forward (x right, y up); NDC has (0, 0) at the top-left corner of the display window and
// (1, 1) at the bottom-right. Ours (OpenGL's) look down -z and put clip y up in [-1, 1].
glm::mat4 exrWorldToCamera(const FrameMetadata& meta) {
  return glm::scale(glm::mat4(1.0f), glm::vec3(1.0f, 1.0f, -1.0f)) * meta.view;
}

glm::mat4 exrWorldToNdc(const FrameMetadata& meta) {
  // Columns of the clip -> NDC map (before the divide): x' = (x + w) / 2, y' = (w - y) / 2.
  const glm::mat4 clipToNdc(glm::vec4(0.5f, 0.0f, 0.0f, 0.0f), glm::vec4(0.0f, -0.5f, 0.0f, 0.0f),
                            glm::vec4(0.0f, 0.0f, 1.0f, 0.0f), glm::vec4(0.5f, 0.5f, 0.0f, 1.0f));
  return clipToNdc * meta.worldToClip;
}

// OpenEXR matrices are row-vector (p' = p M); GLM is column-vector (p' = M p), so the file
// holds M transposed. GLM's column-major storage read row by row is exactly that transpose,
// hence the raw copy (docs/output.md "Matrix convention").
Imf::M44fAttribute matrix(const glm::mat4& m) {
  Imath::M44f x;
  std::memcpy(&x[0][0], &m[0][0], sizeof x);
  return Imf::M44fAttribute(x);
}

// The capture date as EXR's capDate wants it ("YYYY:MM:DD hh:mm:ss", local time), as
// OpenImageIO wrote it before the renderer wrote EXR itself.
std::string captureDate() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char text[32];
  std::strftime(text, sizeof text, "%Y:%m:%d %H:%M:%S", &local);
  return text;
}

// The header: compression, the camera in OpenEXR's conventions (and in ours, under the
// project's names), the frame rate and the colour space.
Imf::Header exrHeader(const Film& film, const FrameMetadata& meta) {
  Imf::Header header(film.width, film.height);  // increasing Y, square pixels
  header.compression() = Imf::ZIP_COMPRESSION;
  header.insert("Software", Imf::StringAttribute("ryanrender " RYAN_VERSION));
  Imf::addCapDate(header, captureDate());
  header.insert("worldToCamera", matrix(exrWorldToCamera(meta)));
  header.insert("worldToNDC", matrix(exrWorldToNdc(meta)));
  header.insert("ryanrender:worldToEye", matrix(meta.view));
  header.insert("ryanrender:worldToClip", matrix(meta.worldToClip));
  // framesPerSecond is a rational: the nearest fraction (24000/1001 for NTSC's 23.976...).
  Imf::addFramesPerSecond(header, Imf::Rational(meta.fps));
  // Linear Rec.709 / sRGB primaries with the D65 white point.
  Imf::addChromaticities(header, Imf::Chromaticities({0.64f, 0.33f}, {0.30f, 0.60f}, {0.15f, 0.06f},
                                                     {0.3127f, 0.3290f}));
  header.insert("ryanrender:shot", Imf::StringAttribute(meta.shot));
  header.insert("ryanrender:frame", Imf::IntAttribute(meta.frame));
  if (!meta.weightLegend.empty())
    header.insert("ryanrender:weightLegend", Imf::StringAttribute(meta.weightLegend));
  return header;
}

// The channels' pixels into a scanline EXR. Float channels are read straight from the film
// (OpenEXR's slices take a stride); half and UINT ones are converted into planes first, half
// rounded to nearest as Imath's half(float) does.
void writeExrPixels(const fs::path& file, Imf::Header& header, const std::vector<Channel>& channels,
                    int width) {
  // OpenEXR compresses scanline blocks on its own thread pool; size it once, like the cores.
  static const bool pool = [] {
    Imf::setGlobalThreadCount(int(std::max(1u, std::thread::hardware_concurrency())));
    return true;
  }();
  (void)pool;
  const std::size_t count = std::size_t(width) * std::size_t(header.dataWindow().max.y + 1);
  std::vector<std::vector<Imath::half>> halves;
  std::vector<std::vector<std::uint32_t>> uints;
  Imf::FrameBuffer frame;
  for (const Channel& c : channels) {
    header.channels().insert(c.name, Imf::Channel(c.type));
    char* base = nullptr;
    std::size_t xStride = c.stride * sizeof(float);
    if (c.type == Imf::FLOAT) {
      base = const_cast<char*>(reinterpret_cast<const char*>(c.base));  // only read
    } else if (c.type == Imf::HALF) {
      auto& plane = halves.emplace_back(count);
      for (std::size_t i = 0; i < count; ++i) plane[i] = Imath::half(c.base[i * c.stride]);
      base = reinterpret_cast<char*>(plane.data()), xStride = sizeof(Imath::half);
    } else {
      auto& plane = uints.emplace_back(count);
      for (std::size_t i = 0; i < count; ++i) plane[i] = std::uint32_t(c.base[i * c.stride]);
      base = reinterpret_cast<char*>(plane.data()), xStride = sizeof(std::uint32_t);
    }
    frame.insert(c.name, Imf::Slice(c.type, base, xStride, xStride * std::size_t(width)));
  }
  Imf::OutputFile out(file.c_str(), header);
  out.setFrameBuffer(frame);
  out.writePixels(header.dataWindow().max.y - header.dataWindow().min.y + 1);
}

}  // namespace

void writeAtomically(const fs::path& file, const std::function<void(const fs::path&)>& write) {
  fs::path temp;
  int lock = -1;
  try {
    std::tie(temp, lock) = createTemp(file);
    write(temp);
    fs::rename(temp, file);  // atomic: same folder, hence same filesystem
    ::close(lock);
  } catch (const std::exception& e) {
    if (!temp.empty()) {
      std::error_code ignored;
      fs::remove(temp, ignored);
      ::close(lock);
    }
    // std::filesystem_error's what() repeats the paths; its code's message is the reason.
    const auto* fsError = dynamic_cast<const fs::filesystem_error*>(&e);
    throw RenderError(fmt::format("cannot write {}: {}", file.string(),
                                  fsError ? fsError->code().message() : std::string(e.what())));
  }
}

bool isStaleTemporary(const fs::path& temp) {
  struct stat st {};
  if (::lstat(temp.c_str(), &st) != 0 || !S_ISREG(st.st_mode)) return false;
  // Younger than this: maybe a writer between creating its temporary and locking it.
  if (std::time(nullptr) - st.st_mtime < 5) return false;
  const int fd = ::open(temp.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW | O_NONBLOCK);
  if (fd < 0) return false;
  const bool unlocked = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);
  return unlocked;
}

void writeExr(const fs::path& file, const Film& film, const std::vector<Aov>& aovs,
              const FrameMetadata& meta) {
  writeAtomically(file, [&](const fs::path& temp) {
    checkFilm(film);
    const std::vector<CryptoLayer> layers = cryptoLayers(film, aovs);
    std::vector<std::vector<float>> crypto;
    for (const CryptoLayer& layer : layers) crypto.push_back(layer.pixels());
    const std::vector<Channel> channels = exrChannels(film, aovs, crypto);
    Imf::Header header = exrHeader(film, meta);
    setCryptoAttributes(header, layers);
    if (std::find(aovs.begin(), aovs.end(), Aov::ObjectId) != aovs.end())
      setIdManifest(header, film);
    writeExrPixels(temp, header, channels, film.width);
  });
}

void writePng(const fs::path& file, const Film& film, bool keepAlpha, ViewTransform view) {
  writeAtomically(file, [&](const fs::path& temp) {
    checkFilm(film);
    const std::size_t n = film.color.size();
    std::vector<float> rgb(n * 3);
    for (std::size_t i = 0; i < n; ++i) {
      const glm::vec4 c = film.color[i];
      // Opaque: RGB as it is (the background is in it). With alpha: straight alpha, as PNG
      // wants; where alpha is 0 the background colour is kept as is.
      const float unpremultiply = keepAlpha && c.w > 0.0f ? 1.0f / c.w : 1.0f;
      for (int k = 0; k < 3; ++k) rgb[i * 3 + k] = c[k] * unpremultiply;
    }
    io::toDisplay(view, rgb.data(), n);
    const int nc = keepAlpha ? 4 : 3;
    std::vector<std::uint8_t> pixels(n * nc);
    for (std::size_t i = 0; i < n; ++i) {
      for (int k = 0; k < 3; ++k) pixels[i * nc + k] = encodeLinear8(rgb[i * 3 + k]);
      if (keepAlpha) pixels[i * nc + 3] = encodeLinear8(film.color[i].w);
    }
    io::callOiio([&](const io::OiioModule& m, char* error, std::size_t size) {
      return m.writePng(temp.c_str(), film.width, film.height, nc, pixels.data(),
                        "ryanrender " RYAN_VERSION, error, size);
    });
  });
}

}  // namespace ryan
