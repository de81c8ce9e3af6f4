// SPDX-License-Identifier: Apache-2.0
#pragma once
// same_bits: doubles equal byte for byte (-0 is not 0, a NaN is itself): how
// a cache key (LruCache) compares its doubles so that it hits exactly where
// a key made of the values' bytes would.
#include <cstring>

namespace celfx {
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
}  // namespace celfx
