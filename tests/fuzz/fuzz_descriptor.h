// SPDX-License-Identifier: Apache-2.0
#pragma once
// A node's descriptor as the host reads it back after describe, with one
// parameter of each kind the runner parses values for, as our nodes declare
// them (ranges on numbers, options on a choice). The parameter-text and
// command-line targets check assignments against it.

#include <string>

#include "celfx_ofx/param.h"
#include "ofx_support/host/host.h"

namespace celfx::fuzz {

inline host::ParamInfo fuzz_param(const char* name, const char* type, int dim, bool range, double lo = 0,
                                  double hi = 0) {
  host::ParamInfo p;
  p.name = name;
  p.type = type;
  p.dimension = dim;
  p.has_range = range;
  for (int i = 0; i < 4; ++i) {
    p.min[size_t(i)] = lo;
    p.max[size_t(i)] = hi;
  }
  return p;
}

inline const host::EffectDescriptor& fuzz_descriptor() {
  static const host::EffectDescriptor desc = [] {
    host::EffectDescriptor d;
    d.context = "OfxImageEffectContextGeneral";
    d.params.push_back(fuzz_param("size", kOfxParamTypeDouble, 1, true, 0, 100));
    d.params.push_back(fuzz_param("anything", kOfxParamTypeDouble, 1, true, -1e308, 1e308));
    d.params.push_back(fuzz_param("offset", kOfxParamTypeDouble2D, 2, true, -1000, 1000));
    d.params.push_back(fuzz_param("position", kOfxParamTypeDouble3D, 3, false));
    d.params.push_back(fuzz_param("colour", kOfxParamTypeRGBA, 4, true, 0, 1));
    d.params.push_back(fuzz_param("tint", kOfxParamTypeRGB, 3, true, 0, 1));
    d.params.push_back(fuzz_param("count", kOfxParamTypeInteger, 1, true, 1, 64));
    d.params.push_back(fuzz_param("cells", kOfxParamTypeInteger2D, 2, true, -2147483648.0, 2147483647.0));
    d.params.push_back(fuzz_param("voxels", kOfxParamTypeInteger3D, 3, false));
    d.params.push_back(fuzz_param("enabled", kOfxParamTypeBoolean, 1, false));
    host::ParamInfo mode = fuzz_param("mode", kOfxParamTypeChoice, 1, false);
    mode.options = {"Soft", "Hard", "Contact"};
    d.params.push_back(mode);
    d.params.push_back(fuzz_param("label", kOfxParamTypeString, 1, false));
    d.params.push_back(fuzz_param("keySVG", kOfxParamTypeString, 1, false));
    d.params.push_back(fuzz_param("data", kOfxParamTypeCustom, 1, false));
    d.params.push_back(fuzz_param("page", kOfxParamTypePage, 0, false));
    d.params.push_back(fuzz_param("analyse", kOfxParamTypePushButton, 0, false));
    host::ParamInfo secret = fuzz_param("celfxOutputLayers", kOfxParamTypeString, 1, false);
    secret.secret = true;
    d.params.push_back(secret);
    return d;
  }();
  return desc;
}

}  // namespace celfx::fuzz
