// SPDX-License-Identifier: Apache-2.0
// Parameters: types, values, keyframes and their interpolation, and the
// parameter suite v1.
//
// Interpolation (per segment, taken from the key that starts it):
//   doubles  Constant, Linear, or Smooth = cubic Hermite with Catmull-Rom
//            tangents (one-sided at the first and last key, so two keys give a
//            straight line);
//   others   (Integer*, Boolean, Choice, String, Custom) step.
// Before the first key and after the last the value is that key's.
// paramGetDerivative is a central difference, paramGetIntegral Simpson's rule
// over 512 intervals: approximations, as the spec allows.
#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstring>

#include "ofx_support/host/internal.h"

namespace celfx::host::detail {

namespace {
const ParamTypeDesc kParamTypes[] = {
    {kOfxParamTypeInteger, ParamKind::Integer, 1, false, true, false, true},
    {kOfxParamTypeDouble, ParamKind::Double, 1, true, false, false, true},
    {kOfxParamTypeBoolean, ParamKind::Boolean, 1, false, true, false, false},
    {kOfxParamTypeChoice, ParamKind::Choice, 1, false, true, false, false},
    {kOfxParamTypeRGBA, ParamKind::RGBA, 4, true, false, false, true},
    {kOfxParamTypeRGB, ParamKind::RGB, 3, true, false, false, true},
    {kOfxParamTypeDouble2D, ParamKind::Double2D, 2, true, false, false, true},
    {kOfxParamTypeInteger2D, ParamKind::Integer2D, 2, false, true, false, true},
    {kOfxParamTypeDouble3D, ParamKind::Double3D, 3, true, false, false, true},
    {kOfxParamTypeInteger3D, ParamKind::Integer3D, 3, false, true, false, true},
    {kOfxParamTypeString, ParamKind::String, 1, false, false, true, false},
    {kOfxParamTypeCustom, ParamKind::Custom, 1, false, false, true, false},
    {kOfxParamTypeGroup, ParamKind::Group, 0, false, false, false, false},
    {kOfxParamTypePage, ParamKind::Page, 0, false, false, false, false},
    {kOfxParamTypePushButton, ParamKind::PushButton, 0, false, false, false, false},
};
}  // namespace

const ParamTypeDesc* find_param_type(std::string_view name) {
  for (const auto& t : kParamTypes)
    if (name == t.name) return &t;
  return nullptr;
}

// --- interpolation ------------------------------------------------------------

ParamValue interpolate(const std::vector<Key>& keys, double time, const ParamTypeDesc& type) {
  ParamValue r;
  r.count = type.is_string ? 0 : type.dim;
  r.is_string = type.is_string;
  auto take = [&](const Key& k) {
    r.v = k.v;
    r.s = k.s;
    return r;
  };
  if (keys.empty()) return r;
  // Written so that a NaN time takes the first key: the search below must
  // only run for a time strictly inside the keys (a NaN once indexed past
  // the end, found by fuzz_ofx_suites).
  if (!(time > keys.front().time)) return take(keys.front());
  if (!(time < keys.back().time)) return take(keys.back());
  auto it = std::upper_bound(keys.begin(), keys.end(), time, [](double t, const Key& k) { return t < k.time; });
  const size_t i1 = size_t(it - keys.begin());
  const size_t i0 = i1 - 1;
  const Key& k0 = keys[i0];
  const Key& k1 = keys[i1];
  if (!type.is_double || k0.interp == Interpolation::Constant) return take(k0);
  const double h = k1.time - k0.time;
  const double u = (time - k0.time) / h;
  for (int c = 0; c < type.dim; ++c) {
    const size_t cc = size_t(c);
    const double p0 = k0.v[cc], p1 = k1.v[cc];
    if (k0.interp == Interpolation::Linear) {
      r.v[cc] = p0 + (p1 - p0) * u;
      continue;
    }
    // Catmull-Rom tangents (value per unit time); one-sided at the ends.
    auto slope = [&](size_t j) {
      const size_t a = j == 0 ? 0 : j - 1;
      const size_t b = j + 1 >= keys.size() ? keys.size() - 1 : j + 1;
      const double dt = keys[b].time - keys[a].time;
      return dt > 0 ? (keys[b].v[cc] - keys[a].v[cc]) / dt : 0.0;
    };
    const double m0 = slope(i0), m1 = slope(i1);
    const double u2 = u * u, u3 = u2 * u;
    const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    r.v[cc] = h00 * p0 + h10 * h * m0 + h01 * p1 + h11 * h * m1;
  }
  return r;
}

// --- Param / ParamSet -----------------------------------------------------------

Param::Param(ParamSet* s, const ParamTypeDesc* t, std::string n, bool instance, MessageSink* sink)
    : name(std::move(n)), type(t),
      props(instance ? SetKind::ParamInstance : SetKind::ParamDescriptor,
            std::string(instance ? "parameter instance '" : "parameter descriptor '") + name + "'", sink),
      set(s), is_instance(instance) {}

Param::~Param() { magic = kMagicDead; }

Param* Param::from(OfxParamHandle h) {
  return has_magic(h, kMagicParam) ? reinterpret_cast<Param*>(h) : nullptr;
}

ParamValue Param::evaluate(double time) const {
  std::lock_guard<std::mutex> lock(mutex);
  if (!keys.empty()) return interpolate(keys, time, *type);
  ParamValue r;
  r.v = value;
  r.s = svalue;
  r.count = type->is_string ? 0 : type->dim;
  r.is_string = type->is_string;
  return r;
}

const char* Param::intern(const std::string& s) const {
  std::lock_guard<std::mutex> lock(mutex);
  return string_pool.insert(s).first->c_str();
}

ParamValue Param::clamped(const ParamValue& v) const {
  ParamValue r = v;
  if (type->is_string || type->dim == 0) return r;
  if (type->kind == ParamKind::Boolean) {
    r.v[0] = r.v[0] != 0.0 ? 1.0 : 0.0;
    return r;
  }
  if (type->is_int) {
    for (int c = 0; c < type->dim; ++c) r.v[size_t(c)] = std::round(r.v[size_t(c)]);
  }
  if (type->has_range) {
    const auto lo = props.get_doubles(kOfxParamPropMin);
    const auto hi = props.get_doubles(kOfxParamPropMax);
    for (int c = 0; c < type->dim; ++c) {
      const size_t cc = size_t(c);
      if (cc < lo.size()) r.v[cc] = std::max(r.v[cc], lo[cc]);
      if (cc < hi.size()) r.v[cc] = std::min(r.v[cc], hi[cc]);
    }
  }
  return r;
}

void Param::delete_all_keys() {
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (!keys.empty()) {
      value = keys.back().v;
      svalue = keys.back().s;
    }
    keys.clear();
  }
  update_animating_prop();
}

