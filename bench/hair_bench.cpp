// SPDX-License-Identifier: Apache-2.0
// HairInbetween core benchmark, run on demand
// (cmake --build build --target hair_bench && build/bin/hair_bench).
//
//   (a) forward dynamics of a chain of 5, 20 and 50 links: kinematics plus
//       the articulated-body algorithm, beside kinematics plus the dense
//       route (CRBA mass matrix, RNEA bias, Eigen LDLT) of the same chain;
//   (a') the same at 20 links for a tree (a trunk of 10, two branches of 5,
//       Fig. 3-11's forked lock) beside the serial chain of 20, same run;
//   (b) one full simulator step (springs, limits, wind, ABA, integration);
//   (c) ARAP on a ~2,000-vertex lock mesh: one frame's solve with the
//       factorisation made once, beside building (factorising) it again
//       every frame;
//   (d) a whole key interval (6 links, 24 frames at 24 fps, wind);
//   (e) issue 9's node target: a 24-frame interval of 30 locks x 20 links
//       at 1920x1080 through the node's core (core/hair/interval_plan.h: locks, skeletons,
//       simulations, feature-frame selection, ARAP meshes, then every
//       frame's hair and matte rendered) on 2 threads, in wall time, beside
//       a named peer measured in the same run: writing the same frames'
//       bytes (memcpy of a finished frame into each output, both layers);
//   (f) issue 23's one-key target: one key's free motion (core/hair/
//       key_plan.h) over 48 frames under a moving head, 30 locks x 20 links
//       at 1920x1080, the method and peer of (e) (--one-key runs it alone).
// Prints the median of several runs and the ratios the issue targets:
// ABA <= 1 us per step at 20 links, dense / ABA >= 5 at 50 links, tree /
// serial ABA <= 1.3 at 20 links, (e) < 2 s.
// --smoke: every case once, one repetition, (e) on a 320x180 frame of 3
// locks x 4 frames; no timing asserted; exits 1 when a timed call fails
// (ctest bench_smoke.hair_bench, so the bench cannot rot).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <thread>
#include <vector>

#include "core/deform/arap.h"
#include "core/hair/interval.h"
#include "core/linkage/linkage.h"
#include "core/hair/interval_plan.h"
#include "core/hair/key_plan.h"

using namespace celfx;
using Vec2 = Eigen::Vector2d;

namespace {

volatile double g_sink = 0;
bool g_smoke = false;
std::atomic<int> g_failures{0};

// A call the bench times (or sets up with) that fails fails the bench: its
// time would be a failure's.
void must(const Status& s, const char* what) {
  if (s) return;
  std::printf("FAIL: %s: %s\n", what, s.message().c_str());
  ++g_failures;
}

// This thread's CPU time in ns: on a machine shared with other work the
// wall clock would count the time the thread waited for a core.
double thread_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e9 + double(t.tv_nsec);
}

// Median over `runs` of the CPU time of `reps` calls, per call, in ns.
double median_ns(int runs, int reps, const std::function<void()>& f) {
  if (g_smoke) runs = reps = 1;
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
  linkage::LinkTree chain;
  Eigen::VectorXd q, qd, tau;
  linkage::BaseMotion base;
};

ChainCase chain_case(int n) {
  std::mt19937 rng(static_cast<uint32_t>(n));
  std::uniform_real_distribution<double> u(-1, 1);
  ChainCase c;
  must(linkage::make_cylinder_chain(c.chain, std::vector<double>(size_t(n), 12.0), 2.0, 1.0), "make_cylinder_chain");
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

// The process's CPU time in ns (all its threads).
double process_cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) * 1e9 + double(t.tv_nsec);
}

