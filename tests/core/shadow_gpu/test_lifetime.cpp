// SPDX-License-Identifier: Apache-2.0
// Creating and destroying renderers. Each case runs in a fresh process (a
// death-test child re-executing this program), because destroying a
// renderer terminates the EGL display of the whole process (see below).
#include <gtest/gtest.h>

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

// Known problem, for core/gpu: EglContext's destructor calls eglTerminate on
// the display every context of the process shares, so destroying one
// renderer (or any EglContext) makes every other one fail in eglMakeCurrent.
// Enable once EglContext counts its users per display.
TEST(ShadowMapRendererLifetime, DISABLED_TwoRenderersOutliveEachOther) {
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
