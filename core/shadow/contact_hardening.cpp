// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/contact_hardening.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/algo/parallel.h"
#include "core/shadow/matte_blur.h"
#include "core/shadow/scratch.h"

namespace celfx::shadow {
namespace {
constexpr double kMaxSigma = 2000.0;

bool finite_nonneg(double v) { return std::isfinite(v) && v >= 0; }
}  // namespace

Status contact_hardening_blur(ImageView dst, ConstImageView shadow, ConstImageView penumbra, int penumbra_channel,
                              double light_size, double base_sigma, double max_sigma, Roi roi, int nthreads) {
  if (!dst.valid() || dst.nchannels() != 1)
    return Status::bad_input("contact_hardening_blur: the destination must be a matte (1 channel)");
  if (shadow.valid() && shadow.nchannels() != 1)
    return Status::bad_input("contact_hardening_blur: the shadow must be a matte (1 channel)");
  if (roi.empty()) roi = dst.bounds();
  if (!dst.bounds().contains(roi)) return Status::bad_input("contact_hardening_blur: roi outside the destination");
  if (penumbra.valid() && (penumbra_channel < 0 || penumbra_channel >= penumbra.nchannels()))
    return Status::bad_input("contact_hardening_blur: penumbra channel out of range");
  if (!finite_nonneg(light_size) || !finite_nonneg(base_sigma) || !finite_nonneg(max_sigma) ||
      max_sigma > kMaxSigma || base_sigma > kMaxSigma)
    return Status::bad_param("contact_hardening_blur: light size and sigmas must be finite, >= 0 and <= 2000");

  const double k = kSigmaPerPenumbraWidth * light_size;
  if (!(k > 0 && max_sigma > 0 && penumbra.valid()))
    return matte_blur(dst, shadow, base_sigma, roi, nthreads);

  // The contact sigma of every pixel of roi, and its range.
  const int w = roi.width(), h = roi.height();
  std::vector<float> c(size_t(w) * size_t(h), 0.0f);
  parallel_for(roi.y1, roi.y2, nthreads, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y)
        for (int x = roi.x1; x < roi.x2; ++x) {
          const double r = penumbra.sample(x, y, penumbra_channel);
          const double s = std::isfinite(r) && r > 0 ? std::min(max_sigma, k * r) : 0.0;
          c[size_t(y - roi.y1) * size_t(w) + size_t(x - roi.x1)] = float(s);
        }
    });
  const auto [cmin_it, cmax_it] = std::minmax_element(c.begin(), c.end());
  const double cmin = *cmin_it, cmax = *cmax_it;

  std::array<double, kContactHardeningLevels> level{};
  for (int i = 1; i < kContactHardeningLevels; ++i)
    level[size_t(i)] = max_sigma * std::ldexp(1.0, i - (kContactHardeningLevels - 1));
  // Level i is used by pixels with c in (level[i-1], level[i+1]).
  detail::ScratchImage blurred(roi, 1);
  const ImageView bv = blurred.view();
  for (int y = roi.y1; y < roi.y2; ++y) std::fill_n(dst.pixel(roi.x1, y), size_t(w), 0.0f);
  for (int i = 0; i < kContactHardeningLevels; ++i) {
    const double below = i > 0 ? level[size_t(i - 1)] : -1.0;
    const double above = i + 1 < kContactHardeningLevels ? level[size_t(i + 1)] : 2 * kMaxSigma + 1;
    if (!(cmax > below && cmin < above)) continue;
    const double s = std::sqrt(base_sigma * base_sigma + level[size_t(i)] * level[size_t(i)]);
    Status st = matte_blur(bv, shadow, s, roi, nthreads);
    if (!st) return st;
    const double lo = i > 0 ? level[size_t(i - 1)] : 0.0, mid = level[size_t(i)];
    const double hi = i + 1 < kContactHardeningLevels ? level[size_t(i + 1)] : mid;
    parallel_for(roi.y1, roi.y2, nthreads, [&](int y0, int y1) {
      for (int y = y0; y < y1; ++y) {
        float* d = dst.pixel(roi.x1, y);
        const float* b = bv.pixel(roi.x1, y);
        const float* cp = c.data() + size_t(y - roi.y1) * size_t(w);
        for (int x = 0; x < w; ++x) {
          const double cv = cp[x];
          double wt = 0;
          if (cv <= mid)
            wt = i == 0 ? 1.0 : (cv > lo ? (cv - lo) / (mid - lo) : 0.0);
          else
            wt = i + 1 == kContactHardeningLevels ? 1.0 : (cv < hi ? (hi - cv) / (hi - mid) : 0.0);
          if (wt > 0) d[x] += float(wt) * b[x];
        }
      }
    });
  }
  return Status::ok();
}

}  // namespace celfx::shadow
