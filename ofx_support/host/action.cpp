// SPDX-License-Identifier: Apache-2.0
// Running actions: the per-thread action context, the call into the plugin,
// clean-up of images it forgot, and failure messages.
#include <cmath>
#include <sstream>

#include "ofx_support/host/internal.h"

namespace celfx::host::detail {

namespace {
thread_local ActionContext* t_context = nullptr;
}  // namespace

ActionContext* current_context() { return t_context; }

ActionContext* exchange_context(ActionContext* ctx) {
  ActionContext* prev = t_context;
  t_context = ctx;
  return prev;
}

void MessageSink::warn(const std::string& text) {
  Message m;
  m.type = MessageType::Warning;
  m.text = text;
  m.from_host = true;
  deliver(this, m);
}

void MessageSink::warn_once(const std::string& key, const std::string& text) {
  {
    std::lock_guard<std::mutex> lock(warned_mutex_);
    if (!warned_.insert(key).second) return;
  }
  warn(text);
}

void deliver(MessageSink* sink, const Message& m) {
  if (!sink) return;
  sink->post(m);
  for (ActionContext* ctx = current_context(); ctx; ctx = ctx->previous) {
    if (ctx->sink == sink) {
      std::lock_guard<std::mutex> lock(ctx->mutex);
      ctx->posted.push_back(m);
      break;
    }
  }
}

bool is_failure(OfxStatus st) { return st != kOfxStatOK && st != kOfxStatReplyDefault; }

OfxStatus invoke_action(ActionContext& ctx, const void* handle, PropertySet* in, PropertySet* out) {
  if (!ctx.sink) ctx.sink = ctx.instance ? static_cast<MessageSink*>(ctx.instance) : ctx.plugin;
  ctx.previous = exchange_context(&ctx);
  OfxStatus st = ctx.plugin->ofx->mainEntry(ctx.action, handle, in ? in->handle() : nullptr,
                                            out ? out->handle() : nullptr);
  exchange_context(ctx.previous);
  {
    // Strict mode: whatever the plugin answered, an action that did what a
    // strict host refuses has failed (action_status says why).
    std::lock_guard<std::mutex> lock(ctx.mutex);
    if (!ctx.violation.empty() && !is_failure(st)) st = kOfxStatFailed;
  }

  std::vector<ImageHandle*> leaked;
  {
    std::lock_guard<std::mutex> lock(ctx.mutex);
    leaked.assign(ctx.images.begin(), ctx.images.end());
    ctx.images.clear();
  }
  if (!leaked.empty()) {
    std::ostringstream os;
    os << "plugin did not release " << leaked.size() << " image(s) fetched during " << ctx.action
       << "; the host freed them";
    ctx.sink->warn(os.str());
    for (ImageHandle* img : leaked) {
      img->owner = nullptr;
      delete img;
    }
  }
  return st;
}

celfx::Status action_status(const ActionContext& ctx, OfxStatus st, const std::string& detail) {
  if (!is_failure(st)) return celfx::Status::ok();
  std::ostringstream os;
  os << ctx.plugin->info.id << ": " << ctx.action;
  if (ctx.has_time) os << " at time " << ctx.time;
  os << " failed (" << ofx_status_name(st) << ")";
  if (!detail.empty()) os << ": " << detail;
  std::vector<Message> posted;
  std::string violation;
  {
    std::lock_guard<std::mutex> lock(ctx.mutex);
    posted = ctx.posted;  // a strict-mode violation is among the host's messages,
    violation = ctx.violation;  // unless another action (a tile's, on another thread) warned of it first
  }
  bool any = false;
  for (const Message& m : posted) {
    if (m.from_host) continue;
    os << (any ? "; " : "; plugin said: ") << to_string(m.type) << ": " << m.text;
    any = true;
  }
  if (!any) os << "; the plugin posted no message";
  bool violation_said = false;
  for (const Message& m : posted) {
    if (!m.from_host) continue;
    os << "; host: " << m.text;
    violation_said = violation_said || m.text == violation;
  }
  // Each failed action names its own violation: the warning is posted once
  // per instance, and the action that failed may not be the one that posted it.
  if (!violation.empty() && !violation_said) os << "; host: " << violation;
  celfx::StatusCode code = celfx::StatusCode::Failed;
  if (st == kOfxStatErrMemory) code = celfx::StatusCode::OutOfMemory;
  if (ctx.instance && ctx.instance->abort.load()) code = celfx::StatusCode::Aborted;
  return celfx::Status::error(os.str(), code);
}

std::optional<Frame> fetch_frame(const ClipSource& s, double time, MessageSink* sink, const std::string& clip) {
  if (!s.fetch) return std::nullopt;
  try {
    return s.fetch(time);
  } catch (const std::exception& e) {
    if (sink) sink->warn("fetching clip '" + clip + "' at time " + std::to_string(time) + " threw: " + e.what());
  } catch (...) {
    if (sink) sink->warn("fetching clip '" + clip + "' at time " + std::to_string(time) + " threw");
  }
  return std::nullopt;
}

std::optional<RectD> source_rod(const ClipSource& s, double time, double par) {
  if (s.rod) {
    try {
      return s.rod(time);
    } catch (...) {
      return std::nullopt;
    }
  }
  auto f = fetch_frame(s, time, nullptr, "");
  if (!f || !f->image || f->image->empty()) return std::nullopt;
  const Roi b = f->image->bounds();
  return RectD{b.x1 * par, double(b.y1), b.x2 * par, double(b.y2)};
}

}  // namespace celfx::host::detail
