// SPDX-License-Identifier: Apache-2.0
#include "core/linkage/joint_torques.h"

#include <algorithm>

namespace celfx::linkage {

ChainPart chain_part(int joint, int n) {
  if (n <= 0) return ChainPart::Root;
  return ChainPart(std::clamp(3 * joint / n, 0, 2));
}

void add_joint_springs(JointSprings& s, const SerialChain& chain, const JointParams& p, const Eigen::VectorXd& q_rest) {
  const int n = chain.size();
  for (int i = 0; i < n; ++i) {
    const double h3 = chain.length[size_t(i)] * chain.length[size_t(i)] * chain.length[size_t(i)];
    const double part = p.part_gain[size_t(chain_part(i, n))];
    s.add(i, part * p.ks * h3, q_rest(i), part * p.kd * h3);
  }
}

void add_soft_limits(JointSprings& s, const SerialChain& chain, const JointParams& p, const Eigen::VectorXd& q_rest,
                     const Eigen::VectorXd& q) {
  for (int i = 0; i < chain.size(); ++i) {
    const double h3 = chain.length[size_t(i)] * chain.length[size_t(i)] * chain.length[size_t(i)];
    const double hi = q_rest(i) + p.limit_high, lo = q_rest(i) + p.limit_low;
    if (q(i) > hi) s.add(i, p.limit_ks * h3, hi, p.limit_kd * h3);
    else if (q(i) < lo) s.add(i, p.limit_ks * h3, lo, p.limit_kd * h3);
  }
}

}  // namespace celfx::linkage
