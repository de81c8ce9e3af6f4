// SPDX-License-Identifier: Apache-2.0
#include "core/algo/blur.h"

#include <algorithm>
#include <cmath>
#include <memory>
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
// Values filtered together: the lanes of a line buffer (buf[i * lanes + l]
// is lane l of sample i), stored in float with zero padding beyond both
// ends so the inner loops have no bounds tests. The horizontal pass packs
// kRowLanes / nchannels rows side by side, the vertical pass a strip of
// kColumnLanes / nchannels columns (two buffers of a 4K strip, 2 x 560 KB,
// stay in L2), so the inner loops run over a fixed number of independent
// lanes and vectorise.
constexpr int kRowLanes = 8;
constexpr int kColumnLanes = 64;
constexpr int kMaxStackLanes = 128;

// The extended box filter of Gwosdek, Grewenig, Bruhn & Weickert,
// "Theoretical foundations of Gaussian convolution by extended box
// filtering" (SSVM 2011): a box of radius r plus a fractional weight alpha at
// +-(r+1), chosen so that kBoxPasses passes have exactly the variance sigma^2.
// Unlike a recursive filter its support is finite, so a pixel's value does
// not depend on how far the region processed extends around it.
struct ExtendedBox {
  int r = 0;
  float c_inner = 0, c_outer = 0;  // weight of taps |j| <= r, and of |j| = r+1
};

ExtendedBox extended_box(double sigma) {
  const double v = sigma * sigma / kBoxPasses;  // variance per pass
  ExtendedBox b;
  b.r = int(std::floor((std::sqrt(1.0 + 12.0 * v) - 1.0) / 2.0));
  const double r = b.r;
  const double alpha = (2 * r + 1) * (r * (r + 1) / 3.0 - v) / (2.0 * (v - (r + 1) * (r + 1)));
  const double norm = 2 * r + 1 + 2 * alpha;
  b.c_inner = float(1.0 / norm);
  b.c_outer = float(alpha / norm);
  return b;
}

std::vector<float> gaussian_kernel(double sigma, int radius) {
  std::vector<double> k(size_t(2 * radius + 1));
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) sum += k[size_t(i + radius)] = std::exp(-0.5 * i * i / (sigma * sigma));
  std::vector<float> out(k.size());
  for (size_t i = 0; i < k.size(); ++i) out[i] = float(k[i] / sum);
  return out;
}

// kL > 0: that many lanes, known at compile time; kL == 0: `lanes` lanes.
// out[i] = c_inner * sum_{|j|<=r} in[i+j] + c_outer * (in[i-r-1] + in[i+r+1]),
// with a running sum so the cost per sample is constant. `in` holds r + 1
// zero samples before 0 and after len - 1.
template <int kL>
void box_pass(const float* in, float* out, int len, int lanes, const ExtendedBox& b) {
  const int L = kL > 0 ? kL : lanes;
  float stack[kMaxStackLanes];
  std::vector<float> heap;
  float* sum = stack;
  if (L > kMaxStackLanes) {
    heap.resize(size_t(L));
    sum = heap.data();
  }
  const int r = b.r;
  const float ci = b.c_inner, co = b.c_outer;
  for (int l = 0; l < L; ++l) sum[l] = 0;
  for (int j = -r; j <= r; ++j)
    for (int l = 0; l < L; ++l) sum[l] += in[std::ptrdiff_t(j) * L + l];
  for (int i = 0; i < len; ++i) {
    const float* lo = in + std::ptrdiff_t(i - r - 1) * L;
    const float* hi = in + std::ptrdiff_t(i + r + 1) * L;
    const float* drop = in + std::ptrdiff_t(i - r) * L;
    float* o = out + std::ptrdiff_t(i) * L;
    for (int l = 0; l < L; ++l) {
      o[l] = ci * sum[l] + co * (lo[l] + hi[l]);
      sum[l] += hi[l] - drop[l];
    }
  }
}

// out[i] = sum_k w[k] in[i + k - radius]; `in` holds `radius` zero samples
// beyond each end.
template <int kL>
void kernel_pass(const float* in, float* out, int len, int lanes, const std::vector<float>& w) {
  const int L = kL > 0 ? kL : lanes;
  const int radius = int(w.size() / 2);
  for (int i = 0; i < len; ++i) {
    float* o = out + std::ptrdiff_t(i) * L;
    for (int l = 0; l < L; ++l) o[l] = 0;
    for (int k = 0; k <= 2 * radius; ++k) {
      const float wk = w[size_t(k)];
      const float* x = in + std::ptrdiff_t(i + k - radius) * L;
      for (int l = 0; l < L; ++l) o[l] += wk * x[l];
    }
  }
}

// The filter of one axis over padded line buffers.
class LineFilter {
 public:
  explicit LineFilter(double sigma) : sigma_(sigma) {
    if (sigma_ >= kBoxMinSigma)
      box_ = extended_box(sigma_);
    else if (sigma_ > 0)
      kernel_ = gaussian_kernel(sigma_, int(std::ceil(3.0 * sigma_)));
  }

