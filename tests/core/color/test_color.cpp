// SPDX-License-Identifier: Apache-2.0
// Tests of core/color against the shipped OCIO config. CTest runs them with
// OCIO set empty; tests that depend on which config loads also clear it
// themselves so the binary gives the same answers when run by hand.
#include "core/color/color.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <OpenColorIO/OpenColorIO.h>

namespace celfx {
namespace {

const char* const kLinear = "Linear Rec.709 (sRGB)";
const char* const kSrgb = "sRGB - Texture";

// The IEC 61966-2-1 functions, written out independently of OCIO.
double srgb_eotf(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }
double srgb_inv_eotf(double l) { return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055; }

// Sets or clears an environment variable for one scope, restoring it after.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = std::string(old);
    if (value) setenv(name, value, 1);
    else unsetenv(name);
  }
  ~ScopedEnv() {
    if (old_) setenv(name_.c_str(), old_->c_str(), 1);
    else unsetenv(name_.c_str());
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

std::string out_path(const std::string& name) { return std::string(CELFX_TEST_OUT) + "/" + name; }

void write_file(const std::string& path, const std::string& text) {
  std::ofstream f(path, std::ios::binary);
  f << text;
  ASSERT_TRUE(f.good()) << path;
}

std::shared_ptr<const ColorConfig> shipped() {
  ScopedEnv no_ocio("OCIO", nullptr);
  std::shared_ptr<const ColorConfig> cfg;
  Status s = ColorConfig::load(cfg);
  EXPECT_TRUE(s) << s.message();
  return cfg;
}

// A deterministic image with values in [lo, hi) and an alpha (if any) that
// is not 1, so tests notice if it is touched.
Image make_image(int w, int h, int nch, float lo = 0.0f, float hi = 1.0f, int x0 = 0, int y0 = 0) {
  Image img(Roi(x0, y0, x0 + w, y0 + h), nch);
  uint32_t state = 12345u;
  for (size_t i = 0; i < size_t(w) * size_t(h) * size_t(nch); ++i) {
    state = state * 1664525u + 1013904223u;
    img.data()[i] = lo + (hi - lo) * float(state >> 8) / float(1u << 24);
  }
  return img;
}

bool bitwise_equal(const Image& a, const Image& b) {
  return a.bounds() == b.bounds() && a.nchannels() == b.nchannels() &&
         std::memcmp(a.data(), b.data(), size_t(a.bounds().npixels()) * size_t(a.nchannels()) * sizeof(float)) == 0;
}

TEST(ColorConfig, ShippedConfigLoadsAndValidates) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  EXPECT_EQ(cfg->path(), ColorConfig::shipped_config_path());
  Status v = cfg->validate();
  EXPECT_TRUE(v) << v.message();
  EXPECT_EQ(cfg->working_space(), kLinear);

  const auto cs = cfg->colorspaces();
  for (const char* name : {kLinear, kSrgb, "Gamma 2.2 Rec.709", "Raw"})
    EXPECT_NE(std::find(cs.begin(), cs.end(), name), cs.end()) << name;

  EXPECT_EQ(cfg->default_display(), "sRGB");
  EXPECT_EQ(cfg->displays(), std::vector<std::string>({"sRGB"}));
  EXPECT_EQ(cfg->views("sRGB"), std::vector<std::string>({"Standard", "Raw"}));
  EXPECT_EQ(cfg->default_view("sRGB"), "Standard");
  EXPECT_TRUE(cfg->views("no such display").empty());
  EXPECT_TRUE(cfg->is_data("Raw"));
  EXPECT_TRUE(cfg->is_data("data"));
  EXPECT_FALSE(cfg->is_data("srgb"));
}

TEST(ColorConfig, ResolvesNamesAliasesAndRoles) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  EXPECT_EQ(cfg->resolve(kSrgb), kSrgb);
  EXPECT_EQ(cfg->resolve("srgb"), kSrgb);
  EXPECT_EQ(cfg->resolve("sRGB"), kSrgb);
  EXPECT_EQ(cfg->resolve("srgb_tx"), kSrgb);
  EXPECT_EQ(cfg->resolve("lin_srgb"), kLinear);
  EXPECT_EQ(cfg->resolve("linear"), kLinear);
  EXPECT_EQ(cfg->resolve("Linear"), kLinear);
  EXPECT_EQ(cfg->resolve("scene_linear"), kLinear);
  EXPECT_EQ(cfg->resolve("data"), "Raw");
  EXPECT_EQ(cfg->resolve("color_picking"), kSrgb);
  EXPECT_EQ(cfg->resolve("compositing_log"), kSrgb);
  EXPECT_EQ(cfg->resolve("g22_rec709"), "Gamma 2.2 Rec.709");
  EXPECT_EQ(cfg->resolve("aces_interchange"), "ACES2065-1");
  EXPECT_EQ(cfg->resolve("no such space"), "");
  EXPECT_EQ(cfg->resolve(""), "");
}