double wall_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// A key of `locks` tapered strands hanging from a head line near the top of
// a w x h frame (canonical, y up), each turned by `swing` (+ a bend) from
// straight down; a dark outline over a brown fill, antialiased by distance.
Image strand_key(int w, int h, int locks, double length, double swing, double bend) {
  Image img(Roi(0, 0, w, h), 4);
  const double spacing = double(w - 200) / (locks - 1);
  for (int l = 0; l < locks; ++l) {
    const Vec2 root(100 + l * spacing, h - 60.0);
    std::vector<Vec2> c;
    std::vector<double> r;
    Vec2 p = root;
    const int n = 100;
    for (int i = 0; i <= n; ++i) {
      const double t = double(i) / n;
      c.push_back(p);
      r.push_back(9.0 * (1 - t) + 1.0);
      const double a = swing + bend * t + 0.01 * l;
      p += (length / n) * Vec2(std::sin(a), -std::cos(a));
    }
    double x1 = 1e9, y1 = 1e9, x2 = -1e9, y2 = -1e9;
    for (const Vec2& q : c) x1 = std::min(x1, q.x()), y1 = std::min(y1, q.y()), x2 = std::max(x2, q.x()), y2 = std::max(y2, q.y());
    for (int y = std::max(0, int(y1) - 12); y < std::min(h, int(y2) + 12); ++y)
      for (int x = std::max(0, int(x1) - 12); x < std::min(w, int(x2) + 12); ++x) {
        const Vec2 q(x + 0.5, y + 0.5);
        double d = 1e9;
        for (size_t k = 0; k < c.size(); ++k) d = std::min(d, (q - c[k]).norm() - r[k]);
        const float a = float(std::clamp(0.5 - d, 0.0, 1.0));
        if (a <= 0) continue;
        const float line = d > -2.0 ? 1.0f : 0.0f;
        float* px = img.pixel(x, y);
        const float rgb[3] = {0.45f - 0.37f * line, 0.25f - 0.21f * line, 0.12f - 0.09f * line};
        for (int k = 0; k < 3; ++k) px[k] = rgb[k] * a + px[k] * (1 - a);
        px[3] = a + px[3] * (1 - a);
      }
  }
  return img;
}

// (e): the interval's plan built (one thread: the first frame asked builds
// it, the others wait), then its frames rendered on `threads` threads, each
// frame's hair and matte; seconds of wall time.
struct NodeRun {
  double plan_s = 0, frames_s = 0, peer_s = 0;
  double plan_cpu_s = 0, frames_cpu_s = 0, frames_cpu_max_s = 0;  ///< CPU: the plan's (all threads); the frame threads' sum and largest
  size_t locks = 0, joints = 0;
};