  /// Zero samples a buffer needs before its sample 0 and after its last.
  int pad() const {
    if (sigma_ >= kBoxMinSigma) return box_.r + 1;
    return int(kernel_.size() / 2);
  }

  /// Buffers a and b each hold (len + 2 pad()) samples of `lanes` lanes with
  /// zero padding; a holds the line. Returns the buffer holding the result
  /// (a or b); the padding of both stays zero.
  float* run(float* a, float* b, int len, int lanes) const {
    if (lanes == kRowLanes) return run_lanes<kRowLanes>(a, b, len, lanes);
    if (lanes == kColumnLanes) return run_lanes<kColumnLanes>(a, b, len, lanes);
    return run_lanes<0>(a, b, len, lanes);
  }

 private:
  template <int kL>
  float* run_lanes(float* a, float* b, int len, int lanes) const {
    if (!(sigma_ > 0)) return a;
    const std::ptrdiff_t off = std::ptrdiff_t(pad()) * lanes;
    float* in = a + off;
    float* out = b + off;
    const int passes = sigma_ >= kBoxMinSigma ? kBoxPasses : 1;
    for (int p = 0; p < passes; ++p) {
      if (sigma_ >= kBoxMinSigma)
        box_pass<kL>(in, out, len, lanes, box_);
      else
        kernel_pass<kL>(in, out, len, lanes, kernel_);
      std::swap(in, out);
    }
    return in - off;
  }

  double sigma_;
  ExtendedBox box_;
  std::vector<float> kernel_;
};

// How many rows or columns of nch values fill `lanes` lanes exactly, or
// `otherwise` when nch does not divide it.
int group_of(int lanes, int nch, int otherwise) { return lanes % nch == 0 ? lanes / nch : otherwise; }

// A group of rows of the horizontal pass: `rows` source rows (nullptr: a
// row of zeros) packed as the lanes of `line` (row r's channel c is lane
// r * nch + c), over `count` samples. kNch > 0: nch known at compile time
// (rows * nch == kRowLanes); 0: one row of nch lanes.
template <int kNch>
void pack_rows(float* line, const float* const* src_rows, int count, int nch) {
  const int n = kNch > 0 ? kNch : nch, rows = kNch > 0 ? kRowLanes / kNch : 1, L = rows * n;
  for (int r = 0; r < rows; ++r) {
    const float* p = src_rows[r];
    float* l = line + r * n;
    if (p) {
      for (int x = 0; x < count; ++x, p += n, l += L)
        for (int c = 0; c < n; ++c) l[c] = p[c];
    } else {
      for (int x = 0; x < count; ++x, l += L)
        for (int c = 0; c < n; ++c) l[c] = 0.0f;
    }
  }
}

template <int kNch>
void unpack_rows(float* const* dst_rows, const float* line, int count, int nch) {
  const int n = kNch > 0 ? kNch : nch, rows = kNch > 0 ? kRowLanes / kNch : 1, L = rows * n;
  for (int r = 0; r < rows; ++r) {
    float* d = dst_rows[r];
    if (!d) continue;
    const float* l = line + r * n;
    for (int x = 0; x < count; ++x, d += n, l += L)
      for (int c = 0; c < n; ++c) d[c] = l[c];
  }
}

void pack(float* line, const float* const* src_rows, int count, int nch) {
  switch (kRowLanes % nch == 0 ? nch : 0) {
    case 1: return pack_rows<1>(line, src_rows, count, nch);
    case 2: return pack_rows<2>(line, src_rows, count, nch);
    case 4: return pack_rows<4>(line, src_rows, count, nch);
    case 8: return pack_rows<8>(line, src_rows, count, nch);
    default: return pack_rows<0>(line, src_rows, count, nch);
  }
}

void unpack(float* const* dst_rows, const float* line, int count, int nch) {
  switch (kRowLanes % nch == 0 ? nch : 0) {
    case 1: return unpack_rows<1>(dst_rows, line, count, nch);
    case 2: return unpack_rows<2>(dst_rows, line, count, nch);
    case 4: return unpack_rows<4>(dst_rows, line, count, nch);
    case 8: return unpack_rows<8>(dst_rows, line, count, nch);
    default: return unpack_rows<0>(dst_rows, line, count, nch);
  }
}

