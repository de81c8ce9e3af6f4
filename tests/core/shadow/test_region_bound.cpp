// SPDX-License-Identifier: Apache-2.0
// shadow_caster_region_bound (bounds only) holds the exact region of
// definition and every shadow pixel of any frame its bounds allow, and
// shadow_caster_regions_of_interest holds what the render reads: property
// tests over random scenes and random alphas (point and directional lights,
// overhead lights, pinhole and orthographic cameras, tilted and rotated
// grounds, object planes, reference levels, blurs and lag).
#include <gtest/gtest.h>

#include <random>

#include "core/shadow/alpha_analysis.h"
#include "core/shadow/image_lag.h"
#include "core/shadow/matte_blur.h"
#include "core/shadow/shadow_caster.h"
#include "core/shadow/shadow_region.h"
#include "shadow_test_util.h"

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

namespace {

struct RandomFrame {
  Roi display;
  Image character, background;
  std::vector<Image> mattes;
  ShadowCasterInputs in;  // bounds, objects; the analysis is filled by the caller
  ShadowCasterParams p;
  std::optional<Roi> reference;  // the reference frame's bounds, when auto level uses one
  std::optional<double> reference_level;
};

// Random boxes of random alpha (some below the opaque threshold) inside `b`.
Image random_alpha(std::mt19937& rng, const Roi& b) {
  std::uniform_int_distribution<int> xs(b.x1, b.x2 - 1), ys(b.y1, b.y2 - 1), n(0, 4);
  std::uniform_real_distribution<float> a(0.05f, 1.0f);
  Image img(b, 4);
  const int boxes = n(rng);
  for (int k = 0; k < boxes; ++k) {
    const int x1 = xs(rng), y1 = ys(rng);
    const int x2 = std::min(b.x2, x1 + 1 + n(rng) * 6), y2 = std::min(b.y2, y1 + 1 + n(rng) * 9);
    const float v = a(rng);
    for (int y = y1; y < y2; ++y)
      for (int x = x1; x < x2; ++x) {
        float* px = img.pixel(x, y);
        px[3] = std::max(px[3], v);
        px[0] = px[1] = px[2] = 0.5f * px[3];
      }
  }
  return img;
}

RandomFrame random_frame(std::mt19937& rng, int i) {
  std::uniform_real_distribution<double> u(0, 1);
  auto in_range = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  RandomFrame f;
  const int ox = int(in_range(-20, 20)), oy = int(in_range(-20, 20));
  f.display = Roi(ox, oy, ox + int(in_range(60, 110)), oy + int(in_range(45, 80)));
  const int w = f.display.width(), h = f.display.height();
  const int cx1 = f.display.x1 + int(in_range(-0.2, 0.7) * w), cy1 = f.display.y1 + int(in_range(-0.1, 0.6) * h);
  const Roi cb(cx1, cy1, cx1 + 4 + int(in_range(0, 0.4) * w), cy1 + 4 + int(in_range(0, 0.5) * h));
  f.character = random_alpha(rng, cb);
  f.in.character = f.character.cview();
  f.in.display_window = f.display;
  if (i % 3 == 0) {
    f.background = Image(f.display.expanded(int(in_range(-5, 10))), 4);
    f.in.background = f.background.cview();
  }
  const int nobjects = i % 4 == 0 ? 1 + i % 2 : 0;
  for (int k = 0; k < nobjects; ++k) {
    const int x1 = f.display.x1 + int(in_range(-0.3, 0.8) * w), y1 = f.display.y1 + int(in_range(-0.3, 0.6) * h);
    const Roi mb(x1, y1, x1 + 8 + int(in_range(0, 0.8) * w), y1 + 8 + int(in_range(0, 0.8) * h));
    f.mattes.push_back(box_alpha(mb, mb.expanded(-int(in_range(0, 3)))));
  }
  for (const Image& m : f.mattes) f.in.objects.push_back({m.cview(), 0});

  ShadowCasterParams& p = f.p;
  p.light.kind = i % 3 == 1 ? LightKind::Directional : LightKind::Point;
  p.light.azimuth_deg = in_range(-180, 180);
  p.light.elevation_deg = i % 4 == 1 ? in_range(80, 90) : in_range(-5, 90);
  p.light.distance = in_range(60, 2000);
  if (i % 5 == 0) p.light.origin_x = in_range(f.display.x1, f.display.x2);
  p.ground.auto_level = i % 5 != 2;
  p.ground.level = in_range(f.display.y1 - 10, f.display.y2);
  p.ground.lateral = i % 2 ? in_range(-15, 15) : 0;
  p.ground.gradient_deg = i % 4 == 3 ? in_range(-60, 60) : 0;
  p.ground.rotation_deg = i % 7 == 4 ? in_range(-180, 180) : 0;
  p.camera.fov_deg = i % 3 == 2 ? 0 : in_range(10, 70);
  p.camera.elevation_deg = in_range(5, 60);
  p.overhead.count = int(in_range(0, 6.99));
  p.overhead.spread = in_range(0, 120);
  p.overhead.threshold_deg = in_range(0, 30);
  p.simplification_sigma = i % 3 == 0 ? in_range(0, 2) : 0;
  p.blur_sigma = i % 2 ? in_range(0, 3) : 0;
  if (i % 6 == 5) p.lag = {in_range(-1, 1), in_range(-1, 1), in_range(0.5, 3), int(in_range(1, 4)), 0.7};
  for (int k = 0; k < nobjects; ++k) p.object_depths.push_back(in_range(-80, 200));

  if (p.ground.auto_level && i % 2 == 0) {
    const int ry1 = f.display.y1 + int(in_range(-0.1, 0.5) * h);
    f.reference = Roi(f.display.x1, ry1, f.display.x2, ry1 + 1 + int(in_range(0, 0.3) * h));
    f.reference_level = std::floor(in_range(f.reference->y1, f.reference->y2 - 1e-9));
  }
  return f;
}

// shadow_region's limit (the display scaled by 2 about its centre), grown
// by the blurs and swept by the lag: where a shadow can be at most.
Roi largest_extent(const RandomFrame& f) {
  const Roi& d = f.display;
  const double cx = 0.5 * (d.x1 + d.x2), cy = 0.5 * (d.y1 + d.y2);
  const Roi limit(int(std::floor(cx - d.width())), int(std::floor(cy - d.height())), int(std::ceil(cx + d.width())),
                  int(std::ceil(cy + d.height())));
  EXPECT_EQ(limit, shadow_region_limit(d));
  const double s = std::hypot(f.p.blur_sigma, f.p.softness.light_size > 0 ? f.p.softness.max_sigma : 0.0);
  return image_lag_extent(limit.expanded(matte_blur_support(s)), f.p.lag.dir_x, f.p.lag.dir_y, f.p.lag.step,
                          f.p.lag.repetitions);
}

}  // namespace

