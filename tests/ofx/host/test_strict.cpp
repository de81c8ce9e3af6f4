// SPDX-License-Identifier: Apache-2.0
// The host's strict mode, itself tested: the golden_strict tests trust it to
// catch what a tiling host (Natron, Nuke) does not forgive, so each thing it
// promises to catch is done on purpose by org.celfx.test.StrictProbe
// (tests/ofx/c_plugin/misbehaving.c), and strict mode must fail it with a
// message naming the action and the clip; the permissive mode must do what
// it says (hand the image over, warn about unwritten pixels).
#include <set>
#include <tuple>

#include "test_support.h"

namespace celfx::host::test {
namespace {

constexpr const char* kProbe = "org.celfx.test.StrictProbe";
enum Mode { kCopy, kFetchInRoD, kFetchInRoI, kFetchInPrefs, kReadOutside, kWriteOutside, kLeaveHalf, kTiles };
const Roi kFrame(0, 0, 37, 23);  // odd sizes: no tile grid divides it

std::unique_ptr<Instance> probe(Mode mode, bool strict) {
  auto inst = make_instance(kProbe);
  EXPECT_TRUE(inst->connect("Source", ClipSource::still(pattern(kFrame, 4))));
  EXPECT_TRUE(inst->set_value("mode", int(mode)));
  inst->set_strict(strict);
  return inst;
}

std::string host_text(const Instance& inst) {
  std::string s;
  for (const Message& m : inst.messages())
    if (m.from_host) s += m.text + "\n";
  return s;
}

// Renders `mode` over `window` in strict mode; the failure's message must
// name `action`, `clip` and `what`.
void expect_strict_failure(Mode mode, const Roi& window, const std::string& action, const std::string& clip,
                           const std::string& what) {
  auto inst = probe(mode, true);
  Image out(kFrame, 4);
  auto r = inst->render(0, 1.0, window, out.view());
  ASSERT_FALSE(r) << "strict mode let mode " << mode << " through";
  const std::string& m = r.status().message();
  for (const std::string& word : {action, clip, what}) EXPECT_TRUE(contains(m, word)) << m;
}

TEST(StrictHost, AFetchOutsideRenderFailsNamingTheActionAndTheClip) {
  for (auto [mode, action] : {std::pair{kFetchInRoD, "OfxImageEffectActionGetRegionOfDefinition"},
                              std::pair{kFetchInRoI, "OfxImageEffectActionGetRegionsOfInterest"},
                              std::pair{kFetchInPrefs, "OfxImageEffectActionGetClipPreferences"}}) {
    SCOPED_TRACE(action);
    expect_strict_failure(mode, kFrame, action, "clip 'Source'", "only the render action may fetch images");
  }
}

TEST(StrictHost, PermissiveModeHandsTheImageOverOutsideRender) {
  // What the default mode says: it forgives the fetch (as a rich host does),
  // the plugin gets its image (the probe then writes R = 1).
  for (Mode mode : {kFetchInRoD, kFetchInRoI, kFetchInPrefs}) {
    auto inst = probe(mode, false);
    Image out(kFrame, 4);
    auto r = inst->render(0, 1.0, kFrame, out.view());
    ASSERT_TRUE(r) << r.status().message();
    EXPECT_EQ(out.pixel(5, 5)[0], 1.0f) << "mode " << mode << ": the fetch got no image";
  }
}

TEST(StrictHost, AReadOutsideTheDeclaredRoIFailsNamingTheClip) {
  const Roi win(10, 6, 20, 14);
  expect_strict_failure(kReadOutside, win, "OfxImageEffectActionRender", "clip 'Source'",
                        "outside the region of interest it declared");
  {  // permissive: the region asked for, as asked (the copy is the source)
    auto inst = probe(kReadOutside, false);
    Image out(kFrame, 4);
    ASSERT_TRUE(inst->render(0, 1.0, win, out.view()));
    auto src = pattern(kFrame, 4);
    EXPECT_LT(max_diff(out.cview(), src->cview(), win), 1e-7);
  }
}

TEST(StrictHost, AWriteOutsideTheRenderWindowFailsNamingTheClip) {
  expect_strict_failure(kWriteOutside, kFrame, "OfxImageEffectActionRender", "clip Output", "outside its render window");
  // Permissive: the whole output image is the plugin's to write.
  Image out(kFrame, 4);
  auto loose = probe(kWriteOutside, false);
  ASSERT_TRUE(loose->render(0, 1.0, kFrame, out.view()));
  EXPECT_LT(max_diff(out.cview(), pattern(kFrame, 4)->cview(), kFrame), 1e-7);
}

TEST(StrictHost, AHoleInTheRenderWindowFailsNamingTheClip) {
  expect_strict_failure(kLeaveHalf, kFrame, "OfxImageEffectActionRender", "clip Output",
                        "unwritten in its render window");
  {  // permissive, with the output check on: it renders, and counts the hole
    auto inst = probe(kLeaveHalf, false);
    inst->set_check_output(true);
    Image out(kFrame, 4);
    ASSERT_TRUE(inst->render(0, 1.0, kFrame, out.view()));
    const int64_t hole = int64_t(kFrame.width()) * (kFrame.height() / 2);  // rows 0..10 of 23
    const std::string said = host_text(*inst);
    EXPECT_TRUE(contains(said, "left " + std::to_string(hole) + " of " + std::to_string(kFrame.npixels()) +
                                   " pixels of the window unwritten"))
        << said;
    EXPECT_TRUE(std::isnan(out.pixel(3, 2)[0]));
    EXPECT_EQ(out.pixel(3, 20)[0], pattern(kFrame, 4)->pixel(3, 20)[0]);
  }
}

TEST(StrictHost, TilesAre2DUnevenSomeOnePixelWideAndCoverTheWindow) {
  auto inst = probe(kTiles, true);
  Image out(kFrame, 4);
  ASSERT_TRUE(inst->render(0, 1.0, kFrame, out.view()));
  // Each pixel holds the window of the tile that wrote it: the tiles tile
  // the frame exactly (a pixel in a tile's window names that tile).
  std::set<std::tuple<int, int, int, int>> tiles;
  for (int y = kFrame.y1; y < kFrame.y2; ++y)
    for (int x = kFrame.x1; x < kFrame.x2; ++x) {
      const float* p = out.pixel(x, y);
      const Roi t{int(p[0]), int(p[1]), int(p[0] + p[2]), int(p[1] + p[3])};
      ASSERT_TRUE(t.contains(x, y)) << "pixel (" << x << "," << y << ") written by a tile that does not hold it";
      tiles.insert({t.x1, t.y1, t.width(), t.height()});
    }
  std::set<int> xs, ys;
  bool one_wide = false, one_high = false, uneven = false;
  for (const auto& [x, y, w, h] : tiles) {
    xs.insert(x);
    ys.insert(y);
    one_wide = one_wide || w == 1;
    one_high = one_high || h == 1;
    uneven = uneven || (w > 1 && kFrame.width() % w != 0);
  }
  EXPECT_GE(xs.size(), 2u) << "tiles are 2D: several columns";
  EXPECT_GE(ys.size(), 2u) << "tiles are 2D: several rows";
  EXPECT_TRUE(one_wide && one_high) << "a tile one pixel wide and one one pixel high";
  EXPECT_TRUE(uneven);
  EXPECT_EQ(inst->render_count(), tiles.size());
  // The same seed and time give the same tiles; another seed others.
  auto again = probe(kTiles, true);
  Image out2(kFrame, 4);
  ASSERT_TRUE(again->render(0, 1.0, kFrame, out2.view()));
  EXPECT_EQ(max_diff(out.cview(), out2.cview(), kFrame), 0.0);
  again->set_strict(true, 7);
  ASSERT_TRUE(again->render(0, 1.0, kFrame, out2.view()));
  EXPECT_GT(max_diff(out.cview(), out2.cview(), kFrame), 0.0);
}

TEST(StrictHost, AWellBehavedPluginGivesTheSamePixelsInBothModes) {
  Image loose(kFrame, 4), strict(kFrame, 4);
  ASSERT_TRUE(probe(kCopy, false)->render(0, 1.0, kFrame, loose.view()));
  auto inst = probe(kCopy, true);
  ASSERT_TRUE(inst->render(0, 1.0, kFrame, strict.view()));
  EXPECT_GT(inst->render_count(), 4u) << "strict mode renders in tiles";
  EXPECT_EQ(max_diff(loose.cview(), strict.cview(), kFrame), 0.0);
}

}  // namespace
}  // namespace celfx::host::test
