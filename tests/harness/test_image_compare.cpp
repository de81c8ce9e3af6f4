// SPDX-License-Identifier: Apache-2.0
// The comparison helper must catch what it is there to catch.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "core/io/exr_io.h"
#include "tests/harness/image_compare.h"

using namespace celfx;
using namespace celfx::test;

namespace {
LayerSet frame(float value) {
  LayerSet s;
  s.display_window = Roi(0, 0, 10, 10);
  Layer l;
  l.name = "rgba";
  l.channels = {"R", "G", "B", "A"};
  l.image = Image(Roi(0, 0, 10, 10), 4);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x)
      for (int c = 0; c < 4; ++c) l.image.pixel(x, y)[c] = value;
  s.layers.push_back(std::move(l));
  return s;
}
}  // namespace

TEST(ImageCompare, IdenticalPasses) {
  CompareResult r;
  ASSERT_TRUE(compare_layer_sets(r, frame(0.5f), frame(0.5f), {}).is_ok());
  EXPECT_TRUE(r.pass) << r.report();
  ASSERT_EQ(r.channels.size(), 4u);
  EXPECT_EQ(r.channels[0].max_error, 0.0);
}

TEST(ImageCompare, OnePixelOffFailsWithItsPosition) {
  LayerSet a = frame(0.5f), b = frame(0.5f);
  a.layers[0].image.pixel(3, 7)[1] = 0.6f;
  CompareResult r;
  ASSERT_TRUE(compare_layer_sets(r, a, b, {}).is_ok());
  EXPECT_FALSE(r.pass);
  const ChannelStats& g = r.channels[1];
  EXPECT_FALSE(g.pass);
  EXPECT_EQ(g.nfail, 1);
  EXPECT_EQ(g.max_x, 3);
  EXPECT_EQ(g.max_y, 7);
  EXPECT_NEAR(g.max_error, 0.1, 1e-6);
  EXPECT_TRUE(r.channels[0].pass);
  // Allowed by a percentage of failing pixels, refused by a hard limit.
  CompareThresholds loose;
  loose.fail_percent = 1.0;
  ASSERT_TRUE(compare_layer_sets(r, a, b, loose).is_ok());
  EXPECT_TRUE(r.pass);
  loose.hard_fail = 0.05;
  ASSERT_TRUE(compare_layer_sets(r, a, b, loose).is_ok());
  EXPECT_FALSE(r.pass);
}

TEST(ImageCompare, NaNAndStructureMismatchesFail) {
  LayerSet a = frame(0.5f), b = frame(0.5f);
  a.layers[0].image.pixel(0, 0)[0] = NAN;
  CompareResult r;
  CompareThresholds anything;
  anything.fail = 1e9;
  ASSERT_TRUE(compare_layer_sets(r, a, b, anything).is_ok());
  EXPECT_FALSE(r.pass) << "a NaN never matches a number";
  LayerSet c = frame(0.5f);
  c.layers[0].name = "shadow";
  ASSERT_TRUE(compare_layer_sets(r, c, b, anything).is_ok());
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.structure_errors.size(), 2u);
  LayerSet d = frame(0.5f);
  d.display_window = Roi(0, 0, 11, 10);
  ASSERT_TRUE(compare_layer_sets(r, d, b, anything).is_ok());
  EXPECT_FALSE(r.pass);
}

TEST(ImageCompare, WritesDiffImage) {
  LayerSet a = frame(0.5f), b = frame(0.25f);
  const std::string path = std::string(CELFX_TEST_OUT) + "/harness_diff.exr";
  std::filesystem::remove(path);
  ASSERT_TRUE(write_diff_image(path, a, b).is_ok());
  LayerSet d;
  ASSERT_TRUE(read_layers(d, path).is_ok());
  ASSERT_NE(d.find("rgba"), nullptr);
  EXPECT_FLOAT_EQ(d.find("rgba")->image.pixel(5, 5)[2], 0.25f);
}

// --where counts only the pixels the mask channel covers: one bad pixel in a
// 4-pixel shadow is 25% of it, not 1% of the frame.
TEST(ImageCompare, WhereCountsOnlyMaskedPixels) {
  LayerSet a = frame(0.0f), b = frame(0.0f);
  for (LayerSet* s : {&a, &b})
    for (int x = 2; x < 6; ++x) s->layers[0].image.pixel(x, 4)[3] = 1.0f;  // the "shadow": 4 pixels
  a.layers[0].image.pixel(3, 4)[0] = 0.5f;  // inside it
  a.layers[0].image.pixel(8, 8)[1] = 0.5f;  // outside it: not compared
  CompareThresholds t;
  t.fail = 0.1;
  t.fail_percent = 1.0;
  CompareResult r;
  ASSERT_TRUE(compare_layer_sets(r, a, b, t).is_ok());
  EXPECT_TRUE(r.pass) << r.report();  // 1 of 100 pixels in R and in G: within 1%
  t.where = "rgba.A";
  ASSERT_TRUE(compare_layer_sets(r, a, b, t).is_ok());
  EXPECT_FALSE(r.pass) << r.report();
  EXPECT_EQ(r.channels[0].npixels, 4);
  EXPECT_EQ(r.channels[0].nfail, 1);
  EXPECT_TRUE(r.channels[1].pass);  // G's bad pixel lies outside the mask
  t.fail_percent = 30.0;
  ASSERT_TRUE(compare_layer_sets(r, a, b, t).is_ok());
  EXPECT_TRUE(r.pass) << r.report();
  t.where = "nosuch.A";
  ASSERT_TRUE(compare_layer_sets(r, a, b, t).is_ok());
  EXPECT_FALSE(r.pass);
}
