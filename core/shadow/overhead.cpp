// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/overhead.h"

#include <algorithm>
#include <cmath>

namespace celfx::shadow {

namespace {
constexpr double kDefaultDirectionalHeight = 1000.0;
}  // namespace

bool is_overhead(const Light& light, const Vec3& anchor, double threshold_deg) {
  const Vec3 up = light.kind == LightKind::Point ? light.position - anchor : (-1.0) * light.position;
  const double len = norm(up);
  if (!(len > 0) || !std::isfinite(len) || !std::isfinite(threshold_deg)) return false;
  const double angle = std::acos(std::clamp(up[1] / len, -1.0, 1.0));
  return angle <= radians(threshold_deg);
}

std::vector<Light> overhead_virtual_lights(const Light& light, const Vec3& anchor, int count, double spread,
                                           double threshold_deg) {
  if (count <= 0 || !std::isfinite(spread) || !is_overhead(light, anchor, threshold_deg)) return {light};
  const double a0 = count % 2 == 0 ? kPi / count : -0.5 * kPi;
  std::vector<Light> out;
  out.reserve(size_t(count));
  for (int k = 0; k < count; ++k) {
    const double a = a0 + 2.0 * kPi * k / count;
    const double dx = spread * std::cos(a), dz = spread * std::sin(a);
    Light v = light;
    if (light.kind == LightKind::Point) {
      v.position = {anchor[0] + dx, light.position[1], anchor[2] + dz};
    } else {
      const double h = light.distance > 0 ? light.distance : kDefaultDirectionalHeight;
      v.position = {-dx, -h, -dz};
    }
    out.push_back(v);
  }
  return out;
}

}  // namespace celfx::shadow
