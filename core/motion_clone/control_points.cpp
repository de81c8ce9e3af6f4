// SPDX-License-Identifier: Apache-2.0
#include "core/motion_clone/control_points.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace celfx::motion_clone {

namespace {
std::string fewer_joints(int joints, int count) {
  return "the reference lock has " + std::to_string(joints) + " joint" + (joints == 1 ? "" : "s") +
         ", fewer than the " + std::to_string(count) + " control points asked for";
}
}  // namespace

Status control_joints_by_count(std::vector<int>& out, int joints, int count) {
  out.clear();
  if (count < 2) return Status::bad_param("control points: " + std::to_string(count) +
                                          " asked for; the root and the tip make at least 2");
  if (joints < count) return Status::bad_input("control points: " + fewer_joints(joints, count));
  for (int c = 0; c < count; ++c) {
    const int j = int(std::lround(double(c) * double(joints - 1) / double(count - 1)));
    if (out.empty() || j > out.back()) out.push_back(j);
  }
  return Status::ok();
}

Status control_joints_explicit(std::vector<int>& out, int joints, const std::vector<int>& picked) {
  out.clear();
  if (joints < 2) return Status::bad_input("control points: " + fewer_joints(joints, 2));
  std::vector<int> p = picked;
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  for (int j : p)
    if (j < 0 || j >= joints)
      return Status::bad_input("control points: joint " + std::to_string(j) +
                               " is not on the reference lock, which has " + std::to_string(joints) +
                               " joints (0-" + std::to_string(joints - 1) + ")");
  p.push_back(0);
  p.push_back(joints - 1);
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  out = p;
  return Status::ok();
}

std::vector<double> natural_cubic_spline(const std::vector<double>& x, const std::vector<double>& y,
                                         const std::vector<double>& at) {
  const size_t m = x.size();
  // Second derivatives M_i, natural ends (M_0 = M_last = 0): the tridiagonal
  // system h_{i-1} M_{i-1} + 2 (h_{i-1} + h_i) M_i + h_i M_{i+1} = 6 (d_i - d_{i-1}),
  // solved by the Thomas algorithm.
  std::vector<double> M(m, 0.0);
  if (m > 2) {
    std::vector<double> h(m - 1), c(m, 0.0), r(m, 0.0);
    for (size_t i = 0; i + 1 < m; ++i) h[i] = x[i + 1] - x[i];
    std::vector<double> diag(m, 1.0);
    for (size_t i = 1; i + 1 < m; ++i) {
      const double a = h[i - 1], b = 2 * (h[i - 1] + h[i]), cc = h[i];
      const double rhs = 6 * ((y[i + 1] - y[i]) / h[i] - (y[i] - y[i - 1]) / h[i - 1]);
      const double denom = b - (i > 1 ? a * c[i - 1] : 0.0);
      c[i] = cc / denom;
      r[i] = (rhs - (i > 1 ? a * r[i - 1] : 0.0)) / denom;
    }
    for (size_t i = m - 2; i >= 1; --i) {
      M[i] = r[i] - c[i] * M[i + 1];
      if (i == 1) break;
    }
  }
  std::vector<double> out;
  out.reserve(at.size());
  for (double t : at) {
    size_t k = 0;
    while (k + 2 < m && t > x[k + 1]) ++k;
    const double h = x[k + 1] - x[k];
    if (t < x[0] || t > x[m - 1]) {  // linear extension of the end piece
      const size_t e = t < x[0] ? 0 : m - 1;
      const double slope = (y[k + 1] - y[k]) / h + (e == 0 ? -h * (2 * M[k] + M[k + 1]) / 6 : h * (M[k] + 2 * M[k + 1]) / 6);
      out.push_back(y[e] + slope * (t - x[e]));
      continue;
    }
    const double a = (x[k + 1] - t) / h, b = (t - x[k]) / h;
    out.push_back(a * y[k] + b * y[k + 1] + ((a * a * a - a) * M[k] + (b * b * b - b) * M[k + 1]) * h * h / 6);
  }
  return out;
}

Status apply_control_points(TorqueTrack& track, const std::vector<int>& control) {
  const int n = track.joints();
  if (control.size() < 2 || control.front() != 0 || control.back() != n - 1)
    return Status::bad_param("control points: the list must hold the root (0) and the tip (" + std::to_string(n - 1) +
                             ")");
  for (size_t i = 1; i < control.size(); ++i)
    if (control[i] <= control[i - 1])
      return Status::bad_param("control points: the joints must be increasing");
  if (int(control.size()) > n) return Status::bad_input("control points: " + fewer_joints(n, int(control.size())));
  std::vector<double> x, y(control.size());
  for (int c : control) x.push_back(track.fraction[size_t(c)]);
  for (Eigen::VectorXd& H : track.torque) {
    for (size_t i = 0; i < control.size(); ++i) y[i] = H(control[i]);
    const std::vector<double> v = natural_cubic_spline(x, y, track.fraction);
    for (int j = 0; j < n; ++j) H(j) = v[size_t(j)];
  }
  track.control_joints = control;
  return Status::ok();
}

}  // namespace celfx::motion_clone
