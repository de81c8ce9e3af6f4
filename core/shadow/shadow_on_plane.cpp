// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/shadow_on_plane.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/algo/cpu.h"
#include "core/algo/parallel.h"
#include "core/shadow/bilinear.h"
#include "core/shadow/crossing_map.h"

#if defined(CELFX_AVX2_TARGET)
#include <immintrin.h>
#endif

namespace celfx::shadow {
namespace {

// A crossing map's affine functions restricted to one row: f = c + a x.
struct RowFn {
  double c = 0, a = 0;
  RowFn() = default;
  RowFn(const Affine& f, double y) : c(f.c + f.b * y), a(f.a) {}
  double operator()(double x) const { return c + a * x; }
};

struct RowMap {
  RowFn px, py, pz, w, qx, qy, qw, side;
  RowMap(const CrossingMap& m, double y)
      : px(m.px, y), py(m.py, y), pz(m.pz, y), w(m.w, y), qx(m.qx, y), qy(m.qy, y), qw(m.qw, y), side(m.side, y) {}

  /// Q at x, or false where the crossing does not exist.
  bool crossing(double x, double& qxo, double& qyo) const {
    if (!(w(x) > 0) || !(side(x) >= 0)) return false;
    const double d = qw(x);
    if (!(d > 0)) return false;
    qxo = qx(x) / d;
    qyo = qy(x) / d;
    return std::isfinite(qxo) && std::isfinite(qyo);
  }
};

// |PQ| and |PQ| / |QL| at x where the crossing exists.
bool distances_at(const RowMap& r, const Light& light, double x, double& pq, double& ratio) {
  double qx = 0, qy = 0;
  if (!r.crossing(x, qx, qy)) return false;
  const double w = r.w(x);
  const Vec3 p{r.px(x) / w, r.py(x) / w, r.pz(x) / w};
  const Vec3 q{qx, qy, 0};
  pq = norm(p - q);
  const double ql = light.kind == LightKind::Point ? norm(light.position - q) : light.distance;
  ratio = ql > 0 ? pq / ql : 0.0;
  if (!std::isfinite(pq) || !std::isfinite(ratio)) return false;
  return true;
}

// Pixel index range [i0, i1] on a row whose centres x + 0.5 may satisfy
// `conds`, within [x1, x2), widened by one pixel against rounding (the
// pixels themselves are tested exactly).
bool pixel_range(const std::vector<Affine>& conds, double y, int x1, int x2, int& i0, int& i1) {
  double lo = double(x1) + 0.5, hi = double(x2) - 0.5;
  if (!row_interval(conds, y, lo, hi)) return false;
  i0 = std::max(x1, int(std::ceil(lo - 0.5)) - 1);
  i1 = std::min(x2 - 1, int(std::floor(hi - 0.5)) + 1);
  return i0 <= i1;
}

// Pixel index range [i0, i1] of the pixels of row y (the strip y .. y + 1)
// whose squares may meet the region where `conds` hold, within [x1, x2),
// widened by one pixel against rounding: a shadow thinner than a pixel can
// lie between two rows of pixel centres.
bool strip_range(const std::vector<Affine>& conds, int y, int x1, int x2, int& i0, int& i1) {
  std::vector<Point2> poly = polygon_of(Roi(x1, y, x2, y + 1));
  for (const Affine& f : conds) {
    poly = clip_polygon(poly, f);
    if (poly.empty()) return false;
  }
  double lo = double(x2), hi = double(x1);
  for (const Point2& p : poly) {
    lo = std::min(lo, p.x);
    hi = std::max(hi, p.x);
  }
  if (!(lo <= hi)) return false;
  i0 = std::max(x1, int(std::floor(lo)) - 1);
  i1 = std::min(x2 - 1, int(std::floor(hi)) + 1);
  return i0 <= i1;
}

// Coverage sampling. One sample at the pixel centre reads the caster at one
// point; where the map to the caster shrinks it (a light near the vertical
// squeezes a tall caster into a shadow a pixel or less deep), that point
// misses most of what the pixel covers, so a thin shadow vanishes or
// aliases. Where a display pixel spans more than kSupersampleAbove caster
// pixels along a display axis, the pixel takes the mean of a grid of
// samples one caster pixel apart along it (the bilinear taps fill between:
// the mean of the alpha over the pixel's footprint, i.e. the matte's
// coverage of the pixel), at most kMaxSamplesPerAxis per axis and
// kMaxSamplesPerPixel in all. Elsewhere one centre sample as before, with
// the same bits. Such pixels are few (a footprint of n caster pixels means
// n times fewer display pixels reach the caster), so the cost stays that of
// about one sample per caster pixel.
constexpr double kSupersampleAbove = 4.0;
constexpr int kMaxSamplesPerAxis = 256;
constexpr int kMaxSamplesPerPixel = 4096;

int samples_for(double caster_pixels_per_pixel) {
  if (!(caster_pixels_per_pixel > kSupersampleAbove)) return 1;
  return int(std::min<double>(kMaxSamplesPerAxis, std::ceil(caster_pixels_per_pixel)));
}

// The sample grid of the pixel at (x, y): how many samples along x and y,
// from how fast Q moves per display pixel at its centre (the map's Jacobian).
void sample_grid(const CrossingMap& m, double cx, double cy, int& nx, int& ny) {
  nx = ny = 1;
  const double qw = m.qw(cx, cy);
  if (!(qw > 0)) return;
  const double qx = m.qx(cx, cy) / qw, qy = m.qy(cx, cy) / qw;
  // d(q / qw) = (dq - (q / qw) dqw) / qw for each display axis.
  const double dxx = (m.qx.a - qx * m.qw.a) / qw, dyx = (m.qy.a - qy * m.qw.a) / qw;
  const double dxy = (m.qx.b - qx * m.qw.b) / qw, dyy = (m.qy.b - qy * m.qw.b) / qw;
  nx = samples_for(std::max(std::abs(dxx), std::abs(dyx)));
  ny = samples_for(std::max(std::abs(dxy), std::abs(dyy)));
  while (nx * ny > kMaxSamplesPerPixel) {
    nx = (nx + 1) / 2;
    ny = (ny + 1) / 2;
  }
}

// Whether some pixel centre of row cy in [x0, x1] may need more than one
// sample (sample_grid), from a bound over the whole run: along a row the
// Jacobian's entries are N / qw^2 with N constant or affine in x and qw
// affine and positive, so |N| is largest and qw smallest at an end. False
// only where every pixel takes the one centre sample (with a margin for
// rounding), so the cheap loop then gives the same bits.
bool row_may_shrink(const CrossingMap& m, double cy, double x0, double x1) {
  const RowFn qx(m.qx, cy), qy(m.qy, cy), qw(m.qw, cy);
  const double w0 = qw(x0), w1 = qw(x1);
  if (!(w0 > 0) || !(w1 > 0)) return true;
  // Numerators of d(q / qw) / dx (constant on the row) and / dy (affine).
  const double nxx = m.qx.a * qw.c - qx.c * m.qw.a, nyx = m.qy.a * qw.c - qy.c * m.qw.a;
  auto ny = [&](const RowFn& q, const Affine& f, double x) { return f.b * qw(x) - q(x) * m.qw.b; };
  const double n = std::max({std::abs(nxx), std::abs(nyx), std::abs(ny(qx, m.qx, x0)), std::abs(ny(qx, m.qx, x1)),
                             std::abs(ny(qy, m.qy, x0)), std::abs(ny(qy, m.qy, x1))});
  constexpr double kMargin = 1 - 1e-9;
  return !(n <= kSupersampleAbove * kMargin * std::min(w0, w1) * std::min(w0, w1));
}

// The light's contribution to the pixel at (x, y): the alpha at Q of its
// centre, or the mean over its sample grid.
float coverage(const CrossingMap& m, const RowMap& centre_row, const BilinearSampler& alpha, int x, int y) {
  const double cx = x + 0.5, cy = y + 0.5;
  int nx = 1, ny = 1;
  sample_grid(m, cx, cy, nx, ny);
  double qx = 0, qy = 0;
  if (nx == 1 && ny == 1) return centre_row.crossing(cx, qx, qy) ? alpha.at(qx, qy) : 0.0f;
  float sum = 0;
  for (int j = 0; j < ny; ++j) {
    const RowMap row(m, y + (j + 0.5) / ny);
    for (int i = 0; i < nx; ++i)
      if (row.crossing(x + (i + 0.5) / nx, qx, qy)) sum += alpha.at(qx, qy);
  }
  return sum / float(nx * ny);
}

// One centre sample per pixel of a row, where the map shrinks nothing
// (row_may_shrink false): vals[x - i0] for x in [i0, i1] is the alpha at Q
// of the centre x + 0.5, or 0 where there is no crossing (adding that 0 to
// a sum of non-negative samples leaves its bits as they were).
void centre_samples_plain(const RowMap& r, const BilinearSampler& alpha, int i0, int i1, float* vals) {
  for (int x = i0; x <= i1; ++x) {
    double qx = 0, qy = 0;
    vals[x - i0] = r.crossing(x + 0.5, qx, qy) ? alpha.at(qx, qy) : 0.0f;
  }
}

#if defined(CELFX_AVX2_TARGET)
// centre_samples_plain four pixels at a time: the crossing and the
// sampler's point (RowMap::crossing, BilinearSampler::at: the same double
// operations in the same order, one lane each, the divisions and floors
// exact in either) computed in AVX2 registers, then each lane's taps mixed
// by BilinearSampler::blend, the scalar code itself. The projection was
// the largest stage of a large character's frame at 4K (issue 20's
// profile: 26-38%), its scalar divisions and floors the bulk of it. A lane
// whose Q is not finite fails the sampler's range test, as it fails
// crossing()'s finiteness test, so both read 0 there.
// f(x) for four x, as RowFn computes it: f.c + f.a * x.
__attribute__((target("avx2"))) inline __m256d at(const RowFn& f, __m256d x) {
  return _mm256_add_pd(_mm256_set1_pd(f.c), _mm256_mul_pd(_mm256_set1_pd(f.a), x));
}

__attribute__((target("avx2"))) void centre_samples_avx2(const RowMap& r, const BilinearSampler& alpha, int i0,
                                                         int i1, float* vals) {
  const Roi& b = alpha.bounds();
  const __m256d half = _mm256_set1_pd(0.5), zero = _mm256_setzero_pd(), minus_one = _mm256_set1_pd(-1.0);
  const __m256d bx = _mm256_set1_pd(double(b.x1)), by = _mm256_set1_pd(double(b.y1));
  const __m256d bw = _mm256_set1_pd(double(b.width())), bh = _mm256_set1_pd(double(b.height()));
  const __m128i lanes = _mm_setr_epi32(0, 1, 2, 3);
  int x = i0;
  for (; x + 3 <= i1; x += 4) {
    const __m256d cx = _mm256_add_pd(_mm256_cvtepi32_pd(_mm_add_epi32(_mm_set1_epi32(x), lanes)), half);
    const __m256d w = at(r.w, cx), side = at(r.side, cx), d = at(r.qw, cx);
    __m256d ok = _mm256_and_pd(_mm256_cmp_pd(w, zero, _CMP_GT_OQ), _mm256_cmp_pd(side, zero, _CMP_GE_OQ));
    ok = _mm256_and_pd(ok, _mm256_cmp_pd(d, zero, _CMP_GT_OQ));
    const __m256d qx = _mm256_div_pd(at(r.qx, cx), d), qy = _mm256_div_pd(at(r.qy, cx), d);
    const __m256d u = _mm256_sub_pd(_mm256_sub_pd(qx, half), bx), v = _mm256_sub_pd(_mm256_sub_pd(qy, half), by);
    ok = _mm256_and_pd(ok, _mm256_and_pd(_mm256_cmp_pd(u, minus_one, _CMP_GT_OQ),
                                         _mm256_cmp_pd(v, minus_one, _CMP_GT_OQ)));
    ok = _mm256_and_pd(ok, _mm256_and_pd(_mm256_cmp_pd(u, bw, _CMP_LT_OQ), _mm256_cmp_pd(v, bh, _CMP_LT_OQ)));
    const int mask = _mm256_movemask_pd(ok);
    if (!mask) {
      _mm_storeu_ps(vals + (x - i0), _mm_setzero_ps());
      continue;
    }
    const __m256d fu = _mm256_floor_pd(u), fv = _mm256_floor_pd(v);
    alignas(16) int ii[4], jj[4];
    alignas(16) float ax[4], ay[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(ii), _mm256_cvttpd_epi32(fu));
    _mm_store_si128(reinterpret_cast<__m128i*>(jj), _mm256_cvttpd_epi32(fv));
    _mm_store_ps(ax, _mm256_cvtpd_ps(_mm256_sub_pd(u, fu)));
    _mm_store_ps(ay, _mm256_cvtpd_ps(_mm256_sub_pd(v, fv)));
    for (int l = 0; l < 4; ++l) vals[x - i0 + l] = (mask >> l) & 1 ? alpha.blend(ii[l], jj[l], ax[l], ay[l]) : 0.0f;
  }
  if (x <= i1) centre_samples_plain(r, alpha, x, i1, vals + (x - i0));
}
#endif

void centre_samples(const RowMap& r, const BilinearSampler& alpha, int i0, int i1, float* vals) {
#if defined(CELFX_AVX2_TARGET)
  if (cpu_has_avx2()) return centre_samples_avx2(r, alpha, i0, i1, vals);
#endif
  centre_samples_plain(r, alpha, i0, i1, vals);
}

Status run(ImageView dst, ImageView distances, ConstImageView caster_alpha, const Scene& scene, Roi roi,
           int nthreads) {
  const char* fn = "shadow_on_plane";
  if (!dst.valid()) return Status::bad_input(std::string(fn) + ": invalid destination image");
  if (dst.nchannels() != 1)
    return Status::bad_input(std::string(fn) + ": the destination has " + std::to_string(dst.nchannels()) +
                             " channels, a matte has 1");
  if (roi.empty()) roi = dst.bounds();
  if (!dst.bounds().contains(roi)) return Status::bad_input(std::string(fn) + ": roi outside the destination");
  const bool want_dist = distances.valid();
  if (want_dist && (distances.nchannels() != 2 || !distances.bounds().contains(roi)))
    return Status::bad_input(std::string(fn) + ": distances must have 2 channels and hold roi");
  if (!std::isfinite(scene.camera.fov_deg) || !std::isfinite(scene.camera.elevation_deg))
    return Status::bad_param(std::string(fn) + ": camera field of view and elevation must be finite");

  const BilinearSampler alpha(caster_alpha, caster_alpha.valid() ? caster_alpha.nchannels() - 1 : 0);
  const auto maps = scene_crossing_maps(scene, double(alpha.bounds().height()));
  const size_t nlights = scene.lights.size();
  const float inv_lights = nlights ? 1.0f / float(nlights) : 0.0f;
  // Q must fall within one pixel of the alpha's bounds to read anything.
  const Roi box = alpha.bounds().empty() ? Roi() : alpha.bounds().expanded(1);
  std::vector<std::vector<std::vector<Affine>>> sample_conds(maps.size()), valid_conds(maps.size());
  for (size_t k = 0; k < maps.size(); ++k)
    for (const CrossingMap& m : maps[k]) {
      sample_conds[k].push_back(crossing_conditions(m, box));
      valid_conds[k].push_back(crossing_conditions(m, Roi()));
    }

  parallel_for(roi.y1, roi.y2, nthreads, [&](int ya, int yb) {
    const int width = roi.width();
    std::vector<unsigned> recv(size_t(width), 0);
    std::vector<float> acc(static_cast<size_t>(width));
    std::vector<float> vals(static_cast<size_t>(width));
    std::vector<double> dsum(want_dist ? size_t(width) * 2 : 0);
    std::vector<unsigned> dcount(want_dist ? size_t(width) : 0);
    for (int y = ya; y < yb; ++y) {
      const double cy = y + 0.5;
      // The receiving surface of each pixel: the first object covering it.
      bool objects = false;
      if (!scene.objects.empty())
        for (int i = 0; i < width; ++i) {
          unsigned r = 0;
          for (size_t o = 0; o < scene.objects.size() && !r; ++o) {
            const ObjectPlane& op = scene.objects[o];
            if (op.matte.valid() && op.matte.sample(roi.x1 + i, y, op.channel) > 0.5f) r = unsigned(o + 1);
          }
          recv[size_t(i)] = r;
          objects = objects || r;
        }
      std::fill(acc.begin(), acc.end(), 0.0f);
      if (want_dist) {
        std::fill(dsum.begin(), dsum.end(), 0.0);
        std::fill(dcount.begin(), dcount.end(), 0u);
      }
      for (size_t k = 0; k < maps.size(); ++k) {
        if (k > 0 && !objects) break;
        for (size_t l = 0; l < nlights; ++l) {
          const CrossingMap& m = maps[k][l];
          if (!m.active) continue;
          const RowMap rm(m, cy);
          int i0 = 0, i1 = -1;
          if (!box.empty() && strip_range(sample_conds[k][l], y, roi.x1, roi.x2, i0, i1)) {
            if (row_may_shrink(m, cy, i0 + 0.5, i1 + 0.5)) {
              for (int x = i0; x <= i1; ++x) {
                const size_t i = size_t(x - roi.x1);
                if (recv[i] == k) acc[i] += coverage(m, rm, alpha, x, y);
              }
            } else {
              centre_samples(rm, alpha, i0, i1, vals.data());
              for (int x = i0; x <= i1; ++x) {
                const size_t i = size_t(x - roi.x1);
                if (recv[i] == k) acc[i] += vals[size_t(x - i0)];
              }
            }
          }
          if (want_dist && pixel_range(valid_conds[k][l], cy, roi.x1, roi.x2, i0, i1))
            for (int x = i0; x <= i1; ++x) {
              const size_t i = size_t(x - roi.x1);
              double pq = 0, ratio = 0;
              if (recv[i] != k || !distances_at(rm, m.light, x + 0.5, pq, ratio)) continue;
              dsum[2 * i] += pq;
              dsum[2 * i + 1] += ratio;
              ++dcount[i];
            }
        }
      }
      float* d = dst.pixel(roi.x1, y);
      for (int i = 0; i < width; ++i) d[i] = std::min(1.0f, acc[size_t(i)] * inv_lights);
      if (want_dist) {
        float* dd = distances.pixel(roi.x1, y);
        for (size_t i = 0; i < size_t(width); ++i) {
          const double n = dcount[i] ? double(dcount[i]) : 1.0;
          dd[2 * i] = float(dsum[2 * i] / n);
          dd[2 * i + 1] = float(dsum[2 * i + 1] / n);
        }
      }
    }
  });
  return Status::ok();
}

}  // namespace

Status shadow_on_plane(ImageView dst, ConstImageView caster_alpha, const Scene& scene, Roi roi, int nthreads) {
  return run(dst, ImageView(), caster_alpha, scene, roi, nthreads);
}

Status shadow_on_plane(ImageView dst, ImageView distances, ConstImageView caster_alpha, const Scene& scene,
                       Roi roi, int nthreads) {
  if (!distances.valid()) return Status::bad_input("shadow_on_plane: invalid distances image");
  return run(dst, distances, caster_alpha, scene, roi, nthreads);
}

}  // namespace celfx::shadow
