// The rendered EXR as a compositor reads it (docs/output.md): the standard camera
// attributes agree with where the scene renders, every AOV is a pass Blender's EXR reader
// takes (when Blender is installed), the Cryptomatte layers name the objects and materials
// seen (and Blender's Cryptomatte node picks them), two renders differ only in capDate, and
// the PNG preview is opaque unless asked otherwise.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <ryan/scene.h>

#include <OpenImageIO/imagebuf.h>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include <bit>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "support/cli.h"
#include "support/exr_values.h"
#include "support/files.h"

namespace fs = std::filesystem;
using ::testing::UnorderedElementsAreArray;

namespace {

using ryan::test::q;
using ryan::test::runCli;
using ryan::test::runCommand;
using ryan::test::RunResult;
using ryan::test::scratch;

// A frame read back with OpenImageIO: every channel by name, row-major from the top.
struct Frame {
  int w = 0, h = 0;
  std::vector<std::string> names;
  std::map<std::string, std::vector<float>> channels;
  OIIO::ImageSpec spec;
  const std::vector<float>& operator[](const std::string& name) const {
    static const std::vector<float> none;
    auto it = channels.find(name);
    EXPECT_NE(it, channels.end()) << "no channel " << name;
    return it == channels.end() ? none : it->second;
  }
};

Frame readFrame(const fs::path& file) {
  Frame f;
  OIIO::ImageBuf buf(file.string());
  if (!buf.read(0, 0, true, OIIO::TypeDesc::FLOAT)) {
    ADD_FAILURE() << file << ": " << buf.geterror();
    return f;
  }
  ryan::test::uintChannelsAsValues(buf);
  f.spec = buf.spec();
  f.w = f.spec.width;
  f.h = f.spec.height;
  f.names = f.spec.channelnames;
  std::vector<float> px(std::size_t(f.spec.nchannels));
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < f.w; ++x) {
      buf.getpixel(x, y, px.data(), int(px.size()));
      for (int c = 0; c < f.spec.nchannels; ++c) f.channels[f.names[c]].push_back(px[c]);
    }
  return f;
}

void writeFile(const fs::path& p, const std::string& text) { std::ofstream(p) << text; }

// A glTF of one triangle in the plane z = 0, its positions in `tri.bin` beside it.
void writeTriangle(const fs::path& dir, const glm::vec3 (&v)[3]) {
  std::ofstream(dir / "tri.bin", std::ios::binary).write(reinterpret_cast<const char*>(v), 36);
  const glm::vec3 lo = glm::min(glm::min(v[0], v[1]), v[2]),
                  hi = glm::max(glm::max(v[0], v[1]), v[2]);
  std::ostringstream s;
  s << R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0,"name":"Tri"}],)"
    << R"("meshes":[{"primitives":[{"attributes":{"POSITION":0}}]}],)"
    << R"("buffers":[{"byteLength":36,"uri":"tri.bin"}],"bufferViews":[{"buffer":0,"byteLength":36}],)"
    << R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
    << "\"min\":[" << lo.x << "," << lo.y << "," << lo.z << "],\"max\":[" << hi.x << "," << hi.y
    << "," << hi.z << "]}]}";
  writeFile(dir / "tri.gltf", s.str());
}

// A stored EXR matrix (row-vector convention, p' = p M) applied with the divide by w, as
// Imath's multVecMatrix does.
glm::vec3 transform(const float m[16], const glm::vec3& p) {
  float q[4] = {0, 0, 0, 0};
  for (int c = 0; c < 4; ++c) q[c] = p.x * m[c] + p.y * m[4 + c] + p.z * m[8 + c] + m[12 + c];
  return glm::vec3(q[0], q[1], q[2]) / q[3];
}

// Signed distance of `p` from the line a->b, in the units of its arguments.
float edgeDistance(glm::vec2 a, glm::vec2 b, glm::vec2 p) {
  const glm::vec2 d = b - a;
  return (d.x * (p.y - a.y) - d.y * (p.x - a.x)) / glm::length(d);
}

