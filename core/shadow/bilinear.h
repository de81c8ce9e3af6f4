// SPDX-License-Identifier: Apache-2.0
#pragma once
// Bilinear reads of one channel of an image at a continuous point, with
// shadow.h's rules: pixel (x, y) sits at (x + 0.5, y + 0.5), 0 outside the
// bounds, non-finite values read as 0, values clamped to [0, 1]. Used by
// shadow_on_plane (the caster alpha at Q) and image_lag (shifted copies).

#include <cfloat>
#include <cmath>
#include <cstddef>

#include "core/image/image.h"

namespace celfx::shadow {

/// v in [0, 1], or 0 when v is not finite.
inline float clean_unit(float v) {
  if (!(v >= 0.0f)) return 0.0f;  // negative or NaN
  if (v <= 1.0f) return v;
  return v <= FLT_MAX ? 1.0f : 0.0f;
}

class BilinearSampler {
 public:
  /// Samples channel `channel` of `img` (an invalid img reads 0 everywhere).
  BilinearSampler(ConstImageView img, int channel) : img_(img), c_(channel) {
    if (img.valid() && channel >= 0 && channel < img.nchannels()) {
      b_ = img.bounds();
      w_ = b_.width();
      h_ = b_.height();
      nch_ = img.nchannels();
    }
  }

  /// The value at the continuous point (x, y).
  float at(double x, double y) const {
    const double u = x - 0.5 - b_.x1, v = y - 0.5 - b_.y1;
    if (!(u > -1.0 && v > -1.0 && u < double(w_) && v < double(h_))) return 0.0f;  // also NaN
    const double fu = std::floor(u), fv = std::floor(v);
    return blend(int(fu), int(fv), float(u - fu), float(v - fv));
  }

  /// The mix of the four taps from (i, j) (relative to the bounds' corner)
  /// with weights ax, ay: `at` once its point is inside and floored (a
  /// vectorised caller computes those itself, shadow_on_plane.cpp).
  float blend(int i, int j, float ax, float ay) const {
    float t00, t10, t01, t11;
    if (i >= 0 && j >= 0 && i + 1 < w_ && j + 1 < h_) {
      const float* p0 = row(j) + std::ptrdiff_t(i) * nch_ + c_;
      const float* p1 = row(j + 1) + std::ptrdiff_t(i) * nch_ + c_;
      t00 = clean_unit(p0[0]);
      t10 = clean_unit(p0[nch_]);
      t01 = clean_unit(p1[0]);
      t11 = clean_unit(p1[nch_]);
    } else {
      t00 = tap(i, j);
      t10 = tap(i + 1, j);
      t01 = tap(i, j + 1);
      t11 = tap(i + 1, j + 1);
    }
    const float bottom = t00 + ax * (t10 - t00), top = t01 + ax * (t11 - t01);
    return bottom + ay * (top - bottom);
  }

  /// The bounds read from (empty for an invalid image).
  const Roi& bounds() const { return b_; }

 private:
  const float* row(int j) const {
    return reinterpret_cast<const float*>(reinterpret_cast<const std::byte*>(img_.origin()) +
                                          std::ptrdiff_t(j) * img_.row_bytes());
  }
  float tap(int i, int j) const {
    if (i < 0 || j < 0 || i >= w_ || j >= h_) return 0.0f;
    return clean_unit(row(j)[std::ptrdiff_t(i) * nch_ + c_]);
  }

  ConstImageView img_;
  int c_ = 0;
  Roi b_;
  int w_ = 0, h_ = 0, nch_ = 1;
};

}  // namespace celfx::shadow
