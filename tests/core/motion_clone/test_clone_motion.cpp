// SPDX-License-Identifier: Apache-2.0
// Re-application (eqs. 3-8, 3-9, RK4): a stiffer L gives a smaller
// amplitude (exactly 1/L); a larger k returns faster to the rest shape;
// the default L follows the target's length; a target with another joint
// count gets the profile resampled along normalised arc length; bad inputs.
#include <gtest/gtest.h>

#include <cmath>

#include "core/motion_clone/motion_clone.h"
#include "reference_sim.h"

using namespace celfx;
using namespace celfx::motion_clone;

namespace {
double amplitude(const ClonedMotion& m, const Eigen::VectorXd& rest) {
  double a = 0;
  for (const Eigen::VectorXd& q : m.angles) a = std::max(a, (q - rest).cwiseAbs().maxCoeff());
  return a;
}

TorqueTrack simulated_track() {
  const test::SimulatedReference r = test::simulate_reference(8, 12, 48, 250);
  TorqueTrack t;
  EXPECT_TRUE(measure_torques(t, test::measure(r), r.fps));
  return t;
}

// A push for frames 0-5 (a constant torque on every joint), then nothing,
// 96 frames at 24 fps.
TorqueTrack pulse_track(int joints) {
  TorqueTrack t;
  t.fps = 24;
  t.reference_length = 10.0 * joints;
  for (int j = 0; j < joints; ++j) {
    t.fraction.push_back(double(j) / joints);
    t.inertia.push_back(2.0);
    t.rest_angle.push_back(-1.5);
  }
  for (int f = 0; f < 96; ++f) t.torque.push_back(Eigen::VectorXd::Constant(joints, f < 6 ? 40.0 : 0.0));
  return t;
}
}  // namespace

// L = 1, 2, 4 with k = 20: the deviation from the rest angles scales as
// 1 / L on every frame (eq. 3-8 is linear), so the amplitude halves.
TEST(CloneMotion, StifferLGivesSmallerAmplitude) {
  const TorqueTrack t = simulated_track();
  const CloneTarget target{std::vector<double>(8, 12.0), Eigen::Map<const Eigen::VectorXd>(t.rest_angle.data(), 8)};
  double amp[3];
  const double Ls[3] = {1, 2, 4};
  ClonedMotion m[3];
  for (int i = 0; i < 3; ++i) {
    CloneParams p;
    p.stiffness = Ls[i];
    p.restoring = 20;
    ASSERT_TRUE(clone_motion(m[i], t, target, p));
    EXPECT_EQ(m[i].stiffness, Ls[i]);
    amp[i] = amplitude(m[i], target.rest_angle);
  }
  std::printf("amplitude L=1 %.4f, L=2 %.4f, L=4 %.4f rad\n", amp[0], amp[1], amp[2]);
  EXPECT_GT(amp[0], 0.05);
  EXPECT_LT(amp[1], amp[0]);
  EXPECT_LT(amp[2], amp[1]);
  EXPECT_NEAR(amp[1] / amp[0], 0.5, 1e-9);
  EXPECT_NEAR(amp[2] / amp[0], 0.25, 1e-9);
  for (size_t f = 0; f < m[0].angles.size(); ++f)
    EXPECT_LT(((m[1].angles[f] - target.rest_angle) * 2 - (m[0].angles[f] - target.rest_angle)).cwiseAbs().maxCoeff(),
              1e-9);
}

// A push then calm: with k = 80 the lock is back within 5 % of its peak
// deviation sooner than with k = 20 (critically damped: about half the
// time, as 1 / sqrt(k)); and at frame 60 it is nearer its rest shape. With
// damping_ratio 0 (eq. 3-9 as printed) it keeps swinging.
TEST(CloneMotion, LargerKReturnsFasterToRest) {
  const TorqueTrack t = pulse_track(5);
  const CloneTarget target{std::vector<double>(5, 10.0), Eigen::VectorXd::Constant(5, -1.5)};
  auto run = [&](double k, double zeta, int& settle, double& at60, double& peak) {
    CloneParams p;
    p.restoring = k;
    p.damping_ratio = zeta;
    ClonedMotion m;
    ASSERT_TRUE(clone_motion(m, t, target, p));
    std::vector<double> dev;
    for (const Eigen::VectorXd& q : m.angles) dev.push_back((q - target.rest_angle).cwiseAbs().maxCoeff());
    peak = *std::max_element(dev.begin(), dev.end());
    settle = -1;
    for (int f = int(dev.size()) - 1; f >= 0; --f)
      if (dev[size_t(f)] > 0.05 * peak) {
        settle = f + 1;
        break;
      }
    at60 = dev[60];
  };
  int s20 = 0, s80 = 0, s0 = 0;
  double a20 = 0, a80 = 0, a0 = 0, p20 = 0, p80 = 0, p0 = 0;
  run(20, 1, s20, a20, p20);
  run(80, 1, s80, a80, p80);
  run(80, 0, s0, a0, p0);
  std::printf("settle (5%%): k=20 frame %d, k=80 frame %d; dev at 60: %.2e vs %.2e; undamped settle %d\n", s20, s80,
              a20, a80, s0);
  EXPECT_LT(s80, s20);
  EXPECT_LT(a80, a20);
  EXPECT_LT(p80, p20);
  EXPECT_GE(s0, 95);  // the undamped spring is still swinging at the end
}

