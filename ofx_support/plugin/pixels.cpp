// SPDX-License-Identifier: Apache-2.0
#include "ofx_support/plugin/pixels.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

#include "celfx_ofx/image_effect.h"

namespace celfx::ofx {
namespace {

size_t depth_bytes(Depth d) {
  switch (d) {
    case Depth::Byte: return 1;
    case Depth::Short:
    case Depth::Half: return 2;
    case Depth::Float: return 4;
  }
  return 4;
}

std::byte* element(const HostImage& im, int x, int y, int c) {
  auto* row = static_cast<std::byte*>(im.data) + std::ptrdiff_t(y - im.bounds.y1) * im.row_bytes;
  return row + (std::ptrdiff_t(x - im.bounds.x1) * im.nchannels + c) * std::ptrdiff_t(depth_bytes(im.depth));
}

float load(const std::byte* p, Depth d) {
  switch (d) {
    case Depth::Byte: return float(std::to_integer<uint8_t>(*p)) / 255.0f;
    case Depth::Short: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return float(v) / 65535.0f;
    }
    case Depth::Half: {
      uint16_t v;
      std::memcpy(&v, p, 2);
      return half_to_float(v);
    }
    case Depth::Float: {
      float v;
      std::memcpy(&v, p, 4);
      return v;
    }
  }
  return 0.0f;
}

template <typename T>
T quantise(float v, float top) {
  if (!(v > 0.0f)) return 0;  // also NaN
  if (v >= 1.0f) return T(top);
  return T(v * top + 0.5f);
}

void store(std::byte* p, Depth d, float v) {
  switch (d) {
    case Depth::Byte: *p = std::byte(quantise<uint8_t>(v, 255.0f)); break;
    case Depth::Short: {
      uint16_t q = quantise<uint16_t>(v, 65535.0f);
      std::memcpy(p, &q, 2);
      break;
    }
    case Depth::Half: {
      uint16_t h = float_to_half(v);
      std::memcpy(p, &h, 2);
      break;
    }
    case Depth::Float: std::memcpy(p, &v, 4); break;
  }
}

}  // namespace

std::optional<Depth> parse_depth(std::string_view d) {
  if (d == kOfxBitDepthFloat) return Depth::Float;
  if (d == kOfxBitDepthHalf) return Depth::Half;
  if (d == kOfxBitDepthShort) return Depth::Short;
  if (d == kOfxBitDepthByte) return Depth::Byte;
  return std::nullopt;
}

Image to_float(const HostImage& src) {
  Image dst(src.bounds, src.nchannels);
  for (int y = src.bounds.y1; y < src.bounds.y2; ++y)
    for (int x = src.bounds.x1; x < src.bounds.x2; ++x) {
      float* out = dst.pixel(x, y);
      for (int c = 0; c < src.nchannels; ++c) out[c] = load(element(src, x, y, c), src.depth);
    }
  return dst;
}

void write_layer(ConstImageView layer, const HostImage& dst) {
  const int n = layer.nchannels();
  const Roi& b = layer.bounds();
  for (int y = b.y1; y < b.y2; ++y) {
    const float* in = layer.pixel(b.x1, y);
    for (int x = b.x1; x < b.x2; ++x, in += n) {
      std::array<float, 4> rgba{0.0f, 0.0f, 0.0f, 1.0f};
      for (int c = 0; c < n && c < 4; ++c) rgba[size_t(c)] = in[c];
      if (dst.nchannels == 1) {
        store(element(dst, x, y, 0), dst.depth, n == 1 ? in[0] : rgba[3]);
      } else {
        for (int c = 0; c < dst.nchannels && c < 4; ++c) store(element(dst, x, y, c), dst.depth, rgba[size_t(c)]);
      }
    }
  }
}

float half_to_float(uint16_t h) {
  const uint32_t sign = uint32_t(h & 0x8000u) << 16;
  const uint32_t exp = (h >> 10) & 0x1fu;
  const uint32_t mant = h & 0x3ffu;
  if (exp == 0) {  // zero or subnormal: mant * 2^-24
    float f = std::ldexp(float(mant), -24);
    return sign ? -f : f;
  }
  uint32_t bits = exp == 31 ? (sign | 0x7f800000u | (mant << 13)) : (sign | ((exp + 112u) << 23) | (mant << 13));
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

uint16_t float_to_half(float f) {
  uint32_t x;
  std::memcpy(&x, &f, 4);
  const auto sign = uint16_t((x >> 16) & 0x8000u);
  const int exp = int((x >> 23) & 0xffu);
  uint32_t mant = x & 0x7fffffu;
  if (exp == 255) return uint16_t(sign | 0x7c00u | (mant ? 0x200u : 0u));  // inf, nan
  const int e = exp - 127 + 15;
  if (e >= 31) return uint16_t(sign | 0x7c00u);  // overflow: inf
  if (e <= 0) {                                  // half subnormal or zero
    if (e < -10) return sign;
    mant |= 0x800000u;
    const int shift = 14 - e;
    uint32_t m = mant >> shift;
    const uint32_t rem = mant & ((1u << shift) - 1u), half = 1u << (shift - 1);
    if (rem > half || (rem == half && (m & 1u))) ++m;  // round to nearest even
    return uint16_t(sign | m);
  }
  uint32_t h = uint32_t(sign) | (uint32_t(e) << 10) | (mant >> 13);
  const uint32_t rem = mant & 0x1fffu;
  if (rem > 0x1000u || (rem == 0x1000u && (h & 1u))) ++h;  // a carry into the exponent is right
  return uint16_t(h);
}

}  // namespace celfx::ofx
