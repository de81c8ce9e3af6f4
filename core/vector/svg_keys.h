// SPDX-License-Identifier: Apache-2.0
#pragma once
// Vector keys (thesis 3.2.2 assumes them): one SVG per key, one element
// (a closed path, or a group) per lock, the same id for the same lock in
// every key. pugixml lists the locks (the id'd elements directly under the
// root <svg>, in document order: the stacking order); librsvg renders each
// alone (rsvg_handle_render_layer) with cairo, at the frame's size.

#include <string>
#include <utility>
#include <vector>

#include "core/image/roi.h"
#include "core/status.h"
#include "core/hair/locks.h"

namespace celfx::vector {

using hair::KeyLock;

/// "1:a.svg;13:b.svg" -> {(1, "a.svg"), (13, "b.svg")}, by frame. Fails
/// naming the bad entry (no ':', a frame that is not whole, a repeat).
Status parse_key_svg(std::vector<std::pair<double, std::string>>& keys, const std::string& spec);

/// Whether this build can render SVG keys (librsvg and cairo were found).
bool svg_supported();

/// The locks of the SVG key `path` for frame `key_frame`, rasterised over
/// `frame` (render-scaled pixels: the SVG's viewport is scaled to it),
/// premultiplied. Fails naming the file and the key frame on a missing or
/// malformed file, an element without an id, an id used twice, or no lock
/// at all.
Status rasterise_svg_locks(std::vector<KeyLock>& locks, const std::string& path, const Roi& frame,
                           double key_frame);

/// The keys a render at time t draws from keySVG `spec`: the locks of the
/// interval holding t (hair::interval_around), rasterised over `frame` and
/// matched by name; or one key's locks alone (`one_key` set, b == a, lb and
/// b_of_a empty): with `first_only` (Clone motion) the first key's, and with
/// one key or a time past the last key the last key's (the free motion).
/// Fails as parse_key_svg and rasterise_svg_locks do, on no key, and on an
/// empty `frame` (Keys sets the format).
struct SvgInterval {
  double a = 0, b = 0;
  std::vector<KeyLock> la, lb;
  std::vector<int> b_of_a;  ///< lb's index of each lock of la
  bool one_key = false;
};
Status svg_interval(SvgInterval& out, const std::string& spec, double t, const Roi& frame, bool first_only);

}  // namespace celfx::vector
