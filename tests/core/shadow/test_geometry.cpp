// SPDX-License-Identifier: Apache-2.0
// Geometry of the scene: shadow points computed by hand, degenerate
// configurations, and the crossing map against the direct construction
// over many random scenes.
#include <gtest/gtest.h>

#include <random>

#include "core/shadow/crossing_map.h"
#include "core/shadow/geometry.h"
#include "shadow_test_util.h"

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

namespace {
void expect_near(const Vec3& a, const Vec3& b, double tol) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(a[size_t(i)], b[size_t(i)], tol) << "component " << i;
}
}  // namespace

// Orthographic at 45 degrees, level ground at y = 0: display (x, 100) sees
// P = (x, 0, 100); towards the light (0, 100, -100) the segment crosses the
// billboard half way: Q = (x / 2, 50, 0).
TEST(Geometry, HandComputedShadowPointOrthographic) {
  const Camera cam = ortho(45);
  const Plane ground = plane_of_ground(Ground{});
  const Light light = point_light(0, 100, -100);
  const auto p = receiving_point(cam, ground, 40, 100, 0);
  ASSERT_TRUE(p);
  expect_near(*p, {40, 0, 100}, 1e-9);
  const auto q = billboard_crossing(*p, light);
  ASSERT_TRUE(q);
  expect_near(*q, {20, 50, 0}, 1e-9);
  const CrossingMap m = crossing_map(cam, 0, ground, 0, light);
  ASSERT_TRUE(m.active);
  const auto qm = crossing_at(m, 40, 100);
  ASSERT_TRUE(qm);
  expect_near(*qm, {20, 50, 0}, 1e-9);
}

// Pinhole at distance 1000 in front of the centre (0, 0), looking straight
// ahead; ground at y = -100. Display (0, -50) sees P = (0, -100, 1000) (the
// ray (0, -50, 1000) per unit t reaches y = -100 at t = 1); the light
// (0, 400, -1000) is as far in front as P is behind, so Q is the midpoint.
TEST(Geometry, HandComputedShadowPointPerspective) {
  Camera cam;
  cam.fov_deg = 30;
  cam.elevation_deg = 0;
  cam.distance = 1000;
  Ground g;
  g.level = -100;
  const Plane ground = plane_of_ground(g);
  const auto eye = eye_position(cam, 0);
  ASSERT_TRUE(eye);
  expect_near(*eye, {0, 0, -1000}, 1e-9);
  const auto p = receiving_point(cam, ground, 0, -50, 0);
  ASSERT_TRUE(p);
  expect_near(*p, {0, -100, 1000}, 1e-9);
  const Light light = point_light(0, 400, -1000);
  expect_near(*billboard_crossing(*p, light), {0, 150, 0}, 1e-9);
  expect_near(*crossing_at(crossing_map(cam, 0, ground, 0, light), 0, -50), {0, 150, 0}, 1e-9);
  // Directional light travelling (0, -1, 1): from P, back towards it by
  // u = P.z / D.z = 1000 lands at (0, 900, 0).
  expect_near(*billboard_crossing(*p, directional_light(0, -1, 1)), {0, 900, 0}, 1e-9);
}

TEST(Geometry, CameraForDisplayAndDistance) {
  const Camera c = camera_for_display(60, 20, Roi(0, 0, 200, 100));
  EXPECT_DOUBLE_EQ(c.centre_x, 100);
  EXPECT_DOUBLE_EQ(c.centre_y, 50);
  EXPECT_NEAR(c.distance, 50 / std::tan(radians(30)), 1e-9);
  EXPECT_EQ(camera_for_display(0, 20, Roi(0, 0, 200, 100)).distance, 0);
  Camera d = c;
  d.distance = 0;
  EXPECT_NEAR(pinhole_distance(d, 100), c.distance, 1e-9) << "distance 0: from the caster image's height";
}

