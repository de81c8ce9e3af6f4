// SPDX-License-Identifier: Apache-2.0
// AutoShade glue: fetches the clips, solves the geometry once per frame
// (core/autoshade, or the Normals clip), and shades it (core/toon). No
// shading or geometry algorithm lives here.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/algo/parallel.h"
#include "core/algo/parallel_hash.h"
#include "core/toon/toon.h"
#include "plugins/AutoShade/geometry.h"
#include "plugins/AutoShade/schema.h"

namespace celfx::autoshade_node {
namespace {

toon::ShadeParams checked_params(const ParamValues& v) {
  toon::ShadeParams p = shade_params(v);
  if (Status s = toon::validate(p); !s) throw Error("AutoShade: " + s.message(), StatusCode::BadParam);
  return p;
}

std::string dims(const Roi& r) {
  return std::to_string(r.width()) + "x" + std::to_string(r.height()) + " at (" + std::to_string(r.x1) + ", " +
         std::to_string(r.y1) + ")";
}

void clear(ImageView dst, const Roi& window) {
  for (int y = window.y1; y < window.y2; ++y)
    std::memset(dst.pixel(window.x1, y), 0, size_t(window.width()) * size_t(dst.nchannels()) * sizeof(float));
}

// Channel 0..n-1 of `src` over `window` into dst (0 where src has none).
void copy_channels(ImageView dst, ConstImageView src, const Roi& window, int nthreads) {
  parallel_for(window.y1, window.y2, nthreads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y)
      for (int x = window.x1; x < window.x2; ++x) {
        float* d = dst.pixel(x, y);
        const float* s = src.pixel_checked(x, y);
        for (int c = 0; c < dst.nchannels(); ++c) d[c] = (s && c < src.nchannels()) ? s[c] : 0.0f;
      }
  });
}

class AutoShadeEffect final : public Effect {
 public:
  // The output covers the Flats (the default); every clip is read whole,
  // because the solve needs the whole frame.
  void regions_of_interest(const ActionContext& ctx, const Roi& /*window*/, RoiMap& rois) const override {
    for (auto& [clip, roi] : rois) roi = ctx.inputs->region_of_definition(clip, ctx.time);
  }

  void render(const RenderContext& ctx, const std::string& layer, ImageView dst) override {
    render_layers(ctx, {{layer, dst}});
  }

