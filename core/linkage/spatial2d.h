// SPDX-License-Identifier: Apache-2.0
#pragma once
// Planar spatial vector algebra (Featherstone, "Rigid Body Dynamics
// Algorithms", 2008, §2.16): the 3-vector form of spatial vectors for
// motion in the x-y plane.
//
//   motion  m = (omega, vx, vy): angular velocity, and the velocity of the
//               body-fixed point that is at the frame's origin;
//   force   f = (n, fx, fy): moment about the origin, and the force.
//
// Every vector and inertia of core/linkage is expressed in one frame fixed
// in the world, with its origin where the chain's base point is at the
// current instant (so the numbers stay small whatever the pixel position).

#include <Eigen/Core>

namespace celfx::linkage {

using Vec2 = Eigen::Vector2d;
using Motion = Eigen::Vector3d;
using Force = Eigen::Vector3d;
using SpatialInertia = Eigen::Matrix3d;

/// The scalar cross product a x b of two plane vectors.
inline double cross2(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
/// omega x r for an angular velocity omega about z: (-omega r_y, omega r_x).
inline Vec2 perp(double omega, const Vec2& r) { return Vec2(-omega * r.y(), omega * r.x()); }

/// m x n (crm(m) n): the derivative of a motion vector n moving with m.
inline Motion cross_motion(const Motion& m, const Motion& n) {
  return Motion(0.0, m(2) * n(0) - m(0) * n(2), -m(1) * n(0) + m(0) * n(1));
}
/// m x* f (crf(m) f = -crm(m)^T f): the derivative of a force moving with m.
inline Force cross_force(const Motion& m, const Force& f) {
  return Force(-m(2) * f(1) + m(1) * f(2), -m(0) * f(2), m(0) * f(1));
}

/// Motion subspace of a revolute joint about z through point p: unit
/// rotation about p moves the point at the origin with velocity (p_y, -p_x).
inline Motion revolute_axis(const Vec2& p) { return Motion(1.0, p.y(), -p.x()); }

/// The spatial inertia, about the origin, of a body of mass `m` whose
/// centre of mass is at `c` and whose rotational inertia about it is `ic`.
inline SpatialInertia rigid_body_inertia(double m, const Vec2& c, double ic) {
  // Element by element: Eigen's comma initializer costs more than the
  // whole of a link's forward-dynamics step.
  SpatialInertia I;
  I(0, 0) = ic + m * c.squaredNorm();
  I(0, 1) = I(1, 0) = -m * c.y();
  I(0, 2) = I(2, 0) = m * c.x();
  I(1, 1) = I(2, 2) = m;
  I(1, 2) = I(2, 1) = 0.0;
  return I;
}

/// The force of a plane force `f` applied at the point `p`.
inline Force force_at(const Vec2& f, const Vec2& p) { return Force(cross2(p, f), f.x(), f.y()); }

/// The linear velocity of the body point at `p` for the motion `m`.
inline Vec2 point_velocity(const Motion& m, const Vec2& p) { return Vec2(m(1), m(2)) + perp(m(0), p); }

}  // namespace celfx::linkage
