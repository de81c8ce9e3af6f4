// SPDX-License-Identifier: Apache-2.0
// HairInbetween's Clone motion mode: core/motion_clone/reference_locks.h on drawn
// reference sequences, without a host (a lock cloned onto itself comes
// back, missing frames are held and named, bad counts fail naming the
// parameter), then the bundle through our host (any order and thread count,
// render scale, the torque file round trip, a missing Reference) and celfx
// (bad references exit non-zero and write nothing).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>

#include "core/motion_clone/torque_file.h"
#include "ofx_support/host/host.h"
#include "core/motion_clone/reference_locks.h"
#include "plugins/HairInbetween/tests/keys.h"
#include "plugins/HairInbetween/tests/node.h"

using namespace celfx;
using namespace celfx::hair;
using namespace celfx::motion_clone;
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

// A lock of another character swaying over `n` frames (frame 0 at rest).
hair_test::Strand swaying(int t) {
  const double ramp = 1 - std::exp(-t / 2.0), phase = 2 * kPi * t / 12.0;
  return {{80, 134}, 0.5 * ramp * std::sin(phase), 0.4 * ramp * std::sin(phase - 1.0), 100, 14};
}

std::vector<std::shared_ptr<const Image>> reference(int n) {
  std::vector<std::shared_ptr<const Image>> f;
  for (int t = 0; t < n; ++t) f.push_back(hair_test::draw_keys({swaying(t)}));
  return f;
}

std::vector<const ConstImageView*> views(const std::vector<std::shared_ptr<const Image>>& frames,
                                         std::vector<ConstImageView>& keep) {
  keep.clear();
  keep.reserve(frames.size());
  std::vector<const ConstImageView*> out;
  for (const auto& f : frames) {
    keep.push_back(f ? f->cview() : ConstImageView());
    out.push_back(f ? &keep.back() : nullptr);
  }
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

// The round trip of the issue at the node's level: the reference's own
// first frame, cloned with L = 1 and k = 0, follows the reference: every
// frame's tip lies near the tip of that frame's trunk.
TEST(CloneGlue, ALockClonedOntoItselfFollowsItsReference) {
  const auto frames = reference(20);
  std::vector<ConstImageView> keep;
  std::vector<motion_clone::TorqueTrack> tracks;
  std::vector<std::string> warnings;
  ReferenceParams rp;
  ASSERT_TRUE(measure_reference(tracks, warnings, views(frames, keep), 1, rp));
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_TRUE(warnings.empty());
  EXPECT_EQ(tracks[0].frames(), 20);
  EXPECT_EQ(tracks[0].joints(), rp.joint_count - 1);

  std::vector<KeyLock> target;
  ASSERT_TRUE(split_locks(target, frames[0]->cview(), 1));
  CloneSettings cs;
  cs.clone.stiffness = 1;
  cs.clone.restoring = 0;
  HairParams hp;
  IntervalPlan plan;
  ASSERT_TRUE(build_clone_plan(plan, target, 1, tracks, cs, hp));
  ASSERT_EQ(plan.locks.size(), 1u);
  EXPECT_EQ(plan.frames, 19);
  double worst = 0, swing = 0;
  const std::vector<Vec2>& pose0 = plan.locks[0]->motion->joints[0];
  for (int t = 1; t < 20; ++t) {
    // Every joint of the clone lies on the reference's drawing of frame t:
    // its distance to the nearest pixel of the lock (alpha > 0.5).
    std::vector<KeyLock> l;
    ASSERT_TRUE(split_locks(l, frames[size_t(t)]->cview(), 1 + t));
    const Image& m = l[0].mask;
    for (const Vec2& j : plan.locks[0]->motion->joints[size_t(t)]) {
      double d = 1e9;
      for (int y = m.bounds().y1; y < m.bounds().y2; ++y)
        for (int x = m.bounds().x1; x < m.bounds().x2; ++x)
          if (m.pixel(x, y)[0] > 0.5f) d = std::min(d, (Vec2(x + 0.5, y + 0.5) - j).norm());
      worst = std::max(worst, d);
    }
    swing = std::max(swing, (plan.locks[0]->motion->joints[size_t(t)].back() - pose0.back()).norm());
  }
  EXPECT_GT(swing, 25.0) << "the reference swings its tip by tens of pixels";
  EXPECT_LT(worst, 2.5) << "the clone's joints lie on the reference's lock";
}

TEST(CloneGlue, MissingFramesAreHeldAndNamed) {
  auto frames = reference(14);
  frames[6] = std::make_shared<Image>(Roi(0, 0, 160, 144), 4);  // empty: the lock left the picture
  frames[7] = nullptr;                                           // no image at all
  frames[10] = nullptr;
  std::vector<ConstImageView> keep;
  std::vector<motion_clone::TorqueTrack> tracks;
  std::vector<std::string> warnings;
  ASSERT_TRUE(measure_reference(tracks, warnings, views(frames, keep), 1, ReferenceParams{}));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("Reference lock 1 is missing on frames 7-8, 11"), std::string::npos) << warnings[0];
  EXPECT_NE(warnings[0].find("held"), std::string::npos) << warnings[0];
  ASSERT_EQ(tracks.size(), 1u);
  EXPECT_EQ(tracks[0].frames(), 14);
}

