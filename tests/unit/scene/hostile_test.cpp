// A glTF written by someone else (a farm renders what others submit): it reads only regular
// files under its own folder or an allowed one, never the working folder, never hangs on a
// FIFO or a device, refuses JSON nested too deep for tinygltf's recursive parser, and keeps
// its decoded textures within the budget. Each case checks the message, and that no file
// outside the allowed folders was opened (FolderWatch).
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <string>

#include "ryan/animation.h"
#include "scene/gltf_detail.h"
#include "support/folder_watch.h"
#include "support/gltf_builder.h"

namespace ryan::test {
namespace {

using ::testing::HasSubstr;
using ::testing::IsEmpty;
using ::testing::Not;
using ::testing::StartsWith;

std::string errorOf(const fs::path& file, const LoadOptions& options = {}) {
  try {
    loadScene(file, options);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// <root>/<tag>/scene/model.gltf whose buffer is `uri`, and <root>/<tag>/outside/x.bin holding
// the real bytes.
struct Layout {
  fs::path dir, scene, outside, gltf;
  Layout(const fs::path& root, const std::string& tag, const std::string& uri,
         const GltfBuilder& b = oneTriangle()) {
    dir = root / tag;
    scene = dir / "scene";
    outside = dir / "outside";
    fs::create_directories(scene);
    fs::create_directories(outside);
    writeFile(outside / "x.bin", b.bin);
    gltf = scene / "model.gltf";
    writeFile(gltf, b.text(uri));
  }
};

TEST(HostileGltf, BufferUriLeadingOutsideTheFolderIsRefused) {
  const fs::path root = testDir();
  int n = 0;
  // As written, and the URI tinygltf hands us (percent escapes decoded).
  for (const auto& [uri, decoded] : std::vector<std::pair<std::string, std::string>>{
           {"../outside/x.bin", "../outside/x.bin"},
           {"..%2Foutside%2Fx.bin", "../outside/x.bin"},
           {"sub/../../outside/x.bin", "sub/../../outside/x.bin"}}) {
    SCOPED_TRACE(uri);
    Layout l(root, std::to_string(n++), uri);
    FolderWatch watch(l.outside);
    EXPECT_EQ(errorOf(l.gltf), l.gltf.string() + ": URI '" + decoded +
                                   "' is outside the folder of the file that names it (only "
                                   "files there and under --allow-read folders are read)");
    EXPECT_THAT(watch.events(), IsEmpty());
  }
}

TEST(HostileGltf, AbsoluteUriIsRefusedWithoutFactsAboutTheFile) {
  // /etc/passwd exists and has a size; the message must say neither.
  const fs::path root = testDir();
  Layout l(root, "abs", "/etc/passwd");
  const std::string msg = errorOf(l.gltf);
  EXPECT_EQ(msg, l.gltf.string() +
                     ": URI '/etc/passwd' is outside the folder of the file that names it "
                     "(only files there and under --allow-read folders are read)");
  Layout m(
      root, "up",
      (fs::path("..") / ".." / ".." / ".." / ".." / ".." / ".." / ".." / ".." / "etc" / "passwd")
          .string());
  EXPECT_THAT(errorOf(m.gltf), HasSubstr("is outside the folder"));
  EXPECT_THAT(errorOf(m.gltf), Not(HasSubstr(std::to_string(fs::file_size("/etc/passwd")))));
  // An absolute path inside the folder is fine.
  Layout in(root, "in", (root / "in" / "scene" / "in.bin").string());
  writeFile(in.scene / "in.bin", oneTriangle().bin);
  EXPECT_EQ(errorOf(in.gltf), "");
}

TEST(HostileGltf, AllowReadLetsAFolderBeRead) {
  Layout l(testDir(), "a", "../outside/x.bin");
  LoadOptions o;
  o.read.allowRead = {l.outside};
  EXPECT_EQ(errorOf(l.gltf, o), "");
  const Scene s = loadScene(l.gltf, o);
  ASSERT_EQ(s.meshes.size(), 1u);
  EXPECT_EQ(s.meshes[0].positions[1], glm::vec3(1, 0, 0));
  // A sibling of the allowed folder is still refused ("outside" is not a prefix match).
  fs::create_directories(l.dir / "outside2");
  writeFile(l.dir / "outside2" / "x.bin", oneTriangle().bin);
  writeFile(l.gltf, oneTriangle().text("../outside2/x.bin"));
  EXPECT_THAT(errorOf(l.gltf, o), HasSubstr("URI '../outside2/x.bin' is outside"));
}

TEST(HostileGltf, MissingUriIsNotLookedUpInTheWorkingFolder) {
  Layout l(testDir(), "a", "x.bin");
  const fs::path cwd = fs::current_path();
  fs::current_path(l.outside);  // holds an x.bin that tinygltf's own callbacks would find
  FolderWatch watch(l.outside);
  const std::string msg = errorOf(l.gltf);
  fs::current_path(cwd);
  EXPECT_THAT(msg, HasSubstr("cannot read an external buffer"));
  EXPECT_THAT(msg, HasSubstr("x.bin"));
  EXPECT_THAT(watch.events(), IsEmpty());
}

TEST(HostileGltf, DotAndDotDotAsBufferAreRefused) {
  const fs::path root = testDir();
  Layout dot(root, "dot", ".");
  EXPECT_EQ(errorOf(dot.gltf), dot.gltf.string() + ": URI '.' is a folder, not a regular file");
  Layout up(root, "up", "..");
  EXPECT_THAT(errorOf(up.gltf), HasSubstr(": URI '..' is outside the folder"));
  Layout empty(root, "sub", "sub/");
  fs::create_directories(empty.scene / "sub");
  EXPECT_THAT(errorOf(empty.gltf), HasSubstr(": URI 'sub/' is a folder, not a regular file"));
}

TEST(HostileGltf, SymlinkInsideLeadingOutIsRefused) {
  const fs::path root = testDir();
  Layout l(root, "file", "link.bin");
  fs::create_symlink(l.outside / "x.bin", l.scene / "link.bin");
  Layout d(root, "dir", "dir/x.bin");
  fs::create_directory_symlink(d.outside, d.scene / "dir");
  FolderWatch watch(l.outside), watchDir(d.outside);
  EXPECT_EQ(errorOf(l.gltf), l.gltf.string() +
                                 ": URI 'link.bin' is outside the folder of the file that names "
                                 "it (only files there and under --allow-read folders are read); "
                                 "it is a symbolic link that leads out");
  EXPECT_THAT(errorOf(d.gltf), HasSubstr("URI 'dir/x.bin' is outside the folder"));
  EXPECT_THAT(watch.events(), IsEmpty());
  EXPECT_THAT(watchDir.events(), IsEmpty());
  // A link that stays inside is fine.
  Layout ok(root, "ok", "inside.bin");
  writeFile(ok.scene / "real.bin", oneTriangle().bin);
  fs::create_symlink(ok.scene / "real.bin", ok.scene / "inside.bin");
  EXPECT_EQ(errorOf(ok.gltf), "");
}

// f() on a thread of its own; when it takes longer than `seconds` the test binary stops with a
// message instead of hanging the suite (a blocked open() cannot be cancelled).
template <class F>
std::string withinSeconds(double seconds, F f) {
  auto result = std::async(std::launch::async, f);
  if (result.wait_for(std::chrono::duration<double>(seconds)) != std::future_status::ready) {
    std::fprintf(stderr, "FAILED: still running after %.0f s (a read that hangs)\n", seconds);
    std::_Exit(1);
  }
  return result.get();
}

TEST(HostileGltf, FifoOrDeviceIsNeverOpenedForReading) {
  const fs::path root = testDir();
  Layout l(root, "pipe", "pipe.bin");
  ASSERT_EQ(::mkfifo((l.scene / "pipe.bin").c_str(), 0600), 0);
  EXPECT_EQ(withinSeconds(5, [&] { return errorOf(l.gltf); }),
            l.gltf.string() + ": URI 'pipe.bin' is a FIFO, not a regular file");

  // The image, the same way.
  GltfBuilder b = oneTriangle();
  b.add("images", {{"uri", "pipe.png"}});
  writeFile(l.gltf, b.text());
  ASSERT_EQ(::mkfifo((l.scene / "pipe.png").c_str(), 0600), 0);
  EXPECT_THAT(withinSeconds(5, [&] { return errorOf(l.gltf); }),
              HasSubstr("URI 'pipe.png' is a FIFO, not a regular file"));

  // The glTF itself.
  const fs::path fifo = l.scene / "scene.gltf";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(withinSeconds(5, [&] { return errorOf(fifo); }),
            fifo.string() + ": cannot open file: is a FIFO, not a regular file");
  EXPECT_EQ(withinSeconds(5, [&] { return errorOf("/dev/zero"); }),
            "/dev/zero: cannot open file: is a character device, not a regular file");

  // A device the user allows is still not read.
  Layout dev(root, "dev", "/dev/zero");
  LoadOptions o;
  o.read.allowRead = {"/dev"};
  EXPECT_THAT(withinSeconds(5, [&] { return errorOf(dev.gltf, o); }),
              HasSubstr("URI '/dev/zero' is a character device, not a regular file"));
}

TEST(HostileGltf, ReadRegularFileRefusesWhatIsNotOne) {
  std::vector<unsigned char> out;
  std::string why;
  EXPECT_FALSE(readRegularFile("/dev/zero", out, why));
  EXPECT_EQ(why, "is a character device, not a regular file");
  EXPECT_FALSE(readRegularFile(testDir(), out, why));
  EXPECT_EQ(why, "is a folder, not a regular file");
  const fs::path f = testDir() / "f";
  writeFile(f, std::string("abc"));
  ASSERT_TRUE(readRegularFile(f, out, why));
  EXPECT_EQ(std::string(out.begin(), out.end()), "abc");
}

std::string nested(int depth) {
  return std::string(std::size_t(depth), '[') + std::string(std::size_t(depth), ']');
}

TEST(HostileGltf, DeeplyNestedJsonIsRefusedBeforeParsing) {
  // ~15,000 levels in a 32 KB file crashed tinygltf's recursive JSON value parser.
  GltfBuilder b = oneTriangle();
  const std::string text = b.text();
  const std::string deep = R"({"extras":)" + nested(15000) + "," + text.substr(1);
  const fs::path dir = testDir();
  writeFile(dir / "deep.gltf", deep);
  const std::string msg = errorOf(dir / "deep.gltf");
  EXPECT_THAT(msg, StartsWith((dir / "deep.gltf").string() + ": JSON nested deeper than 128 "
                                                             "levels (at byte "));
  // Brackets inside strings do not count, and a depth of 100 is fine.
  GltfBuilder ok = oneTriangle();
  ok.j["extras"] = {{"s", std::string(1000, '[') + "\"\\\"{{{"}};
  ok.j["nodes"][0]["extras"] = json::parse(nested(100));
  writeFile(dir / "ok.gltf", ok.text());
  EXPECT_EQ(errorOf(dir / "ok.gltf"), "");
  // In a .glb the JSON chunk is scanned, not the binary one.
  GltfBuilder g = oneTriangle();
  g.j["extensions"] = {{"X", json::parse(nested(200))}};
  const fs::path glb = g.writeGlb(dir, "deep.glb");
  EXPECT_THAT(errorOf(glb), HasSubstr("deep.glb: JSON nested deeper than 128 levels"));
  GltfBuilder bin = oneTriangle();
  bin.view(std::vector<std::uint8_t>(4096, '['));  // BIN chunk full of '['
  EXPECT_EQ(errorOf(bin.writeGlb(dir, "brackets.glb")), "");
}

// A PNG whose header claims w x h pixels; the pixel data is a stub (the budget is checked on
// the header, before any decoding).
std::vector<std::uint8_t> pngHeader(std::uint32_t w, std::uint32_t h) {
  std::vector<std::uint8_t> png = makePng(1, 1, 6, 8, {0, 0, 0, 0});
  for (int k = 0; k < 4; ++k) {
    png[16 + std::size_t(k)] = std::uint8_t(w >> (24 - 8 * k));
    png[20 + std::size_t(k)] = std::uint8_t(h >> (24 - 8 * k));
  }
  return png;
}

TEST(HostileGltf, TextureOverTheMemoryBudgetIsRefusedFromItsHeader) {
  // 16384 x 16384 RGBA is 1 GiB decoded: over the default 512 MiB, refused at once.
  for (bool inBufferView : {false, true}) {
    SCOPED_TRACE(inBufferView);
    GltfBuilder b = oneTriangle();
    const auto png = pngHeader(16384, 16384);
    if (inBufferView)
      b.add("images", {{"bufferView", b.view(png)}, {"mimeType", "image/png"}});
    else
      b.add("images", {{"uri", "data:image/png;base64," + base64(png)}});
    const fs::path dir = testDir();
    writeFile(dir / "big.gltf", b.text());
    const std::string msg = withinSeconds(2, [&] { return errorOf(dir / "big.gltf"); });
    EXPECT_THAT(msg, HasSubstr(": image 0: 16384 x 16384 pixels take 1024 MiB decoded, over the "
                               "texture memory budget (512 MiB for the file's images, 0 MiB used "
                               "by the ones before; --texture-memory MIB raises it)"));
  }
}

TEST(HostileGltf, TextureBudgetCountsEveryImageAndIsSettable) {
  GltfBuilder b = oneTriangle();
  const auto png = makePng(64, 64, 2, 8, std::vector<int>(64 * 64 * 3, 7));  // 16 KiB decoded
  b.add("images", {{"uri", "a.png"}});
  b.add("images", {{"uri", "b.png"}});
  const fs::path dir = testDir();
  writeFile(dir / "a.png", png);
  writeFile(dir / "b.png", png);
  writeFile(dir / "two.gltf", b.text());
  LoadOptions o;
  o.textureBytes = 2 * 64 * 64 * 4;
  EXPECT_EQ(errorOf(dir / "two.gltf", o), "");
  o.textureBytes -= 1;
  EXPECT_THAT(errorOf(dir / "two.gltf", o),
              HasSubstr("image 1 ('b.png'): 64 x 64 pixels take 0 MiB decoded, over the texture "
                        "memory budget"));
}

// The error of a glTF whose only image is `bytes` as a data URI.
std::string imageError(const std::vector<std::uint8_t>& bytes, const std::string& mime) {
  GltfBuilder b = oneTriangle();
  b.add("images", {{"uri", "data:" + mime + ";base64," + base64(bytes)}});
  const fs::path dir = testDir();
  writeFile(dir / "image.gltf", b.text());
  return withinSeconds(10, [&] { return errorOf(dir / "image.gltf"); });
}

TEST(HostileGltf, PngStructureIsCheckedBeforeDecoding) {
  // A chunk claiming 2 GiB: stb_image would reallocate its buffer to it before reading.
  std::vector<std::uint8_t> png = makePng(2, 2, 6, 8, std::vector<int>(16, 1));
  const std::size_t idat = 8 + 25;  // signature + IHDR chunk
  png[idat] = 0x7f;
  EXPECT_THAT(imageError(png, "image/png"),
              HasSubstr("image 0: a PNG chunk runs past the end of the image"));
  // 1 x 1 pixels whose image data inflates to a megabyte: stb_image would inflate all of it.
  std::vector<int> samples(512 * 512 * 4, 0);
  std::vector<std::uint8_t> big = makePng(512, 512, 6, 8, samples);
  for (int k = 0; k < 4; ++k) big[16 + std::size_t(k)] = big[20 + std::size_t(k)] = k == 3;
  EXPECT_THAT(imageError(big, "image/png"),
              HasSubstr("image 0: the PNG's image data is corrupt or inflates to more than its "
                        "pixels need"));
  // The same pixels, honest: decoded.
  EXPECT_EQ(imageError(makePng(1, 1, 6, 8, {1, 2, 3, 4}), "image/png"), "");
  EXPECT_EQ(imageError(makePng(3, 5, 0, 16, std::vector<int>(15, 999)), "image/png"), "");
}

TEST(HostileGltf, JpegScansAreBounded) {
  std::vector<std::uint8_t> jpeg = {0xff, 0xd8,  // SOI, then SOF0: 1 x 1, one component
                                    0xff, 0xc0, 0, 11, 8, 0, 1, 0, 1, 1, 1, 0x11, 0};
  for (int k = 0; k < 101; ++k)  // SOS headers, each followed by one byte of scan data
    jpeg.insert(jpeg.end(), {0xff, 0xda, 0, 8, 1, 1, 0, 0, 0x3f, 0, 0x00});
  jpeg.insert(jpeg.end(), {0xff, 0xd9});
  EXPECT_THAT(imageError(jpeg, "image/jpeg"),
              HasSubstr("image 0: the JPEG has more than 100 scans"));
}

TEST(HostileGltf, OnlyPngAndJpegAreDecoded) {
  // A BMP (stb_image would decode it; glTF allows PNG and JPEG only).
  std::vector<std::uint8_t> bmp = {'B', 'M', 58, 0, 0, 0, 0, 0, 0, 0,   54, 0, 0, 0,  40,
                                   0,   0,   0,  1, 0, 0, 0, 1, 0, 0,   0,  1, 0, 24, 0,
                                   0,   0,   0,  0, 4, 0, 0, 0, 0, 0,   0,  0, 0, 0,  0,
                                   0,   0,   0,  0, 0, 0, 0, 0, 0, 255, 0,  0, 0};
  GltfBuilder b = oneTriangle();
  b.add("images", {{"uri", "data:image/png;base64," + base64(bmp)}});
  const fs::path dir = testDir();
  writeFile(dir / "bmp.gltf", b.text());
  EXPECT_THAT(errorOf(dir / "bmp.gltf"),
              HasSubstr("image 0: cannot decode it (PNG and JPEG are supported)"));
}

TEST(HostileGltf, IndexAccessorWithoutABufferViewIsBounded) {
  // tinygltf 2.7 refuses a primitive's index accessor without a buffer view; the loader does
  // not rely on it (a later tinygltf accepts sparse-only ones), so its own bound is tested on
  // the model directly.
  const std::string text = oneTriangle().text();
  scene_detail::GltfFile file("mem.gltf", {text.begin(), text.end()}, testDir(), {});
  tinygltf::Accessor acc;
  acc.componentType = kUInt;
  acc.type = TINYGLTF_TYPE_SCALAR;
  acc.count = (std::size_t(1) << 24) + 1;
  file.model.accessors.push_back(acc);
  try {
    scene_detail::readIndices(file, 1, "indices of mesh 0 primitive 0", 3);
    ADD_FAILURE() << "read";
  } catch (const InputError& e) {
    EXPECT_STREQ(
        e.what(),
        "mem.gltf: accessor 1 (indices of mesh 0 primitive 0): count 16777217 is too large");
  }
  file.model.accessors.back().count = 6;  // within the bound: zeros
  EXPECT_EQ(scene_detail::readIndices(file, 1, "indices", 3), std::vector<std::uint32_t>(6, 0u));
}

TEST(HostileGltf, InMemoryFileReadsNothingElsewhere) {
  // The fuzz targets' way in: bytes in memory, URIs resolved in a folder of our choosing.
  Layout l(testDir(), "a", "../outside/x.bin");
  const std::string text = oneTriangle().text("../outside/x.bin");
  const std::vector<unsigned char> bytes(text.begin(), text.end());
  try {
    scene_detail::loadAnimatedGltf(scene_detail::GltfFile("mem.gltf", bytes, l.scene, {}));
    ADD_FAILURE() << "loaded";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), StartsWith("mem.gltf: URI '../outside/x.bin' is outside"));
  }
  const std::string ok = oneTriangle().text();
  EXPECT_EQ(scene_detail::loadAnimatedGltf(
                scene_detail::GltfFile("mem.gltf", {ok.begin(), ok.end()}, l.scene, {}))
                .scene.meshes.size(),
            1u);
}

}  // namespace
}  // namespace ryan::test
