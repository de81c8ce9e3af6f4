// SPDX-License-Identifier: Apache-2.0
// ShadowCaster glue: fetches the clips, maps the parameters (schema.cpp) and
// runs core/shadow's pipeline. No shadow algorithm lives here.
#include <atomic>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>

#include "celfx_ofx/celfx_protocol.h"
#include "core/image/hash.h"
#include "core/matte/matte.h"
#if CELFX_SHADOW_GPU
#include "core/shadow/gpu/shadow_map_renderer.h"
#endif
#include "core/shadow/alpha_analysis.h"
#include "core/shadow/shadow_caster.h"
#include "ofx_support/plugin/bundle.h"
#include "plugins/ShadowCaster/schema.h"

namespace celfx::shadow_caster {
namespace {

using shadow::AlphaAnalysis;
using shadow::ShadowCasterInputs;
using shadow::ShadowCasterParams;

constexpr int kAlpha = 3;

shadow::ShadowCasterParams checked_params(const ParamValues& v) {
  ShadowCasterParams p = shadow_params(v);
  if (Status s = shadow::validate(p); !s) throw Error("ShadowCaster: " + s.message(), StatusCode::BadParam);
  return p;
}

// A view with the clip's bounds but no pixels: enough for the region
// actions, which read bounds only (hosts need not give images there).
ConstImageView bounds_only(const Roi& r) { return ConstImageView(nullptr, r, 4, 0); }

// Where the auto ground level is read (thesis 4.2.23): a frame fixed for the
// whole sequence, so every frame renders alone and alike in any order.
double reference_frame(const ActionContext& ctx) {
  switch (ctx.params->choice(kGroundReference)) {
    case kReferenceFirstFrame: return ctx.inputs->frame_range(kSource).first;
    case kReferenceFrameParam: return ctx.params->integer(kGroundReferenceFrame);
    default: return ctx.time;
  }
}

// Analysis of the Source alpha at `time`, for the render action only (the
// one action in which hosts give images: Natron answers a fetch in a region
// action by asking for the region of definition again, and recurses). When
// there is no image (a missing frame) the clip's bounds stand in.
AlphaAnalysis analyse_source(const RenderContext& ctx, double time, std::optional<InputImage>* keep = nullptr) {
  const Roi rod = ctx.inputs->region_of_definition(kSource, time);
  std::optional<InputImage> img = rod.empty() ? std::nullopt : ctx.inputs->fetch(kSource, time, rod);
  AlphaAnalysis a;
  if (img && img->view.nchannels() == 4) {
    a = shadow::analyse_alpha(img->view, kAlpha, shadow::kOpaqueThreshold, ctx.nthreads);
  } else {
    a.bounds = rod;
    if (!rod.empty()) a.lowest_row = rod.y1;
  }
  if (keep) *keep = std::move(img);
  return a;
}

std::optional<double> reference_ground_level(const RenderContext& ctx, const AlphaAnalysis& current) {
  if (ctx.params->choice(kGroundMode) != kGroundAuto) return std::nullopt;
  const double ref = reference_frame(ctx);
  const AlphaAnalysis a = ref == ctx.time ? current : analyse_source(ctx, ref);
  if (a.lowest_row) return double(*a.lowest_row);
  return std::nullopt;  // an empty reference alpha: this frame's own level
}

// Objects given as an integer id in R (1..4) become one matte per id.
std::vector<Image> mattes_from_ids(ConstImageView ids) {
  std::vector<Image> out;
  for (int i = 0; i < kMaxObjects; ++i) out.emplace_back(ids.bounds(), 1);
  const Roi& b = ids.bounds();
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      const float id = ids.pixel(x, y)[0];
      const long k = std::isfinite(id) ? std::lround(id) : 0;
      if (k >= 1 && k <= kMaxObjects) out[size_t(k - 1)].pixel(x, y)[0] = 1.0f;
    }
  return out;
}

#if CELFX_SHADOW_GPU
// One GPU renderer for the process, made on first use: an EGL context is
// costly, and the renderer serialises its work on it anyway. When it cannot
// be made (no EGL device), `why` says so and the node renders on the CPU.
shadow::gpu::ShadowMapRenderer* gpu_renderer(std::string& why) {
  static std::once_flag once;
  static std::unique_ptr<shadow::gpu::ShadowMapRenderer> renderer;
  static std::string error;
  std::call_once(once, [] {
    if (Status s = shadow::gpu::ShadowMapRenderer::create(renderer); !s) error = s.message();
  });
  why = error;
  return renderer.get();
}
#endif

// The GPU projection when asked for and available; empty (the CPU path)
// otherwise, with a warning saying why, once per instance (`warned`): a
// host renders many frames and tiles, and one message says it all. Which
// path ran is logged on every render (`celfx -v` shows it; the GPU golden
// case checks it).
shadow::ShadowProjector projector_for(const RenderContext& ctx, std::atomic<bool>& warned) {
  if (!ctx.params->boolean(kCelfxParamUseGPU)) {
    ctx.log("shadow projected on the CPU");
    return {};
  }
  std::string why;
#if CELFX_SHADOW_GPU
  if (shadow::gpu::ShadowMapRenderer* r = gpu_renderer(why)) {
    ctx.log("shadow projected on the GPU (" + r->renderer() + ")");
    return [r](ImageView matte, ConstImageView caster, const shadow::Scene& scene, const Roi& roi) {
      return r->render(matte, caster, scene, roi);
    };
  }
  why = "no GPU (" + why + ")";
#else
  why = "built without the GPU path";
#endif
  if (!warned.exchange(true)) ctx.warn(why + ": rendering the shadow on the CPU");
  ctx.log("shadow projected on the CPU (GPU asked for: " + why + ")");
  return {};
}

class ShadowCasterEffect final : public Effect {
 public:
  // From the clips' bounds alone (no image: see analyse_source): a region
  // that holds the shadow of any alpha inside the Source bounds, whatever
  // the ground level of the reference frame (shadow_caster_region_bound).
  Roi region_of_definition(const ActionContext& ctx) const override {
    const ShadowCasterParams p = checked_params(*ctx.params);
    const ShadowCasterInputs in = bounds_inputs(ctx);
    std::optional<Roi> reference_bounds;
    if (p.ground.auto_level) {
      // The render falls back to this frame's own level when the reference
      // alpha is empty, so the level lies in either frame's bounds.
      const double ref = reference_frame(ctx);
      if (ref != ctx.time)
        reference_bounds = roi_union(ctx.inputs->region_of_definition(kSource, ref), in.character.bounds());
    }
    return shadow::shadow_caster_region_bound(p, in, reference_bounds);
  }

