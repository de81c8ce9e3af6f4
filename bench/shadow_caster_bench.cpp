// SPDX-License-Identifier: Apache-2.0
// ShadowCaster benchmark, run on demand (cmake --build build --target bench).
//
// In one run, at 1920x1080 and 3840x2160 on 1 and 2 threads:
//   (a) memcpy of one RGBA float frame        - the memory floor
//   (b) cv::GaussianBlur of that frame, sigma 10, automatic kernel size
//       (the call a user would script)        - the named peer
//   (c) a whole ShadowCaster frame (analysis, simplification, projection,
//       blur, comp) at sigma 2, 10 and 40.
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
#include "core/shadow/shadow_caster.h"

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

// A character: a soft-edged upright ellipse standing on the lower third.
Image make_character(int w, int h) {
  Image img(Roi(0, 0, w, h), 4);
  const double cx = w * 0.5, cy = h * 0.3, rx = w * 0.06, ry = h * 0.18;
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

}  // namespace

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  std::printf("ShadowCaster benchmark, median of %d runs (ms)\n", runs);
  for (auto [w, h] : {std::pair{1920, 1080}, std::pair{3840, 2160}}) {
    const Image character = make_character(w, h), background = make_background(w, h);
    Image copy(character.bounds(), 4);
    cv::Mat src(h, w, CV_32FC4, const_cast<float*>(character.data())), dst;
    shadow::ShadowCasterInputs in;
    in.character = character.cview();
    in.background = background.cview();
    in.display_window = character.bounds();
    for (int nt : {1, 2}) {
      const double t_copy = median_ms(runs, [&] { std::memcpy(copy.data(), character.data(), character.npixels_bytes()); });
      cv::setNumThreads(nt);
      const double t_cv = median_ms(std::max(1, runs / 2), [&] { cv::GaussianBlur(src, dst, cv::Size(0, 0), 10.0); });
      std::printf("%dx%d, %d thread%s: memcpy %.1f, cv::GaussianBlur(sigma 10) %.1f\n", w, h, nt, nt > 1 ? "s" : "",
                  t_copy, t_cv);
      double t2 = 0;
      for (double sigma : {2.0, 10.0, 40.0}) {
        shadow::ShadowCasterParams p;
        p.simplification_sigma = sigma;
        p.blur_sigma = sigma;
        Image s(character.bounds(), 4), c(character.bounds(), 4), k(character.bounds(), 4);
        const double t = median_ms(runs, [&] {
          shadow::ShadowCasterInputs frame = in;
          frame.analysis = shadow::analyse_alpha(character.cview(), 3, shadow::kOpaqueThreshold, nt);
          shadow::ShadowCasterOutputs out{s.view(), c.view(), k.view()};
          Status st = shadow::render_shadow_caster(out, frame, p, character.bounds(), nt);
          if (!st) std::printf("  error: %s\n", st.message().c_str());
        });
        if (sigma == 2.0) t2 = t;
        std::printf("  ShadowCaster frame, sigma %4.0f: %8.1f   x memcpy %5.2f   cv/frame %5.2f   vs sigma 2 %4.2f\n",
                    sigma, t, t / t_copy, t_cv / t, t / t2);
      }
    }
  }
  return 0;
}
