// SPDX-License-Identifier: Apache-2.0
// lock_tree_joints: the tree of joints of a forked lock (Fig. 3-11), on
// rasterised masks of capsules (a stem and arms of known axes): a Y (the
// trunk runs the stem and one arm, the other arm is one branch), a fork of
// three arms (two branches), a plain lock (none); the output in
// core/linkage's point convention, which tree_from_joints accepts.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/linkage/chain.h"
#include "core/skeleton/lock_tree.h"
#include "skeleton_test_util.h"

using namespace celfx;
using namespace celfx::skeleton;
using namespace celfx::skeleton::testing;

namespace {
// Inside the capsule of radius r around the segment a-b.
bool in_capsule(double x, double y, Vec2 a, Vec2 b, double r) {
  const Vec2 p(x, y), ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm() <= r;
}

using Segment = std::pair<Vec2, Vec2>;

// The skeleton (rooted at the first segment's start) of the union of
// capsules around `segs`, radii `radii`.
Skeleton skeleton_of(const std::vector<Segment>& segs, const std::vector<double>& radii) {
  const Image m = mask_of(Roi(0, 0, 160, 200), [&](double x, double y) {
    for (size_t k = 0; k < segs.size(); ++k)
      if (in_capsule(x, y, segs[k].first, segs[k].second, radii[k])) return true;
    return false;
  });
  SkeletonParams sp;
  sp.root = segs[0].first;
  Skeleton s;
  EXPECT_TRUE(extract_skeleton(s, m.cview(), 0, sp));
  return s;
}

double distance_to_segment(const Vec2& p, const Segment& s) {
  const Vec2 ab = s.second - s.first;
  const double t = std::clamp((p - s.first).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (s.first + t * ab)).norm();
}

// The trunk joint nearest `p`, by the geometry alone.
int nearest_joint(const Skeleton& s, const Vec2& p) {
  int best = 0;
  for (size_t k = 1; k < s.joints.size(); ++k)
    if ((s.joints[k] - p).norm() < (s.joints[size_t(best)] - p).norm()) best = int(k);
  return best;
}

// The tree's shape: the trunk's joints first as a serial chain, every
// parent earlier, and core/linkage builds a linkage from it.
void expect_valid_tree(const LockTree& t, const Skeleton& s) {
  ASSERT_EQ(t.points.size(), t.parent.size() + 1);
  for (size_t k = 0; k < s.joints.size(); ++k) EXPECT_EQ(t.points[k], s.joints[k]);
  for (size_t i = 0; i < t.parent.size(); ++i) {
    EXPECT_LT(t.parent[i], int(i));
    EXPECT_GE(t.parent[i], -1);
    if (i + 1 < s.joints.size()) {
      EXPECT_EQ(t.parent[i], int(i) - 1);
    }
  }
  linkage::LinkTree tree;
  Eigen::VectorXd q;
  EXPECT_TRUE(linkage::tree_from_joints(tree, q, t.points, t.parent, 0.0, 2.0, 1.0));
}

// Branch `b` runs along the arm `arm` (its joints within the arm's radius
// of its axis) out to near the arm's end, hangs from trunk joint `joint`,
// its links a chain and about the trunk's mean link long.
void expect_branch_along(const LockTree& t, const Skeleton& s, const LockBranch& b, const Segment& arm, double radius,
                         int joint) {
  EXPECT_EQ(b.attach_joint, joint);
  ASSERT_GE(b.links, 1);
  EXPECT_EQ(t.parent[size_t(b.first_link)], joint - 1);
  for (int k = 1; k < b.links; ++k) EXPECT_EQ(t.parent[size_t(b.first_link + k)], b.first_link + k - 1);
  for (int k = 0; k < b.links; ++k) EXPECT_LT(distance_to_segment(t.points[size_t(b.first_link + k + 1)], arm), radius);
  EXPECT_LT((t.points[size_t(b.first_link + b.links)] - arm.second).norm(), 2 * radius);
  const double mean_link = polyline_length(s.trunk) / double(s.joints.size() - 1);
  for (int k = 1; k < b.links; ++k) {
    const double l = (t.points[size_t(b.first_link + k + 1)] - t.points[size_t(b.first_link + k)]).norm();
    EXPECT_GT(l, 0.5 * mean_link);
    EXPECT_LT(l, 1.5 * mean_link);
  }
}

}  // namespace

