// SPDX-License-Identifier: Apache-2.0
#pragma once
// The HairInbetween bundle in our host for the node tests: an instance on
// drawn key frames (and a Reference for Clone motion), rendered whole at a
// time and scale, and the comparisons the tests make of its images.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "core/image/image.h"
#include "ofx_support/host/host.h"

namespace hair_test {

using Frames = std::vector<std::shared_ptr<const celfx::Image>>;

struct Node {
  celfx::host::PluginCache cache;
  std::unique_ptr<celfx::host::Instance> fx;

  /// Keys (`frames`, the first at frame 1) on Source; with `reference`,
  /// that sequence (from frame 1) on Reference.
  explicit Node(const Frames& frames, bool strict = false, unsigned threads = 1, const Frames* reference = nullptr) {
    cache.add_bundle(std::string(CELFX_BUNDLE_DIR) + "/HairInbetween.ofx.bundle");
    celfx::host::Plugin* plugin = cache.find("org.celfx.HairInbetween");
    if (!plugin) return;
    auto inst = plugin->create_instance();
    if (!inst) return;
    fx = std::move(inst.value());
    fx->set_threads(threads);
    fx->set_strict(strict);
    if (!fx->connect("Source", celfx::host::ClipSource::sequence(frames, 1)).is_ok() ||
        (reference && !fx->connect("Reference", celfx::host::ClipSource::sequence(*reference, 1)).is_ok()))
      fx.reset();
  }

  // Renders `layer` (0 hair, 1 hairMatte) at time t; empty image on failure
  // with the message in `error`.
  celfx::Image render(double t, int layer = 0, double scale = 1.0, std::string* error = nullptr) {
    if (!fx->set_value("outputLayer", layer).is_ok()) return celfx::Image();
    auto rod = fx->region_of_definition(t, scale);
    if (!rod) {
      if (error) *error = rod.status().message();
      return celfx::Image();
    }
    celfx::Image out(rod.value(), 4);
    const auto r = fx->render(t, scale, rod.value(), out.view());
    if (!r.status().is_ok()) {
      if (error) *error = r.status().message();
      return celfx::Image();
    }
    return out;
  }
};

/// Same bounds and the same RGBA, bit for bit.
inline bool same(const celfx::Image& a, const celfx::Image& b) {
  if (a.bounds() != b.bounds()) return false;
  for (int y = a.bounds().y1; y < a.bounds().y2; ++y)
    for (int x = a.bounds().x1; x < a.bounds().x2; ++x)
      for (int c = 0; c < 4; ++c)
        if (a.pixel(x, y)[c] != b.pixel(x, y)[c]) return false;
  return true;
}

/// Largest |a[ca] - b[cb]| over a's bounds (b covers them).
inline double max_diff(const celfx::Image& a, celfx::ConstImageView b, int ca = 3, int cb = 3) {
  double m = 0;
  for (int y = a.bounds().y1; y < a.bounds().y2; ++y)
    for (int x = a.bounds().x1; x < a.bounds().x2; ++x)
      m = std::max(m, double(std::abs(a.pixel(x, y)[ca] - b.pixel(x, y)[cb])));
  return m;
}

/// How much of a full-scale matte the half-scale one covers: pixels where
/// both (the full one averaged over 2x2 blocks) exceed 0.5, over those where
/// either does; `either` (when non-null) gets the latter count.
inline double half_scale_overlap(const celfx::Image& full, const celfx::Image& half, int* either_out = nullptr) {
  int both = 0, either = 0;
  const celfx::Roi& h = half.bounds();
  for (int y = h.y1; y < h.y2; ++y)
    for (int x = h.x1; x < h.x2; ++x) {
      float s = 0;
      for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 2; ++i) {
          const float* p = full.cview().pixel_checked(2 * x + i, 2 * y + j);
          s += p ? p[3] / 4 : 0.0f;
        }
      const bool a = s > 0.5f, b = half.pixel(x, y)[3] > 0.5f;
      both += a && b, either += a || b;
    }
  if (either_out) *either_out = either;
  return either ? double(both) / either : 0.0;
}

}  // namespace hair_test
