// SPDX-License-Identifier: Apache-2.0
// The host: its property set (what celfx tells plugins it can do) and
// fetchSuite. Unknown suites and versions answer NULL.
#include <cstdlib>
#include <cstring>

#include "ofx_support/host/internal.h"

namespace celfx::host::detail {

bool multiplane_offered() {
  static const bool on = [] {
    const char* e = std::getenv("CELFX_HOST_NO_MULTIPLANE");
    return !(e && *e && std::strcmp(e, "0") != 0);
  }();
  return on;
}

PropertySet& host_props() {
  // Never destroyed: plugins may keep the handle until they are unloaded.
  static PropertySet* ps = [] {
    auto* p = new PropertySet(SetKind::Host, "host property set");
    define_host_props(*p);
    p->set_read_only_to_plugin(true);
    return p;
  }();
  return *ps;
}

const void* fetch_suite(OfxPropertySetHandle /*host*/, const char* name, int version) {
  if (!name) return nullptr;
  auto is = [&](const char* n) { return std::strcmp(name, n) == 0; };
  if (is(kOfxPropertySuite) && version == 1) return &g_property_suite;
  if (is(kOfxImageEffectSuite) && version == 1) return &g_image_effect_suite;
  if (is(kOfxParameterSuite) && version == 1) return &g_parameter_suite;
  if (is(kOfxMemorySuite) && version == 1) return &g_memory_suite;
  if (is(kOfxMultiThreadSuite) && version == 1) return &g_multithread_suite;
  if (is(kOfxMessageSuite) && version == 1) return &g_message_suite_v1;
  if (is(kOfxMessageSuite) && version == 2) return &g_message_suite_v2;
  if (is(kOfxProgressSuite) && version == 1) return &g_progress_suite_v1;
  if (is(kOfxProgressSuite) && version == 2) return &g_progress_suite_v2;
  if (is(kOfxTimeLineSuite) && version == 1) return &g_timeline_suite;
  if (is(kFnOfxImageEffectPlaneSuite) && version == 2 && multiplane_offered()) return &g_plane_suite;
  return nullptr;
}

OfxHost* host_struct() {
  static OfxHost* host = new OfxHost{host_props().handle(), fetch_suite};
  return host;
}

}  // namespace celfx::host::detail
