// SPDX-License-Identifier: Apache-2.0
#pragma once
// The moving base (§3.2.31: "the spatial velocities and spatial acceleration
// of the base are calculated"): the base's motion as planar spatial vectors,
// gravity folded into its acceleration (Featherstone's trick: a uniform
// field g acts like the base accelerating by -g).

#include "core/linkage/chain.h"
#include "core/linkage/spatial2d.h"

namespace celfx::linkage {

struct BaseMotion {
  Motion velocity = Motion::Zero();      ///< (omega, v of the base point)
  Motion acceleration = Motion::Zero();  ///< spatial, minus gravity
};

/// The base's spatial velocity and acceleration in the frame whose origin is
/// the base point (spatial2d.h). The spatial acceleration of the point at the
/// origin is its classical acceleration minus omega x v; gravity enters as
/// (0, -g).
inline BaseMotion base_motion(const BaseState& b, const Vec2& gravity) {
  BaseMotion m;
  m.velocity << b.angular_velocity, b.velocity.x(), b.velocity.y();
  const Vec2 lin = b.acceleration - perp(b.angular_velocity, b.velocity) - gravity;
  m.acceleration << b.angular_acceleration, lin.x(), lin.y();
  return m;
}

}  // namespace celfx::linkage
