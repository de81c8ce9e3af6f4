// SPDX-License-Identifier: Apache-2.0
// The image-effect actions of an Instance: region of definition, regions of
// interest, frames needed, identity, clip preferences, time domain,
// sequences, render, instance changed.
//
// Defaults when the plugin answers kOfxStatReplyDefault (from the spec):
//   RoD: the Source clip's; else the union of the connected inputs'; else
//        the project extent.
//   RoI: the requested region for every input (the clip's RoD when the effect
//        or the clip does not support tiles).
//   frames needed: the rendered frame.
//   clip preferences: the host's choices (see ensure_prefs).
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

#include "ofx_support/host/internal.h"
#include "ofx_support/planes.h"

namespace celfx::host::detail {

namespace {

void init_ctx(ActionContext& ctx, InstanceState& inst, const char* action) {
  ctx.plugin = inst.plugin.get();
  ctx.instance = &inst;
  ctx.sink = &inst;
  ctx.action = action;
}

void init_ctx(ActionContext& ctx, InstanceState& inst, const char* action, double time, double sx, double sy) {
  init_ctx(ctx, inst, action);
  ctx.has_time = true;
  ctx.time = time;
  ctx.scale_x = sx;
  ctx.scale_y = sy;
}

std::string args_name(const char* which, const char* action) { return std::string(which) + " of " + action; }

double project_par(const InstanceState& inst) {
  return inst.effect->props.get_double(kOfxImageEffectPropProjectPixelAspectRatio, 0, 1.0);
}

double clip_par(const ClipHandle& c) { return c.props.get_double(kOfxImagePropPixelAspectRatio, 0, 1.0); }

RectD union_rect(const RectD& a, const RectD& b) {
  if (a.empty()) return b;
  if (b.empty()) return a;
  return RectD{std::min(a.x1, b.x1), std::min(a.y1, b.y1), std::max(a.x2, b.x2), std::max(a.y2, b.y2)};
}

template <typename T>
Result<T> fail(const ActionContext& ctx, OfxStatus st, const std::string& detail = "") {
  return Result<T>::failure(action_status(ctx, st, detail), st);
}

bool is_input(const ClipHandle& c) { return !c.is_output; }

// Strict mode's tiles: `r` cut into a grid of uneven columns and rows, from
// a generator seeded by `seed`: along each axis a strip one pixel wide at a
// random place (where the axis is 3 pixels or more) and a random cut of the
// rest, so tiles do not divide the frame, some are 1 pixel wide and none
// start where a fixed grid would. Returned in a seeded random order.
std::vector<Roi> split_tiles(const Roi& r, uint32_t seed) {
  std::mt19937 rng(seed);
  auto cuts = [&](int a, int b) {
    std::vector<int> c{a, b};
    const int n = b - a;
    if (n >= 3) {
      const int strip = a + 1 + int(rng() % uint32_t(n - 2));  // [strip, strip + 1), with pixels both sides
      c.push_back(strip);
      c.push_back(strip + 1);
      // One more cut in the longer side of the strip, when it has room.
      const bool left = strip - a >= b - strip - 1;
      const int lo = left ? a : strip + 1, hi = left ? strip : b;
      if (hi - lo >= 2) c.push_back(lo + 1 + int(rng() % uint32_t(hi - lo - 1)));
    }
    std::sort(c.begin(), c.end());
    c.erase(std::unique(c.begin(), c.end()), c.end());
    return c;
  };
  const std::vector<int> xs = cuts(r.x1, r.x2), ys = cuts(r.y1, r.y2);
  std::vector<Roi> out;
  for (size_t j = 0; j + 1 < ys.size(); ++j)
    for (size_t i = 0; i + 1 < xs.size(); ++i) out.push_back(Roi{xs[i], ys[j], xs[i + 1], ys[j + 1]});
  std::shuffle(out.begin(), out.end(), rng);
  return out;
}

// A pixel pattern no plugin computes by accident: a quiet NaN with a payload.
constexpr uint32_t kUnwrittenBits = 0x7FC0DEADu;

float unwritten_value() {
  float f;
  std::memcpy(&f, &kUnwrittenBits, sizeof f);
  return f;
}

bool is_unwritten(float f) {
  uint32_t b;
  std::memcpy(&b, &f, sizeof b);
  return b == kUnwrittenBits;
}

}  // namespace

RectD default_rod(InstanceState& inst, double time) {
  auto rod_of = [&](const ClipHandle& c) -> std::optional<RectD> {
    auto s = c.source();
    if (!s) return std::nullopt;
    return source_rod(*s, time, clip_par(c));
  };
  if (ClipHandle* src = inst.effect->find_clip(kOfxImageEffectSimpleSourceClipName)) {
    if (auto r = rod_of(*src)) return *r;
  }
  RectD u;
  for (const auto& c : inst.effect->clips) {
    if (!is_input(*c)) continue;
    if (auto r = rod_of(*c)) u = union_rect(u, *r);
  }
  if (!u.empty()) return u;
  const auto off = inst.effect->props.get_doubles(kOfxImageEffectPropProjectOffset);
  const auto ext = inst.effect->props.get_doubles(kOfxImageEffectPropProjectExtent);
  if (off.size() >= 2 && ext.size() >= 2) return RectD{off[0], off[1], ext[0], ext[1]};
  return RectD{};
}

Result<RectD> instance_rod(InstanceState& inst, double time, double sx, double sy) {
  if (auto s = ensure_prefs(inst); !s) return Result<RectD>::failure(s, kOfxStatFailed);
  const char* action = kOfxImageEffectActionGetRegionOfDefinition;
  PropertySet in(SetKind::ActionArgs, args_name("inArgs", action), &inst);
  in.def_double(kOfxPropTime, {time});
  in.def_double(kOfxImageEffectPropRenderScale, {sx, sy});
  const RectD def = default_rod(inst, time);
  PropertySet out(SetKind::ActionArgs, args_name("outArgs", action), &inst);
  out.def_double(kOfxImageEffectPropRegionOfDefinition, {def.x1, def.y1, def.x2, def.y2});
  ActionContext ctx;
  init_ctx(ctx, inst, action, time, sx, sy);
  ctx.in_rod = true;
  const OfxStatus st = invoke_action(ctx, inst.effect->handle(), &in, &out);
  if (is_failure(st)) return fail<RectD>(ctx, st);
  if (st == kOfxStatReplyDefault) return Result<RectD>(def, st);
  const auto v = out.get_doubles(kOfxImageEffectPropRegionOfDefinition);
  if (v.size() != 4 || !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) {
    return fail<RectD>(ctx, kOfxStatErrValue, "the region of definition it returned is not 4 finite numbers");
  }
  RectD r{v[0], v[1], v[2], v[3]};
  if (r.empty()) r = RectD{};
  return Result<RectD>(r, st);
}

celfx::Status ensure_prefs(InstanceState& inst) {
  {
    std::lock_guard<std::mutex> lock(inst.state_mutex);
    if (inst.prefs_valid) return celfx::Status::ok();
  }
  std::lock_guard<std::mutex> serial(inst.prefs_mutex);
  {
    std::lock_guard<std::mutex> lock(inst.state_mutex);
    if (inst.prefs_valid) return celfx::Status::ok();
  }
  const char* action = kOfxImageEffectActionGetClipPreferences;
  ClipPreferences prefs;
  const double ppar = project_par(inst);
  bool any_rgba = false, any_alpha = false, any_premult = false, any_input = false, varying = false;
  double rate = inst.effect->props.get_double(kOfxImageEffectPropFrameRate, 0, 24.0);
  for (const auto& c : inst.effect->clips) {
    if (!is_input(*c)) continue;
    if (auto s = c->source()) {
      any_input = true;
      (s->components == kOfxImageComponentAlpha ? any_alpha : any_rgba) = true;
      any_premult = any_premult || s->premultiplied;
      varying = varying || s->first_frame != s->last_frame;
      if (c->name == kOfxImageEffectSimpleSourceClipName) rate = s->frame_rate;
    }
  }
  auto choose = [](const ClipHandle& c, const std::string& want) {
    const auto supported = c.props.get_strings(kOfxImageEffectPropSupportedComponents);
    auto has = [&](const char* x) { return std::find(supported.begin(), supported.end(), x) != supported.end(); };
    if (supported.empty() || has(want.c_str())) return want;
    if (has(kOfxImageComponentRGBA)) return std::string(kOfxImageComponentRGBA);
    if (has(kOfxImageComponentAlpha)) return std::string(kOfxImageComponentAlpha);
    return supported.front();
  };
  for (const auto& c : inst.effect->clips) {
    ClipPreferences::Clip pc;
    pc.depth = kOfxBitDepthFloat;
    pc.pixel_aspect = ppar;
    if (c->is_output) {
      pc.components = choose(*c, any_rgba || !any_alpha ? kOfxImageComponentRGBA : kOfxImageComponentAlpha);
    } else {
      auto s = c->source();
      pc.components = choose(*c, s ? s->components : std::string(kOfxImageComponentRGBA));
    }
    prefs.clips[c->name] = pc;
  }
  prefs.output_premultiplication =
      any_premult || !any_input ? kOfxImagePreMultiplied : kOfxImageUnPreMultiplied;
  prefs.frame_rate = rate;
  prefs.frame_varying = varying;
  prefs.field_order = kOfxImageFieldNone;

  PropertySet out(SetKind::ActionArgs, args_name("outArgs", action), &inst);
  for (const auto& [name, pc] : prefs.clips) {
    out.def_string(kOfxImageClipPropComponents_ + name, {pc.components});
    out.def_string(kOfxImageClipPropDepth_ + name, {pc.depth});
    out.def_double(kOfxImageClipPropPAR_ + name, {pc.pixel_aspect});
  }
  out.def_double(kOfxImageEffectPropFrameRate, {prefs.frame_rate});
  out.def_string(kOfxImageEffectPropPreMultiplication, {prefs.output_premultiplication});
  out.def_int(kOfxImageClipPropContinuousSamples, {0});
  out.def_int(kOfxImageEffectFrameVarying, {prefs.frame_varying ? 1 : 0});
  out.def_string(kOfxImageClipPropFieldOrder, {prefs.field_order});

  ActionContext ctx;
  init_ctx(ctx, inst, action);
  const OfxStatus st = invoke_action(ctx, inst.effect->handle(), nullptr, &out);
  if (is_failure(st)) return action_status(ctx, st);
  if (st == kOfxStatOK) {
    for (auto& [name, pc] : prefs.clips) {
      const std::string comp = out.get_string(kOfxImageClipPropComponents_ + name, 0, pc.components);
      if (comp == kOfxImageComponentRGBA || comp == kOfxImageComponentAlpha) {
        pc.components = comp;
      } else {
        inst.warn_once("prefs-comp:" + name, "plugin asked for components '" + comp + "' on clip '" + name +
                                                 "', which this host does not support; using " + pc.components);
      }
      const std::string depth = out.get_string(kOfxImageClipPropDepth_ + name, 0, pc.depth);
      if (depth != kOfxBitDepthFloat) {
        inst.warn_once("prefs-depth:" + name, "plugin asked for depth '" + depth + "' on clip '" + name +
                                                  "'; this host has float only");
      }
      pc.pixel_aspect = out.get_double(kOfxImageClipPropPAR_ + name, 0, pc.pixel_aspect);
    }
    const std::string pm = out.get_string(kOfxImageEffectPropPreMultiplication, 0, prefs.output_premultiplication);
    if (pm == kOfxImageOpaque || pm == kOfxImagePreMultiplied || pm == kOfxImageUnPreMultiplied) {
      prefs.output_premultiplication = pm;
    }
    prefs.frame_rate = out.get_double(kOfxImageEffectPropFrameRate, 0, prefs.frame_rate);
    prefs.continuous_samples = out.get_int(kOfxImageClipPropContinuousSamples) != 0;
    prefs.frame_varying = out.get_int(kOfxImageEffectFrameVarying) != 0;
    prefs.field_order = out.get_string(kOfxImageClipPropFieldOrder, 0, prefs.field_order);
  }
  for (const auto& c : inst.effect->clips) {
    const auto& pc = prefs.clips[c->name];
    c->props.set_string(kOfxImageEffectPropComponents, pc.components);
    c->props.set_string(kOfxImageEffectPropPixelDepth, pc.depth);
    c->props.set_double(kOfxImagePropPixelAspectRatio, pc.pixel_aspect);
    if (c->is_output) {
      c->props.set_string(kOfxImageEffectPropPreMultiplication, prefs.output_premultiplication);
      c->props.set_double(kOfxImageEffectPropFrameRate, prefs.frame_rate);
      c->props.set_int(kOfxImageClipPropContinuousSamples, prefs.continuous_samples ? 1 : 0);
      c->props.set_string(kOfxImageClipPropFieldOrder, prefs.field_order);
    }
  }
  std::lock_guard<std::mutex> lock(inst.state_mutex);
  inst.prefs = prefs;
  inst.prefs_valid = true;
  return celfx::Status::ok();
}

namespace {

// GetRegionsOfInterest for a canonical region; rois gets every input clip.
celfx::Status run_roi(InstanceState& inst, double time, double scale, const RectD& region,
                      std::map<std::string, RectD, std::less<>>& rois, OfxStatus* code) {
  const char* action = kOfxImageEffectActionGetRegionsOfInterest;
  PropertySet in(SetKind::ActionArgs, args_name("inArgs", action), &inst);
  in.def_double(kOfxPropTime, {time});
  in.def_double(kOfxImageEffectPropRenderScale, {scale, scale});
  in.def_double(kOfxImageEffectPropRegionOfInterest, {region.x1, region.y1, region.x2, region.y2});
  PropertySet out(SetKind::ActionArgs, args_name("outArgs", action), &inst);
  std::map<std::string, RectD, std::less<>> defaults;
  for (const auto& c : inst.effect->clips) {
    if (!is_input(*c)) continue;
    RectD d = region;
    const bool tiles = inst.desc->supports_tiles && c->props.get_int(kOfxImageEffectPropSupportsTiles, 0, 1);
    if (!tiles) {
      auto s = c->source();
      d = s ? source_rod(*s, time, clip_par(*c)).value_or(RectD{}) : RectD{};
    }
    defaults[c->name] = d;
    out.def_double(kOfxImageClipPropRoI_ + c->name, {d.x1, d.y1, d.x2, d.y2});
  }
  ActionContext ctx;
  init_ctx(ctx, inst, action, time, scale, scale);
  const OfxStatus st = invoke_action(ctx, inst.effect->handle(), &in, &out);
  if (code) *code = st;
  if (is_failure(st)) return action_status(ctx, st);
  rois = defaults;
  if (st == kOfxStatOK) {
    for (auto& [name, r] : rois) {
      const auto v = out.get_doubles(kOfxImageClipPropRoI_ + name);
      if (v.size() == 4 && std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); })) {
        r = RectD{v[0], v[1], v[2], v[3]};
      }
    }
  }
  return celfx::Status::ok();
}

