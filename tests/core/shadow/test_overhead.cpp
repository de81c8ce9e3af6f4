// SPDX-License-Identifier: Apache-2.0
// Overhead lighting (§4.2.32): virtual lights around a light straight
// above; the shadow stays under the character and follows its median point.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/io/exr_io.h"
#include "core/io/layers.h"
#include "core/shadow/alpha_analysis.h"
#include "core/shadow/overhead.h"
#include "core/shadow/shadow_caster.h"
#include "core/shadow/shadow_on_plane.h"
#include "shadow_test_util.h"

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

TEST(Overhead, ThresholdFromStraightAbove) {
  const Vec3 anchor{100, 50, 0};
  EXPECT_TRUE(is_overhead(point_light(100, 1050, 0), anchor, 10));
  // 1000 up, 100 aside: 5.7 degrees.
  EXPECT_TRUE(is_overhead(point_light(200, 1050, 0), anchor, 10));
  EXPECT_FALSE(is_overhead(point_light(200, 1050, 0), anchor, 5));
  EXPECT_FALSE(is_overhead(point_light(100, -950, 0), anchor, 10)) << "straight below";
  EXPECT_TRUE(is_overhead(directional_light(0.05, -1, 0), anchor, 10));
  EXPECT_FALSE(is_overhead(directional_light(1, -1, 0), anchor, 10));
  EXPECT_FALSE(is_overhead(point_light(100, 50, 0), anchor, 10)) << "light at the anchor";
  EXPECT_FALSE(is_overhead(point_light(NAN, 50, 0), anchor, 10));
}

TEST(Overhead, VirtualLightsAreSetAxisymmetrically) {
  const Vec3 anchor{100, 50, 0};
  const Light light = point_light(120, 1000, 0);
  const double ground = 20, top = 150;
  EXPECT_EQ(overhead_virtual_lights(point_light(700, 1000, 0), anchor, 4, 80, 10, ground, top).size(), 1u)
      << "not overhead";
  EXPECT_EQ(overhead_virtual_lights(light, anchor, 0, 80, 10, ground, top).size(), 1u);
  // Seen from the character's top 30 degrees from the vertical.
  const double height = top + 80 / std::tan(radians(kVirtualLightTiltDeg));
  for (int n : {1, 2, 3, 4, 5, 6, 8}) {
    const auto v = overhead_virtual_lights(light, anchor, n, 80, 10, ground, top);
    ASSERT_EQ(int(v.size()), n);
    double sx = 0, sz = 0;
    for (const Light& l : v) {
      EXPECT_EQ(l.kind, LightKind::Point);
      EXPECT_NEAR(l.position[1], height, 1e-9) << "above the character's top";
      EXPECT_NEAR(std::hypot(l.position[0] - 100, l.position[2]), 80, 1e-9) << "spread around the anchor";
      EXPECT_GT(std::abs(l.position[2]), 1.0) << "none in the billboard plane";
      sx += l.position[0] - 100;
      sz += l.position[2];
      // Mirror symmetry left-right: (-dx, dz) is also a light.
      bool mirrored = false;
      for (const Light& m : v)
        mirrored = mirrored || (std::abs(m.position[0] - 100 + (l.position[0] - 100)) < 1e-9 &&
                                std::abs(m.position[2] - l.position[2]) < 1e-9);
      EXPECT_TRUE(mirrored) << n << " lights";
    }
    if (n > 1) {
      EXPECT_NEAR(sx, 0, 1e-9);
      EXPECT_NEAR(sz, 0, 1e-9);
    }
  }
  const auto d = overhead_virtual_lights(directional_light(0, -1, 0), anchor, 4, 100, 10, ground, top);
  ASSERT_EQ(d.size(), 4u);
  for (const Light& l : d) {
    EXPECT_EQ(l.kind, LightKind::Directional);
    const Vec3& v = l.position;
    EXPECT_NEAR(std::atan2(std::hypot(v[0], v[2]), -v[1]), radians(kVirtualLightTiltDeg), 1e-12) << "30 degrees";
  }
}

namespace {

// An orthographic scene whose light is straight above `anchor`.
Image overhead_shadow(const Image& alpha, double feet, const Vec3& anchor, int count) {
  Scene s;
  s.camera = ortho(30);
  s.ground.level = feet;
  const double top = alpha_bounds(alpha.cview(), 0).y2;
  s.lights = overhead_virtual_lights(point_light(anchor[0], 900, 0), anchor, count, 120, 10, feet, top);
  Image out(Roi(-100, -60, 300, 240), 1);
  EXPECT_TRUE(shadow_on_plane(out.view(), alpha.cview(), s, {}, 1).is_ok());
  return out;
}

}  // namespace