// The default L is reference_length / target length: the same lock gets 1,
// one twice as long 0.5 (softer: twice the deviation with k = 0).
TEST(CloneMotion, DefaultStiffnessFromLength) {
  const TorqueTrack t = pulse_track(4);
  ClonedMotion a, b;
  ASSERT_TRUE(clone_motion(a, t, {std::vector<double>(4, 10.0), Eigen::VectorXd::Constant(4, -1.5)}));
  ASSERT_TRUE(clone_motion(b, t, {std::vector<double>(4, 20.0), Eigen::VectorXd::Constant(4, -1.5)}));
  EXPECT_DOUBLE_EQ(a.stiffness, 1.0);
  EXPECT_DOUBLE_EQ(b.stiffness, 0.5);
  const Eigen::VectorXd rest = Eigen::VectorXd::Constant(4, -1.5);
  EXPECT_NEAR(amplitude(b, rest) / amplitude(a, rest), 2.0, 1e-9);
}

// Different joint counts: a 16-link target of the reference's length gets
// the profile along normalised arc length: its even joints sit at the
// reference's joint fractions and move exactly as the 8-link clone's
// joints; the odd ones lie between their neighbours (linear resampling).
TEST(CloneMotion, ResampledOntoAnotherJointCount) {
  const TorqueTrack t = simulated_track();
  const Eigen::Map<const Eigen::VectorXd> rest8(t.rest_angle.data(), 8);
  ClonedMotion m8, m16;
  CloneParams p;
  p.restoring = 10;
  ASSERT_TRUE(clone_motion(m8, t, {std::vector<double>(8, 12.0), rest8}, p));
  Eigen::VectorXd rest16(16);
  for (int j = 0; j < 16; ++j) rest16(j) = rest8(j / 2);
  ASSERT_TRUE(clone_motion(m16, t, {std::vector<double>(16, 6.0), rest16}, p));
  EXPECT_NEAR(m16.stiffness, 1.0, 1e-12);
  ASSERT_EQ(m16.angles.size(), m8.angles.size());
  for (size_t f = 0; f < m8.angles.size(); ++f)
    for (int j = 0; j < 16; ++j) {
      if (j % 2 == 0) {
        EXPECT_NEAR(m16.angles[f](j), m8.angles[f](j / 2), 1e-12);
      } else {
        // the deviation from rest (rest16(j) = rest8(j / 2)) is the mean of
        // the neighbours' (linear ODE, mean acceleration); the last joint,
        // past the reference's last fraction, holds the tip's
        const double dev = m16.angles[f](j) - rest16(j);
        const double d0 = m8.angles[f](j / 2) - rest8(j / 2);
        const double d1 = j < 15 ? m8.angles[f](j / 2 + 1) - rest8(j / 2 + 1) : d0;
        EXPECT_NEAR(dev, 0.5 * (d0 + d1), 1e-12) << f << " " << j;
      }
    }
}

TEST(CloneMotion, BadInput) {
  const TorqueTrack t = pulse_track(4);
  ClonedMotion m;
  EXPECT_FALSE(clone_motion(m, t, {std::vector<double>(4, 10.0), Eigen::VectorXd::Constant(3, 0.0)}));
  EXPECT_FALSE(clone_motion(m, t, {{}, Eigen::VectorXd()}));
  EXPECT_FALSE(clone_motion(m, t, {{10, 0, 10, 10}, Eigen::VectorXd::Zero(4)}));
  CloneParams bad;
  bad.restoring = -1;
  EXPECT_FALSE(clone_motion(m, t, {std::vector<double>(4, 10.0), Eigen::VectorXd::Zero(4)}, bad));
  TorqueTrack short_track = t;
  short_track.torque.resize(2);
  const Status s = clone_motion(m, short_track, {std::vector<double>(4, 10.0), Eigen::VectorXd::Zero(4)});
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("2 frames"), std::string::npos) << s.message();
}
