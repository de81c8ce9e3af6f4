// SPDX-License-Identifier: Apache-2.0
#pragma once
// One ShadowMapRenderer for the test program (as the plugin keeps one per
// process), created on first use; tests skip with the reason where no EGL
// context can be made.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "core/image/image.h"
#include "core/shadow/gpu/shadow_map_renderer.h"

namespace celfx::shadow::testing {

/// The renderer lives as long as the process, as the plugin's does, and is
/// never destroyed: destroying it terminates the EGL display, which unloads
/// Mesa's driver before LeakSanitizer looks, so the driver's caches would
/// read as leaks of an unknown module (see the report in
/// test_shadow_map_renderer.cpp, DISABLED_TwoRenderers...).
inline gpu::ShadowMapRenderer* shared_renderer(std::string& why) {
  struct Shared {
    gpu::ShadowMapRenderer* renderer = nullptr;
    std::string reason;
  };
  static Shared* const shared = [] {
    auto* s = new Shared;  // never freed: reachable for the life of the process
    std::unique_ptr<gpu::ShadowMapRenderer> r;
    Status st = gpu::ShadowMapRenderer::create(r);
    if (st)
      s->renderer = r.release();
    else
      s->reason = st.message();
    return s;
  }();
  why = shared->reason;
  return shared->renderer;
}

#define CELFX_GPU_OR_SKIP(r)                                                     \
  std::string gpu_why_;                                                          \
  celfx::shadow::gpu::ShadowMapRenderer* r = shared_renderer(gpu_why_);         \
  if (!r) GTEST_SKIP() << "no EGL / OpenGL ES 3 context here: " << gpu_why_

/// Caster layers: an RGBA image, alpha in the last channel.
inline Image rect_caster(const Roi& bounds, const Roi& rect) {
  Image img(bounds, 4);
  for (int y = rect.y1; y < rect.y2; ++y)
    for (int x = rect.x1; x < rect.x2; ++x)
      if (bounds.contains(x, y)) img.pixel(x, y)[3] = 1.0f;
  return img;
}

/// A disc of radius r about (cx, cy), its edge antialiased over one pixel.
inline Image disc_caster(const Roi& bounds, double cx, double cy, double r) {
  Image img(bounds, 4);
  for (int y = bounds.y1; y < bounds.y2; ++y)
    for (int x = bounds.x1; x < bounds.x2; ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      img.pixel(x, y)[3] = float(std::clamp(r - d + 0.5, 0.0, 1.0));
    }
  return img;
}

}  // namespace celfx::shadow::testing
