// SPDX-License-Identifier: Apache-2.0
// shadow_on_plane: hand-computed shadows, the effect of the light, bad
// input, object planes, distances, and tile / thread invariance.
#include <gtest/gtest.h>

#include <random>

#include "core/shadow/crossing_map.h"
#include "core/shadow/geometry.h"
#include "core/shadow/shadow_on_plane.h"
#include "shadow_test_util.h"

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

namespace {

// An independent bilinear read (pixel centres at +0.5, 0 outside).
double bilinear_ref(const Image& a, double x, double y) {
  const double u = x - 0.5, v = y - 0.5;
  const int i = int(std::floor(u)), j = int(std::floor(v));
  const double fx = u - i, fy = v - j;
  auto t = [&](int xx, int yy) { return a.bounds().contains(xx, yy) ? double(a.pixel(xx, yy)[0]) : 0.0; };
  return (1 - fy) * ((1 - fx) * t(i, j) + fx * t(i + 1, j)) + fy * ((1 - fx) * t(i, j + 1) + fx * t(i + 1, j + 1));
}

Scene ortho_scene(double elevation, const Light& light) {
  Scene s;
  s.camera = ortho(elevation);
  s.lights = {light};
  return s;
}

Image render(const Scene& s, const Image& alpha, const Roi& r, int nthreads = 1) {
  Image out(r, 1);
  const Status st = shadow_on_plane(out.view(), alpha.cview(), s, {}, nthreads);
  EXPECT_TRUE(st.is_ok()) << st.message();
  return out;
}

}  // namespace

// Orthographic at 45 degrees, light travelling (0, -1, 2): display pixel
// (x, y) sees P = (x, 0, y) and Q = P - (y / 2) (0, -1, 2) = (x, y / 2): the
// shadow is the alpha stretched twice upwards, ramps computed by hand.
TEST(ShadowOnPlane, HandComputedStretchedShadow) {
  const Image alpha = box_alpha(Roi(0, 0, 40, 40), Roi(10, 0, 20, 30));
  const Image s = render(ortho_scene(45, directional_light(0, -1, 2)), alpha, Roi(0, -10, 40, 80));
  EXPECT_FLOAT_EQ(s.pixel(15, 30)[0], 1.0f);
  EXPECT_FLOAT_EQ(s.pixel(15, 59)[0], 0.75f);  // Q.y = 29.75: row 29 weighs 0.75
  EXPECT_FLOAT_EQ(s.pixel(15, 60)[0], 0.25f);  // Q.y = 30.25
  EXPECT_FLOAT_EQ(s.pixel(15, 62)[0], 0.0f);
  EXPECT_FLOAT_EQ(s.pixel(15, 0)[0], 0.75f);   // Q.y = 0.25, half a pixel into row -1 (0)
  EXPECT_FLOAT_EQ(s.pixel(15, -1)[0], 0.0f) << "ground in front: the light is behind it";
  EXPECT_FLOAT_EQ(s.pixel(10, 30)[0], 1.0f);
  EXPECT_FLOAT_EQ(s.pixel(9, 30)[0], 0.0f);
  EXPECT_EQ(support_of(s), Roi(10, 0, 20, 61));
}

TEST(ShadowOnPlane, RaisingTheLightShortensTheShadow) {
  const Image alpha = figure_alpha(Roi(0, 0, 120, 160), 60, 10, 20, 60);
  double last = 1e9;
  for (double h : {250.0, 400.0, 700.0, 1500.0}) {
    Scene s = ortho_scene(30, point_light(60, h, -400));
    s.ground.level = 10;
    const Image out = render(s, alpha, Roi(-100, -100, 220, 900));
    const Roi sup = support_of(out, 0, 0.05f);
    ASSERT_FALSE(sup.empty());
    EXPECT_LT(sup.y2, last) << "light height " << h;
    last = sup.y2;
  }
}

TEST(ShadowOnPlane, MovingTheLightLeftMovesTheShadowRight) {
  const Image alpha = figure_alpha(Roi(0, 0, 120, 160), 60, 10, 20, 60);
  double last = -1e9;
  for (double lx : {400.0, 150.0, 60.0, -100.0, -400.0}) {
    Scene s = ortho_scene(30, point_light(lx, 500, -400));
    s.ground.level = 10;
    const double cx = centroid_of(render(s, alpha, Roi(-600, -100, 720, 900)))[0];
    EXPECT_GT(cx, last) << "light x " << lx;
    last = cx;
  }
}

