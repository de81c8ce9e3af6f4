// SPDX-License-Identifier: Apache-2.0
#include "core/algo/blur.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/algo/parallel.h"

namespace celfx {
namespace {

// Below this sigma the recursive filter's approximation error grows (Young &
// van Vliet quote their fit for sigma >= 0.5, but the response is visibly
// non-Gaussian under ~2), while a direct kernel costs at most 19 taps.
constexpr float kRecursiveMinSigma = 3.0f;
constexpr float kMaxSigma = 2000.0f;
// Columns filtered together in the vertical pass: wide enough to use whole
// cache lines, narrow enough that a strip of a 4K column stays in L2.
constexpr int kStripWidth = 16;

// Coefficients of eqs. (8)-(10) of Young & van Vliet, "Recursive
// implementation of the Gaussian filter", Signal Processing 44 (1995),
// normalised by b0.
struct Recursive {
  double B, b1, b2, b3;
};

Recursive recursive_coefficients(double sigma) {
  const double q = sigma >= 2.5 ? 0.98711 * sigma - 0.96330 : 3.97156 - 4.14554 * std::sqrt(1.0 - 0.26891 * sigma);
  const double q2 = q * q, q3 = q2 * q;
  const double b0 = 1.57825 + 2.44413 * q + 1.4281 * q2 + 0.422205 * q3;
  const double b1 = (2.44413 * q + 2.85619 * q2 + 1.26661 * q3) / b0;
  const double b2 = -(1.4281 * q2 + 1.26661 * q3) / b0;
  const double b3 = 0.422205 * q3 / b0;
  return {1.0 - (b1 + b2 + b3), b1, b2, b3};
}

std::vector<double> gaussian_kernel(double sigma, int radius) {
  std::vector<double> k(size_t(2 * radius + 1));
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) sum += k[size_t(i + radius)] = std::exp(-0.5 * i * i / (sigma * sigma));
  for (double& v : k) v /= sum;
  return k;
}

// Filters `len` samples of `width` interleaved values each, in place
// (buf[i * width + j] is value j of sample i). Samples before the first and
// after the last read as 0.
class LineFilter {
 public:
  explicit LineFilter(double sigma) : sigma_(sigma) {
    if (sigma_ >= kRecursiveMinSigma) {
      rec_ = recursive_coefficients(sigma_);
    } else if (sigma_ > 0) {
      kernel_ = gaussian_kernel(sigma_, int(std::ceil(3.0 * sigma_)));
    }
  }
  bool recursive() const { return sigma_ >= kRecursiveMinSigma; }

  void run(std::vector<double>& buf, std::vector<double>& scratch, int len, int width) const {
    if (sigma_ <= 0) return;
    if (recursive())
      run_recursive(buf.data(), len, width);
    else
      run_kernel(buf, scratch, len, width);
  }

 private:
  void run_recursive(double* d, int len, int width) const {
    const double B = rec_.B, b1 = rec_.b1, b2 = rec_.b2, b3 = rec_.b3;
    // Causal pass, zero initial state (the line is padded with zeros).
    for (int i = 0; i < len; ++i) {
      double* x = d + size_t(i) * size_t(width);
      const double* p1 = i >= 1 ? x - width : nullptr;
      const double* p2 = i >= 2 ? x - 2 * width : nullptr;
      const double* p3 = i >= 3 ? x - 3 * width : nullptr;
      for (int j = 0; j < width; ++j)
        x[j] = B * x[j] + b1 * (p1 ? p1[j] : 0.0) + b2 * (p2 ? p2[j] : 0.0) + b3 * (p3 ? p3[j] : 0.0);
    }
    // Anti-causal pass.
    for (int i = len - 1; i >= 0; --i) {
      double* x = d + size_t(i) * size_t(width);
      const double* n1 = i + 1 < len ? x + width : nullptr;
      const double* n2 = i + 2 < len ? x + 2 * width : nullptr;
      const double* n3 = i + 3 < len ? x + 3 * width : nullptr;
      for (int j = 0; j < width; ++j)
        x[j] = B * x[j] + b1 * (n1 ? n1[j] : 0.0) + b2 * (n2 ? n2[j] : 0.0) + b3 * (n3 ? n3[j] : 0.0);
    }
  }

  void run_kernel(std::vector<double>& buf, std::vector<double>& out, int len, int width) const {
    const int r = int(kernel_.size() / 2);
    out.assign(size_t(len) * size_t(width), 0.0);
    for (int i = 0; i < len; ++i) {
      double* o = out.data() + size_t(i) * size_t(width);
      const int k0 = std::max(-r, -i), k1 = std::min(r, len - 1 - i);
      for (int k = k0; k <= k1; ++k) {
        const double w = kernel_[size_t(k + r)];
        const double* x = buf.data() + size_t(i + k) * size_t(width);
        for (int j = 0; j < width; ++j) o[j] += w * x[j];
      }
    }
    buf.swap(out);
  }

  double sigma_;
  Recursive rec_{};
  std::vector<double> kernel_;
};

}  // namespace

int gaussian_blur_support(float sigma) {
  if (!(sigma > 0)) return 0;
  // The kernel is cut at 3 sigma; the recursive filter's response is
  // infinite, so read 5 sigma (the Gaussian's mass beyond is < 1e-6).
  return sigma < kRecursiveMinSigma ? int(std::ceil(3.0f * sigma)) : int(std::ceil(5.0f * sigma));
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
