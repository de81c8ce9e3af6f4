// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/alpha_analysis.h"

#include <algorithm>
#include <climits>
#include <vector>

#include "core/algo/parallel.h"
#include "core/shadow/bilinear.h"

namespace celfx::shadow {
namespace {

// Rows summed together before blocks are added in order: the split into
// blocks, never the thread count, fixes the order of additions.
constexpr int kBlockRows = 32;

struct Block {
  std::vector<double> column_mass;  // per column of the image
  std::vector<double> row_mass;     // per row of the block
  int lowest_opaque = INT_MAX;
  int bx1 = INT_MAX, by1 = INT_MAX, bx2 = INT_MIN, by2 = INT_MIN;
};

// x in [x0, x0 + n) where `mass`'s cumulative sum crosses half of `total`,
// the crossing cell's mass spread uniformly over it.
double median_of(const std::vector<double>& mass, int x0, double total) {
  const double half = 0.5 * total;
  double cum = 0;
  for (size_t i = 0; i < mass.size(); ++i) {
    if (mass[i] > 0 && cum + mass[i] >= half) return double(x0) + double(i) + (half - cum) / mass[i];
    cum += mass[i];
  }
  return double(x0) + double(mass.size());
}

AlphaAnalysis analyse(ConstImageView alpha, int channel, float threshold, int nthreads, bool want_mass) {
  AlphaAnalysis a;
  if (!alpha.valid() || channel < 0 || channel >= alpha.nchannels()) return a;
  const Roi b = alpha.bounds();
  const int width = b.width(), nblocks = (b.height() + kBlockRows - 1) / kBlockRows;
  std::vector<Block> blocks(static_cast<size_t>(nblocks));
  const int nch = alpha.nchannels();
  parallel_for(0, nblocks, nthreads, [&](int k0, int k1) {
    for (int k = k0; k < k1; ++k) {
      Block& blk = blocks[size_t(k)];
      const int y0 = b.y1 + k * kBlockRows, y1 = std::min(b.y2, y0 + kBlockRows);
      if (want_mass) {
        blk.column_mass.assign(size_t(width), 0.0);
        blk.row_mass.assign(size_t(y1 - y0), 0.0);
      }
      for (int y = y0; y < y1; ++y) {
        const float* p = alpha.pixel(b.x1, y) + channel;
        double row = 0;
        int first = INT_MAX, last = INT_MIN;
        bool opaque = false;
        for (int i = 0; i < width; ++i, p += nch) {
          if (*p == 0.0f) continue;  // most of a frame: one test
          const float v = clean_unit(*p);
          if (!(v > 0)) continue;
          first = std::min(first, i);
          last = i;
          opaque = opaque || v > threshold;
          if (want_mass) {
            blk.column_mass[size_t(i)] += v;
            row += v;
          }
        }
        if (want_mass) blk.row_mass[size_t(y - y0)] = row;
        if (last >= 0) {
          blk.bx1 = std::min(blk.bx1, b.x1 + first);
          blk.bx2 = std::max(blk.bx2, b.x1 + last + 1);
          blk.by1 = std::min(blk.by1, y);
          blk.by2 = std::max(blk.by2, y + 1);
        }
        if (opaque) blk.lowest_opaque = std::min(blk.lowest_opaque, y);
      }
    }
  });
  int lowest = INT_MAX;
  Roi bounds;
  std::vector<double> columns(want_mass ? size_t(width) : 0, 0.0), rows;
  for (const Block& blk : blocks) {
    lowest = std::min(lowest, blk.lowest_opaque);
    if (blk.bx2 > blk.bx1) bounds = roi_union(bounds, Roi(blk.bx1, blk.by1, blk.bx2, blk.by2));
    if (want_mass) {
      for (size_t i = 0; i < columns.size(); ++i) columns[i] += blk.column_mass[i];
      rows.insert(rows.end(), blk.row_mass.begin(), blk.row_mass.end());
    }
  }
  a.bounds = bounds;
  if (lowest != INT_MAX) a.lowest_row = lowest;
  if (want_mass) {
    double total = 0;
    for (double r : rows) total += r;
    if (total > 0) a.median = Point2{median_of(columns, b.x1, total), median_of(rows, b.y1, total)};
  }
  return a;
}

}  // namespace

std::optional<int> lowest_opaque_row(ConstImageView alpha, int channel, float threshold, int nthreads) {
  return analyse(alpha, channel, threshold, nthreads, false).lowest_row;
}

std::optional<Point2> alpha_median_point(ConstImageView alpha, int channel, int nthreads) {
  return analyse(alpha, channel, kOpaqueThreshold, nthreads, true).median;
}

Roi alpha_bounds(ConstImageView alpha, int channel, int nthreads) {
  return analyse(alpha, channel, kOpaqueThreshold, nthreads, false).bounds;
}

AlphaAnalysis analyse_alpha(ConstImageView alpha, int channel, float threshold, int nthreads) {
  return analyse(alpha, channel, threshold, nthreads, true);
}

}  // namespace celfx::shadow
