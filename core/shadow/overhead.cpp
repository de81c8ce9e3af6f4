// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/overhead.h"

#include <algorithm>
#include <cmath>

namespace celfx::shadow {

bool is_overhead(const Light& light, const Vec3& anchor, double threshold_deg) {
  const Vec3 up = light.kind == LightKind::Point ? light.position - anchor : (-1.0) * light.position;
  const double len = norm(up);
  if (!(len > 0) || !std::isfinite(len) || !std::isfinite(threshold_deg)) return false;
  const double angle = std::acos(std::clamp(up[1] / len, -1.0, 1.0));
  return angle <= radians(threshold_deg);
}

bool may_be_overhead(const Light& light, double rise, const Roi& anchor_box, double threshold_deg) {
  if (anchor_box.empty() || !std::isfinite(threshold_deg)) return false;
  const Vec3 any_anchor{double(anchor_box.x1), double(anchor_box.y1), 0};
  if (light.kind != LightKind::Point) return is_overhead(light, any_anchor, threshold_deg);
  if (threshold_deg >= 90) return true;
  const Vec3& l = light.position;
  // The angle from the vertical is atan(horizontal / vertical): smallest
  // where the horizontal distance is and the vertical one is largest.
  const double dx = std::max({0.0, double(anchor_box.x1) - l[0], l[0] - double(anchor_box.x2)});
  const double horizontal = std::hypot(dx, l[2]);
  const double vertical = l[1] + std::max(0.0, rise) - double(anchor_box.y1);
  if (!(vertical > 0)) return false;
  constexpr double kSlack = 1e-9;  // rounding of is_overhead's acos
  return horizontal <= std::tan(radians(std::max(0.0, threshold_deg))) * vertical * (1 + kSlack) + kSlack;
}

std::vector<Light> overhead_virtual_lights(const Light& light, const Vec3& anchor, int count, double spread,
                                           double threshold_deg, double ground_level, double caster_top) {
  if (count <= 0 || !std::isfinite(spread) || !is_overhead(light, anchor, threshold_deg)) return {light};
  const double height = std::isfinite(caster_top - ground_level) ? std::max(0.0, caster_top - ground_level) : 0.0;
  const double top = ground_level + height;
  const double above_top = spread / std::tan(radians(kVirtualLightTiltDeg));
  const double a0 = count % 2 == 0 ? kPi / count : -0.5 * kPi;
  std::vector<Light> out;
  out.reserve(size_t(count));
  for (int k = 0; k < count; ++k) {
    const double a = a0 + 2.0 * kPi * k / count;
    const double dx = spread * std::cos(a), dz = spread * std::sin(a);
    Light v = light;
    if (light.kind == LightKind::Point)
      v.position = {anchor[0] + dx, top + above_top, anchor[2] + dz};
    else
      v.position = {-dx, -above_top, -dz};
    out.push_back(v);
  }
  return out;
}

}  // namespace celfx::shadow
