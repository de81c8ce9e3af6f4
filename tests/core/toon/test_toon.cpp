// SPDX-License-Identifier: Apache-2.0
// Toon shading (§4.1.41) and its lights (§4.1.42) on analytic sphere normals.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/toon/toon.h"

using namespace celfx;
using namespace celfx::toon;

namespace {

constexpr int kSize = 64;
constexpr double kC = 32, kR = 28;

Image sphere() {
  Image n(Roi(0, 0, kSize, kSize), 4);
  sphere_normals(n.view(), kC, kC, kR);
  return n;
}

// White flats covering the disc (premultiplied RGBA).
Image disc_flats(const Image& normals, float r = 1, float g = 1, float b = 1) {
  Image f(normals.bounds(), 4);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float a = normals.pixel(x, y)[3];
      float* p = f.pixel(x, y);
      p[0] = r * a, p[1] = g * a, p[2] = b * a, p[3] = a;
    }
  return f;
}

Light directional(double x, double y, double z, double w = 1) {
  Light l;
  l.kind = LightKind::Directional;
  l.direction = {x, y, z};
  l.weight = w;
  return l;
}

ShadeParams params_with(std::vector<Light> lights) {
  ShadeParams p;
  p.lights = std::move(lights);
  p.highlight.style = HighlightStyle::Off;
  p.ramp.softness = 0;
  return p;
}

struct Mattes {
  Image shaded, shade, highlight;
};

Mattes shade_disc(const ShadeParams& p, const Image& normals, const Image& flats, int nthreads = 1) {
  Mattes m{Image(normals.bounds(), 4), Image(normals.bounds(), 1), Image(normals.bounds(), 1)};
  ShadeInputs in;
  in.normals = normals.cview();
  in.flats = flats.cview();
  EXPECT_TRUE(toon_shade({m.shaded.view(), m.shade.view(), m.highlight.view()}, in, p, {}, nthreads));
  return m;
}

}  // namespace

TEST(Toon, DirectionalFromTheLeftShadesTheRightHalf) {
  const Image n = sphere();
  const Image f = disc_flats(n);
  ShadeParams p = params_with({directional(-1, 0, 0)});
  p.ramp.shade_threshold = 0;
  const Mattes m = shade_disc(p, n, f);
  int left_shaded = 0, right_lit = 0, inside = 0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (n.pixel(x, y)[3] == 0) {
        EXPECT_EQ(m.shade.pixel(x, y)[0], 0.0f) << "zero outside the character";
        EXPECT_EQ(m.shaded.pixel(x, y)[3], 0.0f);
        continue;
      }
      ++inside;
      const bool shaded = m.shade.pixel(x, y)[0] > 0.5f;
      if (x + 0.5 < kC && shaded) ++left_shaded;
      if (x + 0.5 > kC && !shaded) ++right_lit;
      // Shade darkens by the tint; the base is the flat colour.
      const float expect = shaded ? p.ramp.shade_tint[0] : 1.0f;
      EXPECT_FLOAT_EQ(m.shaded.pixel(x, y)[0], expect);
    }
  EXPECT_GT(inside, 2000);
  EXPECT_EQ(left_shaded, 0);
  EXPECT_EQ(right_lit, 0);
}

TEST(Toon, SpotCutOffClipsTheLitArea) {
  // A spot high in front of the disc's centre aiming at it: the lit area is a
  // disc of radius d * tan(cutoff) around the aim point.
  Light spot;
  spot.kind = LightKind::Spot;
  spot.position = {kC, kC, 100};
  spot.target = {kC, kC, 0};
  spot.cutoff_deg = 8;  // radius 100 tan 8 = 14 px
  const Vec3 up{0, 0, 1};
  EXPECT_NEAR(light_coordinate({spot}, up, {kC, kC, 0}), 1.0, 1e-12);
  EXPECT_NEAR(light_coordinate({spot}, up, {kC + 13.5, kC, 0}), std::cos(std::atan(0.135)), 1e-9);
  EXPECT_EQ(light_coordinate({spot}, up, {kC + 14.6, kC, 0}), 0.0) << "outside the cut-off s is 0";
  // A falloff ramps s to 0 towards the cut-off instead of cutting it.
  spot.falloff_deg = 4;
  const double mid = light_coordinate({spot}, up, {kC + 100 * std::tan(6 * M_PI / 180), kC, 0});
  EXPECT_GT(mid, 0.2);
  EXPECT_LT(mid, 0.8);

  // Through the image: only pixels within the cone are lit.
  spot.falloff_deg = 0;
  Image flat_n(Roi(0, 0, kSize, kSize), 3);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) flat_n.pixel(x, y)[2] = 1;
  Image f(flat_n.bounds(), 4);
  for (int i = 0; i < kSize * kSize * 4; ++i) f.data()[i] = 1;
  const Mattes m = shade_disc(params_with({spot}), flat_n, f);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const double r = std::hypot(x + 0.5 - kC, y + 0.5 - kC);
      if (r < 13) {
        EXPECT_EQ(m.shade.pixel(x, y)[0], 0.0f) << x << "," << y;
      } else if (r > 15) {
        EXPECT_EQ(m.shade.pixel(x, y)[0], 1.0f) << x << "," << y;
      }
    }
}

