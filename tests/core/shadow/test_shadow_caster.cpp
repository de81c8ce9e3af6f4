// SPDX-License-Identifier: Apache-2.0
// render_shadow_caster: the three layers, each parameter's effect through
// the whole pipeline, bad input, regions, tiles and threads.
#include <gtest/gtest.h>

#include <atomic>

#include "core/shadow/alpha_analysis.h"
#include "core/shadow/shadow_caster.h"
#include "shadow_test_util.h"

using namespace celfx;
using namespace celfx::shadow;
using namespace celfx::shadow::testing;

namespace {

const Roi kDisplay(0, 0, 240, 180);

struct Frame {
  Image character, background, objects;
  ShadowCasterInputs in;
};

// A figure of RGBA premultiplied (RGB = A / 2) standing at y = feet.
Frame frame(double cx, double feet, bool background = true) {
  Frame f;
  f.character = figure_alpha(kDisplay, cx, feet, 18, 45, 4);
  f.in.character = f.character.cview();
  if (background) {
    f.background = Image(kDisplay, 4);
    for (int y = 0; y < 180; ++y)
      for (int x = 0; x < 240; ++x) {
        const float bg[4] = {0.2f, 0.4f, 0.6f, 1.0f};
        std::copy_n(bg, 4, f.background.pixel(x, y));
      }
    f.in.background = f.background.cview();
  }
  f.in.display_window = kDisplay;
  f.in.analysis = analyse_alpha(f.character.cview(), 3);
  return f;
}

ShadowCasterParams params() {
  ShadowCasterParams p;
  p.light.azimuth_deg = 20;
  p.light.elevation_deg = 40;
  p.light.distance = 600;
  p.camera.fov_deg = 0;
  p.camera.elevation_deg = 30;
  return p;
}

struct Layers {
  Image shadow, character, comp;
  explicit Layers(const Roi& r) : shadow(r, 4), character(r, 4), comp(r, 4) {}
  ShadowCasterOutputs views() { return {shadow.view(), character.view(), comp.view()}; }
};

Layers render(const Frame& f, const ShadowCasterParams& p, const Roi& window = kDisplay, int nthreads = 1) {
  Layers l(window);
  ShadowCasterOutputs o = l.views();
  const Status s = render_shadow_caster(o, f.in, p, window, nthreads);
  EXPECT_TRUE(s.is_ok()) << s.message();
  return l;
}

float max_alpha(const Image& shadow) {
  float m = 0;
  for (int y = shadow.bounds().y1; y < shadow.bounds().y2; ++y)
    for (int x = shadow.bounds().x1; x < shadow.bounds().x2; ++x) m = std::max(m, shadow.pixel(x, y)[3]);
  return m;
}

}  // namespace

TEST(ShadowCaster, LayersAreComposedAsDocumented) {
  const Frame f = frame(120, 30);
  ShadowCasterParams p = params();
  p.colour = {0.1f, 0.2f, 0.3f};
  p.opacity.initial = 0.8;
  p.blur_sigma = 2;
  const Layers l = render(f, p);
  int shadowed = 0;
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 240; ++x) {
      const float* s = l.shadow.pixel(x, y);
      const float* c = f.character.pixel(x, y);
      const float* b = f.background.pixel(x, y);
      const float a = s[3];
      ASSERT_GE(a, 0.0f);
      ASSERT_LE(a, 0.8f + 1e-6f);
      shadowed += a > 0.5f;
      for (int i = 0; i < 3; ++i) ASSERT_FLOAT_EQ(s[i], p.colour[size_t(i)] * a);
      for (int i = 0; i < 4; ++i) ASSERT_EQ(l.character.pixel(x, y)[i], c[i]);
      for (int i = 0; i < 4; ++i)
        ASSERT_NEAR(l.comp.pixel(x, y)[i], c[i] + (1 - c[3]) * (s[i] + (1 - a) * b[i]), 1e-6) << x << "," << y;
    }
  EXPECT_GT(shadowed, 300);
}

TEST(ShadowCaster, WithoutBackgroundCompIsCharacterOverShadow) {
  const Frame f = frame(120, 30, false);
  const Layers l = render(f, params());
  for (int y = 0; y < 180; ++y)
    for (int x = 0; x < 240; ++x) {
      const float* s = l.shadow.pixel(x, y);
      const float* c = f.character.pixel(x, y);
      for (int i = 0; i < 4; ++i) ASSERT_NEAR(l.comp.pixel(x, y)[i], c[i] + (1 - c[3]) * s[i], 1e-6);
    }
  EXPECT_GT(max_alpha(l.shadow), 0.9f);
}

