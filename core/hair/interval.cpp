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

HeadOffset head_offset(const std::vector<Vec2>& head, double frame_time, double t, double ease, double ease_d1,
                       double ease_d2, double span) {
  HeadOffset o;
  if (head.size() < 2) return o;
  const int last = int(head.size()) - 1;
  // Catmull-Rom through the frames' heads (one-sided tangents at the ends).
  const double u = std::clamp(t / frame_time, 0.0, double(last));
  const int i = std::min(last - 1, int(std::floor(u)));
  const double x = u - i;
  auto tangent = [&](int k) -> Vec2 {
    if (k <= 0) return head[1] - head[0];
    if (k >= last) return head[size_t(last)] - head[size_t(last - 1)];
    return 0.5 * (head[size_t(k + 1)] - head[size_t(k - 1)]);
  };
  const Vec2 p0 = head[size_t(i)], p1 = head[size_t(i + 1)], m0 = tangent(i), m1 = tangent(i + 1);
  const double x2 = x * x, x3 = x2 * x;
  const Vec2 pos = (2 * x3 - 3 * x2 + 1) * p0 + (x3 - 2 * x2 + x) * m0 + (-2 * x3 + 3 * x2) * p1 + (x3 - x2) * m1;
  const Vec2 d1 = (6 * x2 - 6 * x) * p0 + (3 * x2 - 4 * x + 1) * m0 + (-6 * x2 + 6 * x) * p1 + (3 * x2 - 2 * x) * m1;
  const Vec2 d2 = (12 * x - 6) * p0 + (6 * x - 4) * m0 + (-12 * x + 6) * p1 + (6 * x - 2) * m1;
  // offset(t) = head(t) - head(0) - ease(s) (head(T) - head(0)), s = t / span.
  const Vec2 total = head.back() - head.front();
  o.position = pos - head.front() - ease * total;
  o.velocity = d1 / frame_time - (ease_d1 / span) * total;
  o.acceleration = d2 / (frame_time * frame_time) - (ease_d2 / (span * span)) * total;
  return o;
}

void set_forcing(linkage::SimulationParams& sp, const Forcing& f) {
  sp.gravity = f.gravity;
  sp.wind.direction = f.wind_direction;
  sp.wind.speed = f.wind_speed;
  sp.wind.gust_amplitude = f.gust_amplitude;
}

void record_pose(IntervalResult& out, const linkage::LinkageSimulator& sim) {
  out.joints.push_back(sim.joint_positions());
  const Eigen::Index n = sim.q().size();
  Eigen::VectorXd abs_angle(n);
  const std::vector<int>& parent = sim.chain().parent;
  for (Eigen::Index i = 0; i < n; ++i) {
    const int up = parent.empty() ? int(i) - 1 : parent[size_t(i)];
    abs_angle(i) = (up < 0 ? 0.0 : abs_angle(up)) + sim.q()(i);
  }
  out.angles.push_back(abs_angle);
}

Forcing forcing_at(const std::vector<Forcing>& forcing, double frame_time, double t) {
  if (forcing.empty()) return Forcing{};
  const int last = int(forcing.size()) - 1;
  if (last == 0 || !(frame_time > 0)) return forcing.front();
  const double u = std::clamp(t / frame_time, 0.0, double(last));
  const int i = std::min(last - 1, int(std::floor(u)));
  const double x = u - i;
  const Forcing& a = forcing[size_t(i)];
  const Forcing& b = forcing[size_t(i + 1)];
  // a + x (b - a): a value that does not change stays exactly itself.
  Forcing f;
  f.gravity = a.gravity + x * (b.gravity - a.gravity);
  f.wind_direction = a.wind_direction + x * (b.wind_direction - a.wind_direction);
  f.wind_speed = a.wind_speed + x * (b.wind_speed - a.wind_speed);
  f.gust_amplitude = a.gust_amplitude + x * (b.gust_amplitude - a.gust_amplitude);
  return f;
}

