// SPDX-License-Identifier: Apache-2.0
#pragma once
// Internal to core/shadow: image buffers for intermediate results that a
// stage writes whole, left uninitialised (zero-filling would cost a pass
// over memory about to be overwritten) and taken from the process' scratch
// pool, shared with the blur (core/algo/blur_scratch.h: at most
// kScratchCapBytes, 64 MB, kept between renders; scratch_bytes_held()).

#include <cstddef>
#include <memory>
#include <utility>

#include "core/algo/blur_scratch.h"
#include "core/image/image.h"

namespace celfx::shadow::detail {

inline std::unique_ptr<float[]> take_scratch(size_t n, size_t& size) { return take_scratch_block(n, size); }
inline void give_scratch(std::unique_ptr<float[]> block, size_t size) { give_scratch_block(std::move(block), size); }

class ScratchImage {
 public:
  ScratchImage() = default;
  ScratchImage(const Roi& bounds, int nchannels) : bounds_(bounds), nch_(nchannels) {
    if (!bounds.empty()) data_ = take_scratch(size_t(bounds.npixels()) * size_t(nchannels), size_);
  }
  ~ScratchImage() { give_scratch(std::move(data_), size_); }
  /// Gives the memory back now (the image is then empty).
  void reset() {
    give_scratch(std::move(data_), size_);
    size_ = 0;
  }
  ScratchImage(ScratchImage&& o) noexcept
      : bounds_(o.bounds_), nch_(o.nch_), data_(std::move(o.data_)), size_(o.size_) {
    o.size_ = 0;
  }
  ScratchImage& operator=(ScratchImage&& o) noexcept {
    if (this != &o) {
      give_scratch(std::move(data_), size_);
      bounds_ = o.bounds_;
      nch_ = o.nch_;
      data_ = std::move(o.data_);
      size_ = o.size_;
      o.size_ = 0;
    }
    return *this;
  }
  ScratchImage(const ScratchImage&) = delete;
  ScratchImage& operator=(const ScratchImage&) = delete;

  bool empty() const { return !data_; }
  const Roi& bounds() const { return bounds_; }
  ImageView view() { return ImageView(data_.get(), bounds_, nch_, row_bytes()); }
  ConstImageView cview() const { return ConstImageView(data_.get(), bounds_, nch_, row_bytes()); }

 private:
  std::ptrdiff_t row_bytes() const { return std::ptrdiff_t(bounds_.width()) * nch_ * std::ptrdiff_t(sizeof(float)); }
  Roi bounds_;
  int nch_ = 1;
  std::unique_ptr<float[]> data_;
  size_t size_ = 0;
};

}  // namespace celfx::shadow::detail
