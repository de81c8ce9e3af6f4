// SPDX-License-Identifier: Apache-2.0
#pragma once
// Joint torques of §3.2.31: the spring and damper at every joint, scaled by
// the cube of the link length and by the part of the lock (eqs. 3-14 to
// 3-16), and soft joint limits (eq. 3-18). All are linear springs-dampers
// towards a target, collected in JointSprings so that the simulator can
// treat them implicitly (simulator.h).

#include <array>
#include <vector>

#include <Eigen/Core>

#include "core/linkage/chain.h"

namespace celfx::linkage {

/// tau_i = -k_i q_i + kt_i - d_i qd_i: the sum of springs -k (q - target)
/// and dampers -d qd acting on each joint.
struct JointSprings {
  Eigen::VectorXd k, k_target, d;  ///< sum of k, of k * target, of d

  void reset(int n) {
    k.setZero(n);
    k_target.setZero(n);
    d.setZero(n);
  }
  void add(int i, double stiffness, double target, double damping) {
    k(i) += stiffness;
    k_target(i) += stiffness * target;
    d(i) += damping;
  }
  /// The torques at joint angles q and rates qd.
  Eigen::VectorXd torque(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) const {
    return k_target - k.cwiseProduct(q) - d.cwiseProduct(qd);
  }
};

/// The three parts of a lock that take their own gain K_part (§3.2.31):
/// joint i of n belongs to part floor(3 i / n) — root, middle, tip thirds.
enum class ChainPart { Root = 0, Middle = 1, Tip = 2 };
ChainPart chain_part(int joint, int n);

/// The part of each joint of a tree: joint i is joint depth_i (its number
/// of ancestor links) of the longest root-to-tip path through it, of
/// depth_i + 1 + height_i links (height_i: the most links below it), so a
/// serial chain gets chain_part(i, n). Sizes `parts` to tree.size().
void tree_parts(std::vector<ChainPart>& parts, const LinkTree& tree);

struct JointParams {
  double ks = 1500;  ///< K_s of eq. 3-14, per cubic pixel of link length
  double kd = 15;    ///< K_d of eq. 3-15, likewise
  /// K_part of eqs. 3-14, 3-15 for the root, middle and tip parts.
  std::array<double, 3> part_gain{1.0, 1.0, 1.0};
  /// Range of motion of each joint relative to its rest angle (eq. 3-18's
  /// theta^LowLimit, theta^HiLimit, here as offsets from the rest angle).
  double limit_low = -1.5, limit_high = 1.5;
  /// K_s^const, K_d^const of eq. 3-18, scaled by h_i^3 like eq. 3-14 (so
  /// that one setting suits every link length; the thesis leaves them raw).
  double limit_ks = 20000, limit_kd = 100;
};

/// Adds eq. 3-16's spring towards `q_rest` (the key's angles) and damper,
/// with K_s^i = K_part K_s h_i^3 (3-14), K_d^i = K_part K_d h_i^3 (3-15),
/// the part of joint i that of tree_parts (chain_part(i, n) for a serial
/// chain).
void add_joint_springs(JointSprings& s, const LinkTree& chain, const JointParams& p, const Eigen::VectorXd& q_rest);
/// The same with the parts given (tree_parts(chain)'s, kept by the
/// simulator so that its step computes them once, at reset).
void add_joint_springs(JointSprings& s, const LinkTree& chain, const JointParams& p, const Eigen::VectorXd& q_rest,
                       const std::vector<ChainPart>& parts);

/// Adds eq. 3-18's constraint spring and damper at each joint whose angle
/// q lies outside [q_rest + limit_low, q_rest + limit_high], pulling it
/// back to the limit it crossed.
void add_soft_limits(JointSprings& s, const LinkTree& chain, const JointParams& p, const Eigen::VectorXd& q_rest,
                     const Eigen::VectorXd& q);

}  // namespace celfx::linkage