TEST(Geometry, GroundPlaneGradientRotationPivot) {
  Ground g;
  g.level = 10;
  const Plane level = plane_of_ground(g);
  EXPECT_NEAR(height_above(level, {5, 12, 300}), 2, 1e-12);
  g.gradient_deg = 90;  // a wall: the billboard plane itself
  EXPECT_NEAR(std::abs(height_above(plane_of_ground(g), {3, 77, 0})), 0, 1e-9);
  g.gradient_deg = 0;
  g.rotation_deg = 90;  // a side wall through x = pivot_x, lit from -x
  g.pivot_x = 50;
  const Plane wall = plane_of_ground(g);
  EXPECT_NEAR(height_above(wall, {50, -1000, 40}), 0, 1e-9);
  EXPECT_GT(height_above(wall, {0, 0, 0}), 0);
  g.rotation_deg = 180;  // a ceiling at y = 10, lit from below
  EXPECT_GT(height_above(plane_of_ground(g), {0, 0, 0}), 0);
}

TEST(Geometry, LightBelowTheGroundCastsNothing) {
  const Plane ground = plane_of_ground(Ground{});
  EXPECT_FALSE(lights_side(point_light(0, -5, -100), ground));
  EXPECT_FALSE(lights_side(directional_light(0, 1, 1), ground)) << "travelling up: from below";
  EXPECT_FALSE(crossing_map(ortho(30), 0, ground, 0, point_light(0, -5, -100)).active);
  EXPECT_TRUE(crossing_map(ortho(30), 0, ground, 0, point_light(0, 5, -100)).active);
}

TEST(Geometry, LightInsideTheBillboardPlaneCastsNothing) {
  EXPECT_FALSE(casts_from_billboard(point_light(3, 100, 0)));
  EXPECT_FALSE(casts_from_billboard(directional_light(1, -1, 0)));
  EXPECT_FALSE(casts_from_billboard(directional_light(0, 0, 0)));
  EXPECT_FALSE(casts_from_billboard(point_light(0, NAN, -1)));
  EXPECT_FALSE(billboard_crossing({0, 0, 50}, point_light(3, 100, 0)));
  EXPECT_FALSE(crossing_map(ortho(30), 0, plane_of_ground(Ground{}), 0, point_light(3, 100, 0)).active);
}

TEST(Geometry, NoCrossingOnTheLightsSide) {
  // P behind the billboard, light behind it too: the segment never crosses.
  EXPECT_FALSE(billboard_crossing({0, 0, 50}, point_light(0, 100, 10)));
  EXPECT_TRUE(billboard_crossing({0, 0, -50}, point_light(0, 100, 10)));
  // A point on the billboard is its own crossing.
  expect_near(*billboard_crossing({7, 0, 0}, point_light(0, 100, -10)), {7, 0, 0}, 1e-12);
}

TEST(Geometry, EyeRayParallelToTheGroundSeesNoGround) {
  EXPECT_FALSE(receiving_point(ortho(0), plane_of_ground(Ground{}), 10, 10, 0));
  EXPECT_FALSE(crossing_map(ortho(0), 0, plane_of_ground(Ground{}), 0, point_light(0, 100, -100)).active);
}

TEST(Geometry, GroundBehindTheCameraIsNotSeen) {
  Camera cam;
  cam.fov_deg = 40;
  cam.elevation_deg = 10;
  cam.distance = 500;
  const Plane ground = plane_of_ground(Ground{});
  const Vec3 eye = *eye_position(cam, 0);
  // A display point above the eye: its ray climbs, it meets the ground only
  // behind the eye.
  EXPECT_FALSE(receiving_point(cam, ground, 0, eye[1] + 10, 0));
  EXPECT_TRUE(receiving_point(cam, ground, 0, eye[1] - 10, 0));
  const CrossingMap m = crossing_map(cam, 0, ground, 0, point_light(0, 300, -300));
  EXPECT_FALSE(crossing_at(m, 0, eye[1] + 10));
}

