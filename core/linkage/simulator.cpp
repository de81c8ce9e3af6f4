// SPDX-License-Identifier: Apache-2.0
#include "core/linkage/simulator.h"

#include <cmath>
#include <limits>
#include <string>

namespace celfx::linkage {

Status LinkageSimulator::reset(const std::vector<double>& lengths, const Eigen::VectorXd& q_rest,
                               const Eigen::VectorXd& q0, const SimulationParams& params, BaseTrajectory base) {
  std::vector<int> parent(lengths.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = int(i) - 1;
  return reset(lengths, parent, q_rest, q0, params, std::move(base));
}

Status LinkageSimulator::reset(const std::vector<double>& lengths, const std::vector<int>& parent,
                               const Eigen::VectorXd& q_rest, const Eigen::VectorXd& q0, const SimulationParams& params,
                               BaseTrajectory base) {
  if (!(params.step > 0) || !std::isfinite(params.step))
    return Status::bad_param("LinkageSimulator: the step must be positive");
  if (Status s = make_cylinder_tree(chain_, lengths, parent, params.radius, params.density); !s) return s;
  tree_parts(parts_, chain_);
  const Eigen::Index n = Eigen::Index(lengths.size());
  if (q_rest.size() != n || q0.size() != n)
    return Status::bad_input("LinkageSimulator: " + std::to_string(lengths.size()) + " links but " +
                             std::to_string(q_rest.size()) + " rest and " + std::to_string(q0.size()) +
                             " initial angles");
  params_ = params;
  base_ = std::move(base);
  impulses_.clear();
  q_rest_ = q_rest;
  q_ = q0;
  qd_.setZero(n);
  qdd_.setZero(n);
  steps_ = 0;
  return Status::ok();
}

Status LinkageSimulator::set_link_lengths(const std::vector<double>& lengths) {
  if (int(lengths.size()) != chain_.size())
    return Status::bad_input("LinkageSimulator::set_link_lengths: " + std::to_string(lengths.size()) +
                             " lengths for " + std::to_string(chain_.size()) + " links");
  for (size_t i = 0; i < lengths.size(); ++i) {
    if (!(lengths[i] > 0) || !std::isfinite(lengths[i]))
      return Status::bad_input("LinkageSimulator::set_link_lengths: link " + std::to_string(i) + " has length " +
                               std::to_string(lengths[i]));
    const LinkInertia li = cylinder_link_inertia(lengths[i], params_.radius, params_.density);
    chain_.length[i] = lengths[i];
    chain_.mass[i] = li.mass;
    chain_.inertia[i] = li.inertia;
  }
  return Status::ok();
}

Status LinkageSimulator::set_rest_angles(const Eigen::VectorXd& q_rest) {
  if (q_rest.size() != Eigen::Index(chain_.size()))
    return Status::bad_input("LinkageSimulator::set_rest_angles: " + std::to_string(q_rest.size()) + " angles for " +
                             std::to_string(chain_.size()) + " links");
  q_rest_ = q_rest;
  return Status::ok();
}

Status LinkageSimulator::add_impulse(const Impulse& impulse) {
  if (impulse.link < 0 || impulse.link >= chain_.size())
    return Status::bad_param("LinkageSimulator::add_impulse: no link " + std::to_string(impulse.link));
  impulses_.push_back(impulse);
  return Status::ok();
}

void LinkageSimulator::step() {
  const double h = params_.step;
  const double t = time();
  const int n = chain_.size();
  const BaseState base = base_at(t);
  const BaseMotion bm = base_motion(base, params_.gravity);

  springs_.reset(n);
  add_joint_springs(springs_, chain_, params_.joints, q_rest_, parts_);
  add_soft_limits(springs_, chain_, params_.joints, q_rest_, q_);
  held_.assign(size_t(n), 0);
  if (controller_) controller_(t, q_, qd_, springs_, held_);

  chain_kinematics(kin_, chain_, base.angle, bm.velocity, q_, qd_);
  f_ext_.assign(size_t(n), Force::Zero());
  add_wind_forces(f_ext_, chain_, kin_, params_.wind, t);
  if (collider_) add_contact_forces(f_ext_, chain_, kin_, base.position, contact_radius_, *collider_, t, h, exempt_);
  for (const Impulse& im : impulses_) {
    // The step [t, t + h) that holds the impulse's time takes it whole.
    if (im.time >= t && im.time < t + h) {
      const size_t i = size_t(im.link);
      const Vec2 at = kin_.joint[i] + im.position * chain_.length[i] * kin_.direction[i];
      f_ext_[i] += force_at(im.impulse / h, at);
    }
  }
  // Implicit springs: explicit torque minus k h qd, armature h d + h^2 k;
  // a held joint has infinite armature (ABA then passes its outboard
  // inertia through rigidly and gives it no acceleration).
  tau_ = springs_.torque(q_, qd_) - h * springs_.k.cwiseProduct(qd_);
  armature_ = h * springs_.d + (h * h) * springs_.k;
  for (int i = 0; i < n; ++i)
    if (held_[size_t(i)]) armature_(i) = std::numeric_limits<double>::infinity();
  articulated_body_forward_dynamics(qdd_, kin_, bm, qd_, tau_, f_ext_, armature_, ws_);
  for (int i = 0; i < n; ++i) {
    if (held_[size_t(i)]) {
      qdd_(i) = 0;
      qd_(i) = 0;
    }
  }
  qd_ += h * qdd_;
  q_ += h * qd_;
  ++steps_;
}

Status LinkageSimulator::set_collider(std::shared_ptr<const Collider> collider, std::vector<double> radius,
                                      std::vector<char> exempt) {
  if (radius.empty()) radius.assign(size_t(chain_.size()), params_.radius);
  if (int(radius.size()) != chain_.size())
    return Status::bad_input("LinkageSimulator::set_collider: " + std::to_string(radius.size()) + " radii for " +
                             std::to_string(chain_.size()) + " links");
  if (!exempt.empty() && exempt.size() != radius.size() * kContactSamples)
    return Status::bad_input("LinkageSimulator::set_collider: " + std::to_string(exempt.size()) +
                             " exempt samples for " + std::to_string(radius.size() * kContactSamples));
  collider_ = std::move(collider);
  contact_radius_ = std::move(radius);
  exempt_ = std::move(exempt);
  return Status::ok();
}

std::vector<char> LinkageSimulator::samples_in_contact(const Collider& collider, const std::vector<double>& radius,
                                                      const Eigen::VectorXd& q, double t) const {
  const BaseState base = base_at(t);
  ChainKinematics k;
  chain_kinematics(k, chain_, base.angle, Motion::Zero(), q, Eigen::VectorXd::Zero(q.size()));
  return contact_exemptions(chain_, k, base.position,
                            radius.empty() ? std::vector<double>(size_t(chain_.size()), params_.radius) : radius,
                            collider, t);
}

void LinkageSimulator::advance_to(double t) {
  const long target = long(std::llround(t / params_.step));
  while (steps_ < target) step();
}

double LinkageSimulator::energy() const {
  const BaseState base = base_at(time());
  const BaseMotion bm = base_motion(base, params_.gravity);
  ChainKinematics k;
  chain_kinematics(k, chain_, base.angle, bm.velocity, q_, qd_);
  double e = kinetic_energy(k);
  for (int i = 0; i < chain_.size(); ++i) e -= chain_.mass[size_t(i)] * params_.gravity.dot(base.position + k.com[size_t(i)]);
  return e;
}

}  // namespace celfx::linkage
