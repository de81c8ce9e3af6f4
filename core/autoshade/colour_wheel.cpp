// SPDX-License-Identifier: Apache-2.0
#include "core/autoshade/colour_wheel.h"

#include <algorithm>
#include <cmath>

namespace celfx::autoshade {
namespace {
constexpr float kPi = 3.14159265358979f;
}

void colour_wheel_rgb(float n1, float n2, float reference, float rgb[3]) {
  const float mag = std::hypot(n1, n2);
  const float sat = reference > 0 ? std::min(1.0f, mag / reference) : (mag > 0 ? 1.0f : 0.0f);
  float hue = mag > 0 ? std::atan2(n2, n1) * (180.0f / kPi) : 0.0f;
  if (hue < 0) hue += 360.0f;
  // HSV with V = 1: each channel is 1 - S * (1 - its hue ramp).
  for (int c = 0; c < 3; ++c) {
    const float k = std::fmod(5.0f - 2.0f * float(c) + hue / 60.0f + 6.0f, 6.0f);  // R: n=5, G: 3, B: 1
    const float ramp = std::max(0.0f, std::min({k, 4.0f - k, 1.0f}));
    rgb[c] = 1.0f - sat * ramp;
  }
}

bool colour_wheel_direction(const float rgb[3], float& dx, float& dy) {
  const float r = rgb[0], g = rgb[1], b = rgb[2];
  const float mx = std::max({r, g, b}), mn = std::min({r, g, b}), d = mx - mn;
  if (!(d >= 1.0f / 64.0f)) return false;
  float h;
  if (mx == r)
    h = std::fmod((g - b) / d + 6.0f, 6.0f);
  else if (mx == g)
    h = (b - r) / d + 2.0f;
  else
    h = (r - g) / d + 4.0f;
  const float a = h * (kPi / 3.0f);
  dx = std::cos(a);
  dy = std::sin(a);
  return true;
}

}  // namespace celfx::autoshade
