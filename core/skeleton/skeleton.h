// SPDX-License-Identifier: Apache-2.0
#pragma once
// core/skeleton: the skeleton of a hair lock (thesis §3.2.21), after Bai,
// Latecki & Liu 2007 — the trunk and joints of the serial linkage that
// HairInbetween simulates, and the lock strokes AutoShade shades (§4.1.5).
//
// Rules every function of the module follows (as core/algo/algo.h's):
//  - The destination comes first, the inputs after it; the result is a
//    Status whose message names the bad argument.
//  - Coordinates are the canonical pixel frame (core/image/roi.h): x right,
//    y UP. A pixel (x, y) stands for its centre (x + 0.5, y + 0.5): the
//    contour and the branches are such centres; the trunk (and the joints
//    on it) is smoothed, off the grid.
//  - Results are deterministic: ties are broken by index or scan order,
//    never by addresses or thread timing. Nothing here uses threads; call
//    it from as many as you like (no shared state).
//
// Pipeline of extract_skeleton:
//  1. the mask (channel > 0.5) or the rasterised polygon; its largest
//     8-connected component, holes filled (mask_grid.h);
//  2. DCE of the boundary polygon, the contour partition (dce.h, eq. 3-10);
//  3. EDT to the contour with the nearest contour cell of every cell
//     (distance_transform.h);
//  4. skeleton growing from the EDT maximum, keeping cells whose generating
//     points lie on two different partition segments (skeleton_growing.h);
//  5. DSE pruning by reconstruction area (dse.h, eqs. 3-11, 3-12);
//  6. the trunk: the longest path of what is left, root first
//     (skeleton_graph.h). The medial axis stops short of the ends and, at
//     a blunt end (a cut root), forks to the corners; so each end is
//     re-aimed along the trunk's direction out to the boundary, and the
//     pixel staircase smoothed: the two keys of a lock then agree. An end
//     stays a pixel inside the contour, so a pointed tip's trunk stops
//     where the lock is about 4 px wide, unless tip_width carries it on
//     along the centre of the alpha's cross-sections (and root_on_alpha
//     puts a contour root on the alpha's 0.5 line);
//  7. DCE again on the trunk: the joints of the serial linkage; a link
//     shorter than half the mean link (DCE keeps any sharp turn, even a
//     two-pixel thinning hook) is merged and the longest link split
//     instead, so the joint count stays as asked.
// A forked lock's branches become child chains of those joints in
// lock_tree.h (Fig. 3-11's tree linkage).

#include <optional>
#include <vector>

#include "core/image/image.h"
#include "core/skeleton/dce.h"
#include "core/skeleton/dse.h"
#include "core/skeleton/mask_grid.h"
#include "core/skeleton/polyline.h"
#include "core/status.h"

namespace celfx::skeleton {

struct SkeletonParams {
  /// Vertices DCE keeps of the contour (step 2); more vertices, more
  /// branches before pruning. DCE also stops once the polygon is convex
  /// and no zero-relevance (collinear) vertex is left.
  int partition_vertices = 12;
  /// DSE's largest area loss per removed branch (step 5), 1 - w_i.
  double prune_area_loss = 0.02;
  /// Joints of the linkage (step 7), root and tip included; >= 2.
  int joint_count = 8;
  /// Where the lock is rooted (the head): the trunk end nearer to it comes
  /// first. Without one, the thicker end (larger mean EDT radius over its
  /// first tenth) is the root: locks taper to their tips.
  std::optional<Vec2> root_hint;
  /// The lock's root, where it hangs from the head: the trunk then starts
  /// exactly there, so the first joint is this point. The trunk's end
  /// nearer it comes first (as root_hint, which it replaces), the trunk is
  /// cut at its point nearest the root, and a straight run of about one
  /// point per pixel joins the root to that point. Meant for a point in the
  /// lock (a cell of the mask); see root_on_contour.
  std::optional<Vec2> root;
  /// With root: the root is the contour point (boundary cell centre)
  /// nearest to `root` instead of `root` itself (HairInbetween's automatic
  /// root: the contour point nearest the head anchor).
  bool root_on_contour = false;
  /// > 0, with a mask image (not a polygon): the tip is carried on along
  /// the lock's centre line past where the medial axis and the re-aimed end
  /// stop (step 6), while a cross-section of the image's channel holds this
  /// many pixels of ink (its alpha summed across the lock). Meant for
  /// HairInbetween, whose keys may be a proxy's: the ink and its centre
  /// survive a box filter, a thresholded width does not. 0: off.
  double tip_width = 0;
  /// With root_on_contour and a mask image: the root is the point of the
  /// image's 0.5 line (bilinear) nearest `root`, half a pixel inside it,
  /// instead of the nearest boundary cell's centre, which moves by whole
  /// pixels with the drawing's sampling.
  bool root_on_alpha = false;
};

struct Skeleton {
  Polyline contour;                   ///< boundary cell centres, closed polygon
  std::vector<int> contour_partition; ///< indices into contour kept by DCE
  std::vector<Polyline> branches;     ///< the pruned skeleton, node to node
  Polyline trunk;                     ///< root to tip, about one point per pixel, smoothed
  std::vector<double> trunk_radius;   ///< EDT radius at each trunk point's cell (pixels)
  Vec2 root{0, 0};                    ///< trunk.front(): params.root where one was given
  /// With params.root: the trunk as grown, before re-rooting, and the index
  /// into it where the root's run joins it (what corresponding_root maps).
  Polyline grown_trunk;
  int root_joins = 0;
  Polyline joints;                    ///< DCE of the trunk, root first; joint_count
                                      ///< of them (fewer only when the trunk has fewer points)
  std::vector<int> joint_trunk_index; ///< index into trunk of each joint
  DseReport pruning;                  ///< what DSE removed
};

/// The point of another drawing of the same lock (`b`, its skeleton grown
/// without a root) that corresponds to `a`'s root: `a`'s root in the frame
/// of its grown trunk where the root's run joins it (the arclength fraction
/// there, and the offset along and across the trunk's direction), placed at
/// the same fraction of `b`'s trunk in `b`'s frame. Two keys of a lock then
/// hang from the same place on it. `a` must have been grown with a root.
Vec2 corresponding_root(const Skeleton& a, const Skeleton& b);

/// The lock's half-width along each link of `s`'s joints (joints.size() -
/// 1 values, pixels): the mean EDT radius (trunk_radius) over the trunk
/// points from the link's first joint to its last. The capsule a collider
/// keeps out (core/linkage/collider.h).
std::vector<double> link_radii(const Skeleton& s);

/// The skeleton of the pixels of `mask` whose channel `channel` is > 0.5.
/// Fails on an empty mask, a bad channel or bad parameters.
Status extract_skeleton(Skeleton& out, ConstImageView mask, int channel, const SkeletonParams& params = {});

/// The skeleton of the closed polygon `contour` (canonical frame), which
/// is rasterised at pixel centres first (§3.2.21 rasterises the lock's
/// vector contour the same way).
Status extract_skeleton(Skeleton& out, const Polyline& contour, const SkeletonParams& params = {});

/// Steps 2-7 on a prepared grid (what both overloads call).
Status extract_skeleton(Skeleton& out, const MaskGrid& grid, const SkeletonParams& params = {});

}  // namespace celfx::skeleton