// A Y: a stem of 85 px from the root down to the fork at (70, 100), two
// arms of about 70 px. The trunk (the longest path) runs the stem and the
// longer arm; the other arm is the one branch that leaves it, and it hangs
// from the trunk joint nearest the fork, as does the trunk's own next link:
// both arms start at that joint.
TEST(LockTree, YLockHasItsOtherArmAsBranchAtTheFork) {
  const Vec2 fork(70, 100);
  const Segment stem{Vec2(70, 185), fork}, left{fork, Vec2(35, 40)}, right{fork, Vec2(110, 45)};
  const Skeleton s = skeleton_of({stem, left, right}, {8, 5, 5});
  LockTree t;
  ASSERT_TRUE(lock_tree_joints(t, s));
  expect_valid_tree(t, s);
  ASSERT_EQ(t.branches.size(), 1u);
  const int joint = nearest_joint(s, fork);
  EXPECT_LT((s.joints[size_t(joint)] - fork).norm(), 5.0);
  // The trunk takes the right arm (the longer), the branch the left.
  EXPECT_LT(distance_to_segment(s.joints.back(), right), 5.0);
  expect_branch_along(t, s, t.branches[0], left, 5.0, joint);
  // A threshold above the branch's share of the trunk leaves the trunk alone.
  LockTreeParams strict;
  strict.min_branch_fraction = 0.9;
  ASSERT_TRUE(lock_tree_joints(t, s, strict));
  EXPECT_TRUE(t.branches.empty());
  EXPECT_EQ(t.points, s.joints);
}

// A fork of three arms from the stem's end: the trunk runs the stem and the
// longest arm, and the two other arms are found as branches, each hanging
// from the trunk joint nearest the fork.
TEST(LockTree, ThreeArmedForkHasTwoBranches) {
  const Vec2 fork(70, 100);
  const Segment stem{Vec2(70, 185), fork}, left{fork, Vec2(30, 45)}, mid{fork, Vec2(72, 20)},
      right{fork, Vec2(115, 45)};
  const Skeleton s = skeleton_of({stem, left, mid, right}, {8, 5, 5, 5});
  LockTree t;
  ASSERT_TRUE(lock_tree_joints(t, s));
  expect_valid_tree(t, s);
  ASSERT_EQ(t.branches.size(), 2u);
  const int joint = nearest_joint(s, fork);
  EXPECT_LT((s.joints[size_t(joint)] - fork).norm(), 8.0);
  EXPECT_LT(distance_to_segment(s.joints.back(), right), 5.0);
  // Which branch is which arm: by its tip.
  for (const LockBranch& b : t.branches) {
    const Vec2 tip = t.points[size_t(b.first_link + b.links)];
    const Segment& arm = (tip - left.second).norm() < (tip - mid.second).norm() ? left : mid;
    expect_branch_along(t, s, b, arm, 5.0, joint);
  }
  EXPECT_NE(t.points[size_t(t.branches[0].first_link + t.branches[0].links)],
            t.points[size_t(t.branches[1].first_link + t.branches[1].links)]);
}

// A plain lock: no branch; the tree is the trunk's serial chain.
TEST(LockTree, PlainLockIsItsTrunk) {
  const Skeleton s = skeleton_of({{Vec2(70, 185), Vec2(72, 20)}}, {7});
  LockTree t;
  ASSERT_TRUE(lock_tree_joints(t, s));
  EXPECT_TRUE(t.branches.empty());
  EXPECT_EQ(t.points, s.joints);
  ASSERT_EQ(t.parent.size(), s.joints.size() - 1);
  for (size_t i = 0; i < t.parent.size(); ++i) EXPECT_EQ(t.parent[i], int(i) - 1);
}

