// SPDX-License-Identifier: Apache-2.0
#pragma once
// ImageView and Image: float32 interleaved pixels addressed in the canonical
// pixel frame (see roi.h).
//
// ImageView is non-owning: it wraps any buffer without copying, including OFX
// host images (bottom-up rows, padded or negative rowBytes, bounds that do not
// start at 0,0). A view is cheap to copy; constness of the pixels follows the
// element type (ImageView<const float> for inputs, ImageView<float> outputs).
//
// Image owns its pixels (rows bottom-up, tightly packed) and hands out views.

#include <cstddef>
#include <cstdint>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "core/image/roi.h"

namespace celfx {

template <typename T>
class BasicImageView {
  static_assert(std::is_same_v<std::remove_const_t<T>, float>, "celfx images are float32");

 public:
  BasicImageView() = default;
  /// `origin` points at the pixel (bounds.x1, bounds.y1) — the bottom-left one.
  /// `row_bytes` is the byte distance from row y to row y+1 (may be negative
  /// or padded). `nchannels` floats are interleaved per pixel.
  BasicImageView(T* origin, const Roi& bounds, int nchannels, std::ptrdiff_t row_bytes)
      : origin_(origin), bounds_(bounds), nchannels_(nchannels), row_bytes_(row_bytes) {}

  /// Views of mutable pixels convert to views of const pixels.
  template <typename U, typename = std::enable_if_t<std::is_same_v<const U, T> && !std::is_same_v<U, T>>>
  BasicImageView(const BasicImageView<U>& other)  // NOLINT(google-explicit-constructor)
      : origin_(other.origin()), bounds_(other.bounds()), nchannels_(other.nchannels()),
        row_bytes_(other.row_bytes()) {}

  bool valid() const { return origin_ != nullptr && !bounds_.empty() && nchannels_ > 0; }
  explicit operator bool() const { return valid(); }
  const Roi& bounds() const { return bounds_; }
  int width() const { return bounds_.width(); }
  int height() const { return bounds_.height(); }
  int nchannels() const { return nchannels_; }
  std::ptrdiff_t row_bytes() const { return row_bytes_; }
  T* origin() const { return origin_; }

  /// Pointer to the first channel of pixel (x, y); no bounds check.
  T* pixel(int x, int y) const {
    using Byte = std::conditional_t<std::is_const_v<T>, const std::byte, std::byte>;
    auto* row = reinterpret_cast<Byte*>(origin_) + std::ptrdiff_t(y - bounds_.y1) * row_bytes_;
    return reinterpret_cast<T*>(row) + std::ptrdiff_t(x - bounds_.x1) * nchannels_;
  }
  /// Pointer to pixel (x, y), or nullptr when it lies outside the bounds.
  T* pixel_checked(int x, int y) const { return bounds_.contains(x, y) ? pixel(x, y) : nullptr; }
  /// Channel c at (x, y), 0 outside the bounds (black, transparent edges).
  float sample(int x, int y, int c) const {
    const T* p = pixel_checked(x, y);
    return (p && c < nchannels_) ? p[c] : 0.0f;
  }

  /// The same pixels restricted to `r` (intersected with the bounds).
  BasicImageView cropped(const Roi& r) const {
    Roi rr = roi_intersection(bounds_, r);
    if (rr.empty()) return BasicImageView(origin_, Roi(), nchannels_, row_bytes_);
    return BasicImageView(pixel(rr.x1, rr.y1), rr, nchannels_, row_bytes_);
  }