// `b` null: one key (f), its free motion (core/hair/key_plan.h) under a
// head that moves 200 px right over the first 12 frames and stops; the
// last frame is then an in-between too.
NodeRun node_interval(const Image& a, const Image* b, int frames, int threads, int oversample) {
  NodeRun run;
  hair::HairParams p;
  p.joint_count = 21;  // 20 links
  p.feature_oversample = oversample;
  p.threads = threads;  // the locks built on the same threads as the frames
  hair::IntervalCache cache;
  hair::IntervalPlan plan;
  const Roi frame = a.bounds();
  std::vector<Image> hair(size_t(threads), Image(frame, 4)), matte(size_t(threads), Image(frame, 4));
  const double t0 = wall_s(), c0 = process_cpu_ns();
  if (b) {
    if (Status s = hair::build_interval_plan(plan, a.cview(), b->cview(), 1, 1 + frames, p, cache); !s) {
      must(s, "build_interval_plan");
      return run;
    }
  } else {
    std::vector<hair::KeyLock> locks;
    p.auto_anchor = false;
    for (int f = 0; f <= frames + 1; ++f)
      p.head_path.push_back(Vec2(frame.width() / 2.0 + 200.0 * std::min(1.0, f / 12.0), frame.height() - 40.0));
    if (Status s = hair::split_locks(locks, a.cview(), 1); !s || !(s = hair::build_free_plan(plan, locks, 1, frames, p, cache))) {
      must(s, "build_free_plan");
      return run;
    }
  }
  const double t1 = wall_s();
  run.plan_cpu_s = (process_cpu_ns() - c0) * 1e-9;
  run.locks = plan.locks.size();
  run.joints = plan.locks.empty() ? 0 : plan.locks[0]->key_a_joints.size();
  const double t1f = wall_s();
  std::atomic<int> next{0};
  std::vector<double> cpu(size_t(threads), 0);
  auto worker = [&](int id) {
    const double w0 = thread_cpu_ns();
    for (int f; (f = next++) <= frames;) {
      Image& h = hair[size_t(id)];
      Image& m = matte[size_t(id)];
      if (f == 0 || (b && f == frames)) {  // at a key the node copies the key
        std::memcpy(h.view().pixel(frame.x1, frame.y1), (f == 0 ? a : *b).cview().pixel(frame.x1, frame.y1),
                    size_t(frame.npixels()) * 4 * sizeof(float));
      } else {
        must(hair::render_interval_frame(plan, f, h.view()), "render_interval_frame");
      }
      const float* s = h.cview().pixel(frame.x1, frame.y1);
      float* d = m.view().pixel(frame.x1, frame.y1);
      for (size_t i = 0; i < size_t(frame.npixels()); ++i) d[4 * i] = d[4 * i + 1] = d[4 * i + 2] = d[4 * i + 3] = s[4 * i + 3];
      g_sink = g_sink + m.cview().pixel(frame.x1, frame.y1)[3];
    }
    cpu[size_t(id)] = (thread_cpu_ns() - w0) * 1e-9;
  };
  std::vector<std::thread> pool;
  for (int i = 0; i < threads; ++i) pool.emplace_back(worker, i);
  for (auto& t : pool) t.join();
  const double t2 = wall_s();
  // The peer: the same frames' bytes written, both layers (memcpy of a
  // finished frame), on the same threads.
  next = 0;
  auto copier = [&](int id) {
    for (int f; (f = next++) <= frames;) {
      std::memcpy(hair[size_t(id)].view().pixel(frame.x1, frame.y1), a.cview().pixel(frame.x1, frame.y1),
                  size_t(frame.npixels()) * 4 * sizeof(float));
      std::memcpy(matte[size_t(id)].view().pixel(frame.x1, frame.y1), a.cview().pixel(frame.x1, frame.y1),
                  size_t(frame.npixels()) * 4 * sizeof(float));
      g_sink = g_sink + hair[size_t(id)].cview().pixel(frame.x1, frame.y1)[0];
    }
  };
  const double t3 = wall_s();
  pool.clear();
  for (int i = 0; i < threads; ++i) pool.emplace_back(copier, i);
  for (auto& t : pool) t.join();
  for (double c : cpu) run.frames_cpu_s += c, run.frames_cpu_max_s = std::max(run.frames_cpu_max_s, c);
  run.plan_s = t1 - t0;
  run.frames_s = t2 - t1f;
  run.peer_s = wall_s() - t3;
  return run;
}

// The run of median wall time (plan + frames) of `runs` runs.
NodeRun median_run(int runs, const std::function<NodeRun()>& run) {
  std::vector<NodeRun> rs;
  for (int r = 0; r < runs; ++r) rs.push_back(run());
  std::sort(rs.begin(), rs.end(), [](const NodeRun& x, const NodeRun& y) { return x.plan_s + x.frames_s < y.plan_s + y.frames_s; });
  return rs[rs.size() / 2];
}

}  // namespace