// Every frame whose alpha and reference level the bounds allow: its exact
// region of definition and every non-zero pixel of its rendered shadow lie
// in the bound, and the bound lies within the inputs and largest_extent.
TEST(ShadowCasterRegionBound, HoldsEveryFrameTheBoundsAllow) {
  std::mt19937 rng(20261216);
  int cast = 0;
  for (int i = 0; i < 300; ++i) {
    RandomFrame f = random_frame(rng, i);
    ShadowCasterInputs in = f.in;
    in.analysis = analyse_alpha(f.character.cview(), 3);
    in.reference_ground_level = f.reference_level;
    const Roi bound = shadow_caster_region_bound(f.p, f.in, f.reference);
    const Roi exact = shadow_caster_region_of_definition(f.p, in);
    ASSERT_TRUE(bound.contains(exact)) << "scene " << i << ": bound " << bound << " exact " << exact;
    const Roi inputs = roi_union(f.in.character.bounds(), f.in.background.bounds());
    ASSERT_TRUE(roi_union(inputs, largest_extent(f)).contains(bound)) << "scene " << i << ": " << bound;

    Image shadow(roi_union(exact, f.display.expanded(8)), 4);
    ShadowCasterOutputs out{shadow.view(), ImageView(), ImageView()};
    const Status s = render_shadow_caster(out, in, f.p, shadow.bounds(), 1);
    ASSERT_TRUE(s.is_ok()) << s.message();
    const Roi support = support_of(shadow, 3);
    ASSERT_TRUE(bound.contains(support)) << "scene " << i << ": bound " << bound << " shadow " << support;
    cast += !support.empty();
  }
  EXPECT_GT(cast, 100) << "most scenes cast a shadow (the test tests something)";
}

