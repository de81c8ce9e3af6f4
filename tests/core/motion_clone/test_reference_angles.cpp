// SPDX-License-Identifier: Apache-2.0
// Reference angles (§3.1.23): the linkage fitted once on the first frame,
// the angles of the chain on every frame's trunk; a missing lock is held and
// reported; the first frame must have one; a skeleton extracted from a
// drawn lock gives the angles it was drawn at.
#include <gtest/gtest.h>

#include <cmath>

#include "core/motion_clone/motion_clone.h"
#include "core/skeleton/skeleton.h"
#include "reference_sim.h"

using namespace celfx;
using namespace celfx::motion_clone;

namespace {
constexpr double kPi = 3.14159265358979323846;

// A dense trunk (one point a pixel) along a bent line: `links` straight
// stretches of `h` px at absolute angles a0 + i * bend.
Polyline bent_trunk(int links, double h, double a0, double bend) {
  Polyline p{Vec2(0, 0)};
  for (int i = 0; i < links; ++i) {
    const double a = a0 + i * bend;
    for (int k = 1; k <= int(h); ++k) p.push_back(p.back() + Vec2(std::cos(a), std::sin(a)));
  }
  return p;
}
}  // namespace

// The fit keeps the first frame's joint fractions and link lengths; on a
// later frame bent differently, the same fractions give that frame's angles.
TEST(ReferenceAngles, FitOnceThenAnglesPerFrame) {
  const Polyline t0 = bent_trunk(4, 10, -kPi / 2, 0.0), t1 = bent_trunk(4, 10, -kPi / 2 + 0.2, 0.1);
  const Polyline joints0{t0[0], t0[10], t0[20], t0[30], t0[40]};
  ReferenceFit fit;
  ASSERT_TRUE(fit_reference(fit, t0, joints0));
  ASSERT_EQ(fit.links(), 4);
  EXPECT_NEAR(fit.total_length, 40, 1e-9);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(fit.fractions[size_t(j)], 0.25 * j, 1e-12);
    EXPECT_NEAR(fit.lengths[size_t(j)], 10, 1e-9);
  }
  ReferenceAngles a;
  ASSERT_TRUE(measure_reference_angles(a, fit, {&t0, &t1}));
  ASSERT_EQ(a.frames(), 2);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(a.angles[0](j), -kPi / 2, 1e-9);
    EXPECT_NEAR(a.angles[1](j), -kPi / 2 + 0.2 + 0.1 * j, 1e-9);
  }
  EXPECT_TRUE(a.warnings.empty());
}

// A lock swinging through +-pi does not jump by 2 pi between frames.
TEST(ReferenceAngles, UnwrappedInTime) {
  std::vector<Polyline> tr;
  for (int f = 0; f < 5; ++f) tr.push_back(bent_trunk(2, 8, kPi - 0.1 + 0.05 * f, 0.0));
  ReferenceFit fit;
  ASSERT_TRUE(fit_reference(fit, tr[0], {tr[0][0], tr[0][8], tr[0][16]}));
  ReferenceAngles a;
  ASSERT_TRUE(measure_reference_angles(a, fit, {&tr[0], &tr[1], &tr[2], &tr[3], &tr[4]}));
  for (int f = 0; f < 5; ++f) EXPECT_NEAR(a.angles[size_t(f)](1), kPi - 0.1 + 0.05 * f, 1e-9) << f;
}

// Frames 3-5 and 8 lose the lock: the angles of frames 2 and 7 are held,
// one warning per run names the frames, held_frames lists them.
TEST(ReferenceAngles, MissingLockHeldAndWarned) {
  const test::SimulatedReference r = test::simulate_reference(6, 12, 12);
  ReferenceFit fit;
  ASSERT_TRUE(fit_reference(fit, r.trunks[0], r.trunks[0]));
  std::vector<const Polyline*> tr;
  for (const Polyline& p : r.trunks) tr.push_back(&p);
  tr[3] = tr[4] = tr[5] = tr[8] = nullptr;
  ReferenceAngles a;
  ASSERT_TRUE(measure_reference_angles(a, fit, tr));
  ASSERT_EQ(a.frames(), 12);
  EXPECT_EQ(a.held_frames, (std::vector<int>{3, 4, 5, 8}));
  ASSERT_EQ(a.warnings.size(), 2u);
  EXPECT_NE(a.warnings[0].find("frames 3-5"), std::string::npos) << a.warnings[0];
  EXPECT_NE(a.warnings[0].find("held from frame 2"), std::string::npos) << a.warnings[0];
  EXPECT_NE(a.warnings[1].find("frame 8"), std::string::npos) << a.warnings[1];
  for (int f : {3, 4, 5}) EXPECT_EQ(a.angles[size_t(f)], a.angles[2]);
  EXPECT_EQ(a.angles[8], a.angles[7]);
  EXPECT_NE(a.angles[6], a.angles[2]);
  // The torques are still measured (eq. 3.5 sees a still lock there).
  TorqueTrack t;
  EXPECT_TRUE(measure_torques(t, a, 24));
}

TEST(ReferenceAngles, FirstFrameMissingIsAnError) {
  const test::SimulatedReference r = test::simulate_reference(4, 12, 4);
  ReferenceFit fit;
  ASSERT_TRUE(fit_reference(fit, r.trunks[0], r.trunks[0]));
  ReferenceAngles a;
  const Status s = measure_reference_angles(a, fit, {nullptr, &r.trunks[1], &r.trunks[2]});
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("frame 0"), std::string::npos) << s.message();
  const Status s2 = measure_reference_angles(a, std::vector<const skeleton::Skeleton*>{nullptr});
  EXPECT_FALSE(s2);
  const Status s3 = fit_reference(fit, r.trunks[0], {r.trunks[0][0]});
  ASSERT_FALSE(s3);
  EXPECT_NE(s3.message().find("fewer than two joints"), std::string::npos) << s3.message();
}

