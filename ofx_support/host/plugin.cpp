// SPDX-License-Identifier: Apache-2.0
// One plugin: load, describe, describe in context, read the descriptor back,
// create instances, unload.
#include <dlfcn.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "ofx_support/host/internal.h"

namespace celfx::host::detail {

Library::~Library() {
  // CELFX_OFX_NO_DLCLOSE keeps binaries mapped (leak checkers then still
  // symbolise what a plugin leaked).
  if (handle && !std::getenv("CELFX_OFX_NO_DLCLOSE")) dlclose(handle);
}

PluginState::~PluginState() {
  if (loaded && ofx && ofx->mainEntry) {
    ActionContext ctx;
    ctx.plugin = this;
    ctx.action = kOfxActionUnload;
    invoke_action(ctx, nullptr, nullptr, nullptr);
  }
  described.clear();
  context_descriptors.clear();
  descriptor.reset();
}

std::string PluginState::default_context() const {
  if (info.supports_context(kOfxImageEffectContextGeneral)) return kOfxImageEffectContextGeneral;
  if (info.supports_context(kOfxImageEffectContextFilter)) return kOfxImageEffectContextFilter;
  return info.contexts.empty() ? std::string() : info.contexts.front();
}

namespace {

std::string join(const std::vector<std::string>& v) {
  std::string out;
  for (const auto& s : v) out += (out.empty() ? "" : ", ") + s;
  return out.empty() ? "none" : out;
}

bool host_has_context(const std::string& c) {
  return c == kOfxImageEffectContextFilter || c == kOfxImageEffectContextGeneral;
}

std::array<double, 4> four(const std::vector<double>& v) {
  std::array<double, 4> a{0, 0, 0, 0};
  for (size_t k = 0; k < v.size() && k < 4; ++k) a[k] = v[k];
  return a;
}

}  // namespace

Result<const EffectDescriptor*> PluginState::describe_in_context(const std::string& requested) {
  std::lock_guard<std::mutex> lock(describe_mutex);
  const std::string context = requested.empty() ? default_context() : requested;
  if (auto it = described.find(context); it != described.end()) return it->second.get();
  if (!info.supports_context(context)) {
    return Result<const EffectDescriptor*>::failure(
        celfx::Status::bad_param(info.id + ": does not support context '" + context +
                                 "' (it declares: " + join(info.contexts) + ")"),
        kOfxStatErrUnsupported);
  }
  if (!host_has_context(context)) {
    return Result<const EffectDescriptor*>::failure(
        celfx::Status::bad_param(info.id + ": context '" + context +
                                 "' is not one this host supports (Filter, General)"),
        kOfxStatErrMissingHostFeature);
  }
  auto desc = std::make_unique<EffectHandle>(this, nullptr, context,
                                             "effect descriptor of " + info.id + " in " + context, this);
  desc->props.copy_from(descriptor->props);
  PropertySet in(SetKind::ActionArgs, "inArgs of " + std::string(kOfxImageEffectActionDescribeInContext), this);
  in.def_string(kOfxImageEffectPropContext, {context});
  ActionContext ctx;
  ctx.plugin = this;
  ctx.action = kOfxImageEffectActionDescribeInContext;
  const OfxStatus st = invoke_action(ctx, desc->handle(), &in, nullptr);
  if (is_failure(st)) return Result<const EffectDescriptor*>::failure(action_status(ctx, st), st);
  if (!desc->find_clip(kOfxImageEffectOutputClipName)) {
    return Result<const EffectDescriptor*>::failure(
        celfx::Status::error(info.id + ": DescribeInContext(" + context + ") defined no 'Output' clip"),
        kOfxStatErrValue);
  }
  if (context == kOfxImageEffectContextFilter && !desc->find_clip(kOfxImageEffectSimpleSourceClipName)) {
    return Result<const EffectDescriptor*>::failure(
        celfx::Status::error(info.id + ": DescribeInContext(Filter) defined no 'Source' clip"), kOfxStatErrValue);
  }
  auto parsed = read_descriptor(*desc, context);
  const EffectDescriptor* out = parsed.get();
  context_descriptors[context] = std::move(desc);
  described[context] = std::move(parsed);
  return out;
}

const EffectHandle* PluginState::context_descriptor(const std::string& context) {
  std::lock_guard<std::mutex> lock(describe_mutex);
  auto it = context_descriptors.find(context);
  return it == context_descriptors.end() ? nullptr : it->second.get();
}

std::unique_ptr<EffectDescriptor> read_descriptor(const EffectHandle& e, const std::string& context) {
  auto d = std::make_unique<EffectDescriptor>();
  d->context = context;
  const PropertySet& ep = e.props;
  d->thread_safety = ep.get_string(kOfxImageEffectPluginRenderThreadSafety, 0, kOfxImageEffectRenderInstanceSafe);
  d->host_frame_threading = ep.get_int(kOfxImageEffectPluginPropHostFrameThreading) != 0;
  d->single_instance = ep.get_int(kOfxImageEffectPluginPropSingleInstance) != 0;
  d->supports_tiles = ep.get_int(kOfxImageEffectPropSupportsTiles, 0, 1) != 0;
  d->supports_multi_resolution = ep.get_int(kOfxImageEffectPropSupportsMultiResolution, 0, 1) != 0;
  d->temporal_clip_access = ep.get_int(kOfxImageEffectPropTemporalClipAccess) != 0;
  d->supports_multiple_clip_depths = ep.get_int(kOfxImageEffectPropSupportsMultipleClipDepths) != 0;
  d->supports_multiple_clip_pars = ep.get_int(kOfxImageEffectPropSupportsMultipleClipPARs) != 0;
  d->sequential_render = ep.get_int(kOfxImageEffectInstancePropSequentialRender);
  d->multi_planar = multiplane_offered() && ep.get_int(kFnOfxImageEffectPropMultiPlanar) != 0;
  d->pass_through_components = ep.get_int(kFnOfxImageEffectPropPassThroughComponents);
  d->grouping = ep.get_string(kOfxImageEffectPluginPropGrouping);
  d->pixel_depths = ep.get_strings(kOfxImageEffectPropSupportedPixelDepths);
  d->clip_preferences_slave_params = ep.get_strings(kOfxImageEffectPropClipPreferencesSlaveParam);

  for (const auto& c : e.clips) {
    ClipInfo ci;
    ci.name = c->name;
    ci.label = c->props.get_string(kOfxPropLabel, 0, c->name);
    ci.optional = c->props.get_int(kOfxImageClipPropOptional) != 0;
    ci.is_mask = c->props.get_int(kOfxImageClipPropIsMask) != 0;
    ci.temporal = c->props.get_int(kOfxImageEffectPropTemporalClipAccess) != 0;
    ci.supports_tiles = c->props.get_int(kOfxImageEffectPropSupportsTiles, 0, 1) != 0;
    ci.components = c->props.get_strings(kOfxImageEffectPropSupportedComponents);
    ci.field_extraction = c->props.get_string(kOfxImageClipPropFieldExtraction);
    d->clips.push_back(std::move(ci));
  }

  std::map<std::string, std::string> page_of;
  for (const auto& p : e.params.params) {
    if (p->type->kind != ParamKind::Page) continue;
    for (const auto& child : p->props.get_strings(kOfxParamPropPageChild)) page_of.emplace(child, p->name);
  }
  for (const auto& p : e.params.params) {
    const PropertySet& pp = p->props;
    ParamInfo pi;
    pi.name = p->name;
    pi.type = p->type->name;
    pi.label = pp.get_string(kOfxPropLabel, 0, p->name);
    pi.hint = pp.get_string(kOfxParamPropHint);
    pi.script_name = pp.get_string(kOfxParamPropScriptName, 0, p->name);
    pi.parent = pp.get_string(kOfxParamPropParent);
    pi.dimension = p->type->dim;
    if (p->type->is_string) {
      pi.default_string = pp.get_string(kOfxParamPropDefault);
    } else if (p->type->dim > 0) {
      pi.default_value = four(pp.get_doubles(kOfxParamPropDefault));
    }
    pi.has_range = p->type->has_range;
    if (pi.has_range) {
      pi.min = four(pp.get_doubles(kOfxParamPropMin));
      pi.max = four(pp.get_doubles(kOfxParamPropMax));
      pi.display_min = four(pp.get_doubles(kOfxParamPropDisplayMin));
      pi.display_max = four(pp.get_doubles(kOfxParamPropDisplayMax));
    }
    pi.options = pp.get_strings(kOfxParamPropChoiceOption);
    pi.children = pp.get_strings(kOfxParamPropPageChild);
    pi.double_type = pp.get_string(kOfxParamPropDoubleType);
    pi.string_mode = pp.get_string(kOfxParamPropStringMode);
    pi.secret = pp.get_int(kOfxParamPropSecret) != 0;
    pi.animates = pp.get_int(kOfxParamPropAnimates) != 0;
    pi.enabled = pp.get_int(kOfxParamPropEnabled, 0, 1) != 0;
    pi.evaluate_on_change = pp.get_int(kOfxParamPropEvaluateOnChange, 0, 1) != 0;
    // The page: the one listing this param or its nearest listed ancestor group.
    std::string cur = p->name;
    for (int depth = 0; depth < 64 && !cur.empty(); ++depth) {
      if (auto it = page_of.find(cur); it != page_of.end()) {
        pi.page = it->second;
        break;
      }
      const Param* parent = e.params.find(cur);
      cur = parent ? parent->props.get_string(kOfxParamPropParent) : std::string();
    }
    d->params.push_back(std::move(pi));
  }
  return d;
}

std::unique_ptr<EffectHandle> make_instance_handle(PluginState& plugin, InstanceState& inst,
                                                   const EffectHandle& desc) {
  const std::string what = "effect instance of " + plugin.info.id;
  auto e = std::make_unique<EffectHandle>(&plugin, &inst, desc.context, what, &inst);
  e->props.copy_from(desc.props);
  define_effect_instance_props(e->props, desc.context);
  for (const auto& c : desc.clips) {
    auto clip = std::make_unique<ClipHandle>(e.get(), c->name, true, &inst);
    clip->props.set_what("clip '" + c->name + "' of " + what);
    clip->props.copy_from(c->props);
    define_clip_instance_props(clip->props);
    if (clip->is_output) clip->props.set_int(kOfxImageClipPropConnected, 1);
    e->clips.push_back(std::move(clip));
  }
  for (const auto& p : desc.params.params) {
    auto param = std::make_unique<Param>(&e->params, p->type, p->name, true, &inst);
    param->props.set_what("parameter '" + p->name + "' of " + what);
    param->props.copy_from(p->props);
    param->props.set_string(kOfxPropType, kOfxTypeParameterInstance);
    param->props.set_int(kOfxParamPropIsAnimating, 0);
    if (p->type->is_string) {
      param->svalue = param->props.get_string(kOfxParamPropDefault);
    } else if (p->type->dim > 0) {
      param->value = four(param->props.get_doubles(kOfxParamPropDefault));
    }
    Param* raw = param.get();
    e->params.params.push_back(std::move(param));
    e->params.by_name[raw->name] = raw;
  }
  return e;
}

Result<std::shared_ptr<PluginState>> load_plugin(std::shared_ptr<Library> lib, OfxPlugin* p,
                                                 const std::string& bundle, const std::string& binary,
                                                 MessageCallback callback) {
  using R = Result<std::shared_ptr<PluginState>>;
  auto ps = std::make_shared<PluginState>();
  ps->lib = std::move(lib);
  ps->ofx = p;
  ps->callback = std::move(callback);
  ps->info.id = p->pluginIdentifier;
  ps->info.version_major = p->pluginVersionMajor;
  ps->info.version_minor = p->pluginVersionMinor;
  ps->info.api_version = p->apiVersion;
  ps->info.bundle_path = bundle;
  ps->info.binary_path = binary;
  if (p->setHost) p->setHost(host_struct());

  ActionContext load;
  load.plugin = ps.get();
  load.action = kOfxActionLoad;
  OfxStatus st = invoke_action(load, nullptr, nullptr, nullptr);
  if (is_failure(st)) return R::failure(action_status(load, st), st);
  ps->loaded = true;

  ps->descriptor = std::make_unique<EffectHandle>(ps.get(), nullptr, "", "effect descriptor of " + ps->info.id,
                                                  ps.get());
  define_effect_descriptor_props(ps->descriptor->props, bundle);
  ActionContext describe;
  describe.plugin = ps.get();
  describe.action = kOfxActionDescribe;
  st = invoke_action(describe, ps->descriptor->handle(), nullptr, nullptr);
  if (is_failure(st)) return R::failure(action_status(describe, st), st);

  const PropertySet& dp = ps->descriptor->props;
  ps->info.label = dp.get_string(kOfxPropLabel);
  if (ps->info.label.empty()) ps->info.label = ps->info.id;
  ps->info.group = dp.get_string(kOfxImageEffectPluginPropGrouping);
  ps->info.description = dp.get_string(kOfxPropPluginDescription);
  ps->info.version_label = dp.get_string(kOfxPropVersionLabel);
  ps->info.contexts = dp.get_strings(kOfxImageEffectPropSupportedContexts);
  if (ps->info.contexts.empty()) {
    return R::failure(celfx::Status::error(ps->info.id + ": OfxActionDescribe declared no supported context"),
                      kOfxStatErrValue);
  }
  return ps;
}

}  // namespace celfx::host::detail

