// SPDX-License-Identifier: Apache-2.0
#include "core/linkage/forward_dynamics.h"

namespace celfx::linkage {

void articulated_body_forward_dynamics(Eigen::VectorXd& qdd, const ChainKinematics& k, const BaseMotion& base,
                                       const Eigen::VectorXd& qd, const Eigen::VectorXd& tau,
                                       const std::vector<Force>& f_ext, const Eigen::VectorXd& armature,
                                       AbaWorkspace& ws) {
  const size_t n = k.joint.size();
  ws.IA.resize(n);
  ws.pA.resize(n);
  ws.c.resize(n);
  ws.U.resize(n);
  ws.D.resize(n);
  ws.u.resize(n);
  qdd.resize(Eigen::Index(n));
  // Pass 1, outwards: velocity-product accelerations and bias forces. The
  // axes are fixed in the links, so dS_i/dt = v_i x S_i.
  for (size_t i = 0; i < n; ++i) {
    const Motion& v = k.velocity[i];
    ws.c[i] = cross_motion(v, k.axis[i] * qd(Eigen::Index(i)));
    ws.IA[i] = k.inertia[i];
    ws.pA[i] = cross_force(v, k.inertia[i] * v);
    if (!f_ext.empty()) ws.pA[i] -= f_ext[i];
  }
  // Pass 2, inwards: articulated-body inertias and bias forces.
  for (size_t i = n; i-- > 0;) {
    const Motion& S = k.axis[i];
    ws.U[i] = ws.IA[i] * S;
    ws.D[i] = S.dot(ws.U[i]) + (armature.size() ? armature(Eigen::Index(i)) : 0.0);
    ws.u[i] = tau(Eigen::Index(i)) - S.dot(ws.pA[i]);
    if (i == 0) break;
    const SpatialInertia Ia = ws.IA[i] - ws.U[i] * ws.U[i].transpose() / ws.D[i];
    ws.IA[i - 1] += Ia;
    ws.pA[i - 1] += ws.pA[i] + Ia * ws.c[i] + ws.U[i] * (ws.u[i] / ws.D[i]);
  }
  // Pass 3, outwards: accelerations.
  Motion a = base.acceleration;
  for (size_t i = 0; i < n; ++i) {
    const Motion ap = a + ws.c[i];
    const double qi = (ws.u[i] - ws.U[i].dot(ap)) / ws.D[i];
    qdd(Eigen::Index(i)) = qi;
    a = ap + k.axis[i] * qi;
  }
}

}  // namespace celfx::linkage
