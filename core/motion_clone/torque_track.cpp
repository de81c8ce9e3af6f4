// SPDX-License-Identifier: Apache-2.0
#include "core/motion_clone/torque_track.h"

#include <cmath>
#include <string>

#include "core/linkage/chain.h"

namespace celfx::motion_clone {

Status measure_torques(TorqueTrack& out, const ReferenceAngles& ref, double fps, double radius, double density) {
  out = TorqueTrack{};
  if (!(fps > 0) || !std::isfinite(fps)) return Status::bad_param("measure_torques: fps must be positive");
  if (!(radius > 0) || !(density > 0) || !std::isfinite(radius) || !std::isfinite(density))
    return Status::bad_param("measure_torques: radius and density must be positive");
  const int F = ref.frames();
  if (F < kMinReferenceFrames)
    return Status::bad_input("measure_torques: the reference has " + std::to_string(F) + " frame" +
                             (F == 1 ? "" : "s") + "; eq. 3.5 needs at least " + std::to_string(kMinReferenceFrames));
  const int n = ref.fit.links();
  if (n < 1 || ref.fit.fractions.size() != size_t(n) + 1)
    return Status::bad_input("measure_torques: the reference linkage is not fitted");
  for (int t = 0; t < F; ++t)
    if (ref.angles[size_t(t)].size() != n)
      return Status::bad_input("measure_torques: frame " + std::to_string(t) + " has " +
                               std::to_string(ref.angles[size_t(t)].size()) + " angles, the linkage " +
                               std::to_string(n));
  out.fps = fps;
  out.reference_length = ref.fit.total_length;
  out.radius = radius;
  out.density = density;
  for (int j = 0; j < n; ++j) {
    const double h = ref.fit.lengths[size_t(j)];
    const linkage::LinkInertia li = linkage::cylinder_link_inertia(h, radius, density);
    out.fraction.push_back(ref.fit.fractions[size_t(j)]);
    out.inertia.push_back(li.inertia + li.mass * h * h / 4);  // about the fulcrum: M h^2 / 3
    out.rest_angle.push_back(ref.angles[0](j));
  }
  const double s = 1.0 / fps;
  const Eigen::Map<const Eigen::VectorXd> I(out.inertia.data(), n);
  for (int t = 0; t < F; ++t) {
    const int tp = t == 0 ? 0 : t - 1;  // at rest before frame 0
    Eigen::VectorXd acc;
    if (t + 1 < F) {
      const Eigen::VectorXd forward = (ref.angles[size_t(t) + 1] - ref.angles[size_t(t)]) / s;
      const Eigen::VectorXd omega = (ref.angles[size_t(t)] - ref.angles[size_t(tp)]) / s;
      acc = (forward - omega) / s;  // eq. 3.5
    } else {
      acc = out.torque.back().cwiseQuotient(I);  // the last frame keeps the one before
    }
    out.torque.push_back(I.cwiseProduct(acc));  // eqs. 3.6, 3.7
  }
  return Status::ok();
}

Eigen::VectorXd track_acceleration(const TorqueTrack& track, int frame) {
  const Eigen::Map<const Eigen::VectorXd> I(track.inertia.data(), track.joints());
  return track.torque[size_t(frame)].cwiseQuotient(I);
}

}  // namespace celfx::motion_clone
