// SPDX-License-Identifier: Apache-2.0
#pragma once
// The colour wheel of Fig. 4-3: the colour of a vector's direction. Used for
// the `vectors` and `initial_vectors` outputs and to read Guides.
//
// Hue = direction angle counter-clockwise from +x in the image frame (y up):
// 0 deg (+x) red, 60 yellow, 120 green, 180 (-x) cyan, 240 blue, 300
// magenta. Saturation = magnitude / reference, clamped to 1; value 1. So a
// zero vector is white and the wheel's rim is the pure hues.

namespace celfx::autoshade {

/// RGB (0-1) of the vector (n1, n2) on the wheel, saturation |n| / reference.
void colour_wheel_rgb(float n1, float n2, float reference, float rgb[3]);

/// The unit direction (dx, dy) a colour stands for (its hue); false when the
/// colour has no hue (grey: max - min channel below 1/64).
bool colour_wheel_direction(const float rgb[3], float& dx, float& dy);

}  // namespace celfx::autoshade
