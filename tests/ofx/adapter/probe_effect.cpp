// SPDX-License-Identifier: Apache-2.0
// The effects of the adapter test bundle (see probe.h for what they do).
#include <algorithm>
#include <memory>
#include <new>
#include <stdexcept>

#include "ofx_support/plugin/bundle.h"
#include "tests/ofx/adapter/probe.h"

namespace {

using namespace celfx;

EffectDesc probe_desc() {
  EffectDesc d;
  d.id = probe::kProbeId;
  d.label = "AdapterProbe";
  d.group = "celfx/Test";
  d.help = "Exercises every part of the OFX adapter.";
  d.version_major = 2;
  d.version_minor = 3;
  d.temporal_access = true;
  d.thread_safety = ThreadSafety::FullySafe;
  d.sequential = SequentialRender::IfNeeded;

  ClipDesc source;
  source.name = "Source";
  source.label = "Source";
  source.temporal = true;
  ClipDesc matte;
  matte.name = "Matte";
  matte.label = "Matte";
  matte.optional = true;
  matte.components = {Components::Alpha};
  matte.is_mask = true;
  source.layers = {"Lines"};  // rgba reads Source's Lines layer when the host offers it
  d.clips = {source, matte};

  d.params = {
      ParamDesc::real(probe::kGain, "Gain", 1.0).range(0, 10).display(0, 4).with_hint("Multiplies the source"),
      ParamDesc::integer(probe::kCount, "Count", 3).range(0, 10),
      ParamDesc::boolean(probe::kInvert, "Invert", false),
      ParamDesc::choice(probe::kMode, "Mode", {"add", "multiply", "screen"}, 1),
      ParamDesc::real2d(probe::kOffset, "Offset", 0, 0).spatial(Spatial::Position),
      ParamDesc::real(probe::kRadius, "Radius", 10).range(0, 1000).spatial(),
      ParamDesc::real3d(probe::kVector, "Vector", 1, 2, 3),
      ParamDesc::rgb(probe::kTint, "Tint", 0.5, 0.25, 1),
      ParamDesc::rgba(probe::kColor, "Color", 0.1, 0.2, 0.3, 0.4),
      ParamDesc::string(probe::kText, "Text", "hello"),
      ParamDesc::file(probe::kPath, "Path"),
      ParamDesc::integer(probe::kMargin, "Margin", 2).range(0, 100).spatial().on_page("Advanced"),
      ParamDesc::boolean(probe::kIdentity, "Identity", false).on_page("Advanced"),
      ParamDesc::choice(probe::kFail, "Fail",
                        {"none", "celfx error", "bad input", "bad alloc", "std error", "unknown", "aborted",
                         "progress"})
          .not_animated()
          .on_page("Advanced"),
      ParamDesc::boolean(probe::kExplode, "Explode", false).hidden().on_page("Advanced"),
  };
  d.outputs = {{"rgba", {"R", "G", "B", "A"}, ""}, {"info", {"X", "Y", "Z"}, "Info"}, {"matte", {"A"}, ""}};
  d.default_output = 1;
  return d;
}

class Probe final : public Effect {
 public:
  Roi region_of_definition(const ActionContext& ctx) const override {
    if (!ctx.inputs->connected("Source")) return Roi(0, 0, 64, 48);
    return ctx.inputs->region_of_definition("Source", ctx.time).expanded(ctx.params->integer(probe::kMargin));
  }

  void regions_of_interest(const ActionContext& ctx, const Roi& window, RoiMap& rois) const override {
    for (auto& [name, roi] : rois) roi = name == "Source" ? window.expanded(ctx.params->integer(probe::kMargin)) : window;
  }

  void frames_needed(const ActionContext& ctx, FramesMap& frames) const override {
    for (auto& [name, ranges] : frames) {
      if (name == "Source")
        ranges = {{ctx.time - 1, ctx.time + 1}};
      else
        ranges = {{ctx.time, ctx.time}, {ctx.time + 5, ctx.time + 5}};
    }
  }

