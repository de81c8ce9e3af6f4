// SPDX-License-Identifier: Apache-2.0
#pragma once
// Lock outlines as vector files (contourExport): SVG for drawing programs,
// JSON for scripts.

#include <string>
#include <vector>

#include "core/hair/interval_plan.h"
#include "core/hair/locks.h"
#include "core/image/roi.h"

namespace celfx::vector {

using hair::LockContour;

/// The contours as an SVG document (one closed <path> per lock, id = the
/// lock's id, stacking order) and as JSON ({"frame", "width", "height",
/// "key", "locks": [{"id", "points": [[x, y], ...]}]}), both in
/// full-resolution pixels of `frame` (render-scaled, divided by `scale`):
/// origin at its top left, y down, as SVG has it.
std::string contours_svg(const std::vector<LockContour>& contours, const Roi& frame, double scale);
std::string contours_json(const std::vector<LockContour>& contours, const Roi& frame, double scale, double time,
                          bool at_key);

/// contourExport: the lock outlines of `plan` at frame `time` as
/// `<pattern>.svg` and `<pattern>.json` (the pattern's frame token replaced
/// by the frame, a trailing ".svg" or ".json" dropped), each through a
/// temporary file renamed (a host rendering a frame twice or in tiles
/// rewrites the same text). `frame`: the keys' format (render-scaled). With
/// `clone` (Clone motion) only key A is a key: past the plan's last frame
/// its last pose holds. Fails naming contourExport.
Status export_contours(const std::string& pattern, const hair::IntervalPlan& plan, double time, const Roi& frame,
                       bool clone);

}  // namespace celfx::vector