TEST(ColorConfig, DefaultConfigIsCachedAndUsable) {
  ScopedEnv no_ocio("OCIO", nullptr);  // matters only if nothing loaded it yet
  auto a = ColorConfig::default_config();
  auto b = ColorConfig::default_config();
  ASSERT_TRUE(a);
  EXPECT_EQ(a.get(), b.get());
  EXPECT_FALSE(a->working_space().empty());
}

TEST(Convert, SrgbToLinearMatchesAnalyticEotf) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  float rgb[3] = {0.5f, 0.5f, 0.5f};
  Status s = convert_color(rgb, "sRGB", "linear", cfg.get());
  ASSERT_TRUE(s) << s.message();
  const double expect = std::pow((0.5 + 0.055) / 1.055, 2.4);
  for (float c : rgb) EXPECT_NEAR(c, expect, 1e-5);

  // Both segments and the break point, through the image path.
  const std::vector<float> values = {0.0f, 0.01f, 0.02f, 0.04f, 0.04045f, 0.0405f, 0.1f, 0.5f, 0.8f, 1.0f};
  Image img(Roi(0, 0, int(values.size()), 1), 3);
  for (size_t i = 0; i < values.size(); ++i)
    for (int c = 0; c < 3; ++c) img.pixel(int(i), 0)[c] = values[i];
  s = convert_colorspace(img.view(), img.cview(), kSrgb, kLinear, {}, 1, cfg.get());
  ASSERT_TRUE(s) << s.message();
  for (size_t i = 0; i < values.size(); ++i)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(img.pixel(int(i), 0)[c], srgb_eotf(values[i]), 1e-5) << "value " << values[i];
  // OCIO derives the linear segment from gamma and offset so that the curve
  // is continuous in value and slope (slope 12.9232, break 0.03929): it
  // departs from IEC's rounded 12.92 / 0.04045 by under 1e-6 on [0, 1].
  EXPECT_NEAR(img.pixel(2, 0)[0], 0.02 / 12.92, 1e-6);

  // A dense sweep of the whole [0, 1] range.
  Image ramp(Roi(0, 0, 1001, 1), 3);
  for (int i = 0; i <= 1000; ++i)
    for (int c = 0; c < 3; ++c) ramp.pixel(i, 0)[c] = float(i) / 1000.0f;
  ASSERT_TRUE(convert_colorspace(ramp.view(), ramp.cview(), "srgb", "scene_linear", {}, 0, cfg.get()));
  for (int i = 0; i <= 1000; ++i) EXPECT_NEAR(ramp.pixel(i, 0)[2], srgb_eotf(i / 1000.0), 1e-5) << i;
}

TEST(Convert, LinearToSrgbMatchesAnalyticInverse) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  for (float l : {0.0f, 0.001f, 0.0031308f, 0.01f, 0.18f, 0.5f, 1.0f}) {
    float rgb[3] = {l, l, l};
    Status s = convert_color(rgb, kLinear, kSrgb, cfg.get());
    ASSERT_TRUE(s) << s.message();
    EXPECT_NEAR(rgb[1], srgb_inv_eotf(l), 1e-5) << l;
  }
}

TEST(Convert, Gamma22IsAPurePower) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  float rgb[3] = {0.5f, 0.25f, 1.0f};
  Status s = convert_color(rgb, "Gamma 2.2 Rec.709", kLinear, cfg.get());
  ASSERT_TRUE(s) << s.message();
  EXPECT_NEAR(rgb[0], std::pow(0.5, 2.2), 1e-6);
  EXPECT_NEAR(rgb[1], std::pow(0.25, 2.2), 1e-6);
  EXPECT_NEAR(rgb[2], 1.0, 1e-6);
}

