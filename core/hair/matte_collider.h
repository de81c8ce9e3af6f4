// SPDX-License-Identifier: Apache-2.0
#pragma once
// HairInbetween's Collider clip as a linkage::Collider (core/linkage/
// collider.h): the head and body the locks must not enter, one matte per
// frame, moving as the matte moves.
//
// Each frame's matte (a channel > 0.5: inside) becomes a signed distance
// field over a box, the exact Euclidean distance (core/skeleton's feature
// transform) from each pixel centre to the nearest pixel centre on the
// other side, less half a pixel so that the boundary is where the pixels
// meet: negative inside. The distance at a point is bilinear in space and
// linear in time between the frames; its gradient is the bilinear field's.
// Outside the box (where no lock reaches, collider_reach) there is no
// collider.
//
// Shapes: the mattes are render-scaled canonical images (y up); points,
// distances and the box are full-resolution canonical pixels (the
// simulation's), frame i at time i * frame_time seconds.

#include <cstdint>
#include <memory>
#include <vector>

#include "core/hair/locks.h"
#include "core/image/image.h"
#include "core/linkage/collider.h"
#include "core/status.h"

namespace celfx::hair {

class MatteCollider final : public linkage::Collider {
 public:
  double distance(const Vec2& p, double t, Vec2& gradient) const override;
  /// Identifies the collider (its mattes, box, scale and timing): what the
  /// plan and simulation caches key on.
  std::uint64_t hash() const { return hash_; }
  int frames() const { return int(field_.size()); }

 private:
  friend Status build_matte_collider(std::shared_ptr<const MatteCollider>&, const std::vector<ConstImageView>&, int,
                                     double, double, const Roi&, int);
  Roi box_;            ///< render-scaled pixels of the fields
  double scale_ = 1;   ///< render scale
  double frame_time_ = 1;
  std::vector<std::vector<float>> field_;  ///< per frame, box_ row-major bottom-up, render-scaled px
  std::uint64_t hash_ = 0;
};

/// The collider of `mattes` (frame i at i * frame_time; channel `channel`
/// of each, which must have it), over `reach` (full-resolution), built on
/// `threads` threads. Null when no matte covers a pixel of the reach (no
/// collider). Fails on no frames, a channel a matte lacks or a bad scale or
/// frame time.
Status build_matte_collider(std::shared_ptr<const MatteCollider>& out, const std::vector<ConstImageView>& mattes,
                            int channel, double frame_time, double scale, const Roi& reach, int threads);

/// Where `locks` (render-scaled, at render scale `scale`) can reach with
/// the head on `head` (full-resolution points; empty: still): the box of
/// their pixels grown by the largest lock's diagonal, swept along the
/// head's path, in full-resolution pixels.
Roi collider_reach(const std::vector<KeyLock>& locks, double scale, const std::vector<Vec2>& head);

}  // namespace celfx::hair
