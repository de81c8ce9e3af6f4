// SPDX-License-Identifier: Apache-2.0
// AutoShade core benchmark, run on demand:
//   cmake --build build --target autoshade_bench && build/bin/autoshade_bench [--quick] [--no-eigen] [flats.png lines.png]
//   (--no-eigen: skip the Eigen CG peer, minutes at 1024^2 on a loaded machine; eq. 4.2 is timed as the best
//   of 3 runs, 2 at 2048^2, and its 2048^2 / 1024^2 ratio is also given in CPU time, steadier under load)
//   build/bin/autoshade_bench --frame [--runs N] [--threads T] [--fidelity F]: the frame only (best of N
//   runs, default 3; T threads only, default 1 and 2; fidelity F, default the node's 20), wall and
//   process CPU time
//   build/bin/autoshade_bench --smoke: every case once on a tiny input (a 48^2 square, the 480x270
//   Morevna head of tests/data), no timing asserted; exits 1 when a timed call fails (ctest
//   bench_smoke.autoshade_bench, so the bench cannot rot)
//
// For a square region of 512^2, 1024^2 and 2048^2 pixels (initial vectors on
// its boundary ring, pointing out, and on a diagonal interior stroke), on 1
// and 2 threads, in one run:
//   (a) eq. 4.2 (core/autoshade/inpaint.h, nested augmented Lagrangian) to a
//       constraint residual of 1e-3, inner solves to 1e-4;
//   (b) eq. 4.1 by our MG-PCG, to a relative residual of 1e-5 (both components);
//   (c) peer of (b): Eigen ConjugateGradient, diagonal preconditioner, on
//       the same eq. 4.1 system (both components), to 1e-5; at 2048^2 its
//       iterations are capped (the time is then a lower bound, flagged
//       "capped"). Eigen has no solver for eq. 4.2's constrained problem, so
//       it is compared with what it solves: "CG/MG 4.1" is the like-for-like
//       ratio; "CG4.1/4.2" says how the node's eq. 4.2 compares with a
//       general-purpose solve of the easier eq. 4.1 (not the same equation);
//   (d) peer: one multigrid Poisson solve (the height's, on the same grid),
//       to 1e-5 from zero.
// Prints times (median of runs), iterations and the ratios the issue
// targets: Eigen CG eq. 4.1 / eq. 4.2 (>= 20 at 1024^2), eq. 4.2 / Poisson (<= 15),
// eq. 4.2 at 2048^2 / 1024^2 (<= 4.5). Then the whole geometry of a
// 1920x1080 frame (flats + lines PNGs; the Morevna head of tests/data by
// default) on 1 and 2 threads.
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

#include "core/autoshade/autoshade.h"
#include "core/autoshade/inpaint.h"
#include "core/autoshade/multigrid.h"
#include "core/autoshade/surface.h"

using namespace celfx;
using namespace celfx::autoshade;

