// SPDX-License-Identifier: Apache-2.0
// Overhead lighting (§4.2.32): virtual lights around a light straight
// above; the shadow stays under the character and follows its median point.
#include <gtest/gtest.h>

#include "core/shadow/alpha_analysis.h"
#include "core/shadow/overhead.h"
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
  EXPECT_EQ(overhead_virtual_lights(point_light(700, 1000, 0), anchor, 4, 80, 10).size(), 1u) << "not overhead";
  EXPECT_EQ(overhead_virtual_lights(light, anchor, 0, 80, 10).size(), 1u);
  for (int n : {1, 2, 3, 4, 5, 6, 8}) {
    const auto v = overhead_virtual_lights(light, anchor, n, 80, 10);
    ASSERT_EQ(int(v.size()), n);
    double sx = 0, sz = 0;
    for (const Light& l : v) {
      EXPECT_EQ(l.kind, LightKind::Point);
      EXPECT_DOUBLE_EQ(l.position[1], 1000) << "at the light's height";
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
  const auto d = overhead_virtual_lights(directional_light(0, -1, 0), anchor, 4, 100, 10);
  ASSERT_EQ(d.size(), 4u);
  for (const Light& l : d) EXPECT_EQ(l.kind, LightKind::Directional);
}

namespace {

// An orthographic scene whose light is straight above `anchor`.
Image overhead_shadow(const Image& alpha, double feet, const Vec3& anchor, int count) {
  Scene s;
  s.camera = ortho(30);
  s.ground.level = feet;
  s.lights = overhead_virtual_lights(point_light(anchor[0], 900, 0), anchor, count, 120, 10);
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
  EXPECT_LT(sup.height(), 80) << "a blob about the feet, not a long shadow";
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