TEST(Overhead, ALightStraightAboveCastsNothingWithoutVirtualLights) {
  const Image alpha = figure_alpha(Roi(0, 0, 200, 200), 80, 20, 15, 50);
  const auto m = *alpha_median_point(alpha.cview(), 0);
  EXPECT_EQ(mass_of(overhead_shadow(alpha, 20, {m.x, m.y, 0}, 0)), 0.0) << "the thesis' peculiar case";
  EXPECT_GT(mass_of(overhead_shadow(alpha, 20, {m.x, m.y, 0}, 4)), 100.0);
}

// The shadow lies under the character (around its median x, about the feet
// row) and, when the character moves, moves with it.
TEST(Overhead, ShadowStaysUnderTheCharacterAndFollowsTheMedian) {
  const Image a = figure_alpha(Roi(0, 0, 200, 200), 80, 20, 15, 50);
  const auto ma = *alpha_median_point(a.cview(), 0);
  const Image sa = overhead_shadow(a, 20, {ma.x, ma.y, 0}, 4);
  const auto ca = centroid_of(sa);
  EXPECT_NEAR(ca[0], ma.x, 0.5) << "centred under the character";
  const Roi sup = support_of(sa, 0, 0.05f);
  EXPECT_LE(sup.y1, 20);
  EXPECT_GE(sup.y2, 20);
  EXPECT_LT(sup.height(), 100) << "a pool about the feet, not a long shadow";
  for (int dx : {-30, 13, 45}) {
    const Image b = figure_alpha(Roi(0, 0, 200, 200), 80 + dx, 20, 15, 50);
    const auto mb = *alpha_median_point(b.cview(), 0);
    EXPECT_NEAR(mb.x - ma.x, dx, 1e-9);
    const Image sb = overhead_shadow(b, 20, {mb.x, mb.y, 0}, 4);
    for (int y = -60; y < 240; ++y)
      for (int x = -100; x < 300; ++x) {
        const int xs = x - dx;
        const float expected = (xs >= -100 && xs < 300) ? sa.pixel(xs, y)[0] : 0.0f;
        ASSERT_NEAR(sb.pixel(x, y)[0], expected, 1e-5) << "shift " << dx << " at " << x << "," << y;
      }
  }
}

namespace {

// The node's defaults (plugins/ShadowCaster/schema.cpp) with the light
// `elevation` degrees up: within the 10 degree threshold from 80 up.
ShadowCasterParams node_defaults(double elevation) {
  ShadowCasterParams p;
  p.light.azimuth_deg = 30;
  p.light.elevation_deg = elevation;
  p.light.distance = 3000;
  p.camera.fov_deg = 30;
  p.camera.elevation_deg = 20;
  p.overhead = {10, 4, 150};
  p.opacity.initial = 0.8;
  p.colour = {0.02f, 0.02f, 0.05f};
  p.simplification_sigma = 2;
  p.blur_sigma = 2;
  return p;
}

// What a user sees of a pool: shadow alpha (opacity applied) at least this.
constexpr float kVisible = 0.05f;

struct Pool {
  Roi visible;          ///< pixels of shadow alpha >= kVisible
  int feet_width = 0;   ///< the character's opaque width on its lowest row
  int feet_row = 0;     ///< the ground line (the lowest opaque row)
  double median_x = 0;  ///< the character's median point
  double centre_x = 0;  ///< the shadow's mass centre
};

// Renders the default node's shadow of `rgba` over `display`.
Pool pool_of(const Image& rgba, const Roi& display, const ShadowCasterParams& p) {
  ShadowCasterInputs in;
  in.character = rgba.cview();
  in.display_window = display;
  in.analysis = analyse_alpha(rgba.cview(), 3);
  Image shadow(display, 4);
  ShadowCasterOutputs out{shadow.view(), ImageView(), ImageView()};
  EXPECT_TRUE(render_shadow_caster(out, in, p, display, 1).is_ok());
  Pool r;
  r.visible = support_of(shadow, 3, kVisible);
  r.feet_row = *in.analysis.lowest_row;
  const Roi feet = support_of(rgba, 3, kOpaqueThreshold);
  for (int x = feet.x1; x < feet.x2; ++x) r.feet_width += rgba.pixel(x, r.feet_row)[3] > kOpaqueThreshold;
  r.median_x = in.analysis.median->x;
  r.centre_x = centroid_of(shadow, 3)[0];
  return r;
}

// A standing figure: narrow legs (the feet) under a wider body and a head.
Image walker(const Roi& display, double x, double feet, double height) {
  Image a(display, 4);
  const double body_w = 0.18 * height, leg_w = 0.05 * height;
  for (int y = display.y1; y < display.y2; ++y)
    for (int px = display.x1; px < display.x2; ++px) {
      const double u = (y + 0.5 - feet) / height, dx = px + 0.5 - x;
      bool in = false;
      if (u >= 0 && u < 0.45) in = std::abs(std::abs(dx) - 0.6 * leg_w) < 0.5 * leg_w;  // two legs
      else if (u >= 0.45 && u < 0.8) in = std::abs(dx) < 0.5 * body_w;
      else if (u >= 0.8 && u < 1.0) in = std::hypot(dx, (u - 0.9) * height) < 0.1 * height;
      if (in) {
        float* q = a.pixel(px, y);
        q[3] = 1.0f;
        q[0] = q[1] = q[2] = 0.5f;
      }
    }
  return a;
}

}  // namespace

