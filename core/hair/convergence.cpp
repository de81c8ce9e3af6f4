// SPDX-License-Identifier: Apache-2.0
#include "core/hair/convergence.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/linkage/dense_dynamics.h"
#include "core/linkage/kinematics.h"

namespace celfx::hair {

namespace {
constexpr double kTwoPi = 6.28318530717958647692;
}

double convergence_frequency(const ConvergenceParams& p, double duration) {
  return std::max(p.min_frequency, duration > 0 ? p.cycles / duration : p.min_frequency);
}

double convergence_gain_fraction(const ConvergenceParams& p, double s) {
  return std::pow(std::clamp(s, 0.0, 1.0), p.gain_exponent);
}

Eigen::VectorXd outboard_inertia(const linkage::LinkTree& chain) {
  const int n = chain.size();
  Eigen::VectorXd I(n);
  // Along the straightened linkage (each root-to-tip path laid straight),
  // joint i is at L_i (L of its parent plus the parent's length) and link
  // j's centre at c_j = L_j + h_j / 2; over the links j of i's subtree,
  // sum of I_j + m_j (c_j - L_i)^2
  //   = sum (I_j + m_j c_j^2) - 2 L_i sum m_j c_j + L_i^2 sum m_j.
  // The three sums are subtree sums, carried inwards to each parent; for a
  // serial chain they are the old suffix sums, added in the same order.
  std::vector<double> L(size_t(n), 0.0), s0(size_t(n), 0.0), s1(size_t(n), 0.0), s2(size_t(n), 0.0);
  for (int i = 0; i < n; ++i) {
    const int par = chain.parent[size_t(i)];
    if (par >= 0) L[size_t(i)] = L[size_t(par)] + chain.length[size_t(par)];
  }
  for (int i = n - 1; i >= 0; --i) {
    const size_t u = size_t(i);
    const double m = chain.mass[u], c = L[u] + 0.5 * chain.length[u];
    s0[u] += m;
    s1[u] += m * c;
    s2[u] += chain.inertia[u] + m * c * c;
    const double Li = L[u];
    I(i) = s2[u] - 2 * Li * s1[u] + Li * Li * s0[u];
    const int par = chain.parent[u];
    if (par >= 0) {
      s0[size_t(par)] += s0[u];
      s1[size_t(par)] += s1[u];
      s2[size_t(par)] += s2[u];
    }
  }
  return I;
}

Eigen::VectorXd holding_torque(const linkage::LinkTree& chain, const Eigen::VectorXd& target, const Vec2& gravity,
                               const linkage::WindParams& wind, double t) {
  const Eigen::Index n = target.size();
  const linkage::BaseMotion still = linkage::base_motion(linkage::BaseState{}, gravity);
  linkage::ChainKinematics k;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(n);
  linkage::chain_kinematics(k, chain, 0.0, still.velocity, target, zero);
  std::vector<linkage::Force> f(size_t(n), linkage::Force::Zero());
  linkage::add_wind_forces(f, chain, k, wind, t);
  return linkage::inverse_dynamics(k, still, zero, zero, f);
}

void add_convergence_torque(linkage::JointSprings& springs, const ConvergenceParams& p, double frequency, double s,
                            const Eigen::VectorXd& target, const Eigen::VectorXd& inertia,
                            const Eigen::VectorXd& holding) {
  const double g = convergence_gain_fraction(p, s);
  if (!(g > 0)) return;
  // A constant torque c is a spring term: k_target += c.
  if (holding.size()) springs.k_target += g * holding;
  const double w2 = (kTwoPi * frequency) * (kTwoPi * frequency);
  for (Eigen::Index i = 0; i < target.size(); ++i) {
    const double k = g * w2 * inertia(i);
    springs.add(int(i), k, target(i), 2.0 * p.damping_ratio * std::sqrt(k * inertia(i)));
  }
}

void add_convergence_torque(linkage::JointSprings& springs, const ConvergenceParams& p, double frequency,
                            const Eigen::VectorXd& g, const Eigen::VectorXd& target, const Eigen::VectorXd& inertia,
                            const Eigen::VectorXd& holding) {
  const double w2 = (kTwoPi * frequency) * (kTwoPi * frequency);
  for (Eigen::Index i = 0; i < target.size(); ++i) {
    if (!(g(i) > 0)) continue;
    if (holding.size()) springs.k_target(i) += g(i) * holding(i);
    const double k = g(i) * w2 * inertia(i);
    springs.add(int(i), k, target(i), 2.0 * p.damping_ratio * std::sqrt(k * inertia(i)));
  }
}

}  // namespace celfx::hair