ActionResult sequence_action(InstanceState& inst, const char* action, double first, double last, double step,
                             double scale, bool interactive) {
  if (auto s = ensure_prefs(inst); !s) return ActionResult(s, kOfxStatFailed);
  PropertySet in(SetKind::ActionArgs, args_name("inArgs", action), &inst);
  in.def_double(kOfxImageEffectPropFrameRange, {first, last});
  in.def_double(kOfxImageEffectPropFrameStep, {step});
  in.def_int(kOfxPropIsInteractive, {interactive ? 1 : 0});
  in.def_double(kOfxImageEffectPropRenderScale, {scale, scale});
  in.def_int(kOfxImageEffectPropSequentialRenderStatus, {1});
  in.def_int(kOfxImageEffectPropInteractiveRenderStatus, {interactive ? 1 : 0});
  in.def_int(kOfxImageEffectPropRenderQualityDraft, {0});
  ActionContext ctx;
  init_ctx(ctx, inst, action);
  ctx.scale_x = ctx.scale_y = scale;
  const OfxStatus st = invoke_action(ctx, inst.effect->handle(), &in, nullptr);
  return ActionResult(action_status(ctx, st), st);
}

}  // namespace

ActionResult run_instance_changed(InstanceState& inst, const std::string& name, const std::string& reason,
                                  double time, double scale) {
  const bool is_param = inst.effect->params.find(name) != nullptr;
  const bool is_clip = inst.effect->find_clip(name) != nullptr;
  if (!is_param && !is_clip) {
    return ActionResult(celfx::Status::bad_param(inst.plugin->info.id + ": no parameter or clip '" + name + "'"),
                        kOfxStatErrUnknown);
  }
  PropertySet edge(SetKind::ActionArgs, "inArgs of Begin/EndInstanceChanged", &inst);
  edge.def_string(kOfxPropChangeReason, {reason});
  ActionContext begin;
  init_ctx(begin, inst, kOfxActionBeginInstanceChanged);
  OfxStatus st = invoke_action(begin, inst.effect->handle(), &edge, nullptr);
  if (is_failure(st)) return ActionResult(action_status(begin, st), st);

  PropertySet in(SetKind::ActionArgs, args_name("inArgs", kOfxActionInstanceChanged), &inst);
  in.def_string(kOfxPropType, {is_param ? kOfxTypeParameter : kOfxTypeClip});
  in.def_string(kOfxPropName, {name});
  in.def_string(kOfxPropChangeReason, {reason});
  in.def_double(kOfxPropTime, {time});
  in.def_double(kOfxImageEffectPropRenderScale, {scale, scale});
  ActionContext changed;
  init_ctx(changed, inst, kOfxActionInstanceChanged, time, scale, scale);
  const OfxStatus st_changed = invoke_action(changed, inst.effect->handle(), &in, nullptr);
  ActionResult result(action_status(changed, st_changed, "on '" + name + "'"), st_changed);

  ActionContext end;
  init_ctx(end, inst, kOfxActionEndInstanceChanged);
  st = invoke_action(end, inst.effect->handle(), &edge, nullptr);
  if (result.ok() && is_failure(st)) return ActionResult(action_status(end, st), st);
  return result;
}

