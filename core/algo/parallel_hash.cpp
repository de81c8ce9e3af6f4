// SPDX-License-Identifier: Apache-2.0
#include "core/algo/parallel_hash.h"

#include <vector>

#include "core/algo/parallel.h"

namespace celfx {

uint64_t hash_pixels(ConstImageView v, uint64_t h, int nthreads) {
  h = hash_image_shape(v, h);
  if (!v.valid() || !v.origin()) return h;
  const Roi& r = v.bounds();
  std::vector<uint64_t> rows(size_t(r.height()));
  parallel_for(r.y1, r.y2, nthreads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) rows[size_t(y - r.y1)] = hash_image_row(v, y);
  });
  for (uint64_t t : rows) h = hash_mix(h, t);
  return h;
}

}  // namespace celfx