void Param::update_animating_prop() {
  bool animating;
  {
    std::lock_guard<std::mutex> lock(mutex);
    animating = !keys.empty();
  }
  props.set_int(kOfxParamPropIsAnimating, animating ? 1 : 0);
}

void Param::set_constant(const ParamValue& v, bool clear_keys) {
  ParamValue c = clamped(v);
  {
    std::lock_guard<std::mutex> lock(mutex);
    value = c.v;
    svalue = c.s;
    if (clear_keys) keys.clear();
  }
  update_animating_prop();
}

void Param::set_key(double time, const ParamValue& v, Interpolation interp) {
  ParamValue c = clamped(v);
  {
    std::lock_guard<std::mutex> lock(mutex);
    Key k;
    k.time = time;
    k.v = c.v;
    k.s = c.s;
    k.interp = interp;
    auto it = std::lower_bound(keys.begin(), keys.end(), time, [](const Key& a, double t) { return a.time < t; });
    if (it != keys.end() && it->time == time) {
      *it = k;
    } else {
      keys.insert(it, k);
    }
  }
  update_animating_prop();
}

void Param::set_current(double time, const ParamValue& v, Interpolation interp) {
  bool animated;
  {
    std::lock_guard<std::mutex> lock(mutex);
    animated = !keys.empty();
  }
  if (animated) {
    set_key(time, v, interp);
  } else {
    set_constant(v, false);
  }
}