void note_plugin_edit(Param& p) {
  if (!p.is_instance || !p.set || !p.set->effect) return;
  InstanceState* inst = p.set->effect->instance;
  if (!inst) return;
  const auto& slaves = inst->desc->clip_preferences_slave_params;
  std::lock_guard<std::mutex> lock(inst->state_mutex);
  inst->pending_plugin_edits.push_back(p.name);
  if (std::find(slaves.begin(), slaves.end(), p.name) != slaves.end()) inst->prefs_valid = false;
}

void dispatch_plugin_edits(InstanceState& inst) {
  static thread_local int depth = 0;
  if (depth > 0 || !inst.created) return;
  ++depth;
  int round = 0;
  for (; round < 8; ++round) {
    std::vector<std::string> pending;
    double t;
    {
      std::lock_guard<std::mutex> lock(inst.state_mutex);
      pending.swap(inst.pending_plugin_edits);
      t = inst.timeline_time;
    }
    if (pending.empty()) break;
    std::vector<std::string> seen;
    for (const auto& name : pending) {
      if (std::find(seen.begin(), seen.end(), name) != seen.end()) continue;
      seen.push_back(name);
      (void)run_instance_changed(inst, name, kOfxChangePluginEdited, t, 1.0);
    }
  }
  if (round == 8) {
    std::lock_guard<std::mutex> lock(inst.state_mutex);
    if (!inst.pending_plugin_edits.empty()) {
      inst.pending_plugin_edits.clear();
      inst.warn("plugin kept changing parameters from InstanceChanged; the host stopped after 8 rounds");
    }
  }
  --depth;
}