TEST(Toon, DirectionalLightsAverageByWeight) {
  const Vec3 n{0.6, 0, 0.8};
  const Light a = directional(1, 0, 0, 3), b = directional(0, 0, 1, 1);
  EXPECT_NEAR(light_coordinate({a, b}, n, {}), (3 * 0.6 + 1 * 0.8) / 4, 1e-12);
  EXPECT_NEAR(light_coordinate({a}, n, {}), 0.6, 1e-12);
  const Light c = directional(-1, 0, 0, 0);
  EXPECT_NEAR(light_coordinate({a, b, c}, n, {}), (3 * 0.6 + 0.8) / 4, 1e-12) << "weight 0 does not count";
  // Several spots: the largest s wins.
  Light s1, s2;
  s1.kind = s2.kind = LightKind::Spot;
  s1.position = {100, 0, 100}, s1.target = {0, 0, 0}, s1.cutoff_deg = 90;
  s2.position = {0, 0, 100}, s2.target = {0, 0, 0}, s2.cutoff_deg = 90;
  const double e1 = light_coordinate({s1}, n, {}), e2 = light_coordinate({s2}, n, {});
  EXPECT_NEAR(light_coordinate({s1, s2}, n, {}), std::max(e1, e2), 1e-12);
  EXPECT_NEAR(light_coordinate({s2, s1}, n, {}), std::max(e1, e2), 1e-12);
}

TEST(Toon, PointLightFallsOffWithTheAngleToThePoint) {
  Light pt;
  pt.kind = LightKind::Point;
  pt.position = {10, 20, 30};
  const Vec3 up{0, 0, 1};
  EXPECT_NEAR(light_coordinate({pt}, up, {10, 20, 0}), 1.0, 1e-12) << "right below it";
  EXPECT_NEAR(light_coordinate({pt}, up, {50, 20, 0}), 30.0 / 50.0, 1e-12) << "3-4-5 triangle";
  EXPECT_NEAR(light_coordinate({pt}, up, {10, 20, 10}), 1.0, 1e-12) << "height moves the surface point";
  // A point light and a directional one: the larger s.
  const Light dir = directional(0, 0, -1);
  EXPECT_NEAR(light_coordinate({dir, pt}, up, {50, 20, 0}), 0.6, 1e-12);
}

TEST(Toon, RelitSphereNormalsGiveTheAnalyticAnswer) {
  // Light direction L; a pixel is shade exactly where N·L < threshold.
  const Image n = sphere();
  const Image f = disc_flats(n, 0.8f, 0.5f, 0.2f);
  const Light key = directional(-0.5, 0.5, 0.7);
  ShadeParams p = params_with({key});
  p.ramp.shade_threshold = 0.3;
  const Mattes m1 = shade_disc(p, n, f, 1);
  const Mattes m4 = shade_disc(p, n, f, 4);
  const double ll = std::sqrt(0.25 + 0.25 + 0.49);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const float* np = n.pixel(x, y);
      if (np[3] == 0) continue;
      const double s = (-0.5 * np[0] + 0.5 * np[1] + 0.7 * np[2]) / ll;
      if (std::fabs(s - 0.3) < 1e-4) continue;
      EXPECT_EQ(m1.shade.pixel(x, y)[0], s < 0.3 ? 1.0f : 0.0f) << x << "," << y;
      const float expect_g = s < 0.3 ? 0.5f * p.ramp.shade_tint[1] : 0.5f;
      EXPECT_FLOAT_EQ(m1.shaded.pixel(x, y)[1], expect_g);
    }
  EXPECT_EQ(0, std::memcmp(m1.shaded.data(), m4.shaded.data(), m1.shaded.npixels_bytes())) << "thread count";
}

