// SPDX-License-Identifier: Apache-2.0
// Scribble matting: stroke classification, GrabCut mattes of synthetic plates
// against their known truth, a real plate, determinism and errors.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include <opencv2/core.hpp>

#include "core/matte/matte.h"

using namespace celfx;

namespace {

// A repeatable per-pixel hash in [0, 1).
float hash01(int x, int y, int salt) {
  std::uint32_t h = std::uint32_t(x) * 73856093u ^ std::uint32_t(y) * 19349663u ^ std::uint32_t(salt) * 83492791u;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return float(h & 0xFFFFFFu) / float(0x1000000);
}

struct Disc {
  float cx, cy, r;
  float rgb[3];
};

// Area of pixel (x, y) inside the disc, by 4x4 supersampling.
float coverage(const Disc& d, int x, int y) {
  int in = 0;
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const float px = float(x) + (float(i) + 0.5f) / 4.0f, py = float(y) + (float(j) + 0.5f) / 4.0f;
      in += (px - d.cx) * (px - d.cx) + (py - d.cy) * (py - d.cy) <= d.r * d.r;
    }
  return float(in) / 16.0f;
}

// A textured background (green/teal stripes, blotches and noise) with
// anti-aliased discs over it; RGBA, linear, opaque.
Image make_plate(const Roi& b, const std::vector<Disc>& discs) {
  Image img(b, 4);
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      const float stripe = 0.5f + 0.5f * std::sin(float(x) * 0.45f + float(y) * 0.12f);
      const float blotch = 0.5f + 0.5f * std::sin(float(x) * 0.07f) * std::cos(float(y) * 0.09f);
      float c[3] = {0.04f + 0.06f * blotch, 0.18f + 0.22f * stripe, 0.12f + 0.25f * blotch};
      for (float& v : c) v *= 0.85f + 0.3f * hash01(x, y, 1);
      for (const Disc& d : discs) {
        const float a = coverage(d, x - b.x1, y - b.y1);
        const float n = 0.92f + 0.16f * hash01(x, y, 2);
        for (int k = 0; k < 3; ++k) c[k] = (1.0f - a) * c[k] + a * d.rgb[k] * n;
      }
      float* p = img.pixel(x, y);
      std::copy_n(c, 3, p);
      p[3] = 1.0f;
    }
  return img;
}

// Paints an anti-aliased round-capped stroke (premultiplied, over whatever is
// there) from (x0, y0) to (x1, y1), in coordinates relative to the bounds.
void stroke(Image& s, float x0, float y0, float x1, float y1, const float rgb[3], float width = 3.0f) {
  const Roi& b = s.bounds();
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      const float px = float(x - b.x1) + 0.5f, py = float(y - b.y1) + 0.5f;
      const float dx = x1 - x0, dy = y1 - y0, len2 = dx * dx + dy * dy;
      const float t = len2 > 0 ? std::clamp(((px - x0) * dx + (py - y0) * dy) / len2, 0.0f, 1.0f) : 0.0f;
      const float d = std::hypot(px - (x0 + t * dx), py - (y0 + t * dy));
      const float a = std::clamp(width / 2.0f + 0.5f - d, 0.0f, 1.0f);
      if (a <= 0.0f) continue;
      float* p = s.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = a * rgb[c] + (1.0f - a) * p[c];
      p[3] = a + (1.0f - a) * p[3];
    }
}

const float kRed[3] = {1.0f, 0.0f, 0.0f};
const float kBlue[3] = {0.0f, 0.0f, 1.0f};

// Blue strokes around the border region of a 192x144 plate.
void blue_frame(Image& s) {
  stroke(s, 8, 10, 90, 6, kBlue);
  stroke(s, 110, 8, 184, 14, kBlue);
  stroke(s, 186, 24, 180, 130, kBlue);
  stroke(s, 170, 138, 40, 136, kBlue);
  stroke(s, 6, 120, 10, 30, kBlue);
}

struct Iou {
  double hard, soft;
};

