// SPDX-License-Identifier: Apache-2.0
#include "core/matte/matte.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <new>
#include <string>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace celfx {
namespace {

// Scribble classes (internal; the public face is the trimap values).
enum : std::uint8_t { kUnknown = 0, kObject = 1, kBackground = 2 };

// The fixed seed of cv::theRNG() for GrabCut's k-means++ ("celfxmat").
constexpr std::uint64_t kGrabCutSeed = 0x63656c66'786d6174ULL;

// GrabCut's GMMs have 5 components; k-means needs a sample per component.
constexpr int kMinSamples = 5;

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::string size_str(const Roi& r) {
  return std::to_string(r.width()) + "x" + std::to_string(r.height()) + " at (" + std::to_string(r.x1) + "," +
         std::to_string(r.y1) + ")";
}

Status check_thresholds(const char* fn, const ScribbleThresholds& t) {
  const std::string f = fn;
  if (!(t.min_alpha >= 0.0f && t.min_alpha < 1.0f))
    return Status::bad_param(f + ": scribble min_alpha " + num(t.min_alpha) + " is not in [0, 1)");
  if (!(t.min_level > 0.0f && t.min_level <= 1e6f))
    return Status::bad_param(f + ": scribble min_level " + num(t.min_level) + " is not in (0, 1e6]");
  if (!(t.max_ratio >= 0.0f && t.max_ratio < 1.0f))
    return Status::bad_param(f + ": scribble max_ratio " + num(t.max_ratio) + " is not in [0, 1)");
  return Status::ok();
}

Status check_scribbles(const char* fn, ConstImageView s) {
  const std::string f = fn;
  if (!s.valid()) return Status::bad_input(f + ": the scribbles image is empty or invalid");
  if (s.nchannels() != 3 && s.nchannels() != 4)
    return Status::bad_input(f + ": the scribbles have " + std::to_string(s.nchannels()) +
                             " channels; RGB or RGBA expected");
  return Status::ok();
}

std::uint8_t classify(const float* px, int nch, const ScribbleThresholds& t) {
  const float a = nch == 4 ? px[3] : 1.0f;
  if (!(a > t.min_alpha)) return kUnknown;  // also NaN
  const float r = px[0] / a, g = px[1] / a, b = px[2] / a;
  if (r >= t.min_level && g <= t.max_ratio * r && b <= t.max_ratio * r) return kObject;
  if (b >= t.min_level && r <= t.max_ratio * b && g <= t.max_ratio * b) return kBackground;
  return kUnknown;
}

// Linear [0, 1] -> 8-bit sRGB code, rounded to nearest: the code is the number
// of decision levels (linear values of the code midpoints) at or below v.
class SrgbEncoder {
 public:
  SrgbEncoder() {
    for (int k = 0; k < 255; ++k) {
      const double e = (k + 0.5) / 255.0;  // encoded midpoint between codes k and k+1
      const double lin = e <= 0.04045 ? e / 12.92 : std::pow((e + 0.055) / 1.055, 2.4);
      levels_[size_t(k)] = float(lin);
    }
  }
  std::uint8_t operator()(float v) const {
    if (!(v > 0.0f)) return 0;  // also NaN
    return std::uint8_t(std::upper_bound(levels_.begin(), levels_.end(), v) - levels_.begin());
  }