Status simulate_interval(IntervalResult& out, const LockKeys& keys, const IntervalParams& params) {
  out = IntervalResult{};
  if (keys.key_a.size() < 2 || keys.key_a.size() != keys.key_b.size())
    return Status::bad_input("simulate_interval: key A has " + std::to_string(keys.key_a.size()) +
                             " joints and key B " + std::to_string(keys.key_b.size()) +
                             " (two or more, the same number)");
  if (params.frames < 1) return Status::bad_param("simulate_interval: frames must be >= 1");
  if (!(params.fps > 0) || !std::isfinite(params.fps)) return Status::bad_param("simulate_interval: fps must be > 0");
  if (!(params.sim.step > 0)) return Status::bad_param("simulate_interval: the step must be > 0");
  if (!params.head.empty() && params.head.size() != size_t(params.frames) + 1)
    return Status::bad_param("simulate_interval: the head has " + std::to_string(params.head.size()) +
                             " points for " + std::to_string(params.frames + 1) + " frames");
  if (!params.forcing.empty() && params.forcing.size() != size_t(params.frames) + 1)
    return Status::bad_param("simulate_interval: the forcing has " + std::to_string(params.forcing.size()) +
                             " frames for " + std::to_string(params.frames + 1));

  linkage::LinkTree chain_a, chain_b;
  Eigen::VectorXd qa, qb;
  auto linkage_of = [&](linkage::LinkTree& tree, Eigen::VectorXd& q, const std::vector<Vec2>& points) {
    return keys.parent.empty()
               ? linkage::chain_from_joints(tree, q, points, 0.0, params.sim.radius, params.sim.density)
               : linkage::tree_from_joints(tree, q, points, keys.parent, 0.0, params.sim.radius, params.sim.density);
  };
  if (Status s = linkage_of(chain_a, qa, keys.key_a); !s) return Status::bad_input("simulate_interval: key A: " + s.message());
  if (Status s = linkage_of(chain_b, qb, keys.key_b); !s) return Status::bad_input("simulate_interval: key B: " + s.message());
  const int n = chain_a.size();
  // The target the short way round from A, joint by joint.
  Eigen::VectorXd target(n);
  for (int i = 0; i < n; ++i) target(i) = qa(i) + std::remainder(qb(i) - qa(i), 2 * kPi);

  const double T = params.frames / params.fps;
  const long total = std::max(1L, long(std::llround(T / params.sim.step)));
  const double h = params.sim.step;
  const double span = double(total) * h;  // the simulated interval (T to within h/2)
  const Vec2 root_a = keys.key_a.front(), root_b = keys.key_b.front();
  // A still head (or none) leaves the eased base as it is, bit for bit.
  bool moving_head = false;
  for (const Vec2& p : params.head) moving_head = moving_head || p != params.head.front();
  const std::vector<Vec2> head = moving_head ? params.head : std::vector<Vec2>{};
  // The head's frames lie at f * span / frames (the frames' steps, as recorded).
  const double frame_time = span / params.frames;
  linkage::BaseTrajectory base = [=](double t) {
    const Ease e = quintic_ease(t / span);
    linkage::BaseState b;
    b.position = root_a + e.value * (root_b - root_a);
    b.velocity = (e.d1 / span) * (root_b - root_a);
    b.acceleration = (e.d2 / (span * span)) * (root_b - root_a);
    if (!head.empty()) {
      const HeadOffset o = head_offset(head, frame_time, std::clamp(t, 0.0, span), e.value, e.d1, e.d2, span);
      b.position += o.position;
      b.velocity += o.velocity;
      b.acceleration += o.acceleration;
    }
    return b;
  };

  // Gravity and wind now: sim.gravity and sim.wind, or the forcing's
  // frames at the step's time (set before every step).
  linkage::SimulationParams sp = params.sim;
  if (!params.forcing.empty()) set_forcing(sp, forcing_at(params.forcing, frame_time, 0.0));
  const Vec2& gravity = sp.gravity;
  const linkage::WindParams& wind = sp.wind;

  linkage::LinkageSimulator sim;
  if (Status s = sim.reset(chain_a.length, chain_a.parent, qa, qa, sp, base); !s) return s;
  for (const linkage::Impulse& im : params.impulses)
    if (Status s = sim.add_impulse(im); !s) return s;
  if (params.collider) {
    // Exempt what is drawn over the collider at either key.
    const std::vector<double>& radius = params.contact_radius;
    std::vector<char> exempt = sim.samples_in_contact(*params.collider, radius, qa, 0.0);
    const std::vector<char> at_b = sim.samples_in_contact(*params.collider, radius, target, span);
    for (size_t i = 0; i < exempt.size(); ++i) exempt[i] = exempt[i] || at_b[i];
    if (Status s = sim.set_collider(params.collider, radius, std::move(exempt)); !s) return s;
  }

  const linkage::WindParams calm = linkage::calm(params.sim.wind);
  std::vector<char> arrived(size_t(n), 0);
  out.arrival.assign(size_t(n), 1.0);
  Eigen::VectorXd inertia = outboard_inertia(sim.chain());
  const ConvergenceParams& cp = params.convergence;
  const double frequency = convergence_frequency(cp, span);
  // The Late schedule: each joint's switch-on fraction s_i (-1: not yet)
  // and its gain fraction now (convergence.h).
  const bool late = cp.schedule == ConvergenceSchedule::Late;
  std::vector<double> switched(size_t(n), -1.0);
  Eigen::VectorXd late_gain = Eigen::VectorXd::Zero(n);
  auto switch_on = [&](double s) {
    const std::vector<Vec2> now = sim.joint_positions();
    const std::vector<Vec2> at_b = linkage::joint_positions(sim.chain(), sim.base_at(sim.time()), target);
    for (int i = 0; i < n; ++i) {
      double& si = switched[size_t(i)];
      // Joint i turns link i: where its outboard end is against B's.
      if (si < 0 && (s >= cp.late_start || (now[size_t(i) + 1] - at_b[size_t(i) + 1]).norm() < cp.late_distance))
        si = s;
      late_gain(i) = si < 0 ? 0.0 : convergence_gain_fraction(cp, si < 1 ? (s - si) / (1 - si) : 1.0);
    }
  };
  sim.set_controller([&](double t, Eigen::VectorXd& q, Eigen::VectorXd& qd, linkage::JointSprings& springs,
                         std::vector<char>& held) {
    const double s = t / span;
    for (int i = 0; i < n; ++i) {
      if (!arrived[size_t(i)] && (!late || switched[size_t(i)] >= 0) && s >= cp.arrive_after &&
          std::abs(q(i) - target(i)) < cp.arrive_angle && std::abs(qd(i)) < cp.arrive_rate) {
        arrived[size_t(i)] = 1;
        out.arrival[size_t(i)] = s;
      }
      if (arrived[size_t(i)]) {
        q(i) = target(i);
        qd(i) = 0;
        held[size_t(i)] = 1;
      }
    }
    const Eigen::VectorXd holding = holding_torque(sim.chain(), target, gravity, wind, t);
    if (late) {
      add_convergence_torque(springs, cp, frequency, late_gain, target, inertia, holding);
      const Eigen::VectorXd rest_hold = holding_torque(sim.chain(), sim.q_rest(), gravity, calm, t);
      springs.k_target += (Eigen::VectorXd::Ones(n) - late_gain).cwiseProduct(rest_hold);
      return;
    }
    add_convergence_torque(springs, cp, frequency, s, target, inertia, holding);
    // The springs' rest pose held against gravity while the convergence
    // gain g(s) has not taken over, so key A is the rest state (a lock
    // drawn at 45 degrees does not droop): (1 - g(s)) times the torque that
    // holds the rest angles still under gravity alone (wind moves the lock).
    const double g = convergence_gain_fraction(cp, s);
    if (g < 1) springs.k_target += (1 - g) * holding_torque(sim.chain(), sim.q_rest(), gravity, calm, t);
  });

  auto record = [&] { record_pose(out, sim); };
  record();
  std::vector<double> lengths(static_cast<size_t>(n));
  for (int f = 1; f <= params.frames; ++f) {
    const long frame_step = long(std::llround(double(f) * double(total) / params.frames));
    while (sim.steps() < frame_step) {
      const double s = double(sim.steps()) / double(total);
      for (int i = 0; i < n; ++i)
        lengths[size_t(i)] = chain_a.length[size_t(i)] + s * (chain_b.length[size_t(i)] - chain_a.length[size_t(i)]);
      if (Status st = sim.set_link_lengths(lengths); !st) return st;
      if (late) {
        switch_on(s);
        if (Status st = sim.set_rest_angles(qa + late_gain.cwiseProduct(target - qa)); !st) return st;
      } else if (Status st = sim.set_rest_angles(qa + s * (target - qa)); !st) {
        return st;
      }
      inertia = outboard_inertia(sim.chain());
      if (!params.forcing.empty()) {
        set_forcing(sp, forcing_at(params.forcing, frame_time, sim.time()));
        sim.set_environment(sp.gravity, sp.wind);
      }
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
