// SPDX-License-Identifier: Apache-2.0
// ShadowCaster benchmark, run on demand (cmake --build build --target bench):
//   shadow_caster_bench [RUNS]    timings, median of RUNS (default 5)
//   shadow_caster_bench --smoke   every case once on a tiny frame, results
//                                 checked, no timing (ctest bench_smoke.*)
//
// In one run, at 1920x1080 and 3840x2160 on 1 and 2 threads, for a small
// character (an ellipse on the lower third) and a large one covering most
// of the frame (the worst case: the shadow then covers most of it too):
//   (a) memcpy of one RGBA float frame        - the memory floor
//   (b) a whole ShadowCaster frame (analysis, simplification, projection,
//       blur, comp) at sigma 2, 10 and 40 (light at 45 degrees), and the
//       grazing light (elevation 10 degrees, sigma 10: a shadow several times
//       the character's height, coverage sampling at work);
//   (c) ShadowCaster's own matte_blur over the same one-channel regions the
//       render blurs (the alpha it simplifies and the projected matte it
//       softens: the render's own plan, shadow_caster_plan.h) against the
//       fastest OpenCV call for that blur, named on each line:
//       cv::GaussianBlur (automatic kernel size, the call a user would
//       script) at sigma 2 and 10; at sigma 40, where GaussianBlur's direct
//       kernel has over 300 taps, three cv::blur box filters (running sums,
//       cost flat in sigma; OpenCV 4.6 has no stackBlur) whose widths give
//       the variance sigma^2 (Wells 1986) - the way to get that blur fast
//       from OpenCV.
// The scene is the same shot at both sizes: the light's distance and the
// overhead spread, pixel-valued, are the node's defaults at 1080p and scale
// with the frame's height (at 4K the default 3000 px would put the light
// twice as close relative to the character, another shot whose shadow runs
// out to the region's limit); the sigmas are as printed.
// Prints the ratios issue 20 targets: frame / memcpy (<= 6 at 4K on 2
// threads), frame(sigma 40) / frame(sigma 2) (<= 1.2), and the blur ratio
// peer / matte_blur (>= 1 at sigma 2, >= 5 at sigma 10).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/shadow/alpha_analysis.h"
#include "core/shadow/matte_blur.h"
#include "core/shadow/shadow_caster.h"
#include "core/shadow/shadow_caster_plan.h"

using namespace celfx;

namespace {

// Set by any timed call that failed: the run then exits non-zero.
bool g_failed = false;

void check(bool ok, const std::string& what) {
  if (ok) return;
  std::printf("  FAILED: %s\n", what.c_str());
  g_failed = true;
}

double median_ms(int runs, const std::function<void()>& f) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    const auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// A character: a soft-edged upright ellipse, small (standing on the lower
// third) or large (covering most of the frame).
Image make_character(int w, int h, bool large) {
  Image img(Roi(0, 0, w, h), 4);
  const double cx = w * 0.5, cy = large ? h * 0.5 : h * 0.3, rx = large ? w * 0.45 : w * 0.06,
               ry = large ? h * 0.48 : h * 0.18;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double d = std::hypot((x - cx) / rx, (y - cy) / ry);
      const float a = float(std::clamp((1.0 - d) * 20.0, 0.0, 1.0));
      float* p = img.pixel(x, y);
      p[0] = 0.6f * a, p[1] = 0.3f * a, p[2] = 0.2f * a, p[3] = a;
    }
  return img;
}

Image make_background(int w, int h) {
  Image img(Roi(0, 0, w, h), 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = img.pixel(x, y);
      p[0] = 0.2f + 0.5f * float(y) / float(h), p[1] = 0.5f, p[2] = 0.3f + 0.3f * float(x) / float(w), p[3] = 1;
    }
  return img;
}

// The character's alpha over `r`, one channel (0 outside the character).
Image alpha_over(const Image& character, const Roi& r) {
  Image one(r, 1);
  for (int y = r.y1; y < r.y2; ++y)
    for (int x = r.x1; x < r.x2; ++x)
      one.pixel(x, y)[0] = character.bounds().contains(x, y) ? character.pixel(x, y)[3] : 0.0f;
  return one;
}

