// SPDX-License-Identifier: Apache-2.0
#pragma once
// The head's path from a file (HairInbetween's anchorTrack): a tracker's
// export for long shots, one `frame x y` row per tracked frame, instead of
// keying the anchor by hand (thesis §5.2: "input the certain positions of
// the head at several key-frames"). Rows are separated by new lines; the
// three numbers by blanks, tabs or commas; blank lines and lines starting
// with '#' are skipped. Positions are full-resolution pixels as `anchor`
// (origin bottom left, y up); frames strictly increase.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/status.h"

namespace celfx::hair {

struct AnchorTrack {
  std::vector<double> frames;          ///< strictly increasing
  std::vector<Eigen::Vector2d> points;  ///< one per frame
};

/// Parses `text` (the file's contents); `where` names it in errors, which
/// give the line number and what is wrong with it.
Status parse_anchor_track(AnchorTrack& out, const std::string& text, const std::string& where);

/// Reads and parses the file at `path`; errors name it.
Status read_anchor_track(AnchorTrack& out, const std::string& path);

/// The head at frame t: linear between rows, the first row's before them
/// and the last row's after (a track that stops holds).
Eigen::Vector2d anchor_track_at(const AnchorTrack& track, double t);

}  // namespace celfx::hair