ParamSet::ParamSet(EffectHandle* e, std::string what, MessageSink* sink)
    : effect(e), props(SetKind::ParamSet, std::move(what), sink) {
  define_param_set_props(props);
}

ParamSet::~ParamSet() { magic = kMagicDead; }

ParamSet* ParamSet::from(OfxParamSetHandle h) {
  return has_magic(h, kMagicParamSet) ? reinterpret_cast<ParamSet*>(h) : nullptr;
}

Param* ParamSet::find(std::string_view name) const {
  auto it = by_name.find(name);
  return it == by_name.end() ? nullptr : it->second;
}

celfx::Status validate_value(const Param& p, ParamValue& v) {
  const std::string where = "parameter '" + p.name + "' (" + p.type->name + ")";
  if (p.type->dim == 0) return celfx::Status::bad_param(where + " has no value");
  if (p.type->is_string) {
    if (!v.is_string) return celfx::Status::bad_param(where + " takes a string");
    return celfx::Status::ok();
  }
  if (v.is_string) return celfx::Status::bad_param(where + " takes numbers, not the string '" + v.s + "'");
  if (v.count != p.type->dim) {
    return celfx::Status::bad_param(where + " takes " + std::to_string(p.type->dim) + " value(s), got " +
                                    std::to_string(v.count));
  }
  for (int c = 0; c < v.count; ++c) {
    if (!std::isfinite(v.v[size_t(c)])) return celfx::Status::bad_param(where + ": value is not finite");
  }
  if (p.type->kind == ParamKind::Choice) {
    const int n = p.props.dimension(kOfxParamPropChoiceOption);
    const double x = v.v[0];
    if (x != std::floor(x) || x < 0 || x >= n) {
      return celfx::Status::bad_param(where + ": choice index " + std::to_string(x) + " outside [0, " +
                                      std::to_string(n) + ")");
    }
  }
  return celfx::Status::ok();
}

// --- the suite --------------------------------------------------------------------

