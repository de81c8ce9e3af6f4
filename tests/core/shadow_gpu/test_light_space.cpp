// SPDX-License-Identifier: Apache-2.0
// The GPU path's geometry without a GPU: light-space matrices against points
// computed by hand, the degenerate lights, the shadow-map size rules.
#include <gtest/gtest.h>

#include <cmath>

#include "core/shadow/gpu/light_space.h"

namespace {

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::gpu;

std::array<double, 3> ndc(const Mat4& m, const Vec3& p) {
  auto c = transform(m, p);
  return {c[0] / c[3], c[1] / c[3], c[2] / c[3]};
}

TEST(LightSpace, PointLightMapsTheCasterBoxOntoTheWholeMap) {
  const Roi box(100, 50, 200, 250);
  Light light{LightKind::Point, {20, 400, 300}};
  LightSpace ls = light_space(light, plane_of_ground(Ground{}), box);
  ASSERT_TRUE(ls.active) << ls.why;
  auto a = ndc(ls.clip_from_world, {100, 50, 0});
  auto b = ndc(ls.clip_from_world, {200, 250, 0});
  EXPECT_NEAR(a[0], -1, 1e-6);
  EXPECT_NEAR(a[1], -1, 1e-6);
  EXPECT_NEAR(b[0], 1, 1e-6);
  EXPECT_NEAR(b[1], 1, 1e-6);
  EXPECT_NEAR(a[2], 0, 1e-6);  // the billboard at NDC depth 0
}

TEST(LightSpace, PointLightProjectsAGroundPointWhereTheSegmentCrossesTheBillboard) {
  // Light L = (20, 400, 300) behind the billboard, ground point P = (180, 0, -100)
  // in front. The segment P -> L crosses z = 0 at s = 100 / 400 = 1/4:
  // Q = P + (L - P) / 4 = (140, 100, 0).
  const Roi box(100, 50, 200, 250);
  LightSpace ls = light_space({LightKind::Point, {20, 400, 300}}, plane_of_ground(Ground{}), box);
  auto p = ndc(ls.clip_from_world, {180, 0, -100});
  auto q = ndc(ls.clip_from_world, {140, 100, 0});
  EXPECT_NEAR(p[0], q[0], 1e-5);
  EXPECT_NEAR(p[1], q[1], 1e-5);
  EXPECT_NEAR(q[0], 2.0 * 40 / 100 - 1, 1e-6);
  EXPECT_NEAR(q[1], 2.0 * 50 / 200 - 1, 1e-6);
  EXPECT_GT(p[2], ls.depth_bias);  // beyond the billboard: can be shadowed
  // A point between the light and the billboard is in front of it.
  EXPECT_LT(ndc(ls.clip_from_world, {30, 300, 200})[2], 0);
}

TEST(LightSpace, LightInFrontLooksTheOtherWay) {
  const Roi box(0, 0, 64, 64);
  LightSpace ls = light_space({LightKind::Point, {32, 200, -150}}, plane_of_ground(Ground{}), box);
  ASSERT_TRUE(ls.active);
  EXPECT_GT(ndc(ls.clip_from_world, {32, 10, 50})[2], 0);   // behind the billboard
  EXPECT_LT(ndc(ls.clip_from_world, {32, 10, -50})[2], 0);  // in front of it
}

TEST(LightSpace, DirectionalLightProjectsAlongItsDirection) {
  // Light travelling D = (1, -2, -1): P = (150, 0, -40) came from
  // Q = P - D * (Pz / Dz) = P - 40 D = (110, 80, 0).
  const Roi box(100, 50, 200, 250);
  LightSpace ls = light_space({LightKind::Directional, {1, -2, -1}}, plane_of_ground(Ground{}), box);
  ASSERT_TRUE(ls.active) << ls.why;
  auto p = ndc(ls.clip_from_world, {150, 0, -40});
  auto q = ndc(ls.clip_from_world, {110, 80, 0});
  EXPECT_NEAR(p[0], q[0], 1e-5);
  EXPECT_NEAR(p[1], q[1], 1e-5);
  EXPECT_NEAR(q[2], 0, 1e-7);
  EXPECT_GT(p[2], ls.depth_bias);
  EXPECT_LT(ndc(ls.clip_from_world, {150, 0, 40})[2], 0);  // upstream of the billboard
}

TEST(LightSpace, DegenerateLightsCastNothing) {
  const Roi box(0, 0, 10, 10);
  Ground ground;
  ground.level = 100;
  const Plane g = plane_of_ground(ground);
  EXPECT_FALSE(light_space({LightKind::Point, {5, 300, 0}}, g, box).active);       // in the billboard
  EXPECT_FALSE(light_space({LightKind::Directional, {1, -1, 0}}, g, box).active);  // parallel to it
  EXPECT_FALSE(light_space({LightKind::Directional, {0, 0, 0}}, g, box).active);
  EXPECT_FALSE(light_space({LightKind::Point, {5, std::nan(""), 100}}, g, box).active);
  EXPECT_FALSE(light_space({LightKind::Point, {5, 300, 100}}, g, Roi()).active);  // no caster
  // Below the ground: nothing on the ground, but object planes may be lit.
  LightSpace below = light_space({LightKind::Point, {5, 50, 100}}, g, box);
  EXPECT_TRUE(below.active);
  EXPECT_FALSE(below.lights_ground);
  LightSpace from_below = light_space({LightKind::Directional, {0, 1, -1}}, g, box);
  EXPECT_TRUE(from_below.active);
  EXPECT_FALSE(from_below.lights_ground);
  LightSpace above = light_space({LightKind::Point, {5, 300, 100}}, g, box);
  EXPECT_TRUE(above.active && above.lights_ground);
  EXPECT_EQ(above.homogeneous[3], 1.0f);
  EXPECT_EQ(from_below.homogeneous[1], -1.0f / std::sqrt(2.0f));  // towards the light
}

TEST(LightSpace, PinholeEyeSitsAtTheDistanceFromTheFieldOfView) {
  Scene s;
  s.camera.fov_deg = 90;
  s.camera.elevation_deg = 0;
  s.camera.centre_x = 50;
  s.camera.centre_y = 40;
  ViewModel v = view_model(s, Roi(0, 0, 100, 80));
  ASSERT_FALSE(v.ortho);
  EXPECT_NEAR(v.eye[0], 50, 1e-9);
  EXPECT_NEAR(v.eye[1], 40, 1e-9);
  EXPECT_NEAR(v.eye[2], -40, 1e-9);  // (80 / 2) / tan(45 deg)
  s.camera.fov_deg = 0;
  v = view_model(s, Roi(0, 0, 100, 80));
  EXPECT_TRUE(v.ortho);
}

TEST(LightSpace, MapSizeIsTwiceTheCasterWithinTheLimits) {
  MapSize m = shadow_map_size(300, 500, 16384);
  EXPECT_EQ(m.width, 600);
  EXPECT_EQ(m.height, 1000);
  m = shadow_map_size(3000, 1000, 4096);  // the texture size limit
  EXPECT_LE(m.width, 4096);
  EXPECT_NEAR(double(m.width) / m.height, 3.0, 0.01);
  m = shadow_map_size(4000, 4000, 16384);  // the texel budget
  EXPECT_LE(double(m.width) * m.height, 8.0 * 1024 * 1024 + 8000);
  EXPECT_EQ(shadow_map_size(0, 10, 4096).width, 0);
}

TEST(LightSpace, AlphaSupportIsTheBoxOfPositiveAlpha) {
  Image a(Roi(-5, -5, 20, 20), 2);
  EXPECT_TRUE(alpha_support(a.cview(), 1).empty());
  a.pixel(3, 4)[1] = 0.2f;
  a.pixel(10, -2)[1] = 1.0f;
  a.pixel(0, 0)[0] = 1.0f;  // another channel
  a.pixel(15, 15)[1] = std::nanf("");
  EXPECT_EQ(alpha_support(a.cview(), 1), Roi(3, -2, 11, 5));
}

}  // namespace