TEST(ExrCamera, StandardMatricesPutTheSceneWhereItRenders) {
  const fs::path dir = scratch();
  // Seen square-on from z = 3 with a rolled up vector: every point of the triangle is 3 m
  // in front of the camera, and a flipped or mirrored axis would move it in the image.
  const glm::vec3 v[3] = {{-0.6f, -0.4f, 0.0f}, {0.9f, -0.2f, 0.0f}, {0.1f, 0.7f, 0.0f}};
  writeTriangle(dir, v);
  writeFile(dir / "shot.yaml", R"(scene: tri.gltf
shot: tri
frames: {start: 1, end: 1, fps: 30}
render: {resolution: [96, 54], samples: 4, formats: [exr], aovs: [depth, object_id]}
camera: {eye: [0.2, 0.1, 3], target: [0.2, 0.1, 0], up: [0.3, 1, 0], fov: 40, near: 0.1, far: 10}
)");
  RunResult r = runCli(q(dir / "shot.yaml") + " -o " + q(dir / "out") + " -q");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const Frame f = readFrame(dir / "out" / "tri.0001.exr");
  ASSERT_EQ(f.w, 96);
  for (const char* name : {"A", "Z", "id.V"}) ASSERT_TRUE(f.channels.count(name)) << name;
  float toCamera[16], toNdc[16];
  ASSERT_TRUE(f.spec.getattribute("worldToCamera", OIIO::TypeMatrix44, toCamera));
  ASSERT_TRUE(f.spec.getattribute("worldToNDC", OIIO::TypeMatrix44, toNdc));
  int rate[2] = {0, 0};
  ASSERT_TRUE(f.spec.getattribute("framesPerSecond", OIIO::TypeRational, rate));
  EXPECT_EQ(rate[0], 30);
  EXPECT_EQ(rate[1], 1);

  // Camera space: +z forward, so each vertex is at z = 3, the depth the Z channel holds.
  for (const glm::vec3& p : v) EXPECT_NEAR(transform(toCamera, p).z, 3.0f, 1e-5f);
  // The vertices in pixels (NDC (0, 0) top-left, (1, 1) bottom-right).
  glm::vec2 px[3];
  for (int i = 0; i < 3; ++i) px[i] = glm::vec2(transform(toNdc, v[i])) * glm::vec2(f.w, f.h);
  const float winding = edgeDistance(px[0], px[1], px[2]) > 0 ? 1.0f : -1.0f;
  int inside = 0, outside = 0;
  for (int y = 0; y < f.h; ++y)
    for (int x = 0; x < f.w; ++x) {
      const glm::vec2 centre(x + 0.5f, y + 0.5f);
      float nearest = 1e9f;  // signed: > 0 inside the projected triangle
      for (int e = 0; e < 3; ++e)
        nearest = std::min(nearest, winding * edgeDistance(px[e], px[(e + 1) % 3], centre));
      const std::size_t i = std::size_t(y) * f.w + x;
      const std::string at = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")";
      if (nearest > 1.0f) {  // a pixel wholly inside: covered, at depth 3
        ++inside;
        EXPECT_EQ(f["A"][i], 1.0f) << at;
        EXPECT_NEAR(f["Z"][i], 3.0f, 1e-4f) << at;
        EXPECT_EQ(f["id.V"][i], 1.0f) << at;
      } else if (nearest < -1.0f) {  // wholly outside: background
        ++outside;
        EXPECT_EQ(f["A"][i], 0.0f) << at;
        EXPECT_TRUE(std::isinf(f["Z"][i])) << at;
      }
    }
  EXPECT_GT(inside, 300) << "the triangle covers a good part of the frame";
  EXPECT_GT(outside, 1000);
}

