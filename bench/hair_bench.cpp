// SPDX-License-Identifier: Apache-2.0
// HairInbetween core benchmark, run on demand
// (cmake --build build --target hair_bench && build/bin/hair_bench).
//
//   (a) forward dynamics of a chain of 5, 20 and 50 links: kinematics plus
//       the articulated-body algorithm, beside kinematics plus the dense
//       route (CRBA mass matrix, RNEA bias, Eigen LDLT) of the same chain;
//   (b) one full simulator step (springs, limits, wind, ABA, integration);
//   (c) ARAP on a ~2,000-vertex lock mesh: one frame's solve with the
//       factorisation made once, beside building (factorising) it again
//       every frame;
//   (d) a whole key interval (6 links, 24 frames at 24 fps, wind).
// Prints the median of several runs and the ratios the issue targets:
// ABA <= 1 us per step at 20 links, dense / ABA >= 5 at 50 links.
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <vector>

#include "core/deform/arap.h"
#include "core/hair/interval.h"
#include "core/linkage/linkage.h"

using namespace celfx;
using Vec2 = Eigen::Vector2d;

namespace {

volatile double g_sink = 0;

// This thread's CPU time in ns: on a machine shared with other work the
// wall clock would count the time the thread waited for a core.
double thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e9 + double(t.tv_nsec);
}