namespace celfx::host {

using namespace detail;

Plugin::Plugin(std::shared_ptr<PluginState> state) : state_(std::move(state)) {}
Plugin::~Plugin() = default;

const PluginInfo& Plugin::info() const { return state_->info; }
std::string Plugin::default_context() const { return state_->default_context(); }
Result<const EffectDescriptor*> Plugin::describe(const std::string& context) {
  return state_->describe_in_context(context);
}

std::vector<Message> Plugin::messages() const {
  std::lock_guard<std::mutex> lock(state_->messages_mutex);
  return state_->messages;
}

Result<std::unique_ptr<Instance>> Plugin::create_instance(const std::string& requested) {
  using R = Result<std::unique_ptr<Instance>>;
  const std::string context = requested.empty() ? state_->default_context() : requested;
  auto d = state_->describe_in_context(context);
  if (!d) return R::failure(d.status(), d.ofx_status());
  const EffectHandle* desc = state_->context_descriptor(context);

  auto st = std::make_unique<InstanceState>();
  st->plugin = state_;
  st->context = context;
  st->desc = d.value();
  {
    std::lock_guard<std::mutex> lock(state_->messages_mutex);
    st->callback = state_->callback;
  }
  st->effect = make_instance_handle(*state_, *st, *desc);

  ActionContext ctx;
  ctx.plugin = state_.get();
  ctx.instance = st.get();
  ctx.action = kOfxActionCreateInstance;
  const OfxStatus s = invoke_action(ctx, st->effect->handle(), nullptr, nullptr);
  if (is_failure(s)) return R::failure(action_status(ctx, s), s);
  st->created = true;
  InstanceState& ref = *st;
  std::unique_ptr<Instance> inst(new Instance(std::move(st)));
  dispatch_plugin_edits(ref);
  return R(std::move(inst));
}

}  // namespace celfx::host
