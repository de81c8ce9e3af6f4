// SPDX-License-Identifier: Apache-2.0
// render_shadow_caster's memory (issue 6): what it holds at its peak beside
// its outputs, and that it gives every buffer back.
#include <gtest/gtest.h>

#include "core/algo/blur_scratch.h"
#include "core/shadow/alpha_analysis.h"
#include "core/shadow/shadow_caster.h"
#include "shadow_test_util.h"

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

namespace {

// Every stage on: simplification, blur, contact hardening, tip fade, lag.
ShadowCasterParams every_stage() {
  ShadowCasterParams p;
  p.light.azimuth_deg = 30;  // in front, low: the shadow falls behind over the frame
  p.light.elevation_deg = 25;
  p.simplification_sigma = 2;
  p.blur_sigma = 3;
  p.softness.light_size = 30;
  p.softness.max_sigma = 12;
  p.range = {0, 200, 0.5};
  p.lag = {1, 0, 2, 3, 0.7};
  return p;
}

}  // namespace

// A character covering most of the frame, its shadow most of the window:
// the scratch in use at the peak is at most 1.5 RGBA frames of the window
// (six single-channel ones; 1.1 measured; the issue allows four frames for
// the whole node), and all of it is given back, the pool keeping at most
// its cap.
TEST(ShadowCasterMemory, PeakIsBoundedAndEverythingIsGivenBack) {
  const Roi display(0, 0, 480, 270);
  const Image rgba = figure_alpha(display, 240, 20, 150, 120, 4);
  ShadowCasterInputs in;
  in.character = rgba.cview();
  in.display_window = display;
  in.analysis = analyse_alpha(rgba.cview(), 3);
  const ShadowCasterParams p = every_stage();
  Image shadow(display, 4), comp(display, 4);
  ShadowCasterOutputs out{shadow.view(), ImageView(), comp.view()};
  const size_t use = scratch_bytes_in_use();
  for (int pass = 0; pass < 2; ++pass) {  // cold pool, then warm
    reset_scratch_peak();
    ASSERT_TRUE(render_shadow_caster(out, in, p, display, 2).is_ok());
    const double frame = double(display.npixels()) * 4 * sizeof(float);
    const double peak = double(scratch_peak_bytes_in_use() - use);
    EXPECT_LE(peak, 1.5 * frame) << "peak " << peak / frame << " RGBA frames";
    EXPECT_GT(peak, 0.25 * frame) << "the test measures the render";
    EXPECT_EQ(scratch_bytes_in_use(), use) << "every buffer given back";
    EXPECT_LE(scratch_bytes_held(), kScratchCapBytes);
  }
  EXPECT_GT(support_of(shadow, 3).npixels(), display.npixels() / 3) << "the shadow covers much of the window";
}
