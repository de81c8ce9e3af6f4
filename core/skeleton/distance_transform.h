// SPDX-License-Identifier: Apache-2.0
#pragma once
// Exact Euclidean distance transform with nearest-seed (feature) indices
// (Felzenszwalb & Huttenlocher 2012, "Distance transforms of sampled
// functions": two 1D lower-envelope passes, O(width * height)). The thesis
// (§3.2.21, ref. [63]) grows the skeleton on the EDT's ridges and needs each
// point's generating point on the contour: that is the feature index.

#include <vector>

namespace celfx::skeleton {

struct FeatureTransform {
  int width = 0, height = 0;
  /// Euclidean distance, in cells, from each cell's centre to the nearest
  /// seed's centre (row-major; +infinity when there is no seed).
  std::vector<double> distance;
  /// Row-major index j * width + i of that nearest seed (-1 when none).
  /// Ties between equidistant seeds are broken deterministically.
  std::vector<int> nearest;
};

/// The transform of the seeds (seed[j * width + i] != 0) of a width x height
/// grid.
FeatureTransform euclidean_feature_transform(const std::vector<unsigned char>& seed, int width, int height);

}  // namespace celfx::skeleton
