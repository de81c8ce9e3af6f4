// SPDX-License-Identifier: Apache-2.0
#pragma once
// Step 6 (§4.1.5): the skeletons of the hair locks as extra strokes, so that
// tangent vectors along them give hair its sharp shade edges (Fig. 4-15).
//
// Each 8-connected component of the Hair matte (last channel >= 0.5) is one
// lock; its skeleton is core/skeleton's extract_skeleton (DCE partition,
// EDT, skeleton growing, DSE pruning). Every branch of the pruned skeleton
// becomes a Stroke on the pixels it crosses, with tangents from the branch
// itself, pointing from its end deeper in the lock (farther from the
// contour: the root side) to its end nearer the contour (the tip). The
// trunk alone (one path through the lock) left a matte drawn as one piece,
// a cap with spikes, with tangents across the cap and none up the spikes
// (issue 18: N up the middle spike went from 0.13 to 0.62). Locks smaller
// than `min_pixels`, or whose skeleton cannot be formed, add nothing.

#include "core/autoshade/grid.h"
#include "core/autoshade/strokes.h"
#include "core/image/image.h"

namespace celfx::autoshade {

/// Strokes along the skeleton branches of the locks of `hair` (bounds = the frame).
StrokeSet trace_hair_locks(ConstImageView hair, int tangent_window, int min_pixels = 24);

}  // namespace celfx::autoshade
