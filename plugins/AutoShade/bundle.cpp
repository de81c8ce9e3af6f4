// SPDX-License-Identifier: Apache-2.0
// The AutoShade bundle: one node.
#include "ofx_support/plugin/bundle.h"
#include "plugins/AutoShade/schema.h"

namespace celfx::ofx {
std::vector<EffectFactory> bundle_effects() {
  return {EffectFactory{autoshade_node::describe, autoshade_node::make_effect}};
}
}  // namespace celfx::ofx
