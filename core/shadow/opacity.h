// SPDX-License-Identifier: Apache-2.0
#pragma once
// Distance-based shadow opacity (thesis §4.2.32, "Character Position
// Movement (Vertically)", eq. 4.3): the shadow fades as the character rises
// from the ground.

namespace celfx::shadow {

/// I = Iv (1 - d) (eq. 4.3), with d = (lowest_row - ground_level) /
/// (top - ground_level) clamped to [0, 1]: 0 when the character's lowest
/// opaque row touches the ground (or is below it), 1 at the top of the
/// frame. `initial_opacity` Iv is a fraction (the thesis' 0..100 over 100)
/// and is clamped to [0, 1]. When top <= ground_level, d is 0 on or below
/// the ground and 1 above it. Non-finite arguments give 0.
double distance_opacity(double initial_opacity, double lowest_row, double ground_level, double top);

}  // namespace celfx::shadow
