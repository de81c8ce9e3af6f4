// SPDX-License-Identifier: Apache-2.0
// The GPU shadow map on scenes computed by hand, its degenerate cases, and
// its determinism (same pixels on every render, tiled or not, any thread).
// Skipped with the reason where no EGL context can be created.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <thread>
#include <vector>

#include "gpu_fixture.h"

namespace {

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

constexpr double kPi = 3.14159265358979323846;

Scene ortho_scene(double level) {
  Scene s;
  s.camera.fov_deg = 0;
  s.camera.elevation_deg = 30;
  s.ground.level = level;
  return s;
}

Image render(gpu::ShadowMapRenderer& r, const Image& caster, const Scene& scene, const Roi& roi) {
  Image out(roi, 1);
  Status s = r.render(out.view(), caster.cview(), scene, roi);
  EXPECT_TRUE(s.is_ok()) << s.message();
  return out;
}

/// The display pixel (orthographic camera at elevation e) that sees ground
/// point P (on level ground, P.y = level): its eye ray (0, -sin e, cos e)
/// reaches P after t = P.z / cos e from (P.x, level + P.z tan e, 0).
std::array<int, 2> pixel_seeing(const Vec3& P, double elevation_deg) {
  const double e = elevation_deg * kPi / 180;
  return {int(std::floor(P[0])), int(std::floor(P[1] + P[2] * std::tan(e)))};
}

/// The ground point (y = level) whose segment to point light L crosses the
/// billboard at Q: on the line from L through Q, where it reaches y = level.
Vec3 ground_behind(const Vec3& L, double qx, double qy, double level) {
  const double k = (L[1] - level) / (L[1] - qy);
  return {L[0] + k * (qx - L[0]), level, L[2] + k * (0 - L[2])};
}

float at(const Image& img, std::array<int, 2> p) { return img.pixel(p[0], p[1])[0]; }

TEST(ShadowMapRenderer, ReportsItsRenderer) {
  CELFX_GPU_OR_SKIP(r);
  EXPECT_FALSE(r->renderer().empty());
  std::printf("GPU shadow on %s, %s read-back\n", r->renderer().c_str(), r->float_output() ? "float" : "8-bit");
}

TEST(ShadowMapRenderer, RectangleUnderAPointLightBehindLeft) {
  CELFX_GPU_OR_SKIP(r);
  // A 40 x 100 opaque rectangle standing on the ground (level 60); the light
  // behind the billboard (z > 0), up and to the left: the shadow falls in
  // front of it (z < 0), to the right, seen below the ground line.
  const Image caster = rect_caster(Roi(0, 0, 256, 256), Roi(100, 60, 140, 160));
  const Scene scene = [] {
    Scene s = ortho_scene(60);
    s.lights.push_back({LightKind::Point, {40, 300, 200}});
    return s;
  }();
  const Vec3 L = scene.lights[0].position;
  const Roi roi(0, -120, 256, 256);
  const Image out = render(*r, caster, scene, roi);
  // Deep inside: the segments from these pixels cross the middle of the rectangle.
  for (auto q : {std::array<double, 2>{120, 110}, {110, 80}, {130, 140}})
    EXPECT_GT(at(out, pixel_seeing(ground_behind(L, q[0], q[1], 60), 30)), 0.99f) << q[0] << "," << q[1];
  // Outside: crossing 12+ pixels beside, or above, the rectangle.
  for (auto q : {std::array<double, 2>{85, 110}, {155, 110}, {120, 175}})
    EXPECT_LT(at(out, pixel_seeing(ground_behind(L, q[0], q[1], 60), 30)), 0.01f) << q[0] << "," << q[1];
  // Above the ground line the eye sees the ground behind the billboard, on
  // the light's side: lit.
  for (int y = 62; y < 256; y += 16) EXPECT_EQ(out.pixel(200, y)[0], 0.0f);
}

TEST(ShadowMapRenderer, DiscUnderADirectionalLight) {
  CELFX_GPU_OR_SKIP(r);
  // Disc of radius 30 about (128, 120); ground at its lowest row (90). The
  // light travels D = (0.5, -1, -1): the ground point under the disc's
  // centre is Q + 30 D = (143, 90, -30).
  const Image caster = disc_caster(Roi(0, 0, 256, 256), 128, 120, 30);
  Scene scene = ortho_scene(90);
  scene.lights.push_back({LightKind::Directional, {0.5, -1, -1}});
  const Image out = render(*r, caster, scene, Roi(0, 0, 256, 256));
  auto ground_of = [](double qx, double qy) { return Vec3{qx + 0.5 * (qy - 90), 90, -(qy - 90)}; };
  EXPECT_GT(at(out, pixel_seeing(ground_of(128, 120), 30)), 0.99f);
  EXPECT_GT(at(out, pixel_seeing(ground_of(140, 130), 30)), 0.99f);
  EXPECT_LT(at(out, pixel_seeing(ground_of(128 + 40, 120), 30)), 0.01f);
  EXPECT_LT(at(out, pixel_seeing(ground_of(128 - 40, 120), 30)), 0.01f);
  EXPECT_LT(at(out, pixel_seeing(ground_of(128, 160), 30)), 0.01f);
}

TEST(ShadowMapRenderer, DegenerateScenesGiveZerosAndNoNaN) {
  CELFX_GPU_OR_SKIP(r);
  const Roi roi(0, -64, 128, 128);
  const Image caster = rect_caster(Roi(0, 0, 128, 128), Roi(40, 20, 80, 100));
  auto all_zero = [](const Image& img) {
    for (int y = img.bounds().y1; y < img.bounds().y2; ++y)
      for (int x = img.bounds().x1; x < img.bounds().x2; ++x)
        if (img.pixel(x, y)[0] != 0.0f) return false;
    return true;
  };
  Scene below = ortho_scene(20);
  below.lights.push_back({LightKind::Point, {10, 5, 100}});  // under the ground
  EXPECT_TRUE(all_zero(render(*r, caster, below, roi)));
  Scene in_plane = ortho_scene(20);
  in_plane.lights.push_back({LightKind::Point, {10, 200, 0}});  // in the billboard
  in_plane.lights.push_back({LightKind::Directional, {1, -1, 0}});
  EXPECT_TRUE(all_zero(render(*r, caster, in_plane, roi)));
  Scene ok = ortho_scene(20);
  ok.lights.push_back({LightKind::Point, {10, 200, 100}});
  EXPECT_TRUE(all_zero(render(*r, Image(Roi(0, 0, 128, 128), 4), ok, roi)));  // empty alpha
  Scene none = ortho_scene(20);
  EXPECT_TRUE(all_zero(render(*r, caster, none, roi)));  // no light
  // NaN alpha reads as transparent; grazing views give finite values.
  Image nan_caster = caster;
  for (int x = 0; x < 128; ++x) nan_caster.pixel(x, 60)[3] = std::nanf("");
  Scene grazing = ok;
  grazing.camera.elevation_deg = 0.01;
  grazing.camera.fov_deg = 60;
  const Image out = render(*r, nan_caster, grazing, roi);
  for (int y = roi.y1; y < roi.y2; ++y)
    for (int x = roi.x1; x < roi.x2; ++x) ASSERT_TRUE(std::isfinite(out.pixel(x, y)[0]));
  // Infinite alpha reads as 0 too (the CPU path's rule).
  Image inf_caster = caster;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x)
      if (inf_caster.pixel(x, y)[3] > 0) inf_caster.pixel(x, y)[3] = INFINITY;
  EXPECT_TRUE(all_zero(render(*r, inf_caster, ok, roi)));
  // A camera that is not finite is a parameter error.
  Scene bad = ok;
  bad.camera.elevation_deg = std::nan("");
  Image dst(roi, 1);
  EXPECT_EQ(r->render(dst.view(), caster.cview(), bad, roi).code(), StatusCode::BadParam);
}