 private:
  std::array<float, 255> levels_{};
};

// Box mean over (2r+1)^2 windows clipped to the w x h plane (each pixel
// divided by its own window's pixel count). Double running sums; serial, so
// the result is fixed.
void box_mean(float* out, const float* in, int w, int h, int r, std::vector<float>& tmp) {
  tmp.resize(size_t(w) * size_t(h));
  std::vector<double> prefix(size_t(w) + 1);
  for (int y = 0; y < h; ++y) {
    const float* row = in + size_t(y) * size_t(w);
    prefix[0] = 0.0;
    for (int x = 0; x < w; ++x) prefix[size_t(x) + 1] = prefix[size_t(x)] + double(row[x]);
    float* t = tmp.data() + size_t(y) * size_t(w);
    for (int x = 0; x < w; ++x) {
      const int a = std::max(x - r, 0), b = std::min(x + r + 1, w);
      t[x] = float((prefix[size_t(b)] - prefix[size_t(a)]) / double(b - a));
    }
  }
  std::vector<double> sum(size_t(w), 0.0);
  // Window rows [y - r, y + r] clipped; start with rows [0, r - 1].
  for (int y = 0; y < std::min(r, h); ++y)
    for (int x = 0; x < w; ++x) sum[size_t(x)] += double(tmp[size_t(y) * size_t(w) + size_t(x)]);
  for (int y = 0; y < h; ++y) {
    const int add = y + r, drop = y - r - 1;
    if (add < h)
      for (int x = 0; x < w; ++x) sum[size_t(x)] += double(tmp[size_t(add) * size_t(w) + size_t(x)]);
    if (drop >= 0)
      for (int x = 0; x < w; ++x) sum[size_t(x)] -= double(tmp[size_t(drop) * size_t(w) + size_t(x)]);
    const double n = double(std::min(y + r + 1, h) - std::max(y - r, 0));
    float* o = out + size_t(y) * size_t(w);
    for (int x = 0; x < w; ++x) o[x] = float(sum[size_t(x)] / n);
  }
}

// Number of nonzero `in` pixels in each (2r+1)^2 window clipped to the plane;
// exact (integer).
std::vector<int> box_count(const std::vector<std::uint8_t>& in, int w, int h, int r) {
  std::vector<int> horiz(size_t(w) * size_t(h)), out(size_t(w) * size_t(h));
  std::vector<int> prefix(size_t(w) + 1);
  for (int y = 0; y < h; ++y) {
    prefix[0] = 0;
    const std::uint8_t* row = in.data() + size_t(y) * size_t(w);
    for (int x = 0; x < w; ++x) prefix[size_t(x) + 1] = prefix[size_t(x)] + (row[x] ? 1 : 0);
    int* hrow = horiz.data() + size_t(y) * size_t(w);
    for (int x = 0; x < w; ++x) hrow[x] = prefix[size_t(std::min(x + r + 1, w))] - prefix[size_t(std::max(x - r, 0))];
  }
  std::vector<int> sum(size_t(w), 0);
  for (int y = 0; y < std::min(r, h); ++y)
    for (int x = 0; x < w; ++x) sum[size_t(x)] += horiz[size_t(y) * size_t(w) + size_t(x)];
  for (int y = 0; y < h; ++y) {
    const int add = y + r, drop = y - r - 1;
    if (add < h)
      for (int x = 0; x < w; ++x) sum[size_t(x)] += horiz[size_t(add) * size_t(w) + size_t(x)];
    if (drop >= 0)
      for (int x = 0; x < w; ++x) sum[size_t(x)] -= horiz[size_t(drop) * size_t(w) + size_t(x)];
    std::copy(sum.begin(), sum.end(), out.begin() + std::ptrdiff_t(y) * w);
  }
  return out;
}

// Guided filter (He, Sun, Tang 2010, colour guide) of the plane p by the
// 3-channel guide g (interleaved), both w x h; result in q.
void guided_filter(float* q, const float* p, const float* g, int w, int h, int r, float eps) {
  const size_t n = size_t(w) * size_t(h);
  // Inputs of the 13 means: I (3), p, I*I (6: rr rg rb gg gb bb), I*p (3).
  std::vector<std::vector<float>> m(13, std::vector<float>(n));
  {
    std::vector<float> src(n), tmp;
    auto mean_of = [&](int k, auto f) {
      for (size_t i = 0; i < n; ++i) src[i] = f(i);
      box_mean(m[size_t(k)].data(), src.data(), w, h, r, tmp);
    };
    const int pairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
    for (int c = 0; c < 3; ++c) mean_of(c, [&](size_t i) { return g[3 * i + size_t(c)]; });
    mean_of(3, [&](size_t i) { return p[i]; });
    for (int k = 0; k < 6; ++k)
      mean_of(4 + k, [&](size_t i) { return g[3 * i + size_t(pairs[k][0])] * g[3 * i + size_t(pairs[k][1])]; });
    for (int c = 0; c < 3; ++c) mean_of(10 + c, [&](size_t i) { return g[3 * i + size_t(c)] * p[i]; });
  }
  // Per window: a = (Sigma + eps U)^-1 cov(I, p), b = mean(p) - a . mean(I).
  // The coefficients overwrite planes 0..3 once they are consumed.
  for (size_t i = 0; i < n; ++i) {
    const double mr = m[0][i], mg = m[1][i], mb = m[2][i], mp = m[3][i];
    const double srr = m[4][i] - mr * mr + eps, srg = m[5][i] - mr * mg, srb = m[6][i] - mr * mb;
    const double sgg = m[7][i] - mg * mg + eps, sgb = m[8][i] - mg * mb, sbb = m[9][i] - mb * mb + eps;
    const double cr = m[10][i] - mr * mp, cg = m[11][i] - mg * mp, cb = m[12][i] - mb * mp;
    // Inverse of the symmetric 3x3 by cofactors.
    const double i00 = sgg * sbb - sgb * sgb, i01 = srb * sgb - srg * sbb, i02 = srg * sgb - srb * sgg;
    const double i11 = srr * sbb - srb * srb, i12 = srg * srb - srr * sgb, i22 = srr * sgg - srg * srg;
    const double det = srr * i00 + srg * i01 + srb * i02;
    double ar = 0.0, ag = 0.0, ab = 0.0;
    if (det > 0.0) {
      ar = (i00 * cr + i01 * cg + i02 * cb) / det;
      ag = (i01 * cr + i11 * cg + i12 * cb) / det;
      ab = (i02 * cr + i12 * cg + i22 * cb) / det;
    }
    m[0][i] = float(ar);
    m[1][i] = float(ag);
    m[2][i] = float(ab);
    m[3][i] = float(mp - ar * mr - ag * mg - ab * mb);
  }
  std::vector<float> tmp;
  for (int k = 0; k < 4; ++k) box_mean(m[size_t(4 + k)].data(), m[size_t(k)].data(), w, h, r, tmp);
  for (size_t i = 0; i < n; ++i)
    q[i] = m[4][i] * g[3 * i] + m[5][i] * g[3 * i + 1] + m[6][i] * g[3 * i + 2] + m[7][i];
}

// Refines the W x H matte p in place; guide8 is the plate's sRGB codes (3 per
// pixel, same layout). Only a crop around the segmentation's edges is
// filtered; every pixel whose (4r+1)^2 neighbourhood is all 0 or all 1 keeps
// its value exactly.
void refine_matte(std::vector<float>& p, const std::vector<std::uint8_t>& guide8, int W, int H, MatteRefine mode,
                  int r, float eps) {
  if (mode == MatteRefine::None || r <= 0) return;
  // Bounding box of the edge pixels: not exactly 0 or 1, or unlike the
  // right or upper neighbour.
  int bx1 = W, by1 = H, bx2 = -1, by2 = -1;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float v = p[size_t(y) * size_t(W) + size_t(x)];
      const bool edge = (v != 0.0f && v != 1.0f) || (x + 1 < W && p[size_t(y) * size_t(W) + size_t(x) + 1] != v) ||
                        (y + 1 < H && p[size_t(y + 1) * size_t(W) + size_t(x)] != v);
      if (edge) {
        bx1 = std::min(bx1, x), by1 = std::min(by1, y);
        bx2 = std::max(bx2, x + 1), by2 = std::max(by2, y + 1);
      }
    }
  if (bx2 < 0) return;  // constant: nothing to refine
  // A pixel whose result can differ from the full-frame filter's sees the crop
  // border within 2r, so lies over 2r from every edge pixel and is restored
  // below.
  const int g = 4 * r + 2;
  const int cx1 = std::max(bx1 - g, 0), cy1 = std::max(by1 - g, 0);
  const int cx2 = std::min(bx2 + g, W), cy2 = std::min(by2 + g, H);
  const int w = cx2 - cx1, h = cy2 - cy1;
  const size_t n = size_t(w) * size_t(h);
  std::vector<float> pc(n), qc(n);
  std::vector<std::uint8_t> above0(n), below1(n);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const float v = p[size_t(y + cy1) * size_t(W) + size_t(x + cx1)];
      pc[size_t(y) * size_t(w) + size_t(x)] = v;
      above0[size_t(y) * size_t(w) + size_t(x)] = v > 0.0f;
      below1[size_t(y) * size_t(w) + size_t(x)] = v < 1.0f;
    }
  if (mode == MatteRefine::Feather) {
    std::vector<float> once(n), tmp;
    box_mean(once.data(), pc.data(), w, h, r, tmp);
    box_mean(qc.data(), once.data(), w, h, r, tmp);
  } else {
    std::vector<float> guide(3 * n);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < 3; ++c)
          guide[3 * (size_t(y) * size_t(w) + size_t(x)) + size_t(c)] =
              float(guide8[3 * (size_t(y + cy1) * size_t(W) + size_t(x + cx1)) + size_t(c)]) / 255.0f;
    guided_filter(qc.data(), pc.data(), guide.data(), w, h, r, eps);
  }
  const std::vector<int> n_above0 = box_count(above0, w, h, 2 * r), n_below1 = box_count(below1, w, h, 2 * r);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = size_t(y) * size_t(w) + size_t(x);
      float v = std::clamp(qc[i], 0.0f, 1.0f);
      if (n_above0[i] == 0) v = 0.0f;
      if (n_below1[i] == 0) v = 1.0f;
      p[size_t(y + cy1) * size_t(W) + size_t(x + cx1)] = v;
    }
}

