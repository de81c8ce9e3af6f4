// SPDX-License-Identifier: Apache-2.0
// The GPU shadow map against the CPU path on the node's golden inputs: the
// Tux walk frames of tests/data (the ShadowCaster golden cases' character),
// with the scenes the node builds from its parameters (shadow_caster_scene):
// the defaults, a directional light, a tilted ground, overhead virtual
// lights. Same tolerance as test_gpu_vs_cpu.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/io/exr_io.h"
#include "core/shadow/alpha_analysis.h"
#include "core/shadow/shadow_caster.h"
#include "core/shadow/shadow_on_plane.h"
#include "gpu_fixture.h"

namespace {

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

struct Variant {
  const char* name;
  void (*apply)(ShadowCasterParams&);
};

const Variant kVariants[] = {
    {"defaults", [](ShadowCasterParams&) {}},
    {"directional", [](ShadowCasterParams& p) { p.light.kind = LightKind::Directional; }},
    {"tilted", [](ShadowCasterParams& p) {
       p.ground.gradient_deg = 30;
       p.ground.rotation_deg = -15;
       p.light.azimuth_deg = 150;
     }},
    {"overhead", [](ShadowCasterParams& p) {
       p.light.elevation_deg = 85;  // within the threshold: 4 virtual lights
       p.light.distance = 400;
     }},
};

class GoldenInputs : public ::testing::TestWithParam<std::tuple<int, int>> {};

TEST_P(GoldenInputs, GpuMatchesCpuWithinTheTolerance) {
  CELFX_GPU_OR_SKIP(r);
  const auto [frame, variant] = GetParam();
  LayerSet layers;
  const std::string path = std::string(CELFX_TEST_DATA) + "/characters/tux_small/walk-" + std::to_string(frame) + ".png";
  Status s = read_layers(layers, path);
  ASSERT_TRUE(s.is_ok()) << s.message();
  ASSERT_NE(layers.main(), nullptr);
  const ConstImageView character = layers.main()->image.cview();
  ASSERT_EQ(character.nchannels(), 4);
  ShadowCasterParams p;
  kVariants[variant].apply(p);
  ShadowCasterInputs in;
  in.character = character;
  in.display_window = layers.display_window;
  in.analysis = analyse_alpha(character, 3);
  const Scene scene = shadow_caster_scene(p, in);
  const Roi roi = in.display_window.expanded(32);
  Image gpu(roi, 1), cpu(roi, 1);
  s = r->render(gpu.view(), character, scene, roi);
  ASSERT_TRUE(s.is_ok()) << s.message();
  s = shadow_on_plane(cpu.view(), character, scene, roi, 0);
  ASSERT_TRUE(s.is_ok()) << s.message();
  int64_t over = 0, shadowed = 0;
  double sum = 0, max_abs = 0;
  for (int64_t i = 0; i < roi.npixels(); ++i) {
    const double e = std::abs(double(gpu.data()[i]) - double(cpu.data()[i]));
    over += e > 0.1;
    sum += e;
    max_abs = std::max(max_abs, e);
    shadowed += cpu.data()[i] > 0.05f;
  }
  const double n = double(roi.npixels());
  std::printf("walk-%d %-11s: %.3f%% > 0.1, mean |d| %.5f, max |d| %.3f, shadow (> 0.05) %.1f%% (%zu lights)\n", frame,
              kVariants[variant].name, 100.0 * double(over) / n, sum / n, max_abs, 100.0 * double(shadowed) / n,
              scene.lights.size());
  EXPECT_GT(shadowed, 0) << "the scene casts no shadow to compare";
  EXPECT_LE(double(over) / n, 0.02);
  EXPECT_LT(sum / n, 0.01);
}

INSTANTIATE_TEST_SUITE_P(TuxWalk, GoldenInputs, ::testing::Combine(::testing::Values(0, 3), ::testing::Range(0, 4)),
                         [](const ::testing::TestParamInfo<std::tuple<int, int>>& i) {
                           return "walk" + std::to_string(std::get<0>(i.param)) + "_" +
                                  kVariants[std::get<1>(i.param)].name;
                         });

}  // namespace
