// SPDX-License-Identifier: Apache-2.0
#include "core/effect/effect.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace celfx {
namespace {

ParamDesc make(std::string name, std::string label, ParamType type, std::array<double, 4> def) {
  ParamDesc p;
  p.name = std::move(name);
  p.label = std::move(label);
  p.type = type;
  p.default_value = def;
  return p;
}

}  // namespace

ParamDesc ParamDesc::real(std::string name, std::string label, double def) {
  return make(std::move(name), std::move(label), ParamType::Double, {def, 0, 0, 0});
}
ParamDesc ParamDesc::integer(std::string name, std::string label, int def) {
  return make(std::move(name), std::move(label), ParamType::Int, {double(def), 0, 0, 0});
}
ParamDesc ParamDesc::boolean(std::string name, std::string label, bool def) {
  return make(std::move(name), std::move(label), ParamType::Bool, {def ? 1.0 : 0.0, 0, 0, 0});
}
ParamDesc ParamDesc::choice(std::string name, std::string label, std::vector<std::string> options, int def) {
  ParamDesc p = make(std::move(name), std::move(label), ParamType::Choice, {double(def), 0, 0, 0});
  p.options = std::move(options);
  return p;
}
ParamDesc ParamDesc::real2d(std::string name, std::string label, double x, double y) {
  return make(std::move(name), std::move(label), ParamType::Double2D, {x, y, 0, 0});
}
ParamDesc ParamDesc::real3d(std::string name, std::string label, double x, double y, double z) {
  return make(std::move(name), std::move(label), ParamType::Double3D, {x, y, z, 0});
}
ParamDesc ParamDesc::rgb(std::string name, std::string label, double r, double g, double b) {
  return make(std::move(name), std::move(label), ParamType::RGB, {r, g, b, 0});
}
ParamDesc ParamDesc::rgba(std::string name, std::string label, double r, double g, double b, double a) {
  return make(std::move(name), std::move(label), ParamType::RGBA, {r, g, b, a});
}
ParamDesc ParamDesc::string(std::string name, std::string label, std::string def) {
  ParamDesc p = make(std::move(name), std::move(label), ParamType::String, {0, 0, 0, 0});
  p.default_string = std::move(def);
  return p;
}
ParamDesc ParamDesc::file(std::string name, std::string label, std::string def) {
  ParamDesc p = string(std::move(name), std::move(label), std::move(def));
  p.type = ParamType::File;
  return p;
}

int ParamDesc::dimension() const {
  switch (type) {
    case ParamType::Double2D: return 2;
    case ParamType::Double3D:
    case ParamType::RGB: return 3;
    case ParamType::RGBA: return 4;
    case ParamType::String:
    case ParamType::File: return 0;
    default: return 1;
  }
}

const ParamDesc* EffectDesc::find_param(std::string_view name) const {
  for (const auto& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

bool EffectDesc::wants_planes() const {
  if (outputs.size() > 1) return true;
  for (const ClipDesc& c : clips)
    if (!c.layers.empty()) return true;
  return false;
}

const ClipDesc* EffectDesc::find_clip(std::string_view name) const {
  for (const auto& c : clips)
    if (c.name == name) return &c;
  return nullptr;
}

Status EffectDesc::validate(const std::vector<std::string>& reserved) const {
  const std::string who = "effect '" + id + "': ";
  if (id.empty()) return Status::error("effect without an identifier");
  if (clips.empty() || clips[0].name != "Source")
    return Status::error(who + "the first clip must be named 'Source'");
  if (outputs.empty()) return Status::error(who + "declares no output layer");
  if (default_output < 0 || size_t(default_output) >= outputs.size())
    return Status::error(who + "default output index out of range");
  std::set<std::string> names;
  for (const auto& c : clips)
    if (!names.insert(c.name).second || c.name == "Output")
      return Status::error(who + "duplicate or reserved clip name '" + c.name + "'");
  names.clear();
  for (const auto& p : params) {
    if (p.name.empty()) return Status::error(who + "parameter without a name");
    if (std::find(reserved.begin(), reserved.end(), p.name) != reserved.end())
      return Status::error(who + "parameter name '" + p.name + "' is reserved");
    if (!names.insert(p.name).second) return Status::error(who + "duplicate parameter '" + p.name + "'");
    if (p.min > p.max) return Status::error(who + "parameter '" + p.name + "' has min > max");
    for (int i = 0; i < p.dimension(); ++i) {
      double d = p.default_value[size_t(i)];
      if (!std::isfinite(d) || d < p.min || d > p.max)
        return Status::error(who + "parameter '" + p.name + "' default outside its range");
    }
    if (p.type == ParamType::Choice &&
        (p.options.empty() || p.default_value[0] < 0 || p.default_value[0] >= double(p.options.size())))
      return Status::error(who + "choice '" + p.name + "' has no options or a bad default");
  }
  names.clear();
  for (const auto& o : outputs) {
    if (!names.insert(o.name).second) return Status::error(who + "duplicate output layer '" + o.name + "'");
    if (o.channels.empty() || o.channels.size() > 4)
      return Status::error(who + "output layer '" + o.name + "' must have 1 to 4 channels");
  }
  return Status::ok();
}

const ParamValues::Value& ParamValues::at(std::string_view name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw Error("no value for parameter '" + std::string(name) + "'", StatusCode::BadParam);
  return it->second;
}

int ParamValues::integer(std::string_view name, int component) const {
  return int(std::lround(at(name).v[size_t(component)]));
}

Roi Effect::region_of_definition(const ActionContext& ctx) const {
  return ctx.inputs ? ctx.inputs->region_of_definition("Source", ctx.time) : Roi();
}

void Effect::regions_of_interest(const ActionContext& /*ctx*/, const Roi& window, RoiMap& rois) const {
  for (auto& [name, roi] : rois) roi = window;
}

void Effect::frames_needed(const ActionContext& ctx, FramesMap& frames) const {
  for (auto& [name, ranges] : frames) ranges = {{ctx.time, ctx.time}};
}

std::optional<std::pair<std::string, double>> Effect::identity(const ActionContext& /*ctx*/, const Roi& /*window*/,
                                                               const std::string& /*layer*/) const {
  return std::nullopt;
}

}  // namespace celfx
