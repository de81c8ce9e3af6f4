// SPDX-License-Identifier: Apache-2.0
// Timings of the GPU path (reported, not tested: DISABLED_, run with
// --gtest_also_run_disabled_tests --gtest_filter='*Timing*').
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>

#include "core/shadow/shadow_on_plane.h"
#include "gpu_fixture.h"

namespace {

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

void time_frame(gpu::ShadowMapRenderer& r, int w, int h, int nlights) {
  // A character a third of the frame high standing at its bottom quarter.
  const Roi frame(0, 0, w, h);
  Image caster(frame, 4);
  const Image body = disc_caster(frame, w * 0.5, h * 0.5, h / 6.0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) caster.pixel(x, y)[3] = body.pixel(x, y)[3];
  Scene s;
  s.camera.fov_deg = 30;
  s.camera.centre_x = w / 2.0;
  s.camera.centre_y = h / 2.0;
  s.ground.level = h / 3.0;
  for (int i = 0; i < nlights; ++i) s.lights.push_back({LightKind::Point, {w * 0.2 + 20 * i, h * 1.2, h * 0.8}});
  Image out(frame, 1);
  ASSERT_TRUE(r.render(out.view(), caster.cview(), s, frame).is_ok());  // warm: allocations, shader JIT
  // The best of 5 runs of each (the machine may be shared).
  double ms = 1e30, cpu = 1e30;
  for (int i = 0; i < 5; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    ASSERT_TRUE(r.render(out.view(), caster.cview(), s, frame).is_ok());
    const auto t1 = std::chrono::steady_clock::now();
    ASSERT_TRUE(shadow_on_plane(out.view(), caster.cview(), s, frame, 2).is_ok());
    const auto t2 = std::chrono::steady_clock::now();
    ms = std::min(ms, std::chrono::duration<double, std::milli>(t1 - t0).count());
    cpu = std::min(cpu, std::chrono::duration<double, std::milli>(t2 - t1).count());
  }
  std::printf("%dx%d, %d light(s): GPU on %s %.1f ms, CPU shadow_on_plane (2 threads) %.1f ms\n", w, h, nlights,
              r.renderer().c_str(), ms, cpu);
}

TEST(ShadowMapRendererTiming, DISABLED_HdAndUhd) {
  CELFX_GPU_OR_SKIP(r);
  time_frame(*r, 1920, 1080, 1);
  time_frame(*r, 1920, 1080, 4);
  time_frame(*r, 3840, 2160, 1);
  time_frame(*r, 3840, 2160, 4);
}

}  // namespace
