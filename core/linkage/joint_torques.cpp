// SPDX-License-Identifier: Apache-2.0
#include "core/linkage/joint_torques.h"

#include <algorithm>

namespace celfx::linkage {

ChainPart chain_part(int joint, int n) {
  if (n <= 0) return ChainPart::Root;
  return ChainPart(std::clamp(3 * joint / n, 0, 2));
}

void tree_parts(std::vector<ChainPart>& parts, const LinkTree& tree) {
  const size_t n = size_t(tree.size());
  std::vector<int> depth(n, 0), height(n, 0);
  for (size_t i = 0; i < n; ++i)
    if (tree.parent[i] >= 0) depth[i] = depth[size_t(tree.parent[i])] + 1;
  for (size_t i = n; i-- > 0;) {
    const int par = tree.parent[i];
    if (par >= 0) height[size_t(par)] = std::max(height[size_t(par)], height[i] + 1);
  }
  parts.resize(n);
  for (size_t i = 0; i < n; ++i) parts[i] = chain_part(depth[i], depth[i] + 1 + height[i]);
}

void add_joint_springs(JointSprings& s, const LinkTree& chain, const JointParams& p, const Eigen::VectorXd& q_rest,
                       const std::vector<ChainPart>& parts) {
  for (int i = 0; i < chain.size(); ++i) {
    const double h3 = chain.length[size_t(i)] * chain.length[size_t(i)] * chain.length[size_t(i)];
    const double part = p.part_gain[size_t(parts[size_t(i)])];
    s.add(i, part * p.ks * h3, q_rest(i), part * p.kd * h3);
  }
}

void add_joint_springs(JointSprings& s, const LinkTree& chain, const JointParams& p, const Eigen::VectorXd& q_rest) {
  std::vector<ChainPart> parts;
  tree_parts(parts, chain);
  add_joint_springs(s, chain, p, q_rest, parts);
}

void add_soft_limits(JointSprings& s, const LinkTree& chain, const JointParams& p, const Eigen::VectorXd& q_rest,
                     const Eigen::VectorXd& q) {
  for (int i = 0; i < chain.size(); ++i) {
    const double h3 = chain.length[size_t(i)] * chain.length[size_t(i)] * chain.length[size_t(i)];
    const double hi = q_rest(i) + p.limit_high, lo = q_rest(i) + p.limit_low;
    if (q(i) > hi) s.add(i, p.limit_ks * h3, hi, p.limit_kd * h3);
    else if (q(i) < lo) s.add(i, p.limit_ks * h3, lo, p.limit_kd * h3);
  }
}

}  // namespace celfx::linkage
