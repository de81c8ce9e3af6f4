// SPDX-License-Identifier: Apache-2.0
#pragma once
// What a bundle defines: the effects it publishes through OpenFX.
//
// Every .ofx bundle built with celfx_add_plugin() links celfx_ofx_plugin,
// which defines the OFX entry points (OfxGetNumberOfPlugins, OfxGetPlugin,
// OfxSetHost) and turns each factory returned here into one OFX image-effect
// plugin. A bundle defines this function exactly once:
//
//   namespace celfx::ofx {
//   std::vector<EffectFactory> bundle_effects() {
//     return {{&MyNode::describe, [] { return std::make_unique<MyNode>(); }}};
//   }
//   }
//
// It is called once, the first time the host asks how many plugins the binary
// holds; each factory's describe() is called then too (its id names the OFX
// plugin) and its result is kept for the life of the binary.

#include <vector>

#include "core/effect/effect.h"

namespace celfx::ofx {

std::vector<EffectFactory> bundle_effects();

}  // namespace celfx::ofx
