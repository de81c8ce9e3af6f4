// SPDX-License-Identifier: Apache-2.0
#pragma once
// One hasher for cache keys: images (bounds, channel count, pixels) and
// parameters. fnv1a is 64-bit FNV-1a over bytes, the checksum persisted in
// files (core/hair/interval_file): its values never change. hash_pixels is
// a faster word hash for in-memory keys (the plan, matte and geometry
// caches of the nodes): each row is hashed alone (four lanes of 64-bit
// words) and the row hashes are folded in row order, so rows may be hashed
// on several threads (core/algo/parallel_hash.h) with the same result.

#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/image/image.h"

namespace celfx {

constexpr uint64_t kFnvOffset = 1469598103934665603ull;

/// 64-bit FNV-1a of `bytes`, continuing from `h`.
uint64_t fnv1a(std::string_view bytes, uint64_t h = kFnvOffset);

/// `w` folded into `h`.
uint64_t hash_mix(uint64_t h, uint64_t w);
/// A double's bits folded into `h`.
uint64_t hash_double(double d, uint64_t h);

/// `v`'s bounds and channel count folded into `h`: where hash_pixels starts.
uint64_t hash_image_shape(ConstImageView v, uint64_t h);
/// The hash of one row of `v` (its pixels in the bounds).
uint64_t hash_image_row(ConstImageView v, int y);
/// `v` (bounds, channels, every row in order) folded into `h`.
uint64_t hash_pixels(ConstImageView v, uint64_t h = kFnvOffset);

}  // namespace celfx
