// SPDX-License-Identifier: Apache-2.0
// The adapter's pixel conversions, layer packing and coordinate rounding.
#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <cstring>
#include <vector>

#include "ofx_support/plugin/adapter.h"
#include "ofx_support/plugin/bundle.h"
#include "ofx_support/plugin/pixels.h"

// This executable links the adapter library, whose entry points want a bundle.
namespace celfx::ofx {
std::vector<EffectFactory> bundle_effects() { return {}; }
}  // namespace celfx::ofx

namespace {

using namespace celfx;
using namespace celfx::ofx;

TEST(Half, KnownValues) {
  EXPECT_EQ(float_to_half(0.0f), 0x0000);
  EXPECT_EQ(float_to_half(-0.0f), 0x8000);
  EXPECT_EQ(float_to_half(1.0f), 0x3c00);
  EXPECT_EQ(float_to_half(0.5f), 0x3800);
  EXPECT_EQ(float_to_half(-2.0f), 0xc000);
  EXPECT_EQ(float_to_half(65504.0f), 0x7bff);
  EXPECT_EQ(float_to_half(1e6f), 0x7c00);                  // overflow: infinity
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -24)), 0x0001);  // smallest subnormal
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -26)), 0x0000);  // below half of it
  EXPECT_EQ(float_to_half(1.0f + std::ldexp(1.0f, -11)), 0x3c00);      // tie: to even
  EXPECT_EQ(float_to_half(1.0f + 3 * std::ldexp(1.0f, -11)), 0x3c02);  // tie: to even, up
  EXPECT_EQ(float_to_half(INFINITY), 0x7c00);
  EXPECT_EQ(float_to_half(NAN) & 0x7c00, 0x7c00);
  EXPECT_NE(float_to_half(NAN) & 0x03ff, 0);
  EXPECT_EQ(half_to_float(0x3c00), 1.0f);
  EXPECT_EQ(half_to_float(0xc000), -2.0f);
  EXPECT_EQ(half_to_float(0x0001), std::ldexp(1.0f, -24));
  EXPECT_EQ(half_to_float(0x7c00), INFINITY);
  EXPECT_TRUE(std::isnan(half_to_float(0x7e00)));
}

TEST(Half, EveryHalfRoundTrips) {
  for (uint32_t h = 0; h < 0x10000; ++h) {
    const float f = half_to_float(uint16_t(h));
    if (std::isnan(f)) continue;
    ASSERT_EQ(float_to_half(f), h) << "half 0x" << std::hex << h;
  }
}

TEST(Depth, ParsesOfxNames) {
  EXPECT_EQ(parse_depth(kOfxBitDepthFloat), Depth::Float);
  EXPECT_EQ(parse_depth(kOfxBitDepthHalf), Depth::Half);
  EXPECT_EQ(parse_depth(kOfxBitDepthShort), Depth::Short);
  EXPECT_EQ(parse_depth(kOfxBitDepthByte), Depth::Byte);
  EXPECT_FALSE(parse_depth(kOfxBitDepthNone));
  EXPECT_FALSE(parse_depth("OfxBitDepthDouble"));
}

// A host image of `depth` over `bounds` with top-down rows (negative rowBytes)
// and padding, like some hosts hand out.
struct HostBuffer {
  HostBuffer(const Roi& bounds, int nch, Depth depth, size_t elem) {
    im.bounds = bounds;
    im.nchannels = nch;
    im.depth = depth;
    row = ptrdiff_t(size_t(bounds.width()) * size_t(nch) * elem + 8);
    bytes.assign(size_t(bounds.height()) * size_t(row), std::byte{0});
    // Row y1 is the last one in memory.
    im.data = bytes.data() + size_t(bounds.height() - 1) * size_t(row);
    im.row_bytes = -row;
  }
  template <typename T>
  T* at(int x, int y, int c) {
    auto* p = static_cast<std::byte*>(im.data) + ptrdiff_t(y - im.bounds.y1) * im.row_bytes;
    return reinterpret_cast<T*>(p) + ptrdiff_t(x - im.bounds.x1) * im.nchannels + c;
  }
  HostImage im;
  ptrdiff_t row = 0;
  std::vector<std::byte> bytes;
};

