// SPDX-License-Identifier: Apache-2.0
#pragma once
// The in-betweens of one hair lock over one key interval (§3.2.33): the
// chain starts at rest in key A's pose, is simulated (core/linkage) under
// gravity, wind, impulses and a base moving from A's root to B's, with the
// convergence torque towards B's angles (convergence.h); link lengths and
// the springs' rest angles go linearly from A's to B's (the thesis
// interpolates the lengths; moving the rest angles with them keeps eq.
// 3-16's springs from pulling the lock back to A at the end). The rest pose
// is held against gravity (the torque that keeps it still, weighted by
// 1 - g(s) as the convergence gain g takes over), so that key A is the rest
// state: a lock drawn at 45 degrees does not droop at once. The root
// follows a quintic ease from A's root to B's (still at both keys).
//
// Frame f of `frames` lies at time f / fps; the simulation's fixed step h
// is the linkage's (1/1200 s by default), and frame f is the state at step
// round(f * N / frames), N = round(frames / (fps h)) the interval's steps.
// Frame 0 is key A and frame `frames` is key B (see IntervalResult for the
// tolerance).

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "core/hair/convergence.h"
#include "core/linkage/simulator.h"
#include "core/status.h"

namespace celfx::hair {

using Vec2 = Eigen::Vector2d;

/// A lock's joints at the two keys: root first, the same count (>= 2) in
/// both (core/skeleton's resample_at_fractions gives B the joints of A),
/// canonical frame. No key B (empty): the free motion from key A
/// (free_motion.h; IntervalCache and simulationCache keep both kinds).
struct LockKeys {
  std::vector<Vec2> key_a, key_b;
  /// A forked lock (Fig. 3-11): link i hangs from link parent[i] (-1: the
  /// root), key_a's points in core/linkage/chain.h's tree convention (the
  /// root, then each link's end); empty: a serial chain.
  std::vector<int> parent;
};

/// Gravity and the wind at one frame of the interval (animated
/// parameters): what IntervalParams::forcing holds per frame.
struct Forcing {
  Vec2 gravity{0.0, -980.0};  ///< px / s^2
  double wind_direction = 0;  ///< radians (linkage::WindParams::direction)
  double wind_speed = 0;      ///< px / s
  double gust_amplitude = 0;
  bool operator==(const Forcing& o) const {
    return gravity == o.gravity && wind_direction == o.wind_direction && wind_speed == o.wind_speed &&
           gust_amplitude == o.gust_amplitude;
  }
  bool operator!=(const Forcing& o) const { return !(*this == o); }
};

struct IntervalParams {
  int frames = 12;    ///< frames from key A (0) to key B (frames), >= 1
  double fps = 24.0;  ///< > 0
  linkage::SimulationParams sim;
  ConvergenceParams convergence;
  std::vector<linkage::Impulse> impulses;  ///< times in seconds from key A
  /// The head (the anchor the roots hang from) at every frame, 0..frames
  /// (frames + 1 points, canonical frame), or empty for a still head. A
  /// moving head drives the base: the root goes as head(t) - head(0) from
  /// A's root, plus the eased share of what is left to B's root, so it is
  /// A's root at key A and B's at key B (head_offset).
  std::vector<Vec2> head;
  /// Gravity and wind that change over the interval: their values at every
  /// frame 0..frames (frames + 1 of them), joined linearly in time between
  /// frames, so any step sees the same values whatever frame is rendered;
  /// or empty for sim.gravity and sim.wind throughout. The wind's other
  /// fields (air density, width, gust period and seed) are sim.wind's.
  std::vector<Forcing> forcing;
  /// The head and body the links are kept out of (core/linkage/
  /// collider.h, time 0 at key A), or null for none; collider_id names it
  /// in cache keys (interval_cache_key) and must change when it does.
  /// Contact samples inside it in key A's pose, or in key B's at the end,
  /// are exempt (drawn over it).
  std::shared_ptr<const linkage::Collider> collider;
  std::uint64_t collider_id = 0;
  /// Per link, the capsule radius the collider keeps out (full-resolution
  /// px; the lock's half-width there, skeleton::link_radii), or empty for
  /// sim.radius: set per lock.
  std::vector<double> contact_radius;
};

/// Sets sp's gravity, wind direction, speed and gust amplitude to `f`
/// (the wind's other fields are left).
void set_forcing(linkage::SimulationParams& sp, const Forcing& f);
inline void set_forcing(IntervalParams& ip, const Forcing& f) { set_forcing(ip.sim, f); }

/// The forcing at time t (seconds from key A) of frames `forcing` spaced
/// frame_time apart: linear between frames, clamped at the ends.
Forcing forcing_at(const std::vector<Forcing>& forcing, double frame_time, double t);

/// Where the base is at time t (seconds from key A) of an interval of
/// `span` seconds: still, or following `head` (params.head) through a
/// Catmull-Rom spline of its frames, its velocity and acceleration exact for
/// that spline. The offset from the base's eased path, zero for a still or
/// absent head; frame_time = 1 / fps.
struct HeadOffset {
  Vec2 position{0, 0}, velocity{0, 0}, acceleration{0, 0};
};
HeadOffset head_offset(const std::vector<Vec2>& head, double frame_time, double t, double ease, double ease_d1,
                       double ease_d2, double span);

struct IntervalResult {
  /// frames + 1 poses: the joint positions of every frame, root first.
  std::vector<std::vector<Vec2>> joints;
  /// Absolute link angles of every frame (the features of §3.2.34).
  std::vector<Eigen::VectorXd> angles;
  /// Per joint, the interval fraction s at which it arrived and was held;
  /// 1 for a joint snapped at the end.
  std::vector<double> arrival;
  /// Largest |q - target| (rad) of the joints not arrived when s reached 1,
  /// before they were snapped (0 when all had arrived).
  double final_angle_error = 0;
  /// Largest distance (px) between the last frame's joints and key B's: the
  /// snap makes it round-off (the tests hold it to 1e-6 px).
  double final_position_error = 0;
};

/// Appends the simulator's pose now to `out`: its joint positions and
/// absolute link angles (each link's joint angle plus its parent's
/// absolute angle: for a chain, the sums of the joint angles).
void record_pose(IntervalResult& out, const linkage::LinkageSimulator& sim);

/// Simulates the interval. Fails on mismatched or degenerate keys (joint
/// counts, coincident joints) or bad parameters (a head of another length
/// than frames + 1).
Status simulate_interval(IntervalResult& out, const LockKeys& keys, const IntervalParams& params);

}  // namespace celfx::hair