TEST(Convert, RoundTripLinearSrgbLinear) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  // A ramp over [0, 1] in fine steps, then scene values above 1 and a few
  // negatives (the linear segment of the sRGB curve continues below 0).
  std::vector<float> values;
  for (int i = 0; i <= 4096; ++i) values.push_back(float(i) / 4096.0f);
  for (float v : {1.5f, 4.0f, 16.0f, -0.001f, -0.25f}) values.push_back(v);
  Image img(Roi(0, 0, int(values.size()), 1), 4);
  for (size_t i = 0; i < values.size(); ++i) {
    float* p = img.pixel(int(i), 0);
    p[0] = values[i];
    p[1] = values[values.size() - 1 - i];
    p[2] = values[i] * 0.5f;
    p[3] = 1.0f;
  }
  const Image orig = image_copy(img.cview());
  ASSERT_TRUE(convert_colorspace(img.view(), img.cview(), "lin_srgb", "srgb", {}, 0, cfg.get()));
  ASSERT_TRUE(convert_colorspace(img.view(), img.cview(), "srgb", "lin_srgb", {}, 0, cfg.get()));
  for (size_t i = 0; i < values.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const float want = orig.pixel(int(i), 0)[c];
      EXPECT_NEAR(img.pixel(int(i), 0)[c], want, 1e-5 * std::max(1.0f, std::fabs(want))) << i << "," << c;
    }
}

TEST(ColorConfig, OcioEnvironmentVariableIsHonoured) {
  const std::string path = out_path("color_test_env_config.ocio");
  write_file(path, R"(ocio_profile_version: 2.1
search_path: ""
strictparsing: true
roles:
  scene_linear: test_linear
  default: test_linear
  data: test_raw
file_rules:
  - !<Rule> {name: Default, colorspace: default}
displays:
  test_display:
    - !<View> {name: test_view, colorspace: test_square}
colorspaces:
  - !<ColorSpace>
    name: test_linear
    isdata: false
  - !<ColorSpace>
    name: test_square
    isdata: false
    from_scene_reference: !<ExponentTransform> {value: 2, direction: inverse}
  - !<ColorSpace>
    name: test_raw
    isdata: true
)");
  {
    ScopedEnv env("OCIO", path.c_str());
    std::shared_ptr<const ColorConfig> cfg;
    Status s = ColorConfig::load(cfg);
    ASSERT_TRUE(s) << s.message();
    EXPECT_EQ(cfg->path(), path);
    EXPECT_TRUE(cfg->validate()) << cfg->validate().message();
    EXPECT_EQ(cfg->working_space(), "test_linear");
    EXPECT_EQ(cfg->resolve("srgb"), "");
    EXPECT_EQ(cfg->default_display(), "test_display");
    float rgb[3] = {0.25f, 0.5f, 1.0f};
    ASSERT_TRUE(convert_color(rgb, "test_linear", "test_square", cfg.get()));
    EXPECT_NEAR(rgb[0], 0.5f, 1e-6);
    EXPECT_NEAR(rgb[1], std::sqrt(0.5f), 1e-6);

    // An explicit path wins over $OCIO.
    s = ColorConfig::load(cfg, ColorConfig::shipped_config_path());
    ASSERT_TRUE(s) << s.message();
    EXPECT_EQ(cfg->working_space(), kLinear);
  }
  {
    // An empty $OCIO means "not set": the shipped config.
    ScopedEnv env("OCIO", "");
    std::shared_ptr<const ColorConfig> cfg;
    ASSERT_TRUE(ColorConfig::load(cfg));
    EXPECT_EQ(cfg->path(), ColorConfig::shipped_config_path());
  }
}

TEST(ColorConfig, BrokenConfigErrorNamesTheFile) {
  const std::string path = out_path("color_test_broken.ocio");
  write_file(path, "ocio_profile_version: 2.1\nroles: [this is: not {a valid config\n");
  std::shared_ptr<const ColorConfig> cfg;
  Status s = ColorConfig::load(cfg, path);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
  EXPECT_FALSE(cfg);

  // Through $OCIO the message also says where the path came from.
  ScopedEnv env("OCIO", path.c_str());
  s = ColorConfig::load(cfg);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("$OCIO"), std::string::npos) << s.message();
}