// IoU of matte >= 0.5 with coverage >= 0.5, and the soft (fuzzy) IoU
// sum(min) / sum(max); `invert` compares with 1 - truth.
Iou iou(ConstImageView m, const Image& plate, const std::vector<Disc>& truth, bool invert = false) {
  const Roi& b = plate.bounds();
  double inter = 0, uni = 0, smin = 0, smax = 0;
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      float c = 0.0f;
      for (const Disc& d : truth) c = std::max(c, coverage(d, x - b.x1, y - b.y1));
      if (invert) c = 1.0f - c;
      const float v = m.pixel(x, y)[0];
      const bool tm = c >= 0.5f, vm = v >= 0.5f;
      inter += tm && vm;
      uni += tm || vm;
      smin += std::min(v, c);
      smax += std::max(v, c);
    }
  return {inter / uni, smin / smax};
}

const Roi kBounds(0, 0, 192, 144);
const Disc kDisc{96, 72, 42, {0.85f, 0.35f, 0.05f}};

Image disc_scribbles(const Roi& b = kBounds) {
  Image s(b, 4);
  stroke(s, 80, 70, 112, 78, kRed);
  stroke(s, 92, 56, 100, 90, kRed);
  blue_frame(s);
  return s;
}

bool bitwise_equal(const Image& a, const Image& b) {
  return a.bounds() == b.bounds() && a.nchannels() == b.nchannels() &&
         std::memcmp(a.data(), b.data(), a.npixels_bytes()) == 0;
}

}  // namespace

// ---- scribbles_to_trimap -------------------------------------------------

TEST(ScribblesToTrimap, ClassifiesStrokeColours) {
  const Roi b(10, -3, 20, -2);  // bounds off the origin are kept
  Image s(b, 4);
  const float px[10][4] = {
      {1.0f, 0.0f, 0.0f, 1.0f},      // red
      {0.0f, 0.0f, 1.0f, 1.0f},      // blue
      {0.3f, 0.0f, 0.0f, 0.3f},      // anti-aliased red fringe (premultiplied)
      {0.02f, 0.02f, 0.3f, 0.3f},    // anti-aliased blue over a little grey
      {0.05f, 0.0f, 0.0f, 0.05f},    // too faint: unknown
      {1.0f, 0.5f, 0.5f, 1.0f},      // pink: unknown
      {1.0f, 0.0f, 1.0f, 1.0f},      // magenta: unknown
      {1.0f, 1.0f, 1.0f, 1.0f},      // white: unknown
      {0.1f, 0.0f, 0.0f, 1.0f},      // dark red plate colour: unknown
      {NAN, 0.0f, 0.0f, 1.0f},       // NaN: unknown
  };
  for (int i = 0; i < 10; ++i) std::copy_n(px[i], 4, s.pixel(10 + i, -3));
  Image t;
  ASSERT_TRUE(scribbles_to_trimap(t, s.cview()).is_ok());
  ASSERT_EQ(t.bounds(), b);
  ASSERT_EQ(t.nchannels(), 1);
  const float want[10] = {kTrimapObject,  kTrimapBackground, kTrimapObject,  kTrimapBackground, kTrimapUnknown,
                          kTrimapUnknown, kTrimapUnknown,    kTrimapUnknown, kTrimapUnknown,    kTrimapUnknown};
  for (int i = 0; i < 10; ++i) EXPECT_EQ(t.pixel(10 + i, -3)[0], want[i]) << "pixel " << i;
}

TEST(ScribblesToTrimap, RgbInputAndThresholds) {
  Image s(Roi(0, 0, 2, 1), 3);
  const float a[3] = {0.6f, 0.3f, 0.0f}, c[3] = {0.1f, 0.0f, 0.9f};
  std::copy_n(a, 3, s.pixel(0, 0));  // G = 0.5 R: unknown by default
  std::copy_n(c, 3, s.pixel(1, 0));
  Image t;
  ASSERT_TRUE(scribbles_to_trimap(t, s.cview()).is_ok());
  EXPECT_EQ(t.pixel(0, 0)[0], kTrimapUnknown);
  EXPECT_EQ(t.pixel(1, 0)[0], kTrimapBackground);
  ScribbleThresholds loose;
  loose.max_ratio = 0.6f;
  ASSERT_TRUE(scribbles_to_trimap(t, s.cview(), loose).is_ok());
  EXPECT_EQ(t.pixel(0, 0)[0], kTrimapObject);
}

