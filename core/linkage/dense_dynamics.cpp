// SPDX-License-Identifier: Apache-2.0
#include "core/linkage/dense_dynamics.h"

#include <Eigen/Cholesky>

namespace celfx::linkage {

Eigen::MatrixXd joint_space_inertia(const ChainKinematics& k) {
  const Eigen::Index n = Eigen::Index(k.joint.size());
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  // Composite inertia Ic_j of link j's subtree (Featherstone 2008, Table
  // 6.2), built inwards: each link's passed to its parent once complete.
  // F = Ic_j S_j acts on joint j and on every ancestor i of j: M(i, j) =
  // S_i . F; M(i, j) is zero where neither is the other's ancestor (the
  // branches of a fork do not load each other through the joint space).
  // For a serial chain Ic_j = I_{n-1} + ... + I_j, summed in the old order.
  std::vector<SpatialInertia> Ic(k.inertia.begin(), k.inertia.end());
  for (Eigen::Index j = n; j-- > 0;) {
    const Force F = Ic[size_t(j)] * k.axis[size_t(j)];
    for (Eigen::Index i = j; i >= 0; i = k.parent[size_t(i)]) {
      M(i, j) = k.axis[size_t(i)].dot(F);
      M(j, i) = M(i, j);
    }
    const int par = k.parent[size_t(j)];
    if (par >= 0) Ic[size_t(par)] += Ic[size_t(j)];
  }
  return M;
}

Eigen::VectorXd inverse_dynamics(const ChainKinematics& k, const BaseMotion& base, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd, const std::vector<Force>& f_ext) {
  const size_t n = k.joint.size();
  std::vector<Force> f(n);
  std::vector<Motion> a(n);
  // Outwards: each link's acceleration from its parent's (the base's for a
  // root link; Featherstone 2008, Table 5.1).
  for (size_t i = 0; i < n; ++i) {
    const Motion& v = k.velocity[i];
    const Motion& S = k.axis[i];
    const int par = k.parent[i];
    const Motion& ap = par < 0 ? base.acceleration : a[size_t(par)];
    a[i] = ap + S * qdd(Eigen::Index(i)) + cross_motion(v, S * qd(Eigen::Index(i)));
    f[i] = k.inertia[i] * a[i] + cross_force(v, k.inertia[i] * v);
    if (!f_ext.empty()) f[i] -= f_ext[i];
  }
  // Inwards: each link's force, its subtree's by now, carried to its
  // parent. For a serial chain f_i + (f_{i+1} + ...) is the old running
  // sum, added in the same order (a + b == b + a exactly).
  Eigen::VectorXd tau(static_cast<Eigen::Index>(n));
  for (size_t i = n; i-- > 0;) {
    tau(Eigen::Index(i)) = k.axis[i].dot(f[i]);
    const int par = k.parent[i];
    if (par >= 0) f[size_t(par)] += f[i];
  }
  return tau;
}

void dense_forward_dynamics(Eigen::VectorXd& qdd, const ChainKinematics& k, const BaseMotion& base,
                            const Eigen::VectorXd& qd, const Eigen::VectorXd& tau, const std::vector<Force>& f_ext,
                            const Eigen::VectorXd& armature) {
  const Eigen::Index n = Eigen::Index(k.joint.size());
  Eigen::MatrixXd M = joint_space_inertia(k);
  if (armature.size()) M.diagonal() += armature;
  const Eigen::VectorXd bias = inverse_dynamics(k, base, qd, Eigen::VectorXd::Zero(n), f_ext);
  qdd = M.ldlt().solve(tau - bias);
}

}  // namespace celfx::linkage