TEST(ShadowCaster, EmptyAlphaGivesNoShadowAndNoError) {
  Frame f = frame(120, 30);
  f.character = Image(kDisplay, 4);
  f.in.character = f.character.cview();
  f.in.analysis = analyse_alpha(f.character.cview(), 3);
  const Layers l = render(f, params());
  EXPECT_EQ(max_alpha(l.shadow), 0.0f);
  EXPECT_TRUE(same_pixels(l.comp, f.background));
}

TEST(ShadowCaster, NanAlphaStaysOutOfTheShadow) {
  Frame f = frame(120, 30);
  f.character.pixel(120, 60)[3] = NAN;
  f.character.pixel(121, 60)[3] = INFINITY;
  f.in.analysis = analyse_alpha(f.character.cview(), 3);
  ShadowCasterParams p = params();
  p.simplification_sigma = 3;
  p.blur_sigma = 4;
  const Layers l = render(f, p);
  EXPECT_TRUE(all_finite(l.shadow));
  EXPECT_GT(max_alpha(l.shadow), 0.5f);
}

// Eq. 4.3 through the pipeline: a silhouette lifted h above the reference
// ground casts a shadow of opacity Iv (1 - h / (top - ground)).
TEST(ShadowCaster, OpacityFollowsEquation43ForALiftedSilhouette) {
  ShadowCasterParams p = params();
  p.opacity.initial = 0.9;
  for (double h : {0.0, 20.0, 45.0}) {
    Frame f = frame(120, 20 + h);
    f.in.reference_ground_level = 20;
    const float expected = float(0.9 * (1 - h / (180 - 20)));
    EXPECT_NEAR(max_alpha(render(f, p).shadow), expected, 1e-5) << "lifted " << h;
  }
  p.opacity.auto_distance = false;
  p.opacity.manual_distance = 0.5;
  Frame f = frame(120, 65);
  f.in.reference_ground_level = 20;
  EXPECT_NEAR(max_alpha(render(f, p).shadow), 0.45f, 1e-5) << "manual distance";
}

// The blur (eq. 4.4) widens the shadow's edge ramp to 2.563 sigma (the
// projected edge's own ramp added in quadrature).
TEST(ShadowCaster, BlurWidensTheEdgeRampByTheExpectedAmount) {
  Frame f = frame(120, 30, false);
  f.character = Image(kDisplay, 4);
  for (int y = 30; y < 90; ++y)
    for (int x = 100; x < 140; ++x) f.character.pixel(x, y)[3] = 1.0f;
  f.in.character = f.character.cview();
  f.in.analysis = analyse_alpha(f.character.cview(), 3);
  // Orthographic at 45 degrees, light travelling (0, -1, 2): the shadow is
  // the box stretched upwards, with vertical side edges.
  ShadowCasterParams p = params();
  p.camera.elevation_deg = 45;
  p.light.kind = LightKind::Directional;
  p.light.azimuth_deg = 0;
  p.light.elevation_deg = std::atan(0.5) * 180 / 3.14159265358979;
  auto ramp = [&](double sigma) {
    p.blur_sigma = sigma;
    const Layers l = render(f, p, Roi(0, 0, 240, 180));
    std::vector<double> row;
    for (int x = 60; x < 121; ++x) row.push_back(l.shadow.pixel(x, 120)[3]);
    return ramp_10_90(row);
  };
  const double w0 = ramp(0);
  EXPECT_LT(w0, 1.5);
  for (double sigma : {3.0, 8.0}) {
    const double expected = std::sqrt(w0 * w0 + std::pow(2.5631 * sigma, 2));
    EXPECT_NEAR(ramp(sigma), expected, 0.05 * expected) << "sigma " << sigma;
  }
}

TEST(ShadowCaster, RaisingTheLightShortensTheShadow) {
  const Frame f = frame(120, 30, false);
  ShadowCasterParams p = params();
  p.light.azimuth_deg = 0;
  int last = 1 << 30;
  for (double el : {25.0, 35.0, 50.0, 70.0}) {
    p.light.elevation_deg = el;
    Layers l = render(f, p, Roi(0, 0, 240, 600));
    const int top = support_of(l.shadow, 3, 0.05f).y2;
    EXPECT_LT(top, last) << "elevation " << el;
    last = top;
  }
}

TEST(ShadowCaster, LightBelowTheGroundCastsNoShadow) {
  const Frame f = frame(120, 30);
  ShadowCasterParams p = params();
  p.light.elevation_deg = -10;
  EXPECT_EQ(max_alpha(render(f, p).shadow), 0.0f);
}

