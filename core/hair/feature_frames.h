// SPDX-License-Identifier: Apache-2.0
#pragma once
// Feature-frame selection (thesis §3.2.34, after Yasuda et al.'s Motion
// Belts [56] and Assa et al. [83]): from more simulated frames than the
// storyboard allows, keep the requested number, those where the motion's
// features (joint angles, angular velocities, angular accelerations)
// depart most from their local average — the extrema and corners of the
// feature curve.
//
// Per frame k the average curve C'(k) is a Gaussian-weighted mean of the
// feature curve C. The first pass uses an isotropic Gaussian of width
// sigma0. Then, per side of k, the residuals y_i = |C(i) - C'(i)| /
// |C(k) - C'(k)| of the neighbours (eq. 3.20) are fitted by exp(-x^2 /
// sigma^2), x_i = |k - i| (eq. 3.21), by the linear regression of eq.
// 3.22: X = sigma Z with Z_i = sqrt(-log y_i) over the neighbours with 0 <
// y_i < 1, so sigma = (Z . X) / (Z . Z). The skewed Gaussian of those two
// sigmas gives the second average C''; the frames of largest |C - C''| are
// kept, first and last always, with no two closer than min_gap frames
// while the count allows.

#include <vector>

#include <Eigen/Core>

#include "core/hair/interval.h"
#include "core/status.h"

namespace celfx::hair {

struct FeatureFrameParams {
  /// sigma0 of the isotropic pass, in frames; 0 picks frames / (2 count).
  double sigma = 0;
  /// Neighbours on each side used by the fit of eq. 3.22 (and the reach of
  /// the kernels: 3 sigma, at most this).
  int window = 0;  ///< 0 picks 3 sigma0
};

/// The feature curve of §3.2.34 from per-frame absolute joint angles: the
/// angles, their velocities and accelerations (central differences, one
/// sided at the ends) in units of frames, each component scaled to unit
/// standard deviation over the frames (components that do not change stay
/// 0), so angles, rates and accelerations weigh alike.
std::vector<Eigen::VectorXd> motion_features(const std::vector<Eigen::VectorXd>& angles);

/// sigma of eq. 3.22 for residuals y at distances x (only 0 < y < 1
/// count); 0 when none does.
double fit_gaussian_width(const std::vector<double>& x, const std::vector<double>& y);

/// `count` frame indices of `features` (increasing, distinct, the first and
/// last frame among them). Fails when count < 2 or count > frames.
Status select_feature_frames(std::vector<int>& selected, const std::vector<Eigen::VectorXd>& features, int count,
                             const FeatureFrameParams& params = {});

/// §3.2.34 on an interval: `out` holds the `count` feature frames of
/// `simulated` (its frames, angles and arrival, in order; frame 0 and the
/// last among them), `picked` their indices into `simulated`. Simulate
/// more frames than the storyboard's count (say 4x) and keep count of them.
Status select_interval_frames(IntervalResult& out, std::vector<int>& picked, const IntervalResult& simulated, int count,
                              const FeatureFrameParams& params = {});

}  // namespace celfx::hair