TEST(ShadowOnPlane, EmptyAlphaCastsNothing) {
  const Image alpha(Roi(0, 0, 30, 30), 1);
  const Scene s = ortho_scene(30, point_light(10, 200, -100));
  EXPECT_EQ(mass_of(render(s, alpha, Roi(-20, -20, 60, 60))), 0.0);
  Image out(Roi(0, 0, 8, 8), 1);
  out.pixel(3, 3)[0] = 5;
  ASSERT_TRUE(shadow_on_plane(out.view(), ConstImageView(), s).is_ok()) << "no caster at all";
  EXPECT_EQ(out.pixel(3, 3)[0], 0.0f);
  Scene none = s;
  none.lights.clear();
  EXPECT_EQ(mass_of(render(none, box_alpha(Roi(0, 0, 9, 9), Roi(0, 0, 9, 9)), Roi(-20, -20, 60, 60))), 0.0);
}

// Alpha opaque up to its image border reads 0 beyond it, not garbage.
TEST(ShadowOnPlane, AlphaTouchingTheImageBorder) {
  const Image alpha = box_alpha(Roi(0, 0, 20, 30), Roi(0, 0, 20, 30));
  const Image s = render(ortho_scene(45, directional_light(0, -1, 2)), alpha, Roi(-10, -10, 40, 80));
  EXPECT_TRUE(all_finite(s));
  EXPECT_FLOAT_EQ(s.pixel(0, 30)[0], 1.0f);
  EXPECT_FLOAT_EQ(s.pixel(19, 30)[0], 1.0f);
  EXPECT_FLOAT_EQ(s.pixel(-1, 30)[0], 0.0f);
  EXPECT_FLOAT_EQ(s.pixel(20, 30)[0], 0.0f);
  EXPECT_FLOAT_EQ(s.pixel(10, 59)[0], 0.75f);
  EXPECT_EQ(support_of(s), Roi(0, 0, 20, 61));
}

TEST(ShadowOnPlane, NanAlphaReadsAsZero) {
  Image bad = figure_alpha(Roi(0, 0, 60, 80), 30, 0, 12, 30), clean = image_copy(bad.cview());
  for (auto [x, y] : {std::pair{30, 20}, {31, 20}, {28, 40}, {30, 59}}) {
    bad.pixel(x, y)[0] = NAN;
    clean.pixel(x, y)[0] = 0;
  }
  bad.pixel(25, 10)[0] = INFINITY;
  clean.pixel(25, 10)[0] = 0;
  bad.pixel(26, 10)[0] = -3;
  clean.pixel(26, 10)[0] = 0;
  const Scene s = ortho_scene(35, point_light(100, 300, -200));
  const Image a = render(s, bad, Roi(-50, -50, 150, 300)), b = render(s, clean, Roi(-50, -50, 150, 300));
  EXPECT_TRUE(all_finite(a));
  EXPECT_TRUE(same_pixels(a, b));
}

TEST(ShadowOnPlane, LightBelowTheGroundCastsNothing) {
  const Image alpha = figure_alpha(Roi(0, 0, 60, 80), 30, 0, 12, 30);
  EXPECT_EQ(mass_of(render(ortho_scene(30, point_light(30, -20, -300)), alpha, Roi(-50, -50, 150, 300))), 0.0);
  EXPECT_EQ(mass_of(render(ortho_scene(30, directional_light(0, 0.5, 1)), alpha, Roi(-50, -50, 150, 300))), 0.0);
}

TEST(ShadowOnPlane, LightInsideTheBillboardPlaneCastsNothing) {
  const Image alpha = figure_alpha(Roi(0, 0, 60, 80), 30, 0, 12, 30);
  for (const Light& l : {point_light(30, 40, 0), point_light(-200, 300, 0), directional_light(1, -1, 0)}) {
    const Image out = render(ortho_scene(30, l), alpha, Roi(-50, -50, 150, 300));
    EXPECT_TRUE(all_finite(out));
    EXPECT_EQ(mass_of(out), 0.0);
  }
}