// Through core/skeleton: a drawn lock (a 10 px wide strip, 120 px long)
// hanging at -90 deg on frame 0 and at -60 deg on frame 1, as contours;
// their skeletons' trunks give link angles within 0.05 rad of the drawing.
TEST(ReferenceAngles, FromExtractedSkeletons) {
  auto strip = [](double angle) {
    const Vec2 root(100, 200), d(std::cos(angle), std::sin(angle)), nrm(-d.y(), d.x());
    const Vec2 tip = root + 120 * d;
    return Polyline{root + 5 * nrm, tip + 5 * nrm, tip - 5 * nrm, root - 5 * nrm};
  };
  skeleton::SkeletonParams sp;
  sp.joint_count = 5;
  sp.root = Vec2(100, 200);
  std::vector<skeleton::Skeleton> sk(2);
  ASSERT_TRUE(skeleton::extract_skeleton(sk[0], strip(-kPi / 2), sp));
  ASSERT_TRUE(skeleton::extract_skeleton(sk[1], strip(-kPi / 3), sp));
  ReferenceAngles a;
  ASSERT_TRUE(measure_reference_angles(a, {&sk[0], &sk[1]}));
  ASSERT_EQ(a.fit.links(), 4);
  for (int j = 0; j < 4; ++j) {
    EXPECT_NEAR(a.angles[0](j), -kPi / 2, 0.05) << j;
    EXPECT_NEAR(a.angles[1](j), -kPi / 3, 0.05) << j;
  }
}

// The whole measuring path on drawings: each frame of the simulated lock
// (8 links of 12 px, gusty wind) drawn as a 9 px wide strip around its
// joints, skeletonised by core/skeleton (root given, 9 joints), the linkage
// fitted on frame 0's skeleton: every frame's measured link angles are
// within 0.1 rad of the simulated lock's chords at the same arc-length
// fractions (measured 0.077), the tip link's within 0.25 rad (measured 0.18:
// core/skeleton re-aims the trunk's last stretch straight along the trunk,
// so a tip that curls is measured straighter), and the torques measured
// from them drive a clone whose tip follows the reference's tip angle
// (correlation of the deviations from frame 0 over 1 s above 0.9).
TEST(ReferenceAngles, FromSkeletonsOfASimulatedSequence) {
  const test::SimulatedReference r = test::simulate_reference(8, 12, 24, 250);
  const ReferenceAngles truth = test::measure(r);
  std::vector<skeleton::Skeleton> sk(r.trunks.size());
  skeleton::SkeletonParams sp;
  sp.joint_count = 9;
  for (size_t f = 0; f < r.trunks.size(); ++f) {
    const Polyline& j = r.trunks[f];
    Polyline left, right;
    for (size_t i = 0; i < j.size(); ++i) {
      const Vec2 d = (j[std::min(i + 1, j.size() - 1)] - j[i == 0 ? 0 : i - 1]).normalized();
      const Vec2 nrm(-d.y(), d.x());
      const Vec2 c = j[i] + Vec2(150, 150);
      left.push_back(c + 4.5 * nrm);
      right.push_back(c - 4.5 * nrm);
    }
    Polyline poly = left;
    poly.insert(poly.end(), right.rbegin(), right.rend());
    sp.root = j[0] + Vec2(150, 150);
    ASSERT_TRUE(skeleton::extract_skeleton(sk[f], poly, sp)) << f;
  }
  std::vector<const skeleton::Skeleton*> ptr;
  for (const skeleton::Skeleton& s : sk) ptr.push_back(&s);
  ReferenceAngles a;
  ASSERT_TRUE(measure_reference_angles(a, ptr));
  ASSERT_EQ(a.fit.links(), 8);
  // The skeleton's links are not the simulator's: compare with the chords
  // of the simulated lock at the same arc-length fractions.
  std::vector<const Polyline*> sim_trunks;
  for (const Polyline& p : r.trunks) sim_trunks.push_back(&p);
  ReferenceAngles chords;
  ASSERT_TRUE(measure_reference_angles(chords, a.fit, sim_trunks));
  double worst = 0, worst_tip = 0;
  for (int f = 0; f < a.frames(); ++f)
    for (int j = 0; j < 8; ++j) {
      const double e = std::abs(a.angles[size_t(f)](j) - chords.angles[size_t(f)](j));
      (j == 7 ? worst_tip : worst) = std::max(j == 7 ? worst_tip : worst, e);
    }
  std::printf("skeleton angles: worst %.3f rad (links 0-6), %.3f rad (tip link) from the chords\n", worst, worst_tip);
  EXPECT_LT(worst, 0.1);
  EXPECT_LT(worst_tip, 0.25);
  TorqueTrack t;
  ASSERT_TRUE(measure_torques(t, a, 24));
  ClonedMotion m;
  ASSERT_TRUE(clone_motion(m, t, {a.fit.lengths, a.angles[0]}));
  double sxy = 0, sxx = 0, syy = 0;
  for (int f = 0; f < a.frames(); ++f) {
    const double x = truth.angles[size_t(f)](7) - truth.angles[0](7), y = m.angles[size_t(f)](7) - m.angles[0](7);
    sxy += x * y, sxx += x * x, syy += y * y;
  }
  const double corr = sxy / std::sqrt(sxx * syy);
  std::printf("skeleton clone: tip correlation %.4f\n", corr);
  EXPECT_GT(corr, 0.9);
}