TEST(CloneGlue, BadCountsFailNamingTheParameter) {
  std::vector<ConstImageView> keep;
  std::vector<motion_clone::TorqueTrack> tracks;
  std::vector<std::string> warnings;
  {  // too few frames
    const Status s = measure_reference(tracks, warnings, views(reference(2), keep), 1, ReferenceParams{});
    EXPECT_FALSE(s);
    EXPECT_NE(s.message().find("Reference: 2 frames"), std::string::npos) << s.message();
    EXPECT_NE(s.message().find("at least 3"), std::string::npos) << s.message();
  }
  {  // no lock on the first frame
    auto frames = reference(5);
    frames[0] = std::make_shared<Image>(Roi(0, 0, 160, 144), 4);
    const Status s = measure_reference(tracks, warnings, views(frames, keep), 101, ReferenceParams{});
    EXPECT_FALSE(s);
    EXPECT_NE(s.message().find("Reference frame 101 has no lock"), std::string::npos) << s.message();
  }
  ASSERT_TRUE(measure_reference(tracks, warnings, views(reference(6), keep), 1, ReferenceParams{}));
  ASSERT_EQ(tracks[0].joints(), 7);
  CloneSettings cs;
  cs.control_count = 9;  // more control points than the reference lock has joints
  motion_clone::TorqueTrack t = tracks[0];
  Status s = apply_control_settings(t, cs, "reference lock 1");
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("controlPoints: reference lock 1"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("7 joints"), std::string::npos) << s.message();
  cs.control_count = 0;
  cs.control_joints = {0, 3, 12};
  s = apply_control_settings(t, cs, "reference lock 1");
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("controlJoints"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("joint 12"), std::string::npos) << s.message();
  cs.control_joints = {3};  // the root and tip are added
  ASSERT_TRUE(apply_control_settings(t, cs, "reference lock 1"));
  EXPECT_EQ(t.control_joints, (std::vector<int>{0, 3, 6}));

  std::vector<KeyLock> target;
  ASSERT_TRUE(split_locks(target, hair_test::draw_keys(hair_test::hanging())->cview(), 1));
  cs = CloneSettings{};
  cs.reference_lock = 2;
  IntervalPlan plan;
  s = build_clone_plan(plan, target, 1, tracks, cs, HairParams{});
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("referenceLock: 2, but the reference has 1 lock"), std::string::npos) << s.message();
}