namespace {

double seconds(const std::function<void()>& f, int runs = 1) {
  std::vector<double> t;
  for (int i = 0; i < runs; ++i) {
    const auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

// Wall and process CPU time of f (the CPU time counts every thread; on a
// loaded machine it is the steadier number), the smallest of `runs` runs.
struct Timing {
  double wall = 0, cpu = 0;
};
Timing timed(const std::function<void()>& f, int runs) {
  Timing best{1e30, 1e30};
  for (int i = 0; i < runs; ++i) {
    timespec c0{}, c1{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
    const auto a = std::chrono::steady_clock::now();
    f();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
    const double cpu = double(c1.tv_sec - c0.tv_sec) + 1e-9 * double(c1.tv_nsec - c0.tv_nsec);
    best.wall = std::min(best.wall, wall);
    best.cpu = std::min(best.cpu, cpu);
  }
  return best;
}

InpaintProblem square_problem(int n, float fidelity) {
  InpaintProblem p;
  p.shape = GridShape{n, n};
  p.labels.assign(p.shape.size(), 0);
  p.weight.assign(p.shape.size(), 0.0f);
  p.n1.assign(p.shape.size(), 0.0f);
  p.n2.assign(p.shape.size(), 0.0f);
  const float c = 0.5f * float(n - 1);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const size_t i = p.shape.index(x, y);
      const bool ring = x == 0 || y == 0 || x == n - 1 || y == n - 1;
      const bool stroke = std::abs(x - y) <= 0 && x > n / 4 && x < n / 2;
      if (!ring && !stroke) continue;
      float vx = ring ? float(x) - c : -0.5f, vy = ring ? float(y) - c : 0.5f;
      const float len = std::hypot(vx, vy);
      p.n1[i] = vx / len;
      p.n2[i] = vy / len;
      p.weight[i] = 0.5f * fidelity;
    }
  return p;
}

struct EigenRun {
  double seconds = 0;
  int iterations = 0;
  double error = 0;
  bool capped = false;
};

EigenRun eigen_cg_h1(const InpaintProblem& p, double tol, int max_it) {
  const GridShape s = p.shape;
  using SpMat = Eigen::SparseMatrix<double>;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(s.size() * 5);
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const int i = int(s.index(x, y));
      double d = p.weight[size_t(i)];
      auto link = [&](int nx, int ny) {
        if (!s.contains(nx, ny)) return;
        t.emplace_back(i, int(s.index(nx, ny)), -1.0);
        d += 1.0;
      };
      link(x + 1, y), link(x - 1, y), link(x, y + 1), link(x, y - 1);
      t.emplace_back(i, i, d);
    }
  SpMat a(int(s.size()), int(s.size()));
  a.setFromTriplets(t.begin(), t.end());
  EigenRun run;
  run.seconds = seconds([&] {
    Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::DiagonalPreconditioner<double>> cg;
    cg.setTolerance(tol);
    cg.setMaxIterations(max_it);
    cg.compute(a);
    run.iterations = 0;
    for (int c = 0; c < 2; ++c) {
      Eigen::VectorXd b(int(s.size()));
      for (size_t i = 0; i < s.size(); ++i) b[int(i)] = double(p.weight[i]) * (c == 0 ? p.n1[i] : p.n2[i]);
      Eigen::VectorXd xs = cg.solve(b);
      run.iterations += int(cg.iterations());
      run.error = std::max(run.error, cg.error());
      run.capped = run.capped || cg.iterations() >= max_it;
    }
  });
  return run;
}

bool read_rgba(Image& out, const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return false;
  const OIIO::ImageSpec& spec = in->spec();
  std::vector<float> px(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data())) return false;
  out = Image(Roi(0, 0, spec.width, spec.height), 4);
  for (int y = 0; y < spec.height; ++y)
    for (int x = 0; x < spec.width; ++x) {
      // Files are top-down; the canonical frame is bottom-up.
      const float* s = &px[(size_t(spec.height - 1 - y) * size_t(spec.width) + size_t(x)) * size_t(spec.nchannels)];
      float* d = out.pixel(x, y);
      for (int c = 0; c < 3; ++c) d[c] = s[std::min(c, spec.nchannels - 1)];
      d[3] = spec.nchannels >= 4 ? s[3] : 1.0f;
    }
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, frame_only = false, no_eigen = false, smoke = false;
  int frame_runs = 3;
  // The frame is timed with the node's default fidelity (plugins/AutoShade/
  // schema.cpp: 20; the core's default, used by the square problems, is 4):
  // the frame is the node's work.
  float frame_fidelity = 20.0f;
  std::vector<int> frame_threads{1, 2};
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--quick") == 0)
      quick = true;
    else if (std::strcmp(argv[i], "--smoke") == 0)
      smoke = true;
    else if (std::strcmp(argv[i], "--no-eigen") == 0)
      no_eigen = true;
    else if (std::strcmp(argv[i], "--frame") == 0)
      frame_only = true;
    else if (std::strcmp(argv[i], "--runs") == 0 && i + 1 < argc)
      frame_runs = std::max(1, std::atoi(argv[++i]));
    else if (std::strcmp(argv[i], "--fidelity") == 0 && i + 1 < argc)
      frame_fidelity = float(std::atof(argv[++i]));
    else if (std::strcmp(argv[i], "--threads") == 0 && i + 1 < argc)
      frame_threads = {std::max(1, std::atoi(argv[++i]))};
    else
      files.push_back(argv[i]);
  }
  const std::string head = std::string(CELFX_TEST_DATA) + "/lineart/morevna_saha_head45/";
  if (files.size() != 2 && smoke)
    files = {head + "head45_flats_480x270.png", head + "head45_lines_480x270.png"};
  else if (files.size() != 2)
    files = {head + "head45_flats.png", head + "head45_lines_only.png"};
  if (smoke) frame_runs = 1;
  // A timed call that fails must fail the bench, not be timed.
  int failures = 0;
  auto check = [&](const Status& st, const char* what) {
    if (!st) {
      std::printf("FAIL: %s: %s\n", what, st.message().c_str());
      ++failures;
    }
  };
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const double tol = 1e-5;
  std::vector<int> sizes = smoke ? std::vector<int>{48} : quick ? std::vector<int>{512} : std::vector<int>{512, 1024, 2048};
  if (frame_only) sizes.clear();
  std::printf("AutoShade core bench: square regions, linear solves to relative residual %.0e\n", tol);
  std::printf("%6s %3s | %-24s | %-20s | %-28s | %-18s | %9s %9s %8s\n", "n", "thr", "eq4.2 s (outer/lin it)",
              "eq4.1 MG s (it)", "Eigen CG eq4.1 s (it)", "Poisson MG s (it)", "CG/MG 4.1", "CG4.1/4.2", "4.2/Pois");
  double t42_1024[3] = {0, 0, 0}, cpu42_1024[3] = {0, 0, 0};
  for (int n : sizes) {
    const InpaintProblem p = square_problem(n, AutoShadeGeometryParams{}.fidelity);
    // The Poisson peer: the height's solve for the boundary field.
    std::vector<double> m1(p.shape.size()), m2(p.shape.size());
    for (size_t i = 0; i < p.shape.size(); ++i) {
      const int x = int(i % size_t(n)), y = int(i / size_t(n));
      m1[i] = double(x - n / 2) / n;
      m2[i] = double(y - n / 2) / n * std::cos(0.01 * x);
    }
    EigenRun eig;
    if (!no_eigen && (!quick || n <= 512)) {
      eig = eigen_cg_h1(p, tol, n >= 2048 ? 300 : 100000);
      if (!eig.capped && !(eig.error <= tol)) {
        std::printf("FAIL: Eigen CG stopped at residual %.1e > %.0e\n", eig.error, tol);
        ++failures;
      }
    }
    for (int threads : {1, 2}) {
      InpaintOptions opt;
      InpaintResult r42, r41;
      Status st42, st41;
      const Timing t42t = timed([&] { st42 = inpaint_divergence_free(r42, p, opt, threads); },
                                smoke ? 1 : n <= 1024 ? 3 : 2);
      check(st42, "eq. 4.2 (inpaint_divergence_free)");
      const double t42 = t42t.wall;
      InpaintOptions opt41 = opt;
      opt41.tolerance = tol;
      const double t41 = seconds([&] { st41 = inpaint_h1(r41, p, opt41, threads); });
      check(st41, "eq. 4.1 (inpaint_h1)");
      const Multigrid lap(region_laplacian(p.shape, p.labels));
      std::vector<double> phi;
      SolveReport rp;
      const double tp = seconds(
          [&] {
            phi.clear();
            rp = fit_potential(phi, lap, p.labels, m1, m2, tol, 200, threads);
          },
          smoke ? 1 : 3);
      if (!rp.converged) {
        std::printf("FAIL: the Poisson peer did not converge (%d it, residual %.1e)\n", rp.iterations,
                    rp.relative_residual);
        ++failures;
      }
      if (n == 1024) t42_1024[threads] = t42, cpu42_1024[threads] = t42t.cpu;
      char e42[64], e41[64], eg[64], ep[64];
      std::snprintf(e42, sizeof e42, "%.3f (%d/%d) r=%.1e", t42, r42.iterations, r42.linear_iterations, r42.residual);
      std::snprintf(e41, sizeof e41, "%.3f (%d)", t41, r41.iterations);
      std::snprintf(eg, sizeof eg, "%.2f (%d)%s", eig.seconds, eig.iterations, eig.capped ? " capped" : "");
      std::snprintf(ep, sizeof ep, "%.4f (%d)", tp, rp.iterations);
      std::printf("%6d %3d | %-24s | %-20s | %-28s | %-18s | %9.1f %9.1f %8.1f\n", n, threads, e42, e41, eg, ep,
                  eig.seconds / t41, eig.seconds / t42, t42 / tp);
      if (n == 2048 && t42_1024[threads] > 0)
        std::printf("           eq4.2 2048^2 / 1024^2 on %d thread(s): %.2f (CPU time: %.2f)\n", threads,
                    t42 / t42_1024[threads], t42t.cpu / cpu42_1024[threads]);
    }
  }
  std::printf("(Eigen CG runs on 1 thread: Eigen parallelises CG only with OpenMP, which this build does not use.)\n");

