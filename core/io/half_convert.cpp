// SPDX-License-Identifier: Apache-2.0
// Pixel conversion between file channels and float32 (exr_detail.h).
#include <Imath/half.h>

#include <cpuid.h>
#include <immintrin.h>

#include <OpenImageIO/parallel.h>

#include <cstdint>
#include <cstring>

#include "core/io/exr_detail.h"

namespace celfx::exr_detail {
namespace {

// Element types, as tags: how a stored value becomes a float. Integer image
// formats are normalised as code / (2^bits - 1), computed exactly; EXR's
// 32-bit UINT channels (ids) convert by value.
struct HalfElem {
  using Stored = uint16_t;
  static float get(Stored b) { return imath_half_to_float(b); }
};
struct FloatElem {
  using Stored = float;
  static float get(Stored f) { return f; }
};
struct UIntElem {
  using Stored = uint32_t;
  static float get(Stored u) { return float(u); }
};
struct U8Elem {
  using Stored = uint8_t;
  static float get(Stored u) { return float(u) / 255.0f; }
};
struct U16Elem {
  using Stored = uint16_t;
  static float get(Stored u) { return float(u) / 65535.0f; }
};

template <typename T>
inline T load(const std::byte* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // native buffers may hold floats at 2-byte offsets
  return v;
}
template <typename T>
inline void store(std::byte* p, T v) {
  std::memcpy(p, &v, sizeof(T));
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define CELFX_IO_F16C 1
// Half <-> float with the F16C instructions where the CPU has them (checked
// at run time): the bulk of a passthrough's own work. Values are identical
// to Imath's (round to nearest even, NaN and Inf kept).
// F16C is read from CPUID itself: clang (14) does not know "f16c" as a
// __builtin_cpu_supports feature.
bool have_f16c() {
  static const bool yes = [] {
    unsigned a = 0, b = 0, c = 0, d = 0;
    return __builtin_cpu_supports("avx") && __get_cpuid(1, &a, &b, &c, &d) && (c & bit_F16C) != 0;
  }();
  return yes;
}

constexpr int kBlock = 1024;  // values converted per step, on the stack

__attribute__((target("avx,f16c"))) void half_row_to_float_f16c(const std::byte* s, std::ptrdiff_t sxs, std::byte* d,
                                                                 std::ptrdiff_t dxs, int width, int nch) {
  alignas(32) uint16_t h[kBlock];
  alignas(32) float f[kBlock];
  const int per_block = kBlock / nch;
  for (int x0 = 0; x0 < width; x0 += per_block) {
    const int np = std::min(per_block, width - x0);
    const std::byte* sp = s + x0 * sxs;
    int k = 0;
    for (int x = 0; x < np; ++x, sp += sxs)
      for (int c = 0; c < nch; ++c) h[k++] = load<uint16_t>(sp + 2 * c);
    std::byte* dp = d + x0 * dxs;
    const bool contiguous = dxs == std::ptrdiff_t(nch * sizeof(float));
    float* out = contiguous ? reinterpret_cast<float*>(dp) : f;  // layer pixels are float-aligned
    int i = 0;
    for (; i + 8 <= k; i += 8)
      _mm256_storeu_ps(out + i, _mm256_cvtph_ps(_mm_load_si128(reinterpret_cast<const __m128i*>(h + i))));
    for (; i < k; ++i) out[i] = imath_half_to_float(h[i]);
    if (!contiguous)
      for (int x = 0; x < np; ++x, dp += dxs) std::memcpy(dp, f + x * nch, size_t(nch) * sizeof(float));
  }
}

__attribute__((target("avx,f16c"))) void float_row_to_half_f16c(const std::byte* s, std::ptrdiff_t sxs, std::byte* d,
                                                                 std::ptrdiff_t dxs, int width, int nch) {
  alignas(32) float f[kBlock];
  alignas(32) uint16_t h[kBlock];
  const int per_block = kBlock / nch;
  for (int x0 = 0; x0 < width; x0 += per_block) {
    const int np = std::min(per_block, width - x0);
    const std::byte* sp = s + x0 * sxs;
    const int k = np * nch;
    const float* in = f;
    if (sxs == std::ptrdiff_t(nch * sizeof(float)))
      in = reinterpret_cast<const float*>(sp);  // layer pixels are float-aligned
    else
      for (int x = 0; x < np; ++x, sp += sxs) std::memcpy(f + x * nch, sp, size_t(nch) * sizeof(float));
    int i = 0;
    for (; i + 8 <= k; i += 8)
      _mm_store_si128(reinterpret_cast<__m128i*>(h + i), _mm256_cvtps_ph(_mm256_loadu_ps(in + i), _MM_FROUND_TO_NEAREST_INT));
    for (; i < k; ++i) h[i] = imath_float_to_half(in[i]);
    std::byte* dp = d + x0 * dxs;
    int j = 0;
    for (int x = 0; x < np; ++x, dp += dxs)
      for (int c = 0; c < nch; ++c) store<uint16_t>(dp + 2 * c, h[j++]);
  }
}
#endif

// Converts nrows x width pixels of nch channels (any strides, in bytes) from
// Src elements to float32, or float32 to half (ToHalf) or float.
template <typename Src, bool ToHalf>
void convert_rows_t(int64_t nrows, int width, int nch, const std::byte* src, std::ptrdiff_t sxs, std::ptrdiff_t sys,
                    std::byte* dst, std::ptrdiff_t dxs, std::ptrdiff_t dys) {
  using S = typename Src::Stored;
  auto row = [&](int64_t r) {
    const std::byte* s = src + r * sys;
    std::byte* d = dst + r * dys;
#ifdef CELFX_IO_F16C
    if (nch <= kBlock && have_f16c()) {
      if constexpr (std::is_same_v<Src, HalfElem> && !ToHalf) return half_row_to_float_f16c(s, sxs, d, dxs, width, nch);
      if constexpr (std::is_same_v<Src, FloatElem> && ToHalf) return float_row_to_half_f16c(s, sxs, d, dxs, width, nch);
    }
#endif
    for (int x = 0; x < width; ++x, s += sxs, d += dxs)
      for (int c = 0; c < nch; ++c) {
        const float f = Src::get(load<S>(s + c * std::ptrdiff_t(sizeof(S))));
        if constexpr (ToHalf)
          store<uint16_t>(d + c * std::ptrdiff_t(sizeof(uint16_t)), imath_float_to_half(f));
        else
          store<float>(d + c * std::ptrdiff_t(sizeof(float)), f);
      }
  };
  const int64_t values = nrows * int64_t(width) * nch;
  if (values < (int64_t(1) << 16)) {
    for (int64_t r = 0; r < nrows; ++r) row(r);
  } else {
    OIIO::parallel_for(int64_t(0), nrows, row, OIIO::paropt(0, OIIO::paropt::SplitDir::Y, 4));
  }
}

}  // namespace

// File channels (type `st`, any layout) to float32 pixels. `uint_by_value`:
// 32-bit unsigned values convert by value (EXR ids) rather than normalised.
void rows_to_float(int64_t nrows, int width, int nch, const std::byte* src, TypeDesc st, bool uint_by_value,
                   std::ptrdiff_t sxs, std::ptrdiff_t sys, float* dst, std::ptrdiff_t dxs, std::ptrdiff_t dys) {
  auto* d = reinterpret_cast<std::byte*>(dst);
  if (st == OIIO::TypeHalf) return convert_rows_t<HalfElem, false>(nrows, width, nch, src, sxs, sys, d, dxs, dys);
  if (st == OIIO::TypeFloat) return convert_rows_t<FloatElem, false>(nrows, width, nch, src, sxs, sys, d, dxs, dys);
  if (st == OIIO::TypeUInt8) return convert_rows_t<U8Elem, false>(nrows, width, nch, src, sxs, sys, d, dxs, dys);
  if (st == OIIO::TypeUInt16) return convert_rows_t<U16Elem, false>(nrows, width, nch, src, sxs, sys, d, dxs, dys);
  if (st == OIIO::TypeUInt && uint_by_value)
    return convert_rows_t<UIntElem, false>(nrows, width, nch, src, sxs, sys, d, dxs, dys);
  // Anything else (signed integers, double, 32-bit integer formats): OIIO's rules.
  OIIO::parallel_convert_image(nch, width, int(nrows), 1, src, st, sxs, sys, OIIO::AutoStride, dst, OIIO::TypeFloat,
                               dxs, dys, OIIO::AutoStride);
}

// float32 pixels to half or float file channels.
void rows_from_float(int64_t nrows, int width, int nch, const float* src, std::ptrdiff_t sxs, std::ptrdiff_t sys,
                     std::byte* dst, StorageType dt, std::ptrdiff_t dxs, std::ptrdiff_t dys) {
  const auto* s = reinterpret_cast<const std::byte*>(src);
  if (dt == StorageType::Half)
    convert_rows_t<FloatElem, true>(nrows, width, nch, s, sxs, sys, dst, dxs, dys);
  else
    convert_rows_t<FloatElem, false>(nrows, width, nch, s, sxs, sys, dst, dxs, dys);
}

}  // namespace celfx::exr_detail
