// SPDX-License-Identifier: Apache-2.0
// Property sets and the property suite v1.
//
// Strict: a property the set does not define is kOfxStatErrUnknown, a value
// of the wrong type kOfxStatErrValue, an index outside a fixed dimension (or
// outside the values for a get) kOfxStatErrBadIndex. Setting past the end of
// a variable-dimension property grows it, up to kMaxPropDimension values: a
// plugin setting index 200000000 gets kOfxStatErrBadIndex, not a host that
// tries to allocate gigabytes (found by fuzz_ofx_suites). Strings returned to the plugin are
// owned by the set and stay valid until that property changes. Unknown or
// mistyped sets are also reported once as host warnings to the owner.
#include <cstring>

#include "ofx_support/host/internal.h"

namespace celfx::host::detail {

namespace {
// Far beyond any real list (choice options, page children, components).
constexpr int kMaxPropDimension = 1 << 16;
}  // namespace

const char* prop_type_name(PropType t) {
  switch (t) {
    case PropType::Pointer: return "pointer";
    case PropType::String: return "string";
    case PropType::Double: return "double";
    case PropType::Int: return "int";
  }
  return "?";
}

int Property::size() const {
  switch (type) {
    case PropType::Pointer: return int(p.size());
    case PropType::String: return int(s.size());
    case PropType::Double: return int(d.size());
    case PropType::Int: return int(i.size());
  }
  return 0;
}

void Property::resize(int n) {
  switch (type) {
    case PropType::Pointer: p.resize(size_t(n), nullptr); break;
    case PropType::String: s.resize(size_t(n)); break;
    case PropType::Double: d.resize(size_t(n), 0.0); break;
    case PropType::Int: i.resize(size_t(n), 0); break;
  }
}

PropertySet::PropertySet(SetKind kind, std::string what, MessageSink* sink)
    : kind_(kind), what_(std::move(what)), sink_(sink) {}

PropertySet::~PropertySet() { header_.magic = kMagicDead; }

PropertySet* PropertySet::from(OfxPropertySetHandle h) {
  if (!has_magic(h, kMagicPropSet)) return nullptr;
  Header hd;
  std::memcpy(&hd, h, sizeof hd);
  return hd.self;
}

namespace {
template <typename V>
Property make_prop(PropType t, int fixed_dim, std::vector<V> values, std::vector<V> Property::*member) {
  Property p;
  p.type = t;
  p.fixed_dim = fixed_dim == -2 ? int(values.size()) : fixed_dim;
  p.*member = std::move(values);
  p.defaults = std::make_shared<const Property>(p);
  return p;
}
}  // namespace

void PropertySet::def_int(const std::string& name, std::vector<int> values, int fixed_dim) {
  std::lock_guard<std::mutex> lock(mutex_);
  props_[name] = make_prop(PropType::Int, fixed_dim, std::move(values), &Property::i);
}
void PropertySet::def_double(const std::string& name, std::vector<double> values, int fixed_dim) {
  std::lock_guard<std::mutex> lock(mutex_);
  props_[name] = make_prop(PropType::Double, fixed_dim, std::move(values), &Property::d);
}
void PropertySet::def_string(const std::string& name, std::vector<std::string> values, int fixed_dim) {
  std::lock_guard<std::mutex> lock(mutex_);
  props_[name] = make_prop(PropType::String, fixed_dim, std::move(values), &Property::s);
}
void PropertySet::def_pointer(const std::string& name, std::vector<void*> values, int fixed_dim) {
  std::lock_guard<std::mutex> lock(mutex_);
  props_[name] = make_prop(PropType::Pointer, fixed_dim, std::move(values), &Property::p);
}

void PropertySet::copy_from(const PropertySet& other) {
  if (&other == this) return;
  std::map<std::string, Property, std::less<>> copy;
  {
    std::lock_guard<std::mutex> lock(other.mutex_);
    copy = other.props_;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [k, v] : copy) props_[k] = std::move(v);
}

bool PropertySet::has(std::string_view name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  return find_locked(name) != nullptr;
}

Property* PropertySet::find_locked(std::string_view name) {
  auto it = props_.find(name);
  return it == props_.end() ? nullptr : &it->second;
}
const Property* PropertySet::find_locked(std::string_view name) const {
  auto it = props_.find(name);
  return it == props_.end() ? nullptr : &it->second;
}

// --- host-side access -------------------------------------------------------

int PropertySet::get_int(std::string_view name, int index, int def) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Property* p = find_locked(name);
  if (!p || index < 0 || index >= p->size()) return def;
  if (p->type == PropType::Int) return p->i[size_t(index)];
  if (p->type == PropType::Double) return int(p->d[size_t(index)]);
  return def;
}

