// SPDX-License-Identifier: Apache-2.0
#pragma once
// HairInbetween's Collider clip as a linkage::Collider (core/linkage/
// collider.h): the head and body the locks must not enter, one matte per
// frame, moving as the matte moves.
//
// Each frame's matte (a channel > 0.5: inside) becomes a signed distance
// field over its coverage's box grown by a band: the exact Euclidean
// distance (core/skeleton's feature transform) from each pixel centre to
// the nearest pixel centre on the other side, less half a pixel so that
// the boundary is where the pixels meet; negative inside. Outside the box
// the distance is taken as the band (the contact test only asks whether it
// is below the capsule radius). The distance at a point is bilinear in
// space and linear in time between frames; its gradient is the bilinear
// field's. Memory: one float per pixel of each frame's box.
//
// Shapes: the mattes are render-scaled canonical images (y up); points and
// distances are full-resolution canonical pixels (the simulation's), frame
// i at time i * frame_time seconds.

#include <cstdint>
#include <memory>
#include <vector>

#include "core/image/image.h"
#include "core/linkage/collider.h"
#include "core/status.h"

namespace celfx::hair {

using Vec2 = Eigen::Vector2d;

/// One frame's field: `box` render-scaled pixels (empty: nothing covered),
/// `distance` over it row-major bottom-up, render-scaled pixels.
struct ColliderField {
  Roi box;
  std::vector<float> distance;
  float band = 0;  ///< the value outside the box
};

/// The field of channel `channel` of `matte` (which must have it) with a
/// band of `band` render-scaled pixels (> 0) around its coverage.
Status collider_field(ColliderField& out, ConstImageView matte, int channel, int band);

class MatteCollider final : public linkage::Collider {
 public:
  /// Frame i of `fields` at i * frame_time (> 0) seconds, at render scale
  /// `scale` (> 0). Null `out` when no field covers a pixel (no collider).
  static Status make(std::shared_ptr<const MatteCollider>& out,
                     std::vector<std::shared_ptr<const ColliderField>> fields, double frame_time, double scale);
  double distance(const Vec2& p, double t, Vec2& gradient) const override;

 private:
  std::vector<std::shared_ptr<const ColliderField>> fields_;  ///< shared with the node's cache of frames
  double frame_time_ = 1, scale_ = 1;
};

}  // namespace celfx::hair