namespace {

OfxStatus paramDefine(OfxParamSetHandle set_handle, const char* type_name, const char* name,
                      OfxPropertySetHandle* props_out) {
  ParamSet* set = ParamSet::from(set_handle);
  if (!set) return kOfxStatErrBadHandle;
  MessageSink* sink = set->props.sink();
  if (!type_name || !name || !*name) return kOfxStatErrValue;
  if (set->effect && set->effect->instance) {
    if (sink) sink->warn("plugin tried to define parameter '" + std::string(name) + "' on an instance");
    return kOfxStatErrUnsupported;
  }
  const ParamTypeDesc* type = find_param_type(type_name);
  if (!type) {
    if (sink) {
      sink->warn("plugin defined parameter '" + std::string(name) + "' of type '" + type_name +
                 "', which this host does not support");
    }
    return kOfxStatErrUnknown;
  }
  if (set->find(name)) return kOfxStatErrExists;
  auto param = std::make_unique<Param>(set, type, name, false, sink);
  define_param_props(param->props, *type, name);
  Param* p = param.get();
  set->params.push_back(std::move(param));
  set->by_name[name] = p;
  if (props_out) *props_out = p->props.handle();
  return kOfxStatOK;
}

OfxStatus paramGetHandle(OfxParamSetHandle set_handle, const char* name, OfxParamHandle* param,
                         OfxPropertySetHandle* props_out) {
  ParamSet* set = ParamSet::from(set_handle);
  if (!set) return kOfxStatErrBadHandle;
  if (!name) return kOfxStatErrUnknown;
  Param* p = set->find(name);
  if (!p) return kOfxStatErrUnknown;
  if (param) *param = p->handle();
  if (props_out) *props_out = p->props.handle();
  return kOfxStatOK;
}

OfxStatus paramSetGetPropertySet(OfxParamSetHandle set_handle, OfxPropertySetHandle* props_out) {
  ParamSet* set = ParamSet::from(set_handle);
  if (!set) return kOfxStatErrBadHandle;
  if (!props_out) return kOfxStatErrValue;
  *props_out = set->props.handle();
  return kOfxStatOK;
}

OfxStatus paramGetPropertySet(OfxParamHandle h, OfxPropertySetHandle* props_out) {
  Param* p = Param::from(h);
  if (!p) return kOfxStatErrBadHandle;
  if (!props_out) return kOfxStatErrValue;
  *props_out = p->props.handle();
  return kOfxStatOK;
}

// Writes `v` through the pointers in `ap` as the type wants them.
OfxStatus write_out(const Param& p, const ParamValue& v, va_list ap) {
  if (p.type->is_string) {
    char** out = va_arg(ap, char**);
    if (!out) return kOfxStatErrValue;
    *out = const_cast<char*>(p.intern(v.s));
    return kOfxStatOK;
  }
  for (int c = 0; c < p.type->dim; ++c) {
    if (p.type->is_int) {
      int* out = va_arg(ap, int*);
      if (!out) return kOfxStatErrValue;
      *out = int(std::lround(v.v[size_t(c)]));
    } else {
      double* out = va_arg(ap, double*);
      if (!out) return kOfxStatErrValue;
      *out = v.v[size_t(c)];
    }
  }
  return kOfxStatOK;
}

// Reads a value of p's type from `ap`.
ParamValue read_in(const Param& p, va_list ap) {
  ParamValue v;
  if (p.type->is_string) {
    const char* s = va_arg(ap, const char*);
    v = ParamValue(s ? s : "");
    return v;
  }
  v.count = p.type->dim;
  for (int c = 0; c < p.type->dim; ++c) {
    if (p.type->is_int) {
      v.v[size_t(c)] = va_arg(ap, int);
    } else {
      v.v[size_t(c)] = va_arg(ap, double);
    }
  }
  return v;
}

OfxStatus get_at(Param* p, double time, va_list ap) {
  if (p->type->dim == 0) return kOfxStatErrUnsupported;
  return write_out(*p, p->evaluate(time), ap);
}

double param_time(const Param* p) { return current_time_for(p->set ? p->set->effect : nullptr); }

OfxStatus set_at(Param* p, std::optional<double> key_time, va_list ap) {
  if (p->type->dim == 0) return kOfxStatErrUnsupported;
  ParamValue v = read_in(*p, ap);
  if (p->type->kind == ParamKind::Choice) {
    const int n = p->props.dimension(kOfxParamPropChoiceOption);
    if (v.v[0] < 0 || v.v[0] >= n) return kOfxStatErrValue;
  }
  if (!p->type->is_string) {
    for (int c = 0; c < p->type->dim; ++c)
      if (!std::isfinite(v.v[size_t(c)])) return kOfxStatErrValue;
  }
  // Keys stay sorted only with finite times (interpolate relies on it).
  if (!std::isfinite(key_time ? *key_time : param_time(p))) return kOfxStatErrValue;
  ActionContext* ctx = current_context();
  if (ctx && ctx->rendering && p->props.sink()) {
    p->props.sink()->warn_once("set-in-render:" + p->name,
                               "plugin set parameter '" + p->name + "' during a render, which the spec forbids");
  }
  if (key_time) {
    p->set_key(*key_time, v, Interpolation::Linear);
  } else {
    p->set_current(param_time(p), v, Interpolation::Linear);
  }
  note_plugin_edit(*p);
  return kOfxStatOK;
}

OfxStatus paramGetValue(OfxParamHandle h, ...) {
  Param* p = Param::from(h);
  if (!p) return kOfxStatErrBadHandle;
  va_list ap;
  va_start(ap, h);
  OfxStatus st = get_at(p, param_time(p), ap);
  va_end(ap);
  return st;
}

OfxStatus paramGetValueAtTime(OfxParamHandle h, OfxTime time, ...) {
  Param* p = Param::from(h);
  if (!p) return kOfxStatErrBadHandle;
  va_list ap;
  va_start(ap, time);
  OfxStatus st = get_at(p, time, ap);
  va_end(ap);
  return st;
}

OfxStatus paramGetDerivative(OfxParamHandle h, OfxTime time, ...) {
  Param* p = Param::from(h);
  if (!p) return kOfxStatErrBadHandle;
  if (!p->type->is_double) return kOfxStatErrUnsupported;
  const double eps = 1e-3;
  const ParamValue a = p->evaluate(time - eps), b = p->evaluate(time + eps);
  ParamValue d = a;
  for (int c = 0; c < p->type->dim; ++c) d.v[size_t(c)] = (b.v[size_t(c)] - a.v[size_t(c)]) / (2 * eps);
  va_list ap;
  va_start(ap, time);
  OfxStatus st = write_out(*p, d, ap);
  va_end(ap);
  return st;
}

OfxStatus paramGetIntegral(OfxParamHandle h, OfxTime t1, OfxTime t2, ...) {
  Param* p = Param::from(h);
  if (!p) return kOfxStatErrBadHandle;
  if (!p->type->is_double) return kOfxStatErrUnsupported;
  const int n = 512;  // even
  const double step = (t2 - t1) / n;
  ParamValue sum;
  sum.count = p->type->dim;
  for (int k = 0; k <= n; ++k) {
    const double w = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    const ParamValue v = p->evaluate(t1 + k * step);
    for (int c = 0; c < p->type->dim; ++c) sum.v[size_t(c)] += w * v.v[size_t(c)];
  }
  for (int c = 0; c < p->type->dim; ++c) sum.v[size_t(c)] *= step / 3.0;
  va_list ap;
  va_start(ap, t2);
  OfxStatus st = write_out(*p, sum, ap);
  va_end(ap);
  return st;
}

OfxStatus paramSetValue(OfxParamHandle h, ...) {
  Param* p = Param::from(h);
  if (!p) return kOfxStatErrBadHandle;
  va_list ap;
  va_start(ap, h);
  OfxStatus st = set_at(p, std::nullopt, ap);
  va_end(ap);
  return st;
}

OfxStatus paramSetValueAtTime(OfxParamHandle h, OfxTime time, ...) {
  Param* p = Param::from(h);
  if (!p) return kOfxStatErrBadHandle;
  va_list ap;
  va_start(ap, time);
  OfxStatus st = set_at(p, time, ap);
  va_end(ap);
  return st;
}

OfxStatus paramGetNumKeys(OfxParamHandle h, unsigned int* n) {
  Param* p = Param::from(h);
  if (!p) return kOfxStatErrBadHandle;
  if (!n) return kOfxStatErrValue;
  std::lock_guard<std::mutex> lock(p->mutex);
  *n = unsigned(p->keys.size());
  return kOfxStatOK;
}

OfxStatus paramGetKeyTime(OfxParamHandle h, unsigned int nth, OfxTime* time) {
  Param* p = Param::from(h);
  if (!p) return kOfxStatErrBadHandle;
  if (!time) return kOfxStatErrValue;
  std::lock_guard<std::mutex> lock(p->mutex);
  if (nth >= p->keys.size()) return kOfxStatErrBadIndex;
  *time = p->keys[nth].time;
  return kOfxStatOK;
}

OfxStatus paramGetKeyIndex(OfxParamHandle h, OfxTime time, int direction, int* index) {
  Param* p = Param::from(h);
  if (!p) return kOfxStatErrBadHandle;
  if (!index) return kOfxStatErrValue;
  std::lock_guard<std::mutex> lock(p->mutex);
  const auto& keys = p->keys;
  if (direction == 0) {
    for (size_t k = 0; k < keys.size(); ++k) {
      if (std::fabs(keys[k].time - time) < 1e-9) {
        *index = int(k);
        return kOfxStatOK;
      }
    }
    return kOfxStatFailed;
  }
  if (direction < 0) {
    for (size_t k = keys.size(); k-- > 0;) {
      if (keys[k].time < time) {
        *index = int(k);
        return kOfxStatOK;
      }
    }
    return kOfxStatFailed;
  }
  for (size_t k = 0; k < keys.size(); ++k) {
    if (keys[k].time > time) {
      *index = int(k);
      return kOfxStatOK;
    }
  }
  return kOfxStatFailed;
}

OfxStatus paramDeleteKey(OfxParamHandle h, OfxTime time) {
  Param* p = Param::from(h);
  if (!p) return kOfxStatErrBadHandle;
  {
    std::lock_guard<std::mutex> lock(p->mutex);
    auto it = std::find_if(p->keys.begin(), p->keys.end(),
                           [&](const Key& k) { return std::fabs(k.time - time) < 1e-9; });
    if (it == p->keys.end()) return kOfxStatErrBadIndex;
    // Keep the deleted key's value as the constant when it was the last one.
    if (p->keys.size() == 1) {
      p->value = it->v;
      p->svalue = it->s;
    }
    p->keys.erase(it);
  }
  p->update_animating_prop();
  note_plugin_edit(*p);
  return kOfxStatOK;
}

OfxStatus paramDeleteAllKeys(OfxParamHandle h) {
  Param* p = Param::from(h);
  if (!p) return kOfxStatErrBadHandle;
  p->delete_all_keys();
  note_plugin_edit(*p);
  return kOfxStatOK;
}

OfxStatus paramCopy(OfxParamHandle to_h, OfxParamHandle from_h, OfxTime offset, const OfxRangeD* range) {
  Param* to = Param::from(to_h);
  Param* from = Param::from(from_h);
  if (!to || !from) return kOfxStatErrBadHandle;
  if (to == from) return kOfxStatOK;
  if (to->type != from->type) return kOfxStatErrValue;
  if (!std::isfinite(offset)) return kOfxStatErrValue;
  std::vector<Key> keys;
  std::array<double, 4> value{};
  std::string svalue;
  {
    std::lock_guard<std::mutex> lock(from->mutex);
    keys = from->keys;
    value = from->value;
    svalue = from->svalue;
  }
  for (const Key& k : keys)
    if (!std::isfinite(k.time + offset)) return kOfxStatErrValue;  // shifted out of the doubles
  {
    std::lock_guard<std::mutex> lock(to->mutex);
    if (!range) {
      to->value = value;
      to->svalue = svalue;
      to->keys.clear();
      for (Key k : keys) {
        k.time += offset;
        to->keys.push_back(k);
      }
    } else {
      const double lo = range->min + offset, hi = range->max + offset;
      to->keys.erase(std::remove_if(to->keys.begin(), to->keys.end(),
                                    [&](const Key& k) { return k.time >= lo && k.time <= hi; }),
                     to->keys.end());
      for (Key k : keys) {
        if (k.time < range->min || k.time > range->max) continue;
        k.time += offset;
        to->keys.push_back(k);
      }
      std::sort(to->keys.begin(), to->keys.end(), [](const Key& a, const Key& b) { return a.time < b.time; });
    }
  }
  to->update_animating_prop();
  note_plugin_edit(*to);
  return kOfxStatOK;
}

OfxStatus paramEditBegin(OfxParamSetHandle set_handle, const char* /*name*/) {
  ParamSet* set = ParamSet::from(set_handle);
  if (!set) return kOfxStatErrBadHandle;
  ++set->edit_depth;
  return kOfxStatOK;
}

OfxStatus paramEditEnd(OfxParamSetHandle set_handle) {
  ParamSet* set = ParamSet::from(set_handle);
  if (!set) return kOfxStatErrBadHandle;
  if (set->edit_depth <= 0) return kOfxStatFailed;
  --set->edit_depth;
  return kOfxStatOK;
}

}  // namespace

const OfxParameterSuiteV1 g_parameter_suite = {
    paramDefine,      paramGetHandle,     paramSetGetPropertySet, paramGetPropertySet, paramGetValue,
    paramGetValueAtTime, paramGetDerivative, paramGetIntegral,    paramSetValue,       paramSetValueAtTime,
    paramGetNumKeys,  paramGetKeyTime,    paramGetKeyIndex,       paramDeleteKey,      paramDeleteAllKeys,
    paramCopy,        paramEditBegin,     paramEditEnd,
};

}  // namespace celfx::host::detail
