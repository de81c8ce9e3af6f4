// SPDX-License-Identifier: Apache-2.0
#include "core/linkage/forward_dynamics.h"

namespace celfx::linkage {

// Written out in scalars: the 3x3 articulated inertias are symmetric and
// the axes (1, p_y, -p_x) sparse in structure, and at 20 links the whole
// step must stay within a microsecond (bench/hair_bench.cpp). The same
// algorithm in spatial-vector form is dense_dynamics.cpp's inverse
// dynamics read backwards; the tests hold the two to 1e-9. For a tree
// (chain.h) the only change is where each link's sums go and where its
// acceleration comes from, so a serial chain (parent[i] = i - 1) does the
// serial algorithm's floating-point operations in its order, bitwise (the
// HairInbetween goldens pin them).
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
  ws.a.resize(n);
  qdd.resize(Eigen::Index(n));
  const bool has_f = !f_ext.empty();
  const bool has_arm = armature.size() != 0;
  // Pass 1, outwards: velocity-product accelerations c_i = v_i x S_i qd_i
  // (the axes are fixed in the links, so dS_i/dt = v_i x S_i) and bias
  // forces p_i = v_i x* I_i v_i - f_ext_i.
  for (size_t i = 0; i < n; ++i) {
    const Motion& v = k.velocity[i];
    const Motion& S = k.axis[i];
    const double w = v(0), vx = v(1), vy = v(2);
    const double q = qd(Eigen::Index(i));
    const double s1 = S(1) * q, s2 = S(2) * q;
    ws.c[i] = {0.0, vy * q - w * s2, -vx * q + w * s1};
    const SpatialInertia& I = k.inertia[i];
    ws.IA[i] = {I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2)};
    const double h1 = I(0, 1) * w + I(1, 1) * vx + I(1, 2) * vy;
    const double h2 = I(0, 2) * w + I(1, 2) * vx + I(2, 2) * vy;
    std::array<double, 3> p{-vy * h1 + vx * h2, -w * h2, w * h1};
    if (has_f) {
      p[0] -= f_ext[i](0);
      p[1] -= f_ext[i](1);
      p[2] -= f_ext[i](2);
    }
    ws.pA[i] = p;
  }
  // Pass 2, inwards: articulated-body inertias and bias forces, each link's
  // passed to its parent (Featherstone 2008, Table 7.1: to lambda(i); for a
  // serial chain lambda(i) = i - 1, the sums of the serial algorithm).
  // Children come after their parent, so a link has received all of its
  // subtree's when the loop reaches it.
  const std::vector<int>& parent = k.parent;
  for (size_t i = n; i-- > 0;) {
    const double s1 = k.axis[i](1), s2 = k.axis[i](2);
    const auto& A = ws.IA[i];  // a b c d e f
    const auto& p = ws.pA[i];
    const double U0 = A[0] + A[1] * s1 + A[2] * s2;
    const double U1 = A[1] + A[3] * s1 + A[4] * s2;
    const double U2 = A[2] + A[4] * s1 + A[5] * s2;
    const double D = U0 + s1 * U1 + s2 * U2 + (has_arm ? armature(Eigen::Index(i)) : 0.0);
    const double u = tau(Eigen::Index(i)) - (p[0] + s1 * p[1] + s2 * p[2]);
    // 1 / D is kept (one division per link; an infinite armature, a held
    // joint, gives 0: no acceleration, its outboard inertia passed whole).
    const double invD = 1.0 / D;
    ws.U[i] = {U0, U1, U2};
    ws.D[i] = invD;
    ws.u[i] = u;
    const int par = parent[i];
    if (par < 0) continue;
    // Ia = IA - U U^T / D, passed to the parent with pa = p + Ia c + U u / D.
    const double W0 = U0 * invD, W1 = U1 * invD, W2 = U2 * invD;
    const double a = A[0] - U0 * W0, b = A[1] - U0 * W1, c = A[2] - U0 * W2;
    const double d = A[3] - U1 * W1, e = A[4] - U1 * W2, f = A[5] - U2 * W2;
    auto& P = ws.IA[size_t(par)];
    P[0] += a;
    P[1] += b;
    P[2] += c;
    P[3] += d;
    P[4] += e;
    P[5] += f;
    const auto& ci = ws.c[i];  // ci[0] is 0
    const double ub = u * invD;
    auto& pp = ws.pA[size_t(par)];
    pp[0] += p[0] + b * ci[1] + c * ci[2] + U0 * ub;
    pp[1] += p[1] + d * ci[1] + e * ci[2] + U1 * ub;
    pp[2] += p[2] + e * ci[1] + f * ci[2] + U2 * ub;
  }
  // Pass 3, outwards: accelerations. The serial algorithm's running
  // acceleration carries on along each run of links where parent[i] =
  // i - 1, and restarts from the parent's (kept in ws.a; the base's for a
  // root link) where a branch starts, as chain_kinematics does: the same
  // operations in the same order as the serial chain's.
  double a0 = base.acceleration(0), a1 = base.acceleration(1), a2 = base.acceleration(2);
  for (size_t i = 0; i < n; ++i) {
    const int par = parent[i];
    if (par != int(i) - 1) {
      if (par < 0) {
        a0 = base.acceleration(0);
        a1 = base.acceleration(1);
        a2 = base.acceleration(2);
      } else {
        const auto& ap = ws.a[size_t(par)];
        a0 = ap[0];
        a1 = ap[1];
        a2 = ap[2];
      }
    }
    a1 += ws.c[i][1];
    a2 += ws.c[i][2];
    const auto& U = ws.U[i];
    const double qi = (ws.u[i] - (U[0] * a0 + U[1] * a1 + U[2] * a2)) * ws.D[i];
    qdd(Eigen::Index(i)) = qi;
    a0 += qi;
    a1 += k.axis[i](1) * qi;
    a2 += k.axis[i](2) * qi;
    ws.a[i] = {a0, a1, a2};
  }
}

}  // namespace celfx::linkage