// Whether `m` holds finite values in [0, 1] with a sum of at least `min_mass`.
bool valid_matte(const cv::Mat& m, double min_mass) {
  double lo = 0, hi = 0;
  cv::minMaxLoc(m, &lo, &hi);
  return cv::checkRange(m) && lo >= -1e-4 && hi <= 1 + 1e-4 && cv::sum(m)[0] >= min_mass;
}

// Three box widths (odd) whose cascade has variance sigma^2 as nearly as
// odd integers allow: m of width wl, the rest wl + 2 (Wells 1986).
std::vector<int> box_widths(double sigma) {
  constexpr int n = 3;
  const double ideal = std::sqrt(12 * sigma * sigma / n + 1);
  int wl = int(std::floor(ideal));
  if (wl % 2 == 0) --wl;
  const int m = int(std::lround((12 * sigma * sigma - n * wl * wl - 4 * n * wl - 3 * n) / (-4.0 * wl - 4)));
  std::vector<int> w;
  for (int i = 0; i < n; ++i) w.push_back(i < m ? wl : wl + 2);
  return w;
}

// The OpenCV peer for one sigma: its label and the call.
struct Peer {
  const char* label;
  std::function<void(const cv::Mat&, cv::Mat&)> blur;
};
Peer opencv_peer(double sigma) {
  if (sigma <= 10)
    return {"cv::GaussianBlur", [sigma](const cv::Mat& src, cv::Mat& out) {
              cv::GaussianBlur(src, out, cv::Size(0, 0), sigma);
            }};
  const std::vector<int> w = box_widths(sigma);
  return {"cv::blur x3 box", [w](const cv::Mat& src, cv::Mat& out) {
            cv::Mat a, b;
            cv::blur(src, a, cv::Size(w[0], w[0]), cv::Point(-1, -1), cv::BORDER_CONSTANT);
            cv::blur(a, b, cv::Size(w[1], w[1]), cv::Point(-1, -1), cv::BORDER_CONSTANT);
            cv::blur(b, out, cv::Size(w[2], w[2]), cv::Point(-1, -1), cv::BORDER_CONSTANT);
          }};
}

// The peer over one channel of `r` (the character's alpha there), checked.
double peer_ms(int runs, const Peer& peer, const Image& character, const Roi& r, double sigma) {
  if (r.empty() || sigma <= 0) return 0;
  Image one = alpha_over(character, r);
  cv::Mat src(r.height(), r.width(), CV_32FC1, one.data()), out;
  const double t = median_ms(runs, [&] { peer.blur(src, out); });
  check(out.size() == src.size() && valid_matte(out, 0), std::string(peer.label) + " result");
  return t;
}

// ShadowCaster's own blur (matte_blur) of the same data, checked.
double matte_blur_ms(int runs, const Image& character, const Roi& r, double sigma, int nthreads) {
  if (r.empty() || sigma <= 0) return 0;
  const Image one = alpha_over(character, r);
  Image out(r, 1);
  Status st;
  const double t = median_ms(runs, [&] {
    st = shadow::matte_blur(out.view(), one.cview(), sigma, r, nthreads);
    check(bool(st), "matte_blur: " + st.message());
  });
  const cv::Mat m(r.height(), r.width(), CV_32FC1, out.data());
  check(valid_matte(m, 0), "matte_blur result");
  return t;
}

// The shadow layer holds a shadow (alpha in [0, 1], some mass) and the comp
// is finite, opaque where the plate is.
void check_layers(const Image& shadow, const Image& comp) {
  double mass = 0;
  bool ok = true;
  const size_t n = size_t(shadow.bounds().npixels());
  for (size_t i = 0; i < n; ++i) {
    const float a = shadow.data()[4 * i + 3], ca = comp.data()[4 * i + 3];
    ok = ok && a >= 0 && a <= 1 && std::isfinite(comp.data()[4 * i]) && std::abs(ca - 1) < 1e-4;
    mass += a;
  }
  check(ok && mass > 1, "ShadowCaster layers (shadow alpha in [0, 1] with some mass, comp opaque)");
}

struct Case {
  const char* name;
  double elevation_deg;
  double sigma;
};

}  // namespace

