// SPDX-License-Identifier: Apache-2.0
// Blur: Gaussian blur of a layer that honours render scale and regions of
// interest. The algorithm is core/algo/blur.h; this file is the node's schema
// and glue only.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/algo/blur.h"
#include "core/effect/effect.h"
#include "ofx_support/plugin/bundle.h"

namespace celfx {
namespace {

constexpr const char* kSize = "size";
constexpr const char* kChannels = "channels";
constexpr const char* kSource = "Source";
// The output layer: added beside the input's layers, so a chain keeps both.
constexpr const char* kBlurLayer = "blur";

enum ChannelsChoice { kAllChannels = 0, kAlphaOnly = 1 };

EffectDesc describe_blur() {
  EffectDesc d;
  d.id = "org.celfx.Blur";
  d.label = "Blur";
  d.group = "celfx";
  d.help =
      "Gaussian blur of the input layer. Size is the standard deviation in pixels at full "
      "resolution; the cost does not grow with it (extended box cascade). Premultiplied input is "
      "assumed: pixels outside the input read as transparent black.";
  d.clips.push_back({kSource, "Image", "The layer to blur.", false, {Components::RGBA}});
  d.params.push_back(ParamDesc::real2d(kSize, "Size", 4.0, 4.0)
                         .range(0.0, 2000.0)
                         .display(0.0, 100.0)
                         .spatial(Spatial::Size)
                         .with_hint("Standard deviation of the Gaussian along x and y, in pixels."));
  d.params.push_back(ParamDesc::choice(kChannels, "Channels", {"RGBA", "Alpha only"}, kAllChannels)
                         .with_hint("Blur every channel, or the alpha alone (colour passes through)."));
  d.outputs.push_back({kBlurLayer, {"R", "G", "B", "A"}, "Blurred image"});
  return d;
}

class BlurEffect final : public Effect {
 public:
  Roi region_of_definition(const ActionContext& ctx) const override {
    const Roi src = ctx.inputs->region_of_definition(kSource, ctx.time);
    if (src.empty()) return src;
    return grown_by_support(src, ctx);
  }

  void regions_of_interest(const ActionContext& ctx, const Roi& window, RoiMap& rois) const override {
    rois[kSource] = grown_by_support(window, ctx);
  }

  std::optional<std::pair<std::string, double>> identity(const ActionContext& ctx, const Roi&,
                                                         const std::string&) const override {
    if (ctx.params->real(kSize, 0) <= 0 && ctx.params->real(kSize, 1) <= 0)
      return std::make_pair(std::string(kSource), ctx.time);
    return std::nullopt;
  }

  void render(const RenderContext& ctx, const std::string& /*layer*/, ImageView dst) override {
    const float sx = float(ctx.params->real(kSize, 0)), sy = float(ctx.params->real(kSize, 1));
    auto src = ctx.inputs->fetch(kSource, ctx.time, grown_by_support(ctx.window, ctx));
    if (!src) throw Error("Blur: no Source image at frame " + std::to_string(ctx.time), StatusCode::BadInput);
    if (ctx.aborted()) throw Error("aborted", StatusCode::Aborted);
    throw_if_failed(gaussian_blur(dst, src->view, sx, sy, ctx.window, ctx.nthreads));
    if (ctx.params->choice(kChannels) == kAlphaOnly) {
      // Colour passes through unchanged; only the matte is softened.
      for (int y = ctx.window.y1; y < ctx.window.y2; ++y)
        for (int x = ctx.window.x1; x < ctx.window.x2; ++x) {
          const float* s = src->view.pixel_checked(x, y);
          float* d = dst.pixel(x, y);
          for (int c = 0; c < 3; ++c) d[c] = s ? s[c] : 0.0f;
        }
    }
    ctx.progress(1.0);
  }

 private:
  // `r` grown by how far the blur reads along each axis: the region of
  // definition of a source, the region of interest of a window.
  static Roi grown_by_support(const Roi& r, const ActionContext& ctx) {
    const int sx = gaussian_blur_support(float(ctx.params->real(kSize, 0)));
    const int sy = gaussian_blur_support(float(ctx.params->real(kSize, 1)));
    return Roi(r.x1 - sx, r.y1 - sy, r.x2 + sx, r.y2 + sy);
  }
};

}  // namespace

namespace ofx {
std::vector<EffectFactory> bundle_effects() {
  return {EffectFactory{describe_blur, [] { return std::make_unique<BlurEffect>(); }}};
}
}  // namespace ofx

}  // namespace celfx
