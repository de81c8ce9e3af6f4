// SPDX-License-Identifier: Apache-2.0
#include "ofx_support/runner/param_text.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "celfx_ofx/param.h"
#include "core/io/number_text.h"
#include "ofx_support/runner/text.h"

namespace celfx::runner {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream is(s);
  while (std::getline(is, cur, sep)) out.push_back(cur);
  if (!s.empty() && s.back() == sep) out.emplace_back();
  return out;
}


std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

bool to_number(const std::string& text, double& out) {
  const std::optional<double> v = parse_number(trim(text));
  if (v) out = *v;
  return v.has_value();
}

std::string fmt(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// One value (no keys) of parameter `p`; `where` prefixes messages.
Status parse_value(host::ParamValue& dst, const std::string& text, const host::ParamInfo& p,
                   const std::string& where) {
  if (p.is_string()) {
    dst = host::ParamValue(text);
    return Status::ok();
  }
  if (p.type == kOfxParamTypeBoolean) {
    const std::string t = to_lower(trim(text));
    if (t == "1" || t == "true" || t == "on" || t == "yes") {
      dst = host::ParamValue(true);
    } else if (t == "0" || t == "false" || t == "off" || t == "no") {
      dst = host::ParamValue(false);
    } else {
      return Status::bad_param(where + ": '" + text + "' is not a boolean (true/false, on/off, 1/0)");
    }
    return Status::ok();
  }
  if (p.type == kOfxParamTypeChoice) {
    double idx = 0;
    int found = -1;
    if (to_number(text, idx) && idx == std::floor(idx)) {
      // Compared as a double first: an index such as 1e60 has no int.
      if (idx >= 0 && idx < double(p.options.size())) found = int(idx);
    } else {
      for (size_t i = 0; i < p.options.size(); ++i)
        if (to_lower(p.options[i]) == to_lower(trim(text))) found = int(i);
    }
    if (found < 0 || size_t(found) >= p.options.size()) {
      std::string opts;
      for (size_t i = 0; i < p.options.size(); ++i) opts += (i ? ", " : "") + std::to_string(i) + "=" + p.options[i];
      return Status::bad_param(where + ": '" + text + "' is not one of its options (" + opts + ")");
    }
    dst = host::ParamValue(found);
    return Status::ok();
  }
  const auto parts = split(text, ',');
  const int dim = p.dimension;
  const bool rgba_from_rgb = p.type == kOfxParamTypeRGBA && parts.size() == 3;
  if (int(parts.size()) != dim && !rgba_from_rgb)
    return Status::bad_param(where + " takes " + std::to_string(dim) + " number" + (dim > 1 ? "s" : "") +
                             ", got '" + text + "'");
  double v[4] = {0, 0, 0, 1};
  for (size_t i = 0; i < parts.size(); ++i) {
    if (!to_number(parts[i], v[i]) || !std::isfinite(v[i]))
      return Status::bad_param(where + ": '" + parts[i] + "' is not a finite number");
    if (p.is_integer() && v[i] != std::floor(v[i]))
      return Status::bad_param(where + ": '" + parts[i] + "' is not a whole number");
    if (p.has_range && (v[i] < p.min[i] || v[i] > p.max[i]))
      return Status::bad_param(where + ": " + fmt(v[i]) + " is outside its range [" + fmt(p.min[i]) + ", " +
                               fmt(p.max[i]) + "]");
  }
  dst = host::ParamValue::numbers(v, dim);
  return Status::ok();
}

}  // namespace

std::string short_type_name(const std::string& ofx_type) {
  const std::string prefix = "OfxParamType";
  return ofx_type.rfind(prefix, 0) == 0 ? ofx_type.substr(prefix.size()) : ofx_type;
}

Status parse_assignment(ParamAssignment& dst, const std::string& text, const host::EffectDescriptor& desc,
                        const std::string& plugin_id) {
  const auto eq = text.find('=');
  dst = ParamAssignment();
  dst.name = text.substr(0, eq);
  const std::string value = text.substr(eq + 1);
  const host::ParamInfo* p = desc.find_param(dst.name);
  if (!p || !p->has_value()) {
    std::string known;
    for (const auto& q : desc.params)
      if (q.has_value() && !q.secret) known += (known.empty() ? "" : ", ") + q.name;
    return Status::bad_param("unknown parameter '" + dst.name + "' for " + plugin_id + " (its parameters: " + known +
                             ")");
  }
  const std::string where = "parameter '" + dst.name + "' of " + plugin_id;
  const bool keyed = !p->is_string() && value.find('@') != std::string::npos;
  if (!keyed) return parse_value(dst.constant, value, *p, where);
  for (const std::string& key : split(value, ';')) {
    const auto at = key.rfind('@');
    double t = 0;
    if (at == std::string::npos || !to_number(key.substr(at + 1), t) || !std::isfinite(t))
      return Status::bad_param(where + ": key '" + key + "' is not written value@frame");
    ParamKey k;
    k.time = t;
    if (Status s = parse_value(k.value, key.substr(0, at), *p, where + " at frame " + fmt(t)); !s) return s;
    dst.keys.push_back(k);
  }
  return Status::ok();
}

Status apply_assignment(host::Instance& instance, const ParamAssignment& a) {
  if (a.keys.empty()) return instance.set_value(a.name, a.constant);
  if (Status s = instance.delete_keys(a.name); !s) return s;
  for (const auto& k : a.keys)
    if (Status s = instance.set_key(a.name, k.time, k.value, host::Interpolation::Linear); !s) return s;
  return Status::ok();
}

}  // namespace celfx::runner