namespace {

ActionResult run_clip_components(InstanceState& inst, double time,
                                 std::map<std::string, std::vector<std::string>, std::less<>>& dst) {
  const char* action = kFnOfxImageEffectActionGetClipComponents;
  PropertySet in(SetKind::ActionArgs, args_name("inArgs", action), &inst);
  in.def_double(kOfxPropTime, {time});
  in.def_int(kFnOfxImageEffectPropView, {0});
  PropertySet out(SetKind::ActionArgs, args_name("outArgs", action), &inst);
  const std::string prefix = kFnOfxImageEffectActionGetClipComponentsPropString;
  for (const auto& c : inst.effect->clips) out.def_string(prefix + c->name, {}, -1);
  out.def_string(kFnOfxImageEffectPropPassThroughClip, {""});
  out.def_double(kFnOfxImageEffectPropPassThroughTime, {time});
  out.def_int(kFnOfxImageEffectPropPassThroughView, {0});
  ActionContext ctx;
  init_ctx(ctx, inst, action, time, 1.0, 1.0);
  const OfxStatus st = invoke_action(ctx, inst.effect->handle(), &in, &out);
  if (is_failure(st)) return ActionResult(action_status(ctx, st), st);
  dst.clear();
  for (const auto& c : inst.effect->clips) {
    auto v = st == kOfxStatOK ? out.get_strings(prefix + c->name) : std::vector<std::string>{};
    if (v.empty()) v = {kFnOfxImagePlaneColour};
    dst[c->name] = v;
  }
  std::lock_guard<std::mutex> lock(inst.state_mutex);
  inst.declared_planes = dst;
  inst.planes_known = true;
  return ActionResult(celfx::Status::ok(), st);
}

/// One Render (or, in strict mode, one per band) into `outputs` (plane
/// string, "" for colour -> image). `with_planes`: render_planes(), the
/// inArgs list the planes.
ActionResult render_impl(InstanceState& inst, double time, double scale, const Roi& window,
                         const std::vector<std::pair<std::string, celfx::ImageView>>& outputs, bool with_planes) {
  const std::string& id = inst.plugin->info.id;
  for (const auto& [plane, output] : outputs) {
    if (window.empty() || !output.bounds().contains(window)) {
      std::ostringstream os;
      os << id << ": render window " << window << " is empty or outside the output image " << output.bounds();
      return ActionResult(celfx::Status::bad_param(os.str()), kOfxStatErrValue);
    }
  }
  if (!(scale > 0) || !std::isfinite(scale) || !std::isfinite(time)) {
    return ActionResult(celfx::Status::bad_param(id + ": render time and scale must be finite, scale > 0"),
                        kOfxStatErrValue);
  }
  if (auto s = ensure_prefs(inst); !s) return ActionResult(s, kOfxStatFailed);
  // A multi-planar plugin tells which input planes it reads before it may
  // fetch one (strict: undeclared planes are refused).
  if (inst.desc->multi_planar && inst.multiplane.load() && !with_planes) {
    bool known;
    {
      std::lock_guard<std::mutex> lock(inst.state_mutex);
      known = inst.planes_known;
    }
    std::map<std::string, std::vector<std::string>, std::less<>> raw;
    if (!known)
      if (auto s = run_clip_components(inst, time, raw); !s.ok()) return s;
  }

  // Honour the plugin's thread safety.
  std::unique_lock<std::mutex> serial;
  if (inst.desc->thread_safety == kOfxImageEffectRenderUnsafe) {
    serial = std::unique_lock<std::mutex>(inst.plugin->unsafe_render_mutex);
  } else if (inst.desc->thread_safety != kOfxImageEffectRenderFullySafe || inst.desc->sequential_render == 1) {
    serial = std::unique_lock<std::mutex>(inst.render_mutex);
  }

  auto rod_c = instance_rod(inst, time, scale, scale);
  if (!rod_c) return ActionResult(rod_c.status(), rod_c.ofx_status());
  const double par = project_par(inst);
  const Roi rod = to_pixels(rod_c.value(), scale, scale, par);
  const Roi win = roi_intersection(window, rod);
  if (win != window)
    for (const auto& o : outputs) fill_zero(o.second, window);  // outside the RoD is transparent black
  if (win.empty()) return ActionResult();

  const bool tiles = inst.desc->supports_tiles;
  const Roi render_win = tiles ? win : rod;
  std::string out_comps;
  bool in_sequence;
  {
    std::lock_guard<std::mutex> lock(inst.state_mutex);
    out_comps = inst.prefs.clips[kOfxImageEffectOutputClipName].components;
    in_sequence = inst.in_sequence;
  }
  const bool check = inst.check_output.load();
  struct Target {
    std::string plane;
    celfx::ImageView output, target;
    std::unique_ptr<celfx::Image> scratch;
  };
  std::vector<Target> targets;
  for (const auto& [plane, output] : outputs) {
    Target t;
    t.plane = plane;
    t.output = output;
    t.target = output;
    const int nc = ofx_planes::is_colour(plane) ? (out_comps == kOfxImageComponentAlpha ? 1 : 4) : output.nchannels();
    if (nc != output.nchannels() || !output.bounds().contains(render_win)) {
      t.scratch = std::make_unique<celfx::Image>(render_win, nc);
      t.target = t.scratch->view();
    }
    if (check) {
      const float u = unwritten_value();
      for (int y = render_win.y1; y < render_win.y2; ++y)
        std::fill(t.target.pixel(render_win.x1, y),
                  t.target.pixel(render_win.x1, y) + size_t(render_win.width()) * size_t(nc), u);
    }
    targets.push_back(std::move(t));
  }

  // Strict mode renders each tile into its own copy of the output, a guard
  // band of kStrictGuard pixels around the tile included (within the
  // output's bounds), every pixel the unwritten pattern: after the render, a
  // written guard pixel is a write outside the render window, an unwritten
  // tile pixel a hole; either fails the render, naming the clip.
  constexpr int kStrictGuard = 8;
  const bool strict = inst.strict.load();

  // One GetRegionsOfInterest + Render for `tile` (the whole window, or one
  // tile of it in strict mode).
  auto render_tile = [&](const Roi& tile) -> ActionResult {
    ActionContext ctx;
    init_ctx(ctx, inst, kOfxImageEffectActionRender, time, scale, scale);
    ctx.rendering = true;
    ctx.window = tile;
    std::vector<celfx::Image> guarded;
    std::vector<celfx::ImageView> views;
    for (const Target& t : targets) {
      celfx::ImageView v = t.target;
      if (strict) {
        guarded.emplace_back(roi_intersection(tile.expanded(kStrictGuard), t.target.bounds()), t.target.nchannels());
        celfx::Image& g = guarded.back();
        const float u = unwritten_value();
        for (int y = g.bounds().y1; y < g.bounds().y2; ++y)
          std::fill(g.pixel(g.bounds().x1, y), g.pixel(g.bounds().x1, y) + size_t(g.bounds().width()) * size_t(g.nchannels()), u);
        v = g.view();
      }
      views.push_back(v);
      if (ofx_planes::is_colour(t.plane)) ctx.output = v;
      if (with_planes) ctx.out_planes.emplace_back(t.plane.empty() ? std::string(kFnOfxImagePlaneColour) : t.plane, v);
    }
    ctx.output_rod = rod;
    OfxStatus roi_code = kOfxStatOK;
    if (auto s = run_roi(inst, time, scale, to_canonical(tile, scale, scale, par), ctx.rois, &roi_code); !s) {
      return ActionResult(s, roi_code);
    }
    PropertySet in(SetKind::ActionArgs, args_name("inArgs", kOfxImageEffectActionRender), &inst);
    in.def_double(kOfxPropTime, {time});
    in.def_string(kOfxImageEffectPropFieldToRender, {kOfxImageFieldNone});
    in.def_int(kOfxImageEffectPropRenderWindow, {tile.x1, tile.y1, tile.x2, tile.y2});
    in.def_double(kOfxImageEffectPropRenderScale, {scale, scale});
    in.def_int(kOfxImageEffectPropSequentialRenderStatus, {in_sequence ? 1 : 0});
    in.def_int(kOfxImageEffectPropInteractiveRenderStatus, {0});
    in.def_int(kOfxImageEffectPropRenderQualityDraft, {0});
    if (inst.desc->multi_planar && inst.multiplane.load()) {
      std::vector<std::string> names;
      for (const auto& p : ctx.out_planes) names.push_back(p.first);
      if (names.empty()) names.push_back(kFnOfxImagePlaneColour);
      in.def_string(kFnOfxImageEffectPropRenderPlanes, names, -1);
      in.def_int(kFnOfxImageEffectPropView, {0});
    }
    inst.renders.fetch_add(1);
    const OfxStatus code = invoke_action(ctx, inst.effect->handle(), &in, nullptr);
    if (code == kOfxStatReplyDefault) {
      return ActionResult(
          action_status(ctx, kOfxStatFailed, "it did not handle the render action (kOfxStatReplyDefault)"), code);
    }
    if (is_failure(code)) return ActionResult(action_status(ctx, code), code);
    for (size_t i = 0; strict && i < targets.size(); ++i) {
      const celfx::Image& g = guarded[i];
      const int nc = g.nchannels();
      int64_t outside = 0, holes = 0;
      for (int y = g.bounds().y1; y < g.bounds().y2; ++y) {
        const float* p = g.pixel(g.bounds().x1, y);
        for (int x = g.bounds().x1; x < g.bounds().x2; ++x, p += nc) {
          bool written = false;
          for (int c = 0; c < nc; ++c) written = written || !is_unwritten(p[c]);
          if (tile.contains(x, y)) holes += is_unwritten(p[0]) ? 1 : 0;
          else outside += written ? 1 : 0;
        }
      }
      const std::string clip = std::string("clip Output") + (targets[i].plane.empty() ? "" : " plane '" + targets[i].plane + "'");
      std::ostringstream win_text;
      win_text << "(" << tile.x1 << "," << tile.y1 << ")-(" << tile.x2 << "," << tile.y2 << ")";
      if (outside > 0)
        return ActionResult(action_status(ctx, kOfxStatFailed, "strict host: the render wrote " + std::to_string(outside) +
                                                                   " pixels of " + clip + " outside its render window " +
                                                                   win_text.str()),
                            kOfxStatFailed);
      if (holes > 0)
        return ActionResult(action_status(ctx, kOfxStatFailed, "strict host: the render left " + std::to_string(holes) +
                                                                   " of " + std::to_string(tile.npixels()) + " pixels of " +
                                                                   clip + " unwritten in its render window " + win_text.str()),
                            kOfxStatFailed);
      convert_copy(g.cview().cropped(tile), targets[i].target.cropped(tile));
    }
    return ActionResult(celfx::Status::ok(), code);
  };

  // Strict mode cuts the window into 2D tiles of uneven sizes (split_tiles),
  // rendered in a seeded random order by several threads at once, as tiling
  // hosts do; the first failure (in tile order) wins.
  std::vector<Roi> bands{render_win};
  const bool concurrent = !serial.owns_lock() && inst.desc->thread_safety == kOfxImageEffectRenderFullySafe;
  if (strict && tiles && concurrent) {
    uint64_t bits;
    std::memcpy(&bits, &time, sizeof bits);
    bands = split_tiles(render_win, inst.strict_seed.load() ^ uint32_t(bits ^ (bits >> 32)));
  }
  std::vector<ActionResult> results(bands.size());
  if (bands.size() == 1) {
    results[0] = render_tile(bands[0]);
  } else {
    constexpr size_t kStrictThreads = 3;
    std::atomic<size_t> next{0};
    std::vector<std::thread> workers;
    for (size_t w = 0; w < std::min(kStrictThreads, bands.size()); ++w)
      workers.emplace_back([&] {
        for (size_t i; (i = next.fetch_add(1)) < bands.size();) results[i] = render_tile(bands[i]);
      });
    for (std::thread& t : workers) t.join();
  }
  for (const ActionResult& r : results)
    if (!r.ok()) return r;
  const OfxStatus st = results[0].ofx_status();

  for (const Target& t : targets) {
    if (check && !strict) {
      int64_t left = 0;
      const int nc = t.target.nchannels();
      for (int y = render_win.y1; y < render_win.y2; ++y) {
        const float* p = t.target.pixel(render_win.x1, y);
        for (int k = 0; k < render_win.width() * nc; k += nc) left += is_unwritten(p[k]) ? 1 : 0;
      }
      if (left > 0) {
        inst.warn("render at time " + std::to_string(time) + " left " + std::to_string(left) + " of " +
                  std::to_string(render_win.npixels()) + " pixels of the window unwritten" +
                  (t.plane.empty() ? std::string() : " in plane '" + t.plane + "'"));
      }
    }
    if (t.scratch) convert_copy(t.scratch->cview().cropped(win), t.output.cropped(win));
  }
  return ActionResult(celfx::Status::ok(), st);
}

}  // namespace

}  // namespace celfx::host::detail

