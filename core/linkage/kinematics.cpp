// SPDX-License-Identifier: Apache-2.0
#include "core/linkage/kinematics.h"

#include <cmath>

#include "core/linkage/sincos.h"

namespace celfx::linkage {

void chain_kinematics(ChainKinematics& k, const LinkTree& tree, double base_angle, const Motion& base_velocity,
                      const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  const size_t n = size_t(tree.size());
  k.parent.assign(tree.parent.begin(), tree.parent.end());
  k.angle.resize(n);
  k.joint.resize(n);
  k.com.resize(n);
  k.direction.resize(n);
  k.axis.resize(n);
  k.velocity.resize(n);
  k.inertia.resize(n);
  // The running angle, point and velocity of the serial loop carry on
  // along each run of links where parent[i] = i - 1; where a branch starts
  // they restart from its parent's (the base's for a root link). The
  // restart values are the ones the run had at that link (the same
  // operations), so a serial chain and every run of a tree do the old
  // serial arithmetic, bitwise, and keep it in registers (speed).
  Vec2 p(0, 0);
  double theta = base_angle;
  Motion v = base_velocity;
  for (size_t i = 0; i < n; ++i) {
    const int par = tree.parent[i];
    if (par != int(i) - 1) {
      if (par < 0) {
        p = Vec2(0, 0);
        theta = base_angle;
        v = base_velocity;
      } else {
        const size_t j = size_t(par);
        p = k.joint[j] + tree.length[j] * k.direction[j];
        theta = k.angle[j];
        v = k.velocity[j];
      }
    }
    theta += q(Eigen::Index(i));
    const SinCos sc = sincos_of(theta);
    const Vec2 d(sc.c, sc.s);
    k.angle[i] = theta;
    k.joint[i] = p;
    k.direction[i] = d;
    k.com[i] = p + 0.5 * tree.length[i] * d;
    k.axis[i] = revolute_axis(p);
    v += k.axis[i] * qd(Eigen::Index(i));
    k.velocity[i] = v;
    k.inertia[i] = rigid_body_inertia(tree.mass[i], k.com[i], tree.inertia[i]);
    p += tree.length[i] * d;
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
