// SPDX-License-Identifier: Apache-2.0
#include "core/motion_clone/clone_motion.h"

#include <cmath>
#include <string>

namespace celfx::motion_clone {

std::vector<double> joint_fractions(const std::vector<double>& lengths) {
  double total = 0;
  for (double h : lengths) total += h;
  std::vector<double> f;
  double at = 0;
  for (double h : lengths) {
    f.push_back(total > 0 ? at / total : 0.0);
    at += h;
  }
  return f;
}

Eigen::VectorXd resample_acceleration(const TorqueTrack& track, int frame, const std::vector<double>& at) {
  const Eigen::VectorXd a = track_acceleration(track, frame);
  const std::vector<double>& x = track.fraction;
  const size_t n = x.size();
  Eigen::VectorXd out(Eigen::Index(at.size()));
  size_t k = 0;
  for (size_t i = 0; i < at.size(); ++i) {
    const double u = at[i];
    if (n == 1 || u <= x[0]) {
      out(Eigen::Index(i)) = a(0);
      continue;
    }
    if (u >= x[n - 1]) {
      out(Eigen::Index(i)) = a(Eigen::Index(n - 1));
      continue;
    }
    if (k >= n - 1 || u < x[k]) k = 0;
    while (k + 2 < n && u > x[k + 1]) ++k;
    const double w = (u - x[k]) / (x[k + 1] - x[k]);
    out(Eigen::Index(i)) = (1 - w) * a(Eigen::Index(k)) + w * a(Eigen::Index(k + 1));
  }
  return out;
}

namespace {

// The right-hand side of eq. 3-9 divided by I: theta'' for state (q, w)
// under the frame's drive acceleration `drive` (H / I / L).
struct Rhs {
  const Eigen::VectorXd* rest;
  double k, c;
  void operator()(Eigen::VectorXd& dq, Eigen::VectorXd& dw, const Eigen::VectorXd& q, const Eigen::VectorXd& w,
                  const Eigen::VectorXd& drive) const {
    dq = w;
    dw = drive + k * (*rest - q) - c * w;
  }
};

// One RK4 step (eq. 3.4) of length h with a constant drive.
void rk4_step(Eigen::VectorXd& q, Eigen::VectorXd& w, const Eigen::VectorXd& drive, const Rhs& f, double h) {
  Eigen::VectorXd k1q, k1w, k2q, k2w, k3q, k3w, k4q, k4w;
  f(k1q, k1w, q, w, drive);
  f(k2q, k2w, q + 0.5 * h * k1q, w + 0.5 * h * k1w, drive);
  f(k3q, k3w, q + 0.5 * h * k2q, w + 0.5 * h * k2w, drive);
  f(k4q, k4w, q + h * k3q, w + h * k3w, drive);
  q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
  w += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
}

}  // namespace

Status clone_motion(ClonedMotion& out, const TorqueTrack& track, const CloneTarget& target, const CloneParams& params) {
  out = ClonedMotion{};
  const int n = track.joints();
  if (track.frames() < kMinReferenceFrames)
    return Status::bad_input("clone_motion: the torque track has " + std::to_string(track.frames()) +
                             " frames; at least " + std::to_string(kMinReferenceFrames) + " are needed");
  if (n < 1 || track.inertia.size() != size_t(n) || track.rest_angle.size() != size_t(n))
    return Status::bad_input("clone_motion: the torque track's joint arrays disagree in size");
  for (int t = 0; t < track.frames(); ++t)
    if (track.torque[size_t(t)].size() != n)
      return Status::bad_input("clone_motion: torque track frame " + std::to_string(t) + " has " +
                               std::to_string(track.torque[size_t(t)].size()) + " torques, not " + std::to_string(n));
  if (!(track.fps > 0)) return Status::bad_input("clone_motion: the torque track's fps is not positive");
  const int nt = int(target.lengths.size());
  if (nt < 1) return Status::bad_input("clone_motion: the target lock has no links");
  if (target.rest_angle.size() != nt)
    return Status::bad_input("clone_motion: the target has " + std::to_string(nt) + " links but " +
                             std::to_string(target.rest_angle.size()) + " rest angles");
  double length = 0;
  for (int j = 0; j < nt; ++j) {
    const double h = target.lengths[size_t(j)];
    if (!(h > 0) || !std::isfinite(h))
      return Status::bad_input("clone_motion: target link " + std::to_string(j) + " has length " + std::to_string(h));
    length += h;
  }
  if (!std::isfinite(params.stiffness) || !(params.restoring >= 0) || !std::isfinite(params.restoring) ||
      !(params.damping_ratio >= 0) || !std::isfinite(params.damping_ratio) || params.substeps < 1 ||
      params.substeps > 1000)
    return Status::bad_param("clone_motion: stiffness must be finite, restoring and damping ratio >= 0, substeps "
                             "in 1-1000");
  double L = params.stiffness;
  if (!(L > 0)) {
    if (!(track.reference_length > 0))
      return Status::bad_input("clone_motion: the torque track has no reference length for the default stiffness");
    L = track.reference_length / length;
  }
  out.stiffness = L;
  const std::vector<double> u = joint_fractions(target.lengths);
  const Rhs f{&target.rest_angle, params.restoring, 2 * params.damping_ratio * std::sqrt(params.restoring)};
  Eigen::VectorXd q = target.rest_angle, w = Eigen::VectorXd::Zero(nt);
  const double half = 0.5 / track.fps, h = half / params.substeps;
  auto advance = [&](const Eigen::VectorXd& drive) {
    for (int i = 0; i < params.substeps; ++i) rk4_step(q, w, drive, f, h);
  };
  for (int t = 0; t < track.frames(); ++t) {
    const Eigen::VectorXd drive = resample_acceleration(track, t, u) / L;
    advance(drive);  // [T - s/2, T]
    out.angles.push_back(q);
    advance(drive);  // [T, T + s/2]
  }
  return Status::ok();
}

std::vector<Eigen::Vector2d> chain_points(const Eigen::Vector2d& root, const std::vector<double>& lengths,
                                          const Eigen::VectorXd& angles) {
  std::vector<Eigen::Vector2d> p{root};
  for (size_t j = 0; j < lengths.size(); ++j)
    p.push_back(p.back() + lengths[j] * Eigen::Vector2d(std::cos(angles(Eigen::Index(j))), std::sin(angles(Eigen::Index(j)))));
  return p;
}

}  // namespace celfx::motion_clone