// With the level and median pinned (manual level, a full alpha, no overhead
// light possible) the bound is the exact region.
TEST(ShadowCasterRegionBound, ExactWhenNothingCanMove) {
  const Roi display(0, 0, 120, 90);
  const Roi box(40, 10, 70, 60);
  Image character = box_alpha(display, box);
  Image rgba(box, 4);
  for (int y = box.y1; y < box.y2; ++y)
    for (int x = box.x1; x < box.x2; ++x) rgba.pixel(x, y)[3] = 1.0f;
  ShadowCasterInputs in;
  in.character = rgba.cview();
  in.display_window = display;
  in.analysis = analyse_alpha(rgba.cview(), 3);
  ShadowCasterParams p;
  p.ground.auto_level = false;
  p.ground.level = 10;
  for (double az : {-120.0, 0.0, 30.0, 150.0})
    for (double el : {20.0, 45.0, 70.0}) {
      p.light.azimuth_deg = az;
      p.light.elevation_deg = el;
      EXPECT_EQ(shadow_caster_region_bound(p, in, std::nullopt), shadow_caster_region_of_definition(p, in))
          << az << " " << el;
    }
  // A one-row reference is a pinned auto level too.
  p.ground.auto_level = true;
  in.reference_ground_level = 10;
  EXPECT_EQ(shadow_caster_region_bound(p, in, Roi(0, 10, 120, 11)), shadow_caster_region_of_definition(p, in));
}

// Rendering with each input cropped to its declared region of interest
// (nothing outside) gives the pixels of full inputs, for random windows and
// scenes, including lights from behind onto object planes.
TEST(ShadowCasterRegionsOfInterest, CroppedInputsRenderTheSamePixels) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 60; ++i) {
    RandomFrame f = random_frame(rng, i % 2 ? 4 * i : i);  // every other one with objects
    if (i % 3 == 0) {
      f.p.light.azimuth_deg = 180 + 40 * (u(rng) - 0.5);  // from behind: the shadow falls forwards
      f.p.light.elevation_deg = 20 + 40 * u(rng);
    }
    f.background = Image(f.display, 4);
    for (int y = f.display.y1; y < f.display.y2; ++y)
      for (int x = f.display.x1; x < f.display.x2; ++x) f.background.pixel(x, y)[3] = float(u(rng));
    f.in.background = f.background.cview();
    ShadowCasterInputs full = f.in;
    full.analysis = analyse_alpha(f.character.cview(), 3);
    full.reference_ground_level = f.reference_level;
    const Roi& d = f.display;
    const int x1 = d.x1 + int(u(rng) * d.width() * 0.7), y1 = d.y1 + int(u(rng) * d.height() * 0.7);
    const Roi window(x1, y1, x1 + 4 + int(u(rng) * d.width() * 0.5), y1 + 4 + int(u(rng) * d.height() * 0.5));

    ShadowCasterInputs bounds_only = f.in;  // what a region action knows
    const ShadowCasterRegionsOfInterest r = shadow_caster_regions_of_interest(f.p, bounds_only, window);
    ShadowCasterInputs cropped = full;
    const Image character =
        image_copy(f.character.cview().cropped(roi_intersection(r.character, f.character.bounds())));
    cropped.character = character.cview();
    const Image background = image_copy(f.background.cview().cropped(roi_intersection(r.background, d)));
    cropped.background = background.cview();
    std::vector<Image> mattes;
    for (const Image& m : f.mattes)
      mattes.push_back(image_copy(m.cview().cropped(roi_intersection(r.objects, m.bounds()))));
    for (size_t k = 0; k < mattes.size(); ++k) cropped.objects[k].matte = mattes[k].cview();

    Image a(window, 4), b(window, 4), ca(window, 4), cb(window, 4);
    ShadowCasterOutputs oa{a.view(), ImageView(), ca.view()}, ob{b.view(), ImageView(), cb.view()};
    ASSERT_TRUE(render_shadow_caster(oa, full, f.p, window, 1).is_ok());
    ASSERT_TRUE(render_shadow_caster(ob, cropped, f.p, window, 1).is_ok());
    ASSERT_TRUE(same_pixels(a, b)) << "scene " << i;
    ASSERT_TRUE(same_pixels(ca, cb)) << "scene " << i;
  }
}

