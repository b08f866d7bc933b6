// Frame output (docs/output.md): EXR with AOV channels and the standard camera attributes
// through OpenEXR's own API, sRGB PNG previews through OpenImageIO (loaded on first use:
// io/oiio_module.h), both written atomically.
#include <ryan/error.h>
#include <ryan/image_io.h>

#include <ryan/srgb.h>

#include "io/oiio_module.h"

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIntAttribute.h>
#include <OpenEXR/ImfMatrixAttribute.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/ImfStandardAttributes.h>
#include <OpenEXR/ImfStringAttribute.h>
#include <OpenEXR/ImfThreading.h>

#include <fcntl.h>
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

namespace ryan {
namespace {

namespace fs = std::filesystem;

// Reserves a unique temporary name beside `file` by creating it (O_EXCL), so a folder we
// cannot write to fails here with the system's reason, before any library is involved.
fs::path createTemp(const fs::path& file) {
  const fs::path dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  std::random_device rd;
  std::mt19937_64 rng((std::uint64_t(rd()) << 32) ^ rd());
  for (int attempt = 0;; ++attempt) {
    const fs::path temp = dir / fmt::format(".{}.tmp-{}-{:08x}", file.filename().string(),
                                            ::getpid(), std::uint32_t(rng()));
    const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd >= 0) {
      ::close(fd);
      return temp;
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

// Interleaved float pixels, `names.size()` channels each, into a scanline EXR: channels whose
// `half` flag is set are stored as half (rounded to nearest, as Imath's half(float) does),
// the rest as float.
void writeExrPixels(const fs::path& file, Imf::Header& header,
                    const std::vector<std::string>& names, const std::vector<char>& half,
                    const std::vector<float>& pixels, int width) {
  // OpenEXR compresses scanline blocks on its own thread pool; size it once, like the cores.
  static const bool pool = [] {
    Imf::setGlobalThreadCount(int(std::max(1u, std::thread::hardware_concurrency())));
    return true;
  }();
  (void)pool;
  const std::size_t nc = names.size(), count = pixels.size() / nc;
  const std::size_t xStride = nc * sizeof(float);
  // OpenEXR's output slices must have the channel's type: the half channels get planes.
  std::vector<std::vector<Imath::half>> planes;
  planes.reserve(nc);
  Imf::FrameBuffer frame;
  for (std::size_t c = 0; c < nc; ++c) {
    header.channels().insert(names[c], Imf::Channel(half[c] ? Imf::HALF : Imf::FLOAT));
    if (!half[c]) {
      frame.insert(names[c], Imf::Slice(Imf::FLOAT, (char*)(pixels.data() + c), xStride,
                                        xStride * std::size_t(width)));
      continue;
    }
    auto& plane = planes.emplace_back(count);
    for (std::size_t i = 0; i < count; ++i) plane[i] = Imath::half(pixels[i * nc + c]);
    frame.insert(names[c], Imf::Slice(Imf::HALF, (char*)plane.data(), sizeof(Imath::half),
                                      sizeof(Imath::half) * std::size_t(width)));
  }
  Imf::OutputFile out(file.c_str(), header);
  out.setFrameBuffer(frame);
  out.writePixels(header.dataWindow().max.y - header.dataWindow().min.y + 1);
}

// EXR channel names are free text, but compositors split layers on '.' and choke on spaces:
// keep [A-Za-z0-9_], replace the rest with '_'.
std::string sanitizeChannel(const std::string& name) {
  std::string out = name.empty() ? std::string("_") : name;
  for (char& c : out)
    if (!((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_'))
      c = '_';
  return out;
}

}  // namespace

void writeAtomically(const fs::path& file, const std::function<void(const fs::path&)>& write) {
  fs::path temp;
  try {
    temp = createTemp(file);
    write(temp);
    fs::rename(temp, file);  // atomic: same folder, hence same filesystem
  } catch (const std::exception& e) {
    if (!temp.empty()) {
      std::error_code ignored;
      fs::remove(temp, ignored);
    }
    // std::filesystem_error's what() repeats the paths; its code's message is the reason.
    const auto* fsError = dynamic_cast<const fs::filesystem_error*>(&e);
    throw RenderError(fmt::format("cannot write {}: {}", file.string(),
                                  fsError ? fsError->code().message() : std::string(e.what())));
  }
}

void writeExr(const fs::path& file, const Film& film, const std::vector<Aov>& aovs,
              const FrameMetadata& meta) {
  writeAtomically(file, [&](const fs::path& temp) {
    checkFilm(film);
    auto wants = [&](Aov a) { return std::find(aovs.begin(), aovs.end(), a) != aovs.end(); };
    const bool depth = wants(Aov::Depth), normal = wants(Aov::Normal), albedo = wants(Aov::Albedo),
               objectId = wants(Aov::ObjectId), weights = wants(Aov::Weights),
               displacement = wants(Aov::Displacement);
    if (depth) checkAov(film, film.depth, "depth");
    if (normal) checkAov(film, film.normal, "normal");
    if (albedo) checkAov(film, film.albedo, "albedo");
    if (objectId) checkAov(film, film.objectId, "object id");
    if (displacement) checkAov(film, film.displacement, "displacement");
    const std::size_t nWeights = weights ? film.weightNames.size() : 0;
    if (weights && film.weights.size() != film.color.size() * nWeights)
      throw std::runtime_error("the weights AOV does not match the film's size and lackeys");

    std::vector<std::string> names{"R", "G", "B", "A"};
    std::vector<char> half(4, 1);  // per channel: stored as half (else float)
    auto add = [&](const char* name, bool isHalf) {
      names.emplace_back(name);
      half.push_back(isHalf);
    };
    if (depth) add("Z", false);  // float: depth needs more than half's 11 bits
    if (normal) {
      add("N.x", true);
      add("N.y", true);
      add("N.z", true);
    }
    if (albedo) {
      add("albedo.R", true);
      add("albedo.G", true);
      add("albedo.B", true);
    }
    if (objectId) add("id", false);  // float: ids are exact integers up to 2^24
    // Weights in [0, 1] would fit half, but float keeps w = 0 exact against tiny weights.
    for (std::size_t j = 0; j < nWeights; ++j) {
      std::string name = "weight." + sanitizeChannel(film.weightNames[j]);
      // Two lackeys whose names sanitise alike: suffix the later one with its index.
      if (std::find(names.begin(), names.end(), name) != names.end()) name += fmt::format("_{}", j);
      names.push_back(name);
      half.push_back(0);
    }
    if (displacement) add("displacement", false);

    const int nc = int(names.size());
    Imf::Header header(film.width, film.height);  // ZIP, increasing Y, square pixels
    header.compression() = Imf::ZIP_COMPRESSION;
    header.insert("Software", Imf::StringAttribute("ryanrender " RYAN_VERSION));
    Imf::addCapDate(header, captureDate());
    // OpenEXR matrices are row-vector (p' = p M); GLM is column-vector (p' = M p), so the
    // file holds M transposed. GLM's column-major storage read row by row is exactly that
    // transpose, hence the raw copy (docs/output.md "Matrix convention").
    auto matrix = [](const glm::mat4& m) {
      Imath::M44f x;
      std::memcpy(&x[0][0], &m[0][0], sizeof x);
      return Imf::M44fAttribute(x);
    };
    header.insert("worldToCamera", matrix(meta.worldToCamera));
    header.insert("worldToNDC", matrix(meta.worldToNDC));
    header.insert("ryanrender:shot", Imf::StringAttribute(meta.shot));
    header.insert("ryanrender:frame", Imf::IntAttribute(meta.frame));

    std::vector<float> pixels(film.color.size() * nc);
    for (std::size_t i = 0; i < film.color.size(); ++i) {
      float* p = &pixels[i * nc];
      for (int c = 0; c < 4; ++c) *p++ = film.color[i][c];
      if (depth) *p++ = film.depth[i];
      if (normal)
        for (int c = 0; c < 3; ++c) *p++ = film.normal[i][c];
      if (albedo)
        for (int c = 0; c < 3; ++c) *p++ = film.albedo[i][c];
      if (objectId) *p++ = film.objectId[i];
      for (std::size_t j = 0; j < nWeights; ++j) *p++ = film.weights[i * nWeights + j];
      if (displacement) *p++ = film.displacement[i];
    }
    writeExrPixels(temp, header, names, half, pixels, film.width);
  });
}

void writePng(const fs::path& file, const Film& film) {
  writeAtomically(file, [&](const fs::path& temp) {
    checkFilm(film);
    std::vector<std::uint8_t> pixels(film.color.size() * 4);
    for (std::size_t i = 0; i < film.color.size(); ++i) {
      const glm::vec4 c = film.color[i];
      // Straight alpha for PNG; where alpha is 0 the background colour is kept as is.
      const float unpremultiply = c.w > 0.0f ? 1.0f / c.w : 1.0f;
      for (int k = 0; k < 3; ++k) pixels[i * 4 + k] = encodeSrgb8(c[k] * unpremultiply);
      pixels[i * 4 + 3] = encodeLinear8(c.w);
    }
    char error[512] = "";
    if (io::oiioWritePng()(temp.c_str(), film.width, film.height, pixels.data(),
                           "ryanrender " RYAN_VERSION, error, sizeof error) != 0)
      throw std::runtime_error(error);
  });
}

}  // namespace ryan
