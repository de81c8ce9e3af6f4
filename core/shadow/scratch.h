// SPDX-License-Identifier: Apache-2.0
#pragma once
// Internal to core/shadow: an image buffer left uninitialised, for
// intermediate results that a stage writes whole (zero-filling them first
// would cost a pass over memory that is about to be overwritten).

#include <memory>

#include "core/image/image.h"

namespace celfx::shadow::detail {

class ScratchImage {
 public:
  ScratchImage() = default;
  ScratchImage(const Roi& bounds, int nchannels)
      : bounds_(bounds), nch_(nchannels),
        data_(bounds.empty() ? nullptr : new float[size_t(bounds.npixels()) * size_t(nchannels)]) {}
  bool empty() const { return !data_; }
  const Roi& bounds() const { return bounds_; }
  ImageView view() {
    return ImageView(data_.get(), bounds_, nch_, std::ptrdiff_t(bounds_.width()) * nch_ * std::ptrdiff_t(sizeof(float)));
  }
  ConstImageView cview() const {
    return ConstImageView(data_.get(), bounds_, nch_,
                          std::ptrdiff_t(bounds_.width()) * nch_ * std::ptrdiff_t(sizeof(float)));
  }

 private:
  Roi bounds_;
  int nch_ = 1;
  std::unique_ptr<float[]> data_;
};

}  // namespace celfx::shadow::detail
