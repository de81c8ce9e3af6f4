// SPDX-License-Identifier: Apache-2.0
#pragma once
// Where a lock's linkage starts: the root given by the user (lockRoots),
// else the contour point nearest the head anchor, or the place that
// corresponds to another drawing's root (thesis §3.2.2: the root is the
// lock's attachment to the head).

#include <optional>
#include <string>
#include <vector>

#include "core/hair/locks.h"
#include "core/skeleton/skeleton.h"

namespace celfx::hair {

/// A lock's root given by the user (lockRoots): the lock's trunk, and so
/// its linkage, starts at `at` (the contour point nearest it when `at` lies
/// just off the lock), instead of the contour point nearest the anchor.
struct LockRoot {
  std::string lock;   ///< a layer or SVG id, or "1", "2", ... for key A's alpha regions in reading order
  double key = 0;     ///< the key frame it applies to
  bool any_key = true;  ///< every key (key is then unused)
  Vec2 at{0, 0};      ///< render-scaled pixels, canonical (y up), as the anchor
};

/// Every lockRoots entry names one of `ids` (the locks of `keys`, e.g.
/// "key frames 1 and 13"); fails naming the entry and the locks there are.
Status check_lock_roots(const std::vector<LockRoot>& roots, const std::vector<std::string>& ids,
                        const std::string& keys);
/// The root given for lock `id` at key `frame`: an entry for that key
/// first, then one for every key; null when none.
const LockRoot* given_root(const std::vector<LockRoot>& roots, const std::string& id, double frame);
/// A given root lies on its lock (within 2 px of its alpha > 0.5); fails
/// naming the root (in full-resolution pixels: divided by `scale`), the lock
/// (`index` of the key at `frame`) and the key. A null root passes.
Status check_root_on_lock(const LockRoot* root, const KeyLock& lock, size_t index, double frame, double scale);

/// Where a lock's linkage starts (its trunk's first point).
struct SkeletonRoot {
  std::optional<Vec2> given;  ///< pinned here (inside the lock; just off it: the nearest contour point)
  Vec2 anchor{0, 0};          ///< otherwise the contour point nearest it, or with `follow`...
  /// ...the place on this lock that corresponds to `follow`'s root (another
  /// drawing of the same lock, grown with a root: skeleton::corresponding_root;
  /// this lock is first grown with `anchor` as its root hint).
  const skeleton::Skeleton* follow = nullptr;
  bool follow_exact = false;  ///< the corresponding point is the root itself when inside (follow's was given)
};

/// The lock's skeleton (core/skeleton) with `joint_count` joints, rooted at
/// `root`. The errors are extract_skeleton's.
///
/// `scale` < 1: the lock is a proxy at that render scale (its pixels, the
/// root, the anchor and `follow` are render-scaled, and so is the result),
/// but the skeleton is grown on its alpha brought back to full resolution
/// (bilinear, > 0.5), so the trunk's ends and the joints are those of the
/// full-size drawing to within what the proxy lost, not of a drawing
/// `scale` times as coarse (at 0.5 the trunk stopped short of the tips
/// and the in-betweens' contours moved up to 21 px).
Status rooted_skeleton(skeleton::Skeleton& out, const KeyLock& lock, const SkeletonRoot& root, int joint_count,
                       double scale = 1);

}  // namespace celfx::hair
