// SPDX-License-Identifier: Apache-2.0
#pragma once
// Wind on the links (eq. 3-17, after ref. [65]):
//
//   F_wind = rho W L V^2 sin(phi)
//
// rho the air density, W the link's width, L its length, V the wind speed
// and phi the angle between the link and the wind. The force acts at the
// link's centre along the wind. Two choices the thesis leaves open: V is
// the wind's velocity relative to the link's centre (so a link moving with
// the wind feels less of it, which damps the flutter; at rest it is eq.
// 3-17 exactly), and the speed carries seeded gusts.

#include <cstdint>
#include <vector>

#include "core/linkage/chain.h"
#include "core/linkage/kinematics.h"

namespace celfx::linkage {

struct WindParams {
  double direction = 0;      ///< radians, the way the wind blows (0: to +x)
  double speed = 0;          ///< V, px/s; 0 is no wind
  double air_density = 0.075;  ///< rho, per px^3, in the mass units of eq. 3-13
  double width = 4;          ///< W, px (the lock's thickness)
  /// Gusts: the speed is speed * max(0, 1 + gust_amplitude * g(t)), g a
  /// smooth noise in [-1, 1] with a knot every gust_period seconds drawn
  /// from gust_seed (splitmix64, the same on every platform).
  double gust_amplitude = 0;
  double gust_period = 0.5;
  std::uint64_t gust_seed = 1;
  /// Still air drags too (free motion, core/hair/free_motion.h): > 0, eq.
  /// 3-17 with V relative to the link applies at any wind speed, 0
  /// included, as rho W L V (V + still_air) sin(phi): quadratic when fast,
  /// linear (viscous) below this speed, px/s, so a swinging lock loses its
  /// energy to the air and settles instead of ringing on. 0: off, no wind
  /// is no force (the in-betweens, which the convergence torque settles).
  double still_air = 0;
};

/// `w` with no wind blowing (speed and gusts zero; still air's drag kept):
/// what the torque holding a pose is computed against.
inline WindParams calm(WindParams w) {
  w.speed = 0;
  w.gust_amplitude = 0;
  return w;
}

/// The gust noise g(t) in [-1, 1]: values at knots t = k * period from the
/// seed, joined by smoothstep (C1) interpolation.
double gust_noise(const WindParams& w, double t);

/// The wind speed at time t, gusts included.
double wind_speed(const WindParams& w, double t);

/// Adds each link's wind force to f (size chain.size(), spatial forces in
/// the frame of `k`, whose link velocities are world velocities).
void add_wind_forces(std::vector<Force>& f, const LinkTree& chain, const ChainKinematics& k, const WindParams& w,
                     double t);

}  // namespace celfx::linkage
