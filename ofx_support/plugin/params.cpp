// SPDX-License-Identifier: Apache-2.0
// Parameters: every ParamDesc becomes one OFX parameter, defined in
// kOfxImageEffectActionDescribeInContext, and is read back at a time.
//
// Besides the effect's own parameters the adapter defines two:
//  * kCelfxParamOutputLayer ("outputLayer"), a Choice with one option per output
//    layer (the layer's label, else its name, in EffectDesc::outputs order),
//    default EffectDesc::default_output; always present, even with one layer,
//    so hosts and celfx can rely on it. It is first on the first page.
//  * kCelfxParamOutputLayers ("celfxOutputLayers"), a hidden, non-animated,
//    non-persistent String whose default is "name:C1,C2,...;name2:..." (layer
//    names and channels in option order), for hosts that render every layer.
// Parameters are grouped on one OFX Page parameter per distinct page name, in
// order of first appearance.
#include <cctype>
#include <cfloat>
#include <climits>
#include <cmath>
#include <set>

#include "celfx_ofx/celfx_protocol.h"
#include "ofx_support/plugin/adapter.h"

namespace celfx::ofx {
namespace {

const char* ofx_type(ParamType t) {
  switch (t) {
    case ParamType::Double: return kOfxParamTypeDouble;
    case ParamType::Int: return kOfxParamTypeInteger;
    case ParamType::Bool: return kOfxParamTypeBoolean;
    case ParamType::Choice: return kOfxParamTypeChoice;
    case ParamType::Double2D: return kOfxParamTypeDouble2D;
    case ParamType::Double3D: return kOfxParamTypeDouble3D;
    case ParamType::RGB: return kOfxParamTypeRGB;
    case ParamType::RGBA: return kOfxParamTypeRGBA;
    case ParamType::String:
    case ParamType::File: return kOfxParamTypeString;
  }
  return kOfxParamTypeDouble;
}

bool is_integral(ParamType t) { return t == ParamType::Int || t == ParamType::Bool || t == ParamType::Choice; }

int to_int(double v) {
  if (std::isnan(v)) return 0;
  return int(std::lround(std::clamp(v, double(INT_MIN), double(INT_MAX))));
}

Props define(const HostSuites& s, OfxParamSetHandle set, const char* type, const std::string& name) {
  OfxPropertySetHandle h = nullptr;
  OfxStatus st = s.param->paramDefine(set, type, name.c_str(), &h);
  if (st != kOfxStatOK || !h)
    throw_host_error(st, "the host could not define parameter '" + name + "' of type " + type);
  return Props(*s.prop, h);
}

// Sets `prop` to `v` repeated over the parameter's dimension.
void set_per_dimension(const Props& p, const char* prop, ParamType type, int dim, double v, Need need) {
  if (is_integral(type))
    p.set_ints(prop, std::vector<int>(size_t(dim), to_int(v)), need);
  else
    p.set_doubles(prop, std::vector<double>(size_t(dim), v), need);
}

void define_one(const ParamDesc& d, const HostSuites& s, OfxParamSetHandle set) {
  Props p = define(s, set, ofx_type(d.type), d.name);
  p.set_string(kOfxPropLabel, d.label.empty() ? d.name : d.label);
  p.set_string(kOfxParamPropScriptName, d.name, Need::Optional);
  if (!d.hint.empty()) p.set_string(kOfxParamPropHint, d.hint, Need::Optional);
  if (d.secret) p.set_int(kOfxParamPropSecret, 1, Need::Optional);

  // Animation of booleans, choices and strings is a host capability.
  bool animates = d.animates;
  if (d.type == ParamType::Bool) animates = animates && s.host_int(kOfxParamHostPropSupportsBooleanAnimation, 0);
  if (d.type == ParamType::Choice) animates = animates && s.host_int(kOfxParamHostPropSupportsChoiceAnimation, 0);
  if (d.is_string()) animates = animates && s.host_int(kOfxParamHostPropSupportsStringAnimation, 0);
  p.set_int(kOfxParamPropAnimates, animates ? 1 : 0, Need::Optional);

  const int dim = d.dimension();
  if (d.is_string()) {
    p.set_string(kOfxParamPropDefault, d.default_string);
    p.set_string(kOfxParamPropStringMode,
                 d.type == ParamType::File ? kOfxParamStringIsFilePath : kOfxParamStringIsSingleLine,
                 Need::Optional);
    return;
  }
  if (is_integral(d.type)) {
    p.set_int(kOfxParamPropDefault, to_int(d.default_value[0]));
  } else {
    p.set_doubles(kOfxParamPropDefault,
                  std::vector<double>(d.default_value.begin(), d.default_value.begin() + dim));
  }
  if (d.type == ParamType::Choice) {
    p.set_strings(kOfxParamPropChoiceOption, d.options);
    return;
  }
  if (d.type == ParamType::Bool) return;
  // Only ranges the effect restricted: a host keeps its own defaults (a
  // colour's 0..1 slider) for the others.
  if (d.min != -DBL_MAX || d.max != DBL_MAX) {
    set_per_dimension(p, kOfxParamPropMin, d.type, dim, d.min, Need::Optional);
    set_per_dimension(p, kOfxParamPropMax, d.type, dim, d.max, Need::Optional);
  }
  if (d.display_min != -DBL_MAX || d.display_max != DBL_MAX) {
    set_per_dimension(p, kOfxParamPropDisplayMin, d.type, dim, d.display_min, Need::Optional);
    set_per_dimension(p, kOfxParamPropDisplayMax, d.type, dim, d.display_max, Need::Optional);
  }
  if (d.spatial_kind != Spatial::None && d.type != ParamType::Int) {
    const bool pos = d.spatial_kind == Spatial::Position;
    const bool y = d.axis == Axis::Y;
    const char* kind = d.type == ParamType::Double
                           ? (y ? (pos ? kOfxParamDoubleTypeYAbsolute : kOfxParamDoubleTypeY)
                                : (pos ? kOfxParamDoubleTypeXAbsolute : kOfxParamDoubleTypeX))
                           : (pos ? kOfxParamDoubleTypeXYAbsolute : kOfxParamDoubleTypeXY);
    p.set_string(kOfxParamPropDoubleType, kind, Need::Optional);
    p.set_string(kOfxParamPropDefaultCoordinateSystem, kOfxParamCoordinatesCanonical, Need::Optional);
  }
}

std::string layer_option(const OutputLayerDesc& o) { return o.label.empty() ? o.name : o.label; }

// A page parameter's name: the page name reduced to a script name, made
// unique against every other parameter.
std::string page_param_name(const std::string& page, const std::set<std::string>& taken) {
  std::string n;
  for (char c : page)
    if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') n += c;
  if (n.empty() || std::isdigit(static_cast<unsigned char>(n[0]))) n = "page" + n;
  std::string base = n;
  for (int i = 2; taken.count(n); ++i) n = base + std::to_string(i);
  return n;
}

}  // namespace

std::string output_layers_spec(const EffectDesc& desc) {
  std::string spec;
  for (const auto& o : desc.outputs) {
    if (!spec.empty()) spec += ';';
    spec += o.name + ':';
    for (size_t i = 0; i < o.channels.size(); ++i) spec += (i ? "," : "") + o.channels[i];
    if (o.storage == LayerStorage::Float) spec += ":float";
  }
  return spec;
}

void define_params(const EffectDesc& desc, const HostSuites& s, OfxParamSetHandle set) {
  for (const auto& d : desc.params)
    if (d.spatial_kind != Spatial::None && d.type != ParamType::Double && d.type != ParamType::Double2D &&
        d.type != ParamType::Int)
      throw Error("parameter '" + d.name + "': only Double, Double2D and Int parameters can be spatial",
                  StatusCode::BadParam);

  // Pages in order of first appearance, each with its children in order.
  std::vector<std::pair<std::string, std::vector<std::string>>> pages;
  auto page = [&](const std::string& name) -> std::vector<std::string>& {
    for (auto& pg : pages)
      if (pg.first == name) return pg.second;
    pages.emplace_back(name, std::vector<std::string>{});
    return pages.back().second;
  };
  page(desc.params.empty() ? std::string("Controls") : desc.params.front().page).push_back(kCelfxParamOutputLayer);
  for (const auto& d : desc.params) page(d.page).push_back(d.name);
  pages.front().second.push_back(kCelfxParamOutputLayers);

  std::set<std::string> taken{kCelfxParamOutputLayer, kCelfxParamOutputLayers};
  for (const auto& d : desc.params) taken.insert(d.name);
  std::vector<Props> page_props;
  for (const auto& pg : pages) {
    std::string name = page_param_name(pg.first, taken);
    taken.insert(name);
    page_props.push_back(define(s, set, kOfxParamTypePage, name));
    page_props.back().set_string(kOfxPropLabel, pg.first);
  }

  {
    Props p = define(s, set, kOfxParamTypeChoice, kCelfxParamOutputLayer);
    p.set_string(kOfxPropLabel, "Output Layer");
    p.set_string(kOfxParamPropScriptName, kCelfxParamOutputLayer, Need::Optional);
    p.set_string(kOfxParamPropHint, "The output layer the node's Output carries", Need::Optional);
    std::vector<std::string> options;
    for (const auto& o : desc.outputs) options.push_back(layer_option(o));
    p.set_strings(kOfxParamPropChoiceOption, options);
    p.set_int(kOfxParamPropDefault, desc.default_output);
    p.set_int(kOfxParamPropAnimates, 0, Need::Optional);
  }
  for (const auto& d : desc.params) define_one(d, s, set);
  {
    Props p = define(s, set, kOfxParamTypeString, kCelfxParamOutputLayers);
    p.set_string(kOfxPropLabel, "Output layers");
    p.set_string(kOfxParamPropScriptName, kCelfxParamOutputLayers, Need::Optional);
    p.set_string(kOfxParamPropHint, "Every output layer and its channels: name:C1,C2,...;name2:...",
                 Need::Optional);
    p.set_string(kOfxParamPropDefault, output_layers_spec(desc));
    p.set_int(kOfxParamPropSecret, 1, Need::Optional);
    p.set_int(kOfxParamPropAnimates, 0, Need::Optional);
    p.set_int(kOfxParamPropPersistant, 0, Need::Optional);
    p.set_int(kOfxParamPropEvaluateOnChange, 0, Need::Optional);
  }

  for (size_t i = 0; i < pages.size(); ++i) page_props[i].set_strings(kOfxParamPropPageChild, pages[i].second);
}

ParamValues read_params(const Instance& inst, const HostSuites& s, const ActionArgs& args) {
  ParamValues values;
  for (const auto& d : inst.plugin->desc.params) {
    OfxParamHandle h = inst.param(d.name);
    ParamValues::Value v;
    OfxStatus st = kOfxStatOK;
    const double t = args.time;
    switch (d.type) {
      case ParamType::Double: st = s.param->paramGetValueAtTime(h, t, &v.v[0]); break;
      case ParamType::Double2D: st = s.param->paramGetValueAtTime(h, t, &v.v[0], &v.v[1]); break;
      case ParamType::Double3D:
      case ParamType::RGB: st = s.param->paramGetValueAtTime(h, t, &v.v[0], &v.v[1], &v.v[2]); break;
      case ParamType::RGBA: st = s.param->paramGetValueAtTime(h, t, &v.v[0], &v.v[1], &v.v[2], &v.v[3]); break;
      case ParamType::Int:
      case ParamType::Bool:
      case ParamType::Choice: {
        int i = 0;
        st = s.param->paramGetValueAtTime(h, t, &i);
        v.v[0] = double(i);
        break;
      }
      case ParamType::String:
      case ParamType::File: {
        char* str = nullptr;
        st = s.param->paramGetValueAtTime(h, t, &str);
        if (str) v.s = str;
        break;
      }
    }
    if (st != kOfxStatOK)
      throw Error("could not read parameter '" + d.name + "' at time " + std::to_string(t) + " (OFX status " +
                      std::to_string(st) + ")",
                  StatusCode::BadParam);
    if (d.spatial_kind != Spatial::None) {
      v.v[0] *= d.type != ParamType::Double2D && d.axis == Axis::Y ? args.scale_y : args.scale_x;
      if (d.type == ParamType::Double2D) v.v[1] *= args.scale_y;
    }
    values.set(d.name, std::move(v));
  }
  return values;
}

size_t read_output_layer(const Instance& inst, const HostSuites& s, double time) {
  const EffectDesc& desc = inst.plugin->desc;
  int i = desc.default_output;
  OfxStatus st = s.param->paramGetValueAtTime(inst.param(kCelfxParamOutputLayer), time, &i);
  if (st != kOfxStatOK)
    throw Error(std::string("could not read parameter '") + kCelfxParamOutputLayer + "' (OFX status " +
                    std::to_string(st) + ")",
                StatusCode::BadParam);
  if (i < 0 || size_t(i) >= desc.outputs.size()) i = desc.default_output;
  return size_t(i);
}

}  // namespace celfx::ofx
