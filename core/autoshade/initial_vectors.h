// SPDX-License-Identifier: Apache-2.0
#pragma once
// Step 2: the sparse initial vectors n* of §4.1.31, and where they hold
// (the set Gamma of eqs. 4.1/4.2).
//
//  - Region boundaries (a region pixel with a 4-neighbour of another region
//    or of none; the frame border is not a boundary): the stroke is an
//    occluding contour, so n* is perpendicular to the nearest centreline
//    tangent, pointing out of the region (the side away from the region's
//    pixels within 3 pixels), with slope `magnitude`. Where no centreline is
//    near (flats meeting without a line), the direction is the outward one
//    alone.
//  - Interior strokes (centreline pixels with their whole 5x5 neighbourhood
//    in one region): perpendicular to the tangent toward the stroke's
//    convex side (sign of its total turning; right of the direction of
//    travel when straight), or parallel pointing down the image, slope
//    `interior_magnitude`.
//  - The kind of an interior stroke (§4.1.2, strokes.h) sets how its
//    vectors end (§4.1.31 assigns vectors "according to ... open, closed,
//    and connected"; the rule is ours): a free end (an end of an open
//    stroke, the loose end of a connected one) is where the drawn fold
//    fades into the surface, so the magnitude rises from 0 at a free end
//    to full over kFreeEndFade pixels of arc (or half the stroke, if
//    shorter): the fold has no step at its tip. An end at a junction
//    continues another stroke and keeps its full magnitude; a closed
//    stroke has no end. Strokes on a surface's boundary are occluding
//    contours whatever their kind (a gap in an outline is not a tip).
//  - Along each stroke the magnitude follows `pattern` of the arc fraction;
//    every vector is rotated by `rotation_deg`; on the stem of a T-junction
//    the magnitude is multiplied by 1 - damping * (1 - d / radius) within
//    arc length d < radius of the junction (Fig. 4-7).
//  - Hair (§4.1.5): tangents along the skeletons of the hair matte's locks
//    (hair_strokes.h), pointing from root to tip, slope hair_magnitude, on
//    skeleton pixels inside a region away from its boundary; they replace
//    interior-stroke vectors.
//  - Guides: a pixel with alpha > 0 sets n* = alpha * guide_magnitude in its
//    colour's direction (colour_wheel.h), replacing anything else there.
// The fidelity weight of eqs. 4.1/4.2 is the same, eta / 2, at every pixel
// of Gamma.

#include <cstdint>
#include <vector>

#include "core/autoshade/autoshade.h"
#include "core/autoshade/grid.h"
#include "core/autoshade/regions.h"
#include "core/autoshade/strokes.h"

namespace celfx::autoshade {

struct InitialVectors {
  std::vector<float> n1, n2;     ///< n* where weight > 0, else 0
  std::vector<float> weight;     ///< eta / 2 on Gamma, 0 elsewhere
  int64_t count = 0;             ///< pixels of Gamma
};

/// Arc length over which an interior stroke's magnitude rises from its free end.
inline constexpr float kFreeEndFade = 10.0f;

/// The factor of a stroke's kind at point p: 0 at a free end, rising
/// linearly to 1 over `fade` pixels of arc (or half the stroke); 1 on
/// closed strokes and at ends on a junction.
float stroke_end_factor(const Stroke& st, size_t p, float fade);

/// The factor of `pattern` at arc fraction s in [0, 1].
float magnitude_pattern(MagnitudePattern pattern, float s);

/// Multiplier of a stroke point's magnitude from the T-junctions of `set`
/// (1 away from every stem), per stroke and point.
std::vector<std::vector<float>> tjunction_damping(const StrokeSet& set, float damping, float radius);

/// `hair_lines`: the hair locks' skeletons (hair_strokes.h; may be empty);
/// `guides`: optional view on the grid's bounds (invalid = none).
InitialVectors assign_initial_vectors(const Regions& regions, const StrokeSet& strokes, const StrokeSet& hair_lines,
                                      ConstImageView guides, const AutoShadeGeometryParams& params);

}  // namespace celfx::autoshade