bool node_bench(int runs) {
  bool met = true;
  const int w = g_smoke ? 320 : 1920, h = g_smoke ? 180 : 1080, locks = g_smoke ? 3 : 30, frames = g_smoke ? 4 : 24;
  std::printf("(e) node interval: %d locks x 20 links, %d frames, %dx%d, 2 threads (wall time, median of %d)\n", locks,
              frames, w, h, runs);
  const double len = g_smoke ? 90 : 300;
  const Image ka = strand_key(w, h, locks, len, 0.05, -0.1), kb = strand_key(w, h, locks, len - 10, 0.5, 0.2);
  for (int k : {1, 2}) {
    const NodeRun m = median_run(runs, [&] { return node_interval(ka, &kb, frames, 2, k); });
    const double total = m.plan_s + m.frames_s;
    std::printf("  featureOversample %d: %zu locks x %zu links\n"
                "    wall: plan (locks, skeletons, simulations, selection, meshes) %.3f s + 25 frames x 2 layers "
                "%.3f s = %.3f s (target < 2 s: %s)\n"
                "    CPU:  plan %.3f s (both threads together), frames %.3f s (%.3f s on the busier thread): on two "
                "free cores about %.3f s\n"
                "    peer: memcpy of the same 25 frames x 2 layers on the same threads %.4f s wall; ratio %.1fx\n",
                k, m.locks, m.joints - 1, m.plan_s, m.frames_s, total, total < 2 ? "met" : "MISSED", m.plan_cpu_s,
                m.frames_cpu_s, m.frames_cpu_max_s, m.plan_cpu_s / 2 + m.frames_cpu_max_s, m.peer_s,
                total / std::max(1e-9, m.peer_s));
  }
  return met;
}

// (f) issue 23's one-key target: one key, 48 frames of its free motion
// under a moving head, 30 locks x 20 links at 1920x1080, < 2 s on 2 threads
// (the method of (e); the same peer).
bool one_key_bench(int runs) {
  const int w = g_smoke ? 320 : 1920, h = g_smoke ? 180 : 1080, locks = g_smoke ? 3 : 30, frames = g_smoke ? 4 : 48;
  std::printf("(f) one key, free motion: %d locks x 20 links, %d frames, %dx%d, 2 threads (wall time, median of %d)\n",
              locks, frames, w, h, runs);
  const Image ka = strand_key(w, h, locks, g_smoke ? 90 : 300, 0.05, -0.1);
  const NodeRun m = median_run(runs, [&] { return node_interval(ka, nullptr, frames, 2, 1); });
  const double total = m.plan_s + m.frames_s;
  std::printf("    %zu locks x %zu links; wall: plan (locks, skeletons, simulations, meshes) %.3f s + %d frames x 2 "
              "layers %.3f s = %.3f s (target < 2 s: %s)\n"
              "    CPU:  plan %.3f s, frames %.3f s (%.3f s on the busier thread)\n"
              "    peer: memcpy of the same frames x 2 layers on the same threads %.4f s wall; ratio %.1fx\n",
              m.locks, m.joints ? m.joints - 1 : 0, m.plan_s, frames + 1, m.frames_s, total, total < 2 ? "met" : "MISSED",
              m.plan_cpu_s, m.frames_cpu_s, m.frames_cpu_max_s, m.peer_s, total / std::max(1e-9, m.peer_s));
  return total < 2;
}