double PropertySet::get_double(std::string_view name, int index, double def) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Property* p = find_locked(name);
  if (!p || index < 0 || index >= p->size()) return def;
  if (p->type == PropType::Double) return p->d[size_t(index)];
  if (p->type == PropType::Int) return p->i[size_t(index)];
  return def;
}

std::string PropertySet::get_string(std::string_view name, int index, const std::string& def) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Property* p = find_locked(name);
  if (!p || p->type != PropType::String || index < 0 || index >= p->size()) return def;
  return p->s[size_t(index)];
}

void* PropertySet::get_pointer(std::string_view name, int index) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Property* p = find_locked(name);
  if (!p || p->type != PropType::Pointer || index < 0 || index >= p->size()) return nullptr;
  return p->p[size_t(index)];
}

std::vector<int> PropertySet::get_ints(std::string_view name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Property* p = find_locked(name);
  if (!p) return {};
  if (p->type == PropType::Int) return p->i;
  if (p->type == PropType::Double) return std::vector<int>(p->d.begin(), p->d.end());
  return {};
}

std::vector<double> PropertySet::get_doubles(std::string_view name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Property* p = find_locked(name);
  if (!p) return {};
  if (p->type == PropType::Double) return p->d;
  if (p->type == PropType::Int) return std::vector<double>(p->i.begin(), p->i.end());
  return {};
}

std::vector<std::string> PropertySet::get_strings(std::string_view name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Property* p = find_locked(name);
  if (!p || p->type != PropType::String) return {};
  return p->s;
}

int PropertySet::dimension(std::string_view name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const Property* p = find_locked(name);
  return p ? p->size() : -1;
}

Property& PropertySet::host_prop_locked(const std::string& name, PropType t) {
  auto it = props_.find(name);
  if (it == props_.end() || it->second.type != t) {
    Property p;
    p.type = t;
    p.fixed_dim = -1;
    p.defaults = std::make_shared<const Property>(p);
    it = props_.insert_or_assign(name, std::move(p)).first;
  }
  return it->second;
}

namespace {
void ensure_index(Property& p, int index) {
  if (index >= p.size()) p.resize(index + 1);
}
}  // namespace

void PropertySet::set_int(const std::string& name, int value, int index) {
  std::lock_guard<std::mutex> lock(mutex_);
  Property& p = host_prop_locked(name, PropType::Int);
  ensure_index(p, index);
  p.i[size_t(index)] = value;
}
void PropertySet::set_double(const std::string& name, double value, int index) {
  std::lock_guard<std::mutex> lock(mutex_);
  Property& p = host_prop_locked(name, PropType::Double);
  ensure_index(p, index);
  p.d[size_t(index)] = value;
}
void PropertySet::set_string(const std::string& name, const std::string& value, int index) {
  std::lock_guard<std::mutex> lock(mutex_);
  Property& p = host_prop_locked(name, PropType::String);
  ensure_index(p, index);
  p.s[size_t(index)] = value;
}
void PropertySet::set_pointer(const std::string& name, void* value, int index) {
  std::lock_guard<std::mutex> lock(mutex_);
  Property& p = host_prop_locked(name, PropType::Pointer);
  ensure_index(p, index);
  p.p[size_t(index)] = value;
}
void PropertySet::set_ints(const std::string& name, const std::vector<int>& values) {
  std::lock_guard<std::mutex> lock(mutex_);
  Property& p = host_prop_locked(name, PropType::Int);
  p.i = values;
}
void PropertySet::set_doubles(const std::string& name, const std::vector<double>& values) {
  std::lock_guard<std::mutex> lock(mutex_);
  Property& p = host_prop_locked(name, PropType::Double);
  p.d = values;
}
void PropertySet::set_strings(const std::string& name, const std::vector<std::string>& values) {
  std::lock_guard<std::mutex> lock(mutex_);
  Property& p = host_prop_locked(name, PropType::String);
  p.s = values;
}