  // The Source is analysed whole (ground level, median point, eq. 4.3), and
  // Objects and Scribbles are read whole by the render, so their RoIs are
  // their bounds; the Background only under the window (the comp), or whole
  // when Scribbles segment it.
  void regions_of_interest(const ActionContext& ctx, const Roi& window, RoiMap& rois) const override {
    const ShadowCasterParams p = checked_params(*ctx.params);
    ShadowCasterInputs in = bounds_inputs(ctx);
    in.analysis.bounds = in.character.bounds();
    const auto r = shadow::shadow_caster_regions_of_interest(p, in, window);
    for (auto& [clip, roi] : rois) {
      if (clip == kSource) roi = r.character;
      else if (clip == kBackground) roi = ctx.inputs->connected(kScribbles) ? in.background.bounds() : r.background;
      else if (clip == kObjects) roi = ctx.inputs->region_of_definition(kObjects, ctx.time);
      else if (clip == kScribbles) roi = ctx.inputs->region_of_definition(kScribbles, ctx.time);
    }
  }

  void frames_needed(const ActionContext& ctx, FramesMap& frames) const override {
    Effect::frames_needed(ctx, frames);
    if (ctx.params->choice(kGroundMode) == kGroundAuto) {
      const double ref = reference_frame(ctx);
      if (ref != ctx.time) frames[kSource].push_back({ref, ref});
    }
  }

  void render(const RenderContext& ctx, const std::string& layer, ImageView dst) override {
    render_layers(ctx, {{layer, dst}});
  }

