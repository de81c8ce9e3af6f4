// SPDX-License-Identifier: Apache-2.0
#pragma once
// The joints of a forked lock as a tree (thesis Fig. 3-11): the trunk's
// joints (Skeleton::joints, DCE of the trunk, §3.2.21), and each pruned
// branch of the skeleton that leaves the trunk as a child chain of joints
// hanging from the trunk joint nearest to where it leaves. What
// core/linkage's tree_from_joints builds the lock's linkage from.
//
// Output convention (core/linkage/chain.h's): n links, n + 1 points; point
// 0 is the root (the trunk's first joint) and point i + 1 the END of link
// i; link i runs from point parent[i] + 1 (point 0 where parent[i] = -1)
// to point i + 1. The trunk comes first: its J joints are points 0..J-1,
// its links 0..J-2 a serial chain (parent[i] = i - 1); then each branch's
// links, in the order of Skeleton::branches, the first hanging from the
// trunk link that ends at the attachment joint (parent = joint - 1, -1 at
// the root), each next one from the one before.

#include <vector>

#include "core/skeleton/skeleton.h"
#include "core/status.h"

namespace celfx::skeleton {

struct LockTreeParams {
  /// A pruned branch becomes a child chain when it is longer than this
  /// fraction of the trunk's length (shorter ones are the lock's outline,
  /// not a fork). In (0, 1].
  double min_branch_fraction = 0.25;
  /// A branch leaves the trunk when one of its ends (a junction of the
  /// skeleton) is within this many pixels of the trunk: the trunk is
  /// smoothed and re-aimed off the grid the branches lie on.
  double attach_tolerance = 3.0;
  /// The branch's joints are spaced evenly along it, about this far apart
  /// (px); 0: the trunk's mean link length, so a branch's links match the
  /// trunk's.
  double branch_link_length = 0;
};

/// One child chain of the tree.
struct LockBranch {
  int attach_joint = 0;   ///< the trunk joint (point index) it hangs from
  int first_link = 0;     ///< its first link (index into parent)
  int links = 0;          ///< its number of links
  int skeleton_branch = 0;  ///< index into Skeleton::branches
  Vec2 fork{0, 0};        ///< where the skeleton branch leaves the trunk
  double length = 0;      ///< of the skeleton branch, px
};

struct LockTree {
  Polyline points;            ///< n + 1, the convention above
  std::vector<int> parent;    ///< n
  std::vector<LockBranch> branches;
};

/// The lock's tree of joints from its skeleton `s` (extract_skeleton's).
/// Fails when `s` has fewer than two joints or `params` is out of range.
/// A plain lock (no branch long enough) gives its trunk's joints alone.
Status lock_tree_joints(LockTree& out, const Skeleton& s, const LockTreeParams& params = {});

/// The same tree in another drawing of the lock (key B of an interval):
/// `b`'s skeleton with its trunk joints `b_joints` (key A's resampled onto
/// it, so the trunk's points correspond one to one), and each of `a`'s
/// branches matched to one of `b`'s (lock_tree_joints of `b` at those
/// joints): the branch hanging nearest the same trunk joint on the same
/// side, resampled at `a`'s branch joints' fractions. So `out` has `a`'s
/// parent array, point for point. `matched` is false (and `out` empty)
/// when the drawings fork differently (another number of branches, or a
/// branch with no partner on its side): the caller then moves the lock
/// along its trunk.
Status corresponding_tree(LockTree& out, bool& matched, const LockTree& a, const Skeleton& b, const Polyline& b_joints,
                          const LockTreeParams& params = {});

/// Each link's half-width (tree_link_radii[i], pixels): the trunk's links
/// link_radii's, a branch's links that of the trunk link they hang from
/// (the skeleton keeps no radius along its branches).
std::vector<double> tree_link_radii(const Skeleton& s, const LockTree& t);

}  // namespace celfx::skeleton
