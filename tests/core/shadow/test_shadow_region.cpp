// SPDX-License-Identifier: Apache-2.0
// shadow_region holds every non-zero shadow pixel, and caster_region_needed
// every caster pixel a window reads: property tests over random scenes
// (lights point and directional, near the horizon too; pinhole and
// orthographic cameras; tilted and rotated grounds; objects).
#include <gtest/gtest.h>

#include <random>

#include "core/shadow/geometry.h"
#include "core/shadow/shadow_on_plane.h"
#include "core/shadow/shadow_region.h"
#include "shadow_test_util.h"

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

namespace {

const Roi kDisplay(0, 0, 64, 48);

struct RandomScene {
  Scene scene;
  Image alpha, matte;
  Roi caster;
};

RandomScene random_scene(std::mt19937& rng, int i) {
  std::uniform_real_distribution<double> u(-1, 1);
  RandomScene r;
  Scene& s = r.scene;
  s.camera = camera_for_display(i % 3 == 0 ? 0 : 20 + 30 * (u(rng) + 1), 5 + 30 * (u(rng) + 1), kDisplay);
  s.ground.level = 4 + 4 * u(rng);
  s.ground.gradient_deg = i % 4 == 0 ? 40 * u(rng) : 0;
  s.ground.rotation_deg = i % 5 == 0 ? 180 * u(rng) : 0;
  s.ground.pivot_x = 32 + 20 * u(rng);
  s.ground.lateral = i % 2 ? 6 * u(rng) : 0;
  const int nlights = 1 + i % 3;
  for (int l = 0; l < nlights; ++l) {
    if ((i + l) % 2)
      // Some lights barely above the caster's top: shadows to the horizon.
      s.lights.push_back(point_light(32 + 150 * u(rng), (i % 7 == 0) ? 40 + 2 * (u(rng) + 1) : 60 + 200 * (u(rng) + 1),
                                     200 * u(rng)));
    else
      s.lights.push_back(directional_light(u(rng), -0.05 - (u(rng) + 1), u(rng)));
  }
  const int x1 = 16 + int(10 * u(rng)), y1 = 2 + int(2 * (u(rng) + 1));
  r.caster = Roi(x1, y1, x1 + 12 + int(8 * (u(rng) + 1)), y1 + 16 + int(10 * (u(rng) + 1)));
  r.alpha = figure_alpha(kDisplay, 0.5 * (r.caster.x1 + r.caster.x2), r.caster.y1, 0.5 * r.caster.width(),
                         0.5 * r.caster.height());
  if (i % 6 == 0) {
    r.matte = box_alpha(Roi(-32, -24, 96, 72), Roi(int(40 + 20 * u(rng)), -10, 90, int(30 + 20 * u(rng))));
    ObjectPlane o;
    o.matte = r.matte.cview();
    o.depth = 60 * u(rng);
    s.objects = {o};
  }
  return r;
}

}  // namespace

TEST(ShadowRegion, HoldsEveryNonZeroPixel) {
  std::mt19937 rng(11);
  const Roi limit(-32, -24, 96, 72);  // the display scaled by 2 about its centre
  int with_shadow = 0;
  for (int i = 0; i < 240; ++i) {
    const RandomScene r = random_scene(rng, i);
    const Roi caster = roi_intersection(support_of(r.alpha), kDisplay);
    const Roi region = shadow_region(r.scene, caster, kDisplay, 2.0);
    EXPECT_TRUE(limit.contains(region)) << "scene " << i << ": " << region;
    Image s(limit, 1);
    ASSERT_TRUE(shadow_on_plane(s.view(), r.alpha.cview(), r.scene, {}, 1).is_ok());
    const Roi sup = support_of(s);
    with_shadow += !sup.empty();
    EXPECT_TRUE(region.contains(sup)) << "scene " << i << ": shadow " << sup << " outside " << region;
  }
  EXPECT_GT(with_shadow, 150);
}

TEST(ShadowRegion, IsTightForAHandComputedShadow) {
  // The stretched shadow of test_shadow_on_plane: support [10, 20) x [0, 61).
  Scene s;
  s.camera = ortho(45);
  s.lights = {directional_light(0, -1, 2)};
  const Roi region = shadow_region(s, Roi(10, 0, 20, 30), Roi(0, 0, 100, 100));
  EXPECT_TRUE(region.contains(Roi(10, 0, 20, 61)));
  EXPECT_TRUE(Roi(7, -3, 23, 65).contains(region)) << region;
}

TEST(ShadowRegion, LightNearTheHorizonIsClippedToTheLimit) {
  Scene s;
  s.camera = camera_for_display(30, 20, Roi(0, 0, 400, 300));
  // Just above the caster's top: the shadow of its top runs to infinity.
  s.lights = {point_light(200, 101, -300)};
  const Roi region = shadow_region(s, Roi(180, 0, 220, 100), Roi(0, 0, 400, 300), 2.0);
  EXPECT_FALSE(region.empty());
  EXPECT_TRUE(Roi(-200, -150, 600, 450).contains(region)) << region;
}

TEST(ShadowRegion, NothingCastsNothing) {
  Scene s;
  s.camera = ortho(30);
  s.lights = {point_light(0, -10, -100)};  // below the ground
  EXPECT_TRUE(shadow_region(s, Roi(0, 0, 10, 10), Roi(0, 0, 100, 100)).empty());
  s.lights = {point_light(0, 50, 0)};  // in the billboard plane
  EXPECT_TRUE(shadow_region(s, Roi(0, 0, 10, 10), Roi(0, 0, 100, 100)).empty());
  s.lights = {point_light(0, 50, -100)};
  EXPECT_TRUE(shadow_region(s, Roi(), Roi(0, 0, 100, 100)).empty()) << "no caster";
}

// A window rendered from only the caster region it needs gives the same
// pixels as from the whole caster.
TEST(CasterRegionNeeded, HoldsEveryPixelTheWindowReads) {
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> ux(-32, 80), uy(-24, 60), us(1, 40);
  int partial = 0;
  for (int i = 0; i < 240; ++i) {
    const RandomScene r = random_scene(rng, i);
    const Roi caster = roi_intersection(support_of(r.alpha), kDisplay);
    if (caster.empty()) continue;
    const int x = ux(rng), y = uy(rng);
    const Roi window(x, y, x + us(rng), y + us(rng));
    const Roi needed = caster_region_needed(r.scene, window, caster);
    EXPECT_TRUE(caster.contains(needed));
    partial += !needed.empty() && needed != caster;
    Image a(window, 1), b(window, 1);
    ASSERT_TRUE(shadow_on_plane(a.view(), r.alpha.cview(), r.scene, {}, 1).is_ok());
    ASSERT_TRUE(shadow_on_plane(b.view(), r.alpha.cview().cropped(needed), r.scene, {}, 1).is_ok());
    for (int yy = window.y1; yy < window.y2; ++yy)
      for (int xx = window.x1; xx < window.x2; ++xx)
        ASSERT_NEAR(a.pixel(xx, yy)[0], b.pixel(xx, yy)[0], 1e-6)
            << "scene " << i << " window " << window << " needed " << needed << " at " << xx << "," << yy;
  }
  EXPECT_GT(partial, 20) << "the region is smaller than the whole caster often enough to matter";
}