TEST(ColorConfig, MissingConfigErrorNamesTheFile) {
  const std::string path = out_path("color_test_does_not_exist.ocio");
  std::shared_ptr<const ColorConfig> cfg;
  Status s = ColorConfig::load(cfg, path);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
}

TEST(Convert, UnknownColourSpaceErrorNamesIt) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  Image img = make_image(4, 4, 4);
  const Image orig = image_copy(img.cview());
  Status s = convert_colorspace(img.view(), img.cview(), "sRGB", "ACEScg-nope", {}, 0, cfg.get());
  ASSERT_FALSE(s);
  EXPECT_EQ(s.code(), StatusCode::BadParam);
  EXPECT_NE(s.message().find("'ACEScg-nope'"), std::string::npos) << s.message();
  EXPECT_TRUE(bitwise_equal(img, orig)) << "dst written despite the error";

  s = convert_colorspace(img.view(), img.cview(), "bogus_from", kLinear, {}, 0, cfg.get());
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("'bogus_from'"), std::string::npos) << s.message();

  float rgb[3] = {0.1f, 0.2f, 0.3f};
  s = convert_color(rgb, "bogus_param_space", kLinear, cfg.get());
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("'bogus_param_space'"), std::string::npos) << s.message();
  EXPECT_EQ(rgb[0], 0.1f);

  // Even a 1-channel (data) image checks its names.
  Image matte = make_image(4, 4, 1);
  s = convert_colorspace(matte.view(), matte.cview(), "nonsense", kLinear, {}, 0, cfg.get());
  EXPECT_FALSE(s);
}

TEST(Convert, InPlaceEqualsOutOfPlace) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  Image src = make_image(67, 41, 4, -0.1f, 2.0f);
  Image out(src.bounds(), 4);
  ASSERT_TRUE(convert_colorspace(out.view(), src.cview(), kLinear, kSrgb, {}, 2, cfg.get()));
  Image inplace = image_copy(src.cview());
  ASSERT_TRUE(convert_colorspace(inplace.view(), inplace.cview(), kLinear, kSrgb, {}, 2, cfg.get()));
  EXPECT_TRUE(bitwise_equal(out, inplace));
  EXPECT_FALSE(bitwise_equal(out, src));
}

TEST(Convert, ThreadCountInvariance) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  // Large enough that 3 threads really are used (see kMinPixelsPerThread).
  Image src = make_image(320, 211, 4, -0.5f, 8.0f, -7, 13);
  Image a(src.bounds(), 4), b(src.bounds(), 4), c(src.bounds(), 4);
  ASSERT_TRUE(convert_colorspace(a.view(), src.cview(), kLinear, kSrgb, {}, 1, cfg.get()));
  ASSERT_TRUE(convert_colorspace(b.view(), src.cview(), kLinear, kSrgb, {}, 3, cfg.get()));
  ASSERT_TRUE(convert_colorspace(c.view(), src.cview(), kLinear, kSrgb, {}, 0, cfg.get()));
  EXPECT_TRUE(bitwise_equal(a, b));
  EXPECT_TRUE(bitwise_equal(a, c));

  Image da(src.bounds(), 4), db(src.bounds(), 4);
  ASSERT_TRUE(apply_display_view(da.view(), src.cview(), "sRGB", "Standard", {}, 1, cfg.get()));
  ASSERT_TRUE(apply_display_view(db.view(), src.cview(), "sRGB", "Standard", {}, 3, cfg.get()));
  EXPECT_TRUE(bitwise_equal(da, db));
}