// The lemma under the bound: shadow_region of any scene the motion makes
// from `lowest`, for any caster box inside the bounds, lies in
// shadow_region_bound; and with no motion the two agree.
TEST(ShadowRegionBound, HoldsEveryMovedScene) {
  std::mt19937 rng(99);
  std::uniform_real_distribution<double> u(0, 1);
  const Roi display(0, 0, 80, 60);
  int grew = 0;
  for (int i = 0; i < 200; ++i) {
    Scene s;
    s.camera = camera_for_display(i % 3 == 0 ? 0 : 10 + 60 * u(rng), 5 + 55 * u(rng), display);
    s.ground.level = 60 * u(rng) - 10;
    s.ground.gradient_deg = i % 4 == 0 ? 120 * u(rng) - 60 : 0;
    s.ground.rotation_deg = i % 5 == 0 ? 360 * u(rng) - 180 : 0;
    s.ground.pivot_x = 80 * u(rng);
    s.ground.lateral = i % 2 ? 20 * u(rng) - 10 : 0;
    const int nlights = 1 + i % 4;
    SceneMotion motion;
    motion.level_range = i % 3 ? 40 * u(rng) : 0;
    motion.anchor_range = i % 2 ? 40 * u(rng) : 0;
    motion.anchor_lift_range = i % 4 == 2 ? 60 * u(rng) : 0;
    for (int l = 0; l < nlights; ++l) {
      if ((i + l) % 3)
        s.lights.push_back(point_light(160 * u(rng) - 40, s.ground.level + 10 + 200 * u(rng), 300 * u(rng) - 150));
      else
        s.lights.push_back(directional_light(2 * u(rng) - 1, -0.05 - u(rng), 2 * u(rng) - 1));
      motion.follows_anchor.push_back(u(rng) < 0.5);
    }
    std::vector<Image> mattes;
    if (i % 3 == 1) {
      const int x1 = int(80 * u(rng)) - 20, y1 = int(60 * u(rng)) - 20;
      mattes.push_back(box_alpha(Roi(x1, y1, x1 + 40, y1 + 40), Roi(x1, y1, x1 + 40, y1 + 40)));
      ObjectPlane o;
      o.matte = mattes.back().cview();
      o.depth = 300 * u(rng) - 100;
      s.objects.push_back(o);
    }
    const int cx = int(60 * u(rng)), cy = int(40 * u(rng));
    const Roi caster(cx, cy, cx + 3 + int(30 * u(rng)), cy + 3 + int(30 * u(rng)));
    const Roi bound = shadow_region_bound(s, motion, caster, display);
    if (motion.level_range == 0 && motion.anchor_range == 0 && motion.anchor_lift_range == 0) {
      EXPECT_EQ(bound, shadow_region(s, caster, display)) << "scene " << i;
    }
    for (int t = 0; t < 12; ++t) {
      // The ends of both ranges, then random amounts.
      const double rise = t < 4 ? (t & 1) * motion.level_range : u(rng) * motion.level_range;
      const double slide = t < 4 ? (t >> 1) * motion.anchor_range : u(rng) * motion.anchor_range;
      const double lift = u(rng) * motion.anchor_lift_range;
      Scene m = s;
      m.ground.level += rise;
      for (size_t l = 0; l < m.lights.size(); ++l)
        if (m.lights[l].kind == LightKind::Point) {
          const bool free = motion.follows_anchor[l] && motion.anchor_lift_range > 0;
          m.lights[l].position[1] += free ? lift : rise;
          if (motion.follows_anchor[l]) m.lights[l].position[0] += slide;
        }
      const int sx = caster.x1 + int(u(rng) * caster.width()), sy = caster.y1 + int(u(rng) * caster.height());
      const Roi sub(sx, sy, std::min(caster.x2, sx + 1 + int(u(rng) * caster.width())),
                    std::min(caster.y2, sy + 1 + int(u(rng) * caster.height())));
      const Roi moved = shadow_region(m, t % 2 ? sub : caster, display);
      ASSERT_TRUE(bound.contains(moved)) << "scene " << i << " rise " << rise << " slide " << slide << ": bound "
                                         << bound << " moved " << moved;
      grew += !shadow_region(s, caster, display).contains(moved);
    }
  }
  EXPECT_GT(grew, 100) << "the motions move the shadow out of the lowest scene's region (the test tests something)";
}

