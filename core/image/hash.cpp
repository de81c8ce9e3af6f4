// SPDX-License-Identifier: Apache-2.0
#include "core/image/hash.h"

#include <cstring>

namespace celfx {

uint64_t fnv1a(std::string_view bytes, uint64_t h) {
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return h;
}

uint64_t hash_mix(uint64_t h, uint64_t w) {
  h ^= w + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h * 0xff51afd7ed558ccdull;
}

uint64_t hash_double(double d, uint64_t h) {
  uint64_t w;
  std::memcpy(&w, &d, 8);
  return hash_mix(h, w);
}

uint64_t hash_image_shape(ConstImageView v, uint64_t h) {
  const Roi& r = v.bounds();
  h = hash_mix(h, uint64_t(uint32_t(r.x1)) << 32 | uint32_t(r.y1));
  h = hash_mix(h, uint64_t(uint32_t(r.x2)) << 32 | uint32_t(r.y2));
  return hash_mix(h, uint64_t(v.nchannels()));
}

uint64_t hash_image_row(ConstImageView v, int y) {
  const Roi& r = v.bounds();
  const size_t bytes = size_t(r.width()) * size_t(v.nchannels()) * sizeof(float);
  const auto* p = reinterpret_cast<const unsigned char*>(v.pixel(r.x1, y));
  uint64_t lane[4] = {1, 2, 3, 4};
  size_t i = 0;
  for (; i + 32 <= bytes; i += 32)
    for (int k = 0; k < 4; ++k) {
      uint64_t w;
      std::memcpy(&w, p + i + 8 * size_t(k), 8);
      lane[k] = (lane[k] ^ w) * 0x100000001b3ull + (lane[k] >> 29);
    }
  uint64_t t = hash_mix(hash_mix(lane[0], lane[1]), hash_mix(lane[2], lane[3]));
  for (; i < bytes; ++i) t = hash_mix(t, p[i]);
  return t;
}

uint64_t hash_pixels(ConstImageView v, uint64_t h) {
  h = hash_image_shape(v, h);
  if (!v.valid() || !v.origin()) return h;
  const Roi& r = v.bounds();
  for (int y = r.y1; y < r.y2; ++y) h = hash_mix(h, hash_image_row(v, y));
  return h;
}

}  // namespace celfx