// --- plugin-side access -----------------------------------------------------

// Called with mutex_ held.
OfxStatus PropertySet::check_plugin_access(const char* name, PropType t, Property*& prop, bool setting) {
  prop = find_locked(name);
  if (!prop) {
    if (setting && sink_) {
      sink_->warn_once(std::string("unknown:") + what_ + ":" + name,
                       "plugin set unknown property '" + std::string(name) + "' on " + what_ +
                           " (kOfxStatErrUnknown)");
    }
    return kOfxStatErrUnknown;
  }
  if (prop->type != t) {
    if (sink_) {
      sink_->warn_once(std::string("type:") + what_ + ":" + name + (setting ? ":set" : ":get"),
                       std::string("plugin ") + (setting ? "set" : "got") + " property '" + name + "' of " +
                           what_ + " as " + prop_type_name(t) + ", but it is a " + prop_type_name(prop->type) +
                           " property (kOfxStatErrValue)");
    }
    return kOfxStatErrValue;
  }
  if (setting && read_only_to_plugin_) {
    if (sink_)
      sink_->warn_once(std::string("read-only:") + what_ + ":" + name,
                       "plugin set property '" + std::string(name) + "' of " + what_ +
                           ", which plugins may only read (kOfxStatErrValue)");
    return kOfxStatErrValue;
  }
  return kOfxStatOK;
}

namespace {
void store(Property& p, int index, const void* value) {
  switch (p.type) {
    case PropType::Pointer: p.p[size_t(index)] = *static_cast<void* const*>(value); break;
    case PropType::String: {
      const char* s = *static_cast<const char* const*>(value);
      p.s[size_t(index)] = s ? s : "";
      break;
    }
    case PropType::Double: p.d[size_t(index)] = *static_cast<const double*>(value); break;
    case PropType::Int: p.i[size_t(index)] = *static_cast<const int*>(value); break;
  }
}

void load(Property& p, int index, void* value) {
  switch (p.type) {
    case PropType::Pointer: *static_cast<void**>(value) = p.p[size_t(index)]; break;
    case PropType::String: *static_cast<char**>(value) = const_cast<char*>(p.s[size_t(index)].c_str()); break;
    case PropType::Double: *static_cast<double*>(value) = p.d[size_t(index)]; break;
    case PropType::Int: *static_cast<int*>(value) = p.i[size_t(index)]; break;
  }
}

size_t elem_size(PropType t) {
  switch (t) {
    case PropType::Pointer: return sizeof(void*);
    case PropType::String: return sizeof(char*);
    case PropType::Double: return sizeof(double);
    case PropType::Int: return sizeof(int);
  }
  return 0;
}
}  // namespace