// A light straight above: the overhead virtual lights put the shadow under
// the character, and it follows the character across the frame.
TEST(ShadowCaster, OverheadShadowFollowsTheCharacter) {
  ShadowCasterParams p = params();
  p.light.elevation_deg = 90;
  p.light.distance = 2000;
  const Layers a = render(frame(110, 30), p);
  const auto ca = centroid_of(a.shadow, 3);
  EXPECT_NEAR(ca[0], 110, 1.0);
  EXPECT_GT(mass_of(a.shadow, 3), 30.0);
  const Layers b = render(frame(135, 30), p);
  EXPECT_NEAR(centroid_of(b.shadow, 3)[0] - ca[0], 25, 0.5);
  p.overhead.count = 0;
  EXPECT_EQ(max_alpha(render(frame(120, 30), p).shadow), 0.0f) << "the thesis' peculiar case";
}

// Every stage on; the same pixels for 1 and 2 threads and for tiles.
TEST(ShadowCaster, SamePixelsForAnyTileAndThreadCount) {
  Frame f = frame(110, 25);
  f.objects = box_alpha(kDisplay, Roi(150, 40, 230, 170));
  f.in.objects = {ObjectMatte{f.objects.cview(), 0}};
  ShadowCasterParams p = params();
  p.camera.fov_deg = 35;
  p.light.azimuth_deg = -35;
  p.simplification_sigma = 4;
  p.blur_sigma = 3;
  p.softness.light_size = 40;
  p.softness.max_sigma = 12;
  p.lag = {1.0, 0.4, 1.5, 4, 0.7};
  p.range = {10, 80, 0.6};
  p.object_depths = {30};
  const Layers whole = render(f, p, kDisplay, 1);
  EXPECT_GT(max_alpha(whole.shadow), 0.3f);
  const Layers two = render(f, p, kDisplay, 2);
  EXPECT_TRUE(same_pixels(whole.shadow, two.shadow));
  EXPECT_TRUE(same_pixels(whole.comp, two.comp));
  for (const Roi& tile : {Roi(0, 0, 120, 90), Roi(120, 90, 240, 180), Roi(97, 13, 211, 61), Roi(0, 150, 240, 151)}) {
    const Layers t = render(f, p, tile, 2);
    EXPECT_TRUE(same_pixels_over(whole.shadow, t.shadow, tile)) << tile;
    EXPECT_TRUE(same_pixels_over(whole.comp, t.comp, tile)) << tile;
    EXPECT_TRUE(same_pixels_over(whole.character, t.character, tile)) << tile;
  }
}

TEST(ShadowCaster, RegionOfDefinitionHoldsTheShadow) {
  const Frame f = frame(120, 30, false);
  ShadowCasterParams p = params();
  p.blur_sigma = 5;
  p.lag = {-1.0, 1.0, 2.0, 5, 0.8};
  for (double el : {15.0, 30.0, 60.0}) {
    p.light.elevation_deg = el;
    const Roi rod = shadow_caster_region_of_definition(p, f.in);
    const Roi big(-240, -180, 480, 360);
    const Layers l = render(f, p, big);
    const Roi sup = support_of(l.shadow, 3);
    EXPECT_FALSE(sup.empty());
    EXPECT_TRUE(rod.contains(sup)) << rod << " vs " << sup;
    EXPECT_TRUE(rod.contains(kDisplay));
  }
}

TEST(ShadowCaster, RegionsOfInterestHoldWhatTheRenderReads) {
  const Frame f = frame(100, 30);
  ShadowCasterParams p = params();
  p.simplification_sigma = 5;
  p.blur_sigma = 3;
  const Roi window(120, 60, 200, 140);
  const ShadowCasterRegionsOfInterest r = shadow_caster_regions_of_interest(p, f.in, window);
  EXPECT_EQ(r.character, kDisplay);
  EXPECT_FALSE(r.caster.empty());
  Frame g = frame(100, 30);
  g.in.character = f.character.cview().cropped(roi_union(r.caster, window));
  g.in.background = f.background.cview().cropped(r.background);
  const Layers a = render(f, p, window), b = render(g, p, window);
  EXPECT_TRUE(same_pixels(a.shadow, b.shadow));
  EXPECT_TRUE(same_pixels(a.comp, b.comp));
}

TEST(ShadowCaster, MismatchedBackgroundSizeIsDefined) {
  Frame f = frame(120, 30);
  const Image small = image_copy(f.background.cview().cropped(Roi(0, 0, 100, 100)));
  f.in.background = small.cview();
  const Layers l = render(f, params());
  // Outside the plate the comp is character over shadow.
  const float* s = l.shadow.pixel(200, 150);
  const float* c = f.character.pixel(200, 150);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(l.comp.pixel(200, 150)[i], c[i] + (1 - c[3]) * s[i], 1e-6);
}