  Image flats, lines;
  if (read_rgba(flats, files[0]) && read_rgba(lines, files[1])) {
    for (int threads : frame_threads) {
      AutoShadeGeometry g;
      AutoShadeGeometryParams params;
      params.fidelity = frame_fidelity;
      params.inspection_images = false;  // as the node asks
      Status st;
      const Timing t =
          timed([&] { st = estimate_surface(g, flats.cview(), lines.cview(), {}, params, threads); }, frame_runs);
      check(st, "the frame (estimate_surface)");
      std::printf("frame %dx%d, fidelity %g, %d thread(s): %.3f s, cpu %.3f s  (%s; %d regions, %d strokes, %d T-junctions, %lld constrained px, "
                  "eq4.2 %d outer / %d linear it, residual %.1e%s, energy %.2f)\n",
                  flats.width(), flats.height(), double(frame_fidelity), threads, t.wall, t.cpu, st ? "ok" : st.message().c_str(), g.stats.regions,
                  g.stats.strokes, g.stats.t_junctions, (long long)g.stats.constrained_pixels, g.stats.iterations,
                  g.stats.linear_iterations, g.stats.residual, g.stats.converged ? " (every region by the rule)" : " (a region at its cap)",
                  g.stats.energy);
    }
  } else {
    std::printf("FAIL: frame: cannot read %s / %s\n", files[0].c_str(), files[1].c_str());
    ++failures;
  }
  return failures ? 1 : 0;
}