TEST(ShadowMapRenderer, WritesOnlyChannelZeroInsideTheRoi) {
  CELFX_GPU_OR_SKIP(r);
  const Image caster = rect_caster(Roi(0, 0, 128, 128), Roi(40, 20, 80, 100));
  Scene s = ortho_scene(20);
  s.lights.push_back({LightKind::Point, {10, 200, 100}});
  Image dst(Roi(0, -64, 128, 128), 3);
  for (int y = -64; y < 128; ++y)
    for (int x = 0; x < 128; ++x) dst.pixel(x, y)[0] = dst.pixel(x, y)[1] = dst.pixel(x, y)[2] = 7.0f;
  const Roi roi(10, -40, 100, 10);
  ASSERT_TRUE(r->render(dst.view(), caster.cview(), s, roi).is_ok());
  const Image whole = render(*r, caster, s, Roi(0, -64, 128, 128));
  for (int y = -64; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const float* p = dst.pixel(x, y);
      EXPECT_EQ(p[0], roi.contains(x, y) ? whole.pixel(x, y)[0] : 7.0f);
      EXPECT_EQ(p[1], 7.0f);
      EXPECT_EQ(p[2], 7.0f);
    }
}

Scene busy_scene() {
  Scene s;
  s.camera.fov_deg = 40;
  s.camera.elevation_deg = 25;
  s.camera.centre_x = 100;
  s.camera.centre_y = 100;
  s.ground.level = 30;
  s.lights.push_back({LightKind::Point, {-50, 260, 180}});
  s.lights.push_back({LightKind::Directional, {-0.3, -1, 0.8}});
  return s;
}

