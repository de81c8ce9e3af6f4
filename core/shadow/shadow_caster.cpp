// SPDX-License-Identifier: Apache-2.0
// render_shadow_caster: the stages of shadow_caster.h over the regions of
// shadow_caster_plan.h, then one pass writing the three layers.
#include "core/shadow/shadow_caster.h"

#include <algorithm>
#include <string>

#include "core/algo/parallel.h"
#include "core/shadow/bilinear.h"
#include "core/shadow/contact_hardening.h"
#include "core/shadow/distance_fade.h"
#include "core/shadow/image_lag.h"
#include "core/shadow/layers.h"
#include "core/shadow/matte_blur.h"
#include "core/shadow/scratch.h"
#include "core/shadow/shadow_caster_plan.h"
#include "core/shadow/shadow_on_plane.h"

namespace celfx::shadow {
namespace {

// Rows per block between polls of `aborted`.
constexpr int kRowBlock = 256;

class Stopper {
 public:
  explicit Stopper(const std::function<bool()>& aborted) : aborted_(aborted) {}
  bool stop() const { return aborted_ && aborted_(); }

  /// Runs fn(block) over `roi` in blocks of rows, polling between them.
  template <class F>
  Status blocks(const Roi& roi, F&& fn) const {
    for (int y = roi.y1; y < roi.y2; y += kRowBlock) {
      if (stop()) return Status::aborted();
      Status s = fn(Roi(roi.x1, y, roi.x2, std::min(roi.y2, y + kRowBlock)));
      if (!s) return s;
    }
    return stop() ? Status::aborted() : Status::ok();
  }

 private:
  const std::function<bool()>& aborted_;
};

Status check_inputs(const ShadowCasterOutputs& dst, const ShadowCasterInputs& in, const Roi& window) {
  if (!in.character.valid()) return Status::bad_input("ShadowCaster: the Character (Source) image is missing");
  if (in.character.nchannels() != 4)
    return Status::bad_input("ShadowCaster: the Character image has " + std::to_string(in.character.nchannels()) +
                             " channels, RGBA (4) expected");
  if (in.background.valid() && in.background.nchannels() != 4)
    return Status::bad_input("ShadowCaster: the Background image has " +
                             std::to_string(in.background.nchannels()) + " channels, RGBA (4) expected");
  for (size_t i = 0; i < in.objects.size(); ++i) {
    const ObjectMatte& o = in.objects[i];
    if (o.matte.valid() && (o.channel < 0 || o.channel >= o.matte.nchannels()))
      return Status::bad_input("ShadowCaster: object " + std::to_string(i) + " has no channel " +
                               std::to_string(o.channel));
  }
  if (in.display_window.empty()) return Status::bad_input("ShadowCaster: empty display window");
  if (window.empty()) return Status::bad_input("ShadowCaster: empty render window");
  const std::pair<const ImageView*, const char*> outs[] = {
      {&dst.shadow, "shadow"}, {&dst.character, "character"}, {&dst.comp, "comp"}};
  for (const auto& [v, name] : outs) {
    if (!v->valid()) continue;
    if (v->nchannels() != 4)
      return Status::bad_input(std::string("ShadowCaster: the ") + name + " output must be RGBA");
    if (!v->bounds().contains(window))
      return Status::bad_input(std::string("ShadowCaster: the ") + name + " output does not hold the window");
  }
  return Status::ok();
}

// The alpha channel of the character over `r`, cleaned (shadow.h).
detail::ScratchImage extract_alpha(ConstImageView character, const Roi& r, int nthreads) {
  detail::ScratchImage a(r, 1);
  const ImageView av = a.view();
  parallel_for(r.y1, r.y2, nthreads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      const float* s = character.pixel(r.x1, y) + 3;
      float* d = av.pixel(r.x1, y);
      for (int x = 0; x < r.width(); ++x, s += 4) d[x] = clean_unit(*s);
    }
  });
  return a;
}

}  // namespace

