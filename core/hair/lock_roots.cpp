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

namespace {

// Every coordinate of a skeleton times `k` (radii too): a skeleton grown at
// one resolution, expressed at another.
skeleton::Skeleton scaled_skeleton(skeleton::Skeleton s, double k) {
  auto scale_line = [k](skeleton::Polyline& line) {
    for (Vec2& p : line) p *= k;
  };
  scale_line(s.contour);
  for (skeleton::Polyline& b : s.branches) scale_line(b);
  scale_line(s.trunk);
  for (double& r : s.trunk_radius) r *= k;
  s.root *= k;
  scale_line(s.grown_trunk);
  scale_line(s.joints);
  return s;
}

// The lock's alpha brought back to full resolution from a proxy at render
// scale `scale` < 1: each full-resolution pixel centre samples the proxy's
// alpha bilinearly (pixel centres at i + 0.5, zero outside the lock's box).
Image full_resolution_alpha(const KeyLock& lock, double scale) {
  const Roi& b = lock.pixels.bounds();
  const Roi full(int(std::floor(b.x1 / scale)), int(std::floor(b.y1 / scale)), int(std::ceil(b.x2 / scale)),
                 int(std::ceil(b.y2 / scale)));
  Image out(full, 1);
  const ConstImageView px = lock.pixels.cview();
  for (int y = full.y1; y < full.y2; ++y)
    for (int x = full.x1; x < full.x2; ++x) out.pixel(x, y)[0] = float(sample_bilinear(px, 3, (x + 0.5) * scale, (y + 0.5) * scale));
  return out;
}

}  // namespace

// The lock's tip ends where less than this much ink (pixels of alpha) lies
// across it: past the medial axis's end, well above what a proxy's box
// filter blurs (test_render_scale.cpp measured 1, 1.5, 2, 2.5 and 3).
constexpr double kTipWidth = 2.0;

Status rooted_skeleton(skeleton::Skeleton& out, const KeyLock& lock, const SkeletonRoot& root, int joint_count,
                       double scale) {
  if (scale < 1 && scale > 0) {
    // A proxy: the skeleton is grown at full resolution and brought back,
    // so that its ends and the joints DCE picks are those of the full-size
    // render, not of a drawing scale times as coarse.
    const Image full = full_resolution_alpha(lock, scale);
    KeyLock full_lock;
    full_lock.mask = image_copy(full.cview());
    SkeletonRoot full_root = root;
    if (full_root.given) *full_root.given /= scale;
    full_root.anchor /= scale;
    skeleton::Skeleton follow;
    if (root.follow) {
      follow = scaled_skeleton(*root.follow, 1 / scale);
      full_root.follow = &follow;
    }
    skeleton::Skeleton grown;
    if (Status s = rooted_skeleton(grown, full_lock, full_root, joint_count, 1); !s) return s;
    out = scaled_skeleton(std::move(grown), scale);
    return Status::ok();
  }
  // The alpha itself where the lock has one (the mask is its > 0.5): the
  // tip and the root are placed on its values (SkeletonParams::tip_width).
  const bool rgba = lock.pixels.nchannels() == 4;
  const ConstImageView alpha = rgba ? lock.pixels.cview() : lock.mask.cview();
  const int channel = rgba ? 3 : 0;
  skeleton::SkeletonParams sp;
  sp.joint_count = joint_count;
  // The ends placed on the alpha's values, not on the thresholded mask's
  // cells, so that a proxy's skeleton is the full-size one (the tip: while
  // 2 px of ink lie across the lock; test_render_scale.cpp).
  sp.tip_width = kTipWidth;
  sp.root_on_alpha = true;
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
    if (Status s = skeleton::extract_skeleton(g, alpha, channel, grown); !s) return s;
    set_root(skeleton::corresponding_root(*root.follow, g), root.follow_exact);
  } else {
    set_root(root.anchor, false);
  }
  return skeleton::extract_skeleton(out, alpha, channel, sp);
}

}  // namespace celfx::hair
