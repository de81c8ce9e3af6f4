// SPDX-License-Identifier: Apache-2.0
#include "core/linkage/kinematics.h"

#include <cmath>

#include "core/linkage/sincos.h"

namespace celfx::linkage {

void chain_kinematics(ChainKinematics& k, const SerialChain& chain, double base_angle, const Motion& base_velocity,
                      const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const size_t n = size_t(chain.size());
  k.joint.resize(n);
  k.com.resize(n);
  k.direction.resize(n);
  k.axis.resize(n);
  k.velocity.resize(n);
  k.inertia.resize(n);
  Vec2 p(0, 0);
  double theta = base_angle;
  Motion v = base_velocity;
  for (size_t i = 0; i < n; ++i) {
    theta += q(Eigen::Index(i));
    const SinCos sc = sincos_of(theta);
    const Vec2 d(sc.c, sc.s);
    k.joint[i] = p;
    k.direction[i] = d;
    k.com[i] = p + 0.5 * chain.length[i] * d;
    k.axis[i] = revolute_axis(p);
    v += k.axis[i] * qd(Eigen::Index(i));
    k.velocity[i] = v;
    k.inertia[i] = rigid_body_inertia(chain.mass[i], k.com[i], chain.inertia[i]);
    p += chain.length[i] * d;
  }
}

}  // namespace celfx::linkage

namespace celfx::linkage {

double kinetic_energy(const ChainKinematics& k) {
  double e = 0;
  for (size_t i = 0; i < k.velocity.size(); ++i) e += 0.5 * k.velocity[i].dot(k.inertia[i] * k.velocity[i]);
  return e;
}

}  // namespace celfx::linkage
