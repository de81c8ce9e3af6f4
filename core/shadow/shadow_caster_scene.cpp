// SPDX-License-Identifier: Apache-2.0
// ShadowCaster's parameters turned into this frame's scene, opacity and
// regions (shadow_caster.h); the render itself is shadow_caster.cpp.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/shadow/geometry.h"
#include "core/shadow/image_lag.h"
#include "core/shadow/matte_blur.h"
#include "core/shadow/opacity.h"
#include "core/shadow/overhead.h"
#include "core/shadow/shadow_caster_plan.h"
#include "core/shadow/shadow_region.h"

namespace celfx::shadow {
namespace {

constexpr double kMaxSigma = 2000.0;
constexpr int kMaxOverheadLights = 64;
constexpr int kMaxLagRepetitions = 1000;

double centre_x(const Roi& r) { return 0.5 * (double(r.x1) + double(r.x2)); }

double light_origin_x(const ShadowCasterParams& p, const ShadowCasterInputs& in) {
  return p.light.origin_x ? *p.light.origin_x : centre_x(in.display_window);
}

double ground_level(const ShadowCasterParams& p, const ShadowCasterInputs& in) {
  if (!p.ground.auto_level) return p.ground.level;
  if (in.reference_ground_level) return *in.reference_ground_level;
  if (in.analysis.lowest_row) return double(*in.analysis.lowest_row);
  return double(in.display_window.y1);
}

// The support of the blur after the projection: the base blur combined with
// the largest contact-hardening blur.
int soften_support(const ShadowCasterParams& p) {
  double s = p.blur_sigma;
  if (p.softness.light_size > 0) s = std::sqrt(s * s + p.softness.max_sigma * p.softness.max_sigma);
  return matte_blur_support(s);
}

Status check(bool ok, const char* name, const std::string& rule) {
  if (ok) return Status::ok();
  return Status::bad_param(std::string("ShadowCaster: parameter ") + name + " " + rule);
}

}  // namespace

ShadowCasterParams params_at_render_scale(const ShadowCasterParams& p, double s) {
  ShadowCasterParams q = p;
  q.light.distance *= s;
  if (q.light.origin_x) *q.light.origin_x *= s;
  q.ground.level *= s;
  q.ground.lateral *= s;
  if (q.ground.pivot_x) *q.ground.pivot_x *= s;
  q.overhead.spread *= s;
  q.simplification_sigma *= s;
  q.blur_sigma *= s;
  q.softness.light_size *= s;
  q.softness.max_sigma *= s;
  q.lag.step *= s;
  q.range.start *= s;
  q.range.end *= s;
  for (double& d : q.object_depths) d *= s;
  return q;
}

Status validate(const ShadowCasterParams& p) {
  auto fin = [](double v) { return std::isfinite(v); };
  const std::string finite = "must be finite";
  const bool point = p.light.kind == LightKind::Point;
  const struct {
    bool ok;
    const char* name;
    std::string rule;
  } checks[] = {
      {fin(p.light.azimuth_deg), "light azimuth", finite},
      {fin(p.light.elevation_deg), "light elevation", finite},
      {fin(p.light.distance) && (point ? p.light.distance > 0 : p.light.distance >= 0), "light distance",
       point ? "must be finite and > 0 for a point light" : "must be finite and >= 0"},
      {!p.light.origin_x || fin(*p.light.origin_x), "light origin x", finite},
      {fin(p.ground.level), "ground level", finite},
      {fin(p.ground.lateral), "ground lateral", finite},
      {fin(p.ground.gradient_deg), "ground gradient", finite},
      {fin(p.ground.rotation_deg), "ground rotation", finite},
      {!p.ground.pivot_x || fin(*p.ground.pivot_x), "ground pivot x", finite},
      {fin(p.camera.fov_deg) && p.camera.fov_deg >= 0 && p.camera.fov_deg < 180, "camera fov", "must be in [0, 180)"},
      {fin(p.camera.elevation_deg), "camera elevation", finite},
      {fin(p.overhead.threshold_deg), "overhead threshold", finite},
      {p.overhead.count >= 0 && p.overhead.count <= kMaxOverheadLights, "overhead count", "must be in [0, 64]"},
      {fin(p.overhead.spread) && p.overhead.spread >= 0, "overhead spread", "must be finite and >= 0"},
      {p.opacity.initial >= 0 && p.opacity.initial <= 1, "opacity", "must be in [0, 1]"},
      {p.opacity.manual_distance >= 0 && p.opacity.manual_distance <= 1, "opacity distance", "must be in [0, 1]"},
      {fin(p.colour[0]) && fin(p.colour[1]) && fin(p.colour[2]), "shadow colour", finite},
      {p.simplification_sigma >= 0 && p.simplification_sigma <= kMaxSigma, "simplification", "must be in [0, 2000]"},
      {p.blur_sigma >= 0 && p.blur_sigma <= kMaxSigma, "blur", "must be in [0, 2000]"},
      {fin(p.softness.light_size) && p.softness.light_size >= 0, "light size", "must be finite and >= 0"},
      {p.softness.max_sigma >= 0 && p.softness.max_sigma <= kMaxSigma, "max softness", "must be in [0, 2000]"},
      {fin(p.lag.dir_x) && fin(p.lag.dir_y), "lag direction", finite},
      {fin(p.lag.step), "lag step", finite},
      {p.lag.repetitions >= 0 && p.lag.repetitions <= kMaxLagRepetitions, "lag repetitions", "must be in [0, 1000]"},
      {p.lag.fade >= 0 && p.lag.fade <= 1, "lag fade", "must be in [0, 1]"},
      {fin(p.range.start) && fin(p.range.end), "range", finite},
      {p.range.tip_fade >= 0 && p.range.tip_fade <= 1, "tip fade", "must be in [0, 1]"},
  };
  for (const auto& c : checks)
    if (!c.ok) return check(false, c.name, c.rule);
  for (double d : p.object_depths)
    if (!fin(d)) return check(false, "object depth", finite);
  return Status::ok();
}

Scene shadow_caster_scene(const ShadowCasterParams& p, const ShadowCasterInputs& in) {
  Scene s;
  s.camera = camera_for_display(p.camera.fov_deg, p.camera.elevation_deg, in.display_window);
  const double origin = light_origin_x(p, in);
  s.ground.level = ground_level(p, in);
  s.ground.lateral = p.ground.lateral;
  s.ground.gradient_deg = p.ground.gradient_deg;
  s.ground.rotation_deg = p.ground.rotation_deg;
  s.ground.pivot_x = p.ground.pivot_x ? *p.ground.pivot_x : origin;

  const double az = radians(p.light.azimuth_deg), el = radians(p.light.elevation_deg);
  const Vec3 towards{std::cos(el) * std::sin(az), std::sin(el), -std::cos(el) * std::cos(az)};
  Light light;
  light.kind = p.light.kind;
  if (light.kind == LightKind::Point) {
    light.position = Vec3{origin, s.ground.level, 0} + p.light.distance * towards;
  } else {
    light.position = (-1.0) * towards;
    light.distance = p.light.distance;
  }
  if (in.analysis.median) {
    const Vec3 anchor{in.analysis.median->x, in.analysis.median->y, 0};
    s.lights = overhead_virtual_lights(light, anchor, p.overhead.count, p.overhead.spread, p.overhead.threshold_deg,
                                       s.ground.level, double(in.analysis.bounds.y2));
  } else {
    s.lights = {light};
  }
  for (size_t i = 0; i < in.objects.size(); ++i) {
    ObjectPlane o;
    o.matte = in.objects[i].matte;
    o.channel = in.objects[i].channel;
    o.depth = i < p.object_depths.size() ? p.object_depths[i] : 0.0;
    s.objects.push_back(o);
  }
  return s;
}

double shadow_caster_opacity(const ShadowCasterParams& p, const ShadowCasterInputs& in) {
  const double iv = std::clamp(p.opacity.initial, 0.0, 1.0);
  if (!p.opacity.auto_distance) return iv * (1.0 - std::clamp(p.opacity.manual_distance, 0.0, 1.0));
  if (!in.analysis.lowest_row) return iv;
  return distance_opacity(iv, double(*in.analysis.lowest_row), ground_level(p, in), double(in.display_window.y2));
}

namespace detail {

FramePlan plan_frame(const ShadowCasterParams& p, const ShadowCasterInputs& in) {
  FramePlan f;
  f.scene = shadow_caster_scene(p, in);
  f.opacity = shadow_caster_opacity(p, in);
  f.simplify_support = matte_blur_support(p.simplification_sigma);
  f.soften_support = soften_support(p);
  f.alpha = roi_intersection(in.analysis.bounds, in.character.bounds());
  if (f.alpha.empty() || !(f.opacity > 0)) return f;
  f.simplified = f.alpha.expanded(f.simplify_support);
  f.projected = shadow_region(f.scene, f.simplified, in.display_window);
  if (f.projected.empty()) return f;
  f.softened = f.projected.expanded(f.soften_support);
  f.extent = image_lag_extent(f.softened, p.lag.dir_x, p.lag.dir_y, p.lag.step, p.lag.repetitions);
  return f;
}

WindowPlan plan_window(const FramePlan& f, const ShadowCasterParams& p, const Roi& window) {
  WindowPlan w;
  w.matte = roi_intersection(window, f.extent);
  if (w.matte.empty()) return w;
  w.softened = roi_intersection(
      image_lag_source_region(w.matte, p.lag.dir_x, p.lag.dir_y, p.lag.step, p.lag.repetitions), f.softened);
  if (w.softened.empty()) return w;
  // A blur whose sums run from the region's start gives a tile the whole
  // frame's bits only when it starts where the whole frame's does.
  const bool soften_from_start =
      (p.softness.light_size > 0 && p.softness.max_sigma > 0) || matte_blur_runs_from_start(p.blur_sigma);
  w.blur = f.soften_support > 0 && soften_from_start ? started_by(w.softened, f.projected) : w.softened;
  w.projected = roi_intersection(w.blur.expanded(f.soften_support), f.projected);
  if (w.projected.empty()) return w;
  w.caster = caster_region_needed(f.scene, w.projected, f.simplified);
  w.simplify = f.simplify_support > 0 && matte_blur_runs_from_start(p.simplification_sigma)
                   ? started_by(w.caster, f.alpha)
                   : w.caster;
  return w;
}

}  // namespace detail

Roi shadow_caster_region_of_definition(const ShadowCasterParams& p, const ShadowCasterInputs& in) {
  const detail::FramePlan f = detail::plan_frame(p, in);
  return roi_union(roi_union(in.character.bounds(), in.background.bounds()), f.extent);
}

namespace {

// The ground levels a region bound covers, as closed intervals.
std::vector<std::pair<double, double>> level_ranges(const ShadowCasterParams& p, const ShadowCasterInputs& in,
                                                    const std::optional<Roi>& reference_bounds) {
  if (!p.ground.auto_level) return {{p.ground.level, p.ground.level}};
  if (reference_bounds && !reference_bounds->empty())
    return {{double(reference_bounds->y1), double(reference_bounds->y2 - 1)}};
  const Roi& c = in.character.bounds();
  // This frame's lowest opaque row, or none (the display's bottom).
  return {{double(c.y1), double(c.y2 - 1)}, {double(in.display_window.y1), double(in.display_window.y1)}};
}

}  // namespace

Roi shadow_caster_region_bound(const ShadowCasterParams& p, const ShadowCasterInputs& in,
                               const std::optional<Roi>& reference_bounds) {
  const Roi inputs = roi_union(in.character.bounds(), in.background.bounds());
  const Roi character = in.character.bounds();
  if (character.empty() || in.display_window.empty()) return inputs;
  const int simplify_support = matte_blur_support(p.simplification_sigma);
  const Roi caster = character.expanded(simplify_support);
  Roi shadow;
  for (const auto& [lowest, highest] : level_ranges(p, in, reference_bounds)) {
    ShadowCasterParams at = p;
    at.ground.auto_level = false;
    at.ground.level = lowest;
    ShadowCasterInputs bare;
    bare.display_window = in.display_window;
    bare.objects = in.objects;
    Scene scene = shadow_caster_scene(at, bare);  // the light itself: no median, no overhead
    SceneMotion motion;
    motion.level_range = highest - lowest;
    shadow = roi_union(shadow, shadow_region_bound(scene, motion, caster, in.display_window));
    const Light& light = scene.lights.front();
    if (p.overhead.count > 0 && may_be_overhead(light, motion.level_range, character, p.overhead.threshold_deg)) {
      // Virtual lights around the leftmost median point, moved right across
      // the character (threshold 180: whatever the anchor's height), at
      // their lowest (the character's top on the lowest ground), raised up
      // to the highest top above the highest ground.
      const Vec3 anchor{double(character.x1), double(character.y1), 0};
      scene.lights =
          overhead_virtual_lights(light, anchor, p.overhead.count, p.overhead.spread, 180.0, lowest, lowest);
      motion.anchor_range = double(character.width());
      motion.follows_anchor.assign(scene.lights.size(), true);
      motion.anchor_lift_range = std::max(highest, double(character.y2)) - lowest;
      shadow = roi_union(shadow, shadow_region_bound(scene, motion, caster, in.display_window));
    }
  }
  if (shadow.empty()) return inputs;
  const Roi extent =
      image_lag_extent(shadow.expanded(soften_support(p)), p.lag.dir_x, p.lag.dir_y, p.lag.step, p.lag.repetitions);
  return roi_union(inputs, extent);
}

ShadowCasterRegionsOfInterest shadow_caster_regions_of_interest(const ShadowCasterParams& p,
                                                                const ShadowCasterInputs& in, const Roi& window) {
  (void)p;
  ShadowCasterRegionsOfInterest r;
  r.character = in.character.bounds();
  r.caster = in.character.bounds();
  r.background = window;
  // Which object pixels the projection reads depends on the frame's ground
  // level and overhead lights, so on an analysis region actions cannot make;
  // it reads them only where the shadow can be, within shadow_region's limit.
  r.objects = shadow_region_limit(in.display_window);
  if (!in.objects.empty()) {
    Roi mattes;
    for (const ObjectMatte& o : in.objects) mattes = roi_union(mattes, o.matte.bounds());
    r.objects = roi_intersection(r.objects, mattes);
  }
  return r;
}

}  // namespace celfx::shadow