// Sets cv::theRNG() of this thread to the fixed seed, restores it on exit.
class RngSeedGuard {
 public:
  RngSeedGuard() : rng_(cv::theRNG()), saved_(rng_.state) { rng_.state = kGrabCutSeed; }
  ~RngSeedGuard() { rng_.state = saved_; }
  RngSeedGuard(const RngSeedGuard&) = delete;
  RngSeedGuard& operator=(const RngSeedGuard&) = delete;

 private:
  cv::RNG& rng_;
  std::uint64_t saved_;
};

Status matte_impl(ImageView dst, ConstImageView image, ConstImageView scribbles, const MatteOptions& opt) {
  const char* fn = "matte_from_scribbles";
  const std::string f = fn;
  if (!image.valid()) return Status::bad_input(f + ": the image is empty or invalid");
  if (image.nchannels() != 3 && image.nchannels() != 4)
    return Status::bad_input(f + ": the image has " + std::to_string(image.nchannels()) +
                             " channels; RGB or RGBA expected");
  if (Status s = check_scribbles(fn, scribbles); !s) return s;
  if (scribbles.bounds() != image.bounds())
    return Status::bad_input(f + ": the scribbles are " + size_str(scribbles.bounds()) + " but the image is " +
                             size_str(image.bounds()) + "; paint the scribbles on a layer of the plate's size");
  if (!dst.valid()) return Status::bad_input(f + ": the destination is empty or invalid");
  if (dst.nchannels() != 1)
    return Status::bad_input(f + ": the destination has " + std::to_string(dst.nchannels()) +
                             " channels; the matte has 1");
  if (!dst.bounds().contains(image.bounds()))
    return Status::bad_input(f + ": the destination (" + size_str(dst.bounds()) + ") does not cover the image (" +
                             size_str(image.bounds()) + ")");
  if (Status s = check_thresholds(fn, opt.scribbles); !s) return s;
  if (opt.iterations < 1 || opt.iterations > 50)
    return Status::bad_param(f + ": iterations " + std::to_string(opt.iterations) + " is not in [1, 50]");
  if (opt.refine != MatteRefine::None && opt.refine != MatteRefine::Feather && opt.refine != MatteRefine::Guided)
    return Status::bad_param(f + ": unknown refine mode " + std::to_string(int(opt.refine)));
  if (opt.refine_radius < 0 || opt.refine_radius > 64)
    return Status::bad_param(f + ": refine_radius " + std::to_string(opt.refine_radius) + " is not in [0, 64]");
  if (!(opt.guided_eps > 0.0f && opt.guided_eps <= 1.0f))
    return Status::bad_param(f + ": guided_eps " + num(opt.guided_eps) + " is not in (0, 1]");
  if (opt.max_work_side < 0 || opt.max_work_side > 1000000 || (opt.max_work_side > 0 && opt.max_work_side < 16))
    return Status::bad_param(f + ": max_work_side " + std::to_string(opt.max_work_side) +
                             " is neither 0 nor in [16, 1e6]");

  const Roi& B = image.bounds();
  const int W = B.width(), H = B.height();
  const int longer = std::max(W, H);
  const int fac = (opt.max_work_side > 0 && longer > opt.max_work_side)
                      ? (longer + opt.max_work_side - 1) / opt.max_work_side
                      : 1;
  const int w = (W + fac - 1) / fac, h = (H + fac - 1) / fac;

  // Work-size plate (box average of linear RGB, then sRGB codes) and stroke
  // classes (a block is a stroke where any of its pixels is; the more
  // frequent class wins, object on a tie). Mat row j holds work row j, which
  // counts up from the bottom like the canonical frame: GrabCut's
  // neighbourhood is symmetric, so the orientation does not matter.
  const SrgbEncoder encode;
  cv::Mat img8(h, w, CV_8UC3), mask(h, w, CV_8UC1, cv::Scalar(cv::GC_PR_BGD));
  std::vector<cv::Point> red, all;
  long long n_red = 0, n_blue = 0;
  const int sch = scribbles.nchannels();
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) {
      double sum[3] = {0.0, 0.0, 0.0};
      int n_obj = 0, n_bg = 0, n = 0;
      for (int y = B.y1 + j * fac; y < std::min(B.y1 + (j + 1) * fac, B.y2); ++y)
        for (int x = B.x1 + i * fac; x < std::min(B.x1 + (i + 1) * fac, B.x2); ++x) {
          const float* px = image.pixel(x, y);
          for (int c = 0; c < 3; ++c) sum[c] += std::isfinite(px[c]) ? double(px[c]) : 0.0;
          const std::uint8_t k = classify(scribbles.pixel(x, y), sch, opt.scribbles);
          n_obj += k == kObject;
          n_bg += k == kBackground;
          ++n;
        }
      cv::Vec3b& o = img8.at<cv::Vec3b>(j, i);
      for (int c = 0; c < 3; ++c) o[c] = encode(float(sum[c] / n));
      if (n_obj > 0 && n_obj >= n_bg) {
        mask.at<std::uint8_t>(j, i) = cv::GC_FGD;
        red.emplace_back(i, j);
      } else if (n_bg > 0) {
        mask.at<std::uint8_t>(j, i) = cv::GC_BGD;
      }
      if (opt.bound_by_strokes && (n_obj > 0 || n_bg > 0)) all.emplace_back(i, j);
    }
  n_red = (long long)red.size();
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) n_blue += mask.at<std::uint8_t>(j, i) == cv::GC_BGD;
  const ScribbleThresholds& t = opt.scribbles;
  const std::string rule = "(unpremultiplied dominant channel >= " + num(t.min_level) +
                           ", the others <= " + num(t.max_ratio) + " of it, alpha > " +
                           num(t.min_alpha) + ")";
  if (n_red == 0)
    return Status::bad_input(f + ": the scribbles hold no red (object) stroke " + rule +
                             "; paint the object to extract in red");
  if (n_blue == 0)
    return Status::bad_input(f + ": the scribbles hold no blue (background) stroke " + rule +
                             "; paint some of the background in blue");

  // Probable object inside the red strokes' convex hull (blue stays
  // definite); with the bound, definite background outside all strokes' hull.
  auto hull_mask = [&](const std::vector<cv::Point>& pts) {
    std::vector<cv::Point> hull;
    cv::convexHull(pts, hull);
    cv::Mat hm(h, w, CV_8UC1, cv::Scalar(0));
    cv::fillConvexPoly(hm, hull, cv::Scalar(1), cv::LINE_8);
    return hm;
  };
  {
    const cv::Mat inside_red = hull_mask(red);
    const cv::Mat inside_all = opt.bound_by_strokes ? hull_mask(all) : cv::Mat();
    for (int j = 0; j < h; ++j)
      for (int i = 0; i < w; ++i) {
        std::uint8_t& v = mask.at<std::uint8_t>(j, i);
        if (v != cv::GC_PR_BGD) continue;
        if (inside_red.at<std::uint8_t>(j, i))
          v = cv::GC_PR_FGD;
        else if (opt.bound_by_strokes && !inside_all.at<std::uint8_t>(j, i))
          v = cv::GC_BGD;
      }
  }
  long long n_fg = 0;
  for (int j = 0; j < h; ++j)
    for (int i = 0; i < w; ++i) n_fg += (mask.at<std::uint8_t>(j, i) & 1) != 0;  // GC_FGD, GC_PR_FGD
  const long long n_bg = (long long)w * h - n_fg;
  if (n_fg < kMinSamples || n_bg < kMinSamples)
    return Status::bad_input(f + ": GrabCut needs at least " + std::to_string(kMinSamples) +
                             " object and background pixels, the strokes give " + std::to_string(n_fg) +
                             " object and " + std::to_string(n_bg) + " background" +
                             (fac > 1 ? " (at the reduced work size)" : "") + "; paint longer strokes");

  {
    RngSeedGuard seed;
    cv::Mat bgd_model, fgd_model;
    cv::grabCut(img8, mask, cv::Rect(), bgd_model, fgd_model, opt.iterations, cv::GC_INIT_WITH_MASK);
  }

  // Segmentation at full size (bilinear from the work size when reduced).
  std::vector<float> p(size_t(W) * size_t(H));
  if (fac == 1) {
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        p[size_t(y) * size_t(W) + size_t(x)] = (mask.at<std::uint8_t>(y, x) & 1) ? 1.0f : 0.0f;
  } else {
    auto seg = [&](int j, int i) { return (mask.at<std::uint8_t>(j, i) & 1) ? 1.0f : 0.0f; };
    for (int y = 0; y < H; ++y) {
      const float v = std::clamp((float(y) + 0.5f) / float(fac) - 0.5f, 0.0f, float(h - 1));
      const int j0 = std::min(int(v), h - 1), j1 = std::min(j0 + 1, h - 1);
      const float fy = v - float(j0);
      for (int x = 0; x < W; ++x) {
        const float u = std::clamp((float(x) + 0.5f) / float(fac) - 0.5f, 0.0f, float(w - 1));
        const int i0 = std::min(int(u), w - 1), i1 = std::min(i0 + 1, w - 1);
        const float fx = u - float(i0);
        const float top = seg(j1, i0) + fx * (seg(j1, i1) - seg(j1, i0));
        const float bot = seg(j0, i0) + fx * (seg(j0, i1) - seg(j0, i0));
        p[size_t(y) * size_t(W) + size_t(x)] = bot + fy * (top - bot);
      }
    }
  }

  if (opt.refine != MatteRefine::None && opt.refine_radius > 0) {
    std::vector<std::uint8_t> guide8;
    if (opt.refine == MatteRefine::Guided) {
      guide8.resize(3 * size_t(W) * size_t(H));
      for (int y = 0; y < H; ++y)
        for (int x = 0; x < W; ++x) {
          const float* px = image.pixel(B.x1 + x, B.y1 + y);
          for (int c = 0; c < 3; ++c) guide8[3 * (size_t(y) * size_t(W) + size_t(x)) + size_t(c)] = encode(px[c]);
        }
    }
    refine_matte(p, guide8, W, H, opt.refine, std::max(opt.refine_radius, fac), opt.guided_eps);
  }

  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) dst.pixel(B.x1 + x, B.y1 + y)[0] = p[size_t(y) * size_t(W) + size_t(x)];
  return Status::ok();
}

}  // namespace