// Copies `count` rows of n values, from rows `src_stride` apart to rows
// `dst_stride` apart; n == kColumnLanes is unrolled.
void copy_strip(const float* s, std::ptrdiff_t src_stride, float* d, std::ptrdiff_t dst_stride, int count, int n) {
  if (n == kColumnLanes) {
    for (int i = 0; i < count; ++i, s += src_stride, d += dst_stride)
      for (int j = 0; j < kColumnLanes; ++j) d[j] = s[j];
  } else {
    for (int i = 0; i < count; ++i, s += src_stride, d += dst_stride)
      for (int j = 0; j < n; ++j) d[j] = s[j];
  }
}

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
  const int width = roi.width();

  // Horizontal pass into `tmp`, which covers roi grown vertically by the
  // vertical pass' support; groups of rows filtered side by side as lanes.
  // Every lane is computed alone, so any grouping or thread split gives the
  // same result.
  const Roi tmp_roi(roi.x1, roi.y1 - my, roi.x2, roi.y2 + my);
  const int tmp_h = tmp_roi.height();
  // Every value of tmp is written below, so it is left uninitialised.
  std::unique_ptr<float[]> tmp(new float[size_t(tmp_roi.npixels()) * size_t(nch)]);
  const std::ptrdiff_t tmp_stride = std::ptrdiff_t(width) * nch;
  const int line_x1 = roi.x1 - mx, line_len = width + 2 * mx;
  const int rows = group_of(kRowLanes, nch, 1), row_lanes = rows * nch;
  const int ngroups = (tmp_h + rows - 1) / rows;
  const Roi sb = src.valid() ? src.bounds() : Roi();
  const int xa = std::clamp(sb.x1, line_x1, line_x1 + line_len), xb = std::clamp(sb.x2, xa, line_x1 + line_len);
  parallel_for(0, ngroups, nthreads, [&](int g0, int g1) {
    const int pad = fx.pad();
    const size_t size = size_t(line_len + 2 * pad) * size_t(row_lanes);
    std::vector<float> a(size, 0.0f), b(size, 0.0f);
    float* const line = a.data() + size_t(pad) * size_t(row_lanes);
    const float* src_rows[kRowLanes];
    float* dst_rows[kRowLanes];
    for (int g = g0; g < g1; ++g) {
      const int y0 = tmp_roi.y1 + g * rows;
      for (int r = 0; r < rows; ++r) {
        const int y = y0 + r;
        src_rows[r] = (y < tmp_roi.y2 && y >= sb.y1 && y < sb.y2 && xb > xa) ? src.pixel(xa, y) : nullptr;
        dst_rows[r] = y < tmp_roi.y2 ? tmp.get() + std::ptrdiff_t(y - tmp_roi.y1) * tmp_stride : nullptr;
      }
      std::fill(line, line + size_t(xa - line_x1) * size_t(row_lanes), 0.0f);
      std::fill(line + size_t(xb - line_x1) * size_t(row_lanes), line + size_t(line_len) * size_t(row_lanes), 0.0f);
      pack(line + size_t(xa - line_x1) * size_t(row_lanes), src_rows, xb - xa, nch);
      const float* res = fx.run(a.data(), b.data(), line_len, row_lanes) + size_t(pad) * size_t(row_lanes);
      unpack(dst_rows, res + size_t(mx) * size_t(row_lanes), width, nch);
    }
  });

  // Vertical pass over strips of columns of `tmp` into dst.
  const int cols = group_of(kColumnLanes, nch, kColumnLanes);
  const int col_lanes = cols * nch;
  const int nstrips = (width + cols - 1) / cols;
  const std::ptrdiff_t dst_stride = dst.row_bytes() / std::ptrdiff_t(sizeof(float));
  const bool dst_rows_in_floats = dst.row_bytes() % std::ptrdiff_t(sizeof(float)) == 0;
  parallel_for(0, nstrips, nthreads, [&](int s0, int s1) {
    const int pad = fy.pad();
    const size_t size = size_t(tmp_h + 2 * pad) * size_t(col_lanes);
    std::vector<float> a(size, 0.0f), b(size, 0.0f);
    float* const line = a.data() + size_t(pad) * size_t(col_lanes);
    for (int s = s0; s < s1; ++s) {
      const int x0 = roi.x1 + s * cols, x1 = std::min(roi.x2, x0 + cols);
      const int n = (x1 - x0) * nch;
      if (n < col_lanes)
        for (int i = 0; i < tmp_h; ++i) std::fill(line + size_t(i) * size_t(col_lanes) + n, line + size_t(i + 1) * size_t(col_lanes), 0.0f);
      copy_strip(tmp.get() + std::ptrdiff_t(x0 - roi.x1) * nch, tmp_stride, line, col_lanes, tmp_h, n);
      const float* res = fy.run(a.data(), b.data(), tmp_h, col_lanes) + size_t(pad) * size_t(col_lanes);
      const float* first = res + std::ptrdiff_t(roi.y1 - tmp_roi.y1) * col_lanes;
      if (dst_rows_in_floats) {
        copy_strip(first, col_lanes, dst.pixel(x0, roi.y1), dst_stride, roi.height(), n);
      } else {
        for (int y = roi.y1; y < roi.y2; ++y)
          std::copy_n(first + std::ptrdiff_t(y - roi.y1) * col_lanes, size_t(n), dst.pixel(x0, y));
      }
    }
  });
  return Status::ok();
}

}  // namespace celfx