int main(int argc, char** argv) {
  const bool smoke = argc > 1 && std::string(argv[1]) == "--smoke";
  const int runs = smoke ? 1 : argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  using Size = std::pair<int, int>;
  const std::vector<Size> sizes = smoke ? std::vector<Size>{{192, 108}} : std::vector<Size>{{1920, 1080}, {3840, 2160}};
  const Case cases[] = {{"frame", 45, 2}, {"frame", 45, 10}, {"frame", 45, 40}, {"grazing light, elevation 10", 10, 10}};
  std::printf("ShadowCaster benchmark, %s\n", smoke ? "smoke run (192x108, once, no timing)" : "median ms");
  if (!smoke) std::printf("median of %d runs (ms)\n", runs);
  for (auto [w, h] : sizes)
    for (bool large : {false, true}) {
      const Image character = make_character(w, h, large), background = make_background(w, h);
      Image copy(character.bounds(), 4);
      shadow::ShadowCasterInputs in;
      in.character = character.cview();
      in.background = background.cview();
      in.display_window = character.bounds();
      in.analysis = shadow::analyse_alpha(character.cview(), 3);
      // The same shot at every size: pixel-valued scene defaults are 1080p's.
      const double shot = double(h) / 1080.0;
      for (int nt : {1, 2}) {
        const double t_copy =
            median_ms(runs, [&] { std::memcpy(copy.data(), character.data(), character.npixels_bytes()); });
        cv::setNumThreads(nt);
        std::printf("%dx%d, %s character, %d thread%s", w, h, large ? "large" : "small", nt, nt > 1 ? "s" : "");
        if (smoke) std::printf("\n");
        else std::printf(": memcpy %.1f\n", t_copy);
        double t2 = 0;
        for (const Case& c : cases) {
          shadow::ShadowCasterParams p;
          p.light.elevation_deg = c.elevation_deg;
          p.light.distance *= shot;
          p.overhead.spread *= shot;
          p.simplification_sigma = c.sigma;
          p.blur_sigma = c.sigma;
          // The regions the render blurs: the alpha it simplifies, the matte it softens.
          const shadow::detail::FramePlan f = shadow::detail::plan_frame(p, in);
          const shadow::detail::WindowPlan pw = shadow::detail::plan_window(f, p, character.bounds());
          const int ss = f.simplify_support;
          const Roi simplify_in = pw.simplify.empty() ? Roi() : roi_intersection(pw.simplify.expanded(ss), f.alpha);
          const Peer peer = opencv_peer(c.sigma);
          const int cv_runs = std::max(1, runs / 2);
          const double t_cv = peer_ms(cv_runs, peer, character, simplify_in, c.sigma) +
                              peer_ms(cv_runs, peer, character, pw.projected, c.sigma);
          const double t_ours = matte_blur_ms(runs, character, simplify_in, c.sigma, nt) +
                                matte_blur_ms(runs, character, pw.projected, c.sigma, nt);
          Image s(character.bounds(), 4), ch(character.bounds(), 4), k(character.bounds(), 4);
          const double t = median_ms(runs, [&] {
            shadow::ShadowCasterInputs frame = in;
            frame.analysis = shadow::analyse_alpha(character.cview(), 3, shadow::kOpaqueThreshold, nt);
            shadow::ShadowCasterOutputs out{s.view(), ch.view(), k.view()};
            const Status st = shadow::render_shadow_caster(out, frame, p, character.bounds(), nt);
            check(bool(st), std::string("render_shadow_caster: ") + st.message());
          });
          check_layers(s, k);
          if (smoke) {
            std::printf("  %s, sigma %g: ok\n", c.name, c.sigma);
            continue;
          }
          if (c.sigma == 2.0 && c.elevation_deg == 45) t2 = t;
          std::printf("  %s, sigma %4.0f: %7.1f   x memcpy %5.2f   vs sigma 2 %4.2f   matte_blur same 1-ch regions"
                      " %6.1f   %s %7.1f   peer/matte_blur %6.2f\n",
                      c.name, c.sigma, t, t / t_copy, t / t2, t_ours, peer.label, t_cv,
                      t_ours > 0 ? t_cv / t_ours : 0.0);
        }
      }
    }
  if (g_failed) std::printf("some timed call failed (above)\n");
  return g_failed ? 1 : 0;
}
