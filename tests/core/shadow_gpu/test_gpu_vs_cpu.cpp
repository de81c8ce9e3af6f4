// SPDX-License-Identifier: Apache-2.0
// The GPU shadow map against the CPU's exact analytic shadow on the golden
// scenes (in the manner of OpenColorIO's tests/gpu/GPUUnitTest.cpp: the GPU
// result checked against the CPU path with a stated tolerance).
//
// Tolerance, and why: the interiors of lit and shadowed regions must agree
// (both paths test the same segment against the same alpha); the edges
// differ by design, the GPU filtering the shadow map with a 4x4-tap PCF
// (a 3-texel box, 1.5 caster pixels at 2 texels per pixel) where the CPU
// samples the alpha exactly with a bilinear filter. So:
//  - at most 2% of the pixels differ by more than 0.1,
//  - the mean absolute difference is below 0.01,
//  - pixels whose reference neighbourhood (radius kInterior) is uniform (lit,
//    shadowed, or partly shadowed where several lights overlap)
//    differ by less than 1e-3.
// The measured numbers are printed on each run.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "gpu_fixture.h"
#include "reference_shadow.h"

#include "core/shadow/shadow_on_plane.h"

namespace {

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

constexpr int kInterior = 4;

struct Diff {
  double over_01 = 0;  ///< fraction of pixels differing by more than 0.1
  double mean_abs = 0;
  double max_interior = 0;
  double max_abs = 0;
  double shadow_area = 0;  ///< fraction of pixels with reference > 0.5 (a sanity check)
};

Diff compare(const Image& gpu, const Image& ref) {
  Diff d;
  const Roi b = ref.bounds();
  int64_t over = 0;
  double sum = 0, area = 0;
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      const double g = gpu.pixel(x, y)[0], c = ref.pixel(x, y)[0];
      const double e = std::abs(g - c);
      sum += e;
      over += e > 0.1;
      area += c > 0.5;
      d.max_abs = std::max(d.max_abs, e);
      bool uniform = true;
      for (int j = -kInterior; j <= kInterior && uniform; ++j)
        for (int i = -kInterior; i <= kInterior && uniform; ++i) {
          const float* n = b.contains(x + i, y + j) ? ref.pixel(x + i, y + j) : nullptr;
          uniform = n && *n == float(c);
        }
      if (uniform) d.max_interior = std::max(d.max_interior, e);
    }
  const double n = double(b.npixels());
  d.over_01 = double(over) / n;
  d.mean_abs = sum / n;
  d.shadow_area = area / n;
  return d;
}

/// A character-like caster: a soft-edged body and head.
Image character(const Roi& bounds) {
  Image img = disc_caster(bounds, 128, 190, 22);
  for (int y = 60; y < 170; ++y)
    for (int x = 105; x < 151; ++x) {
      float& a = img.pixel(x, y)[3];
      a = std::max(a, y < 64 ? 0.5f : 1.0f);  // a soft lowest row
    }
  for (int y = 60; y < 120; ++y) img.pixel(104, y)[3] = 0.5f;  // an antialiased side
  return img;
}

struct GoldenScene {
  const char* name;
  Scene scene;
};

std::vector<GoldenScene> golden_scenes() {
  std::vector<GoldenScene> g;
  Scene point;  // pinhole camera, point light behind left
  point.camera.fov_deg = 30;
  point.camera.elevation_deg = 20;
  point.camera.centre_x = 128;
  point.camera.centre_y = 128;
  point.ground.level = 60;
  point.lights.push_back({LightKind::Point, {20, 560, 240}});
  g.push_back({"point", point});
  Scene dir;  // orthographic oblique camera, directional light from the front right
  dir.camera.fov_deg = 0;
  dir.camera.elevation_deg = 35;
  dir.ground.level = 60;
  dir.lights.push_back({LightKind::Directional, {-0.6, -1, 0.7}});
  g.push_back({"directional", dir});
  Scene tilted = point;  // tilted, rotated ground, two lights
  tilted.ground.gradient_deg = 25;
  tilted.ground.rotation_deg = 10;
  tilted.ground.lateral = 6;
  tilted.lights.push_back({LightKind::Point, {230, 520, 200}});
  g.push_back({"tilted", tilted});
  return g;
}

class GpuVsCpu : public ::testing::TestWithParam<int> {};

