// SPDX-License-Identifier: Apache-2.0
// Message suite v1 and v2, progress suite v1 and v2, timeline suite v1.
//
// Messages are recorded on the instance (or, during load/describe, on the
// plugin) and forwarded to the live callback. The host is headless: a
// question is answered kOfxStatReplyNo (the safe answer).
#include <cstdarg>
#include <cstdio>
#include <cstring>

#include "ofx_support/host/internal.h"

namespace celfx::host::detail {

void PluginState::post(const Message& message) {
  MessageCallback cb;
  {
    std::lock_guard<std::mutex> lock(messages_mutex);
    messages.push_back(message);
    cb = callback;
  }
  if (cb) cb(info.id, message);
}

void InstanceState::post(const Message& message) {
  MessageCallback cb;
  {
    std::lock_guard<std::mutex> lock(messages_mutex);
    messages.push_back(message);
    if (message.persistent) persistent = message;
    cb = callback;
  }
  if (cb) cb(plugin->info.id, message);
}

MessageSink* sink_for_handle(const void* handle) {
  if (EffectHandle* e = EffectHandle::from(handle)) {
    return e->instance ? static_cast<MessageSink*>(e->instance) : static_cast<MessageSink*>(e->plugin);
  }
  ActionContext* ctx = current_context();
  return ctx ? ctx->sink : nullptr;
}

double current_time_for(const EffectHandle* effect) {
  InstanceState* inst = effect ? effect->instance : nullptr;
  for (ActionContext* ctx = current_context(); ctx; ctx = ctx->previous) {
    if (ctx->instance == inst && ctx->has_time) return ctx->time;
  }
  if (!inst) return 0;
  std::lock_guard<std::mutex> lock(inst->state_mutex);
  return inst->timeline_time;
}

namespace {

MessageType parse_type(const char* t) {
  if (!t) return MessageType::Message;
  if (!std::strcmp(t, kOfxMessageFatal)) return MessageType::Fatal;
  if (!std::strcmp(t, kOfxMessageError)) return MessageType::Error;
  if (!std::strcmp(t, kOfxMessageWarning)) return MessageType::Warning;
  if (!std::strcmp(t, kOfxMessageLog)) return MessageType::Log;
  if (!std::strcmp(t, kOfxMessageQuestion)) return MessageType::Question;
  return MessageType::Message;
}

std::string vformat(const char* fmt, va_list ap) {
  if (!fmt) return "";
  va_list copy;
  va_copy(copy, ap);
  const int n = std::vsnprintf(nullptr, 0, fmt, copy);
  va_end(copy);
  if (n <= 0) return n == 0 ? "" : fmt;
  std::string out(size_t(n) + 1, '\0');
  std::vsnprintf(out.data(), out.size(), fmt, ap);
  out.resize(size_t(n));
  return out;
}

OfxStatus post(void* handle, const char* type, const char* id, const char* fmt, va_list ap, bool persistent) {
  Message m;
  m.type = parse_type(type);
  m.id = id ? id : "";
  m.text = vformat(fmt, ap);
  m.persistent = persistent;
  MessageSink* sink = sink_for_handle(handle);
  if (!sink) {
    std::fprintf(stderr, "celfx host: OFX %s: %s\n", to_string(m.type), m.text.c_str());
    return kOfxStatOK;
  }
  deliver(sink, m);
  if (m.type == MessageType::Question) return persistent ? kOfxStatErrValue : kOfxStatReplyNo;
  return kOfxStatOK;
}

OfxStatus message(void* handle, const char* type, const char* id, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  OfxStatus st = post(handle, type, id, fmt, ap, false);
  va_end(ap);
  return st;
}

OfxStatus setPersistentMessage(void* handle, const char* type, const char* id, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  OfxStatus st = post(handle, type, id, fmt, ap, true);
  va_end(ap);
  return st;
}

OfxStatus clearPersistentMessage(void* handle) {
  EffectHandle* e = EffectHandle::from(handle);
  if (!e || !e->instance) return kOfxStatErrBadHandle;
  std::lock_guard<std::mutex> lock(e->instance->messages_mutex);
  e->instance->persistent.reset();
  return kOfxStatOK;
}

InstanceState* instance_of(void* handle) {
  EffectHandle* e = EffectHandle::from(handle);
  return e ? e->instance : nullptr;
}

void report_progress(InstanceState* inst, double fraction, const char* label) {
  std::function<void(double, const std::string&)> cb;
  std::string l;
  {
    std::lock_guard<std::mutex> lock(inst->state_mutex);
    if (label) inst->progress_label = label;
    cb = inst->progress;
    l = inst->progress_label;
  }
  if (cb) cb(fraction, l);
}

OfxStatus progressStartV1(void* handle, const char* label) {
  InstanceState* inst = instance_of(handle);
  if (!inst) return kOfxStatErrBadHandle;
  report_progress(inst, 0.0, label ? label : "");
  return kOfxStatOK;
}

OfxStatus progressStartV2(void* handle, const char* label, const char* /*id*/) {
  return progressStartV1(handle, label);
}

OfxStatus progressUpdate(void* handle, double fraction) {
  InstanceState* inst = instance_of(handle);
  if (!inst) return kOfxStatErrBadHandle;
  report_progress(inst, fraction, nullptr);
  return inst->abort.load() ? kOfxStatReplyNo : kOfxStatOK;
}

OfxStatus progressEnd(void* handle) {
  InstanceState* inst = instance_of(handle);
  if (!inst) return kOfxStatErrBadHandle;
  report_progress(inst, 1.0, nullptr);
  return kOfxStatOK;
}

OfxStatus getTime(void* handle, double* time) {
  InstanceState* inst = instance_of(handle);
  if (!inst) return kOfxStatErrBadHandle;
  if (!time) return kOfxStatErrValue;
  std::lock_guard<std::mutex> lock(inst->state_mutex);
  *time = inst->timeline_time;
  return kOfxStatOK;
}

OfxStatus gotoTime(void* handle, double time) {
  InstanceState* inst = instance_of(handle);
  if (!inst) return kOfxStatErrBadHandle;
  std::lock_guard<std::mutex> lock(inst->state_mutex);
  inst->timeline_time = time;
  return kOfxStatOK;
}

OfxStatus getTimeBounds(void* handle, double* first, double* last) {
  InstanceState* inst = instance_of(handle);
  if (!inst) return kOfxStatErrBadHandle;
  if (!first || !last) return kOfxStatErrValue;
  {
    std::lock_guard<std::mutex> lock(inst->state_mutex);
    if (inst->time_bounds) {
      *first = inst->time_bounds->first;
      *last = inst->time_bounds->second;
      return kOfxStatOK;
    }
  }
  bool any = false;
  *first = *last = 0;
  for (const auto& clip : inst->effect->clips) {
    auto src = clip->source();
    if (!src) continue;
    if (!any || src->first_frame < *first) *first = src->first_frame;
    if (!any || src->last_frame > *last) *last = src->last_frame;
    any = true;
  }
  return kOfxStatOK;
}

}  // namespace

const OfxMessageSuiteV1 g_message_suite_v1 = {message};
const OfxMessageSuiteV2 g_message_suite_v2 = {message, setPersistentMessage, clearPersistentMessage};
const OfxProgressSuiteV1 g_progress_suite_v1 = {progressStartV1, progressUpdate, progressEnd};
const OfxProgressSuiteV2 g_progress_suite_v2 = {progressStartV2, progressUpdate, progressEnd};
const OfxTimeLineSuiteV1 g_timeline_suite = {getTime, gotoTime, getTimeBounds};

}  // namespace celfx::host::detail