TEST(Convert, AlphaAndExtraChannelsUntouched) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  for (int nch : {4, 5, 7}) {
    Image src = make_image(33, 17, nch, -1.0f, 3.0f);
    Image dst(src.bounds(), nch);
    ASSERT_TRUE(convert_colorspace(dst.view(), src.cview(), kSrgb, kLinear, {}, 2, cfg.get()));
    for (int y = 0; y < 17; ++y)
      for (int x = 0; x < 33; ++x) {
        const float* s = src.pixel(x, y);
        const float* d = dst.pixel(x, y);
        for (int ch = 3; ch < nch; ++ch) ASSERT_EQ(std::memcmp(&s[ch], &d[ch], sizeof(float)), 0) << nch << " ch" << ch;
        // And the RGB really is converted, from the right channels.
        float rgb[3] = {s[0], s[1], s[2]};
        ASSERT_TRUE(convert_color(rgb, kSrgb, kLinear, cfg.get()));
        for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(d[ch], rgb[ch], 1e-6f * std::max(1.0f, std::fabs(rgb[ch])));
      }
  }
}

TEST(Convert, SingleChannelIsCopiedAsData) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  Image src = make_image(9, 5, 1, 0.0f, 1.0f);
  Image dst(src.bounds(), 1);
  ASSERT_TRUE(convert_colorspace(dst.view(), src.cview(), kSrgb, kLinear, {}, 0, cfg.get()));
  EXPECT_TRUE(bitwise_equal(src, dst));
}

TEST(Convert, RawIsNeverConverted) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  Image src = make_image(9, 5, 3, -1.0f, 2.0f);
  Image dst(src.bounds(), 3);
  ASSERT_TRUE(convert_colorspace(dst.view(), src.cview(), "Raw", kSrgb, {}, 0, cfg.get()));
  EXPECT_TRUE(bitwise_equal(src, dst));
}

TEST(Convert, RoiLimitsTheWriteAndZeroesWhereSrcIsMissing) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  // src covers only the left half of dst.
  Image src = make_image(10, 8, 4, 0.1f, 0.9f);
  Image dst(Roi(0, 0, 20, 8), 4);
  for (size_t i = 0; i < size_t(20 * 8 * 4); ++i) dst.data()[i] = 7.0f;
  const Roi roi(5, 2, 15, 6);
  ASSERT_TRUE(convert_colorspace(dst.view(), src.cview(), kSrgb, kLinear, roi, 0, cfg.get()));
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 20; ++x) {
      const float* d = dst.pixel(x, y);
      if (!roi.contains(x, y)) {
        for (int c = 0; c < 4; ++c) ASSERT_EQ(d[c], 7.0f) << x << "," << y;
      } else if (x >= 10) {
        for (int c = 0; c < 4; ++c) ASSERT_EQ(d[c], 0.0f) << x << "," << y;
      } else {
        const float* s = src.pixel(x, y);
        EXPECT_NEAR(d[1], srgb_eotf(s[1]), 1e-5);
        EXPECT_EQ(d[3], s[3]);
      }
    }
}

TEST(Convert, PaddedAndBottomUpViews) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  // A view onto rows stored top-down with padding, like an OFX host image.
  const int w = 13, h = 6, nch = 4, pad = 3;
  const int stride = w * nch + pad;
  std::vector<float> buf(size_t(stride * h), 0.25f);
  ImageView v(buf.data() + size_t(stride * (h - 1)), Roi(100, 50, 100 + w, 50 + h), nch,
              -std::ptrdiff_t(stride * sizeof(float)));
  ASSERT_TRUE(convert_colorspace(v, v, kSrgb, kLinear, {}, 2, cfg.get()));
  for (int y = 50; y < 50 + h; ++y)
    for (int x = 100; x < 100 + w; ++x) {
      EXPECT_NEAR(v.pixel(x, y)[0], srgb_eotf(0.25), 1e-6);
      EXPECT_EQ(v.pixel(x, y)[3], 0.25f);
    }
  // Padding floats stay as they were.
  for (int row = 0; row < h; ++row)
    for (int p = 0; p < pad; ++p) EXPECT_EQ(buf[size_t(row * stride + w * nch + p)], 0.25f);
}

TEST(Convert, MismatchedChannelsAndInvalidViewsFail) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  Image a = make_image(4, 4, 3), b(Roi(0, 0, 4, 4), 4);
  EXPECT_FALSE(convert_colorspace(b.view(), a.cview(), kSrgb, kLinear, {}, 0, cfg.get()));
  EXPECT_FALSE(convert_colorspace(ImageView(), a.cview(), kSrgb, kLinear, {}, 0, cfg.get()));
  EXPECT_FALSE(convert_colorspace(b.view(), ConstImageView(), kSrgb, kLinear, {}, 0, cfg.get()));
}