Status render_shadow_caster(ShadowCasterOutputs& dst, const ShadowCasterInputs& in, const ShadowCasterParams& p,
                            const Roi& window, int nthreads, const std::function<bool()>& aborted,
                            const ShadowProjector& projector) {
  Status s = check_inputs(dst, in, window);
  if (!s) return s;
  s = validate(p);
  if (!s) return s;
  const Stopper stopper(aborted);
  if (stopper.stop()) return Status::aborted();

  const detail::FramePlan f = detail::plan_frame(p, in);
  const detail::WindowPlan w = detail::plan_window(f, p, window);
  // Intermediate mattes, one channel each (distances two), each given back
  // as soon as the next stage has read it, so at most these are held at
  // once: the caster and the projected matte (and distances); the matte
  // (and distances), the softened matte and the blur's own buffer (about
  // the blur's region); the softened and the lagged matte. Over a window
  // the shadow covers, that is at most five single-channel windows (1.25
  // RGBA frames), beside the outputs.
  detail::ScratchImage matte, distances, softened, lagged;
  ConstImageView final_matte;
  if (!w.projected.empty() && !w.caster.empty()) {
    // 1. The caster: the character's alpha, simplified (eq. 4.4).
    detail::ScratchImage simplified;
    ConstImageView caster = in.character;
    if (f.simplify_support > 0 && !w.simplify.empty()) {
      const Roi raw_roi = roi_intersection(w.simplify.expanded(f.simplify_support), f.alpha);
      const detail::ScratchImage raw = extract_alpha(in.character, raw_roi, nthreads);
      if (stopper.stop()) return Status::aborted();
      simplified = detail::ScratchImage(w.simplify, 1);
      s = matte_blur(simplified.view(), raw.cview(), p.simplification_sigma, w.simplify, nthreads);
      if (!s) return s;
      caster = simplified.cview();
    }
    // 2. The projection (§4.2.22), with distances where later stages need them.
    const bool contact = p.softness.light_size > 0 && p.softness.max_sigma > 0;
    const bool fade = p.range.tip_fade > 0;
    matte = detail::ScratchImage(w.projected, 1);
    if (contact || fade) distances = detail::ScratchImage(w.projected, 2);
    if (projector) {
      s = projector(matte.view(), caster, f.scene, w.projected);
      if (!s) return s;
      if (!distances.empty()) {
        // Only the distances are wanted from the CPU; its matte is dropped.
        detail::ScratchImage cpu_matte(w.projected, 1);
        s = stopper.blocks(w.projected, [&](const Roi& b) {
          return shadow_on_plane(cpu_matte.view(), distances.view(), caster, f.scene, b, nthreads);
        });
      }
    } else {
      s = stopper.blocks(w.projected, [&](const Roi& b) {
        return distances.empty() ? shadow_on_plane(matte.view(), caster, f.scene, b, nthreads)
                                 : shadow_on_plane(matte.view(), distances.view(), caster, f.scene, b, nthreads);
      });
    }
    if (!s) return s;
    simplified.reset();  // the caster is read by the projection only
    // 3. Fade along the shadow.
    if (fade) {
      s = distance_fade(matte.view(), matte.cview(), distances.cview(), 0, p.range.start, p.range.end,
                        p.range.tip_fade, w.projected, nthreads);
      if (!s) return s;
    }
    // 4. Softening: the blur of eq. 4.4 and contact hardening.
    final_matte = matte.cview();
    if (contact || p.blur_sigma > 0) {
      if (stopper.stop()) return Status::aborted();
      softened = detail::ScratchImage(w.blur, 1);
      s = contact ? contact_hardening_blur(softened.view(), matte.cview(), distances.cview(), 1,
                                           p.softness.light_size, p.blur_sigma, p.softness.max_sigma, w.blur,
                                           nthreads)
                  : matte_blur(softened.view(), matte.cview(), p.blur_sigma, w.blur, nthreads);
      if (!s) return s;
      final_matte = softened.cview();
      matte.reset();
      distances.reset();
    }
    // 5. Image lag (eq. 4.6).
    if (p.lag.step != 0 && p.lag.repetitions > 0) {
      lagged = detail::ScratchImage(w.matte, 1);
      const ConstImageView src = final_matte;
      s = stopper.blocks(w.matte, [&](const Roi& b) {
        return image_lag(lagged.view(), src, p.lag.dir_x, p.lag.dir_y, p.lag.step, p.lag.repetitions, p.lag.fade, b,
                         nthreads);
      });
      if (!s) return s;
      final_matte = lagged.cview();
      matte.reset();
      softened.reset();
    }
  }
  // 6. The layers, with the opacity of eq. 4.3.
  const float opacity = float(f.opacity);
  return stopper.blocks(window, [&](const Roi& b) {
    parallel_for(b.y1, b.y2, nthreads,
                 [&](int y0, int y1) {
      detail::write_layers(dst, in.character, in.background, final_matte, opacity, p.colour, window, y0, y1);
    });
    return Status::ok();
  });
}

}  // namespace celfx::shadow