OfxStatus PropertySet::ofx_set(const char* name, int index, PropType t, const void* value) {
  if (!name) return kOfxStatErrUnknown;
  std::lock_guard<std::mutex> lock(mutex_);
  Property* p = nullptr;
  if (OfxStatus st = check_plugin_access(name, t, p, true); st != kOfxStatOK) return st;
  if (index < 0 || (p->fixed_dim >= 0 && index >= p->fixed_dim)) return kOfxStatErrBadIndex;
  if (index >= kMaxPropDimension) {
    if (sink_)
      sink_->warn_once(std::string("dimension:") + what_ + ":" + name,
                       "plugin set property '" + std::string(name) + "' of " + what_ + " at index " +
                           std::to_string(index) + ", beyond the " + std::to_string(kMaxPropDimension) +
                           " values this host keeps (kOfxStatErrBadIndex)");
    return kOfxStatErrBadIndex;
  }
  ensure_index(*p, index);
  store(*p, index, value);
  return kOfxStatOK;
}

OfxStatus PropertySet::ofx_set_n(const char* name, int count, PropType t, const void* values) {
  if (!name) return kOfxStatErrUnknown;
  std::lock_guard<std::mutex> lock(mutex_);
  Property* p = nullptr;
  if (OfxStatus st = check_plugin_access(name, t, p, true); st != kOfxStatOK) return st;
  if (count < 0 || count > kMaxPropDimension || (p->fixed_dim >= 0 && count > p->fixed_dim))
    return kOfxStatErrBadIndex;
  if (count > 0 && !values) return kOfxStatErrValue;
  if (p->fixed_dim < 0) p->resize(count);
  const auto* bytes = static_cast<const unsigned char*>(values);
  for (int k = 0; k < count; ++k) store(*p, k, bytes + size_t(k) * elem_size(t));
  return kOfxStatOK;
}

OfxStatus PropertySet::ofx_get(const char* name, int index, PropType t, void* value) {
  if (!name) return kOfxStatErrUnknown;
  if (!value) return kOfxStatErrValue;
  std::lock_guard<std::mutex> lock(mutex_);
  Property* p = nullptr;
  if (OfxStatus st = check_plugin_access(name, t, p, false); st != kOfxStatOK) return st;
  if (index < 0 || index >= p->size()) return kOfxStatErrBadIndex;
  load(*p, index, value);
  return kOfxStatOK;
}

OfxStatus PropertySet::ofx_get_n(const char* name, int count, PropType t, void* values) {
  if (!name) return kOfxStatErrUnknown;
  std::lock_guard<std::mutex> lock(mutex_);
  Property* p = nullptr;
  if (OfxStatus st = check_plugin_access(name, t, p, false); st != kOfxStatOK) return st;
  if (count < 0 || count > p->size()) return kOfxStatErrBadIndex;
  if (count > 0 && !values) return kOfxStatErrValue;
  auto* bytes = static_cast<unsigned char*>(values);
  for (int k = 0; k < count; ++k) load(*p, k, bytes + size_t(k) * elem_size(t));
  return kOfxStatOK;
}

OfxStatus PropertySet::ofx_reset(const char* name) {
  if (!name) return kOfxStatErrUnknown;
  std::lock_guard<std::mutex> lock(mutex_);
  Property* p = find_locked(name);
  if (!p) return kOfxStatErrUnknown;
  if (read_only_to_plugin_) return kOfxStatErrValue;
  if (p->defaults) {
    auto defaults = p->defaults;
    *p = *defaults;
    p->defaults = defaults;
  }
  return kOfxStatOK;
}

OfxStatus PropertySet::ofx_dimension(const char* name, int* count) {
  if (!name) return kOfxStatErrUnknown;
  if (!count) return kOfxStatErrValue;
  std::lock_guard<std::mutex> lock(mutex_);
  Property* p = find_locked(name);
  if (!p) return kOfxStatErrUnknown;
  *count = p->size();
  return kOfxStatOK;
}

// --- the suite ----------------------------------------------------------------

