// SPDX-License-Identifier: Apache-2.0
#include "core/algo/blur.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/algo/parallel.h"

namespace celfx {
namespace {

// Below this sigma a sampled kernel is short (at most 19 taps) and exact;
// above it the extended box cascade costs the same whatever sigma is.
constexpr float kBoxMinSigma = 3.0f;
constexpr float kMaxSigma = 2000.0f;
// Passes of the extended box cascade. Four passes approximate the Gaussian
// closely (the result is a smooth piecewise cubic) with a support of about
// 3.5 sigma.
constexpr int kBoxPasses = 4;
// Columns filtered together in the vertical pass: wide enough to use whole
// cache lines, narrow enough that a strip of a 4K column stays in L2.
constexpr int kStripWidth = 16;

// The extended box filter of Gwosdek, Grewenig, Bruhn & Weickert,
// "Theoretical foundations of Gaussian convolution by extended box
// filtering" (SSVM 2011): a box of radius r plus a fractional weight alpha at
// +-(r+1), chosen so that kBoxPasses passes have exactly the variance sigma^2.
// Unlike a recursive filter its support is finite, so a pixel's value does
// not depend on how far the region processed extends around it.
struct ExtendedBox {
  int r = 0;
  double c_inner = 0, c_outer = 0;  // weight of taps |j| <= r, and of |j| = r+1
};

ExtendedBox extended_box(double sigma) {
  const double v = sigma * sigma / kBoxPasses;  // variance per pass
  ExtendedBox b;
  b.r = int(std::floor((std::sqrt(1.0 + 12.0 * v) - 1.0) / 2.0));
  const double r = b.r;
  const double alpha = (2 * r + 1) * (r * (r + 1) / 3.0 - v) / (2.0 * (v - (r + 1) * (r + 1)));
  const double norm = 2 * r + 1 + 2 * alpha;
  b.c_inner = 1.0 / norm;
  b.c_outer = alpha / norm;
  return b;
}

std::vector<double> gaussian_kernel(double sigma, int radius) {
  std::vector<double> k(size_t(2 * radius + 1));
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) sum += k[size_t(i + radius)] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& v : k) v /= sum;
  return k;
}

// Filters `len` samples of `width` interleaved values each
// (buf[i * width + j] is value j of sample i). Samples outside [0, len) read
// as 0; results are exact at samples at least support() from either end.
class LineFilter {
 public:
  explicit LineFilter(double sigma) : sigma_(sigma) {
    if (sigma_ >= kBoxMinSigma)
      box_ = extended_box(sigma_);
    else if (sigma_ > 0)
      kernel_ = gaussian_kernel(sigma_, int(std::ceil(3.0 * sigma_)));
  }

  void run(std::vector<double>& buf, std::vector<double>& scratch, int len, int width) const {
    if (sigma_ <= 0) return;
    scratch.resize(buf.size());
    if (sigma_ >= kBoxMinSigma) {
      for (int pass = 0; pass < kBoxPasses; ++pass) {
        box_pass(buf.data(), scratch.data(), len, width);
        buf.swap(scratch);
      }
    } else {
      kernel_pass(buf.data(), scratch.data(), len, width);
      buf.swap(scratch);
    }
  }

 private:
  // out[i] = c_inner * sum_{|j|<=r} in[i+j] + c_outer * (in[i-r-1] + in[i+r+1]),
  // with a running sum so the cost per sample is constant.
  void box_pass(const double* in, double* out, int len, int width) const {
    const int r = box_.r;
    std::vector<double> sum(size_t(width), 0.0);
    for (int i = 0; i <= r && i < len; ++i)
      for (int j = 0; j < width; ++j) sum[size_t(j)] += in[size_t(i) * size_t(width) + size_t(j)];
    for (int i = 0; i < len; ++i) {
      const double* lo = i - r - 1 >= 0 ? in + size_t(i - r - 1) * size_t(width) : nullptr;
      const double* hi = i + r + 1 < len ? in + size_t(i + r + 1) * size_t(width) : nullptr;
      const double* drop = i - r >= 0 ? in + size_t(i - r) * size_t(width) : nullptr;
      double* o = out + size_t(i) * size_t(width);
      for (int j = 0; j < width; ++j) {
        const double l = lo ? lo[j] : 0.0, h = hi ? hi[j] : 0.0;
        o[j] = box_.c_inner * sum[size_t(j)] + box_.c_outer * (l + h);
        sum[size_t(j)] += h - (drop ? drop[j] : 0.0);
      }
    }
  }

