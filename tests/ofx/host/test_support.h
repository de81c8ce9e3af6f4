// SPDX-License-Identifier: Apache-2.0
#pragma once
// Shared helpers for the host conformance tests: the test plugin folder, a
// process-wide cache of it, deterministic images and a C++ reference of what
// the CInvert test plugin computes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "ofx_support/host/host.h"

namespace celfx::host::test {

inline const char* kCInvert = "org.celfx.test.CInvert";
inline const char* kMisbehaving = "org.celfx.test.Misbehaving";

inline std::string plugin_dir() { return CELFX_TEST_PLUGIN_DIR; }
inline std::string out_dir() { return CELFX_TEST_OUT; }

inline std::string bundle(const char* name) { return plugin_dir() + "/" + name + ".ofx.bundle"; }

/// Our two test bundles, loaded once per test process (only those: other
/// engineers' test bundles share the folder).
inline PluginCache& cache() {
  static PluginCache* c = [] {
    auto* pc = new PluginCache;
    pc->add_bundle(bundle("CInvert"));
    pc->add_bundle(bundle("CMisbehaving"));
    return pc;
  }();
  return *c;
}

inline Plugin& plugin(const char* id) {
  Plugin* p = cache().find(id);
  if (!p) throw std::runtime_error(std::string("test plugin not found: ") + id);
  return *p;
}

inline std::unique_ptr<Instance> make_instance(const char* id, const std::string& context = "") {
  auto r = plugin(id).create_instance(context);
  if (!r) throw std::runtime_error(r.status().message());
  return std::move(r.value());
}

/// A smooth, non-symmetric pattern in [0, 1]; `seed` varies it per frame.
inline std::shared_ptr<celfx::Image> pattern(const Roi& bounds, int nc, int seed = 0) {
  auto img = std::make_shared<celfx::Image>(bounds, nc);
  for (int y = bounds.y1; y < bounds.y2; ++y) {
    for (int x = bounds.x1; x < bounds.x2; ++x) {
      float* p = img->pixel(x, y);
      for (int c = 0; c < nc; ++c) {
        p[c] = 0.5f + 0.5f * std::sin(0.37f * float(x) + 0.23f * float(y) * float(c + 1) + 0.9f * float(seed) +
                                      float(c));
      }
    }
  }
  return img;
}

struct InvertParams {
  double mix = 1.0;
  int mode = 0;  // 0 RGB, 1 RGBA
  int shift = 0;
  double tint[3] = {1, 1, 1};
  bool clamp = false;
};

/// What CInvert writes at (x, y) given the (already render-scaled) source
/// view the host hands it (`src` may be invalid: transparent black).
inline void cinvert_pixel(const celfx::ConstImageView& src, int x, int y, const InvertParams& p, int shift_px,
                          float mask, float out[4]) {
  float in[4] = {0, 0, 0, 0};
  if (src.valid()) {
    if (const float* s = src.pixel_checked(x - shift_px, y)) {
      if (src.nchannels() == 4) {
        for (int c = 0; c < 4; ++c) in[c] = s[c];
      } else {
        in[3] = s[0];
      }
    }
  }
  const float m = float(p.mix) * mask;
  for (int c = 0; c < 3; ++c) {
    const float inv = (1.0f - in[c]) * float(p.tint[c]);
    out[c] = in[c] + m * (inv - in[c]);
  }
  out[3] = p.mode == 1 ? in[3] + m * ((1.0f - in[3]) - in[3]) : in[3];
}

/// Box-filters a full-resolution image to render scale 1/factor (integer).
inline celfx::Image downsample(const celfx::Image& src, int factor) {
  const Roi b = src.bounds();
  auto fl = [&](int v) { return int(std::floor(double(v) / factor)); };
  auto ce = [&](int v) { return int(std::ceil(double(v) / factor)); };
  const Roi r(fl(b.x1), fl(b.y1), ce(b.x2), ce(b.y2));
  celfx::Image out(r, src.nchannels());
  for (int y = r.y1; y < r.y2; ++y) {
    for (int x = r.x1; x < r.x2; ++x) {
      for (int c = 0; c < src.nchannels(); ++c) {
        double sum = 0;
        for (int j = 0; j < factor; ++j)
          for (int i = 0; i < factor; ++i) sum += src.cview().sample(x * factor + i, y * factor + j, c);
        out.pixel(x, y)[c] = float(sum / (factor * factor));
      }
    }
  }
  return out;
}

/// Largest |a - b| over `r` (both views must cover it).
inline double max_diff(const celfx::ConstImageView& a, const celfx::ConstImageView& b, const Roi& r) {
  double m = 0;
  for (int y = r.y1; y < r.y2; ++y)
    for (int x = r.x1; x < r.x2; ++x)
      for (int c = 0; c < a.nchannels(); ++c) {
        const double d = std::fabs(double(a.pixel(x, y)[c]) - double(b.pixel(x, y)[c]));
        if (std::isnan(d)) return INFINITY;
        m = std::max(m, d);
      }
  return m;
}

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

}  // namespace celfx::host::test