  std::optional<std::pair<std::string, double>> identity(const ActionContext& ctx, const Roi& /*window*/,
                                                         const std::string& /*layer*/) const override {
    if (!ctx.params->boolean(probe::kIdentity)) return std::nullopt;
    return std::make_pair(std::string("Source"), ctx.time + 2);
  }

  void render(const RenderContext& ctx, const std::string& layer, ImageView dst) override {
    const ParamValues& p = *ctx.params;
    switch (p.choice(probe::kFail)) {
      case probe::kCelfxError: throw Error(probe::kErrorText);
      case probe::kBadInput: throw Error(probe::kErrorText, StatusCode::BadInput);
      case probe::kBadAlloc: throw std::bad_alloc();
      case probe::kStdError: throw std::runtime_error(probe::kStdErrorText);
      case probe::kUnknown: throw 42;
      case probe::kAborted: throw Error(Status::aborted());
      case probe::kProgress:
        ctx.progress(0.5);
        ctx.progress(1.0);
        break;
      default: break;
    }
    if (dst.bounds() != ctx.window) throw Error("dst bounds differ from the render window");
    if (dst.nchannels() != (layer == "rgba" ? 4 : layer == "info" ? 3 : 1))
      throw Error("dst has " + std::to_string(dst.nchannels()) + " channels for layer " + layer);

    std::optional<InputImage> src, matte;
    if (layer == "rgba") src = ctx.inputs->fetch_layer("Source", "Lines", ctx.time, ctx.window);
    if (layer == "matte") matte = ctx.inputs->fetch("Matte", ctx.time, ctx.window);
    const double gain = p.real(probe::kGain);
    const float info[3] = {float(p.real(probe::kRadius)), float(p.real(probe::kOffset, 0)),
                           float(p.integer(probe::kCount) + 100 * p.boolean(probe::kInvert) + 1000 * p.choice(probe::kMode))};
    for (int y = ctx.window.y1; y < ctx.window.y2; ++y) {
      if (ctx.aborted()) throw Error(Status::aborted());
      for (int x = ctx.window.x1; x < ctx.window.x2; ++x) {
        float* out = dst.pixel(x, y);
        if (layer == "rgba") {
          for (int c = 0; c < 4; ++c) {
            // A layer of fewer channels: its last channel repeated.
            const float v = src ? src->view.sample(x, y, std::min(c, src->view.nchannels() - 1)) : 0.0f;
            out[c] = c < 3 ? float(v * gain) : v;
          }
        } else if (layer == "info") {
          for (int c = 0; c < 3; ++c) out[c] = info[c];
        } else {
          out[0] = matte ? matte->view.sample(x, y, 0) : 0.25f;
        }
      }
    }
  }

  void begin_sequence(double first, double last) override {
    if (first > last)
      throw Error("probe: bad sequence " + std::to_string(int(first)) + ".." + std::to_string(int(last)));
  }

  void changed(const std::string& param, const ParamValues& values) override {
    if (param == probe::kExplode)
      throw Error("probe: changed(" + param + ") with gain " + std::to_string(int(values.real(probe::kGain))));
  }
};

EffectDesc broken_desc() {
  EffectDesc d;
  d.id = probe::kBrokenId;
  d.label = "AdapterBroken";
  ClipDesc source;
  source.name = "Source";
  d.clips = {source};
  return d;  // no output layer: validate() fails
}

EffectDesc no_create_desc() {
  EffectDesc d = broken_desc();
  d.id = probe::kNoCreateId;
  d.label = "AdapterNoCreate";
  d.outputs = {{"rgba", {"R", "G", "B", "A"}, ""}};
  return d;
}

}  // namespace

namespace celfx::ofx {

std::vector<EffectFactory> bundle_effects() {
  return {
      {&probe_desc, [] { return std::make_unique<Probe>(); }},
      {&broken_desc, [] { return std::make_unique<Probe>(); }},
      {&no_create_desc, []() -> std::unique_ptr<Effect> { throw std::runtime_error("probe: cannot create"); }},
  };
}

}  // namespace celfx::ofx