TEST(LockTree, NamesBadArguments) {
  LockTree t;
  const Status empty = lock_tree_joints(t, Skeleton{});
  EXPECT_FALSE(empty);
  EXPECT_NE(empty.message().find("s:"), std::string::npos) << empty.message();
  const Skeleton s = skeleton_of({{Vec2(70, 185), Vec2(72, 20)}}, {7});
  LockTreeParams p;
  p.min_branch_fraction = 0;
  const Status bad = lock_tree_joints(t, s, p);
  EXPECT_FALSE(bad);
  EXPECT_NE(bad.message().find("min_branch_fraction"), std::string::npos) << bad.message();
}


// Key B of an interval: a Y swung 0.2 rad about its root. Its tree
// corresponds to key A's point for point (a's parents), the branch's
// points along B's own left arm; a key B that does not fork (the left arm
// not drawn) does not correspond, so the lock moves along its trunk.
TEST(LockTree, CorrespondingTreeFollowsTheSameArmInKeyB) {
  // Arms of 47 and 72 px, so that the trunk takes the right one in both.
  const Vec2 root(70, 185), fork(70, 100);
  const Segment stem{root, fork}, left{fork, Vec2(45, 60)}, right{fork, Vec2(110, 40)};
  const Skeleton sa = skeleton_of({stem, left, right}, {8, 5, 5});
  auto swung = [&](const Vec2& p) -> Vec2 {
    const double c = std::cos(0.2), s = std::sin(0.2);
    const Vec2 d = p - root;
    return root + Vec2(c * d.x() - s * d.y(), s * d.x() + c * d.y());
  };
  const Segment stem_b{root, swung(fork)}, left_b{swung(fork), swung(left.second)},
      right_b{swung(fork), swung(right.second)};
  const Skeleton sb = skeleton_of({stem_b, left_b, right_b}, {8, 5, 5});
  LockTree ta, tb;
  ASSERT_TRUE(lock_tree_joints(ta, sa));
  ASSERT_EQ(ta.branches.size(), 1u);
  const Polyline jb = resample_at_fractions(sb.trunk, arclength_fractions(sa.joints));
  bool matched = false;
  ASSERT_TRUE(corresponding_tree(tb, matched, ta, sb, jb));
  ASSERT_TRUE(matched);
  EXPECT_EQ(tb.parent, ta.parent);
  ASSERT_EQ(tb.points.size(), ta.points.size());
  for (size_t k = 0; k < jb.size(); ++k) EXPECT_EQ(tb.points[k], jb[k]);
  const LockBranch& b = ta.branches[0];
  for (int k = 0; k < b.links; ++k)
    EXPECT_LT(distance_to_segment(tb.points[size_t(b.first_link + k + 1)], left_b), 5.0) << "branch point " << k;
  EXPECT_LT((tb.points.back() - left_b.second).norm(), 10.0) << "the branch reaches B's arm's end";
  // The radii: one per link, the branch's from the trunk link it hangs from.
  const std::vector<double> r = tree_link_radii(sa, ta);
  ASSERT_EQ(r.size(), ta.parent.size());
  EXPECT_EQ(r[size_t(b.first_link)], r[size_t(b.attach_joint - 1)]);

  const Skeleton plain = skeleton_of({stem_b, right_b}, {8, 5});
  const Polyline jp = resample_at_fractions(plain.trunk, arclength_fractions(sa.joints));
  ASSERT_TRUE(corresponding_tree(tb, matched, ta, plain, jp));
  EXPECT_FALSE(matched);
  EXPECT_TRUE(tb.points.empty());
}