TEST(ScribblesToTrimap, Errors) {
  Image t, two(Roi(0, 0, 2, 2), 2), rgba(Roi(0, 0, 2, 2), 4);
  Status s = scribbles_to_trimap(t, ConstImageView());
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  s = scribbles_to_trimap(t, two.cview());
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  EXPECT_NE(s.message().find("2 channels"), std::string::npos) << s.message();
  ScribbleThresholds bad;
  bad.max_ratio = 1.5f;
  s = scribbles_to_trimap(t, rgba.cview(), bad);
  EXPECT_EQ(s.code(), StatusCode::BadParam);
  EXPECT_NE(s.message().find("max_ratio"), std::string::npos) << s.message();
}

// ---- matte_from_scribbles ------------------------------------------------

TEST(MatteFromScribbles, DiscFromAFewStrokes) {
  const Image plate = make_plate(kBounds, {kDisc});
  const Image scr = disc_scribbles();
  for (MatteRefine mode : {MatteRefine::Guided, MatteRefine::Feather, MatteRefine::None}) {
    Image m(kBounds, 1);
    MatteOptions opt;
    opt.refine = mode;
    ASSERT_TRUE(matte_from_scribbles(m.view(), plate.cview(), scr.cview(), opt).is_ok());
    const Iou r = iou(m.cview(), plate, {kDisc});
    std::printf("disc, refine %d: IoU %.4f, soft IoU %.4f\n", int(mode), r.hard, r.soft);
    EXPECT_GT(r.hard, 0.95) << "refine " << int(mode);
    EXPECT_GT(r.soft, 0.90) << "refine " << int(mode);
    int soft = 0;
    for (int y = 0; y < kBounds.y2; ++y)
      for (int x = 0; x < kBounds.x2; ++x) {
        const float v = m.pixel(x, y)[0];
        ASSERT_TRUE(v >= 0.0f && v <= 1.0f);
        soft += v > 0.0f && v < 1.0f;
      }
    if (mode == MatteRefine::None)
      EXPECT_EQ(soft, 0) << "the hard segmentation is 0 or 1";
    else
      EXPECT_GT(soft, 100) << "the refined edge is soft";
    // Far from the edge the matte is exactly 0 or 1.
    EXPECT_EQ(m.pixel(96, 72)[0], 1.0f);
    EXPECT_EQ(m.pixel(96, 100)[0], 1.0f) << "object beyond the strokes' hull";
    EXPECT_EQ(m.pixel(20, 72)[0], 0.0f);
    EXPECT_EQ(m.pixel(150, 120)[0], 0.0f);
  }
}

TEST(MatteFromScribbles, SwappedStrokesSelectTheBackground) {
  const Image plate = make_plate(kBounds, {kDisc});
  Image scr(kBounds, 4);
  stroke(scr, 80, 70, 112, 78, kBlue);
  stroke(scr, 92, 56, 100, 90, kBlue);
  // The frame in red instead.
  stroke(scr, 8, 10, 90, 6, kRed);
  stroke(scr, 110, 8, 184, 14, kRed);
  stroke(scr, 186, 24, 180, 130, kRed);
  stroke(scr, 170, 138, 40, 136, kRed);
  stroke(scr, 6, 120, 10, 30, kRed);
  Image m(kBounds, 1);
  ASSERT_TRUE(matte_from_scribbles(m.view(), plate.cview(), scr.cview()).is_ok());
  const Iou r = iou(m.cview(), plate, {kDisc}, /*invert=*/true);
  std::printf("swapped strokes: IoU with the background %.4f (soft %.4f)\n", r.hard, r.soft);
  EXPECT_GT(r.hard, 0.95);
  EXPECT_EQ(m.pixel(96, 72)[0], 0.0f);
  EXPECT_EQ(m.pixel(20, 72)[0], 1.0f);
}

TEST(MatteFromScribbles, RedStrokesPickOneOfTwoObjects) {
  const Disc a{52, 72, 30, {0.85f, 0.35f, 0.05f}}, b{142, 72, 30, {0.45f, 0.08f, 0.55f}};
  const Image plate = make_plate(kBounds, {a, b});
  for (int pick = 0; pick < 2; ++pick) {
    const Disc& want = pick == 0 ? a : b;
    const Disc& other = pick == 0 ? b : a;
    Image scr(kBounds, 4);
    stroke(scr, want.cx - 12, want.cy - 4, want.cx + 12, want.cy + 6, kRed);
    stroke(scr, other.cx - 12, other.cy + 4, other.cx + 12, other.cy - 6, kBlue);
    blue_frame(scr);
    Image m(kBounds, 1);
    ASSERT_TRUE(matte_from_scribbles(m.view(), plate.cview(), scr.cview()).is_ok());
    const Iou r = iou(m.cview(), plate, {want});
    std::printf("two objects, red on %c: IoU %.4f (soft %.4f)\n", pick == 0 ? 'A' : 'B', r.hard, r.soft);
    EXPECT_GT(r.hard, 0.95);
    EXPECT_EQ(m.pixel(int(other.cx), int(other.cy) + 15)[0], 0.0f);
  }
}

