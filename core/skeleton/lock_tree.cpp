// SPDX-License-Identifier: Apache-2.0
#include "core/skeleton/lock_tree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace celfx::skeleton {

namespace {

// A branch whose points lie this close to the trunk is the trunk (the
// longest path is made of skeleton branches too): a cell's half diagonal
// plus the smoothing's shift.
constexpr double kOnTrunk = 1.5;

double distance_to_segment(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

double distance_to_polyline(const Vec2& p, const Polyline& line) {
  if (line.size() == 1) return (p - line[0]).norm();
  double best = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k + 1 < line.size(); ++k) best = std::min(best, distance_to_segment(p, line[k], line[k + 1]));
  return best;
}

}  // namespace

Status lock_tree_joints(LockTree& out, const Skeleton& s, const LockTreeParams& params) {
  if (s.joints.size() < 2 || s.trunk.size() < 2)
    return Status::bad_input("lock_tree_joints: s: the skeleton has " + std::to_string(s.joints.size()) +
                             " joints (needs two or more)");
  if (!(params.min_branch_fraction > 0 && params.min_branch_fraction <= 1))
    return Status::bad_param("lock_tree_joints: min_branch_fraction must lie in (0, 1]");
  if (!(params.attach_tolerance >= 0) || !std::isfinite(params.attach_tolerance))
    return Status::bad_param("lock_tree_joints: attach_tolerance must be >= 0");
  if (!(params.branch_link_length >= 0) || !std::isfinite(params.branch_link_length))
    return Status::bad_param("lock_tree_joints: branch_link_length must be >= 0");

  out = LockTree{};
  // The trunk, as the serial linkage has it.
  out.points = s.joints;
  for (size_t i = 0; i + 1 < s.joints.size(); ++i) out.parent.push_back(int(i) - 1);
  const double trunk_length = polyline_length(s.trunk);
  const double link = params.branch_link_length > 0 ? params.branch_link_length
                                                     : trunk_length / double(s.joints.size() - 1);

  for (size_t b = 0; b < s.branches.size(); ++b) {
    const Polyline& br = s.branches[b];
    if (br.size() < 2) continue;
    // Part of the trunk: most of its points on it.
    size_t on = 0;
    for (const Vec2& p : br) on += distance_to_polyline(p, s.trunk) <= kOnTrunk ? 1 : 0;
    if (2 * on > br.size()) continue;
    // It leaves the trunk at the end nearer it (a junction on the trunk);
    // a branch off another branch (neither end near) is not a fork of the
    // trunk's.
    const double d_front = distance_to_polyline(br.front(), s.trunk);
    const double d_back = distance_to_polyline(br.back(), s.trunk);
    const bool from_front = d_front <= d_back;
    if (std::min(d_front, d_back) > params.attach_tolerance) continue;
    const double length = polyline_length(br);
    if (!(length > params.min_branch_fraction * trunk_length)) continue;
    Polyline path = br;
    if (!from_front) std::reverse(path.begin(), path.end());

    LockBranch lb;
    lb.skeleton_branch = int(b);
    lb.fork = path.front();
    lb.length = length;
    // The trunk joint nearest the fork (the first on a tie).
    double best = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < s.joints.size(); ++k) {
      const double d = (s.joints[k] - lb.fork).norm();
      if (d < best) {
        best = d;
        lb.attach_joint = int(k);
      }
    }
    // Joints evenly spaced along the branch, the fork's replaced by the
    // attachment joint: m links of about `link` each.
    lb.links = std::max(1, int(std::lround(length / link)));
    lb.first_link = int(out.parent.size());
    std::vector<double> fractions;
    for (int k = 1; k <= lb.links; ++k) fractions.push_back(double(k) / double(lb.links));
    const Polyline joints = resample_at_fractions(path, fractions);
    for (int k = 0; k < lb.links; ++k) {
      out.parent.push_back(k == 0 ? lb.attach_joint - 1 : int(out.parent.size()) - 1);
      out.points.push_back(joints[size_t(k)]);
    }
    out.branches.push_back(lb);
  }
  return Status::ok();
}

namespace {

// The side of the trunk a branch leaves to: the sign of the turn from the
// trunk's direction at its attachment joint to the branch's chord.
int branch_side(const LockTree& t, const LockBranch& br) {
  const int j = br.attach_joint;
  const Vec2& at = t.points[size_t(j)];
  const Vec2 along = j > 0 ? at - t.points[size_t(j - 1)] : t.points[1] - at;
  const Vec2 chord = t.points[size_t(br.first_link + br.links)] - at;
  const double turn = along.x() * chord.y() - along.y() * chord.x();
  return turn >= 0 ? 1 : -1;
}

}  // namespace

Status corresponding_tree(LockTree& out, bool& matched, const LockTree& a, const Skeleton& b, const Polyline& b_joints,
                          const LockTreeParams& params) {
  out = LockTree{};
  matched = false;
  if (b_joints.size() < 2) return Status::bad_input("corresponding_tree: b_joints: under two joints");
  Skeleton at_b = b;
  at_b.joints = b_joints;
  LockTree own;
  if (Status s = lock_tree_joints(own, at_b, params); !s) return s;
  if (own.branches.size() != a.branches.size()) return Status::ok();
  out.points = b_joints;
  out.parent = a.parent;
  std::vector<char> taken(own.branches.size(), 0);
  for (const LockBranch& ab : a.branches) {
    const int side = branch_side(a, ab);
    int best = -1, best_gap = 0;
    for (size_t k = 0; k < own.branches.size(); ++k) {
      if (taken[k] || branch_side(own, own.branches[k]) != side) continue;
      const int gap = std::abs(own.branches[k].attach_joint - ab.attach_joint);
      if (best < 0 || gap < best_gap) best = int(k), best_gap = gap;
    }
    if (best < 0) {
      out = LockTree{};
      return Status::ok();
    }
    taken[size_t(best)] = 1;
    const LockBranch& bb = own.branches[size_t(best)];
    Polyline path = b.branches[size_t(bb.skeleton_branch)];
    if ((path.back() - bb.fork).norm() < (path.front() - bb.fork).norm()) std::reverse(path.begin(), path.end());
    std::vector<double> fractions;
    for (int k = 1; k <= ab.links; ++k) fractions.push_back(double(k) / double(ab.links));
    const Polyline joints = resample_at_fractions(path, fractions);
    LockBranch mb = bb;
    mb.attach_joint = ab.attach_joint;  // the parent array is a's
    mb.first_link = ab.first_link;
    mb.links = ab.links;
    for (const Vec2& p : joints) out.points.push_back(p);
    out.branches.push_back(mb);
  }
  matched = true;
  return Status::ok();
}

std::vector<double> tree_link_radii(const Skeleton& s, const LockTree& t) {
  std::vector<double> r = link_radii(s);
  const size_t trunk_links = r.size();
  for (size_t i = trunk_links; i < t.parent.size(); ++i) {
    int up = t.parent[i];
    while (up >= int(trunk_links)) up = t.parent[size_t(up)];
    r.push_back(trunk_links ? r[size_t(std::max(0, up))] : 0.0);
  }
  return r;
}

}  // namespace celfx::skeleton
