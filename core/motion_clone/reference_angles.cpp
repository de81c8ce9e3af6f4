// SPDX-License-Identifier: Apache-2.0
#include "core/motion_clone/reference_angles.h"

#include <cmath>

namespace celfx::motion_clone {

namespace {
constexpr double kPi = 3.14159265358979323846;

// The angle equal to a modulo 2 pi nearest to `near`.
double unwrap_near(double a, double near) { return near + std::remainder(a - near, 2 * kPi); }
}  // namespace

Status fit_reference(ReferenceFit& out, const Polyline& trunk, const Polyline& joints) {
  out = ReferenceFit{};
  if (joints.size() < 2) return Status::bad_input("fit_reference: the first frame's lock has fewer than two joints");
  const double total = skeleton::polyline_length(trunk);
  if (!(total > 0) || !std::isfinite(total)) return Status::bad_input("fit_reference: the first frame's trunk has zero length");
  // Each joint's fraction: its arc length along the joints' own polyline
  // measured on the trunk (joints lie on the trunk; DCE keeps trunk points),
  // found as the nearest trunk point's arc length, forced increasing.
  const std::vector<double> tf = skeleton::arclength_fractions(trunk);
  std::vector<double> f;
  size_t from = 0;
  for (size_t j = 0; j < joints.size(); ++j) {
    size_t best = from;
    double bd = (trunk[from] - joints[j]).squaredNorm();
    for (size_t i = from; i < trunk.size(); ++i) {
      const double d = (trunk[i] - joints[j]).squaredNorm();
      if (d < bd) bd = d, best = i;
    }
    f.push_back(tf[best]);
    from = best;
  }
  f.front() = 0.0;
  f.back() = 1.0;
  for (size_t j = 1; j < f.size(); ++j)
    if (!(f[j] > f[j - 1]))
      return Status::bad_input("fit_reference: joints " + std::to_string(j - 1) + " and " + std::to_string(j) +
                               " of the first frame coincide along the trunk");
  const Polyline p = skeleton::resample_at_fractions(trunk, f);
  for (size_t j = 0; j + 1 < p.size(); ++j) {
    const double len = (p[j + 1] - p[j]).norm();
    if (!(len > 0))
      return Status::bad_input("fit_reference: link " + std::to_string(j) + " of the first frame has zero length");
    out.lengths.push_back(len);
  }
  out.fractions = f;
  out.total_length = total;
  return Status::ok();
}

Status fit_reference(ReferenceFit& out, const skeleton::Skeleton& first_frame) {
  return fit_reference(out, first_frame.trunk, first_frame.joints);
}

Status measure_reference_angles(ReferenceAngles& out, const ReferenceFit& fit,
                                const std::vector<const Polyline*>& trunks) {
  out = ReferenceAngles{};
  out.fit = fit;
  const int n = fit.links();
  if (n < 1 || fit.fractions.size() != size_t(n) + 1)
    return Status::bad_input("measure_reference_angles: the reference linkage is not fitted");
  if (trunks.empty()) return Status::bad_input("measure_reference_angles: the reference has no frames");
  int missing_from = -1;
  auto close_run = [&](int end) {
    if (missing_from < 0) return;
    out.warnings.push_back("reference lock missing on frame" +
                           (end - 1 > missing_from ? "s " + std::to_string(missing_from) + "-" + std::to_string(end - 1)
                                                   : " " + std::to_string(missing_from)) +
                           ": its angles are held from frame " + std::to_string(missing_from - 1));
    missing_from = -1;
  };
  for (size_t t = 0; t < trunks.size(); ++t) {
    const Polyline* tr = trunks[t];
    const bool present = tr && tr->size() >= 2 && skeleton::polyline_length(*tr) > 0;
    if (!present) {
      if (t == 0) return Status::bad_input("measure_reference_angles: the reference lock is missing on frame 0, "
                                           "where the linkage is fitted");
      out.angles.push_back(out.angles.back());
      out.held_frames.push_back(int(t));
      if (missing_from < 0) missing_from = int(t);
      continue;
    }
    close_run(int(t));
    const Polyline p = skeleton::resample_at_fractions(*tr, fit.fractions);
    Eigen::VectorXd a(n);
    for (int j = 0; j < n; ++j) {
      const Vec2 d = p[size_t(j) + 1] - p[size_t(j)];
      if (!(d.norm() > 0))
        return Status::bad_input("measure_reference_angles: frame " + std::to_string(t) + ": joints " +
                                 std::to_string(j) + " and " + std::to_string(j + 1) + " coincide");
      const double th = std::atan2(d.y(), d.x());
      a(j) = t == 0 ? th : unwrap_near(th, out.angles.back()(j));
    }
    out.angles.push_back(a);
  }
  close_run(int(trunks.size()));
  return Status::ok();
}

Status measure_reference_angles(ReferenceAngles& out, const std::vector<const skeleton::Skeleton*>& skeletons) {
  out = ReferenceAngles{};
  if (skeletons.empty()) return Status::bad_input("measure_reference_angles: the reference has no frames");
  if (!skeletons[0])
    return Status::bad_input("measure_reference_angles: the reference lock is missing on frame 0, where the "
                             "linkage is fitted");
  ReferenceFit fit;
  if (Status s = fit_reference(fit, *skeletons[0]); !s) return s;
  std::vector<const Polyline*> trunks;
  for (const skeleton::Skeleton* s : skeletons) trunks.push_back(s ? &s->trunk : nullptr);
  return measure_reference_angles(out, fit, trunks);
}

}  // namespace celfx::motion_clone