TEST(Toon, DefaultRampBandsAndThresholds) {
  RampParams r;
  r.softness = 0;
  r.line_threshold = 0.1;
  const std::array<float, 3> flat{0.5f, 0.4f, 0.3f};
  float sh = -1, hl = -1;
  auto c = default_ramp(r, flat, r.shade_threshold - 0.01, 0.5, &sh, &hl);
  EXPECT_EQ(sh, 1.0f);
  EXPECT_EQ(hl, 0.0f);
  EXPECT_FLOAT_EQ(c[0], 0.5f * r.shade_tint[0]);
  c = default_ramp(r, flat, 0.5 * (r.shade_threshold + r.highlight_threshold), 0.5, &sh, &hl);
  EXPECT_EQ(sh, 0.0f);
  EXPECT_EQ(hl, 0.0f);
  EXPECT_EQ(c, flat) << "base band is the flat colour";
  c = default_ramp(r, flat, r.highlight_threshold + 0.01, 0.5, &sh, &hl);
  EXPECT_EQ(hl, 1.0f);
  EXPECT_FLOAT_EQ(c[2], 0.3f + (r.highlight_tint[2] - 0.3f) * float(r.highlight_strength));
  c = default_ramp(r, flat, 0.5, 0.05);
  EXPECT_EQ(c, r.line_colour) << "t below the line threshold: contour line";
  // Softness: a smooth edge, half way at the threshold.
  r.softness = 0.1;
  default_ramp(r, flat, r.shade_threshold, 0.5, &sh);
  EXPECT_NEAR(sh, 0.5f, 1e-6);
}

TEST(Toon, RampImageIsIndexedBySAndT) {
  // 4x2 texture: columns = s bands, rows = t (bottom row t < 0.5).
  Image tex(Roi(0, 0, 4, 2), 4);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      float* p = tex.pixel(x, y);
      p[0] = float(x) / 3, p[1] = float(y), p[2] = 0.25f, p[3] = 1;
    }
  auto c = ramp_lookup(tex.cview(), -1, 0);
  EXPECT_FLOAT_EQ(c[0], 0.0f);
  EXPECT_FLOAT_EQ(c[1], 0.0f);
  c = ramp_lookup(tex.cview(), 1, 1);
  EXPECT_FLOAT_EQ(c[0], 1.0f);
  EXPECT_FLOAT_EQ(c[1], 1.0f);
  c = ramp_lookup(tex.cview(), -0.5 + 0.25, 0.5);  // u = 0.375: texel centres 1 and 2 → x 1
  EXPECT_NEAR(c[0], 1.0f / 3, 1e-6);
  EXPECT_NEAR(c[1], 0.5f, 1e-6);

  // Multiply applies the texture to the flats; NaN in the texture is refused.
  const Image n = sphere();
  const Image f = disc_flats(n, 0.5f, 0.5f, 0.5f);
  ShadeParams p = params_with({directional(1, 0, 0)});
  Image out(n.bounds(), 4);
  ShadeInputs in;
  in.normals = n.cview();
  in.flats = f.cview();
  in.ramp = tex.cview();
  ASSERT_TRUE(toon_shade({out.view(), {}, {}}, in, p));
  EXPECT_FLOAT_EQ(out.pixel(int(kC), int(kC))[2], 0.5f * 0.25f);
  tex.pixel(1, 1)[0] = NAN;
  const Status s = toon_shade({out.view(), {}, {}}, in, p);
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  EXPECT_NE(s.message().find("ramp"), std::string::npos);
}

TEST(Toon, StylisedHighlightMovesSplitsAndCrescents) {
  const Image n = sphere();
  const Image f = disc_flats(n);
  ShadeParams p = params_with({directional(0, 0, 1)});
  p.highlight.style = HighlightStyle::Stylised;
  p.highlight.size = 0.05;
  p.highlight.softness = 0;
  auto centroid = [&](const Image& hl, double& cx, double& cy) {
    double sw = 0;
    cx = cy = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const double w = hl.pixel(x, y)[0];
        sw += w, cx += w * (x + 0.5), cy += w * (y + 0.5);
      }
    if (sw > 0) cx /= sw, cy /= sw;
    return sw;
  };
  double cx, cy;
  const double area0 = centroid(shade_disc(p, n, f).highlight, cx, cy);
  EXPECT_GT(area0, 50);
  EXPECT_NEAR(cx, kC, 0.5) << "light from the eye: centred highlight";
  EXPECT_NEAR(cy, kC, 0.5);
  p.highlight.translate_u = 0.3;
  centroid(shade_disc(p, n, f).highlight, cx, cy);
  EXPECT_GT(cx, kC + 3) << "translate u moves it right";
  EXPECT_NEAR(cy, kC, 0.5);
  p.highlight.translate_u = 0;
  p.highlight.split_u = 0.4;
  const Mattes split = shade_disc(p, n, f);
  EXPECT_EQ(split.highlight.pixel(int(kC), int(kC))[0], 0.0f) << "split: gap in the middle";
  centroid(split.highlight, cx, cy);
  EXPECT_NEAR(cx, kC, 0.5) << "symmetric halves";
  p.highlight.split_u = 0;
  p.highlight.square = 1;
  const double area_sq = centroid(shade_disc(p, n, f).highlight, cx, cy);
  EXPECT_NEAR(area_sq / area0, 4 / M_PI, 0.15) << "squared: the circle's circumscribed square";
  EXPECT_NEAR(cx, kC, 0.5);
  p.highlight.square = 0;
  p.highlight.crescent_u = 0.15;
  const double area_c = centroid(shade_disc(p, n, f).highlight, cx, cy);
  EXPECT_LT(area_c, 0.8 * area0) << "crescent cuts a bite";
  EXPECT_GT(area_c, 0.05 * area0);
  EXPECT_LT(cx, kC - 1) << "bite taken on the right leaves the left rim";
}

