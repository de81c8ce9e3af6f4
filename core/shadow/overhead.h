// SPDX-License-Identifier: Apache-2.0
#pragma once
// Overhead lighting (thesis §4.2.32, "Handling Overhead Lighting"): a light
// straight above a billboard casts no shadow (it lies in the billboard
// plane), so within a threshold of straight above it is replaced by virtual
// lights set axisymmetrically around it, which put a soft shadow under the
// character's feet. They follow the character: the thesis moves them by the
// median point's displacement between frames; here they are centred on this
// frame's median point (the anchor), which is the same thing without state
// carried between frames, so any frame renders alone.

#include <vector>

#include "core/shadow/geometry.h"

namespace celfx::shadow {

constexpr int kDefaultOverheadCount = 4;

/// Whether `light` is within `threshold_deg` of straight above `anchor`:
/// the angle between the vertical (0, 1, 0) and the direction from the
/// anchor to the light (a directional light: against its travel) is at
/// most the threshold. False for a point light at the anchor and for
/// non-finite input.
bool is_overhead(const Light& light, const Vec3& anchor, double threshold_deg);

/// Whether is_overhead(light + (0, r, 0) for a point light, anchor,
/// threshold_deg) can hold for some rise r in [0, rise] and some anchor
/// (x, y, 0) with (x, y) in `anchor_box` (continuous, [x1, x2] x [y1, y2]):
/// a point light is nearest the vertical at the highest rise and at the
/// anchor nearest below it. May answer true where it cannot (never false
/// where it can); for region bounds.
bool may_be_overhead(const Light& light, double rise, const Roi& anchor_box, double threshold_deg);

/// How far from the vertical the character's top sees each virtual light
/// (see overhead_virtual_lights).
constexpr double kVirtualLightTiltDeg = 20.0;

/// The lights that stand for `light` (§4.2.32): {light} when it is not
/// overhead (is_overhead) or count <= 0; else `count` virtual lights on a
/// horizontal circle of radius `spread` (pixels) centred straight above
/// `anchor` (the median point), at angles a_k = a_0 + 2 pi k / count, with
/// a_0 = pi / count for an even count and -pi / 2 for an odd one, so that
/// none lies in the billboard plane (where it would cast nothing) and the
/// set is mirror-symmetric left to right. Their shadows are averaged
/// (shadow_on_plane), so where all overlap, under the feet, it is full.
///
/// The circle's height is the choice that makes the shadow a pool a user
/// sees, whatever the character's size: the thesis sets the lights "above
/// the input" without a height, and at the light's own height (thousands of
/// pixels) a circle of a few hundred pixels casts a sliver 1-2 pixels deep.
/// So the circle is put where the character's top, H = caster_top -
/// ground_level above the ground line, sees it kVirtualLightTiltDeg (20)
/// degrees from the vertical: at ground_level + H + spread / tan(20 deg).
/// The top's shadow then lands H tan(20 deg) = 0.36 H from the feet along
/// the ground, the lights behind the character (half of them) throw it in
/// front of the foot line and the side ones widen it beyond the feet; lower
/// body points land nearer the feet, so the pool is darkest under them.
/// At the node's defaults it reaches over 10% of H in front of the foot
/// line (tests/core/shadow/test_overhead.cpp); 30 degrees spreads the
/// lights' shadows into four separate figures.
/// `spread` sets how close over the head the lights are: small, a tight
/// pool under the feet with a fainter reach; large, nearly parallel lights.
/// Point lights sit at those points, (anchor.x + spread cos a_k, height,
/// anchor.z + spread sin a_k); directional lights travel from them to the
/// point (anchor.x, ground_level + H, anchor.z) (the same 20 degrees) and
/// keep the light's distance. spread 0 puts every light straight above,
/// which casts nothing.
std::vector<Light> overhead_virtual_lights(const Light& light, const Vec3& anchor, int count, double spread,
                                           double threshold_deg, double ground_level, double caster_top);

}  // namespace celfx::shadow
