// SPDX-License-Identifier: Apache-2.0
#pragma once
// Internal to shadow_caster*.cpp: the frame's scene and the regions every
// stage works over, shared by the render and by the region of definition
// and of interest, so they agree.

#include "core/shadow/shadow_caster.h"

namespace celfx::shadow::detail {

struct FramePlan {
  Scene scene;
  double opacity = 0;
  int simplify_support = 0;  ///< matte_blur_support of the simplification
  int soften_support = 0;    ///< support of the blur after projection (base and contact)
  Roi alpha;      ///< non-zero region of the raw alpha (the analysis' bounds)
  Roi simplified; ///< non-zero region of the simplified alpha
  Roi projected;  ///< where the projected matte can be non-zero (shadow_region)
  Roi softened;   ///< the same after the blur
  Roi extent;     ///< the same after the lag: the shadow's region of definition
};

/// Empty regions when nothing casts (no alpha, no lit light, opacity 0).
FramePlan plan_frame(const ShadowCasterParams& p, const ShadowCasterInputs& in);

/// Regions of one render of `window`.
struct WindowPlan {
  Roi matte;      ///< the final matte needed (window within the extent)
  Roi softened;   ///< the softened matte the lag reads
  /// The blur's roi: `softened`, started at or before `projected`'s start
  /// where the blur runs from its start (matte_blur_runs_from_start, contact
  /// hardening), so that tiles get the whole frame's bits.
  Roi blur;
  Roi projected;  ///< the projection's roi
  Roi caster;     ///< the simplified alpha it reads
  /// The simplification's roi: `caster`, started at or before the alpha's
  /// start where that blur runs from its start.
  Roi simplify;
};
WindowPlan plan_window(const FramePlan& f, const ShadowCasterParams& p, const Roi& window);

/// r with its start moved back to `start`'s where that is earlier.
inline Roi started_by(const Roi& r, const Roi& start) {
  if (r.empty() || start.empty()) return r;
  return Roi(std::min(r.x1, start.x1), std::min(r.y1, start.y1), r.x2, r.y2);
}

}  // namespace celfx::shadow::detail