// Where an object's matte covers the display, the shadow is the one cast
// on the plane z = depth: checked pixel by pixel against the geometry.
TEST(ShadowOnPlane, ObjectPlaneReceivesTheShadowAtItsDepth) {
  const Image alpha = figure_alpha(Roi(0, 0, 80, 120), 40, 0, 15, 50);
  const Image matte = box_alpha(Roi(0, 0, 160, 200), Roi(20, 30, 120, 150));
  Scene s = ortho_scene(30, point_light(70, 250, -300));
  const Image ground_only = render(s, alpha, Roi(-40, -40, 200, 260));
  ObjectPlane o;
  o.matte = matte.cview();
  o.depth = 60;
  s.objects = {o};
  const Image with_object = render(s, alpha, Roi(-40, -40, 200, 260));
  const Plane plane = plane_of_object(60);
  int checked = 0, shadowed = 0;
  for (int y = -40; y < 260; ++y)
    for (int x = -40; x < 200; ++x) {
      const float v = with_object.pixel(x, y)[0];
      if (!matte.bounds().contains(x, y) || matte.pixel(x, y)[0] <= 0.5f) {
        ASSERT_EQ(v, ground_only.pixel(x, y)[0]) << "the ground elsewhere";
        continue;
      }
      const auto p = receiving_point(s.camera, plane, x + 0.5, y + 0.5, 0);
      ASSERT_TRUE(p);
      const auto q = billboard_crossing(*p, s.lights[0]);
      const double expected = q ? bilinear_ref(alpha, (*q)[0], (*q)[1]) : 0.0;
      ASSERT_NEAR(v, expected, 1e-5) << x << "," << y;
      ++checked;
      shadowed += v > 0.5f;
    }
  EXPECT_GT(checked, 10000);
  EXPECT_GT(shadowed, 500);
  // Pushing the plane back moves the shadow on it.
  s.objects[0].depth = 120;
  const Image deeper = render(s, alpha, Roi(-40, -40, 200, 260));
  int moved = 0;
  for (int y = 30; y < 150; ++y)
    for (int x = 20; x < 120; ++x) moved += std::abs(deeper.pixel(x, y)[0] - with_object.pixel(x, y)[0]) > 0.5f;
  EXPECT_GT(moved, 200);
}

TEST(ShadowOnPlane, LateralShiftsTheShadowAlongX) {
  const Image alpha = figure_alpha(Roi(0, 0, 60, 80), 30, 0, 12, 30);
  Scene s = ortho_scene(40, point_light(120, 300, -250));
  const Image a = render(s, alpha, Roi(-60, -20, 200, 200));
  s.ground.lateral = 7;
  const Image b = render(s, alpha, Roi(-60, -20, 200, 200));
  for (int y = -20; y < 200; ++y)
    for (int x = -60; x < 193; ++x) ASSERT_NEAR(b.pixel(x + 7, y)[0], a.pixel(x, y)[0], 1e-5) << x << "," << y;
}

TEST(ShadowOnPlane, SeveralLightsAreAveraged) {
  const Image alpha = figure_alpha(Roi(0, 0, 60, 80), 30, 0, 12, 30);
  const Light l1 = point_light(-100, 300, -250), l2 = point_light(200, 250, -300);
  const Roi r(-100, -20, 200, 250);
  const Image a = render(ortho_scene(30, l1), alpha, r), b = render(ortho_scene(30, l2), alpha, r);
  Scene both = ortho_scene(30, l1);
  both.lights.push_back(l2);
  const Image ab = render(both, alpha, r);
  for (int y = r.y1; y < r.y2; ++y)
    for (int x = r.x1; x < r.x2; ++x)
      ASSERT_NEAR(ab.pixel(x, y)[0], 0.5 * (a.pixel(x, y)[0] + b.pixel(x, y)[0]), 1e-6);
}