  // Every asked-for layer from one projection: render_shadow_caster fills
  // each output it is given in the same pass.
  void render_layers(const RenderContext& ctx, const std::vector<std::pair<std::string, ImageView>>& layers) override {
    const ShadowCasterParams p = checked_params(*ctx.params);
    std::optional<InputImage> source;
    ShadowCasterInputs in = bounds_inputs(ctx);
    in.analysis = analyse_source(ctx, ctx.time, &source);
    if (!source) {
      // No character at this frame: nothing casts, nothing to show.
      for (const auto& l : layers) clear(l.second, ctx.window);
      return;
    }
    in.character = source->view;
    in.reference_ground_level = reference_ground_level(ctx, in.analysis);

    std::optional<InputImage> background, objects;
    if (ctx.inputs->connected(kBackground)) {
      const Roi need = ctx.inputs->connected(kScribbles) ? in.background.bounds() : ctx.window;
      background = ctx.inputs->fetch(kBackground, ctx.time, need);
      if (background) in.background = background->view;
      else in.background = ConstImageView();
    }
    std::vector<Image> id_mattes;
    if (ctx.inputs->connected(kObjects)) {
      objects = ctx.inputs->fetch(kObjects, ctx.time, ctx.inputs->region_of_definition(kObjects, ctx.time));
      if (objects) {
        if (ctx.params->choice(kObjectsMode) == kObjectsId) {
          id_mattes = mattes_from_ids(objects->view);
          for (const Image& m : id_mattes) in.objects.push_back({m.cview(), 0});
        } else {
          for (int c = 0; c < std::min(objects->view.nchannels(), kMaxObjects); ++c)
            in.objects.push_back({objects->view, c});
        }
      }
    }
    std::shared_ptr<const Image> scribble_matte = scribbles_matte(ctx, in);
    if (scribble_matte) {
      // The scribbled object takes the next free object plane.
      if (in.objects.size() >= size_t(kMaxObjects))
        throw Error("ShadowCaster: Scribbles need a free object slot, but Objects already fills all " +
                        std::to_string(kMaxObjects),
                    StatusCode::BadInput);
      in.objects.push_back({scribble_matte->cview(), 0});
    }

    shadow::ShadowCasterOutputs out;
    for (const auto& [layer, dst] : layers) {
      if (layer == kShadowLayer) out.shadow = dst;
      else if (layer == kCharacterLayer) out.character = dst;
      else if (layer == kCompLayer) out.comp = dst;
      else throw Error("ShadowCaster: no output layer '" + layer + "'", StatusCode::BadParam);
    }
    Status s = shadow::render_shadow_caster(out, in, p, ctx.window, ctx.nthreads, ctx.aborted,
                                            projector_for(ctx, gpu_warned_));
    if (s.code() == StatusCode::Aborted) throw Error(s);
    if (!s) throw Error("ShadowCaster: " + s.message(), s.code());
    ctx.progress(1.0);
  }

 private:
  static ShadowCasterInputs bounds_inputs(const ActionContext& ctx) {
    ShadowCasterInputs in;
    in.character = bounds_only(ctx.inputs->region_of_definition(kSource, ctx.time));
    if (ctx.inputs->connected(kBackground))
      in.background = bounds_only(ctx.inputs->region_of_definition(kBackground, ctx.time));
    // The camera and the opacity's "top" follow the frame: the union of the
    // inputs' regions stands for the display window the host does not pass.
    // The camera frames the project when the host gives one (a character
    // cropped to its bounding box must not move it), else the inputs' union.
    in.display_window = ctx.project.empty() ? roi_union(in.character.bounds(), in.background.bounds()) : ctx.project;
    return in;
  }

  static void clear(ImageView dst, const Roi& window) {
    for (int y = window.y1; y < window.y2; ++y)
      std::memset(dst.pixel(window.x1, y), 0, size_t(window.width()) * size_t(dst.nchannels()) * sizeof(float));
  }

  // The scribbled object's matte, solved once per frame and plate: GrabCut
  // takes seconds, and hosts render each output layer (and tiles) apart.
  std::shared_ptr<const Image> scribbles_matte(const RenderContext& ctx, const ShadowCasterInputs& in) {
    if (!ctx.inputs->connected(kScribbles)) return nullptr;
    if (!in.background.valid())
      throw Error("ShadowCaster: Scribbles are drawn on the Background plate, which is not connected",
                  StatusCode::BadInput);
    auto strokes = ctx.inputs->fetch(kScribbles, ctx.time, ctx.inputs->region_of_definition(kScribbles, ctx.time));
    if (!strokes) return nullptr;
    const uint64_t key = hash_pixels(in.background, hash_pixels(strokes->view, uint64_t(ctx.params->boolean(kScribbleBound))));
    std::lock_guard<std::mutex> lock(matte_mutex_);
    if (matte_ && matte_key_ == key) return matte_;
    auto matte = std::make_shared<Image>(in.background.bounds(), 1);
    MatteOptions opt;
    opt.bound_by_strokes = ctx.params->boolean(kScribbleBound);
    if (Status s = matte_from_scribbles(matte->view(), in.background, strokes->view, opt); !s)
      throw Error("ShadowCaster: Scribbles: " + s.message(), StatusCode::BadInput);
    matte_ = matte;
    matte_key_ = key;
    return matte_;
  }

  std::atomic<bool> gpu_warned_{false};
  std::mutex matte_mutex_;
  std::shared_ptr<const Image> matte_;
  uint64_t matte_key_ = 0;
};

}  // namespace
}  // namespace celfx::shadow_caster

namespace celfx::ofx {
std::vector<EffectFactory> bundle_effects() {
  return {EffectFactory{shadow_caster::describe, [] { return std::make_unique<shadow_caster::ShadowCasterEffect>(); }}};
}
}  // namespace celfx::ofx