namespace celfx::host {

using namespace detail;

Result<RectD> Instance::region_of_definition_canonical(double time, double scale) {
  return instance_rod(*state_, time, scale, scale);
}

Result<Roi> Instance::region_of_definition(double time, double scale) {
  auto r = instance_rod(*state_, time, scale, scale);
  if (!r) return Result<Roi>::failure(r.status(), r.ofx_status());
  return Result<Roi>(to_pixels(r.value(), scale, scale, project_par(*state_)), r.ofx_status());
}

Result<RoiMap> Instance::regions_of_interest(double time, double scale, const Roi& window) {
  if (auto s = ensure_prefs(*state_); !s) return Result<RoiMap>::failure(s, kOfxStatFailed);
  const double par = project_par(*state_);
  std::map<std::string, RectD, std::less<>> rois;
  OfxStatus code = kOfxStatOK;
  if (auto s = run_roi(*state_, time, scale, to_canonical(window, scale, scale, par), rois, &code); !s) {
    return Result<RoiMap>::failure(s, code);
  }
  RoiMap out;
  for (const auto& [name, r] : rois) out[name] = to_pixels(r, scale, scale, par);
  return Result<RoiMap>(std::move(out), code);
}

Result<FramesMap> Instance::frames_needed(double time) {
  InstanceState& inst = *state_;
  if (auto s = ensure_prefs(inst); !s) return Result<FramesMap>::failure(s, kOfxStatFailed);
  const char* action = kOfxImageEffectActionGetFramesNeeded;
  PropertySet in(SetKind::ActionArgs, args_name("inArgs", action), &inst);
  in.def_double(kOfxPropTime, {time});
  PropertySet out(SetKind::ActionArgs, args_name("outArgs", action), &inst);
  for (const auto& c : inst.effect->clips) {
    if (is_input(*c)) out.def_double(kOfxImageClipPropFrameRange_ + c->name, {time, time}, -1);
  }
  ActionContext ctx;
  init_ctx(ctx, inst, action, time, 1.0, 1.0);
  const OfxStatus st = invoke_action(ctx, inst.effect->handle(), &in, &out);
  if (is_failure(st)) return fail<FramesMap>(ctx, st);
  FramesMap frames;
  for (const auto& c : inst.effect->clips) {
    if (!is_input(*c)) continue;
    auto v = st == kOfxStatOK ? out.get_doubles(kOfxImageClipPropFrameRange_ + c->name) : std::vector<double>{};
    if (v.empty()) v = {time, time};
    auto& ranges = frames[c->name];
    for (size_t k = 0; k + 1 < v.size(); k += 2) ranges.emplace_back(v[k], v[k + 1]);
  }
  return Result<FramesMap>(std::move(frames), st);
}

Result<std::optional<Identity>> Instance::is_identity(double time, double scale, const Roi& window) {
  using R = Result<std::optional<Identity>>;
  InstanceState& inst = *state_;
  if (auto s = ensure_prefs(inst); !s) return R::failure(s, kOfxStatFailed);
  const char* action = kOfxImageEffectActionIsIdentity;
  PropertySet in(SetKind::ActionArgs, args_name("inArgs", action), &inst);
  in.def_double(kOfxPropTime, {time});
  in.def_string(kOfxImageEffectPropFieldToRender, {kOfxImageFieldNone});
  in.def_int(kOfxImageEffectPropRenderWindow, {window.x1, window.y1, window.x2, window.y2});
  in.def_double(kOfxImageEffectPropRenderScale, {scale, scale});
  PropertySet out(SetKind::ActionArgs, args_name("outArgs", action), &inst);
  out.def_string(kOfxPropName, {""});
  out.def_double(kOfxPropTime, {time});
  ActionContext ctx;
  init_ctx(ctx, inst, action, time, scale, scale);
  const OfxStatus st = invoke_action(ctx, inst.effect->handle(), &in, &out);
  if (is_failure(st)) return fail<std::optional<Identity>>(ctx, st);
  if (st != kOfxStatOK) return R(std::nullopt, st);
  Identity id{out.get_string(kOfxPropName), out.get_double(kOfxPropTime, 0, time)};
  if (id.clip.empty()) return R(std::nullopt, st);
  ClipHandle* c = inst.effect->find_clip(id.clip);
  if (!c || c->is_output) {
    return fail<std::optional<Identity>>(ctx, kOfxStatErrValue, "it named '" + id.clip + "', which is no input clip");
  }
  return R(std::optional<Identity>(id), st);
}

Result<ClipPreferences> Instance::clip_preferences() {
  if (auto s = ensure_prefs(*state_); !s) return Result<ClipPreferences>::failure(s, kOfxStatFailed);
  std::lock_guard<std::mutex> lock(state_->state_mutex);
  return Result<ClipPreferences>(state_->prefs);
}

Result<std::pair<double, double>> Instance::time_domain() {
  using R = Result<std::pair<double, double>>;
  InstanceState& inst = *state_;
  std::pair<double, double> def{0, 0};
  bool any = false;
  for (const auto& c : inst.effect->clips) {
    auto s = c->source();
    if (!s) continue;
    def = any ? std::make_pair(std::min(def.first, s->first_frame), std::max(def.second, s->last_frame))
              : std::make_pair(s->first_frame, s->last_frame);
    any = true;
  }
  {
    std::lock_guard<std::mutex> lock(inst.state_mutex);
    if (!any && inst.time_bounds) def = *inst.time_bounds;
  }
  if (inst.context != kOfxImageEffectContextGeneral) return R(def, kOfxStatReplyDefault);
  const char* action = kOfxImageEffectActionGetTimeDomain;
  PropertySet out(SetKind::ActionArgs, args_name("outArgs", action), &inst);
  out.def_double(kOfxImageEffectPropFrameRange, {def.first, def.second});
  ActionContext ctx;
  init_ctx(ctx, inst, action);
  const OfxStatus st = invoke_action(ctx, inst.effect->handle(), nullptr, &out);
  if (is_failure(st)) return fail<std::pair<double, double>>(ctx, st);
  if (st == kOfxStatOK) {
    const auto v = out.get_doubles(kOfxImageEffectPropFrameRange);
    if (v.size() == 2) def = {v[0], v[1]};
  }
  return R(def, st);
}

ActionResult Instance::begin_sequence(double first, double last, double step, double scale, bool interactive) {
  auto r = sequence_action(*state_, kOfxImageEffectActionBeginSequenceRender, first, last, step, scale, interactive);
  if (r.ok()) {
    std::lock_guard<std::mutex> lock(state_->state_mutex);
    state_->in_sequence = true;
  }
  return r;
}

ActionResult Instance::end_sequence(double first, double last, double step, double scale, bool interactive) {
  {
    std::lock_guard<std::mutex> lock(state_->state_mutex);
    state_->in_sequence = false;
  }
  return sequence_action(*state_, kOfxImageEffectActionEndSequenceRender, first, last, step, scale, interactive);
}

ActionResult Instance::render(double time, double scale, const Roi& window, celfx::ImageView output) {
  const std::string& id = plugin_id();
  if (!output.valid() || (output.nchannels() != 4 && output.nchannels() != 1)) {
    return ActionResult(celfx::Status::bad_param(id + ": render needs an RGBA or Alpha float output image"),
                        kOfxStatErrValue);
  }
  return render_impl(*state_, time, scale, window, {{std::string(), output}}, false);
}

Result<std::map<std::string, std::vector<PlaneInfo>, std::less<>>> Instance::clip_components(double time) {
  using Map = std::map<std::string, std::vector<PlaneInfo>, std::less<>>;
  InstanceState& inst = *state_;
  if (!inst.desc->multi_planar || !inst.multiplane.load())
    return Result<Map>::failure(celfx::Status::bad_param(plugin_id() + ": not multi-planar in this host"),
                                kOfxStatErrUnsupported);
  std::map<std::string, std::vector<std::string>, std::less<>> raw;
  if (auto s = run_clip_components(inst, time, raw); !s.ok()) return Result<Map>::failure(s.status(), s.ofx_status());
  Map out;
  for (const auto& [clip, planes] : raw)
    for (const std::string& p : planes) {
      if (ofx_planes::is_colour(p)) out[clip].push_back(PlaneInfo{"", {"R", "G", "B", "A"}});
      else if (auto d = ofx_planes::decode_plane(p)) out[clip].push_back(PlaneInfo{d->name, d->channels});
    }
  return Result<Map>(std::move(out));
}

ActionResult Instance::render_planes(double time, double scale, const Roi& window,
                                     const std::vector<std::pair<std::string, celfx::ImageView>>& planes) {
  InstanceState& inst = *state_;
  const std::string& id = plugin_id();
  if (!inst.desc->multi_planar || !inst.multiplane.load())
    return ActionResult(celfx::Status::bad_param(id + ": render_planes needs a multi-planar plugin and host"),
                        kOfxStatErrUnsupported);
  if (planes.empty()) return ActionResult(celfx::Status::bad_param(id + ": no plane to render"), kOfxStatErrValue);
  std::map<std::string, std::vector<std::string>, std::less<>> raw;
  if (auto s = run_clip_components(inst, time, raw); !s.ok()) return s;
  std::vector<std::pair<std::string, celfx::ImageView>> encoded;
  const auto& declared = raw[kOfxImageEffectOutputClipName];
  for (const auto& [name, view] : planes) {
    std::string found;
    for (const std::string& d : declared) {
      if (name.empty() ? ofx_planes::is_colour(d) : (ofx_planes::decode_plane(d) && ofx_planes::decode_plane(d)->name == name))
        found = d;
    }
    if (found.empty())
      return ActionResult(celfx::Status::bad_param(id + ": Output has no plane '" + name +
                                                   "' (GetClipComponents did not declare it)"),
                          kOfxStatErrValue);
    const int nc = ofx_planes::is_colour(found) ? view.nchannels() : int(ofx_planes::decode_plane(found)->channels.size());
    if (!view.valid() || view.nchannels() != nc || (ofx_planes::is_colour(found) && nc != 4 && nc != 1))
      return ActionResult(celfx::Status::bad_param(id + ": the image for plane '" + name + "' must have " +
                                                   std::to_string(nc) + " channels"),
                          kOfxStatErrValue);
    encoded.emplace_back(found, view);
  }
  return render_impl(inst, time, scale, window, encoded, true);
}

ActionResult Instance::instance_changed(const std::string& name, const std::string& reason, double time,
                                        double scale) {
  auto r = run_instance_changed(*state_, name, reason, time, scale);
  const auto& slaves = state_->desc->clip_preferences_slave_params;
  if (std::find(slaves.begin(), slaves.end(), name) != slaves.end() || state_->effect->find_clip(name)) {
    std::lock_guard<std::mutex> lock(state_->state_mutex);
    state_->prefs_valid = false;
  }
  dispatch_plugin_edits(*state_);
  return r;
}

ActionResult Instance::purge_caches() {
  ActionContext ctx;
  init_ctx(ctx, *state_, kOfxActionPurgeCaches);
  const OfxStatus st = invoke_action(ctx, state_->effect->handle(), nullptr, nullptr);
  return ActionResult(action_status(ctx, st), st);
}

ActionResult Instance::sync_private_data() {
  ActionContext ctx;
  init_ctx(ctx, *state_, kOfxActionSyncPrivateData);
  const OfxStatus st = invoke_action(ctx, state_->effect->handle(), nullptr, nullptr);
  return ActionResult(action_status(ctx, st), st);
}

}  // namespace celfx::host
