// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/matte_blur.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/algo/blur.h"
#include "core/algo/parallel.h"
#include "core/shadow/bilinear.h"
#include "core/shadow/scratch.h"

namespace celfx::shadow {
namespace {

constexpr double kMaxSigma = 2000.0;

struct Resample {
  int f = 1;          // block size
  double sigma_l = 0; // sigma at the block resolution
};

Resample resample_for(double sigma) {
  Resample r;
  r.f = std::max(2, int(std::floor(sigma / 4.0)));
  const double f = r.f;
  r.sigma_l = std::sqrt(std::max(0.0, sigma * sigma - (f * f - 1) / 12.0 - f * f / 6.0)) / f;
  return r;
}

int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

}  // namespace

// gaussian_blur's box cascade, whose running sums start at the region's
// start, takes over from its sampled kernel here (core/algo/blur.h).
constexpr double kBoxCascadeSigma = 3.0;

bool matte_blur_runs_from_start(double sigma) {
  // The resampled path blurs at low resolution with sigma_l near 4: a cascade.
  return sigma >= kBoxCascadeSigma;
}

int matte_blur_support(double sigma) {
  if (!(sigma >= kResampleSigma)) return gaussian_blur_support(float(sigma));
  const Resample r = resample_for(sigma);
  // Blocks reach f - 1 further, the taps one block, the low blur its support.
  return r.f * (gaussian_blur_support(float(r.sigma_l)) + 2);
}

Status matte_blur(ImageView dst, ConstImageView src, double sigma, Roi roi, int nthreads) {
  if (!std::isfinite(sigma) || sigma < 0 || sigma > kMaxSigma)
    return Status::bad_param("matte_blur: sigma " + std::to_string(sigma) + " outside [0, 2000]");
  if (!dst.valid() || dst.nchannels() != 1)
    return Status::bad_input("matte_blur: the destination must be a matte (1 channel)");
  if (src.valid() && src.nchannels() != 1)
    return Status::bad_input("matte_blur: the source must be a matte (1 channel)");
  if (roi.empty()) roi = dst.bounds();
  if (!dst.bounds().contains(roi)) return Status::bad_input("matte_blur: roi outside the destination");
  if (sigma < kResampleSigma) return gaussian_blur(dst, src, float(sigma), float(sigma), roi, nthreads);

  const Resample rs = resample_for(sigma);
  const int f = rs.f;
  // Low-resolution pixel (i, j) averages [i f, (i + 1) f) x [j f, (j + 1) f)
  // and sits at ((i + 0.5) f, (j + 0.5) f). Display pixel x reads the taps
  // around (x + 0.5) / f - 0.5.
  auto low_lo = [&](int x) { return int(std::floor((x + 0.5) / f - 0.5)); };
  const Roi out_l(low_lo(roi.x1), low_lo(roi.y1), low_lo(roi.x2 - 1) + 2, low_lo(roi.y2 - 1) + 2);
  const int ms = gaussian_blur_support(float(rs.sigma_l));
  Roi in_l = out_l.expanded(ms);
  if (src.valid()) {
    const Roi sb = src.bounds();
    in_l = roi_intersection(in_l, Roi(floor_div(sb.x1, f), floor_div(sb.y1, f), floor_div(sb.x2 - 1, f) + 1,
                                      floor_div(sb.y2 - 1, f) + 1));
  } else {
    in_l = Roi();
  }
  if (in_l.empty()) {
    for (int y = roi.y1; y < roi.y2; ++y) std::fill_n(dst.pixel(roi.x1, y), size_t(roi.width()), 0.0f);
    return Status::ok();
  }
  detail::ScratchImage low(in_l, 1);
  const ImageView lv = low.view();
  const float inv = 1.0f / float(f * f);
  const Roi sb = src.bounds();
  // Block means: columns summed over the block's rows, then columns over
  // the block's width, in a fixed order; rows of blocks are independent.
  const int xa = std::max(in_l.x1 * f, sb.x1), xb = std::min(in_l.x2 * f, sb.x2);
  parallel_for(in_l.y1, in_l.y2, nthreads, [&](int j0, int j1) {
    std::vector<float> cols(size_t(std::max(0, xb - xa)));
    for (int j = j0; j < j1; ++j) {
      std::fill(cols.begin(), cols.end(), 0.0f);
      for (int y = std::max(j * f, sb.y1); y < std::min((j + 1) * f, sb.y2); ++y) {
        const float* row = src.pixel(xa, y);
        for (size_t k = 0; k < cols.size(); ++k) cols[k] += clean_unit(row[k]);
      }
      float* d = lv.pixel(in_l.x1, j);
      for (int i = in_l.x1; i < in_l.x2; ++i) {
        const int ka = std::max(i * f, xa) - xa, kb = std::min((i + 1) * f, xb) - xa;
        float sum = 0.0f;
        for (int k = ka; k < kb; ++k) sum += cols[size_t(k)];
        d[i - in_l.x1] = sum * inv;
      }
    }
  });
  detail::ScratchImage blurred(out_l, 1);
  Status s = gaussian_blur(blurred.view(), low.cview(), float(rs.sigma_l), float(rs.sigma_l), out_l, nthreads);
  if (!s) return s;
  const ConstImageView bv = blurred.cview();
  // Bilinear read back: per column its left tap and weight (the same for
  // every row), per row the two taps' rows mixed first.
  std::vector<int> tap(size_t(roi.width()));
  std::vector<float> wx(size_t(roi.width()));
  for (int x = roi.x1; x < roi.x2; ++x) {
    const double u = (x + 0.5) / f - 0.5, fu = std::floor(u);
    tap[size_t(x - roi.x1)] = int(fu) - out_l.x1;
    wx[size_t(x - roi.x1)] = float(u - fu);
  }
  parallel_for(roi.y1, roi.y2, nthreads, [&](int y0, int y1) {
    std::vector<float> mixed(size_t(out_l.width()));
    for (int y = y0; y < y1; ++y) {
      const double v = (y + 0.5) / f - 0.5, fv = std::floor(v);
      const int j = int(fv);
      const float ay = float(v - fv);
      const float* r0 = bv.pixel(out_l.x1, j);
      const float* r1 = bv.pixel(out_l.x1, j + 1);
      for (size_t i = 0; i < mixed.size(); ++i) mixed[i] = r0[i] + ay * (r1[i] - r0[i]);
      float* d = dst.pixel(roi.x1, y);
      for (size_t k = 0; k < tap.size(); ++k) {
        const float* m = mixed.data() + tap[k];
        d[k] = m[0] + wx[k] * (m[1] - m[0]);
      }
    }
  });
  return Status::ok();
}

}  // namespace celfx::shadow