TEST(Geometry, LateralMovesTheReceivingPoint) {
  const Plane ground = plane_of_ground(Ground{});
  const Vec3 a = *receiving_point(ortho(30), ground, 40, 50, 0, 0);
  const Vec3 b = *receiving_point(ortho(30), ground, 40, 50, 0, 12);
  expect_near(b, {a[0] - 12, a[1], a[2]}, 1e-12);
}

// The crossing map is the same construction, refactored into affine
// functions: over many random scenes and pixels it agrees with the direct
// one, present or absent alike (away from its boundaries).
TEST(Geometry, CrossingMapAgreesWithDirectConstruction) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  int compared = 0, present = 0;
  for (int scene = 0; scene < 300; ++scene) {
    Camera cam;
    cam.fov_deg = scene % 3 == 0 ? 0 : 20 + 40 * (u(rng) + 1);
    cam.elevation_deg = 5 + 40 * (u(rng) + 1);
    cam.centre_x = 100 * u(rng);
    cam.centre_y = 100 * u(rng);
    cam.distance = 400 + 300 * (u(rng) + 1);
    Ground g;
    g.level = 50 * u(rng);
    g.gradient_deg = 30 * u(rng);
    g.rotation_deg = scene % 5 == 0 ? 180 * u(rng) : 10 * u(rng);
    g.pivot_x = 20 * u(rng);
    const Plane plane = scene % 7 == 0 ? plane_of_object(200 * u(rng)) : plane_of_ground(g);
    const double lateral = 10 * u(rng);
    const Light light = scene % 2 ? point_light(300 * u(rng), 400 * u(rng), 400 * u(rng))
                                  : directional_light(u(rng), u(rng), u(rng));
    const CrossingMap m = crossing_map(cam, 0, plane, lateral, light);
    const bool lit = casts_from_billboard(light) && lights_side(light, plane);
    EXPECT_EQ(m.active, lit);
    for (int k = 0; k < 40; ++k) {
      const double x = 200 * u(rng), y = 200 * u(rng);
      const auto p = receiving_point(cam, plane, x, y, 0, lateral);
      const auto q = (p && lit) ? billboard_crossing(*p, light) : std::nullopt;
      const auto qm = crossing_at(m, x, y);
      // Skip points within rounding of a boundary (P.z ~ 0, grazing rays).
      if (p && (std::abs((*p)[2]) < 1e-6 || norm(*p) > 1e7)) continue;
      ++compared;
      ASSERT_EQ(bool(q), bool(qm)) << "scene " << scene << " at " << x << "," << y;
      if (!q) continue;
      ++present;
      const double tol = 1e-7 * (1 + norm(*q));
      EXPECT_NEAR((*q)[0], (*qm)[0], tol);
      EXPECT_NEAR((*q)[1], (*qm)[1], tol);
      const auto pm = receiving_point_at(m, x, y);
      ASSERT_TRUE(pm);
      EXPECT_NEAR(norm(*p - *pm), 0, 1e-7 * (1 + norm(*p)));
    }
  }
  EXPECT_GT(compared, 5000);
  EXPECT_GT(present, 1000);
}

TEST(Geometry, ClipPolygonAndRowInterval) {
  const auto square = polygon_of(Roi(0, 0, 10, 10));
  const auto half = clip_polygon(square, Affine{-4, 1, 0});  // x >= 4
  ASSERT_EQ(half.size(), 4u);
  for (const Point2& p : half) EXPECT_GE(p.x, 4 - 1e-12);
  EXPECT_TRUE(clip_polygon(square, Affine{-20, 1, 0}).empty());
  double lo = 0, hi = 10;
  ASSERT_TRUE(row_interval({Affine{-4, 1, 0}, Affine{6, -1, 1}}, 1.0, lo, hi));  // x >= 4, x <= 7
  EXPECT_DOUBLE_EQ(lo, 4);
  EXPECT_DOUBLE_EQ(hi, 7);
  lo = 0, hi = 10;
  EXPECT_FALSE(row_interval({Affine{-1, 0, 0}}, 0.0, lo, hi));
}
