// SPDX-License-Identifier: Apache-2.0
// ShadowCaster benchmark, run on demand (cmake --build build --target bench).
//
// In one run, at 1920x1080 and 3840x2160 on 1 and 2 threads, for a small
// character (an ellipse on the lower third) and a large one covering most
// of the frame (the worst case: the shadow then covers most of it too):
//   (a) memcpy of one RGBA float frame        - the memory floor
//   (b) a whole ShadowCaster frame (analysis, simplification, projection,
//       blur, comp) at sigma 2, 10 and 40;
//   (c) the peer: cv::GaussianBlur (automatic kernel size, the call a user
//       would script) at the same sigma over the same one-channel regions
//       ShadowCaster blurs: the alpha it simplifies and the projected matte
//       it blurs (the render's own plan, shadow_caster_plan.h); beside it
//       ShadowCaster's own matte_blur of the same data.
// Prints the median of several runs and the ratios the issue targets:
// frame / memcpy (<= 6 at 4K on 2 threads), cv / frame (>= 10), and
// frame(sigma 40) / frame(sigma 2) (<= 1.2: cost flat in sigma).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "core/shadow/alpha_analysis.h"
#include "core/shadow/matte_blur.h"
#include "core/shadow/shadow_caster.h"
#include "core/shadow/shadow_caster_plan.h"

using namespace celfx;

namespace {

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

// cv::GaussianBlur over one channel of `r` (the character's alpha there).
double cv_blur_ms(int runs, const Image& character, const Roi& r, double sigma) {
  if (r.empty() || sigma <= 0) return 0;
  Image one = alpha_over(character, r);
  cv::Mat src(r.height(), r.width(), CV_32FC1, one.data()), out;
  return median_ms(runs, [&] { cv::GaussianBlur(src, out, cv::Size(0, 0), sigma); });
}

// ShadowCaster's own blur (matte_blur) of the same data, for the blur-to-blur ratio.
double our_blur_ms(int runs, const Image& character, const Roi& r, double sigma, int nthreads) {
  if (r.empty() || sigma <= 0) return 0;
  const Image one = alpha_over(character, r);
  Image out(r, 1);
  return median_ms(runs, [&] { (void)shadow::matte_blur(out.view(), one.cview(), sigma, r, nthreads); });
}

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  std::printf("ShadowCaster benchmark, median of %d runs (ms)\n", runs);
  for (auto [w, h] : {std::pair{1920, 1080}, std::pair{3840, 2160}})
    for (bool large : {false, true}) {
      const Image character = make_character(w, h, large), background = make_background(w, h);
      Image copy(character.bounds(), 4);
      shadow::ShadowCasterInputs in;
      in.character = character.cview();
      in.background = background.cview();
      in.display_window = character.bounds();
      in.analysis = shadow::analyse_alpha(character.cview(), 3);
      for (int nt : {1, 2}) {
        const double t_copy =
            median_ms(runs, [&] { std::memcpy(copy.data(), character.data(), character.npixels_bytes()); });
        cv::setNumThreads(nt);
        std::printf("%dx%d, %s character, %d thread%s: memcpy %.1f\n", w, h, large ? "large" : "small", nt,
                    nt > 1 ? "s" : "", t_copy);
        double t2 = 0;
        for (double sigma : {2.0, 10.0, 40.0}) {
          shadow::ShadowCasterParams p;
          p.simplification_sigma = sigma;
          p.blur_sigma = sigma;
          // The regions the render blurs: the alpha it simplifies, the matte it softens.
          const shadow::detail::FramePlan f = shadow::detail::plan_frame(p, in);
          const shadow::detail::WindowPlan pw = shadow::detail::plan_window(f, p, character.bounds());
          const int ss = f.simplify_support;
          const Roi simplify_in = pw.simplify.empty() ? Roi() : roi_intersection(pw.simplify.expanded(ss), f.alpha);
          const int cv_runs = std::max(1, runs / 2);
          const double t_cv = cv_blur_ms(cv_runs, character, simplify_in, sigma) +
                              cv_blur_ms(cv_runs, character, pw.projected, sigma);
          const double t_ours = our_blur_ms(runs, character, simplify_in, sigma, nt) +
                                our_blur_ms(runs, character, pw.projected, sigma, nt);
          Image s(character.bounds(), 4), c(character.bounds(), 4), k(character.bounds(), 4);
          const double t = median_ms(runs, [&] {
            shadow::ShadowCasterInputs frame = in;
            frame.analysis = shadow::analyse_alpha(character.cview(), 3, shadow::kOpaqueThreshold, nt);
            shadow::ShadowCasterOutputs out{s.view(), c.view(), k.view()};
            Status st = shadow::render_shadow_caster(out, frame, p, character.bounds(), nt);
            if (!st) std::printf("  error: %s\n", st.message().c_str());
          });
          if (sigma == 2.0) t2 = t;
          std::printf("  frame, sigma %4.0f: %7.1f   x memcpy %5.2f   vs sigma 2 %4.2f   cv::GaussianBlur same 1-ch"
                      " regions %7.1f   cv/frame %5.2f   matte_blur same regions %6.1f   cv/matte_blur %5.2f\n",
                      sigma, t, t / t_copy, t / t2, t_cv, t_cv / t, t_ours, t_ours > 0 ? t_cv / t_ours : 0.0);
        }
      }
    }
  return 0;
}
