// SPDX-License-Identifier: Apache-2.0
// Canonical <-> pixel coordinates and component names.
//
// OFX passes regions of definition and interest in canonical coordinates
// (doubles, full resolution) and render windows and image bounds in pixels
// (ints, scaled by the render scale). celfx effects see pixels only.
#include <algorithm>
#include <climits>
#include <cmath>

#include "ofx_support/plugin/adapter.h"
#include "ofx_support/planes.h"

namespace celfx::ofx {
namespace {

// Slack for canonical values that are pixel values divided by the scale: a
// round trip must give the same pixels back, not one more on each side.
constexpr double kEps = 1e-6;

int to_pixel(double v, double scale, bool upper) {
  if (std::isnan(v)) return 0;
  if (v <= double(INT_MIN)) return -kPixelLimit;  // kOfxFlagInfiniteMin
  if (v >= double(INT_MAX)) return kPixelLimit;   // kOfxFlagInfiniteMax
  double p = upper ? std::ceil(v * scale - kEps) : std::floor(v * scale + kEps);
  return int(std::clamp(p, -double(kPixelLimit), double(kPixelLimit)));
}

double to_canonical(int p, double scale) {
  if (p >= kPixelLimit) return double(INT_MAX);
  if (p <= -kPixelLimit) return double(INT_MIN);
  return double(p) / scale;
}

}  // namespace

Roi canonical_to_pixels(const OfxRectD& r, double sx, double sy) {
  return Roi(to_pixel(r.x1, sx, false), to_pixel(r.y1, sy, false), to_pixel(r.x2, sx, true),
             to_pixel(r.y2, sy, true));
}

OfxRectD pixels_to_canonical(const Roi& r, double sx, double sy) {
  return OfxRectD{to_canonical(r.x1, sx), to_canonical(r.y1, sy), to_canonical(r.x2, sx), to_canonical(r.y2, sy)};
}

Roi rect_to_roi(const std::array<int, 4>& r) {
  auto c = [](int v) { return std::clamp(v, -kPixelLimit, kPixelLimit); };
  return Roi(c(r[0]), c(r[1]), c(r[2]), c(r[3]));
}

const char* components_name(Components c) {
  switch (c) {
    case Components::RGBA: return kOfxImageComponentRGBA;
    case Components::RGB: return kOfxImageComponentRGB;
    case Components::Alpha: return kOfxImageComponentAlpha;
  }
  return kOfxImageComponentRGBA;
}

int components_count(std::string_view ofx) {
  if (ofx == kOfxImageComponentRGBA) return 4;
  if (ofx == kOfxImageComponentRGB) return 3;
  if (ofx == kOfxImageComponentAlpha) return 1;
  if (auto plane = ofx_planes::decode_plane(ofx)) return int(plane->channels.size());
  return 0;
}

}  // namespace celfx::ofx