TEST(DisplayView, StandardIsClippedSrgbAndAlphaIsKept) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  const std::vector<float> values = {-0.1f, 0.0f, 0.001f, 0.18f, 0.5f, 1.0f, 2.0f};
  Image src(Roi(0, 0, int(values.size()), 1), 4);
  for (size_t i = 0; i < values.size(); ++i) {
    float* p = src.pixel(int(i), 0);
    p[0] = p[1] = p[2] = values[i];
    p[3] = 0.5f;  // premultiplied input: the RGB is used as stored
  }
  Image dst(src.bounds(), 4);
  Status s = apply_display_view(dst.view(), src.cview(), "sRGB", "Standard", {}, 0, cfg.get());
  ASSERT_TRUE(s) << s.message();
  for (size_t i = 0; i < values.size(); ++i) {
    const double l = std::min(1.0, std::max(0.0, double(values[i])));
    EXPECT_NEAR(dst.pixel(int(i), 0)[0], srgb_inv_eotf(l), 1e-5) << values[i];
    EXPECT_EQ(dst.pixel(int(i), 0)[3], 0.5f);
  }

  // Defaults: the config's default display and view.
  Image def(src.bounds(), 4);
  ASSERT_TRUE(apply_display_view(def.view(), src.cview(), "", "", {}, 0, cfg.get()));
  EXPECT_TRUE(bitwise_equal(def, dst));

  // Raw passes values through.
  ASSERT_TRUE(apply_display_view(dst.view(), src.cview(), "sRGB", "Raw", {}, 0, cfg.get()));
  EXPECT_TRUE(bitwise_equal(dst, src));
}

TEST(DisplayView, UnknownDisplayOrViewIsNamed) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  Image img = make_image(2, 2, 4);
  Status s = apply_display_view(img.view(), img.cview(), "Rec.2020 HDR", "Standard", {}, 0, cfg.get());
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("'Rec.2020 HDR'"), std::string::npos) << s.message();
  s = apply_display_view(img.view(), img.cview(), "sRGB", "Filmic", {}, 0, cfg.get());
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("'Filmic'"), std::string::npos) << s.message();
}

TEST(ProcessorCache, SamePairGivesTheSameProcessor) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  EXPECT_EQ(cfg->processor_cache_size(), 0u);
  ColorProcessor a, b, c, d;
  ASSERT_TRUE(cfg->processor(a, kLinear, kSrgb));
  EXPECT_EQ(cfg->processor_cache_size(), 1u);
  ASSERT_TRUE(cfg->processor(b, kLinear, kSrgb));
  // Aliases and roles resolve to the same entry.
  ASSERT_TRUE(cfg->processor(c, "scene_linear", "SRGB"));
  EXPECT_EQ(cfg->processor_cache_size(), 1u);
  EXPECT_EQ(a.get(), b.get());
  EXPECT_EQ(a.get(), c.get());
  // The reverse direction is another pair.
  ASSERT_TRUE(cfg->processor(d, kSrgb, kLinear));
  EXPECT_NE(a.get(), d.get());
  EXPECT_EQ(cfg->processor_cache_size(), 2u);

  ColorProcessor e, f;
  ASSERT_TRUE(cfg->display_processor(e, kLinear, "sRGB", "Standard"));
  ASSERT_TRUE(cfg->display_processor(f, "linear", "", ""));
  EXPECT_EQ(e.get(), f.get());
  EXPECT_EQ(cfg->processor_cache_size(), 3u);

  // Image calls go through the same cache.
  Image img = make_image(8, 8, 4);
  ASSERT_TRUE(convert_colorspace(img.view(), img.cview(), kLinear, kSrgb, {}, 0, cfg.get()));
  EXPECT_EQ(cfg->processor_cache_size(), 3u);
}

