// SPDX-License-Identifier: Apache-2.0
// The host and its suites, and the property-set helper.
#include <mutex>

#include "ofx_support/plugin/adapter.h"

namespace celfx::ofx {
namespace {

std::mutex g_mutex;
OfxHost* g_host = nullptr;                   // guarded by g_mutex
std::shared_ptr<const HostSuites> g_suites;  // guarded by g_mutex

template <typename Suite>
const Suite* fetch(OfxHost* host, const char* name, int version) {
  if (!host || !host->fetchSuite) return nullptr;
  return static_cast<const Suite*>(host->fetchSuite(host->host, name, version));
}

std::shared_ptr<const HostSuites> fetch_from(OfxHost* host) {
  auto s = std::make_shared<HostSuites>();
  s->host = host;
  s->prop = fetch<OfxPropertySuiteV1>(host, kOfxPropertySuite, 1);
  s->effect = fetch<OfxImageEffectSuiteV1>(host, kOfxImageEffectSuite, 1);
  s->param = fetch<OfxParameterSuiteV1>(host, kOfxParameterSuite, 1);
  s->memory = fetch<OfxMemorySuiteV1>(host, kOfxMemorySuite, 1);
  s->thread = fetch<OfxMultiThreadSuiteV1>(host, kOfxMultiThreadSuite, 1);
  s->message_v2 = fetch<OfxMessageSuiteV2>(host, kOfxMessageSuite, 2);
  if (!s->message_v2) s->message_v1 = fetch<OfxMessageSuiteV1>(host, kOfxMessageSuite, 1);
  s->progress_v2 = fetch<OfxProgressSuiteV2>(host, kOfxProgressSuite, 2);
  if (!s->progress_v2) s->progress_v1 = fetch<OfxProgressSuiteV1>(host, kOfxProgressSuite, 1);
  if (s->prop && s->host_int(kFnOfxImageEffectPropMultiPlanar, 0) != 0)
    s->plane = fetch<FnOfxImageEffectPlaneSuiteV2>(host, kFnOfxImageEffectPlaneSuite, 2);
  return s;
}

}  // namespace

bool HostSuites::post_message(void* handle, const char* type, const std::string& text) const noexcept {
  // The text goes through "%s": a message holding '%' must not be a format.
  if (message_v2 && message_v2->message) {
    message_v2->message(handle, type, "celfx", "%s", text.c_str());
    return true;
  }
  if (message_v1 && message_v1->message) {
    message_v1->message(handle, type, "celfx", "%s", text.c_str());
    return true;
  }
  return false;
}

unsigned HostSuites::cpu_count() const noexcept {
  unsigned n = 0;
  if (!thread || !thread->multiThreadNumCPUs || thread->multiThreadNumCPUs(&n) != kOfxStatOK || n == 0) return 1;
  return n;
}

int HostSuites::host_int(const char* name, int def) const noexcept {
  int v = def;
  if (!prop || !host || !host->host || prop->propGetInt(host->host, name, 0, &v) != kOfxStatOK) return def;
  return v;
}

void store_host(OfxHost* host) noexcept {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (host != g_host) g_suites.reset();
  g_host = host;
}

std::shared_ptr<const HostSuites> fetch_suites() {
  std::lock_guard<std::mutex> lock(g_mutex);
  g_suites = g_host ? fetch_from(g_host) : nullptr;
  return g_suites;
}

std::shared_ptr<const HostSuites> current_suites() {
  std::lock_guard<std::mutex> lock(g_mutex);
  if (!g_suites && g_host) g_suites = fetch_from(g_host);
  return g_suites;
}

void throw_host_error(OfxStatus st, const std::string& what) {
  const OfxStatus returned = st == kOfxStatErrMemory || st == kOfxStatErrBadHandle ? st : kOfxStatFailed;
  throw HostError(returned, what + " (OFX status " + std::to_string(st) + ")");
}

Props effect_props(const HostSuites& s, OfxImageEffectHandle h) {
  OfxPropertySetHandle p = nullptr;
  OfxStatus st = s.effect->getPropertySet(h, &p);
  if (st != kOfxStatOK || !p) throw_host_error(st, "the host gave no property set for the effect");
  return Props(*s.prop, p);
}

OfxParamSetHandle effect_params(const HostSuites& s, OfxImageEffectHandle h) {
  OfxParamSetHandle p = nullptr;
  OfxStatus st = s.effect->getParamSet(h, &p);
  if (st != kOfxStatOK || !p) throw_host_error(st, "the host gave no parameter set for the effect");
  return p;
}

// -- Props ---------------------------------------------------------------------

void Props::check(OfxStatus st, const char* name, const char* what, Need need) const {
  if (st == kOfxStatOK || need == Need::Optional) return;
  throw_host_error(st, std::string("the host could not ") + what + " property " + name);
}

void Props::set_int(const char* name, int value, Need need, int index) const {
  check(s_->propSetInt(h_, name, index, value), name, "set", need);
}
void Props::set_double(const char* name, double value, Need need, int index) const {
  check(s_->propSetDouble(h_, name, index, value), name, "set", need);
}
void Props::set_string(const char* name, const std::string& value, Need need, int index) const {
  check(s_->propSetString(h_, name, index, value.c_str()), name, "set", need);
}
void Props::set_pointer(const char* name, void* value, Need need) const {
  check(s_->propSetPointer(h_, name, 0, value), name, "set", need);
}
void Props::set_ints(const char* name, const std::vector<int>& values, Need need) const {
  check(s_->propSetIntN(h_, name, int(values.size()), values.data()), name, "set", need);
}
void Props::set_doubles(const char* name, const std::vector<double>& values, Need need) const {
  check(s_->propSetDoubleN(h_, name, int(values.size()), values.data()), name, "set", need);
}
void Props::set_strings(const char* name, const std::vector<std::string>& values, Need need) const {
  std::vector<const char*> ptrs;
  ptrs.reserve(values.size());
  for (const auto& v : values) ptrs.push_back(v.c_str());
  check(s_->propSetStringN(h_, name, int(ptrs.size()), ptrs.data()), name, "set", need);
}

int Props::get_int(const char* name, int index) const {
  int v = 0;
  check(s_->propGetInt(h_, name, index, &v), name, "read", Need::Required);
  return v;
}
double Props::get_double(const char* name, int index) const {
  double v = 0;
  check(s_->propGetDouble(h_, name, index, &v), name, "read", Need::Required);
  return v;
}
std::string Props::get_string(const char* name, int index) const {
  char* v = nullptr;
  check(s_->propGetString(h_, name, index, &v), name, "read", Need::Required);
  return v ? std::string(v) : std::string();
}
void* Props::get_pointer(const char* name) const {
  void* v = nullptr;
  check(s_->propGetPointer(h_, name, 0, &v), name, "read", Need::Required);
  return v;
}
int Props::get_int_or(const char* name, int def, int index) const {
  int v = 0;
  return s_->propGetInt(h_, name, index, &v) == kOfxStatOK ? v : def;
}
double Props::get_double_or(const char* name, double def, int index) const {
  double v = 0;
  return s_->propGetDouble(h_, name, index, &v) == kOfxStatOK ? v : def;
}
std::string Props::get_string_or(const char* name, const std::string& def, int index) const {
  char* v = nullptr;
  return s_->propGetString(h_, name, index, &v) == kOfxStatOK && v ? std::string(v) : def;
}
int Props::dimension_or(const char* name, int def) const {
  int n = 0;
  if (s_->propGetDimension(h_, name, &n) != kOfxStatOK) return def;
  return n;
}

void* Props::get_pointer_or(const char* name, void* def) const {
  void* v = nullptr;
  return s_->propGetPointer(h_, name, 0, &v) == kOfxStatOK ? v : def;
}

ActionArgs read_action_args(const Props& in) {
  ActionArgs a;
  a.time = in.get_double_or(kOfxPropTime, 0.0);
  a.scale_x = in.get_double_or(kOfxImageEffectPropRenderScale, 1.0, 0);
  a.scale_y = in.get_double_or(kOfxImageEffectPropRenderScale, a.scale_x, 1);
  // A scale that is not a positive finite number would make every region
  // meaningless: treat it as full resolution.
  if (!(a.scale_x > 0) || a.scale_x > 1e6) a.scale_x = 1;
  if (!(a.scale_y > 0) || a.scale_y > 1e6) a.scale_y = 1;
  return a;
}

}  // namespace celfx::ofx
