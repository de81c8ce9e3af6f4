// SPDX-License-Identifier: Apache-2.0
#pragma once
// The convergence torque (thesis §3.2.33, eq. 3-19):
//
//   tau_i^conv = K^conv (theta_i^obj - theta_i)
//
// pulls every joint towards the target key's angle with a gain that rises
// over the key interval; a joint that arrives is held there.
//
// Choices the thesis leaves open, made here:
//  - Gain. K_i^conv(s) = g(s) (2 pi f_c)^2 I_i, s = t / T the fraction of
//    the interval, g(s) = s^p (p = gain_exponent, default 2: the motion is
//    the simulation's own early on, the target's at the end), and I_i the
//    inertia about joint i of the links beyond it, laid straight. With I_i in
//    the gain one setting f_c (Hz: the frequency a joint would ring at under
//    the full gain alone) suits root and tip alike, as the h^3 scaling of
//    eq. 3-14 does for the springs. f_c = max(min_frequency, cycles / T):
//    so many cycles over the interval whatever its length (8 by default),
//    and at least 10 Hz so long intervals still settle. A damper 2 zeta sqrt(K_i I_i) goes with
//    it (zeta = 1, critical) so the joints settle instead of ringing.
//  - The torque is a linear spring: the simulator takes it implicitly, so a
//    high gain stays stable.
//  - Holding torque. A spring alone settles where gravity and wind balance
//    it, short of the target (by 3 g / (2 (2 pi f_c)^2 h) rad at a tip link:
//    about 1 degree at 12 Hz), and would never arrive. So g(s) times the
//    torque that holds the target pose still under gravity and the wind of
//    that instant (inverse dynamics at the target, at rest, on a still
//    base) is added: the target is then the equilibrium of the pull.
//  - Arrival. Once s >= arrive_after, a joint whose angle is within
//    arrive_angle of its target and whose rate is under arrive_rate is
//    snapped to the target and held (rate 0) for the rest of the interval
//    (§3.2.33: "the motion of the joint is forced to stop"). At s = 1 any
//    joint not yet arrived is snapped too, and reported as such.

#include <vector>

#include <Eigen/Core>

#include "core/linkage/chain.h"
#include "core/linkage/joint_torques.h"
#include "core/linkage/wind.h"

namespace celfx::hair {

using Vec2 = Eigen::Vector2d;

/// When eq. 3-19's torque acts. Blend (the default): from the first step,
/// with g(s) = s^p, and the springs' rest angles going from A's to B's over
/// the interval, a damped interpolation. Late (the thesis' "when the
/// position of the joint is close to the position at the target state"):
/// the lock moves on its own from key A (its springs' rest pose A's), and
/// each joint's torque switches on when the joint comes within
/// late_distance px of where key B's pose hanging from the current root puts
/// it, or at the latest at s = late_start; from its switch-on s_i its gain
/// rises as ((s - s_i) / (1 - s_i))^p and its rest angle goes to B's with it.
enum class ConvergenceSchedule { Blend, Late };

struct ConvergenceParams {
  ConvergenceSchedule schedule = ConvergenceSchedule::Blend;
  double late_distance = 8.0;   ///< px (Late)
  double late_start = 0.6;      ///< s at which every joint has switched on (Late)
  double cycles = 8.0;          ///< f_c T, full-gain cycles per interval
  double min_frequency = 10.0;  ///< f_c's floor, Hz
  double gain_exponent = 2;  ///< p of g(s) = s^p
  double damping_ratio = 1.0;
  double arrive_after = 0.5;    ///< s from which joints may arrive
  double arrive_angle = 2e-3;   ///< rad
  double arrive_rate = 0.5;     ///< rad / s
};

/// f_c for an interval of `duration` seconds.
double convergence_frequency(const ConvergenceParams& p, double duration);

/// g(s) = clamp(s, 0, 1)^p.
double convergence_gain_fraction(const ConvergenceParams& p, double s);

/// I_i of every joint: the inertia about joint i of the links beyond it
/// (links i..n-1 of a serial chain, link i's subtree of a tree) laid out
/// straight (an upper bound over poses), O(n) by subtree sums.
Eigen::VectorXd outboard_inertia(const linkage::LinkTree& chain);

/// The torques that hold the linkage (chain or tree) still at joint angles
/// `target` (base angle 0, base still) under `gravity` and the wind of
/// time t.
Eigen::VectorXd holding_torque(const linkage::LinkTree& chain, const Eigen::VectorXd& target, const Vec2& gravity,
                               const linkage::WindParams& wind, double t);

/// Adds eq. 3-19's torque at fraction s towards `target` to `springs`:
/// K_i^conv (target_i - q_i) at full-gain frequency `frequency` (Hz) and
/// its damper, plus g(s) `holding` (empty for none), as above.
void add_convergence_torque(linkage::JointSprings& springs, const ConvergenceParams& p, double frequency, double s,
                            const Eigen::VectorXd& target, const Eigen::VectorXd& inertia,
                            const Eigen::VectorXd& holding);

/// The same with a gain fraction per joint (`g`, each in [0, 1]: the Late
/// schedule's), g_i in place of g(s) for joint i.
void add_convergence_torque(linkage::JointSprings& springs, const ConvergenceParams& p, double frequency,
                            const Eigen::VectorXd& g, const Eigen::VectorXd& target, const Eigen::VectorXd& inertia,
                            const Eigen::VectorXd& holding);

}  // namespace celfx::hair
