// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <memory>

#include "core/effect/clip_frames.h"
#include "core/image/image.h"

using namespace celfx;

namespace {
// Frames 1 and 2 of clip "K" (frame 2 with a layer "lock1"); counts fetches.
struct FakeInputs final : Inputs {
  mutable int fetches = 0, layer_fetches = 0;
  std::shared_ptr<Image> image = std::make_shared<Image>(Roi{0, 0, 2, 2}, 4);
  bool connected(std::string_view) const override { return true; }
  std::optional<InputImage> fetch(std::string_view, double t, const Roi&) const override {
    ++fetches;
    if (t != 1 && t != 2) return std::nullopt;
    return InputImage{image->cview(), image, true};
  }
  Roi region_of_definition(std::string_view, double) const override { return Roi{0, 0, 2, 2}; }
  std::pair<double, double> frame_range(std::string_view) const override { return {1, 3}; }
  std::optional<InputImage> fetch_layer(std::string_view clip, std::string_view layer, double t, const Roi& r,
                                        bool* fell_back) const override {
    ++layer_fetches;
    const bool has = t == 2 && layer == "lock1";
    if (fell_back) *fell_back = !has;
    return fetch(clip, t, r);
  }
};
}  // namespace

TEST(ClipFrames, FetchesEachFrameAndLayerOnce) {
  FakeInputs in;
  ClipFrames frames(in, "K");
  EXPECT_NE(frames.at(1), nullptr);
  EXPECT_EQ(frames.at(1), frames.at(1));
  EXPECT_EQ(frames.at(3), nullptr);
  EXPECT_EQ(in.fetches, 2);  // frame 1 once
  EXPECT_NE(frames.layer(2, "lock1"), nullptr);
  EXPECT_EQ(frames.layer(1, "lock1"), nullptr);  // the host fell back: no such layer
  EXPECT_EQ(frames.layer(1, "lock1"), nullptr);
  EXPECT_EQ(in.layer_fetches, 2);
}
