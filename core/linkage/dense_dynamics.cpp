// SPDX-License-Identifier: Apache-2.0
#include "core/linkage/dense_dynamics.h"

#include <Eigen/Cholesky>

namespace celfx::linkage {

Eigen::MatrixXd joint_space_inertia(const ChainKinematics& k) {
  const Eigen::Index n = Eigen::Index(k.joint.size());
  Eigen::MatrixXd M(n, n);
  // Composite inertia of links j..n-1 (a serial chain: each link's
  // subtree is the links beyond it).
  SpatialInertia Ic = SpatialInertia::Zero();
  for (Eigen::Index j = n; j-- > 0;) {
    Ic += k.inertia[size_t(j)];
    const Force F = Ic * k.axis[size_t(j)];
    for (Eigen::Index i = 0; i <= j; ++i) {
      M(i, j) = k.axis[size_t(i)].dot(F);
      M(j, i) = M(i, j);
    }
  }
  return M;
}

Eigen::VectorXd inverse_dynamics(const ChainKinematics& k, const BaseMotion& base, const Eigen::VectorXd& qd,
                                 const Eigen::VectorXd& qdd, const std::vector<Force>& f_ext) {
  const size_t n = k.joint.size();
  std::vector<Force> f(n);
  Motion a = base.acceleration;
  for (size_t i = 0; i < n; ++i) {
    const Motion& v = k.velocity[i];
    const Motion& S = k.axis[i];
    a = a + S * qdd(Eigen::Index(i)) + cross_motion(v, S * qd(Eigen::Index(i)));
    f[i] = k.inertia[i] * a + cross_force(v, k.inertia[i] * v);
    if (!f_ext.empty()) f[i] -= f_ext[i];
  }
  Eigen::VectorXd tau(static_cast<Eigen::Index>(n));
  Force carried = Force::Zero();
  for (size_t i = n; i-- > 0;) {
    carried += f[i];
    tau(Eigen::Index(i)) = k.axis[i].dot(carried);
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
