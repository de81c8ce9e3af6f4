// SPDX-License-Identifier: Apache-2.0
// kOfxActionDescribe and kOfxImageEffectActionDescribeInContext.
//
// Required properties (label, contexts, pixel depths, clip components,
// parameter defaults and options, page children) fail the describe when the
// host refuses them; every other property is set as optional, so a host that
// does not know it (an older API version, a minimal host) still loads the node.
#include "ofx_support/plugin/adapter.h"

namespace celfx::ofx {
namespace {

const char* thread_safety(ThreadSafety t) {
  switch (t) {
    case ThreadSafety::Unsafe: return kOfxImageEffectRenderUnsafe;
    case ThreadSafety::InstanceSafe: return kOfxImageEffectRenderInstanceSafe;
    case ThreadSafety::FullySafe: return kOfxImageEffectRenderFullySafe;
  }
  return kOfxImageEffectRenderUnsafe;
}

int sequential(SequentialRender s) {
  switch (s) {
    case SequentialRender::Never: return 0;
    case SequentialRender::Always: return 1;
    case SequentialRender::IfNeeded: return 2;
  }
  return 0;
}

Props define_clip(const HostSuites& s, OfxImageEffectHandle h, const std::string& name) {
  OfxPropertySetHandle p = nullptr;
  OfxStatus st = s.effect->clipDefine(h, name.c_str(), &p);
  if (st != kOfxStatOK || !p) throw_host_error(st, "the host could not define clip '" + name + "'");
  return Props(*s.prop, p);
}

}  // namespace

void describe(const Plugin& plugin, const HostSuites& s, OfxImageEffectHandle descriptor) {
  const EffectDesc& d = plugin.desc;
  throw_if_failed(d.validate(adapter_params()));
  Props p = effect_props(s, descriptor);
  p.set_string(kOfxPropLabel, d.label.empty() ? d.id : d.label);
  p.set_string(kOfxPropShortLabel, d.label.empty() ? d.id : d.label, Need::Optional);
  p.set_string(kOfxPropLongLabel, d.label.empty() ? d.id : d.label, Need::Optional);
  p.set_string(kOfxImageEffectPluginPropGrouping, d.group, Need::Optional);
  if (!d.help.empty()) p.set_string(kOfxPropPluginDescription, d.help, Need::Optional);
  // The release's version (CMake's project version), the same for every node:
  // kOfxPropVersion names the build a user has. The effect's own
  // major.minor (OfxPlugin::pluginVersionMajor/Minor) stays its interface
  // version, which hosts use to pick between two copies and to keep projects.
  p.set_ints(kOfxPropVersion, {CELFX_VERSION_MAJOR, CELFX_VERSION_MINOR, CELFX_VERSION_PATCH}, Need::Optional);
  p.set_string(kOfxPropVersionLabel, CELFX_VERSION, Need::Optional);

  p.set_strings(kOfxImageEffectPropSupportedContexts, {kOfxImageEffectContextFilter, kOfxImageEffectContextGeneral});
  // Float only: inputs in another depth would still be converted (pixels.h),
  // but a host that follows the declaration never sends them.
  p.set_strings(kOfxImageEffectPropSupportedPixelDepths, {kOfxBitDepthFloat});

  p.set_int(kOfxImageEffectPropSupportsTiles, d.supports_tiles ? 1 : 0, Need::Optional);
  // Render scale is handled for every effect: images and regions arrive
  // scaled, spatial parameters are scaled by the adapter.
  p.set_int(kOfxImageEffectPropSupportsMultiResolution, 1, Need::Optional);
  p.set_int(kOfxImageEffectPropTemporalClipAccess, d.temporal_access ? 1 : 0, Need::Optional);
  p.set_string(kOfxImageEffectPluginRenderThreadSafety, thread_safety(d.thread_safety), Need::Optional);
  p.set_int(kOfxImageEffectPluginPropHostFrameThreading, 0, Need::Optional);
  p.set_int(kOfxImageEffectPluginPropSingleInstance, 0, Need::Optional);
  p.set_int(kOfxImageEffectInstancePropSequentialRender, sequential(d.sequential), Need::Optional);
  p.set_int(kOfxImageEffectPropSupportsMultipleClipDepths, 0, Need::Optional);
  p.set_int(kOfxImageEffectPropSupportsMultipleClipPARs, 0, Need::Optional);
  // Fields are rendered as whole frames (see render.cpp).
  p.set_int(kOfxImageEffectPluginPropFieldRenderTwiceAlways, 0, Need::Optional);
  // Multi-plane (docs/multiplane.md): every output layer is a plane of
  // Output, rendered all at once; planes the node does not make pass through
  // from Source.
  if (multi_planar(plugin, s)) {
    p.set_int(kFnOfxImageEffectPropMultiPlanar, 1, Need::Optional);
    p.set_int(kFnOfxImageEffectPropPassThroughComponents, 1, Need::Optional);
  }
  // kOfxPropIcon is left unset: hosts find Contents/Resources/<id>.png.
}

void describe_in_context(const Plugin& plugin, const HostSuites& s, OfxImageEffectHandle descriptor,
                         const Props& in_args) {
  const EffectDesc& d = plugin.desc;
  throw_if_failed(d.validate(adapter_params()));
  const std::string context = in_args.get_string_or(kOfxImageEffectPropContext, kOfxImageEffectContextGeneral);
  const bool filter = context == kOfxImageEffectContextFilter;

  // Source first: hosts take the first clip as the main input.
  for (const ClipDesc& c : d.clips) {
    Props p = define_clip(s, descriptor, c.name);
    std::vector<std::string> comps;
    for (Components k : c.components) comps.push_back(components_name(k));
    if (comps.empty()) comps.push_back(kOfxImageComponentRGBA);
    p.set_strings(kOfxImageEffectPropSupportedComponents, comps);
    p.set_string(kOfxPropLabel, c.label.empty() ? c.name : c.label, Need::Optional);
    // The Filter context mandates its Source clip.
    const bool optional = c.optional && !(filter && c.name == kOfxImageEffectSimpleSourceClipName);
    p.set_int(kOfxImageClipPropOptional, optional ? 1 : 0, Need::Optional);
    p.set_int(kOfxImageEffectPropTemporalClipAccess, c.temporal ? 1 : 0, Need::Optional);
    p.set_int(kOfxImageClipPropIsMask, c.is_mask ? 1 : 0, Need::Optional);
    p.set_int(kOfxImageEffectPropSupportsTiles, d.supports_tiles ? 1 : 0, Need::Optional);
  }
  {
    Props p = define_clip(s, descriptor, kOfxImageEffectOutputClipName);
    p.set_strings(kOfxImageEffectPropSupportedComponents, {kOfxImageComponentRGBA});
    p.set_int(kOfxImageEffectPropSupportsTiles, d.supports_tiles ? 1 : 0, Need::Optional);
  }

  define_params(d, s, effect_params(s, descriptor));
}

}  // namespace celfx::ofx