/// With CELFX_SHADOW_GPU_DUMP set, writes caster, GPU and reference side by
/// side as a PGM in the test output folder (for looking at, not compared).
void dump(const std::string& name, const Image& caster, const Image& gpu, const Image& ref) {
  if (!std::getenv("CELFX_SHADOW_GPU_DUMP")) return;
  const Roi b = gpu.bounds();
  const std::string path = std::string(CELFX_TEST_OUT) + "/shadow_gpu_" + name + ".pgm";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) return;
  std::fprintf(f, "P5 %d %d 255\n", 3 * b.width(), b.height());
  for (int y = b.y2 - 1; y >= b.y1; --y)
    for (int k = 0; k < 3; ++k)
      for (int x = b.x1; x < b.x2; ++x) {
        const float v = k == 0 ? caster.cview().sample(x, y, 3) : (k == 1 ? gpu : ref).pixel(x, y)[0];
        std::fputc(int(std::lround(255 * std::clamp(1.0f - v, 0.0f, 1.0f))), f);
      }
  std::fclose(f);
}

void check(const char* against, const char* name, const Image& gpu, const Image& ref) {
  const Diff d = compare(gpu, ref);
  std::printf("%-12s vs %-9s: %.3f%% > 0.1, mean |d| %.5f, max |d| %.3f, interior max %.2g, shadow %.1f%%\n",
              name, against, 100 * d.over_01, d.mean_abs, d.max_abs, d.max_interior, 100 * d.shadow_area);
  EXPECT_GT(d.shadow_area, 0.01) << "the scene casts no shadow to compare";
  EXPECT_LE(d.over_01, 0.02) << name;
  EXPECT_LT(d.mean_abs, 0.01) << name;
  EXPECT_LT(d.max_interior, 1e-3) << name;
}

TEST_P(GpuVsCpu, WithinTheStatedTolerance) {
  CELFX_GPU_OR_SKIP(r);
  const GoldenScene g = golden_scenes()[size_t(GetParam())];
  const Image caster = character(Roi(0, 0, 256, 256));
  const Roi roi(-64, -96, 320, 256);
  Image gpu(roi, 1);
  Status s = r->render(gpu.view(), caster.cview(), g.scene, roi);
  ASSERT_TRUE(s.is_ok()) << s.message();
  const Image ref = reference_shadow(caster.cview(), g.scene, roi);
  dump(g.name, caster, gpu, ref);
  check("reference", g.name, gpu, ref);
  Image cpu(roi, 1);
  s = shadow_on_plane(cpu.view(), caster.cview(), g.scene, roi, 0);
  ASSERT_TRUE(s.is_ok()) << s.message();
  check("CPU path", g.name, gpu, cpu);
}

INSTANTIATE_TEST_SUITE_P(GoldenScenes, GpuVsCpu, ::testing::Values(0, 1, 2),
                         [](const ::testing::TestParamInfo<int>& i) {
                           return std::string(golden_scenes()[size_t(i.param)].name);
                         });

}  // namespace

namespace {

TEST(GpuVsReference, ObjectPlanesBehindTheCharacter) {
  CELFX_GPU_OR_SKIP(r);
  // A light in front (z < 0) casts the shadow back onto the ground behind the
  // billboard and onto two background objects (§4.2.35): a box at depth 80
  // (its matte over the right of the display) and, where that matte does not
  // reach, a second object listed after it at depth 20 overlapping it.
  const Image caster = character(Roi(0, 0, 256, 256));
  const Roi roi(-64, -32, 320, 256);
  Image matte(roi, 2);
  for (int y = 70; y < 256; ++y)
    for (int x = 150; x < 320; ++x) matte.pixel(x, y)[0] = 1.0f;
  for (int y = 100; y < 256; ++y)
    for (int x = 120; x < 200; ++x) matte.pixel(x, y)[1] = 0.8f;
  Scene s;
  s.camera.fov_deg = 0;
  s.camera.elevation_deg = 20;
  s.ground.level = 60;
  s.objects.push_back({matte.cview(), 0, 80.0});
  s.objects.push_back({matte.cview(), 1, 20.0});
  s.lights.push_back({LightKind::Point, {40, 420, -260}});
  s.lights.push_back({LightKind::Directional, {0.7, -0.6, 1}});
  s.lights.push_back({LightKind::Point, {100, 400, 300}});  // behind the objects: lights neither
  Image gpu(roi, 1);
  Status st = r->render(gpu.view(), caster.cview(), s, roi);
  ASSERT_TRUE(st.is_ok()) << st.message();
  const Image ref = reference_shadow(caster.cview(), s, roi);
  dump("objects", caster, gpu, ref);
  check("reference", "objects", gpu, ref);
  Image cpu(roi, 1);
  st = shadow_on_plane(cpu.view(), caster.cview(), s, roi, 0);
  ASSERT_TRUE(st.is_ok()) << st.message();
  check("CPU path", "objects", gpu, cpu);
}

}  // namespace