namespace {

#define CELFX_PS(h)                          \
  PropertySet* ps = PropertySet::from(h);    \
  if (!ps) return kOfxStatErrBadHandle

OfxStatus propSetPointer(OfxPropertySetHandle h, const char* n, int i, void* v) {
  CELFX_PS(h);
  return ps->ofx_set(n, i, PropType::Pointer, &v);
}
OfxStatus propSetString(OfxPropertySetHandle h, const char* n, int i, const char* v) {
  CELFX_PS(h);
  return ps->ofx_set(n, i, PropType::String, &v);
}
OfxStatus propSetDouble(OfxPropertySetHandle h, const char* n, int i, double v) {
  CELFX_PS(h);
  return ps->ofx_set(n, i, PropType::Double, &v);
}
OfxStatus propSetInt(OfxPropertySetHandle h, const char* n, int i, int v) {
  CELFX_PS(h);
  return ps->ofx_set(n, i, PropType::Int, &v);
}
OfxStatus propSetPointerN(OfxPropertySetHandle h, const char* n, int c, void* const* v) {
  CELFX_PS(h);
  return ps->ofx_set_n(n, c, PropType::Pointer, v);
}
OfxStatus propSetStringN(OfxPropertySetHandle h, const char* n, int c, const char* const* v) {
  CELFX_PS(h);
  return ps->ofx_set_n(n, c, PropType::String, v);
}
OfxStatus propSetDoubleN(OfxPropertySetHandle h, const char* n, int c, const double* v) {
  CELFX_PS(h);
  return ps->ofx_set_n(n, c, PropType::Double, v);
}
OfxStatus propSetIntN(OfxPropertySetHandle h, const char* n, int c, const int* v) {
  CELFX_PS(h);
  return ps->ofx_set_n(n, c, PropType::Int, v);
}
OfxStatus propGetPointer(OfxPropertySetHandle h, const char* n, int i, void** v) {
  CELFX_PS(h);
  return ps->ofx_get(n, i, PropType::Pointer, v);
}
OfxStatus propGetString(OfxPropertySetHandle h, const char* n, int i, char** v) {
  CELFX_PS(h);
  return ps->ofx_get(n, i, PropType::String, v);
}
OfxStatus propGetDouble(OfxPropertySetHandle h, const char* n, int i, double* v) {
  CELFX_PS(h);
  return ps->ofx_get(n, i, PropType::Double, v);
}
OfxStatus propGetInt(OfxPropertySetHandle h, const char* n, int i, int* v) {
  CELFX_PS(h);
  return ps->ofx_get(n, i, PropType::Int, v);
}
OfxStatus propGetPointerN(OfxPropertySetHandle h, const char* n, int c, void** v) {
  CELFX_PS(h);
  return ps->ofx_get_n(n, c, PropType::Pointer, v);
}
OfxStatus propGetStringN(OfxPropertySetHandle h, const char* n, int c, char** v) {
  CELFX_PS(h);
  return ps->ofx_get_n(n, c, PropType::String, v);
}
OfxStatus propGetDoubleN(OfxPropertySetHandle h, const char* n, int c, double* v) {
  CELFX_PS(h);
  return ps->ofx_get_n(n, c, PropType::Double, v);
}
OfxStatus propGetIntN(OfxPropertySetHandle h, const char* n, int c, int* v) {
  CELFX_PS(h);
  return ps->ofx_get_n(n, c, PropType::Int, v);
}
OfxStatus propReset(OfxPropertySetHandle h, const char* n) {
  CELFX_PS(h);
  return ps->ofx_reset(n);
}
OfxStatus propGetDimension(OfxPropertySetHandle h, const char* n, int* c) {
  CELFX_PS(h);
  return ps->ofx_dimension(n, c);
}

#undef CELFX_PS
}  // namespace

const OfxPropertySuiteV1 g_property_suite = {
    propSetPointer,  propSetString,  propSetDouble,  propSetInt,     propSetPointerN, propSetStringN,
    propSetDoubleN,  propSetIntN,    propGetPointer, propGetString,  propGetDouble,   propGetInt,
    propGetPointerN, propGetStringN, propGetDoubleN, propGetIntN,    propReset,       propGetDimension,
};

}  // namespace celfx::host::detail
