// SPDX-License-Identifier: Apache-2.0
// Parameter values and keyframes as typed after --fx ("size=4",
// "colour=1,0.5,0", "mode=Hard", "offset=0,0@1;10,5@24"), checked against a
// descriptor with every parameter kind (fuzz_descriptor.h). The input is the
// whole "name=value" text. An accepted assignment must hold what the
// parameter can take: the right number of finite components, whole numbers
// for integer kinds, values inside the declared range, a valid choice index,
// and finite key times.
#include <cmath>
#include <cstdint>
#include <string>

#include "fuzz_bytes.h"
#include "fuzz_descriptor.h"
#include "ofx_support/runner/param_text.h"

namespace {

using celfx::host::ParamInfo;
using celfx::host::ParamValue;

void check_value(const ParamValue& v, const ParamInfo& p, const std::string& text) {
  if (p.is_string()) {
    CELFX_FUZZ_CHECK(v.is_string, text);
    return;
  }
  CELFX_FUZZ_CHECK(!v.is_string && v.count == p.dimension, text);
  for (int i = 0; i < p.dimension; ++i) {
    const double x = v[i];
    CELFX_FUZZ_CHECK(std::isfinite(x), text);
    if (p.is_integer()) CELFX_FUZZ_CHECK(x == std::floor(x), text);
    if (p.has_range) CELFX_FUZZ_CHECK(x >= p.min[size_t(i)] && x <= p.max[size_t(i)], text);
    if (!p.options.empty()) CELFX_FUZZ_CHECK(x >= 0 && x < double(p.options.size()), text);
    if (p.type == kOfxParamTypeBoolean) CELFX_FUZZ_CHECK(x == 0 || x == 1, text);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto& desc = celfx::fuzz::fuzz_descriptor();
  celfx::runner::ParamAssignment a;
  const celfx::Status s = celfx::runner::parse_assignment(a, text, desc, "org.celfx.Fuzz");
  if (!s) {
    CELFX_FUZZ_CHECK(!s.message().empty(), text);
    return 0;
  }
  const ParamInfo* p = desc.find_param(a.name);
  CELFX_FUZZ_CHECK(p && p->has_value(), text);
  if (a.keys.empty()) {
    check_value(a.constant, *p, text);
  } else {
    CELFX_FUZZ_CHECK(!p->is_string(), text);
    for (const auto& k : a.keys) {
      CELFX_FUZZ_CHECK(std::isfinite(k.time), text);
      check_value(k.value, *p, text);
    }
  }
  return 0;
}