 private:
  T* origin_ = nullptr;
  Roi bounds_;
  int nchannels_ = 0;
  std::ptrdiff_t row_bytes_ = 0;
};

using ImageView = BasicImageView<float>;
using ConstImageView = BasicImageView<const float>;

namespace image_detail {

/// Memory that reads as zeros without being written: large blocks fresh
/// from the system (pages of zeros that take no memory until written), small
/// ones from calloc. Defined in image.cpp.
void* zeroed_alloc(size_t bytes);
void zeroed_free(void* p, size_t bytes);
/// Gives back the whole pages of bytes [from, to) of a block of block_bytes
/// from zeroed_alloc (they read as zeros again); nothing for small blocks.
void zeroed_release(void* block, size_t block_bytes, size_t from, size_t to);

/// Image's pixel allocator: a new Image is all zeros, and the pages it
/// never writes take no memory. A node's output over its region of
/// definition (a bound, often several times what it covers: ShadowCaster's)
/// then costs what its pixels cover, once the node skips writing zeros over
/// zeros (core/shadow/layers.cpp). So value-initialisation writes nothing:
/// that is right only for memory fresh from allocate, and Image never
/// grows its vector after shrinking it (crop only shrinks).
template <class T>
struct ZeroedAllocator {
  using value_type = T;
  ZeroedAllocator() = default;
  template <class U>
  ZeroedAllocator(const ZeroedAllocator<U>&) noexcept {}
  T* allocate(size_t n) {
    void* p = zeroed_alloc(n * sizeof(T));
    if (!p) throw std::bad_alloc();
    return static_cast<T*>(p);
  }
  void deallocate(T* p, size_t n) noexcept { zeroed_free(p, n * sizeof(T)); }
  template <class U>
  void construct(U*) noexcept {}  // already zero (see above)
  template <class U, class... A>
  void construct(U* p, A&&... a) {
    ::new (static_cast<void*>(p)) U(std::forward<A>(a)...);
  }
  template <class U>
  bool operator==(const ZeroedAllocator<U>&) const noexcept { return true; }
  template <class U>
  bool operator!=(const ZeroedAllocator<U>&) const noexcept { return false; }
};

}  // namespace image_detail

/// An owning float image; rows bottom-up, tightly packed, zero-initialised.
class Image {
 public:
  Image() = default;
  Image(const Roi& bounds, int nchannels)
      : bounds_(bounds), nchannels_(nchannels),
        pixels_(size_t(bounds.npixels()) * size_t(nchannels > 0 ? nchannels : 0)) {
    if (nchannels <= 0) throw std::invalid_argument("Image: nchannels must be positive");
  }

  bool empty() const { return pixels_.empty(); }
  const Roi& bounds() const { return bounds_; }
  int width() const { return bounds_.width(); }
  int height() const { return bounds_.height(); }
  int nchannels() const { return nchannels_; }
  std::ptrdiff_t row_bytes() const { return std::ptrdiff_t(width()) * nchannels_ * sizeof(float); }
  size_t npixels_bytes() const { return pixels_.size() * sizeof(float); }
  float* data() { return pixels_.data(); }
  const float* data() const { return pixels_.data(); }

  ImageView view() { return ImageView(pixels_.data(), bounds_, nchannels_, row_bytes()); }
  ConstImageView view() const { return ConstImageView(pixels_.data(), bounds_, nchannels_, row_bytes()); }
  ConstImageView cview() const { return view(); }

  /// Shrinks the image to `r` intersected with its bounds, keeping those
  /// pixels where they are in the canonical frame; rows are moved down in
  /// place (no new allocation) and the memory they leave is given back as
  /// they go. An empty intersection leaves an empty Image.
  void crop(const Roi& r);

  float* pixel(int x, int y) { return view().pixel(x, y); }
  const float* pixel(int x, int y) const { return view().pixel(x, y); }

 private:
  Roi bounds_;
  int nchannels_ = 0;
  std::vector<float, image_detail::ZeroedAllocator<float>> pixels_;
};

/// Copies `src` into a new Image with the same bounds and channels.
Image image_copy(ConstImageView src);

/// Channel `channel` of `img` at the canonical point (x, y), bilinear
/// between pixel centres (pixel (i, j) stands for (i + 0.5, j + 0.5));
/// pixels outside the image, and non-finite values, read as 0.
double sample_bilinear(ConstImageView img, int channel, double x, double y);

/// The smallest region holding every pixel of `src` with a channel that is
/// not 0 (NaN and Inf count as not 0; -0 counts as 0); empty when there is
/// none. It reads the zero borders and little more: rows from the bottom and
/// the top until one is not all zero, then each remaining row from its ends
/// inwards up to the columns already known to hold a value. Used to write a
/// node's output over what it covers rather than over its region of
/// definition, which is a bound computed before any pixel exists.
Roi nonzero_bounds(ConstImageView src);

}  // namespace celfx
