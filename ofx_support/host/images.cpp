// SPDX-License-Identifier: Apache-2.0
// Pixel work the host does for plugins: render-scale resampling of input
// frames, channel conversion, geometry between canonical and pixel frames.
//
// Channel conversion (source → destination):
//   RGBA → Alpha: the alpha;  RGB → Alpha: 1 (RGB is opaque);
//   RGB → RGBA: alpha 1;      Alpha → RGBA: the alpha in all four channels.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>

#include "ofx_support/host/internal.h"

namespace celfx::host {

Roi to_pixels(const RectD& r, double sx, double sy, double par) {
  if (r.empty()) return Roi();
  const double fx = sx / (par > 0 ? par : 1.0);
  // A hair of tolerance so that 10.0000000001 does not grow by a pixel.
  auto lo = [](double v) { return int(std::floor(v + 1e-9)); };
  auto hi = [](double v) { return int(std::ceil(v - 1e-9)); };
  return Roi(lo(r.x1 * fx), lo(r.y1 * sy), hi(r.x2 * fx), hi(r.y2 * sy));
}

RectD to_canonical(const Roi& r, double sx, double sy, double par) {
  const double fx = (par > 0 ? par : 1.0) / (sx > 0 ? sx : 1.0);
  const double fy = 1.0 / (sy > 0 ? sy : 1.0);
  return RectD{r.x1 * fx, r.y1 * fy, r.x2 * fx, r.y2 * fy};
}

}  // namespace celfx::host

namespace celfx::host::detail {

namespace {

// Destination channel `c` of a `dst_nc`-channel pixel from a source pixel.
inline float convert_channel(const float* px, int src_nc, int c, int dst_nc) {
  if (src_nc == dst_nc) return px[c];
  if (dst_nc == 1) {  // alpha out
    return src_nc == 4 ? px[3] : (src_nc == 1 ? px[0] : 1.0f);
  }
  if (src_nc == 1) return px[0];  // alpha → every channel
  if (c < 3) return c < src_nc ? px[c] : 0.0f;
  return src_nc == 4 ? px[3] : 1.0f;  // alpha of RGB
}

struct Tap {
  int src;
  double w;
};

// For each destination coordinate d in [d0, d1): the source pixels that
// cover [d/s, (d+1)/s) and their overlap.
std::vector<std::vector<Tap>> taps(int d0, int d1, double s) {
  std::vector<std::vector<Tap>> out(size_t(std::max(0, d1 - d0)));
  for (int d = d0; d < d1; ++d) {
    auto& t = out[size_t(d - d0)];
    if (s >= 1.0) {
      t.push_back({int(std::floor((d + 0.5) / s)), 1.0});
      continue;
    }
    const double a = d / s, b = (d + 1) / s;
    for (int k = int(std::floor(a)); k < int(std::ceil(b)); ++k) {
      const double w = std::min(b, double(k + 1)) - std::max(a, double(k));
      if (w > 1e-12) t.push_back({k, w / (b - a)});
    }
  }
  return out;
}

}  // namespace

std::atomic<int64_t>& copy_ns() {
  static std::atomic<int64_t> ns{0};
  return ns;
}

struct CopyTimer {
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  ~CopyTimer() {
    copy_ns().fetch_add(
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count());
  }
};

void convert_copy_untimed(const celfx::ConstImageView& src, const celfx::ImageView& dst);

void convert_copy(const celfx::ConstImageView& src, const celfx::ImageView& dst) {
  CopyTimer timer;
  convert_copy_untimed(src, dst);
}

void convert_copy_untimed(const celfx::ConstImageView& src, const celfx::ImageView& dst) {
  const Roi r = roi_intersection(src.bounds(), dst.bounds());
  const int snc = src.nchannels(), dnc = dst.nchannels();
  for (int y = r.y1; y < r.y2; ++y) {
    for (int x = r.x1; x < r.x2; ++x) {
      const float* s = src.pixel(x, y);
      float* d = dst.pixel(x, y);
      for (int c = 0; c < dnc; ++c) d[c] = convert_channel(s, snc, c, dnc);
    }
  }
}

void resample_into(const celfx::ConstImageView& src, double sx, double sy, const celfx::ImageView& dst) {
  CopyTimer timer;
  const Roi db = dst.bounds();
  if (sx == 1.0 && sy == 1.0) {
    fill_zero(dst, db);
    convert_copy_untimed(src, dst);
    return;
  }
  const auto tx = taps(db.x1, db.x2, sx);
  const auto ty = taps(db.y1, db.y2, sy);
  const int snc = src.nchannels(), dnc = dst.nchannels();
  const Roi sb = src.bounds();
  std::vector<double> acc(static_cast<size_t>(snc));
  for (int y = db.y1; y < db.y2; ++y) {
    const auto& wy = ty[size_t(y - db.y1)];
    for (int x = db.x1; x < db.x2; ++x) {
      const auto& wx = tx[size_t(x - db.x1)];
      std::fill(acc.begin(), acc.end(), 0.0);
      for (const Tap& a : wy) {
        if (a.src < sb.y1 || a.src >= sb.y2) continue;
        for (const Tap& b : wx) {
          if (b.src < sb.x1 || b.src >= sb.x2) continue;
          const float* s = src.pixel(b.src, a.src);
          const double w = a.w * b.w;
          for (int c = 0; c < snc; ++c) acc[size_t(c)] += w * s[c];
        }
      }
      float px[4] = {0, 0, 0, 0};
      for (int c = 0; c < snc && c < 4; ++c) px[c] = float(acc[size_t(c)]);
      float* d = dst.pixel(x, y);
      for (int c = 0; c < dnc; ++c) d[c] = convert_channel(px, snc, c, dnc);
    }
  }
}

void fill_zero(const celfx::ImageView& dst, const Roi& r0) {
  const Roi r = roi_intersection(r0, dst.bounds());
  for (int y = r.y1; y < r.y2; ++y) {
    std::memset(dst.pixel(r.x1, y), 0, size_t(r.width()) * size_t(dst.nchannels()) * sizeof(float));
  }
}

}  // namespace celfx::host::detail

namespace celfx::host {
int64_t copy_nanoseconds() { return detail::copy_ns().load(); }
}  // namespace celfx::host
