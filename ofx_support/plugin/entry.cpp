// SPDX-License-Identifier: Apache-2.0
// The C boundary: the binary's entry points, one OfxPlugin per effect of the
// bundle, and the exception firewall every action goes through.
//
// Firewall (the only place exceptions stop; a plugin never takes its host
// down):
//   celfx::Error Aborted         -> kOfxStatFailed, no message
//   celfx::Error OutOfMemory     -> kOfxStatErrMemory + message
//   celfx::Error (other codes)   -> kOfxStatFailed + message
//   HostError                    -> its status + message
//   std::bad_alloc               -> kOfxStatErrMemory + message
//   std::exception               -> kOfxStatFailed + message
//   anything else                -> kOfxStatFailed + message
// Messages are "<node label>: <what>", posted as kOfxMessageError through the
// message suite on the instance handle (nullptr for Load/Describe actions),
// or written to stderr when the host has no message suite.
// Unknown actions answer kOfxStatReplyDefault.
#include <cstdio>
#include <cstring>
#include <new>
#include <utility>

#include "ofx_support/plugin/adapter.h"
#include "ofx_support/plugin/bundle.h"

#define CELFX_OFX_EXPORT extern "C" __attribute__((visibility("default")))

namespace celfx::ofx {
namespace {

// OFX entry points carry no user data, so each plugin of the binary needs its
// own mainEntry function: one instantiation per slot.
constexpr size_t kMaxPlugins = 64;

using Plugins = std::vector<std::unique_ptr<Plugin>>;
OfxStatus dispatch(size_t index, const char* action, const void* handle, OfxPropertySetHandle in,
                   OfxPropertySetHandle out) noexcept;

template <size_t I>
OfxStatus main_entry(const char* action, const void* handle, OfxPropertySetHandle in, OfxPropertySetHandle out) {
  return dispatch(I, action, handle, in, out);
}

template <size_t... I>
constexpr std::array<OfxPluginEntryPoint*, sizeof...(I)> make_entries(std::index_sequence<I...>) {
  return {&main_entry<I>...};
}
constexpr auto kEntries = make_entries(std::make_index_sequence<kMaxPlugins>());

void set_host(OfxHost* host) { store_host(host); }

Plugins build_plugins() {
  Plugins plugins;
  std::vector<EffectFactory> factories;
  try {
    factories = bundle_effects();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "celfx: the bundle's effects could not be listed: %s\n", e.what());
    return plugins;
  }
  for (auto& f : factories) {
    if (plugins.size() == kMaxPlugins) {
      std::fprintf(stderr, "celfx: a bundle publishes at most %zu effects; the rest are left out\n", kMaxPlugins);
      break;
    }
    auto p = std::make_unique<Plugin>();
    try {
      if (!f.describe) throw std::runtime_error("factory without describe()");
      p->desc = f.describe();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "celfx: an effect of the bundle could not be described and is left out: %s\n", e.what());
      continue;
    }
    p->factory = std::move(f);
    p->ofx.pluginApi = kOfxImageEffectPluginApi;
    p->ofx.apiVersion = kOfxImageEffectPluginApiVersion;
    p->ofx.pluginIdentifier = p->desc.id.c_str();
    p->ofx.pluginVersionMajor = p->desc.version_major;
    p->ofx.pluginVersionMinor = p->desc.version_minor;
    p->ofx.setHost = &set_host;
    p->ofx.mainEntry = kEntries[plugins.size()];
    plugins.push_back(std::move(p));
  }
  return plugins;
}

const Plugins& plugins() {
  static const Plugins p = build_plugins();
  return p;
}

// Where a failing action reports to.
struct Reporter {
  const Plugin* plugin = nullptr;
  std::shared_ptr<const HostSuites> suites;
  void* handle = nullptr;  // the instance, for instance actions

  void error(const std::string& what) const noexcept {
    try {
      const std::string text = (plugin->desc.label.empty() ? plugin->desc.id : plugin->desc.label) + ": " + what;
      if (!suites || !suites->post_message(handle, kOfxMessageError, text))
        std::fprintf(stderr, "celfx: %s\n", text.c_str());
    } catch (...) {
      std::fprintf(stderr, "celfx: %s\n", what.c_str());
    }
  }
};

template <typename Fn>
OfxStatus firewall(Reporter& r, Fn&& fn) noexcept {
  try {
    return fn();
  } catch (const Error& e) {
    if (e.code() == StatusCode::Aborted) return kOfxStatFailed;
    r.error(e.what());
    return e.code() == StatusCode::OutOfMemory ? kOfxStatErrMemory : kOfxStatFailed;
  } catch (const HostError& e) {
    r.error(e.what());
    return e.status();
  } catch (const std::bad_alloc&) {
    r.error("out of memory");
    return kOfxStatErrMemory;
  } catch (const std::exception& e) {
    r.error(e.what());
    return kOfxStatFailed;
  } catch (...) {
    r.error("unknown exception");
    return kOfxStatFailed;
  }
}

