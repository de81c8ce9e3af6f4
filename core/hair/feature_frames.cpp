// SPDX-License-Identifier: Apache-2.0
#include "core/hair/feature_frames.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace celfx::hair {

namespace {

// Frames closer than this fraction of the mean spacing frames / (count - 1)
// are not both kept while other candidates remain.
constexpr double kMinGapFraction = 0.5;

// Gaussian-weighted mean of the curve around k with widths sl (before k)
// and sr (after k), over at most `reach` frames each side.
Eigen::VectorXd skewed_average(const std::vector<Eigen::VectorXd>& c, int k, double sl, double sr, int reach) {
  const int n = int(c.size());
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(c[0].size());
  double wsum = 0;
  for (int i = std::max(0, k - reach); i <= std::min(n - 1, k + reach); ++i) {
    const double s = i < k ? sl : sr;
    const double x = double(i - k);
    const double w = s > 0 ? std::exp(-x * x / (s * s)) : (i == k ? 1.0 : 0.0);
    sum += w * c[size_t(i)];
    wsum += w;
  }
  return sum / wsum;
}

}  // namespace

std::vector<Eigen::VectorXd> motion_features(const std::vector<Eigen::VectorXd>& angles) {
  const int n = int(angles.size());
  if (n == 0) return {};
  const Eigen::Index d = angles[0].size();
  auto diff = [n](const std::vector<Eigen::VectorXd>& a, int i) -> Eigen::VectorXd {
    if (n < 2) return Eigen::VectorXd::Zero(a[0].size());
    if (i == 0) return a[1] - a[0];
    if (i == n - 1) return a[size_t(n - 1)] - a[size_t(n - 2)];
    return 0.5 * (a[size_t(i + 1)] - a[size_t(i - 1)]);
  };
  const size_t nn = static_cast<size_t>(n);
  std::vector<Eigen::VectorXd> vel(nn), acc(nn), f(nn);
  for (int i = 0; i < n; ++i) vel[size_t(i)] = diff(angles, i);
  for (int i = 0; i < n; ++i) acc[size_t(i)] = diff(vel, i);
  for (int i = 0; i < n; ++i) {
    f[size_t(i)].resize(3 * d);
    f[size_t(i)] << angles[size_t(i)], vel[size_t(i)], acc[size_t(i)];
  }
  for (Eigen::Index c = 0; c < 3 * d; ++c) {
    double mean = 0, var = 0;
    for (int i = 0; i < n; ++i) mean += f[size_t(i)](c);
    mean /= n;
    for (int i = 0; i < n; ++i) var += (f[size_t(i)](c) - mean) * (f[size_t(i)](c) - mean);
    const double sd = std::sqrt(var / n);
    for (int i = 0; i < n; ++i) f[size_t(i)](c) = sd > 1e-12 ? (f[size_t(i)](c) - mean) / sd : 0.0;
  }
  return f;
}

double fit_gaussian_width(const std::vector<double>& x, const std::vector<double>& y) {
  double zx = 0, zz = 0;
  for (size_t i = 0; i < x.size() && i < y.size(); ++i) {
    if (!(y[i] > 0 && y[i] < 1)) continue;  // eq. 3.22: 0 < y_i < 1 only
    const double z = std::sqrt(-std::log(y[i]));
    zx += z * x[i];
    zz += z * z;
  }
  return zz > 0 ? zx / zz : 0.0;
}

Status select_feature_frames(std::vector<int>& selected, const std::vector<Eigen::VectorXd>& features, int count,
                             const FeatureFrameParams& params) {
  selected.clear();
  const int n = int(features.size());
  if (count < 2 || count > n)
    return Status::bad_param("select_feature_frames: cannot keep " + std::to_string(count) + " of " +
                             std::to_string(n) + " frames (2 <= count <= frames)");
  const double sigma0 = params.sigma > 0 ? params.sigma : std::max(1.0, double(n) / (2.0 * count));
  const int window = params.window > 0 ? params.window : std::max(1, int(std::ceil(3 * sigma0)));

  // Pass 1: isotropic average and residuals.
  std::vector<double> r1(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) r1[size_t(k)] = (features[size_t(k)] - skewed_average(features, k, sigma0, sigma0, window)).norm();
  // Pass 2: per frame, the two sides' widths fitted to the residuals (eqs.
  // 3.20-3.22), and the residual against the skewed average.
  std::vector<double> score(size_t(n), 0.0);
  for (int k = 0; k < n; ++k) {
    double sides[2] = {sigma0, sigma0};
    if (r1[size_t(k)] > 0) {
      for (int side = 0; side < 2; ++side) {
        std::vector<double> x, y;
        for (int d = 1; d <= window; ++d) {
          const int i = side == 0 ? k - d : k + d;
          if (i < 0 || i >= n) break;
          x.push_back(d);
          y.push_back(r1[size_t(i)] / r1[size_t(k)]);  // eq. 3.20
        }
        const double s = fit_gaussian_width(x, y);
        if (s > 0) sides[side] = std::min(s, double(window));
      }
    }
    score[size_t(k)] = (features[size_t(k)] - skewed_average(features, k, sides[0], sides[1], window)).norm();
  }

  // Greedy: the highest score first (ties: the earlier frame), keeping a
  // gap while candidates allow; the first and last frames always.
  std::vector<char> taken(size_t(n), 0);
  taken[0] = taken[size_t(n - 1)] = 1;
  int have = n == 1 ? 1 : 2;
  std::vector<int> order(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) order[size_t(i)] = i;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return score[size_t(a)] > score[size_t(b)]; });
  double gap = kMinGapFraction * double(n - 1) / double(count - 1);
  while (have < count) {
    bool added = false;
    for (int k : order) {
      if (have >= count) break;
      if (taken[size_t(k)]) continue;
      bool clear = true;
      for (int d = 1; d < int(std::ceil(gap)) && clear; ++d)
        clear = !(k - d >= 0 && taken[size_t(k - d)]) && !(k + d < n && taken[size_t(k + d)]);
      if (!clear) continue;
      taken[size_t(k)] = 1;
      ++have;
      added = true;
    }
    if (!added) gap = gap > 1 ? gap / 2 : 0;  // relax the gap until the count is met
    if (gap < 1 && !added) {
      for (int k : order)
        if (have < count && !taken[size_t(k)]) {
          taken[size_t(k)] = 1;
          ++have;
        }
    }
  }
  for (int i = 0; i < n; ++i)
    if (taken[size_t(i)]) selected.push_back(i);
  return Status::ok();
}

Status select_interval_frames(IntervalResult& out, std::vector<int>& picked, const IntervalResult& simulated, int count,
                              const FeatureFrameParams& params) {
  if (Status s = select_feature_frames(picked, motion_features(simulated.angles), count, params); !s) return s;
  out = IntervalResult{};
  out.arrival = simulated.arrival;
  out.final_angle_error = simulated.final_angle_error;
  out.final_position_error = simulated.final_position_error;
  for (int f : picked) {
    out.joints.push_back(simulated.joints[size_t(f)]);
    out.angles.push_back(simulated.angles[size_t(f)]);
  }
  return Status::ok();
}

}  // namespace celfx::hair