TEST(MatteFromScribbles, BoundByStrokesKeepsALookAlikeOut) {
  // Two discs of one colour; red on A, blue around A only.
  const Disc a{52, 72, 30, {0.85f, 0.35f, 0.05f}}, b{148, 72, 30, {0.85f, 0.35f, 0.05f}};
  const Image plate = make_plate(kBounds, {a, b});
  Image scr(kBounds, 4);
  stroke(scr, 40, 70, 64, 76, kRed);
  stroke(scr, 10, 20, 94, 18, kBlue);
  stroke(scr, 96, 24, 98, 124, kBlue);
  stroke(scr, 92, 130, 12, 128, kBlue);
  stroke(scr, 8, 118, 8, 28, kBlue);
  Image m(kBounds, 1);
  ASSERT_TRUE(matte_from_scribbles(m.view(), plate.cview(), scr.cview()).is_ok());
  const Iou global = iou(m.cview(), plate, {a, b});
  MatteOptions opt;
  opt.bound_by_strokes = true;
  ASSERT_TRUE(matte_from_scribbles(m.view(), plate.cview(), scr.cview(), opt).is_ok());
  const Iou bound = iou(m.cview(), plate, {a});
  std::printf("look-alike: unbounded IoU with both discs %.4f; bounded IoU with A %.4f\n", global.hard, bound.hard);
  EXPECT_GT(global.hard, 0.9) << "global colour models take the look-alike too";
  EXPECT_GT(bound.hard, 0.95);
  for (int y = 0; y < kBounds.y2; ++y)
    for (int x = 100; x < kBounds.x2; ++x) ASSERT_EQ(m.pixel(x, y)[0], 0.0f) << x << "," << y;
}

TEST(MatteFromScribbles, ReducedWorkSizeOffOrigin) {
  // 3x the size at an offset origin; GrabCut at a third of it.
  const Roi b(-50, 20, -50 + 576, 20 + 432);
  const Disc d{288, 216, 126, {0.85f, 0.35f, 0.05f}};
  const Image plate = make_plate(b, {d});
  Image scr(b, 4);
  stroke(scr, 240, 210, 336, 234, kRed, 6);
  stroke(scr, 276, 168, 300, 270, kRed, 6);
  stroke(scr, 24, 30, 270, 18, kBlue, 6);
  stroke(scr, 558, 72, 540, 390, kBlue, 6);
  stroke(scr, 510, 414, 120, 408, kBlue, 6);
  stroke(scr, 18, 360, 30, 90, kBlue, 6);
  // dst larger than the plate: only the plate's pixels are written.
  const Roi db = b.expanded(4);
  Image m(db, 1);
  for (int y = db.y1; y < db.y2; ++y)
    for (int x = db.x1; x < db.x2; ++x) m.pixel(x, y)[0] = -1.0f;
  MatteOptions opt;
  opt.max_work_side = 192;
  ASSERT_TRUE(matte_from_scribbles(m.view(), plate.cview(), scr.cview(), opt).is_ok());
  const Iou r = iou(m.view().cropped(b), plate, {d});
  std::printf("576x432 at a third of the size: IoU %.4f (soft %.4f)\n", r.hard, r.soft);
  EXPECT_GT(r.hard, 0.95);
  EXPECT_EQ(m.pixel(db.x1, db.y1)[0], -1.0f);
  EXPECT_EQ(m.pixel(db.x2 - 1, db.y2 - 1)[0], -1.0f);
  EXPECT_GE(m.pixel(b.x1, b.y1)[0], 0.0f);
}

