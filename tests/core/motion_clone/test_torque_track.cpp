// SPDX-License-Identifier: Apache-2.0
// Torques (eqs. 3.5-3.7): the second difference of the angles times the
// link's inertia about its fulcrum; too few frames is an error; the round
// trip: torques measured on a lock our own dynamics blew with a known wind
// play that motion back on the same lock.
#include <gtest/gtest.h>

#include <cmath>

#include "core/linkage/chain.h"
#include "core/motion_clone/motion_clone.h"
#include "reference_sim.h"

using namespace celfx;
using namespace celfx::motion_clone;

namespace {
ReferenceAngles synthetic(int frames, int links, double fps, double alpha) {
  ReferenceAngles a;
  a.fit.lengths.assign(size_t(links), 10.0);
  for (int j = 0; j <= links; ++j) a.fit.fractions.push_back(double(j) / links);
  a.fit.total_length = 10.0 * links;
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    Eigen::VectorXd q(links);
    for (int j = 0; j < links; ++j) q(j) = -1.5 + 0.5 * alpha * (j + 1) * t * t;
    a.angles.push_back(q);
  }
  return a;
}
}  // namespace

// theta_j = -1.5 + alpha (j + 1) t^2 / 2: eq. 3.5 gives alpha (j + 1) on
// every interior frame, half of it on frame 0 (at rest before it), the
// last frame repeats the one before; H = I theta'' with I = M h^2 / 3.
TEST(TorqueTrack, SecondDifferenceTimesInertia) {
  const double fps = 24, alpha = 3.0;
  TorqueTrack t;
  ASSERT_TRUE(measure_torques(t, synthetic(10, 3, fps, alpha), fps, 2.0, 1.0));
  ASSERT_EQ(t.frames(), 10);
  ASSERT_EQ(t.joints(), 3);
  const linkage::LinkInertia li = linkage::cylinder_link_inertia(10, 2, 1);
  const double I = li.mass * 100 / 3;
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(t.inertia[size_t(j)], I, 1e-9 * I);
    EXPECT_NEAR(t.fraction[size_t(j)], j / 3.0, 1e-15);
    EXPECT_NEAR(t.torque[0](j), I * alpha * (j + 1) / 2, 1e-6 * I);
    for (int f = 1; f < 10; ++f) EXPECT_NEAR(t.torque[size_t(f)](j), I * alpha * (j + 1), 1e-6 * I) << f;
    EXPECT_NEAR(track_acceleration(t, 5)(j), alpha * (j + 1), 1e-6);
  }
  EXPECT_EQ(t.torque[9], t.torque[8]);
  EXPECT_EQ(t.rest_angle, (std::vector<double>{-1.5, -1.5, -1.5}));
}

TEST(TorqueTrack, TooFewFramesIsAnError) {
  TorqueTrack t;
  const Status s = measure_torques(t, synthetic(2, 3, 24, 1), 24);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("2 frames"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("at least 3"), std::string::npos) << s.message();
  EXPECT_FALSE(measure_torques(t, synthetic(1, 3, 24, 1), 24));
  EXPECT_FALSE(measure_torques(t, ReferenceAngles{}, 24));
  EXPECT_FALSE(measure_torques(t, synthetic(5, 3, 24, 1), 0));
  EXPECT_FALSE(measure_torques(t, synthetic(5, 3, 24, 1), 24, -1));
}

// The round trip of the issue: 2 s (48 frames at 24 fps) of an 8-link lock
// (12 px links, springs ks 30, kd 1) in a gusty wind (250 px/s, gusts 0.6)
// simulated by core/linkage (ABA, coupled links, gravity); torques measured
// from its joints; re-applied to the same lock with L = 1 (the default on
// the same lock), k = 0: every angle on every frame comes back within
// s^2 max|theta''| / 8 (the constant-acceleration bound of torque_track.h:
// a smoothing by a quarter of the second difference over the frame, no
// drift) and within 0.03 rad (measured 0.0224 rad at the strongest gust,
// where theta'' peaks near 100 rad/s^2; the tip swings by 1.5 rad), every
// joint within 0.5 px of the reference's (measured 0.24 px).
TEST(TorqueTrack, RoundTripReproducesSimulatedMotion) {
  const test::SimulatedReference r = test::simulate_reference(8, 12, 48, 250);
  const ReferenceAngles a = test::measure(r);
  ASSERT_EQ(a.frames(), 48);
  TorqueTrack t;
  ASSERT_TRUE(measure_torques(t, a, r.fps));
  // The wind moved it (tip angle swings by more than 0.3 rad).
  double lo = 1e9, hi = -1e9;
  for (const Eigen::VectorXd& q : a.angles) lo = std::min(lo, q(7)), hi = std::max(hi, q(7));
  EXPECT_GT(hi - lo, 0.3);

  ClonedMotion m;
  CloneTarget target{a.fit.lengths, a.angles[0]};
  ASSERT_TRUE(clone_motion(m, t, target, CloneParams{}));
  EXPECT_NEAR(m.stiffness, 1.0, 1e-12);
  double amax = 0;
  for (int f = 0; f < t.frames(); ++f) amax = std::max(amax, track_acceleration(t, f).cwiseAbs().maxCoeff());
  const double s = 1 / r.fps, bound = s * s * amax / 8;
  const double err = test::max_angle_error(m.angles, a.angles);
  RecordProperty("max_angle_error_rad", std::to_string(err));
  RecordProperty("bound_rad", std::to_string(bound));
  std::printf("round trip: swing %.4f rad, max angle error %.3g rad, bound %.3g rad\n", hi - lo, err, bound);
  EXPECT_LE(err, bound * (1 + 1e-6) + 1e-12);
  EXPECT_LT(err, 0.03);
  // The joints follow too: within 0.5 px of the reference's joints everywhere.
  double perr = 0;
  for (int f = 0; f < 48; ++f) {
    const auto p = chain_points(r.trunks[size_t(f)][0], a.fit.lengths, m.angles[size_t(f)]);
    for (size_t j = 0; j < p.size(); ++j) perr = std::max(perr, (p[j] - r.trunks[size_t(f)][j]).norm());
  }
  std::printf("round trip: max joint position error %.3g px\n", perr);
  EXPECT_LT(perr, 0.5);
}