// With no objects given (a region action that does not list them), the
// objects' region still holds every pixel the render reads of them.
TEST(ShadowCasterRegionsOfInterest, ObjectsWithoutBoundsStillHoldWhatTheRenderReads) {
  std::mt19937 rng(3);
  for (int i = 0; i < 40; ++i) {
    RandomFrame f = random_frame(rng, 4 * i);  // with objects
    ASSERT_FALSE(f.mattes.empty());
    ShadowCasterInputs full = f.in;
    full.analysis = analyse_alpha(f.character.cview(), 3);
    full.reference_ground_level = f.reference_level;
    ShadowCasterInputs no_objects = f.in;
    no_objects.objects.clear();
    const Roi window = f.display;
    const Roi objects = shadow_caster_regions_of_interest(f.p, no_objects, window).objects;
    ShadowCasterInputs cropped = full;
    std::vector<Image> mattes;
    for (const Image& m : f.mattes)
      mattes.push_back(image_copy(m.cview().cropped(roi_intersection(objects, m.bounds()))));
    for (size_t k = 0; k < mattes.size(); ++k) cropped.objects[k].matte = mattes[k].cview();
    Image a(window, 4), b(window, 4);
    ShadowCasterOutputs oa{a.view(), ImageView(), ImageView()}, ob{b.view(), ImageView(), ImageView()};
    ASSERT_TRUE(render_shadow_caster(oa, full, f.p, window, 1).is_ok());
    ASSERT_TRUE(render_shadow_caster(ob, cropped, f.p, window, 1).is_ok());
    ASSERT_TRUE(same_pixels(a, b)) << "scene " << i;
  }
}

// Not absurdly larger for a typical frame: the node's defaults, a character
// standing on the lower third, the reference level within 4 rows of its
// feet and its median anywhere: the bound's area is within 1.2 times that
// of the exact region of the frame itself (1.03 measured).
TEST(ShadowCasterRegionBound, CloseToExactForATypicalFrame) {
  const Roi display(0, 0, 480, 270);
  const Image rgba = figure_alpha(display, 200, 60, 30, 70, 4);
  ShadowCasterInputs in;
  in.character = rgba.cview().cropped(alpha_bounds(rgba.cview(), 3));
  in.display_window = display;
  in.analysis = analyse_alpha(rgba.cview(), 3);
  in.reference_ground_level = double(*in.analysis.lowest_row);
  ShadowCasterParams p;  // defaults: light 30 / 45 degrees, pinhole camera
  p.simplification_sigma = 2;
  p.blur_sigma = 2;
  const int feet = *in.analysis.lowest_row;
  const Roi bound = shadow_caster_region_bound(p, in, Roi(0, feet - 2, 480, feet + 2));
  const Roi exact = shadow_caster_region_of_definition(p, in);
  EXPECT_TRUE(bound.contains(exact));
  EXPECT_LE(double(bound.npixels()), 1.2 * double(exact.npixels())) << bound << " vs " << exact;
}
