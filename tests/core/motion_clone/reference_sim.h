// SPDX-License-Identifier: Apache-2.0
#pragma once
// A reference sequence made by our own dynamics (core/linkage): a lock of
// sprung links hanging from a fixed root, blown by a gusty wind to +x, its
// joints recorded every frame as the trunk a skeleton would give.
#include <vector>

#include "core/linkage/linkage.h"
#include "core/motion_clone/motion_clone.h"

namespace celfx::motion_clone::test {

struct SimulatedReference {
  std::vector<double> lengths;
  std::vector<Polyline> trunks;  ///< per frame, the n + 1 joints, root first
  double fps = 24;
};

/// `frames` frames at 24 fps of a lock of `links` links of `link_length` px;
/// the wind blows for `wind_seconds` (then stops) at `speed` px/s.
inline SimulatedReference simulate_reference(int links = 8, double link_length = 12, int frames = 48,
                                             double speed = 250, double wind_seconds = 1e9) {
  constexpr double kPi = 3.14159265358979323846;
  SimulatedReference r;
  r.lengths.assign(size_t(links), link_length);
  linkage::SimulationParams p;
  p.joints.ks = 30;
  p.joints.kd = 1;
  p.wind.speed = speed;
  p.wind.gust_amplitude = 0.6;
  p.wind.gust_period = 0.35;
  p.wind.gust_seed = 7;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(links);
  q(0) = -kPi / 2;
  linkage::LinkageSimulator sim;
  if (!sim.reset(r.lengths, q, q, p)) return r;
  for (int f = 0; f < frames; ++f) {
    const double t = f / r.fps;
    if (t >= wind_seconds) {
      linkage::WindParams calm = p.wind;
      calm.speed = 0;
      sim.set_environment(p.gravity, calm);
    }
    sim.advance_to(t);
    r.trunks.push_back(sim.joint_positions());
  }
  return r;
}

/// The reference's measured angles (the fit on frame 0's joints).
inline ReferenceAngles measure(const SimulatedReference& r) {
  ReferenceFit fit;
  ReferenceAngles a;
  if (!fit_reference(fit, r.trunks[0], r.trunks[0])) return a;
  std::vector<const Polyline*> tr;
  for (const Polyline& p : r.trunks) tr.push_back(&p);
  if (!measure_reference_angles(a, fit, tr)) a = ReferenceAngles{};
  return a;
}

/// Largest |a - b| over frames and joints.
inline double max_angle_error(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  double e = 0;
  for (size_t t = 0; t < a.size() && t < b.size(); ++t) e = std::max(e, (a[t] - b[t]).cwiseAbs().maxCoeff());
  return e;
}

}  // namespace celfx::motion_clone::test