// Blender 3.4's reader keeps a channel only when its last '.'-token is one letter (or
// red/green/...): every AOV must come out as an Image-node output holding the same values.
TEST(ExrCompositor, BlenderReadsEveryAovAsAPass) {
  if (runCommand("command -v blender").exitCode != 0)
    GTEST_SKIP() << "blender is not installed: the EXR passes are checked with OpenImageIO only";
  const fs::path dir = scratch();
  const fs::path shot = fs::path(RYAN_SOURCE_DIR) / "scenes/projection/chain.yaml";
  RunResult r = runCli(q(shot) + " -o " + q(dir) + " --resolution 64x36 --spp 1 --format exr -q " +
                       "--aov depth,normal,albedo,object_id,weights,displacement");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const fs::path exr = dir / "chain.0001.exr";
  const Frame frame = readFrame(exr);
  for (const char* name : {"Z", "N.X", "id.V", "weight_side.V", "weight_close.V", "displacement.V"})
    ASSERT_TRUE(frame.channels.count(name)) << name;

  const fs::path script = fs::path(RYAN_SOURCE_DIR) / "tests/e2e/blender_exr_passes.py";
  fs::create_directories(dir / "passes");
  r = runCommand("blender -b --factory-startup --python-exit-code 1 --python " + q(script) +
                 " -- " + q(exr) + " 64 36 " + q(dir / "passes"));
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::HasSubstr("DONE"));
  EXPECT_THAT(r.output, ::testing::Not(::testing::HasSubstr("unknown channel token")));

  // Each Blender output and the file's channels it must hold, in its R, G, B (, A).
  const std::map<std::string, std::vector<std::string>> passes = {
      {"Combined", {"R", "G", "B", "A"}},
      {"Alpha", {"A", "A", "A"}},
      {"Depth", {"Z", "Z", "Z"}},
      {"N", {"N.X", "N.Y", "N.Z"}},
      {"albedo", {"albedo.R", "albedo.G", "albedo.B"}},
      {"id", {"id.V", "id.V", "id.V"}},
      {"weight_side", {"weight_side.V", "weight_side.V", "weight_side.V"}},
      {"weight_close", {"weight_close.V", "weight_close.V", "weight_close.V"}},
      {"displacement", {"displacement.V", "displacement.V", "displacement.V"}},
  };
  std::vector<std::string> seen, want;
  std::istringstream lines(r.output);
  for (std::string line; std::getline(lines, line);)
    if (line.rfind("PASS ", 0) == 0) seen.push_back(line.substr(5, line.find(' ', 5) - 5));
  for (const auto& [name, _] : passes) want.push_back(name);
  EXPECT_THAT(seen, UnorderedElementsAreArray(want)) << r.output;

  for (const auto& [name, sources] : passes) {
    const Frame got = readFrame(dir / "passes" / (name + ".exr"));
    ASSERT_EQ(got.w, frame.w) << name;
    ASSERT_EQ(got.h, frame.h) << name;
    ASSERT_EQ(got.names.size(), 4u) << name;
    const char* rgba[] = {"R", "G", "B", "A"};
    int differ = 0;
    for (std::size_t c = 0; c < sources.size(); ++c)
      for (std::size_t i = 0; i < std::size_t(frame.w) * frame.h; ++i) {
        const float a = frame[sources[c]][i], b = got[rgba[c]][i];
        // The same pixel: equal, +inf (depth where nothing was hit) included.
        if (!(a == b || std::abs(a - b) <= 1e-6f * std::abs(a))) ++differ;
      }
    EXPECT_EQ(differ, 0) << name << ": values differ from the file's " << sources[0] << "...";
  }
}

