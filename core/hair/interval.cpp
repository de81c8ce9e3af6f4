// SPDX-License-Identifier: Apache-2.0
#include "core/hair/interval.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace celfx::hair {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Quintic ease 10 s^3 - 15 s^4 + 6 s^5 and its first two derivatives in s:
// still (zero velocity and acceleration) at both ends.
struct Ease {
  double value, d1, d2;
};
Ease quintic_ease(double s) {
  s = std::clamp(s, 0.0, 1.0);
  const double s2 = s * s, s3 = s2 * s;
  return {s3 * (10 - 15 * s + 6 * s2), 30 * s2 * (1 - 2 * s + s2), 60 * s * (1 - 3 * s + 2 * s2)};
}

}  // namespace

Status simulate_interval(IntervalResult& out, const LockKeys& keys, const IntervalParams& params) {
  out = IntervalResult{};
  if (keys.key_a.size() < 2 || keys.key_a.size() != keys.key_b.size())
    return Status::bad_input("simulate_interval: key A has " + std::to_string(keys.key_a.size()) +
                             " joints and key B " + std::to_string(keys.key_b.size()) +
                             " (two or more, the same number)");
  if (params.frames < 1) return Status::bad_param("simulate_interval: frames must be >= 1");
  if (!(params.fps > 0) || !std::isfinite(params.fps)) return Status::bad_param("simulate_interval: fps must be > 0");
  if (!(params.sim.step > 0)) return Status::bad_param("simulate_interval: the step must be > 0");

  linkage::SerialChain chain_a, chain_b;
  Eigen::VectorXd qa, qb;
  if (Status s = linkage::chain_from_joints(chain_a, qa, keys.key_a, 0.0, params.sim.radius, params.sim.density); !s)
    return Status::bad_input("simulate_interval: key A: " + s.message());
  if (Status s = linkage::chain_from_joints(chain_b, qb, keys.key_b, 0.0, params.sim.radius, params.sim.density); !s)
    return Status::bad_input("simulate_interval: key B: " + s.message());
  const int n = chain_a.size();
  // The target the short way round from A, joint by joint.
  Eigen::VectorXd target(n);
  for (int i = 0; i < n; ++i) target(i) = qa(i) + std::remainder(qb(i) - qa(i), 2 * kPi);

  const double T = params.frames / params.fps;
  const long total = std::max(1L, long(std::llround(T / params.sim.step)));
  const double h = params.sim.step;
  const double span = double(total) * h;  // the simulated interval (T to within h/2)
  const Vec2 root_a = keys.key_a.front(), root_b = keys.key_b.front();
  linkage::BaseTrajectory base = [=](double t) {
    const Ease e = quintic_ease(t / span);
    linkage::BaseState b;
    b.position = root_a + e.value * (root_b - root_a);
    b.velocity = (e.d1 / span) * (root_b - root_a);
    b.acceleration = (e.d2 / (span * span)) * (root_b - root_a);
    return b;
  };

  linkage::LinkageSimulator sim;
  if (Status s = sim.reset(chain_a.length, qa, qa, params.sim, base); !s) return s;
  for (const linkage::Impulse& im : params.impulses)
    if (Status s = sim.add_impulse(im); !s) return s;

  std::vector<char> arrived(size_t(n), 0);
  out.arrival.assign(size_t(n), 1.0);
  Eigen::VectorXd inertia = outboard_inertia(sim.chain());
  const ConvergenceParams& cp = params.convergence;
  const double frequency = convergence_frequency(cp, span);
  sim.set_controller([&](double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, linkage::JointSprings& springs,
                         std::vector<char>& held) {
    const double s = t / span;
    for (int i = 0; i < n; ++i) {
      if (!arrived[size_t(i)] && s >= cp.arrive_after && std::abs(q(i) - target(i)) < cp.arrive_angle &&
          std::abs(qd(i)) < cp.arrive_rate) {
        arrived[size_t(i)] = 1;
        out.arrival[size_t(i)] = s;
      }
      if (arrived[size_t(i)]) {
        q(i) = target(i);
        qd(i) = 0;
        held[size_t(i)] = 1;
      }
    }
    const Eigen::VectorXd holding = holding_torque(sim.chain(), target, params.sim.gravity, params.sim.wind, t);
    add_convergence_torque(springs, cp, frequency, s, target, inertia, holding);
  });

  auto record = [&] {
    out.joints.push_back(sim.joint_positions());
    Eigen::VectorXd abs_angle(n);
    double a = 0;
    for (int i = 0; i < n; ++i) abs_angle(i) = a += sim.q()(i);
    out.angles.push_back(abs_angle);
  };
  record();
  std::vector<double> lengths(static_cast<size_t>(n));
  for (int f = 1; f <= params.frames; ++f) {
    const long frame_step = long(std::llround(double(f) * double(total) / params.frames));
    while (sim.steps() < frame_step) {
      const double s = double(sim.steps()) / double(total);
      for (int i = 0; i < n; ++i)
        lengths[size_t(i)] = chain_a.length[size_t(i)] + s * (chain_b.length[size_t(i)] - chain_a.length[size_t(i)]);
      if (Status st = sim.set_link_lengths(lengths); !st) return st;
      if (Status st = sim.set_rest_angles(qa + s * (target - qa)); !st) return st;
      inertia = outboard_inertia(sim.chain());
      sim.step();
    }
    if (f == params.frames) {
      // s = 1: B's lengths, and the joints that have not arrived snapped.
      if (Status st = sim.set_link_lengths(chain_b.length); !st) return st;
      Eigen::VectorXd q = sim.q(), qd = sim.qd();
      for (int i = 0; i < n; ++i) {
        if (arrived[size_t(i)]) continue;
        out.final_angle_error = std::max(out.final_angle_error, std::abs(q(i) - target(i)));
        q(i) = target(i);
        qd(i) = 0;
      }
      sim.set_state(q, qd);
    }
    record();
  }
  for (size_t j = 0; j < keys.key_b.size(); ++j)
    out.final_position_error = std::max(out.final_position_error, (out.joints.back()[j] - keys.key_b[j]).norm());
  return Status::ok();
}

}  // namespace celfx::hair