  void kernel_pass(const double* in, double* out, int len, int width) const {
    const int r = int(kernel_.size() / 2);
    std::fill(out, out + size_t(len) * size_t(width), 0.0);
    for (int i = 0; i < len; ++i) {
      double* o = out + size_t(i) * size_t(width);
      const int k0 = std::max(-r, -i), k1 = std::min(r, len - 1 - i);
      for (int k = k0; k <= k1; ++k) {
        const double w = kernel_[size_t(k + r)];
        const double* x = in + size_t(i + k) * size_t(width);
        for (int j = 0; j < width; ++j) o[j] += w * x[j];
      }
    }
  }

  double sigma_;
  ExtendedBox box_;
  std::vector<double> kernel_;
};

}  // namespace

int gaussian_blur_support(float sigma) {
  if (!(sigma > 0)) return 0;
  if (sigma < kBoxMinSigma) return int(std::ceil(3.0f * sigma));
  return kBoxPasses * (extended_box(sigma).r + 1);
}

Status gaussian_blur(ImageView dst, ConstImageView src, float sigma_x, float sigma_y, Roi roi, int nthreads) {
  if (!dst.valid()) return Status::bad_input("gaussian_blur: invalid destination image");
  if (roi.empty()) roi = dst.bounds();
  if (!dst.bounds().contains(roi)) return Status::bad_input("gaussian_blur: roi outside the destination image");
  for (float s : {sigma_x, sigma_y})
    if (!std::isfinite(s) || s < 0 || s > kMaxSigma)
      return Status::bad_param("gaussian_blur: sigma " + std::to_string(s) + " outside [0, " +
                               std::to_string(int(kMaxSigma)) + "]");
  const int nch = dst.nchannels();
  if (src.valid() && src.nchannels() != nch)
    return Status::bad_input("gaussian_blur: source has " + std::to_string(src.nchannels()) +
                             " channels, destination " + std::to_string(nch));

  const int mx = gaussian_blur_support(sigma_x), my = gaussian_blur_support(sigma_y);
  const LineFilter fx(sigma_x), fy(sigma_y);

  // Horizontal pass into `tmp`, which covers roi grown vertically by the
  // vertical pass' support. Rows are independent, so any thread split gives
  // the same result.
  const Roi tmp_roi(roi.x1, roi.y1 - my, roi.x2, roi.y2 + my);
  std::vector<double> tmp(size_t(tmp_roi.npixels()) * size_t(nch), 0.0);
  const int line_x1 = roi.x1 - mx, line_len = roi.width() + 2 * mx;
  parallel_for(tmp_roi.y1, tmp_roi.y2, nthreads, [&](int y0, int y1) {
    std::vector<double> buf, scratch;
    for (int y = y0; y < y1; ++y) {
      buf.assign(size_t(line_len) * size_t(nch), 0.0);
      if (src.valid() && y >= src.bounds().y1 && y < src.bounds().y2) {
        const int xa = std::max(line_x1, src.bounds().x1), xb = std::min(line_x1 + line_len, src.bounds().x2);
        for (int x = xa; x < xb; ++x) {
          const float* p = src.pixel(x, y);
          double* b = buf.data() + size_t(x - line_x1) * size_t(nch);
          for (int c = 0; c < nch; ++c) b[c] = p[c];
        }
      }
      fx.run(buf, scratch, line_len, nch);
      double* t = tmp.data() + size_t(y - tmp_roi.y1) * size_t(roi.width()) * size_t(nch);
      std::copy_n(buf.data() + size_t(mx) * size_t(nch), size_t(roi.width()) * size_t(nch), t);
    }
  });

  // Vertical pass over strips of columns of `tmp` into dst.
  const int nstrips = (roi.width() + kStripWidth - 1) / kStripWidth;
  const int tmp_h = tmp_roi.height();
  parallel_for(0, nstrips, nthreads, [&](int s0, int s1) {
    std::vector<double> buf, scratch;
    for (int s = s0; s < s1; ++s) {
      const int xa = roi.x1 + s * kStripWidth, xb = std::min(roi.x2, xa + kStripWidth);
      const int width = (xb - xa) * nch;
      buf.resize(size_t(tmp_h) * size_t(width));
      for (int i = 0; i < tmp_h; ++i)
        std::copy_n(tmp.data() + (size_t(i) * size_t(roi.width()) + size_t(xa - roi.x1)) * size_t(nch),
                    size_t(width), buf.data() + size_t(i) * size_t(width));
      fy.run(buf, scratch, tmp_h, width);
      for (int y = roi.y1; y < roi.y2; ++y) {
        const double* b = buf.data() + size_t(y - tmp_roi.y1) * size_t(width);
        float* d = dst.pixel(xa, y);
        for (int j = 0; j < width; ++j) d[j] = float(b[j]);
      }
    }
  });
  return Status::ok();
}

}  // namespace celfx