TEST(MatteFromScribbles, Deterministic) {
  const Image plate = make_plate(kBounds, {kDisc});
  const Image scr = disc_scribbles();
  auto run = [&]() {
    Image m(kBounds, 1);
    EXPECT_TRUE(matte_from_scribbles(m.view(), plate.cview(), scr.cview()).is_ok());
    return m;
  };
  const std::uint64_t caller_state = cv::theRNG().state;
  const Image first = run();
  EXPECT_EQ(cv::theRNG().state, caller_state) << "the caller's RNG is restored";
  cv::theRNG().state = 12345;  // a caller who used the RNG meanwhile
  EXPECT_TRUE(bitwise_equal(first, run()));
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  const Image one_thread = run();
  const int many = std::max(2, cv::getNumberOfCPUs());
  cv::setNumThreads(many);
  const Image many_threads = run();
  cv::setNumThreads(threads);
  EXPECT_TRUE(bitwise_equal(first, one_thread)) << "OpenCV with 1 thread";
  EXPECT_TRUE(bitwise_equal(first, many_threads)) << "OpenCV with " << many << " threads";
  Image other;
  std::thread t([&] { other = run(); });
  t.join();
  EXPECT_TRUE(bitwise_equal(first, other)) << "on another thread (its own cv::theRNG)";
}

TEST(MatteFromScribbles, Errors) {
  const Image plate = make_plate(kBounds, {kDisc});
  Image m(kBounds, 1);
  {
    Image only_blue(kBounds, 4);
    blue_frame(only_blue);
    const Status s = matte_from_scribbles(m.view(), plate.cview(), only_blue.cview());
    EXPECT_EQ(s.code(), StatusCode::BadInput);
    EXPECT_NE(s.message().find("no red"), std::string::npos) << s.message();
  }
  {
    Image only_red(kBounds, 4);
    stroke(only_red, 80, 70, 112, 78, kRed);
    const Status s = matte_from_scribbles(m.view(), plate.cview(), only_red.cview());
    EXPECT_EQ(s.code(), StatusCode::BadInput);
    EXPECT_NE(s.message().find("no blue"), std::string::npos) << s.message();
  }
  {
    const Image small = disc_scribbles(Roi(0, 0, 96, 144));
    const Status s = matte_from_scribbles(m.view(), plate.cview(), small.cview());
    EXPECT_EQ(s.code(), StatusCode::BadInput);
    EXPECT_NE(s.message().find("96x144"), std::string::npos) << s.message();
    EXPECT_NE(s.message().find("192x144"), std::string::npos) << s.message();
  }
  {
    Image dot(kBounds, 4);
    dot.pixel(96, 72)[0] = dot.pixel(96, 72)[3] = 1.0f;  // one red pixel
    blue_frame(dot);
    const Status s = matte_from_scribbles(m.view(), plate.cview(), dot.cview());
    EXPECT_EQ(s.code(), StatusCode::BadInput);
    EXPECT_NE(s.message().find("at least 5"), std::string::npos) << s.message();
  }
  const Image scr = disc_scribbles();
  {
    Image rgba(kBounds, 4);
    const Status s = matte_from_scribbles(rgba.view(), plate.cview(), scr.cview());
    EXPECT_EQ(s.code(), StatusCode::BadInput);
    EXPECT_NE(s.message().find("4 channels"), std::string::npos) << s.message();
  }
  {
    Image small(Roi(0, 0, 100, 100), 1);
    const Status s = matte_from_scribbles(small.view(), plate.cview(), scr.cview());
    EXPECT_EQ(s.code(), StatusCode::BadInput);
    EXPECT_NE(s.message().find("100x100"), std::string::npos) << s.message();
  }
  {
    Image gray(kBounds, 1);
    EXPECT_EQ(matte_from_scribbles(m.view(), gray.cview(), scr.cview()).code(), StatusCode::BadInput);
    EXPECT_EQ(matte_from_scribbles(m.view(), ConstImageView(), scr.cview()).code(), StatusCode::BadInput);
  }
  for (auto bad : {+[](MatteOptions& o) { o.iterations = 0; }, +[](MatteOptions& o) { o.refine_radius = -1; },
                   +[](MatteOptions& o) { o.guided_eps = 0.0f; }, +[](MatteOptions& o) { o.max_work_side = 8; },
                   +[](MatteOptions& o) { o.scribbles.min_alpha = NAN; }}) {
    MatteOptions opt;
    bad(opt);
    EXPECT_EQ(matte_from_scribbles(m.view(), plate.cview(), scr.cview(), opt).code(), StatusCode::BadParam);
  }
}