bool is(const char* action, const char* name) { return std::strcmp(action, name) == 0; }

OfxStatus run_action(Reporter& r, const char* action, const void* handle, OfxPropertySetHandle in_args,
                     OfxPropertySetHandle out_args) {
  const Plugin& plugin = *r.plugin;
  if (is(action, kOfxActionLoad)) {
    r.suites = fetch_suites();
    if (!r.suites || !r.suites->has_required()) {
      r.error("the host lacks the property, image effect or parameter suite");
      return kOfxStatErrMissingHostFeature;
    }
    return kOfxStatOK;
  }
  if (is(action, kOfxActionUnload)) return kOfxStatOK;

  r.suites = current_suites();
  if (!r.suites || !r.suites->has_required()) {
    r.error("the host lacks the property, image effect or parameter suite");
    return kOfxStatErrMissingHostFeature;
  }
  const HostSuites& s = *r.suites;
  auto effect = static_cast<OfxImageEffectHandle>(const_cast<void*>(handle));
  const Props in(*s.prop, in_args), out(*s.prop, out_args);

  if (is(action, kOfxActionDescribe)) {
    describe(plugin, s, effect);
    return kOfxStatOK;
  }
  if (is(action, kOfxImageEffectActionDescribeInContext)) {
    describe_in_context(plugin, s, effect, in);
    return kOfxStatOK;
  }

  // Every other action is addressed to an instance.
  r.handle = const_cast<void*>(handle);
  if (is(action, kOfxActionCreateInstance)) {
    create_instance(plugin, s, effect);
    return kOfxStatOK;
  }
  if (is(action, kOfxActionDestroyInstance)) {
    destroy_instance(s, effect);
    return kOfxStatOK;
  }
  if (is(action, kOfxImageEffectActionRender)) return render(instance_of(s, effect), s, in);
  if (is(action, kOfxImageEffectActionGetRegionOfDefinition))
    return region_of_definition(instance_of(s, effect), s, in, out);
  if (is(action, kOfxImageEffectActionGetRegionsOfInterest))
    return regions_of_interest(instance_of(s, effect), s, in, out);
  if (is(action, kOfxImageEffectActionGetFramesNeeded)) return frames_needed(instance_of(s, effect), s, in, out);
  if (is(action, kOfxImageEffectActionIsIdentity)) return is_identity(instance_of(s, effect), s, in, out);
  if (is(action, kOfxImageEffectActionGetClipPreferences)) return clip_preferences(instance_of(s, effect), s, out);
  if (is(action, kOfxImageEffectActionBeginSequenceRender)) return begin_sequence(instance_of(s, effect), in);
  if (is(action, kOfxImageEffectActionEndSequenceRender)) return end_sequence(instance_of(s, effect));
  if (is(action, kOfxActionInstanceChanged)) return instance_changed(instance_of(s, effect), s, in);
  if (is(action, kFnOfxImageEffectActionGetClipComponents)) return clip_components(instance_of(s, effect), s, in, out);
  return kOfxStatReplyDefault;
}

OfxStatus dispatch(size_t index, const char* action, const void* handle, OfxPropertySetHandle in,
                   OfxPropertySetHandle out) noexcept {
  if (!action) return kOfxStatErrBadHandle;
  Reporter r;
  try {
    const Plugins& all = plugins();
    if (index >= all.size()) return kOfxStatErrBadIndex;
    r.plugin = all[index].get();
  } catch (...) {
    return kOfxStatFailed;
  }
  return firewall(r, [&] { return run_action(r, action, handle, in, out); });
}

}  // namespace
}  // namespace celfx::ofx

CELFX_OFX_EXPORT int OfxGetNumberOfPlugins(void) {
  try {
    return int(celfx::ofx::plugins().size());
  } catch (...) {
    return 0;
  }
}

CELFX_OFX_EXPORT OfxPlugin* OfxGetPlugin(int nth) {
  try {
    const auto& all = celfx::ofx::plugins();
    if (nth < 0 || size_t(nth) >= all.size()) return nullptr;
    return &all[size_t(nth)]->ofx;
  } catch (...) {
    return nullptr;
  }
}

// OFX 1.5: an optional entry point the host may call before anything else.
CELFX_OFX_EXPORT OfxStatus OfxSetHost(const OfxHost* host) {
  celfx::ofx::store_host(const_cast<OfxHost*>(host));
  return kOfxStatOK;
}