// The manifests of a frame's Cryptomatte layers: layer name -> (object name -> id).
std::map<std::string, std::map<std::string, std::uint32_t>> cryptoManifests(const Frame& f) {
  std::map<std::string, std::map<std::string, std::uint32_t>> out;
  for (const auto& p : f.spec.extra_attribs) {
    const std::string name = p.name().string();
    if (name.rfind("cryptomatte/", 0) != 0 || name.size() < 12 + 7 + 5 ||
        name.substr(12 + 7) != "/name")
      continue;
    const std::string prefix = name.substr(0, 12 + 7 + 1);
    EXPECT_EQ(f.spec.get_string_attribute(prefix + "hash"), "MurmurHash3_32");
    EXPECT_EQ(f.spec.get_string_attribute(prefix + "conversion"), "uint32_to_float32");
    const auto manifest =
        nlohmann::json::parse(f.spec.get_string_attribute(prefix + "manifest"), nullptr, false);
    EXPECT_TRUE(manifest.is_object()) << prefix;
    auto& layer = out[f.spec.get_string_attribute(name)];
    if (manifest.is_object())
      for (const auto& [key, hex] : manifest.items())
        layer[key] = std::uint32_t(std::stoul(hex.get<std::string>(), nullptr, 16));
  }
  return out;
}

// The coverage pixel `i` of `layer` gives the id `id` (as Blender's matte sums it).
float cryptoCoverage(const Frame& f, const std::string& layer, std::uint32_t id, std::size_t i) {
  float sum = 0.0f;
  for (int part = 0; part < 3; ++part)
    for (const char* pair : {"RG", "BA"}) {
      const std::string base = layer + "0" + std::to_string(part) + ".";
      if (std::bit_cast<std::uint32_t>(f[base + pair[0]][i]) == id) sum += f[base + pair[1]][i];
    }
  return sum;
}

struct CryptoRender {
  fs::path exr;
  Frame frame;
  std::map<std::string, std::map<std::string, std::uint32_t>> manifests;
  std::map<int, std::string> objectName, materialName;  // by object id (id.V)
};

// The demo shot with the object id and Cryptomatte AOVs, and the scene's names per object id.
CryptoRender renderCryptomatte(const fs::path& dir) {
  CryptoRender c;
  const fs::path demo = fs::path(RYAN_SOURCE_DIR) / "scenes/demo";
  RunResult r = runCli(q(demo / "shot.yaml") + " -o " + q(dir) +
                       " --resolution 96x54 --spp 4 --format exr -q --aov object_id,cryptomatte");
  EXPECT_EQ(r.exitCode, 0) << r.output;
  c.exr = dir / "demo.0001.exr";
  c.frame = readFrame(c.exr);
  c.manifests = cryptoManifests(c.frame);
  const ryan::Scene scene = ryan::loadScene(demo / "demo.glb");
  for (const ryan::Mesh& m : scene.meshes) {
    c.objectName[m.objectId] = m.name;
    c.materialName[m.objectId] = scene.materials.at(std::size_t(m.material)).name;
  }
  return c;
}