// Issue 6: with the node's defaults and an overhead light (80-90 degrees)
// the shadow is a pool a user sees at the feet (§4.2.32, Fig 4-23): wider
// than the feet, reaching in front of the foot line (below it in the image)
// by at least 5% of the character's height, for small and large characters.
TEST(Overhead, DefaultsGiveAVisiblePoolAroundTheFeet) {
  for (const auto& [display, height] : {std::pair{Roi(0, 0, 320, 240), 120.0}, std::pair{Roi(0, 0, 640, 480), 400.0}}) {
    const double feet = 0.1 * display.height();
    const Image rgba = walker(display, 0.45 * display.width(), feet, height);
    for (double el : {82.0, 85.0, 88.0, 90.0}) {
      const Pool pool = pool_of(rgba, display, node_defaults(el));
      SCOPED_TRACE("height " + std::to_string(height) + " elevation " + std::to_string(el));
      ASSERT_FALSE(pool.visible.empty());
      EXPECT_GT(pool.visible.width(), pool.feet_width + 0.1 * height) << "wider than the feet";
      EXPECT_LE(double(pool.visible.y1), pool.feet_row - 0.05 * height) << "in front of the foot line";
      EXPECT_LT(pool.visible.y2, pool.feet_row + 0.5 * height) << "a pool, not a shadow up a wall";
      EXPECT_NEAR(pool.centre_x, pool.median_x, 0.05 * height) << "under the character";
    }
  }
}

// Frame by frame, the pool follows the median point: a character walking
// right moves its pool right by the same amount, within rounding (the
// camera's perspective changes it slightly away from the centre).
TEST(Overhead, DefaultPoolFollowsTheMedianFrameByFrame) {
  const Roi display(0, 0, 480, 270);
  const ShadowCasterParams p = node_defaults(88);
  const Pool first = pool_of(walker(display, 200, 30, 150), display, p);
  for (double step : {-60.0, 25.0, 90.0}) {
    const Pool moved = pool_of(walker(display, 200 + step, 30, 150), display, p);
    EXPECT_NEAR(moved.median_x - first.median_x, step, 0.01);
    EXPECT_NEAR(moved.centre_x - first.centre_x, step, 1.5) << step;
    EXPECT_NEAR(moved.visible.y1, first.visible.y1, 1) << step;
  }
}

// The same on the golden case's walking tux (overhead_follows_median:
// frames 0 and 4, light 88 degrees up, spread 60, else the defaults).
TEST(Overhead, TuxWalkGetsAVisiblePoolThatFollowsTheMedian) {
  ShadowCasterParams p = node_defaults(88);
  p.overhead.spread = 60;
  std::vector<Pool> pools;
  for (int frame : {0, 4}) {
    LayerSet layers;
    const std::string path =
        std::string(CELFX_TEST_DATA) + "/characters/tux_small/walk-" + std::to_string(frame) + ".png";
    const Status s = read_layers(layers, path);
    ASSERT_TRUE(s.is_ok()) << s.message();
    ASSERT_NE(layers.main(), nullptr);
    const Image& rgba = layers.main()->image;
    ASSERT_EQ(rgba.nchannels(), 4);
    const Pool pool = pool_of(rgba, layers.display_window, p);
    const Roi body = alpha_bounds(rgba.cview(), 3);
    const double height = body.y2 - pool.feet_row;
    SCOPED_TRACE("frame " + std::to_string(frame));
    ASSERT_FALSE(pool.visible.empty());
    EXPECT_GT(pool.visible.width(), pool.feet_width) << "wider than the feet";
    EXPECT_LE(double(pool.visible.y1), pool.feet_row - 0.05 * height) << "in front of the foot line";
    EXPECT_NEAR(pool.centre_x, pool.median_x, 0.1 * height) << "under the character";
    pools.push_back(pool);
  }
  EXPECT_NEAR(pools[1].centre_x - pools[0].centre_x, pools[1].median_x - pools[0].median_x, 2.0)
      << "moves with the median point";
}