TEST(Toon, LinesAreDrawnOverAndBadInputsNamed) {
  const Image n = sphere();
  const Image f = disc_flats(n);
  Image lines(n.bounds(), 4);
  lines.pixel(kSize / 2, kSize / 2)[3] = 1;  // a black line pixel
  lines.pixel(2, 2)[3] = 1;                  // outside the character
  Image out(n.bounds(), 4);
  ShadeInputs in;
  in.normals = n.cview();
  in.flats = f.cview();
  in.lines = lines.cview();
  const ShadeParams p = params_with({directional(-1, 1, 1)});
  ASSERT_TRUE(toon_shade({out.view(), {}, {}}, in, p));
  EXPECT_EQ(out.pixel(kSize / 2, kSize / 2)[0], 0.0f);
  EXPECT_EQ(out.pixel(kSize / 2, kSize / 2)[3], 1.0f);
  EXPECT_EQ(out.pixel(2, 2)[3], 1.0f);
  Image bad = image_copy(n.cview());
  bad.pixel(30, 30)[1] = NAN;
  in.normals = bad.cview();
  Status s = toon_shade({out.view(), {}, {}}, in, p);
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  EXPECT_NE(s.message().find("normals"), std::string::npos);
  EXPECT_FALSE(validate(params_with({})));
  EXPECT_FALSE(validate(params_with({directional(0, 0, 0)})));
}

TEST(Toon, OrientationColourWheel) {
  auto near3 = [](std::array<float, 3> c, float r, float g, float b) {
    EXPECT_NEAR(c[0], r, 1e-6);
    EXPECT_NEAR(c[1], g, 1e-6);
    EXPECT_NEAR(c[2], b, 1e-6);
  };
  near3(orientation_colour(1, 0), 1, 0, 0);
  near3(orientation_colour(std::cos(2 * M_PI / 3), std::sin(2 * M_PI / 3)), 0, 1, 0);
  near3(orientation_colour(std::cos(4 * M_PI / 3), std::sin(4 * M_PI / 3)), 0, 0, 1);
  near3(orientation_colour(0, 0), 1, 1, 1);
  near3(orientation_colour(0.5, 0), 1, 0.5f, 0.5f);
  near3(orientation_colour(-3, 0), 0, 1, 1);
}

TEST(Toon, BandHighlightAndReplacingRamp) {
  const Image n = sphere();
  const Image f = disc_flats(n, 0.9f, 0.6f, 0.3f);
  ShadeParams p = params_with({directional(0, 0, 1)});
  p.highlight.style = HighlightStyle::Band;
  p.ramp.highlight_threshold = 0.9;
  const Mattes m = shade_disc(p, n, f);
  // s = N.z: highlight inside radius sqrt(1 - 0.81) R = 0.436 R.
  EXPECT_EQ(m.highlight.pixel(int(kC), int(kC))[0], 1.0f);
  EXPECT_EQ(m.highlight.pixel(int(kC + 0.3 * kR), int(kC))[0], 1.0f);
  EXPECT_EQ(m.highlight.pixel(int(kC + 0.6 * kR), int(kC))[0], 0.0f);
  p.highlight.style = HighlightStyle::Off;
  EXPECT_EQ(shade_disc(p, n, f).highlight.pixel(int(kC), int(kC))[0], 0.0f);

  // Replace: the texture's colour whatever the flats.
  Image tex(Roi(0, 0, 2, 2), 4);
  for (int i = 0; i < 4; ++i) {
    float* t = tex.data() + 4 * i;
    t[0] = 0.2f, t[1] = 0.3f, t[2] = 0.4f, t[3] = 1;
  }
  p.ramp.apply = RampApply::Replace;
  Image out(n.bounds(), 4);
  ShadeInputs in;
  in.normals = n.cview();
  in.flats = f.cview();
  in.ramp = tex.cview();
  ASSERT_TRUE(toon_shade({out.view(), {}, {}}, in, p));
  EXPECT_FLOAT_EQ(out.pixel(int(kC), int(kC))[1], 0.3f);
  EXPECT_EQ(out.pixel(1, 1)[3], 0.0f) << "outside the character";
}