// Where one object covers a pixel and its neighbours (by id.V), rank 0 of CryptoObject is the
// hash of that object's name with coverage 1, and of CryptoMaterial its material's; every
// pixel's coverage sums to its alpha; the manifests list the names the ids hash.
TEST(ExrCryptomatte, RankZeroIsTheObjectAndMaterialSeen) {
  const CryptoRender c = renderCryptomatte(scratch());
  const Frame& f = c.frame;
  ASSERT_EQ(c.manifests.size(), 2u);
  const auto& objects = c.manifests.at("CryptoObject");
  const auto& materials = c.manifests.at("CryptoMaterial");
  EXPECT_EQ(objects.count("GoldSphere"), 1u);
  EXPECT_EQ(materials.count("Gold"), 1u);
  int interior = 0;
  std::set<std::string> seen;
  for (int y = 1; y + 1 < f.h; ++y)
    for (int x = 1; x + 1 < f.w; ++x) {
      const std::size_t i = std::size_t(y) * f.w + x;
      const std::string at = "pixel (" + std::to_string(x) + ", " + std::to_string(y) + ")";
      float objectSum = 0.0f, materialSum = 0.0f;
      for (int part = 0; part < 3; ++part) {
        const std::string p = std::to_string(part);
        objectSum += f["CryptoObject0" + p + ".G"][i] + f["CryptoObject0" + p + ".A"][i];
        materialSum += f["CryptoMaterial0" + p + ".G"][i] + f["CryptoMaterial0" + p + ".A"][i];
      }
      EXPECT_NEAR(objectSum, f["A"][i], 1e-3f) << at;
      EXPECT_NEAR(materialSum, f["A"][i], 1e-3f) << at;
      const float id = f["id.V"][i];
      bool same = id > 0.0f;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) same = same && f["id.V"][i + dy * f.w + dx] == id;
      if (!same) continue;
      ++interior;
      const std::string object = c.objectName.at(int(id)), material = c.materialName.at(int(id));
      seen.insert(object);
      ASSERT_EQ(objects.count(object), 1u) << object;
      ASSERT_EQ(materials.count(material), 1u) << material;
      EXPECT_EQ(std::bit_cast<std::uint32_t>(f["CryptoObject00.R"][i]), objects.at(object)) << at;
      EXPECT_NEAR(f["CryptoObject00.G"][i], 1.0f, 1e-6f) << at << " " << object;
      EXPECT_EQ(std::bit_cast<std::uint32_t>(f["CryptoMaterial00.R"][i]), materials.at(material))
          << at;
      EXPECT_NEAR(f["CryptoMaterial00.G"][i], 1.0f, 1e-6f) << at << " " << material;
    }
  EXPECT_GT(interior, 1500);
  EXPECT_GT(seen.size(), 5u) << "the demo's BossCam sees the room's objects";
}

// Blender's Cryptomatte node (source: Image) finds both layers in the file's metadata and,
// given an object's or material's name (which it hashes itself), mattes exactly the coverage
// the file holds for that id.
TEST(ExrCryptomatte, BlenderPicksObjectsAndMaterialsByName) {
  if (runCommand("command -v blender").exitCode != 0)
    GTEST_SKIP() << "blender is not installed: the Cryptomatte is checked with OpenImageIO only";
  const fs::path dir = scratch();
  const CryptoRender c = renderCryptomatte(dir);
  const std::vector<std::pair<std::string, std::string>> mattes = {
      {"CryptoObject", "GoldSphere"}, {"CryptoObject", "Table"}, {"CryptoMaterial", "Wall"}};
  std::string args;
  for (const auto& [layer, name] : mattes) args += " " + layer + ":" + name;
  const fs::path script = fs::path(RYAN_SOURCE_DIR) / "tests/e2e/blender_cryptomatte.py";
  RunResult r = runCommand("blender -b --factory-startup --python-exit-code 1 --python " +
                           q(script) + " -- " + q(c.exr) + " 96 54 " + q(dir) + args);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_THAT(r.output, ::testing::HasSubstr("LAYERS CryptoObject CryptoMaterial"));
  EXPECT_THAT(r.output, ::testing::HasSubstr("DONE"));
  for (const auto& [layer, name] : mattes) {
    const Frame matte = readFrame(dir / (layer + "_" + name + ".exr"));
    ASSERT_EQ(matte.w, c.frame.w) << name;
    const std::uint32_t id = c.manifests.at(layer).at(name);
    int differ = 0, covered = 0;
    for (std::size_t i = 0; i < std::size_t(matte.w) * matte.h; ++i) {
      const float want = cryptoCoverage(c.frame, layer, id, i);
      covered += want > 0.5f;
      if (std::abs(matte["R"][i] - want) > 1e-4f) ++differ;
    }
    EXPECT_GT(covered, 3) << name << " is in view";  // the sphere: 7 pixels at 96x54
    EXPECT_EQ(differ, 0) << layer << " " << name << ": Blender's matte differs from the file's";
  }
}