  // Every layer of a frame in one go: the clips are fetched, hashed and the
  // geometry looked up once, and the shaded result and both mattes come
  // from one toon_shade pass (celfx and multi-plane hosts ask for all
  // layers at once; a host rendering one layer per call gets the same
  // pixels).
  void render_layers(const RenderContext& ctx, const std::vector<std::pair<std::string, ImageView>>& layers) override {
    const toon::ShadeParams p = checked_params(*ctx.params);
    const Roi rod = ctx.inputs->region_of_definition(kSource, ctx.time);
    std::optional<InputImage> flats = rod.empty() ? std::nullopt : ctx.inputs->fetch(kSource, ctx.time, rod);
    if (!flats) {
      for (const auto& [layer, dst] : layers) clear(dst, ctx.window);
      return;
    }
    if (flats->view.nchannels() != 4) throw Error("AutoShade: the Flats (Source) clip must be RGBA", StatusCode::BadInput);
    // Hosts may hand over more than was asked: every image is seen over the
    // Flats' region, and must cover it.
    auto whole = [&](const char* clip, InputImage& img) {
      img.view = img.view.cropped(rod);
      if (img.view.bounds() != rod)
        throw Error(std::string("AutoShade: the host gave the ") + clip + " clip over " + dims(img.view.bounds()) +
                        ", not the whole frame " + dims(rod),
                    StatusCode::BadInput);
    };
    whole("Flats (Source)", *flats);

    // Clips other than Ramp are registered with the Flats (checked on their
    // regions of definition, before any fetch).
    auto fetch_whole = [&](const char* clip, bool registered) -> std::optional<InputImage> {
      if (!ctx.inputs->connected(clip)) return std::nullopt;
      const Roi r = ctx.inputs->region_of_definition(clip, ctx.time);
      if (r.empty()) return std::nullopt;
      if (registered && r != rod)
        throw Error(std::string("AutoShade: the ") + clip + " clip (" + dims(r) + ") must be registered with Flats (" +
                        dims(rod) + "): same size and place",
                    StatusCode::BadInput);
      auto img = ctx.inputs->fetch(clip, ctx.time, r);
      if (img && img->view.nchannels() != 4)
        throw Error(std::string("AutoShade: the ") + clip + " clip must be RGBA", StatusCode::BadInput);
      if (img && registered) whole(clip, *img);
      return img;
    };
    GeometryInputs gin;
    gin.flats = flats->view;
    std::optional<InputImage> lines = fetch_whole(kLines, true), guides = fetch_whole(kGuides, true),
                              hair = fetch_whole(kHair, true), normals = fetch_whole(kNormals, true),
                              ramp = fetch_whole(kRamp, false);
    if (lines) gin.lines = lines->view;
    if (guides) gin.guides = guides->view;
    if (hair) gin.hair = hair->view;
    if (normals) gin.normals = normals->view;
    if (!lines && !normals)
      throw Error("AutoShade: connect the Lines clip (line art registered with Flats), or a Normals clip to relight",
                  StatusCode::BadInput);
    const GeometryParams gp = geometry_params(*ctx.params);

    std::shared_ptr<const Geometry> geo = geometry(ctx, gin, gp);
    const Roi& w = ctx.window;
    toon::ShadeOutputs out;
    for (const auto& [layer, dst] : layers) {
      if (layer == kNormalsLayer) copy_channels(dst, geo->normals.cview(), w, ctx.nthreads);
      else if (layer == kHeightLayer) copy_channels(dst, geo->height.cview(), w, ctx.nthreads);
      else if (layer == kVectorsLayer) copy_channels(dst, geo->vectors.cview(), w, ctx.nthreads);
      else if (layer == kShadeLayer) out.shade = dst;
      else if (layer == kHighlightLayer) out.highlight = dst;
      else out.shaded = dst;
    }
    if (out.shaded.valid() || out.shade.valid() || out.highlight.valid()) {
      toon::ShadeInputs in;
      in.normals = geo->normals.cview();
      in.height = geo->height.cview();
      in.flats = gin.flats;
      if (ramp) in.ramp = ramp->view;
      in.lines = geo->lines.cview();
      Status s = toon::toon_shade(out, in, p, w, ctx.nthreads, ctx.aborted);
      if (s.code() == StatusCode::Aborted) throw Error(s);
      if (!s) throw Error("AutoShade: " + s.message(), s.code());
    }
    ctx.progress(1.0);
  }

 private:
  // The frame's geometry, solved once for every layer and tile of a frame:
  // keyed by the inputs' pixels and the geometry parameters.
  std::shared_ptr<const Geometry> geometry(const RenderContext& ctx, const GeometryInputs& in,
                                           const GeometryParams& gp) {
    uint64_t key = kFnvOffset;
    for (ConstImageView v : {in.flats, in.lines, in.guides, in.hair, in.normals}) key = hash_pixels(v, key, ctx.nthreads);
    for (double d : geometry_params_key(gp)) key = hash_double(d, key);
    std::lock_guard<std::mutex> lock(mutex_);
    if (geometry_ && key_ == key) return geometry_;
    auto g = std::make_shared<Geometry>();
    Status s = solve_geometry(*g, in, gp, ctx.nthreads, ctx.aborted);
    if (s.code() == StatusCode::Aborted) throw Error(s);
    if (!s) throw Error("AutoShade: " + s.message(), s.code());
    geometry_ = std::move(g);
    key_ = key;
    return geometry_;
  }

  std::mutex mutex_;
  std::shared_ptr<const Geometry> geometry_;
  uint64_t key_ = 0;
};

}  // namespace

std::unique_ptr<Effect> make_effect() { return std::make_unique<AutoShadeEffect>(); }

}  // namespace celfx::autoshade_node