// Median over `runs` of the CPU time of `reps` calls, per call, in ns.
double median_ns(int runs, int reps, const std::function<void()>& f) {
  std::vector<double> t;
  for (int r = 0; r < runs; ++r) {
    const double a = thread_cpu_ns();
    for (int i = 0; i < reps; ++i) f();
    t.push_back((thread_cpu_ns() - a) / reps);
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

struct ChainCase {
  linkage::SerialChain chain;
  Eigen::VectorXd q, qd, tau;
  linkage::BaseMotion base;
};

ChainCase chain_case(int n) {
  std::mt19937 rng(static_cast<uint32_t>(n));
  std::uniform_real_distribution<double> u(-1, 1);
  ChainCase c;
  (void)linkage::make_cylinder_chain(c.chain, std::vector<double>(size_t(n), 12.0), 2.0, 1.0);
  c.q.resize(n);
  c.qd.resize(n);
  c.tau.resize(n);
  for (int i = 0; i < n; ++i) {
    c.q(i) = 0.3 * u(rng);
    c.qd(i) = u(rng);
    c.tau(i) = 1e4 * u(rng);
  }
  c.base = linkage::base_motion(linkage::BaseState{}, Vec2(0, -980));
  return c;
}

}  // namespace

int main() {
  std::printf("HairInbetween core benchmark (median of 7 runs, thread CPU time)\n\n");
  std::printf("(a) forward dynamics per step: kinematics (shared), ABA alone, kinematics + ABA,\n");
  std::printf("    kinematics + dense (CRBA + RNEA + LDLT)\n");
  std::printf("%6s %10s %10s %12s %12s %10s\n", "links", "kin ns", "ABA ns", "kin+ABA ns", "kin+dense ns",
              "dense/ABA");
  double aba20 = 0, ratio50 = 0;
  for (int n : {5, 20, 50}) {
    ChainCase c = chain_case(n);
    linkage::ChainKinematics k;
    linkage::AbaWorkspace ws;
    Eigen::VectorXd qdd;
    const int reps = 200000 / n;
    const double kin = median_ns(7, reps, [&] {
      linkage::chain_kinematics(k, c.chain, 0.0, c.base.velocity, c.q, c.qd);
      g_sink = g_sink + k.joint.back().x();
    });
    const double aba_only = median_ns(7, reps, [&] {
      linkage::articulated_body_forward_dynamics(qdd, k, c.base, c.qd, c.tau, {}, Eigen::VectorXd(), ws);
      g_sink = g_sink + qdd(0);
    });
    const double aba = median_ns(7, reps, [&] {
      linkage::chain_kinematics(k, c.chain, 0.0, c.base.velocity, c.q, c.qd);
      linkage::articulated_body_forward_dynamics(qdd, k, c.base, c.qd, c.tau, {}, Eigen::VectorXd(), ws);
      g_sink = g_sink + qdd(0);
    });
    const double dense = median_ns(7, std::max(1, reps / (n / 5 + 1)), [&] {
      linkage::chain_kinematics(k, c.chain, 0.0, c.base.velocity, c.q, c.qd);
      linkage::dense_forward_dynamics(qdd, k, c.base, c.qd, c.tau, {}, Eigen::VectorXd());
      g_sink = g_sink + qdd(0);
    });
    std::printf("%6d %10.0f %10.0f %12.0f %12.0f %10.1f\n", n, kin, aba_only, aba, dense, dense / aba);
    if (n == 20) aba20 = aba;
    if (n == 50) ratio50 = dense / aba;
  }

  std::printf("\n(b) simulator step (springs, limits, wind, ABA, integration)\n");
  for (int n : {5, 20, 50}) {
    linkage::SimulationParams p;
    p.wind.speed = 200;
    p.wind.gust_amplitude = 0.3;
    linkage::LinkageSimulator sim;
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
    q0(0) = -1.5;
    (void)sim.reset(std::vector<double>(size_t(n), 12.0), q0, q0, p);
    const double ns = median_ns(7, 100000 / n, [&] { sim.step(); });
    std::printf("%6d links %10.0f ns/step\n", n, ns);
  }

  std::printf("\n(c) ARAP on a lock mesh\n");
  const double length = 300, half = 18;
  std::vector<Vec2> contour{Vec2(0, -half), Vec2(length, -half), Vec2(length, half), Vec2(0, half)};
  std::vector<Vec2> joints;
  for (int k = 0; k < 9; ++k) joints.push_back(Vec2(6 + (length - 12) * k / 8, 0));
  deform::LockMesh mesh;
  deform::LockMeshParams mp;
  mp.spacing = 2.4;
  (void)deform::build_lock_mesh(mesh, contour, joints, mp);
  deform::ArapDeformer arap;
  (void)arap.init(mesh);
  std::vector<Vec2> moved;
  for (size_t k = 0; k < joints.size(); ++k) {
    const double a = 1.2 * double(k) / 8;
    moved.push_back(Vec2(joints[0].x() + 36 * k * std::cos(a / 2), 36 * k * std::sin(a / 2)));
  }
  std::vector<Vec2> out;
  const double solve = median_ns(7, 5, [&] {
    (void)arap.deform(out, moved);
    g_sink = g_sink + out[0].x();
  });
  const double refactor = median_ns(7, 3, [&] {
    deform::ArapDeformer fresh;
    (void)fresh.init(mesh);
    (void)fresh.deform(out, moved);
    g_sink = g_sink + out[0].x();
  });
  std::printf("%zu vertices, %zu triangles, 8 iterations\n", mesh.vertices.size(), mesh.triangles.size());
  std::printf("  factorised once: %9.3f ms/frame\n  refactorised:    %9.3f ms/frame  (%.1fx)\n", solve * 1e-6,
              refactor * 1e-6, refactor / solve);

  std::printf("\n(d) whole interval: 6 links, 24 frames at 24 fps, wind with gusts\n");
  hair::LockKeys keys;
  for (int k = 0; k <= 6; ++k) keys.key_a.push_back(Vec2(100, 200 - 15.0 * k));
  for (int k = 0; k <= 6; ++k) keys.key_b.push_back(Vec2(100 + 2.0 * k * k, 200 - 15.0 * k + 0.5 * k * k));
  hair::IntervalParams ip;
  ip.frames = 24;
  ip.sim.wind.speed = 250;
  ip.sim.wind.gust_amplitude = 0.4;
  const double interval = median_ns(7, 3, [&] {
    hair::IntervalResult r;
    (void)hair::simulate_interval(r, keys, ip);
    g_sink = g_sink + r.joints.back().back().x();
  });
  std::printf("  %.3f ms per interval (%ld steps)\n", interval * 1e-6, long(std::llround(1.0 / ip.sim.step)));

  std::printf("\nTargets: kinematics + ABA at 20 links %.0f ns (<= 1000: %s); dense/ABA at 50 links %.1f (>= 5: %s)\n",
              aba20,
              aba20 <= 1000 ? "met" : "MISSED", ratio50, ratio50 >= 5 ? "met" : "MISSED");
  return 0;
}