// A real plate: the red-leaved tree of tests/data/backgrounds/bg_meadow.jpg
// (a 220x190 crop), with red strokes on its crown and blue on the sky, the
// green trees beside it and the bushes below.
TEST(MatteFromScribbles, RealPlateRedTree) {
  const std::string path = std::string(CELFX_TEST_DATA) + "/backgrounds/bg_meadow.jpg";
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  ASSERT_EQ(spec.width, 1280);
  ASSERT_EQ(spec.height, 720);
  std::vector<float> file(size_t(spec.width) * size_t(spec.height) * 3);
  ASSERT_TRUE(in->read_image(0, 0, 0, 3, OIIO::TypeFloat, file.data()));
  // File rows count down from the top; crop x [660, 880), y [220, 410).
  const int X0 = 660, Y0 = 220, W = 220, H = 190;
  const Roi b(0, 0, W, H);
  Image plate(b, 4), scr(b, 4), m(b, 1);
  auto lin = [](float e) { return e <= 0.04045f ? e / 12.92f : std::pow((e + 0.055f) / 1.055f, 2.4f); };
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float* f = &file[3 * (size_t(Y0 + H - 1 - y) * size_t(spec.width) + size_t(X0 + x))];
      float* p = plate.pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] = lin(f[c]);
      p[3] = 1.0f;
    }
  // Strokes in file coordinates relative to the crop (y down), flipped.
  auto st = [&](float x0, float y0, float x1, float y1, const float* rgb) {
    stroke(scr, x0, float(H) - y0, x1, float(H) - y1, rgb, 4.0f);
  };
  st(45, 70, 110, 60, kRed);
  st(70, 45, 85, 120, kRed);
  st(115, 95, 140, 100, kRed);
  st(10, 10, 210, 12, kBlue);     // sky above
  st(200, 20, 205, 60, kBlue);    // sky right
  st(185, 120, 215, 140, kBlue);  // green trees right
  st(175, 104, 215, 110, kBlue);  // their top against the sky
  st(20, 180, 200, 182, kBlue);   // ground below
  st(5, 40, 8, 120, kBlue);       // sky left
  ASSERT_TRUE(matte_from_scribbles(m.view(), plate.cview(), scr.cview()).is_ok());

  // Truth by colour: leaves of this tree are the only strongly red pixels of
  // the crop (sRGB R well above G and B).
  double inter = 0, uni = 0;
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float* f = &file[3 * (size_t(Y0 + H - 1 - y) * size_t(spec.width) + size_t(X0 + x))];
      const bool red_leaf = f[0] > 0.25f && f[0] > 1.6f * f[1] && f[0] > 1.6f * f[2];
      const bool mv = m.pixel(x, y)[0] >= 0.5f;
      inter += red_leaf && mv;
      uni += red_leaf || mv;
    }
  std::printf("bg_meadow red tree: IoU with red-leaf pixels %.4f\n", inter / uni);
  EXPECT_GT(inter / uni, 0.75);
  // Write the matte beside the crop for a look.
  if (auto out = OIIO::ImageOutput::create("png")) {
    std::vector<std::uint8_t> px(size_t(W) * size_t(H) * 3 * 2);
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        for (int c = 0; c < 3; ++c) {
          const float* f = &file[3 * (size_t(Y0 + H - 1 - y) * size_t(spec.width) + size_t(X0 + x))];
          const float* s = scr.pixel(x, y);
          const float v = (1.0f - s[3]) * f[c] + s[c];
          const size_t row = size_t(H - 1 - y) * size_t(2 * W);
          px[3 * (row + size_t(x)) + size_t(c)] = std::uint8_t(std::lround(255.0f * std::clamp(v, 0.0f, 1.0f)));
          px[3 * (row + size_t(W + x)) + size_t(c)] = std::uint8_t(std::lround(255.0f * m.pixel(x, y)[0]));
        }
    const std::string png = std::string(CELFX_TEST_OUT) + "/core_matte_meadow_tree.png";
    OIIO::ImageSpec os(2 * W, H, 3, OIIO::TypeUInt8);
    if (out->open(png, os)) {
      (void)out->write_image(OIIO::TypeUInt8, px.data());
      (void)out->close();
    }
  }
}
