// SPDX-License-Identifier: Apache-2.0
#include "core/linkage/wind.h"

#include <algorithm>
#include <cmath>

namespace celfx::linkage {

namespace {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A value in [-1, 1] for knot k of the seed.
double knot_value(std::uint64_t seed, std::int64_t k) {
  const std::uint64_t h = splitmix64(seed ^ splitmix64(std::uint64_t(k)));
  return double(h >> 11) / double(1ull << 53) * 2.0 - 1.0;
}

}  // namespace

double gust_noise(const WindParams& w, double t) {
  if (!(w.gust_period > 0)) return 0.0;
  const double x = t / w.gust_period;
  const double k0 = std::floor(x);
  const double a = x - k0, s = a * a * (3.0 - 2.0 * a);
  const std::int64_t k = std::int64_t(k0);
  return (1.0 - s) * knot_value(w.gust_seed, k) + s * knot_value(w.gust_seed, k + 1);
}

double wind_speed(const WindParams& w, double t) {
  return w.speed * std::max(0.0, 1.0 + w.gust_amplitude * gust_noise(w, t));
}

void add_wind_forces(std::vector<Force>& f, const LinkTree& chain, const ChainKinematics& k, const WindParams& w,
                     double t) {
  const double speed = wind_speed(w, t);
  if (!(speed > 0) && !(w.still_air > 0)) return;
  const Vec2 wind = speed * Vec2(std::cos(w.direction), std::sin(w.direction));
  for (size_t i = 0; i < k.com.size(); ++i) {
    const Vec2 rel = wind - point_velocity(k.velocity[i], k.com[i]);
    const double v = rel.norm();
    if (!(v > 0)) continue;
    const double sin_phi = std::abs(cross2(k.direction[i], rel / v));
    const double drag_speed = w.still_air > 0 ? v + w.still_air : v;
    const double magnitude = w.air_density * w.width * chain.length[i] * v * drag_speed * sin_phi;  // eq. 3-17
    f[i] += force_at(magnitude / v * rel, k.com[i]);
  }
}

}  // namespace celfx::linkage