// Two reference locks are followed separately; by order, the key's lock i
// takes reference lock i.
TEST(CloneGlue, SeveralReferenceLocksDriveTheKeysLocksByOrder) {
  std::vector<std::shared_ptr<const Image>> frames;
  for (int t = 0; t < 12; ++t) {
    hair_test::Strand a = swaying(t), b = swaying(t);
    a.root = {40, 134}, b.root = {120, 134};
    a.angle *= 0.5, a.bend *= 0.5;
    b.angle *= -0.5, b.bend *= -0.5;  // the second sways the other way
    frames.push_back(hair_test::draw_keys({a, b}));
  }
  std::vector<ConstImageView> keep;
  std::vector<motion_clone::TorqueTrack> tracks;
  std::vector<std::string> warnings;
  ASSERT_TRUE(measure_reference(tracks, warnings, views(frames, keep), 1, ReferenceParams{}));
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_TRUE(warnings.empty()) << warnings[0];
  // Mirrored motions: the accelerations are mirrored too (correlation near
  // -1 over the frames, at the same places along the locks: the two
  // linkages' joints need not sit at the same fractions).
  const std::vector<double> at{0, 0.2, 0.4, 0.6};
  Eigen::VectorXd ha(11 * 4), hb(11 * 4);
  for (int t = 0; t < 11; ++t)
    ha.segment(4 * t, 4) = motion_clone::resample_acceleration(tracks[0], t, at),
    hb.segment(4 * t, 4) = motion_clone::resample_acceleration(tracks[1], t, at);
  const double corr = (ha.array() - ha.mean()).matrix().dot((hb.array() - hb.mean()).matrix()) /
                      ((ha.array() - ha.mean()).matrix().norm() * (hb.array() - hb.mean()).matrix().norm());
  // Measured -0.47 (-0.65 while the trunk stopped where the strand is 4 px
  // wide; carried on to 2 px of ink it reaches into the thin tip, where
  // the two drawings' sampling differs most): the skeletons of the two
  // drawings are not pixel mirrors of each other (the first frame's joints
  // land at other fractions), and a second difference of measured angles
  // is noisy; the same motion gives +1.
  EXPECT_LT(corr, -0.4);

  std::vector<KeyLock> target;
  ASSERT_TRUE(split_locks(target, hair_test::draw_keys(hair_test::hanging())->cview(), 1));
  IntervalPlan by_order, first_only;
  CloneSettings cs;
  ASSERT_TRUE(build_clone_plan(by_order, target, 1, tracks, cs, HairParams{}));
  cs.reference_lock = 1;
  ASSERT_TRUE(build_clone_plan(first_only, target, 1, tracks, cs, HairParams{}));
  // The first lock is the same either way; the second follows the mirrored lock.
  const auto tip = [](const IntervalPlan& p, size_t l, int f) { return p.locks[l]->motion->joints[size_t(f)].back(); };
  EXPECT_EQ((tip(by_order, 0, 4) - tip(first_only, 0, 4)).norm(), 0.0);
  const double dx_order = tip(by_order, 1, 4).x() - tip(by_order, 1, 0).x();
  const double dx_first = tip(first_only, 1, 4).x() - tip(first_only, 1, 0).x();
  EXPECT_LT(dx_order * dx_first, 0) << dx_order << " " << dx_first;
}

namespace {

// An instance in Clone motion mode, its Reference connected when given.
struct CloneNode : hair_test::Node {
  CloneNode(const hair_test::Frames& keys, const hair_test::Frames* ref, bool strict = false, unsigned threads = 1)
      : Node(keys, strict, threads, ref) {
    if (fx && !fx->set_value("mode", 1).is_ok()) fx.reset();
  }
  Image render(double t, double scale = 1.0, std::string* error = nullptr) { return Node::render(t, 0, scale, error); }
};

std::vector<std::shared_ptr<const Image>> one_key(int frames) {
  std::vector<std::shared_ptr<const Image>> k(size_t(frames), nullptr);
  k[0] = hair_test::draw_keys(hair_test::hanging());
  return k;
}

using hair_test::max_diff;
using hair_test::same;

}  // namespace

TEST(CloneMotionNode, KeyThenMotionInAnyOrderAndThreadCount) {
  const auto ref = reference(10);
  const auto keys = one_key(10);
  CloneNode forward(keys, &ref), backward(keys, &ref, true, 2);
  ASSERT_TRUE(forward.fx && backward.fx);
  std::vector<Image> a, b(10);
  for (int t = 1; t <= 10; ++t) a.push_back(forward.render(t));
  for (int t = 10; t >= 1; --t) b[size_t(t - 1)] = backward.render(t);
  for (int t = 1; t <= 10; ++t) {
    ASSERT_TRUE(a[size_t(t - 1)].view().valid() && b[size_t(t - 1)].view().valid()) << t;
    EXPECT_TRUE(same(a[size_t(t - 1)], b[size_t(t - 1)])) << "frame " << t;
  }
  EXPECT_EQ(max_diff(a[0], keys[0]->cview()), 0) << "at the key frame: the key";
  EXPECT_GT(max_diff(a[5], keys[0]->cview()), 0.5) << "later: the locks move";
  // Past the reference's last frame the last pose holds.
  const Image after = forward.render(14);
  ASSERT_TRUE(after.view().valid());
  EXPECT_TRUE(same(after, a[9]));
}

TEST(CloneMotionNode, RenderScaleHalvesTheFrame) {
  const auto ref = reference(10);
  CloneNode n(one_key(10), &ref);
  ASSERT_TRUE(n.fx);
  const Image full = n.render(7), half = n.render(7, 0.5);
  ASSERT_TRUE(full.view().valid() && half.view().valid());
  EXPECT_EQ(half.bounds().width(), 80);
  int either = 0;
  const double overlap = hair_test::half_scale_overlap(full, half, &either);
  ASSERT_GT(either, 100);
  EXPECT_GT(overlap, 0.6);
}

