// SPDX-License-Identifier: Apache-2.0
#pragma once
// LinkageSimulator: the time stepping of one lock's linkage, a serial chain
// or a tree (chain.h) (§3.2.31-32).
//
// Numerics. A fixed internal step h (default 1/1200 s: 50 steps a frame at
// 24 fps, and a whole number of steps per frame at 24, 25, 30, 48, 50 and
// 60 fps), independent of the frame rate, so a shot renders the same motion
// at any rate. Each step is semi-implicit (symplectic) Euler,
//
//   qd+ = qd + h qdd,   q+ = q + h qd+,
//
// with the joint springs and dampers (eqs. 3-16, 3-18 and the convergence
// torque of eq. 3-19) taken implicitly: tau_s = -k (q+ - target) - d qd+
// expands to the explicit torque, minus k h qd, minus (h d + h^2 k) qdd.
// The last term is an armature on each joint, which the articulated-body
// algorithm takes exactly in O(n) (it adds to D_i). The linear joint springs
// are then unconditionally stable however stiff (backward Euler in them,
// which damps a little); gravity, wind and the coupling between links are
// explicit and symplectic, which conserves the energy of an undamped chain
// to O(h). Deterministic: the same inputs give bitwise the same states.

#include <functional>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/linkage/base_motion.h"
#include "core/linkage/chain.h"
#include "core/linkage/collider.h"
#include "core/linkage/forward_dynamics.h"
#include "core/linkage/joint_torques.h"
#include "core/linkage/kinematics.h"
#include "core/linkage/wind.h"
#include "core/status.h"

namespace celfx::linkage {

/// The animator's impulse (§3.2.32): a linear impulse (px mass / s) on link
/// `link` at fraction `position` of its length, delivered during the step
/// that contains `time` (as the force impulse / h).
struct Impulse {
  int link = 0;
  double time = 0;
  Vec2 impulse{0, 0};
  double position = 0.5;
};

/// Where the base is at time t; an empty function keeps it fixed at the
/// origin with angle 0 (joint_positions are then relative to the root).
using BaseTrajectory = std::function<BaseState(double t)>;

/// Called at the start of every step, before the forces: may add springs
/// (the convergence torque), hold joints (held[i] = 1: joint i does not
/// move during the step) and move q, qd (to snap a held joint).
using JointController = std::function<void(double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, JointSprings& springs,
                                           std::vector<char>& held)>;

struct SimulationParams {
  double step = 1.0 / 1200.0;  ///< h, seconds
  Vec2 gravity{0.0, -980.0};   ///< px / s^2
  double radius = 2.0;         ///< link cylinder radius, px (eq. 3-13)
  double density = 1.0;        ///< mass per px^3 (eq. 3-13)
  JointParams joints;
  WindParams wind;
};

class LinkageSimulator {
 public:
  /// A chain of links `lengths` at rest angles q_rest, starting at q0 with
  /// zero rates. Fails on bad lengths, sizes or parameters.
  Status reset(const std::vector<double>& lengths, const Eigen::VectorXd& q_rest, const Eigen::VectorXd& q0,
               const SimulationParams& params, BaseTrajectory base = {});
  /// The same for a tree of links hanging from `parent` (chain.h; a forked
  /// lock, Fig. 3-11). With parent[i] = i - 1 it is the serial reset.
  Status reset(const std::vector<double>& lengths, const std::vector<int>& parent, const Eigen::VectorXd& q_rest,
               const Eigen::VectorXd& q0, const SimulationParams& params, BaseTrajectory base = {});

  void set_controller(JointController controller) { controller_ = std::move(controller); }
  /// Changes the links' lengths (and so masses and inertias), keeping q.
  Status set_link_lengths(const std::vector<double>& lengths);
  /// Changes the rest angles of eq. 3-16's springs (and of the limits).
  Status set_rest_angles(const Eigen::VectorXd& q_rest);
  Status add_impulse(const Impulse& impulse);
  /// Changes gravity and the wind from the next step on (animated ones).
  void set_environment(const Vec2& gravity, const WindParams& wind) {
    params_.gravity = gravity;
    params_.wind = wind;
  }
  /// Keeps the links, capsules of `radius` (one per link; empty: all
  /// params.radius), out of `collider` (collider.h) from the next step on,
  /// but for the samples `exempt` (samples_in_contact's layout; empty for
  /// none); null removes it. Fails on a radius count other than the links'.
  Status set_collider(std::shared_ptr<const Collider> collider, std::vector<double> radius = {},
                      std::vector<char> exempt = {});
  /// The contact samples (collider.h) of capsules `radius` (as above) in
  /// contact with `collider` in pose q at time t: what to exempt for a pose
  /// drawn over the collider.
  std::vector<char> samples_in_contact(const Collider& collider, const std::vector<double>& radius,
                                       const Eigen::VectorXd& q, double t) const;
  /// Overrides the state (q, qd of chain size).
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
    q_ = q;
    qd_ = qd;
  }

  /// One step of h.
  void step();
  /// Steps until time() is the step nearest to t (never backwards).
  void advance_to(double t);

  double time() const { return double(steps_) * params_.step; }
  long steps() const { return steps_; }
  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& qd() const { return qd_; }
  const Eigen::VectorXd& q_rest() const { return q_rest_; }
  const LinkTree& chain() const { return chain_; }
  const SimulationParams& params() const { return params_; }
  BaseState base_at(double t) const { return base_ ? base_(t) : BaseState{}; }
  /// World points now: n + 1, the root first, then each link's end (chain.h).
  std::vector<Vec2> joint_positions() const { return linkage::joint_positions(chain_, base_at(time()), q_); }
  /// Kinetic plus gravitational potential energy now (world frame, for
  /// tests of the integrator; meaningful for a still base).
  double energy() const;

 private:
  LinkTree chain_;
  SimulationParams params_;
  BaseTrajectory base_;
  JointController controller_;
  std::vector<Impulse> impulses_;
  std::shared_ptr<const Collider> collider_;
  std::vector<char> exempt_;
  std::vector<double> contact_radius_;
  Eigen::VectorXd q_rest_, q_, qd_, qdd_, tau_, armature_;
  JointSprings springs_;
  std::vector<ChainPart> parts_;  ///< tree_parts(chain_), the topology's, fixed at reset
  std::vector<char> held_;
  std::vector<Force> f_ext_;
  ChainKinematics kin_;
  AbaWorkspace ws_;
  long steps_ = 0;
};

}  // namespace celfx::linkage
