// SPDX-License-Identifier: Apache-2.0
#include "core/image/image.h"

#include <cstring>

namespace celfx {

Image image_copy(ConstImageView src) {
  Image dst(src.bounds(), src.nchannels());
  const size_t row = size_t(src.width()) * size_t(src.nchannels()) * sizeof(float);
  for (int y = src.bounds().y1; y < src.bounds().y2; ++y)
    std::memcpy(dst.pixel(src.bounds().x1, y), src.pixel(src.bounds().x1, y), row);
  return dst;
}

}  // namespace celfx
