// SPDX-License-Identifier: Apache-2.0
#include "core/hair/lock_roots.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace celfx::hair {
namespace {

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

}  // namespace

Status check_lock_roots(const std::vector<LockRoot>& roots, const std::vector<std::string>& ids,
                        const std::string& keys) {
  for (const LockRoot& r : roots)
    if (std::find(ids.begin(), ids.end(), r.lock) == ids.end()) {
      std::string list;
      for (const std::string& id : ids) list += (list.empty() ? "" : ", ") + id;
      return Status::bad_param("lockRoots: no lock '" + r.lock + "' in " + keys + " (their locks: " + list + ")");
    }
  return Status::ok();
}

const LockRoot* given_root(const std::vector<LockRoot>& roots, const std::string& id, double frame) {
  const LockRoot* any = nullptr;
  for (const LockRoot& r : roots) {
    if (r.lock != id) continue;
    if (!r.any_key && r.key == frame) return &r;
    if (r.any_key && !any) any = &r;
  }
  return any;
}

Status check_root_on_lock(const LockRoot* root, const KeyLock& lock, size_t index, double frame, double scale) {
  if (!root) return Status::ok();
  // On the lock: within 2 px of its alpha > 0.5 pixels.
  const int x = int(std::floor(root->at.x())), y = int(std::floor(root->at.y()));
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const float* m = lock.mask.cview().pixel_checked(x + dx, y + dy);
      if (m && m[0] > 0.5f) return Status::ok();
    }
  return Status::bad_param("lockRoots: root (" + num(root->at.x() / scale) + ", " + num(root->at.y() / scale) +
                           ") of lock '" + root->lock + "' is outside the lock in key frame " + frame_name(frame) +
                           " (" + lock_name(lock, index, frame) + ", first pixel at " + point_text(lock.top_left) + ")");
}

Status rooted_skeleton(skeleton::Skeleton& out, const KeyLock& lock, const SkeletonRoot& root, int joint_count) {
  skeleton::SkeletonParams sp;
  sp.joint_count = joint_count;
  // A point inside the lock is the root itself when it is exact; otherwise
  // (or just off the lock) the contour point nearest it.
  auto set_root = [&sp, &lock](const Vec2& p, bool exact) {
    const float* m = lock.mask.cview().pixel_checked(int(std::floor(p.x())), int(std::floor(p.y())));
    sp.root = p;
    sp.root_on_contour = !(exact && m && m[0] > 0.5f);
  };
  if (root.given) {
    set_root(*root.given, true);
  } else if (root.follow) {
    skeleton::SkeletonParams grown = sp;
    grown.root_hint = root.anchor;
    skeleton::Skeleton g;
    if (Status s = skeleton::extract_skeleton(g, lock.mask.cview(), 0, grown); !s) return s;
    set_root(skeleton::corresponding_root(*root.follow, g), root.follow_exact);
  } else {
    set_root(root.anchor, false);
  }
  return skeleton::extract_skeleton(out, lock.mask.cview(), 0, sp);
}

}  // namespace celfx::hair
