// SPDX-License-Identifier: Apache-2.0
#include "core/hair/free_motion.h"

#include <cmath>
#include <string>

#include "core/hair/convergence.h"

namespace celfx::hair {

namespace {
// linkage::WindParams::still_air for the free motion, px/s: air drag is
// linear below it. At 60 px/s a 70 px lock that a head moving 200 px in
// 1 s swings up to 64 px aside is back within 1 px of its key pose 4 s
// after the stop (tests/core/hair/test_free_motion.cpp) instead of ringing
// for a minute, and its swing itself is hardly slowed.
constexpr double kStillAir = 60;
}  // namespace

Status simulate_free_motion(IntervalResult& out, const std::vector<Vec2>& key, const IntervalParams& params) {
  return simulate_free_motion(out, key, {}, params);
}

Status simulate_free_motion(IntervalResult& out, const std::vector<Vec2>& key, const std::vector<int>& parent,
                            const IntervalParams& params) {
  out = IntervalResult{};
  if (key.size() < 2)
    return Status::bad_input("simulate_free_motion: the key has " + std::to_string(key.size()) +
                             " joints (two or more)");
  if (params.frames < 1) return Status::bad_param("simulate_free_motion: frames must be >= 1");
  if (!(params.fps > 0) || !std::isfinite(params.fps))
    return Status::bad_param("simulate_free_motion: fps must be > 0");
  if (!(params.sim.step > 0)) return Status::bad_param("simulate_free_motion: the step must be > 0");
  if (!params.head.empty() && params.head.size() < size_t(params.frames) + 1)
    return Status::bad_param("simulate_free_motion: the head has " + std::to_string(params.head.size()) +
                             " points for " + std::to_string(params.frames + 1) + " frames");
  if (!params.forcing.empty() && params.forcing.size() < size_t(params.frames) + 1)
    return Status::bad_param("simulate_free_motion: the forcing has " + std::to_string(params.forcing.size()) +
                             " frames for " + std::to_string(params.frames + 1));

  linkage::LinkTree chain;
  Eigen::VectorXd q_key;
  if (Status s = parent.empty()
                     ? linkage::chain_from_joints(chain, q_key, key, 0.0, params.sim.radius, params.sim.density)
                     : linkage::tree_from_joints(chain, q_key, key, parent, 0.0, params.sim.radius, params.sim.density);
      !s)
    return Status::bad_input("simulate_free_motion: the key: " + s.message());
  const double frame_time = 1.0 / params.fps;
  const Vec2 root = key.front();

  bool moving_head = false;
  for (const Vec2& p : params.head) moving_head = moving_head || p != params.head.front();
  linkage::BaseTrajectory base;
  if (moving_head) {
    // Past the head's last point the spline holds it (head_offset clamps).
    base = [root, head = params.head, frame_time](double t) {
      const HeadOffset o = head_offset(head, frame_time, t, 0, 0, 0, 1);
      linkage::BaseState b;
      b.position = root + o.position;
      b.velocity = o.velocity;
      b.acceleration = o.acceleration;
      return b;
    };
  } else {
    base = [root](double) {
      linkage::BaseState b;
      b.position = root;
      return b;
    };
  }

  // Gravity and wind now: sim's, or the forcing's at the step's time; the
  // holding torque follows gravity (wind excluded, see the header).
  linkage::SimulationParams sp = params.sim;
  if (!(sp.wind.still_air > 0)) sp.wind.still_air = kStillAir;
  if (!params.forcing.empty()) set_forcing(sp, forcing_at(params.forcing, frame_time, 0.0));
  const linkage::WindParams calm = linkage::calm(sp.wind);
  Vec2 held_gravity = sp.gravity;
  Eigen::VectorXd holding = holding_torque(chain, q_key, held_gravity, calm, 0.0);

  linkage::LinkageSimulator sim;
  if (Status s = sim.reset(chain.length, chain.parent, q_key, q_key, sp, base); !s) return s;
  for (const linkage::Impulse& im : params.impulses)
    if (Status s = sim.add_impulse(im); !s) return s;
  // What is drawn over the collider (a root in the scalp) is exempt.
  if (params.collider)
    if (Status s = sim.set_collider(params.collider, params.contact_radius,
                                    sim.samples_in_contact(*params.collider, params.contact_radius, q_key, 0.0));
        !s)
      return s;
  sim.set_controller([&](double, Eigen::VectorXd&, Eigen::VectorXd&, linkage::JointSprings& springs,
                         std::vector<char>&) { springs.k_target += holding; });

  auto record = [&] { record_pose(out, sim); };
  record();
  const double steps_per_frame = frame_time / params.sim.step;
  for (int f = 1; f <= params.frames; ++f) {
    const long frame_step = std::max(1L, long(std::llround(double(f) * steps_per_frame)));
    while (sim.steps() < frame_step) {
      if (!params.forcing.empty()) {
        linkage::SimulationParams now = sp;
        set_forcing(now, forcing_at(params.forcing, frame_time, sim.time()));
        sim.set_environment(now.gravity, now.wind);
        if (now.gravity != held_gravity) {
          held_gravity = now.gravity;
          holding = holding_torque(sim.chain(), q_key, held_gravity, calm, 0.0);
        }
      }
      sim.step();
    }
    record();
  }
  return Status::ok();
}

}  // namespace celfx::hair
