// SPDX-License-Identifier: Apache-2.0
#pragma once
// Step 6 (§4.1.5): the skeletons of the hair locks as extra strokes, so that
// tangent vectors along them give hair its sharp shade edges (Fig. 4-15).
//
// Each 8-connected component of the Hair matte (last channel >= 0.5) is one
// lock; its skeleton is core/skeleton's extract_skeleton (DCE partition,
// EDT, skeleton growing, DSE pruning; the trunk runs from the root, the
// thicker end, to the tip). The trunk becomes a Stroke on the pixels it
// crosses, with tangents from the smoothed trunk itself, pointing root to
// tip. Locks smaller than `min_pixels`, or whose skeleton cannot be formed,
// add nothing.

#include "core/autoshade/grid.h"
#include "core/autoshade/strokes.h"
#include "core/image/image.h"

namespace celfx::autoshade {

/// Strokes along the trunks of the locks of `hair` (bounds = the frame).
StrokeSet trace_hair_locks(ConstImageView hair, int tangent_window, int min_pixels = 24);

}  // namespace celfx::autoshade
