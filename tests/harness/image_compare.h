// SPDX-License-Identifier: Apache-2.0
#pragma once
// Golden-image comparison in the manner of OpenImageIO's idiff: per channel
// max and mean absolute error and the share of pixels over a threshold.
//
// A result passes when (1) both frames hold the same layers with the same
// channels and the same display window, (2) no pixel of any channel differs
// by more than `hard_fail`, and (3) in every channel at most `fail_percent`
// percent of the pixels differ by more than `fail`. Pixels are compared over
// the union of the two data windows (outside its window an image reads 0); a
// NaN or Inf where the other image has a finite value always fails.

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "core/io/layers.h"
#include "core/status.h"

namespace celfx::test {

struct CompareThresholds {
  double fail = 1e-6;          ///< a pixel "fails" above this absolute error
  double fail_percent = 0.0;   ///< percent of failing pixels allowed per channel
  double hard_fail = std::numeric_limits<double>::infinity();  ///< no pixel may exceed this
  double warn = 1e-7;          ///< reported, never fails
  /// When set ("layer.channel", e.g. "shadow.A"), only pixels where that
  /// channel is above zero in the result or the reference are compared, so
  /// fail_percent is a share of those pixels (e.g. of the shadow, not of a
  /// frame that is mostly empty). Empty: every pixel.
  std::string where;
};

struct ChannelStats {
  std::string layer, channel;
  double max_error = 0, mean_error = 0;
  int64_t nfail = 0, nwarn = 0, npixels = 0, nnonfinite = 0;
  int max_x = 0, max_y = 0;  ///< where max_error is, canonical pixels
  bool pass = true;
};

struct CompareResult {
  bool pass = true;
  std::vector<std::string> structure_errors;  ///< layer/channel/window mismatches
  std::vector<ChannelStats> channels;
  /// A human-readable report, one line per channel, like idiff's.
  std::string report() const;
};

/// Compares `result` against `reference`.
Status compare_layer_sets(CompareResult& dst, const LayerSet& result, const LayerSet& reference,
                          const CompareThresholds& thresholds);

/// Writes |result - reference| of every common layer to `path` (an EXR with
/// the same layer names), for looking at a failure.
Status write_diff_image(const std::string& path, const LayerSet& result, const LayerSet& reference);

}  // namespace celfx::test