TEST(ShadowCaster, AbortStopsTheRender) {
  const Frame f = frame(120, 30);
  ShadowCasterParams p = params();
  p.blur_sigma = 3;
  Layers l(kDisplay);
  ShadowCasterOutputs o = l.views();
  EXPECT_EQ(render_shadow_caster(o, f.in, p, kDisplay, 1, [] { return true; }).code(), StatusCode::Aborted);
  std::atomic<int> polls{0};
  EXPECT_EQ(render_shadow_caster(o, f.in, p, kDisplay, 1, [&] { return ++polls > 2; }).code(), StatusCode::Aborted);
  polls = 0;
  EXPECT_TRUE(render_shadow_caster(o, f.in, p, kDisplay, 1, [&] { return ++polls < 0; }).is_ok());
  EXPECT_GT(polls.load(), 3) << "polled between stages and row blocks";
}

TEST(ShadowCaster, RejectsBadInputAndParameters) {
  Frame f = frame(120, 30);
  Layers l(kDisplay);
  ShadowCasterOutputs o = l.views();
  ShadowCasterParams p = params();
  p.blur_sigma = -1;
  Status s = render_shadow_caster(o, f.in, p, kDisplay);
  EXPECT_EQ(s.code(), StatusCode::BadParam);
  EXPECT_NE(s.message().find("blur"), std::string::npos) << s.message();
  p = params();
  p.light.azimuth_deg = NAN;
  EXPECT_EQ(render_shadow_caster(o, f.in, p, kDisplay).code(), StatusCode::BadParam);
  p = params();
  const Image rgb(kDisplay, 3);
  ShadowCasterInputs bad = f.in;
  bad.background = rgb.cview();
  EXPECT_EQ(render_shadow_caster(o, bad, p, kDisplay).code(), StatusCode::BadInput);
  bad = f.in;
  bad.character = ConstImageView();
  s = render_shadow_caster(o, bad, p, kDisplay);
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  EXPECT_NE(s.message().find("Character"), std::string::npos) << s.message();
  Layers small(Roi(0, 0, 10, 10));
  ShadowCasterOutputs so = small.views();
  EXPECT_EQ(render_shadow_caster(so, f.in, p, kDisplay).code(), StatusCode::BadInput);
  ShadowCasterOutputs only_comp{ImageView(), ImageView(), l.comp.view()};
  EXPECT_TRUE(render_shadow_caster(only_comp, f.in, p, kDisplay).is_ok()) << "outputs are optional";
}

TEST(ShadowCaster, ParamsAtRenderScale) {
  ShadowCasterParams p = params();
  p.light.origin_x = 100;
  p.blur_sigma = 4;
  p.lag.step = 3;
  p.object_depths = {50};
  const ShadowCasterParams h = params_at_render_scale(p, 0.5);
  EXPECT_DOUBLE_EQ(h.light.distance, 300);
  EXPECT_DOUBLE_EQ(*h.light.origin_x, 50);
  EXPECT_DOUBLE_EQ(h.blur_sigma, 2);
  EXPECT_DOUBLE_EQ(h.lag.step, 1.5);
  EXPECT_DOUBLE_EQ(h.object_depths[0], 25);
  EXPECT_DOUBLE_EQ(h.light.azimuth_deg, p.light.azimuth_deg);
  EXPECT_DOUBLE_EQ(h.camera.fov_deg, p.camera.fov_deg);
}

// Blurs below sigma 3 (a sampled kernel, no running sums) render a tile
// from the tile's own region, not from the shadow's start, with the same
// bits; from 3 on, from the shadow's start.
TEST(ShadowCaster, SamePixelsForAnyTileAtEverySigma) {
  const Frame f = frame(110, 25);
  ShadowCasterParams p = params();
  p.light.azimuth_deg = -35;
  for (double sigma : {0.7, 2.0, 2.9, 3.0, 5.0, 9.0}) {
    p.simplification_sigma = sigma;
    p.blur_sigma = sigma;
    const Layers whole = render(f, p, kDisplay, 1);
    for (const Roi& tile : {Roi(0, 0, 120, 90), Roi(120, 90, 240, 180), Roi(97, 13, 211, 61), Roi(0, 150, 240, 151)}) {
      const Layers t = render(f, p, tile, 2);
      EXPECT_TRUE(same_pixels_over(whole.shadow, t.shadow, tile)) << sigma << " " << tile;
    }
  }
}
