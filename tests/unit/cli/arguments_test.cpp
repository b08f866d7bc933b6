// The command line's string parsers (src/cli/arguments.h, docs/cli.md): what each accepts,
// and that each refusal names the option and the text it got.
#include "cli/arguments.h"

#include <ryan/error.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

namespace ryan {
namespace {

// The InputError message of `f()`, or "" when it does not throw one.
template <class F>
std::string refusal(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Arguments, FrameRanges) {
  FrameRange r = parseFrameRange("12", "--frames");
  EXPECT_EQ(r.first, 12);
  EXPECT_EQ(r.last, 12);
  EXPECT_EQ(r.step, 1);
  r = parseFrameRange("1-240:4", "--frames");
  EXPECT_EQ(r.first, 1);
  EXPECT_EQ(r.last, 240);
  EXPECT_EQ(r.step, 4);
  r = parseFrameRange("-5--2", "--frames");  // a leading '-' is a negative frame
  EXPECT_EQ(r.first, -5);
  EXPECT_EQ(r.last, -2);
  for (const char* bad : {"", "5-2", "1-3:0", "7:2", "a-b", "1-", "1-3:", "1 - 3"}) {
    const std::string m = refusal([&] { parseFrameRange(bad, "--frames"); });
    EXPECT_EQ(m, "--frames: expected N, A-B or A-B:STEP with A <= B and STEP >= 1, got '" +
                     std::string(bad) + "'");
  }
}

TEST(Arguments, FrameLists) {
  using V = std::vector<int>;
  EXPECT_EQ(parseFrameList("1,5,10-20:2", "--frames").numbers, (V{1, 5, 10, 12, 14, 16, 18, 20}));
  // Sorted, each frame once, negative frames and a single range as before.
  EXPECT_EQ(parseFrameList("9,3-5,4,1-9:4,3", "--frames").numbers, (V{1, 3, 4, 5, 9}));
  EXPECT_EQ(parseFrameList("-3--1,-5", "--frames").numbers, (V{-5, -3, -2, -1}));
  EXPECT_EQ(parseFrameList("1-7:3", "--frames").numbers, (V{1, 4, 7}));
  EXPECT_EQ(parseFrameList("12", "--frames").numbers, (V{12}));
  // A bad item is named, with the list it is in.
  for (const std::string list : {"1,5-2,9", "1,,3", "1,", ",1", "1,x", "1,2-4:0"}) {
    const std::string m = refusal([&] { parseFrameList(list, "--frames"); });
    EXPECT_THAT(m, ::testing::StartsWith("--frames: in the list '" + list +
                                         "': expected N, A-B or A-B:STEP"));
  }
  EXPECT_THAT(refusal([] { parseFrameList("1,5-2,9", "--frames"); }),
              ::testing::EndsWith("got '5-2'"));
  // The same refusal as for a range alone when there is no comma.
  EXPECT_EQ(refusal([] { parseFrameList("5-2", "--frames"); }),
            refusal([] { parseFrameRange("5-2", "--frames"); }));
  // A list of more frames than a job renders is refused before it is expanded (counted with
  // its overlaps).
  EXPECT_EQ(refusal([] { parseFrameList("1,-900000000-900000000", "--frames"); }),
            "--frames: '1,-900000000-900000000' is 1800000002 frames in one job; at most "
            "1000000 are allowed");
}

TEST(Arguments, AovLists) {
  const std::vector<Aov> aovs = parseAovList("Z,normal,id,albedo,N,weights,displacement", "--aov");
  EXPECT_EQ(aovs, (std::vector<Aov>{Aov::Depth, Aov::Normal, Aov::ObjectId, Aov::Albedo,
                                    Aov::Weights, Aov::Displacement}));
  EXPECT_EQ(refusal([] { parseAovList("depth,dpeth", "--aov"); }),
            "--aov: unknown AOV 'dpeth' (known: depth, normal, albedo, object_id, weights, "
            "displacement, cryptomatte)");
}

TEST(Arguments, Views) {
  EXPECT_EQ(parseView("boss", "--view").kind, ViewSpec::Kind::Boss);
  EXPECT_EQ(parseView("linear", "--view").kind, ViewSpec::Kind::Linear);
  EXPECT_FALSE(parseView("boss", "--view").weights);
  EXPECT_FALSE(parseView("overview", "--view").weights);
  const ViewSpec weights = parseView("weights", "--view");
  EXPECT_EQ(weights.kind, ViewSpec::Kind::Boss);
  EXPECT_TRUE(weights.weights);
  const ViewSpec overviewWeights = parseView("overview:weights", "--view");
  EXPECT_EQ(overviewWeights.kind, ViewSpec::Kind::Overview);
  EXPECT_TRUE(overviewWeights.weights);
  for (const char* bad : {"weights:overview", "overview:weight", "linear:weights"})
    EXPECT_THROW(parseView(bad, "--view"), InputError) << bad;
  const ViewSpec v = parseView("lackey:side", "--view");
  EXPECT_EQ(v.kind, ViewSpec::Kind::Lackey);
  EXPECT_EQ(v.lackey, "side");
  EXPECT_EQ(refusal([] { parseView("lackey:", "--view"); }),
            "--view: expected boss, weights, linear, overview, overview:weights or lackey:NAME, "
            "got 'lackey:'");
}

TEST(Arguments, Resolutions) {
  const Resolution r = parseResolution("1280x720", "--resolution");
  EXPECT_EQ(r.width, 1280);
  EXPECT_EQ(r.height, 720);
  EXPECT_EQ(parseResolution("65536x1", "--resolution").width, 65536);
  for (const char* bad : {"1280", "1280x", "0x10", "10x65537", "10X10", "10x10x"})
    EXPECT_EQ(refusal([&] { parseResolution(bad, "--resolution"); }),
              "--resolution: expected WxH with 1 <= W, H <= 65536, got '" + std::string(bad) + "'")
        << bad;
}

}  // namespace
}  // namespace ryan