TEST(ToFloat, BytesShortsAndHalvesWithNegativeRowBytes) {
  const Roi b(-2, 3, 3, 6);
  HostBuffer u8(b, 4, Depth::Byte, 1), u16(b, 1, Depth::Short, 2), f16(b, 3, Depth::Half, 2);
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      for (int c = 0; c < 4; ++c) *u8.at<uint8_t>(x, y, c) = uint8_t((x + 2) * 40 + c);
      *u16.at<uint16_t>(x, y, 0) = uint16_t((y - 3) * 30000);
      for (int c = 0; c < 3; ++c) *f16.at<uint16_t>(x, y, c) = float_to_half(float(x) * 0.5f + float(c));
    }
  Image a = to_float(u8.im), s = to_float(u16.im), h = to_float(f16.im);
  ASSERT_EQ(a.bounds(), b);
  ASSERT_EQ(a.nchannels(), 4);
  ASSERT_EQ(s.nchannels(), 1);
  ASSERT_EQ(h.nchannels(), 3);
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      for (int c = 0; c < 4; ++c) EXPECT_FLOAT_EQ(a.pixel(x, y)[c], float((x + 2) * 40 + c) / 255.0f);
      EXPECT_FLOAT_EQ(s.pixel(x, y)[0], float((y - 3) * 30000) / 65535.0f);
      for (int c = 0; c < 3; ++c) EXPECT_FLOAT_EQ(h.pixel(x, y)[c], float(x) * 0.5f + float(c));
    }
}

Image layer_image(const Roi& b, int n) {
  Image im(b, n);
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x)
      for (int c = 0; c < n; ++c) im.pixel(x, y)[c] = 0.1f * float(c + 1) + 0.01f * float(x) + 0.001f * float(y);
  return im;
}

TEST(WriteLayer, PacksIntoRgbaFloat) {
  const Roi out_bounds(0, 0, 6, 4), window(1, 1, 5, 3);
  for (int n = 1; n <= 4; ++n) {
    Image out(out_bounds, 4);
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 6; ++x)
        for (int c = 0; c < 4; ++c) out.pixel(x, y)[c] = -7.0f;
    HostImage dst{out.data(), out.bounds(), out.row_bytes(), 4, Depth::Float};
    Image layer = layer_image(window, n);
    write_layer(layer.cview(), dst);
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 6; ++x) {
        const float* px = out.pixel(x, y);
        if (!window.contains(x, y)) {
          for (int c = 0; c < 4; ++c) ASSERT_EQ(px[c], -7.0f) << "outside the window";
          continue;
        }
        for (int c = 0; c < 4; ++c) {
          float want = c < n ? layer.pixel(x, y)[c] : (c == 3 ? 1.0f : 0.0f);
          EXPECT_EQ(px[c], want) << "n=" << n << " c=" << c;
        }
      }
  }
}

TEST(WriteLayer, ConvertsToBytesAndAlpha) {
  const Roi b(0, 0, 2, 1);
  Image layer(b, 3);
  const float v[2][3] = {{0.0f, 0.5f, 1.0f}, {-1.0f, 2.0f, NAN}};
  for (int x = 0; x < 2; ++x)
    for (int c = 0; c < 3; ++c) layer.pixel(x, 0)[c] = v[x][c];
  HostBuffer u8(b, 4, Depth::Byte, 1);
  write_layer(layer.cview(), u8.im);
  const uint8_t want[2][4] = {{0, 128, 255, 255}, {0, 255, 0, 255}};
  for (int x = 0; x < 2; ++x)
    for (int c = 0; c < 4; ++c) EXPECT_EQ(*u8.at<uint8_t>(x, 0, c), want[x][c]) << x << "," << c;

  // Into an Alpha image: a 1-channel layer gives its channel, others alpha.
  Image one(b, 1);
  one.pixel(0, 0)[0] = 0.75f;
  one.pixel(1, 0)[0] = 0.25f;
  Image alpha(b, 1);
  HostImage dst{alpha.data(), b, alpha.row_bytes(), 1, Depth::Float};
  write_layer(one.cview(), dst);
  EXPECT_EQ(alpha.pixel(0, 0)[0], 0.75f);
  write_layer(layer.cview(), dst);
  EXPECT_EQ(alpha.pixel(0, 0)[0], 1.0f);
}