TEST(CloneMotionNode, TorqueFileRoundTripsAndBadFilesAreNamed) {
  const fs::path dir = fs::path(CELFX_TEST_OUT) / "hair_clone_node";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto ref = reference(10);
  const auto keys = one_key(10);
  const std::string file = (dir / "sway.torque.json").string();
  CloneNode measured(keys, &ref);
  ASSERT_TRUE(measured.fx);
  ASSERT_TRUE(measured.fx->set_value("saveTorques", file).is_ok());
  const Image m6 = measured.render(6);
  ASSERT_TRUE(m6.view().valid());
  motion_clone::TorqueTrack track;
  ASSERT_TRUE(motion_clone::read_torque_file(track, file));
  EXPECT_EQ(track.frames(), 10);

  CloneNode loaded(keys, nullptr);  // no Reference: the file replaces it
  ASSERT_TRUE(loaded.fx);
  std::string err;
  EXPECT_FALSE(loaded.render(6, 1.0, &err).view().valid());
  EXPECT_NE(err.find("Clone motion needs a Reference"), std::string::npos) << err;
  ASSERT_TRUE(loaded.fx->set_value("loadTorques", file).is_ok());
  const Image l6 = loaded.render(6);
  ASSERT_TRUE(l6.view().valid());
  EXPECT_TRUE(same(m6, l6));

  {
    std::ofstream bad(dir / "bad.json");
    bad << "{\"format\": \"celfx.torque_track\", \"version\": 2}";
  }
  ASSERT_TRUE(loaded.fx->set_value("loadTorques", (dir / "bad.json").string()).is_ok());
  err.clear();
  EXPECT_FALSE(loaded.render(6, 1.0, &err).view().valid());
  EXPECT_NE(err.find("loadTorques: " + (dir / "bad.json").string()), std::string::npos) << err;
}

// celfx: a reference with a gap warns and renders; too few frames, too many
// control points or a missing torque file fail naming it and write nothing.
TEST(CloneMotionCli, BadReferencesExitNonZeroAndWriteNothing) {
  const fs::path dir = fs::path(CELFX_TEST_OUT) / "hair_clone_cli";
  fs::remove_all(dir);
  const std::string data = CELFX_TEST_DATA;
  fs::create_directories(dir / "gap");
  fs::create_directories(dir / "short");
  for (int f = 1; f <= 24; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "ref.%04d.exr", f);
    const fs::path src = fs::path(data) / "hair/reference" / name;
    if (f != 7 && f != 8) fs::copy_file(src, dir / "gap" / name);
    if (f <= 2) fs::copy_file(src, dir / "short" / name);
  }
  const std::string celfx = std::string(CELFX_BIN_DIR) + "/celfx --plugin-path " + CELFX_BUNDLE_DIR + " " + data +
                            "/hair/keys.####.exr --frames 1-12 --fx org.celfx.HairInbetween 'mode=Clone motion' ";
  auto run = [&](const std::string& name, const std::string& args) {
    const std::string cmd = celfx + args + " -o " + (dir / (name + ".####.exr")).string() + " > " +
                            (dir / (name + ".log")).string() + " 2>&1";
    return std::system(cmd.c_str());
  };
  auto wrote = [&](const std::string& name) {
    for (int f = 1; f <= 12; ++f) {
      char file[64];
      std::snprintf(file, sizeof file, "%s.%04d.exr", name.c_str(), f);
      if (fs::exists(dir / file)) return true;
    }
    return false;
  };
  EXPECT_EQ(run("gap", "--clip Reference=" + (dir / "gap/ref.####.exr").string()), 0) << slurp(dir / "gap.log");
  EXPECT_NE(slurp(dir / "gap.log").find("Reference lock 1 is missing on frames 7-8"), std::string::npos)
      << slurp(dir / "gap.log");
  EXPECT_TRUE(wrote("gap"));

  EXPECT_NE(run("short", "--clip Reference=" + (dir / "short/ref.####.exr").string()), 0);
  EXPECT_NE(slurp(dir / "short.log").find("Reference: 2 frames"), std::string::npos) << slurp(dir / "short.log");
  EXPECT_FALSE(wrote("short"));

  EXPECT_NE(run("control", "controlPoints=12 --clip Reference=" + data + "/hair/reference/ref.####.exr"), 0);
  EXPECT_NE(slurp(dir / "control.log").find("controlPoints: reference lock 1"), std::string::npos)
      << slurp(dir / "control.log");
  EXPECT_FALSE(wrote("control"));

  EXPECT_NE(run("nofile", "loadTorques=" + (dir / "none.json").string()), 0);
  EXPECT_NE(slurp(dir / "nofile.log").find((dir / "none.json").string()), std::string::npos)
      << slurp(dir / "nofile.log");
  EXPECT_FALSE(wrote("nofile"));
}
