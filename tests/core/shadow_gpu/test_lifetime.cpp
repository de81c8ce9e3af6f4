// SPDX-License-Identifier: Apache-2.0
// Creating and destroying renderers. Each case runs in a fresh process (a
// death-test child re-executing this program), because destroying a
// renderer terminates the EGL display of the whole process (see below).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "gpu_fixture.h"

namespace {

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

/// Renders a small scene; true when it succeeds and casts a shadow.
bool renders(gpu::ShadowMapRenderer& r) {
  const Image caster = rect_caster(Roi(0, 0, 64, 64), Roi(20, 10, 40, 40));
  Scene s;
  s.camera.fov_deg = 0;
  s.ground.level = 10;
  s.lights.push_back({LightKind::Point, {10, 200, 100}});
  Image out(Roi(0, -40, 64, 64), 1);
  if (!r.render(out.view(), caster.cview(), s, out.bounds())) return false;
  double sum = 0;
  for (int64_t i = 0; i < out.bounds().npixels(); ++i) sum += out.data()[i];
  return sum > 10;
}

bool egl_available() {
  std::string why;
  return shared_renderer(why) != nullptr;
}

// The child leaves with _Exit: once a display is terminated Mesa's driver is
// unloaded, and LeakSanitizer's exit check would report its caches as leaks
// of an unknown module.
TEST(ShadowMapRendererLifetime, CreatesRendersAndDestroys) {
  if (!egl_available()) GTEST_SKIP() << "no EGL / OpenGL ES 3 context here";
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        std::unique_ptr<gpu::ShadowMapRenderer> r;
        bool ok = gpu::ShadowMapRenderer::create(r).is_ok() && renders(*r);
        r->set_max_tile(16);
        ok = ok && renders(*r);
        r.reset();
        std::_Exit(ok ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

bool eight_bit_matches(const Image& caster, const Scene& s, const Image& ref) {
  std::unique_ptr<gpu::ShadowMapRenderer> r;
  gpu::ShadowMapRenderer::Options o;
  o.float_targets = false;
  if (!gpu::ShadowMapRenderer::create(r, o).is_ok() || r->float_output()) return false;
  Image out(ref.bounds(), 1);
  if (!r->render(out.view(), caster.cview(), s, ref.bounds()).is_ok()) return false;
  double max_diff = 0, sum = 0;
  for (int64_t i = 0; i < ref.bounds().npixels(); ++i) {
    max_diff = std::max(max_diff, double(std::abs(out.data()[i] - ref.data()[i])));
    sum += ref.data()[i];
  }
  std::fprintf(stderr, "8-bit vs float: max |d| %.4f (%.2f / 255)\n", max_diff, max_diff * 255);
  // Two passes, each read back to 1/255, of coverage stored to 1/255
  // (measured: 1/255).
  return sum > 100 && max_diff < 2.5 / 255;
}

// The 8-bit path (GPUs without EXT_color_buffer_float: coverage in R8,
// depth from the depth texture, read back as RGBA8) agrees with the float
// path to the 8-bit quantisation, so it meets the same CPU tolerance.
TEST(ShadowMapRendererLifetime, EightBitPathMatchesTheFloatPath) {
  std::string why;
  gpu::ShadowMapRenderer* shared = shared_renderer(why);
  if (!shared) GTEST_SKIP() << "no EGL / OpenGL ES 3 context here: " << why;
  const Image caster = disc_caster(Roi(0, 0, 128, 128), 64, 70, 30);
  Scene s;
  s.camera.fov_deg = 30;
  s.camera.centre_x = s.camera.centre_y = 64;
  s.ground.level = 40;
  for (int i = 0; i < 10; ++i) s.lights.push_back({LightKind::Point, {20.0 + 8 * i, 260, 150}});  // two passes
  const Roi roi(-32, -64, 160, 128);
  Image ref(roi, 1);
  ASSERT_TRUE(shared->render(ref.view(), caster.cview(), s, roi).is_ok());
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(std::_Exit(eight_bit_matches(caster, s, ref) ? 0 : 1), ::testing::ExitedWithCode(0), "");
}

// Destroying one renderer must leave the others working: EglContext never
// terminates the display every context of the process shares.
TEST(ShadowMapRendererLifetime, TwoRenderersOutliveEachOther) {
  if (!egl_available()) GTEST_SKIP() << "no EGL / OpenGL ES 3 context here";
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(
      {
        std::unique_ptr<gpu::ShadowMapRenderer> a;
        std::unique_ptr<gpu::ShadowMapRenderer> b;
        bool ok = gpu::ShadowMapRenderer::create(a).is_ok();
        ok = ok && gpu::ShadowMapRenderer::create(b).is_ok();
        ok = ok && renders(*b);
        a.reset();
        ok = ok && renders(*b);
        std::_Exit(ok ? 0 : 1);
      },
      ::testing::ExitedWithCode(0), "");
}

}  // namespace