TEST(Coords, RoundOutwardsAndRoundTrip) {
  EXPECT_EQ(canonical_to_pixels({0.5, 0.5, 10.2, 9.9}, 1, 1), Roi(0, 0, 11, 10));
  EXPECT_EQ(canonical_to_pixels({-3, -3, 7, 5}, 0.5, 0.5), Roi(-2, -2, 4, 3));
  for (double s : {1.0, 0.5, 0.25, 0.3, 1.0 / 3.0}) {
    const Roi r(-7, 3, 101, 55);
    EXPECT_EQ(canonical_to_pixels(pixels_to_canonical(r, s, s), s, s), r) << "scale " << s;
  }
  OfxRectD c = pixels_to_canonical(Roi(2, 4, 6, 8), 0.5, 0.25);
  EXPECT_EQ(c.x1, 4);
  EXPECT_EQ(c.y1, 16);
  EXPECT_EQ(c.x2, 12);
  EXPECT_EQ(c.y2, 32);
}

TEST(Coords, InfiniteRegionsStayInfiniteWithoutOverflow) {
  const OfxRectD inf{double(INT_MIN), double(INT_MIN), double(INT_MAX), double(INT_MAX)};
  Roi r = canonical_to_pixels(inf, 0.5, 0.5);
  EXPECT_EQ(r, Roi(-kPixelLimit, -kPixelLimit, kPixelLimit, kPixelLimit));
  EXPECT_GT(r.width(), 0);
  OfxRectD back = pixels_to_canonical(r, 0.5, 0.5);
  EXPECT_EQ(back.x1, double(INT_MIN));
  EXPECT_EQ(back.x2, double(INT_MAX));
  EXPECT_EQ(canonical_to_pixels({-1e300, 0, 1e300, NAN}, 1, 1), Roi(-kPixelLimit, 0, kPixelLimit, 0));
}

TEST(Components, OfxNames) {
  EXPECT_EQ(components_count(kOfxImageComponentRGBA), 4);
  EXPECT_EQ(components_count(kOfxImageComponentRGB), 3);
  EXPECT_EQ(components_count(kOfxImageComponentAlpha), 1);
  EXPECT_EQ(components_count("NatronOfxImageComponentXY"), 0);
  EXPECT_STREQ(components_name(Components::Alpha), kOfxImageComponentAlpha);
}

}  // namespace

// --- Natron plane strings (ofx_support/planes.h) -------------------------------

#include "ofx_support/planes.h"

TEST(PlaneStrings, EncodeAndDecode) {
  using celfx::ofx_planes::decode_plane;
  using celfx::ofx_planes::encode_plane;
  EXPECT_EQ(encode_plane({"shadow", {"R", "G", "B", "A"}, ""}),
            "NatronOfxImageComponentsPlaneName_shadow_Channel_R_Channel_G_Channel_B_Channel_A");
  EXPECT_EQ(encode_plane({"N", {"X", "Y", "Z"}, "Normals"}),
            "NatronOfxImageComponentsPlaneName_N_PlaneLabel_Normals_Channel_X_Channel_Y_Channel_Z");
  auto p = decode_plane("NatronOfxImageComponentsPlaneName_fr.id.position_PlaneLabel_Position_ChannelsLabel_XYZ"
                        "_Channel_X_Channel_Y_Channel_Z");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->name, "fr.id.position");
  EXPECT_EQ(p->label, "Position");
  EXPECT_EQ(p->channels, (std::vector<std::string>{"X", "Y", "Z"}));
  auto q = decode_plane(encode_plane({"Lines", {"Y"}, ""}));
  ASSERT_TRUE(q);
  EXPECT_EQ(q->name, "Lines");
  EXPECT_EQ(q->channels.size(), 1u);
  // Not planes: no channel, five channels, another prefix, an empty channel.
  EXPECT_FALSE(decode_plane("NatronOfxImageComponentsPlaneName_x"));
  EXPECT_FALSE(decode_plane("NatronOfxImageComponentsPlaneName_x_Channel_A_Channel_B_Channel_C_Channel_D_Channel_E"));
  EXPECT_FALSE(decode_plane("OfxImageComponentRGBA"));
  EXPECT_FALSE(decode_plane("NatronOfxImageComponentsPlaneName_x_Channel_"));
  EXPECT_EQ(encode_plane({"a_Channel_b", {"R"}, ""}), "");  // cannot be encoded
  EXPECT_EQ(encode_plane({"five", {"A", "B", "C", "D", "E"}, ""}), "");
  EXPECT_TRUE(celfx::ofx_planes::is_colour("uk.co.thefoundry.OfxImagePlaneColour"));
}
