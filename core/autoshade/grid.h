// SPDX-License-Identifier: Apache-2.0
#pragma once
// The working grid of AutoShade's core: a width x height block of pixels,
// row-major, rows bottom-up (y up, as the canonical frame of
// core/image/roi.h), index i = y * width + x. Every per-pixel array of the
// module (labels, weights, vector components, heights) uses it, so arrays
// index the same way and loops split by rows (core/algo/parallel.h).

#include <cstddef>
#include <cstdint>
#include <vector>

namespace celfx::autoshade {

struct GridShape {
  int width = 0, height = 0;
  size_t size() const { return size_t(width) * size_t(height); }
  size_t index(int x, int y) const { return size_t(y) * size_t(width) + size_t(x); }
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width && y < height; }
};

/// Label of a pixel outside every region.
constexpr int32_t kNoRegion = -1;

/// Rows per block of a deterministic reduction: sums are formed per block of
/// this many rows and the blocks added in order, so the result never depends
/// on how rows were split over threads.
constexpr int kReductionRows = 16;

/// Threads worth using for a pass over `pixels` pixels: below ~32k pixels
/// the cost of starting threads exceeds the work.
inline int threads_for(size_t pixels, int nthreads) { return pixels < 32768 ? 1 : nthreads; }

}  // namespace celfx::autoshade