// docs/output.md: renders of one frame differ only in the EXR's capDate (the time it was
// written, which OpenImageIO calls DateTime); the PNG has no time stamp.
TEST(ExrBytes, RendersOfAFrameDifferOnlyInCapDate) {
  const fs::path dir = scratch();
  const fs::path shot = fs::path(RYAN_SOURCE_DIR) / "scenes/demo/shot.yaml";
  std::string exr[2], png[2];
  for (int run = 0; run < 2; ++run) {
    if (run == 1) std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a new second
    const fs::path out = dir / std::to_string(run);
    RunResult r = runCli(q(shot) + " -o " + q(out) + " --resolution 32x18 --spp 1 -q");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    exr[run] = ryan::test::fileBytes(out / "demo.0001.exr");
    png[run] = ryan::test::fileBytes(out / "demo.0001.png");
  }
  EXPECT_EQ(png[0], png[1]);
  ASSERT_EQ(exr[0].size(), exr[1].size());
  EXPECT_NE(exr[0], exr[1]) << "a second later capDate differs";
  // An EXR attribute is: name NUL, type NUL, int32 size, value. Blank capDate's value.
  const std::string head = std::string("capDate") + '\0' + "string" + '\0';
  for (std::string& bytes : exr) {
    const std::size_t at = bytes.find(head);
    ASSERT_NE(at, std::string::npos) << "no capDate attribute";
    const std::size_t value = at + head.size() + 4;
    ASSERT_EQ(bytes[value + 4], ':') << "YYYY:MM:DD hh:mm:ss";
    bytes.replace(value, 19, 19, '-');
  }
  EXPECT_EQ(exr[0], exr[1]) << "the EXRs differ in more than capDate";
}

// The preview is opaque RGB unless the shot asks for alpha (render.png_alpha).
TEST(PngPreview, OpaqueUnlessTheShotAsksForAlpha) {
  const fs::path dir = scratch();
  const std::string scene = (fs::path(RYAN_SOURCE_DIR) / "scenes/demo/demo.glb").string();
  for (const bool alpha : {false, true}) {
    const fs::path shot = dir / (alpha ? "alpha.yaml" : "opaque.yaml");
    writeFile(shot, "scene: " + scene +
                        "\ncamera: {node: BossCam}\nrender:\n  resolution: [32, 18]\n" +
                        "  samples: 1\n  formats: [png, exr]\n  background: [0.2, 0.4, 0.6]\n" +
                        (alpha ? "  png_alpha: true\n" : ""));
    RunResult r = runCli(q(shot) + " -o " + q(dir / "out") + " -q");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const fs::path stem = dir / "out" / shot.stem();
    const Frame png = readFrame(stem.string() + ".0001.png");
    ASSERT_EQ(png.spec.nchannels, alpha ? 4 : 3);
    const Frame exr = readFrame(stem.string() + ".0001.exr");
    ASSERT_EQ(exr["A"].size(), png["R"].size());
    // Opaque: where only the background is seen the PNG shows the background colour,
    // sRGB-encoded (OpenImageIO reads the 8-bit codes back as code / 255).
    auto srgb = [](float l) { return 1.055f * std::pow(l, 1.0f / 2.4f) - 0.055f; };
    int background = 0;
    for (std::size_t i = 0; i < exr["A"].size(); ++i) {
      if (exr["A"][i] != 0.0f) continue;
      ++background;
      if (alpha) {
        EXPECT_EQ(png["A"][i], 0.0f);
      } else {
        EXPECT_NEAR(png["R"][i], srgb(0.2f), 0.6f / 255);
        EXPECT_NEAR(png["G"][i], srgb(0.4f), 0.6f / 255);
        EXPECT_NEAR(png["B"][i], srgb(0.6f), 0.6f / 255);
      }
    }
    EXPECT_GT(background, 0) << "the demo's BossCam sees some background";
  }
}

}  // namespace
