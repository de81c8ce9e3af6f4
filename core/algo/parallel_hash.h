// SPDX-License-Identifier: Apache-2.0
#pragma once
// core/image/hash.h's hash_pixels with its rows hashed on up to `nthreads`
// threads (parallel_for): the same value as the serial one on any count.

#include <cstdint>

#include "core/image/hash.h"

namespace celfx {

uint64_t hash_pixels(ConstImageView v, uint64_t h, int nthreads);

}  // namespace celfx
