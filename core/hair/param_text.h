// SPDX-License-Identifier: Apache-2.0
#pragma once
// The text forms of HairInbetween's list parameters (key frames, lock
// roots, impulses, control joints), read into core/hair's types. Entries
// are separated by ';' (and, in plain number lists, by commas or spaces);
// blank entries are skipped. Every reader throws Error (BadParam) naming
// the parameter and the entry it cannot read, so a host shows which field
// to fix.
#include <string>
#include <vector>

#include "core/hair/interval_plan.h"

namespace celfx::hair {

/// "1,13" or "1 7 13" -> {1, 13}, sorted, duplicates dropped; empty for ""
/// (the keys are then the frames the Source has).
std::vector<double> parse_key_frames(const std::string& text);

/// "lock1=120,40;fringe.left@13=200,38;2=80,130" -> roots in
/// full-resolution pixels times `render_scale`; `@frame` limits a root to
/// one key. A lock with two roots for the same key is an error.
std::vector<LockRoot> parse_lock_roots(const std::string& text, double render_scale);

/// "link frame ix iy" entries: an impulse of (ix, iy) px * mass / s at the
/// middle of link `link` (0 = the root's) at frame `frame` of the interval
/// (0 = key A).
std::vector<ImpulseSpec> parse_impulses(const std::string& text);

/// "0 3 5" or "0,3,5" -> {0, 3, 5}: whole joint numbers >= 0.
std::vector<int> parse_control_joints(const std::string& text);

}  // namespace celfx::hair
