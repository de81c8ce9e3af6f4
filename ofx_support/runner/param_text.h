// SPDX-License-Identifier: Apache-2.0
#pragma once
// Parameter values as typed on the command line, checked against what the
// plugin declared (type, dimension, range, choice options) before any frame
// is rendered, so a typo fails at once with the parameter's name.

#include <string>
#include <vector>

#include "core/status.h"
#include "ofx_support/host/host.h"

namespace celfx::runner {

struct ParamKey {
  double time = 0;
  host::ParamValue value;
};

/// A parsed assignment: either one constant value (keys empty) or keys.
struct ParamAssignment {
  std::string name;
  host::ParamValue constant;
  std::vector<ParamKey> keys;
};

/// Parses "name=value" for the plugin `plugin_id` described by `desc`.
/// Value forms: "1.5"; "0.3,0.8" (one number per component; RGBA also takes 3);
/// choice labels (case-insensitive) or indices; booleans true/false/on/off/
/// yes/no/1/0; strings verbatim; keys "v@t;v@t" for numeric parameters.
Status parse_assignment(ParamAssignment& dst, const std::string& text, const host::EffectDescriptor& desc,
                        const std::string& plugin_id);

/// Applies a parsed assignment to an instance.
Status apply_assignment(host::Instance& instance, const ParamAssignment& assignment);

/// "Double", "Choice"... for an OFX parameter type string.
std::string short_type_name(const std::string& ofx_type);

}  // namespace celfx::runner