TEST(ShadowMapRenderer, SamePixelsOnEveryRenderTiledOrNotOnAnyThread) {
  CELFX_GPU_OR_SKIP(r);
  const Image caster = disc_caster(Roi(0, 0, 200, 200), 100, 80, 50);
  const Scene s = busy_scene();
  const Roi roi(-40, -90, 260, 200);
  const Image a = render(*r, caster, s, roi);
  const Image b = render(*r, caster, s, roi);
  ASSERT_EQ(0, std::memcmp(a.data(), b.data(), a.npixels_bytes()));
  r->set_max_tile(64);  // 5 x 5 tiles, some partial
  const Image tiled = render(*r, caster, s, roi);
  r->set_max_tile(0);
  EXPECT_EQ(0, std::memcmp(a.data(), tiled.data(), a.npixels_bytes()));
  std::vector<Image> outs(4, Image(roi, 1));
  std::vector<std::thread> threads;
  for (Image& o : outs)
    threads.emplace_back([&, po = &o] { EXPECT_TRUE(r->render(po->view(), caster.cview(), s, roi).is_ok()); });
  for (std::thread& t : threads) t.join();
  for (const Image& o : outs) EXPECT_EQ(0, std::memcmp(a.data(), o.data(), a.npixels_bytes()));
}

TEST(ShadowMapRenderer, ManyLightsAverageInBatches) {
  CELFX_GPU_OR_SKIP(r);
  // 12 overhead-style lights (more than one pass holds): the result is the
  // mean of the single-light renders.
  const Image caster = rect_caster(Roi(0, 0, 160, 160), Roi(60, 30, 100, 130));
  Scene s = ortho_scene(30);
  for (int i = 0; i < 12; ++i) {
    const double a = 2 * kPi * i / 12;
    s.lights.push_back({LightKind::Point, {80 + 40 * std::cos(a), 400, 120 + 40 * std::sin(a)}});
  }
  const Roi roi(0, -60, 160, 160);
  const Image all = render(*r, caster, s, roi);
  Image mean(roi, 1);
  for (const Light& l : s.lights) {
    Scene one = s;
    one.lights = {l};
    const Image o = render(*r, caster, one, roi);
    for (int64_t i = 0; i < roi.npixels(); ++i) mean.data()[i] += o.data()[i] / 12.0f;
  }
  double max_diff = 0;
  for (int64_t i = 0; i < roi.npixels(); ++i) max_diff = std::max(max_diff, double(std::abs(all.data()[i] - mean.data()[i])));
  EXPECT_LT(max_diff, r->float_output() ? 1e-5 : 12.0 / 255);
}

}  // namespace