// |PQ| is 0 at the contact and grows along the shadow; the ratio is
// |PQ| / |QL|, both checked against the geometry.
TEST(ShadowOnPlane, DistancesFromTheContact) {
  const Image alpha = box_alpha(Roi(0, 0, 40, 60), Roi(10, 0, 30, 50));
  Scene s = ortho_scene(45, point_light(20, 200, -300));
  const Roi r(0, -5, 40, 120);
  Image m(r, 1), d(r, 2);
  ASSERT_TRUE(shadow_on_plane(m.view(), d.view(), alpha.cview(), s, r, 1).is_ok());
  EXPECT_LT(d.pixel(20, 0)[0], 1.0f) << "at the feet";
  for (int y = 1; y < 100; ++y) EXPECT_GT(d.pixel(20, y)[0], d.pixel(20, y - 1)[0]);
  const Vec3 p = *receiving_point(s.camera, plane_of_ground(s.ground), 20.5, 40.5, 0);
  const Vec3 q = *billboard_crossing(p, s.lights[0]);
  EXPECT_NEAR(d.pixel(20, 40)[0], norm(p - q), 1e-3);
  EXPECT_NEAR(d.pixel(20, 40)[1], norm(p - q) / norm(s.lights[0].position - q), 1e-6);
  EXPECT_EQ(d.pixel(20, -3)[0], 0.0f) << "no crossing in front: 0";
  // The matte is the same with or without distances.
  Image m2(r, 1);
  ASSERT_TRUE(shadow_on_plane(m2.view(), alpha.cview(), s, r, 1).is_ok());
  EXPECT_TRUE(same_pixels(m, m2));
}

// A tile renders the whole frame's pixels, on any thread count, bitwise.
TEST(ShadowOnPlane, SamePixelsForAnyTileAndThreadCount) {
  const Image alpha = figure_alpha(Roi(0, 0, 90, 130), 45, 5, 18, 55);
  const Image matte = box_alpha(Roi(-50, -50, 200, 300), Roi(60, 60, 150, 200));
  Scene s;
  s.camera = camera_for_display(35, 25, Roi(0, 0, 160, 120));
  s.ground.level = 5;
  s.ground.gradient_deg = 8;
  s.lights = {point_light(-60, 300, -200), point_light(40, 320, 150), directional_light(-0.3, -1, 0.8)};
  ObjectPlane o;
  o.matte = matte.cview();
  o.depth = 40;
  s.objects = {o};
  const Roi r(-40, -40, 200, 260);
  Image whole(r, 1), dist(r, 2);
  ASSERT_TRUE(shadow_on_plane(whole.view(), dist.view(), alpha.cview(), s, r, 1).is_ok());
  ASSERT_GT(mass_of(whole), 100.0);
  for (int nt : {2, 3}) {
    Image other(r, 1), od(r, 2);
    ASSERT_TRUE(shadow_on_plane(other.view(), od.view(), alpha.cview(), s, r, nt).is_ok());
    EXPECT_TRUE(same_pixels(whole, other)) << nt << " threads";
    EXPECT_TRUE(same_pixels(dist, od)) << nt << " threads";
  }
  for (const Roi& tile : {Roi(-40, -40, 77, 101), Roi(77, 101, 200, 260), Roi(13, 50, 14, 230)}) {
    Image part(tile, 1);
    ASSERT_TRUE(shadow_on_plane(part.view(), alpha.cview(), s, {}, 2).is_ok());
    EXPECT_TRUE(same_pixels_over(whole, part, tile)) << tile;
  }
}

TEST(ShadowOnPlane, RejectsBadArguments) {
  const Image alpha(Roi(0, 0, 4, 4), 1);
  Image rgba(Roi(0, 0, 4, 4), 4), one(Roi(0, 0, 4, 4), 1), d3(Roi(0, 0, 4, 4), 3);
  Scene s = ortho_scene(30, point_light(0, 10, -10));
  EXPECT_EQ(shadow_on_plane(rgba.view(), alpha.cview(), s).code(), StatusCode::BadInput);
  EXPECT_EQ(shadow_on_plane(one.view(), alpha.cview(), s, Roi(0, 0, 9, 9)).code(), StatusCode::BadInput);
  EXPECT_EQ(shadow_on_plane(one.view(), d3.view(), alpha.cview(), s).code(), StatusCode::BadInput);
  s.camera.elevation_deg = NAN;
  EXPECT_EQ(shadow_on_plane(one.view(), alpha.cview(), s).code(), StatusCode::BadParam);
}

namespace {

// Area of a polygon (shoelace).
double polygon_area(const std::vector<Point2>& p) {
  double a = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    const Point2& u = p[i];
    const Point2& v = p[(i + 1) % p.size()];
    a += u.x * v.y - v.x * u.y;
  }
  return 0.5 * std::abs(a);
}

