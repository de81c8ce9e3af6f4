// SPDX-License-Identifier: Apache-2.0
// Instance life cycle and every image-effect action but Render.
//
// Regions: OFX gives and takes regions of definition and interest in
// canonical coordinates, render windows in pixels; effects see pixels at the
// render scale only (coords.cpp converts, rounding outwards).
#include "ofx_support/plugin/adapter.h"

namespace celfx::ofx {
namespace {

Instance::Clip clip_handle(const HostSuites& s, OfxImageEffectHandle h, const std::string& name, const ClipDesc* d) {
  Instance::Clip c;
  c.desc = d;
  OfxStatus st = s.effect->clipGetHandle(h, name.c_str(), &c.handle, &c.props);
  if (st != kOfxStatOK || !c.handle || !c.props) throw_host_error(st, "the host has no clip '" + name + "'");
  return c;
}

std::vector<double> canonical(const Roi& r, const ActionArgs& a) {
  OfxRectD c = pixels_to_canonical(r, a.scale_x, a.scale_y);
  return {c.x1, c.y1, c.x2, c.y2};
}

void check_clip_name(const Instance& inst, const std::string& name, const char* what) {
  if (!inst.inputs.count(name))
    throw Error("effect '" + inst.plugin->desc.id + "': " + what + " names unknown clip '" + name + "'");
}

}  // namespace

const Instance::Clip& Instance::input(std::string_view name) const {
  auto it = inputs.find(name);
  if (it == inputs.end())
    throw Error("effect '" + plugin->desc.id + "' has no input clip '" + std::string(name) + "'", StatusCode::BadInput);
  return it->second;
}

OfxParamHandle Instance::param(std::string_view name) const {
  auto it = params.find(name);
  if (it == params.end())
    throw Error("effect '" + plugin->desc.id + "' has no parameter '" + std::string(name) + "'", StatusCode::BadParam);
  return it->second;
}

void create_instance(const Plugin& plugin, const HostSuites& s, OfxImageEffectHandle h) {
  auto inst = std::make_unique<Instance>();
  inst->plugin = &plugin;
  inst->handle = h;
  for (const ClipDesc& c : plugin.desc.clips) inst->inputs.emplace(c.name, clip_handle(s, h, c.name, &c));
  inst->output = clip_handle(s, h, kOfxImageEffectOutputClipName, nullptr);

  OfxParamSetHandle set = effect_params(s, h);
  std::vector<std::string> names = adapter_params();
  for (const auto& p : plugin.desc.params) names.push_back(p.name);
  for (const auto& name : names) {
    OfxParamHandle ph = nullptr;
    OfxStatus st = s.param->paramGetHandle(set, name.c_str(), &ph, nullptr);
    if (st != kOfxStatOK || !ph) throw_host_error(st, "the host has no parameter '" + name + "'");
    inst->params.emplace(name, ph);
  }

  inst->effect = plugin.factory.create ? plugin.factory.create() : nullptr;
  if (!inst->effect) throw Error("effect '" + plugin.desc.id + "': its factory created no instance");
  effect_props(s, h).set_pointer(kOfxPropInstanceData, inst.get());
  inst.release();  // owned by the host's instance until kOfxActionDestroyInstance
}

Instance& instance_of(const HostSuites& s, OfxImageEffectHandle h) {
  auto* inst = static_cast<Instance*>(effect_props(s, h).get_pointer_or(kOfxPropInstanceData, nullptr));
  if (!inst) throw HostError(kOfxStatErrBadHandle, "the effect instance has no celfx data (its creation failed)");
  return *inst;
}

void destroy_instance(const HostSuites& s, OfxImageEffectHandle h) {
  Props p = effect_props(s, h);
  std::unique_ptr<Instance> inst(static_cast<Instance*>(p.get_pointer_or(kOfxPropInstanceData, nullptr)));
  p.set_pointer(kOfxPropInstanceData, nullptr, Need::Optional);
}

OfxStatus region_of_definition(Instance& inst, const HostSuites& s, const Props& in, const Props& out) {
  Evaluation<ActionContext> e(inst, s, in);
  Roi rod = inst.effect->region_of_definition(e.ctx);
  out.set_doubles(kOfxImageEffectPropRegionOfDefinition, canonical(rod, e.args));
  return kOfxStatOK;
}

OfxStatus regions_of_interest(Instance& inst, const HostSuites& s, const Props& in, const Props& out) {
  Evaluation<ActionContext> e(inst, s, in);
  auto r = in.get_doubles<4>(kOfxImageEffectPropRegionOfInterest);
  const Roi window = canonical_to_pixels(OfxRectD{r[0], r[1], r[2], r[3]}, e.args.scale_x, e.args.scale_y);
  RoiMap rois;
  for (const auto& [name, clip] : inst.inputs)
    if (e.inputs.connected(name)) rois[name] = window;
  inst.effect->regions_of_interest(e.ctx, window, rois);
  for (const auto& [name, roi] : rois) {
    check_clip_name(inst, name, "regions_of_interest");
    out.set_doubles((kOfxImageClipPropRoI_ + name).c_str(), canonical(roi, e.args), Need::Optional);
  }
  return kOfxStatOK;
}

OfxStatus frames_needed(Instance& inst, const HostSuites& s, const Props& in, const Props& out) {
  Evaluation<ActionContext> e(inst, s, in);
  FramesMap frames;
  for (const auto& [name, clip] : inst.inputs)
    if (e.inputs.connected(name)) frames[name] = {{e.args.time, e.args.time}};
  inst.effect->frames_needed(e.ctx, frames);
  for (const auto& [name, ranges] : frames) {
    check_clip_name(inst, name, "frames_needed");
    if (ranges.empty()) continue;  // OFX cannot say "no frame": the host keeps its default
    std::vector<double> flat;
    for (const auto& [first, last] : ranges) {
      flat.push_back(first);
      flat.push_back(last);
    }
    out.set_doubles((kOfxImageClipPropFrameRange_ + name).c_str(), flat, Need::Optional);
  }
  return kOfxStatOK;
}

OfxStatus is_identity(Instance& inst, const HostSuites& s, const Props& in, const Props& out) {
  Evaluation<ActionContext> e(inst, s, in);
  Roi window(in.get_int_or(kOfxImageEffectPropRenderWindow, 0, 0), in.get_int_or(kOfxImageEffectPropRenderWindow, 0, 1),
             in.get_int_or(kOfxImageEffectPropRenderWindow, 0, 2), in.get_int_or(kOfxImageEffectPropRenderWindow, 0, 3));
  const auto& layer = inst.plugin->desc.outputs[read_output_layer(inst, s, e.args.time)];
  auto id = inst.effect->identity(e.ctx, window, layer.name);
  if (!id) return kOfxStatReplyDefault;
  check_clip_name(inst, id->first, "identity");
  out.set_string(kOfxPropName, id->first);
  out.set_double(kOfxPropTime, id->second);
  return kOfxStatOK;
}

OfxStatus clip_preferences(Instance& inst, const HostSuites& s, const Props& out) {
  for (const auto& [name, clip] : inst.inputs) {
    // Keep what the clip carries when the effect takes it, else ask for the
    // first set the effect declared.
    const std::string have = Props(*s.prop, clip.props).get_string_or(kOfxImageClipPropUnmappedComponents, "");
    const auto& declared = clip.desc->components;
    const char* want = declared.empty() ? kOfxImageComponentRGBA : components_name(declared.front());
    for (Components c : declared)
      if (have == components_name(c)) want = components_name(c);
    out.set_string((kOfxImageClipPropComponents_ + name).c_str(), want, Need::Optional);
    out.set_string((kOfxImageClipPropDepth_ + name).c_str(), kOfxBitDepthFloat, Need::Optional);
  }
  const std::string output = kOfxImageEffectOutputClipName;
  out.set_string((kOfxImageClipPropComponents_ + output).c_str(), kOfxImageComponentRGBA, Need::Optional);
  out.set_string((kOfxImageClipPropDepth_ + output).c_str(), kOfxBitDepthFloat, Need::Optional);
  out.set_string(kOfxImageEffectPropPreMultiplication, kOfxImagePreMultiplied, Need::Optional);
  if (inst.plugin->desc.temporal_access) out.set_int(kOfxImageEffectFrameVarying, 1, Need::Optional);
  return kOfxStatOK;
}

OfxStatus begin_sequence(Instance& inst, const Props& in) {
  inst.effect->begin_sequence(in.get_double_or(kOfxImageEffectPropFrameRange, 0.0, 0),
                              in.get_double_or(kOfxImageEffectPropFrameRange, 0.0, 1));
  return kOfxStatOK;
}

OfxStatus end_sequence(Instance& inst) {
  inst.effect->end_sequence();
  return kOfxStatOK;
}

OfxStatus instance_changed(Instance& inst, const HostSuites& s, const Props& in) {
  if (in.get_string_or(kOfxPropType, "") != kOfxTypeParameter) return kOfxStatReplyDefault;
  const std::string name = in.get_string(kOfxPropName);
  ActionArgs args = read_action_args(in);
  inst.effect->changed(name, read_params(inst, s, args));
  return kOfxStatOK;
}

}  // namespace celfx::ofx