Status scribbles_to_trimap(Image& dst, ConstImageView scribbles, const ScribbleThresholds& thresholds) {
  const char* fn = "scribbles_to_trimap";
  if (Status s = check_scribbles(fn, scribbles); !s) return s;
  if (Status s = check_thresholds(fn, thresholds); !s) return s;
  const Roi& b = scribbles.bounds();
  Image out(b, 1);
  const int nch = scribbles.nchannels();
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      const std::uint8_t k = classify(scribbles.pixel(x, y), nch, thresholds);
      out.pixel(x, y)[0] = k == kObject ? kTrimapObject : k == kBackground ? kTrimapBackground : kTrimapUnknown;
    }
  dst = std::move(out);
  return Status::ok();
}

Status matte_from_scribbles(ImageView dst, ConstImageView image, ConstImageView scribbles, const MatteOptions& opt) {
  try {
    return matte_impl(dst, image, scribbles, opt);
  } catch (const cv::Exception& e) {
    return Status::error(std::string("matte_from_scribbles: OpenCV failed: ") + e.what());
  } catch (const std::bad_alloc&) {
    return Status::error("matte_from_scribbles: out of memory for a " + size_str(image.bounds()) + " plate",
                         StatusCode::OutOfMemory);
  }
}

}  // namespace celfx