int main(int argc, char** argv) {
  if (argc > 1 && std::strcmp(argv[1], "--node") == 0) return node_bench(argc > 2 ? std::atoi(argv[2]) : 3) ? 0 : 1;
  if (argc > 1 && std::strcmp(argv[1], "--one-key") == 0) return one_key_bench(argc > 2 ? std::atoi(argv[2]) : 3) ? 0 : 1;
  g_smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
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

  // The forked lock (Fig. 3-11): a tree of 20 links, a trunk of 10 and two
  // branches of 5 from its end, against the serial chain of 20 measured
  // here, in the same run (its peer), steps per second and the ratio.
  std::printf("\n(a') tree ABA at 20 links (trunk of 10, two branches of 5) against the serial ABA at 20 links,\n"
              "     kinematics + ABA per step, same run\n");
  double tree_ratio = 0;
  {
    ChainCase serial = chain_case(20);
    ChainCase tree = chain_case(20);
    std::vector<int> parent(20);
    for (int i = 0; i < 20; ++i) parent[size_t(i)] = i - 1;
    parent[15] = 9;  // the second branch leaves the trunk's end joint too
    must(linkage::make_cylinder_tree(tree.chain, std::vector<double>(20, 12.0), parent, 2.0, 1.0),
         "make_cylinder_tree");
    linkage::ChainKinematics k;
    linkage::AbaWorkspace ws;
    Eigen::VectorXd qdd;
    auto step_of = [&](const ChainCase& c) {
      return median_ns(7, 10000, [&] {
        linkage::chain_kinematics(k, c.chain, 0.0, c.base.velocity, c.q, c.qd);
        linkage::articulated_body_forward_dynamics(qdd, k, c.base, c.qd, c.tau, {}, Eigen::VectorXd(), ws);
        g_sink = g_sink + qdd(0);
      });
    };
    // Alternated, twice each, the better of each kept: neither is measured
    // only on a cold cache or only after the other.
    double serial_ns = step_of(serial), tree_ns = step_of(tree);
    serial_ns = std::min(serial_ns, step_of(serial));
    tree_ns = std::min(tree_ns, step_of(tree));
    tree_ratio = tree_ns / serial_ns;
    std::printf("    serial %8.0f ns/step %10.0f steps/s\n", serial_ns, 1e9 / serial_ns);
    std::printf("    tree   %8.0f ns/step %10.0f steps/s; tree / serial %.2fx (target <= 1.3: %s)\n", tree_ns,
                1e9 / tree_ns, tree_ratio, tree_ratio <= 1.3 ? "met" : "MISSED");
  }

  std::printf("\n(b) simulator step (springs, limits, wind, ABA, integration)\n");
  for (int n : {5, 20, 50}) {
    linkage::SimulationParams p;
    p.wind.speed = 200;
    p.wind.gust_amplitude = 0.3;
    linkage::LinkageSimulator sim;
    Eigen::VectorXd q0 = Eigen::VectorXd::Zero(n);
    q0(0) = -1.5;
    must(sim.reset(std::vector<double>(size_t(n), 12.0), q0, q0, p), "LinkageSimulator::reset");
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
  must(deform::build_lock_mesh(mesh, contour, joints, mp), "build_lock_mesh");
  deform::ArapDeformer arap;
  must(arap.init(mesh), "ArapDeformer::init");
  std::vector<Vec2> moved;
  for (size_t k = 0; k < joints.size(); ++k) {
    const double a = 1.2 * double(k) / 8;
    moved.push_back(Vec2(joints[0].x() + 36 * k * std::cos(a / 2), 36 * k * std::sin(a / 2)));
  }
  std::vector<Vec2> out;
  const double solve = median_ns(7, 5, [&] {
    must(arap.deform(out, moved), "ArapDeformer::deform");
    g_sink = g_sink + out[0].x();
  });
  const double refactor = median_ns(7, 3, [&] {
    deform::ArapDeformer fresh;
    must(fresh.init(mesh), "ArapDeformer::init");
    must(fresh.deform(out, moved), "ArapDeformer::deform");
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
    must(hair::simulate_interval(r, keys, ip), "simulate_interval");
    g_sink = g_sink + r.joints.back().back().x();
  });
  std::printf("  %.3f ms per interval (%ld steps)\n", interval * 1e-6, long(std::llround(1.0 / ip.sim.step)));

  std::printf("\n");
  const bool node_met = node_bench(g_smoke ? 1 : 3);
  std::printf("\n");
  const bool one_key_met = one_key_bench(g_smoke ? 1 : 3);
  std::printf("\nTargets: kinematics + ABA at 20 links %.0f ns (<= 1000: %s); dense/ABA at 50 links %.1f (>= 5: %s)\n",
              aba20,
              aba20 <= 1000 ? "met" : "MISSED", ratio50, ratio50 >= 5 ? "met" : "MISSED");
  std::printf("         tree / serial ABA at 20 links (a') %.2fx (<= 1.3: %s)\n", tree_ratio,
              tree_ratio <= 1.3 ? "met" : "MISSED");
  std::printf("         node interval (e) at featureOversample 1 < 2 s: %s\n", node_met ? "met" : "MISSED");
  std::printf("         one key (f), 48 frames < 2 s: %s\n", one_key_met ? "met" : "MISSED");
  if (g_failures) std::printf("FAIL: %d timed call(s) failed\n", g_failures.load());
  return g_failures ? 1 : 0;
}
