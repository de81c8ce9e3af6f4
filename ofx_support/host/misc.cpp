// SPDX-License-Identifier: Apache-2.0
// Small public helpers of host.h.
#include <algorithm>

#include "ofx_support/host/internal.h"

namespace celfx::host {

ParamValue::ParamValue(std::initializer_list<double> xs) {
  for (double x : xs) {
    if (count < 4) v[size_t(count++)] = x;
  }
}

ParamValue ParamValue::numbers(const double* xs, int n) {
  ParamValue r;
  for (int k = 0; k < n && k < 4; ++k) r.v[size_t(k)] = xs[k];
  r.count = std::min(n, 4);
  return r;
}

const char* to_string(MessageType type) {
  switch (type) {
    case MessageType::Fatal: return "fatal";
    case MessageType::Error: return "error";
    case MessageType::Warning: return "warning";
    case MessageType::Message: return "message";
    case MessageType::Log: return "log";
    case MessageType::Question: return "question";
  }
  return "message";
}

bool PluginInfo::supports_context(std::string_view context) const {
  return std::find(contexts.begin(), contexts.end(), context) != contexts.end();
}

bool ParamInfo::is_string() const { return type == kOfxParamTypeString || type == kOfxParamTypeCustom; }
bool ParamInfo::is_integer() const {
  return type == kOfxParamTypeInteger || type == kOfxParamTypeInteger2D || type == kOfxParamTypeInteger3D ||
         type == kOfxParamTypeBoolean || type == kOfxParamTypeChoice;
}
bool ParamInfo::has_value() const {
  return type != kOfxParamTypeGroup && type != kOfxParamTypePage && type != kOfxParamTypePushButton;
}

const ClipInfo* EffectDescriptor::find_clip(std::string_view name) const {
  for (const auto& c : clips)
    if (c.name == name) return &c;
  return nullptr;
}

const ParamInfo* EffectDescriptor::find_param(std::string_view name) const {
  for (const auto& p : params)
    if (p.name == name) return &p;
  return nullptr;
}

const char* ofx_status_name(int status) {
  switch (status) {
    case kOfxStatOK: return "kOfxStatOK";
    case kOfxStatFailed: return "kOfxStatFailed";
    case kOfxStatErrFatal: return "kOfxStatErrFatal";
    case kOfxStatErrUnknown: return "kOfxStatErrUnknown";
    case kOfxStatErrMissingHostFeature: return "kOfxStatErrMissingHostFeature";
    case kOfxStatErrUnsupported: return "kOfxStatErrUnsupported";
    case kOfxStatErrExists: return "kOfxStatErrExists";
    case kOfxStatErrFormat: return "kOfxStatErrFormat";
    case kOfxStatErrMemory: return "kOfxStatErrMemory";
    case kOfxStatErrBadHandle: return "kOfxStatErrBadHandle";
    case kOfxStatErrBadIndex: return "kOfxStatErrBadIndex";
    case kOfxStatErrValue: return "kOfxStatErrValue";
    case kOfxStatReplyYes: return "kOfxStatReplyYes";
    case kOfxStatReplyNo: return "kOfxStatReplyNo";
    case kOfxStatReplyDefault: return "kOfxStatReplyDefault";
    case kOfxStatErrImageFormat: return "kOfxStatErrImageFormat";
    default: return "unknown OfxStatus";
  }
}

}  // namespace celfx::host