TEST(ProcessorCache, ConcurrentRequestsShareOneProcessor) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  constexpr int kThreads = 8;
  std::vector<ColorProcessor> got(kThreads);
  std::atomic<int> failures{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i)
    threads.emplace_back([&, i] {
      if (!cfg->processor(got[size_t(i)], "Gamma 2.2 Rec.709", kSrgb)) ++failures;
    });
  for (auto& t : threads) t.join();
  EXPECT_EQ(failures.load(), 0);
  for (const auto& p : got) EXPECT_EQ(p.get(), got[0].get());
  EXPECT_EQ(cfg->processor_cache_size(), 1u);
}

TEST(GuessFileColorspace, OiioAttributesAndFileTypes) {
  auto cfg = shipped();
  ASSERT_TRUE(cfg);
  // OIIO's "oiio:ColorSpace" values.
  EXPECT_EQ(cfg->guess_file_colorspace("sRGB", "a.png"), kSrgb);
  EXPECT_EQ(cfg->guess_file_colorspace("Linear", "a.exr"), kLinear);
  EXPECT_EQ(cfg->guess_file_colorspace("linear", ""), kLinear);
  EXPECT_EQ(cfg->guess_file_colorspace("scene_linear", ""), kLinear);
  EXPECT_EQ(cfg->guess_file_colorspace("lin_rec709_scene", "a.exr"), kLinear);
  EXPECT_EQ(cfg->guess_file_colorspace("srgb_rec709_scene", "a.tif"), kSrgb);
  EXPECT_EQ(cfg->guess_file_colorspace("Gamma2.2", "a.png"), "Gamma 2.2 Rec.709");
  EXPECT_EQ(cfg->guess_file_colorspace("Raw", "a.png"), "Raw");
  // An attribute the config does not know: the file type decides.
  EXPECT_EQ(cfg->guess_file_colorspace("Gamma1.8", "a.png"), kSrgb);
  EXPECT_EQ(cfg->guess_file_colorspace("KodakLog", "a.exr"), kLinear);
  // No attribute: file type (case-insensitive), then the default role.
  EXPECT_EQ(cfg->guess_file_colorspace("", "/some/dir.v2/a.png"), kSrgb);
  EXPECT_EQ(cfg->guess_file_colorspace("", "A.PNG"), kSrgb);
  EXPECT_EQ(cfg->guess_file_colorspace("", "a.jpg"), kSrgb);
  EXPECT_EQ(cfg->guess_file_colorspace("", "a.JPEG"), kSrgb);
  EXPECT_EQ(cfg->guess_file_colorspace("", "shot.0001.exr"), kLinear);
  EXPECT_EQ(cfg->guess_file_colorspace("", "shot.0001.EXR"), kLinear);
  EXPECT_EQ(cfg->guess_file_colorspace("", "a.hdr"), kLinear);
  EXPECT_EQ(cfg->guess_file_colorspace("", "a.tif"), kSrgb);  // default role
  EXPECT_EQ(cfg->guess_file_colorspace("", ""), kSrgb);
}

TEST(GuessFileColorspace, FallsBackToConventionsWithoutFileRules) {
  // A config with no sRGB-ish names and no file rules: extensions still map
  // to its working space, unknown attributes to its default role.
  const std::string path = out_path("color_test_minimal.ocio");
  write_file(path, R"(ocio_profile_version: 2.1
search_path: ""
roles:
  scene_linear: lin
  default: raw
  data: raw
displays:
  d:
    - !<View> {name: v, colorspace: raw}
colorspaces:
  - !<ColorSpace> {name: lin, isdata: false}
  - !<ColorSpace> {name: srgb_tx, isdata: false, from_scene_reference: !<ExponentWithLinearTransform> {gamma: 2.4, offset: 0.055, direction: inverse}}
  - !<ColorSpace> {name: raw, isdata: true}
)");
  std::shared_ptr<const ColorConfig> cfg;
  Status s = ColorConfig::load(cfg, path);
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(cfg->guess_file_colorspace("", "x.exr"), "lin");
  EXPECT_EQ(cfg->guess_file_colorspace("Linear", "x.tif"), "lin");
  EXPECT_EQ(cfg->guess_file_colorspace("sRGB", "x.png"), "srgb_tx");
  EXPECT_EQ(cfg->guess_file_colorspace("", "x.png"), "srgb_tx");
  EXPECT_EQ(cfg->guess_file_colorspace("", "x.dpx"), "raw");
}

}  // namespace
}  // namespace celfx
