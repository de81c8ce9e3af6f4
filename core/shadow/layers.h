// SPDX-License-Identifier: Apache-2.0
#pragma once
// Internal to render_shadow_caster: the one pass that writes the three
// layers of shadow_caster.h from the finished matte. Memory-bound (it
// reads the character and background and writes up to three RGBA frames),
// so it reads each input once and writes each output once, with ordinary
// stores (layers.cpp says why not streaming ones).

#include <array>

#include "core/shadow/shadow_caster.h"

namespace celfx::shadow::detail {

/// Rows [y0, y1) of `window`: a = opacity * matte (0 outside its bounds;
/// the matte cleaned as shadow.h says), shadow = (colour a, a), character
/// = the character, comp = character over (shadow over background).
void write_layers(const ShadowCasterOutputs& dst, ConstImageView character, ConstImageView background,
                  ConstImageView matte, float opacity, const std::array<float, 3>& colour, const Roi& window, int y0,
                  int y1);

}  // namespace celfx::shadow::detail