// The display area of the shadow of an opaque box: per light, the region
// where Q lies in the box (crossing_map.h: a convex polygon), within `roi`;
// the mean over the lights (the matte is their mean).
double shadow_area(const Scene& s, const Roi& box, const Roi& roi) {
  double area = 0;
  for (const Light& l : s.lights) {
    const CrossingMap m = crossing_map(s.camera, double(box.height()), plane_of_ground(s.ground), 0, l);
    if (!m.active) continue;
    std::vector<Point2> poly = polygon_of(roi);
    for (const Affine& f : crossing_conditions(m, box)) poly = clip_polygon(poly, f);
    if (poly.size() >= 3) area += polygon_area(poly);
  }
  return area / double(s.lights.size());
}

// A random box caster on level ground under a light near the vertical (a
// shadow a pixel deep or less) or near the horizon (a long one).
Scene mass_scene(std::mt19937& rng, int i, Roi& box) {
  std::uniform_real_distribution<double> u(0, 1);
  const int w = 6 + int(40 * u(rng)), h = 10 + int(70 * u(rng)), x1 = 60 + int(40 * u(rng));
  box = Roi(x1, 10, x1 + w, 10 + h);
  Scene s;
  s.camera = camera_for_display(i % 2 ? 0 : 20 + 30 * u(rng), 10 + 40 * u(rng), Roi(0, 0, 200, 150));
  s.ground.level = 10;
  const bool vertical = i % 4 < 2;
  const double el = radians(vertical ? 88 + 1.9 * u(rng) : 6 + 10 * u(rng));
  const double az = radians(i % 3 == 0 ? 180 * u(rng) : 90 + 180 * u(rng));  // in front or behind
  const Vec3 dir{std::cos(el) * std::sin(az), std::sin(el), -std::cos(el) * std::cos(az)};
  if (i % 2)
    s.lights = {directional_light(-dir[0], -dir[1], -dir[2])};
  else
    s.lights = {point_light(box.x1 + 2000 * dir[0], 10 + 2000 * dir[1], 2000 * dir[2])};
  return s;
}

}  // namespace

// The matte is each pixel's coverage by the shadow, so its mass is the
// shadow's area: within 5% for slivers (lights 88-90 degrees up, a shadow
// a pixel deep or less, which centre sampling drops or aliases) and for
// long shadows (lights 6-16 degrees up), over random boxes, cameras and
// light kinds.
TEST(ShadowOnPlane, MatteMassIsTheShadowArea) {
  std::mt19937 rng(5);
  int slivers = 0;
  for (int i = 0; i < 40; ++i) {
    Roi box;
    const Scene s = mass_scene(rng, i, box);
    const Image alpha = box_alpha(Roi(0, 0, 200, 150), box);
    const Roi r(-200, -200, 400, 300);
    const double area = shadow_area(s, box, r);
    if (area < 1) continue;  // the box edge-on to the light
    const Image m = render(s, alpha, r, 2);
    const Roi sup = support_of(m);
    slivers += i % 4 < 2 && sup.height() <= 3;
    EXPECT_NEAR(mass_of(m), area, 0.05 * area) << "scene " << i << " shadow " << sup;
  }
  EXPECT_GT(slivers, 5) << "some shadows are slivers (the test tests them)";
}

// Coverage sampling keeps tiles and threads bitwise identical.
TEST(ShadowOnPlane, SliversSamePixelsForAnyTileAndThreadCount) {
  std::mt19937 rng(11);
  for (int i = 0; i < 4; ++i) {
    Roi box;
    const Scene s = mass_scene(rng, 4 * i, box);
    const Image alpha = figure_alpha(Roi(0, 0, 200, 150), 0.5 * (box.x1 + box.x2), box.y1, 0.5 * box.width(),
                                     0.5 * box.height());
    const Roi r(-100, -100, 300, 150);
    const Image whole = render(s, alpha, r, 1);
    ASSERT_GT(mass_of(whole), 0.05);
    EXPECT_TRUE(same_pixels(whole, render(s, alpha, r, 3)));
    for (const Roi& tile : {Roi(-100, -100, 101, 9), Roi(101, 9, 300, 150), Roi(37, -100, 38, 150)}) {
      Image part(tile, 1);
      ASSERT_TRUE(shadow_on_plane(part.view(), alpha.cview(), s, {}, 2).is_ok());
      EXPECT_TRUE(same_pixels_over(whole, part, tile)) << tile;
    }
  }
}
