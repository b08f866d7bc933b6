// Frame output through OpenImageIO (docs/output.md): EXR with AOV channels and the
// standard camera attributes, sRGB PNG previews, both written atomically.
#include <ryan/error.h>
#include <ryan/image_io.h>

#include <ryan/srgb.h>

#include <OpenImageIO/imageio.h>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <stdexcept>
#include <system_error>

namespace ryan {
namespace {

namespace fs = std::filesystem;
using OIIO::TypeDesc;

// Reserves a unique temporary name beside `file` by creating it (O_EXCL), so a folder we
// cannot write to fails here with the system's reason, before OIIO is involved.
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

// Writes interleaved float pixels with `spec` through the named OIIO plugin; the plugin is
// named explicitly because the temporary name's extension is not the final one.
void writeWithOiio(const char* format, const fs::path& file, const OIIO::ImageSpec& spec,
                   TypeDesc dataType, const void* pixels) {
  auto out = OIIO::ImageOutput::create(format);
  if (!out) throw std::runtime_error(OIIO::geterror());
  if (!out->open(file.string(), spec)) throw std::runtime_error(out->geterror());
  if (!out->write_image(dataType, pixels)) {
    const std::string error = out->geterror();
    out->close();
    throw std::runtime_error(error);
  }
  if (!out->close()) throw std::runtime_error(out->geterror());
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
    std::vector<TypeDesc> formats(4, TypeDesc::HALF);
    auto add = [&](const char* name, TypeDesc type) {
      names.emplace_back(name);
      formats.push_back(type);
    };
    int zChannel = -1;
    if (depth) {
      zChannel = int(names.size());
      add("Z", TypeDesc::FLOAT);  // float: depth needs more than half's 11 bits
    }
    if (normal) {
      add("N.x", TypeDesc::HALF);
      add("N.y", TypeDesc::HALF);
      add("N.z", TypeDesc::HALF);
    }
    if (albedo) {
      add("albedo.R", TypeDesc::HALF);
      add("albedo.G", TypeDesc::HALF);
      add("albedo.B", TypeDesc::HALF);
    }
    if (objectId) add("id", TypeDesc::FLOAT);  // float: ids are exact integers up to 2^24
    // Weights in [0, 1] would fit half, but float keeps w = 0 exact against tiny weights.
    for (std::size_t j = 0; j < nWeights; ++j) {
      std::string name = "weight." + sanitizeChannel(film.weightNames[j]);
      // Two lackeys whose names sanitise alike: suffix the later one with its index.
      if (std::find(names.begin(), names.end(), name) != names.end()) name += fmt::format("_{}", j);
      names.push_back(name);
      formats.push_back(TypeDesc::FLOAT);
    }
    if (displacement) add("displacement", TypeDesc::FLOAT);

    const int nc = int(names.size());
    OIIO::ImageSpec spec(film.width, film.height, nc, TypeDesc::HALF);
    spec.channelnames = names;
    spec.channelformats = formats;
    spec.alpha_channel = 3;
    spec.z_channel = zChannel;
    spec.attribute("compression", "zip");
    spec.attribute("Software", "ryanrender " RYAN_VERSION);
    // OpenEXR matrices are row-vector (p' = p M); GLM is column-vector (p' = M p), so the
    // file holds M transposed. GLM's column-major storage read row by row is exactly that
    // transpose, hence the raw copy (docs/output.md "Matrix convention").
    spec.attribute("worldToCamera", OIIO::TypeMatrix44, &meta.worldToCamera[0][0]);
    spec.attribute("worldToNDC", OIIO::TypeMatrix44, &meta.worldToNDC[0][0]);
    spec.attribute("ryanrender:shot", meta.shot);
    spec.attribute("ryanrender:frame", meta.frame);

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
    writeWithOiio("openexr", temp, spec, TypeDesc::FLOAT, pixels.data());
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
    OIIO::ImageSpec spec(film.width, film.height, 4, TypeDesc::UINT8);
    spec.alpha_channel = 3;
    spec.attribute("oiio:ColorSpace", "sRGB");
    // The pixels are already straight-alpha: stop OIIO from un-premultiplying them again.
    spec.attribute("oiio:UnassociatedAlpha", 1);
    spec.attribute("Software", "ryanrender " RYAN_VERSION);
    writeWithOiio("png", temp, spec, TypeDesc::UINT8, pixels.data());
  });
}

}  // namespace ryan
