// SPDX-License-Identifier: Apache-2.0
#include "core/algo/blur.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "core/algo/blur_scratch.h"
#include "core/algo/cpu.h"
#include "core/algo/parallel.h"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#elif defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace celfx {
namespace {

// Below this sigma a sampled kernel is short (at most 19 taps) and exact;
// above it the extended box cascade costs the same whatever sigma is.
constexpr float kBoxMinSigma = 3.0f;
constexpr float kMaxSigma = 2000.0f;
// Passes of the extended box cascade. Four passes approximate the Gaussian
// closely (the result is a smooth piecewise cubic) with a support of about
// 3.5 sigma.
constexpr int kBoxPasses = 4;
// Values filtered together: the lanes of a line buffer (buf[i * lanes + l]
// is lane l of sample i), stored in float with zero padding beyond both
// ends so the inner loops have no bounds tests. The horizontal pass packs
// kRowLanes / nchannels rows side by side, the vertical pass a strip of
// kColumnLanes / nchannels columns (two buffers of a 4K strip, 2 x 560 KB,
// stay in L2), so the inner loops run over a fixed number of independent
// lanes and vectorise.
constexpr int kRowLanes = 16;
constexpr int kColumnLanes = 64;
constexpr int kMaxStackLanes = 64;

// A buffer of n floats (uninitialised, or zeros) from the process' scratch
// pool (blur_scratch.h: kept between calls within its cap).
class Scratch {
 public:
  explicit Scratch(size_t n, bool zero = false) : data_(take_scratch_block(n, size_)) {
    if (zero) std::fill(data_.get(), data_.get() + n, 0.0f);
  }
  ~Scratch() { give_scratch_block(std::move(data_), size_); }
  Scratch(const Scratch&) = delete;
  Scratch& operator=(const Scratch&) = delete;
  float* data() { return data_.get(); }

 private:
  size_t size_ = 0;
  std::unique_ptr<float[]> data_;
};

// The extended box filter of Gwosdek, Grewenig, Bruhn & Weickert,
// "Theoretical foundations of Gaussian convolution by extended box
// filtering" (SSVM 2011): a box of radius r plus a fractional weight alpha at
// +-(r+1), chosen so that kBoxPasses passes have exactly the variance sigma^2.
// Unlike a recursive filter its support is finite, so a pixel's value does
// not depend on how far the region processed extends around it.
struct ExtendedBox {
  int r = 0;
  float c_inner = 0, c_outer = 0;  // weight of taps |j| <= r, and of |j| = r+1
};

ExtendedBox extended_box(double sigma) {
  const double v = sigma * sigma / kBoxPasses;  // variance per pass
  ExtendedBox b;
  b.r = int(std::floor((std::sqrt(1.0 + 12.0 * v) - 1.0) / 2.0));
  const double r = b.r;
  const double alpha = (2 * r + 1) * (r * (r + 1) / 3.0 - v) / (2.0 * (v - (r + 1) * (r + 1)));
  const double norm = 2 * r + 1 + 2 * alpha;
  b.c_inner = float(1.0 / norm);
  b.c_outer = float(alpha / norm);
  return b;
}

std::vector<float> gaussian_kernel(double sigma, int radius) {
  std::vector<double> k(size_t(2 * radius + 1));
  double sum = 0;
  for (int i = -radius; i <= radius; ++i) sum += k[size_t(i + radius)] = std::exp(-0.5 * i * i / (sigma * sigma));
  std::vector<float> out(k.size());
  for (size_t i = 0; i < k.size(); ++i) out[i] = float(k[i] / sum);
  return out;
}

// The box passes of one line, fused: at step t pass k (0-based) computes
// its output sample t - (k + 1)(r + 1), reading the previous pass' newest
// 2r + 3 samples from a ring, so the working set stays in L1 whatever the
// line's length. Each pass starts at the virtual sample -(r + 1) with a
// zero running sum; stepping it to sample 0 adds in[0] .. in[r] in order,
// exactly as summing the first window would, so the result is the
// cascade's, bitwise, whatever the line's length.
//
// The lane arithmetic of one step (every active pass, every lane) is one
// call of a LaneOps function, plain or vectorised (SSE2, or AVX2 where the
// processor has it, chosen at run time): the same operations in the same
// order in each, so every lane gets the same bits whichever ran it.
struct StepPtrs {
  const float* lo[kBoxPasses];
  const float* hi[kBoxPasses];
  const float* drop[kBoxPasses];
  float* out[kBoxPasses];   // null: no output (outside the line, last pass)
  bool zero[kBoxPasses];    // write zeros to out instead (ring rows outside the line)
};

// For passes [k0, k1) over n lanes: out = ci * sum + co * (lo + hi);
// sum += hi - drop. sums: kBoxPasses * n floats.
using StepFn = void (*)(float* sums, const StepPtrs& p, int k0, int k1, int n, float ci, float co);

void step_plain(float* sums, const StepPtrs& p, int k0, int k1, int n, float ci, float co) {
  for (int k = k0; k < k1; ++k) {
    float* s = sums + std::ptrdiff_t(k) * n;
    const float *lo = p.lo[k], *hi = p.hi[k], *drop = p.drop[k];
    float* o = p.out[k];
    for (int l = 0; l < n; ++l) {
      if (o) o[l] = p.zero[k] ? 0.0f : ci * s[l] + co * (lo[l] + hi[l]);
      s[l] += hi[l] - drop[l];
    }
  }
}

#if defined(__SSE2__)
void step_sse(float* sums, const StepPtrs& p, int k0, int k1, int n, float ci, float co) {
  const __m128 vci = _mm_set1_ps(ci), vco = _mm_set1_ps(co);
  for (int k = k0; k < k1; ++k) {
    float* s = sums + std::ptrdiff_t(k) * n;
    const float *lo = p.lo[k], *hi = p.hi[k], *drop = p.drop[k];
    float* o = p.out[k];
    const bool z = p.zero[k];
    for (int l = 0; l + 4 <= n; l += 4) {
      const __m128 sv = _mm_loadu_ps(s + l), h = _mm_loadu_ps(hi + l);
      if (o)
        _mm_storeu_ps(o + l, z ? _mm_setzero_ps()
                               : _mm_add_ps(_mm_mul_ps(vci, sv), _mm_mul_ps(vco, _mm_add_ps(_mm_loadu_ps(lo + l), h))));
      _mm_storeu_ps(s + l, _mm_add_ps(sv, _mm_sub_ps(h, _mm_loadu_ps(drop + l))));
    }
  }
}
#endif

#if defined(CELFX_AVX2_TARGET)
#define CELFX_BLUR_AVX2 1
__attribute__((target("avx2"))) void step_avx2(float* sums, const StepPtrs& p, int k0, int k1, int n, float ci,
                                               float co) {
  const __m256 vci = _mm256_set1_ps(ci), vco = _mm256_set1_ps(co);
  for (int k = k0; k < k1; ++k) {
    float* s = sums + std::ptrdiff_t(k) * n;
    const float *lo = p.lo[k], *hi = p.hi[k], *drop = p.drop[k];
    float* o = p.out[k];
    const bool z = p.zero[k];
    for (int l = 0; l + 8 <= n; l += 8) {
      const __m256 sv = _mm256_loadu_ps(s + l), h = _mm256_loadu_ps(hi + l);
      if (o)
        _mm256_storeu_ps(o + l, z ? _mm256_setzero_ps()
                                  : _mm256_add_ps(_mm256_mul_ps(vci, sv),
                                                  _mm256_mul_ps(vco, _mm256_add_ps(_mm256_loadu_ps(lo + l), h))));
      _mm256_storeu_ps(s + l, _mm256_add_ps(sv, _mm256_sub_ps(h, _mm256_loadu_ps(drop + l))));
    }
  }
}
#endif

// The widest step for n lanes: AVX2 for multiples of 8, SSE2 for
// multiples of 4, else plain.
StepFn step_for(int n) {
#if defined(CELFX_BLUR_AVX2)
  if (n % 8 == 0 && cpu_has_avx2()) return step_avx2;
#endif
#if defined(__SSE2__)
  if (n % 4 == 0) return step_sse;
#endif
  return step_plain;
}

// `in` (r + 1 zero samples beyond each end) to `out` over n lanes at
// `in`/`out` (`lanes` apart per sample); `ring` holds
// (kBoxPasses - 1) * (2r + 3) * n floats and `sums` kBoxPasses * n; `zeros`
// at least n zeros.
void box_cascade(int n, const float* in, float* out, int len, int lanes, const ExtendedBox& b, float* ring,
                 float* sums, const float* zeros) {
  const StepFn step = step_for(n);
  const int r = b.r, R = 2 * r + 3, pad = r + 1;
  std::fill(sums, sums + std::ptrdiff_t(kBoxPasses) * n, 0.0f);
  std::fill(ring, ring + std::ptrdiff_t(kBoxPasses - 1) * R * n, 0.0f);
  int newest[kBoxPasses - 1];  // slot of each ring's newest sample
  for (int& h : newest) h = R - 1;
  auto slot = [&](int k, int h) { return ring + (std::ptrdiff_t(k) * R + h) * n; };
  auto source = [&](int m) { return (m >= -pad && m < len + pad) ? in + std::ptrdiff_t(m) * lanes : zeros; };
  const int steps = len + kBoxPasses * (r + 1);
  StepPtrs p{};
  for (int t = 0; t < steps; ++t) {
    int active = 0;
    for (int k = 0; k < kBoxPasses; ++k) {
      const int i = t - (k + 1) * (r + 1);  // pass k's output sample
      if (i < -(r + 1)) break;              // not started yet, nor the later passes
      active = k + 1;
      if (k == 0) {
        p.hi[0] = source(i + r + 1);
        p.drop[0] = source(i - r);
        p.lo[0] = source(i - r - 1);
      } else {
        const int h = newest[k - 1];
        p.hi[k] = slot(k - 1, h);
        p.drop[k] = slot(k - 1, h + 2 < R ? h + 2 : h + 2 - R);
        p.lo[k] = slot(k - 1, h + 1 < R ? h + 1 : h + 1 - R);
      }
      const bool inside = i >= 0 && i < len;
      p.zero[k] = false;
      if (k + 1 < kBoxPasses) {
        int& h = newest[k];
        h = h + 1 < R ? h + 1 : 0;
        p.out[k] = slot(k, h);
        p.zero[k] = !inside;
      } else {
        p.out[k] = inside ? out + std::ptrdiff_t(i) * lanes : nullptr;
      }
    }
    step(sums, p, 0, active, n, b.c_inner, b.c_outer);
  }
}

// out[i] = sum_k w[k] in[i + k - radius] over n lanes; `in` holds `radius`
// zero samples beyond each end.
void kernel_plain(const float* in, float* out, int len, int lanes, int n, const std::vector<float>& w) {
  const int radius = int(w.size() / 2);
  float acc[kMaxStackLanes];
  for (int i = 0; i < len; ++i) {
    std::fill(acc, acc + n, 0.0f);
    for (int k = 0; k <= 2 * radius; ++k) {
      const float wk = w[size_t(k)];
      const float* x = in + std::ptrdiff_t(i + k - radius) * lanes;
      for (int l = 0; l < n; ++l) acc[l] += wk * x[l];
    }
    std::copy_n(acc, n, out + std::ptrdiff_t(i) * lanes);
  }
}

#if defined(__SSE2__)
// Sixteen lanes of kernel_plain with the accumulators in registers (the
// same operations in the same order, so the same bits).
void kernel_sse16(const float* in, float* out, int len, int lanes, const std::vector<float>& w) {
  const int radius = int(w.size() / 2);
  for (int i = 0; i < len; ++i) {
    __m128 a0 = _mm_setzero_ps(), a1 = a0, a2 = a0, a3 = a0;
    for (int k = 0; k <= 2 * radius; ++k) {
      const __m128 wk = _mm_set1_ps(w[size_t(k)]);
      const float* x = in + std::ptrdiff_t(i + k - radius) * lanes;
      a0 = _mm_add_ps(a0, _mm_mul_ps(wk, _mm_loadu_ps(x)));
      a1 = _mm_add_ps(a1, _mm_mul_ps(wk, _mm_loadu_ps(x + 4)));
      a2 = _mm_add_ps(a2, _mm_mul_ps(wk, _mm_loadu_ps(x + 8)));
      a3 = _mm_add_ps(a3, _mm_mul_ps(wk, _mm_loadu_ps(x + 12)));
    }
    float* o = out + std::ptrdiff_t(i) * lanes;
    _mm_storeu_ps(o, a0);
    _mm_storeu_ps(o + 4, a1);
    _mm_storeu_ps(o + 8, a2);
    _mm_storeu_ps(o + 12, a3);
  }
}
#endif

#if defined(CELFX_BLUR_AVX2)
// kernel_sse16 with eight-wide registers and four output samples at a time:
// eight independent sums instead of four, so the adds no longer wait on
// each other's latency, each lane still summing w[k] * x in the order of k
// from zero, with no fused multiply-add (the target enables AVX2 only), so
// the same bits. Samples beyond a multiple of four take one at a time.
__attribute__((target("avx2"))) void kernel_avx2_16(const float* in, float* out, int len, int lanes,
                                                    const std::vector<float>& w) {
  const int taps = int(w.size()), radius = taps / 2;
  int i = 0;
  for (; i + 4 <= len; i += 4) {
    __m256 a[8];
    for (__m256& v : a) v = _mm256_setzero_ps();
    const float* x = in + std::ptrdiff_t(i - radius) * lanes;
    for (int k = 0; k < taps; ++k, x += lanes) {
      const __m256 wk = _mm256_set1_ps(w[size_t(k)]);
      for (int j = 0; j < 4; ++j) {
        const float* xj = x + std::ptrdiff_t(j) * lanes;
        a[2 * j] = _mm256_add_ps(a[2 * j], _mm256_mul_ps(wk, _mm256_loadu_ps(xj)));
        a[2 * j + 1] = _mm256_add_ps(a[2 * j + 1], _mm256_mul_ps(wk, _mm256_loadu_ps(xj + 8)));
      }
    }
    for (int j = 0; j < 4; ++j) {
      float* o = out + std::ptrdiff_t(i + j) * lanes;
      _mm256_storeu_ps(o, a[2 * j]);
      _mm256_storeu_ps(o + 8, a[2 * j + 1]);
    }
  }
  for (; i < len; ++i) {
    __m256 a0 = _mm256_setzero_ps(), a1 = a0;
    const float* x = in + std::ptrdiff_t(i - radius) * lanes;
    for (int k = 0; k < taps; ++k, x += lanes) {
      const __m256 wk = _mm256_set1_ps(w[size_t(k)]);
      a0 = _mm256_add_ps(a0, _mm256_mul_ps(wk, _mm256_loadu_ps(x)));
      a1 = _mm256_add_ps(a1, _mm256_mul_ps(wk, _mm256_loadu_ps(x + 8)));
    }
    float* o = out + std::ptrdiff_t(i) * lanes;
    _mm256_storeu_ps(o, a0);
    _mm256_storeu_ps(o + 8, a1);
  }
}
#endif

// The cascade over all lanes of a line (in chunks of at most
// kMaxStackLanes); `scratch` is resized as needed.
void box_line(const float* in, float* out, int len, int lanes, const ExtendedBox& b, std::vector<float>& scratch) {
  const int R = 2 * b.r + 3;
  static const float kZeros[kMaxStackLanes] = {};
  scratch.resize(size_t(kBoxPasses - 1) * size_t(R) * kMaxStackLanes + size_t(kBoxPasses) * kMaxStackLanes);
  float* ring = scratch.data();
  float* sums = ring + size_t(kBoxPasses - 1) * size_t(R) * kMaxStackLanes;
  for (int l0 = 0; l0 < lanes; l0 += kMaxStackLanes) {
    const int n = std::min(kMaxStackLanes, lanes - l0);
    box_cascade(n, in + l0, out + l0, len, lanes, b, ring, sums, kZeros);
  }
}

using Kernel16 = void (*)(const float* in, float* out, int len, int lanes, const std::vector<float>& w);

#if defined(__SSE2__)
// Whether the 16 values at x are all equal (NaN equals nothing).
inline bool same16(const float* x) {
  const __m128 v = _mm_set1_ps(x[0]);
  const __m128 a = _mm_and_ps(_mm_cmpeq_ps(_mm_loadu_ps(x), v), _mm_cmpeq_ps(_mm_loadu_ps(x + 4), v));
  const __m128 b = _mm_and_ps(_mm_cmpeq_ps(_mm_loadu_ps(x + 8), v), _mm_cmpeq_ps(_mm_loadu_ps(x + 12), v));
  return _mm_movemask_ps(_mm_and_ps(a, b)) == 0xF;
}

// A 16-lane kernel over one line, skipping the windows that hold one value.
// Where every input of an output's window, in all 16 lanes, is the same
// value v (mattes are 0 or 1 away from their edges, and RGBA images 0
// outside what they show), each lane's output is the same sum of w[k] * v
// in the order of k from a +0 start, so it is computed once and stored to
// every lane: the same bits as the kernel's (v = -0 gives +0 either way;
// NaN is equal to nothing, so it never makes a window uniform). The test
// costs one compare a value against the kernel's 2 radius + 1 products
// (issue 20's profile: the sigma-2 kernel was 14% of a large character's
// 4K frame, its mattes mostly uniform). `run` is scratch.
void kernel_uniform_spans16(const float* in, float* out, int len, int lanes, const std::vector<float>& w,
                            Kernel16 kernel, std::vector<int>& run) {
  const int radius = int(w.size() / 2), taps = 2 * radius + 1;
  // run[s + radius]: how many samples up to s, s included, hold in every
  // lane the value lane 0 of s holds (0 when s' lanes differ).
  run.resize(size_t(len + 2 * radius));
  int prev = 0;
  float prev_v = 0;
  for (int s = -radius; s < len + radius; ++s) {
    const float* x = in + std::ptrdiff_t(s) * lanes;
    const bool same = same16(x);
    prev = same ? (prev > 0 && x[0] == prev_v ? prev + 1 : 1) : 0;
    prev_v = x[0];
    run[size_t(s + radius)] = prev;
  }
  // Output i's window ends at sample i + radius: run index i + 2 radius.
  auto uniform = [&](int i) { return run[size_t(i + 2 * radius)] >= taps; };
  for (int i = 0; i < len;) {
    int j = i;
    while (j < len && !uniform(j)) ++j;
    if (j > i) kernel(in + std::ptrdiff_t(i) * lanes, out + std::ptrdiff_t(i) * lanes, j - i, lanes, w);
    if (j == len) break;
    // A span of uniform windows holds one value (consecutive windows overlap).
    const float v = in[std::ptrdiff_t(j) * lanes];
    float acc = 0.0f;
    for (int k = 0; k < taps; ++k) acc += w[size_t(k)] * v;
    for (i = j; i < len && uniform(i); ++i) std::fill_n(out + std::ptrdiff_t(i) * lanes, 16, acc);
  }
}
#endif

void kernel_line(const float* in, float* out, int len, int lanes, const std::vector<float>& w) {
  int l0 = 0;
  std::vector<int> run;
#if defined(CELFX_BLUR_AVX2)
  if (cpu_has_avx2())
    for (; l0 + 16 <= lanes; l0 += 16) kernel_uniform_spans16(in + l0, out + l0, len, lanes, w, kernel_avx2_16, run);
#endif
#if defined(__SSE2__)
  for (; l0 + 16 <= lanes; l0 += 16) kernel_uniform_spans16(in + l0, out + l0, len, lanes, w, kernel_sse16, run);
#endif
  for (; l0 < lanes; l0 += kMaxStackLanes)
    kernel_plain(in + l0, out + l0, len, lanes, std::min(kMaxStackLanes, lanes - l0), w);
}

// The filter of one axis over padded line buffers.
class LineFilter {
 public:
  explicit LineFilter(double sigma) : sigma_(sigma) {
    if (sigma_ >= kBoxMinSigma)
      box_ = extended_box(sigma_);
    else if (sigma_ > 0)
      kernel_ = gaussian_kernel(sigma_, int(std::ceil(3.0 * sigma_)));
  }

  /// Zero samples a buffer needs before its sample 0 and after its last.
  int pad() const {
    if (sigma_ >= kBoxMinSigma) return box_.r + 1;
    return int(kernel_.size() / 2);
  }

  /// Buffers a and b each hold (len + 2 pad()) samples of `lanes` lanes with
  /// zero padding; a holds the line. Returns the buffer holding the result
  /// (a when sigma is 0, else b); the padding of both stays zero. `ring` is
  /// scratch.
  float* run(float* a, float* b, int len, int lanes, std::vector<float>& ring) const {
    if (!(sigma_ > 0)) return a;
    const std::ptrdiff_t off = std::ptrdiff_t(pad()) * lanes;
    if (sigma_ >= kBoxMinSigma)
      box_line(a + off, b + off, len, lanes, box_, ring);
    else
      kernel_line(a + off, b + off, len, lanes, kernel_);
    return b;
  }

 private:
  double sigma_;
  ExtendedBox box_;
  std::vector<float> kernel_;
};

// How many rows or columns of nch values fill `lanes` lanes exactly, or
// `otherwise` when nch does not divide it.
int group_of(int lanes, int nch, int otherwise) { return lanes % nch == 0 ? lanes / nch : otherwise; }

// Packs `rows` source rows (nullptr: a row of zeros) as the lanes of
// `line` over `count` samples: row r's channel c is lane r * nch + c. The
// loop runs sample by sample, so each sample's lanes are written together
// (one cache line) while the rows are read as parallel streams. kNch > 0:
// nch known at compile time.
template <int kNch>
void pack_rows(float* line, const float* const* src_rows, int rows, int count, int nch) {
  const int n = kNch > 0 ? kNch : nch, L = rows * n;
  for (int x = 0; x < count; ++x, line += L)
    for (int r = 0; r < rows; ++r) {
      const float* p = src_rows[r];
      for (int c = 0; c < n; ++c) line[r * n + c] = p ? p[std::ptrdiff_t(x) * n + c] : 0.0f;
    }
}

void pack(float* line, const float* const* src_rows, int rows, int count, int nch) {
  switch (nch) {
    case 1: return pack_rows<1>(line, src_rows, rows, count, nch);
    case 4: return pack_rows<4>(line, src_rows, rows, count, nch);
    default: return pack_rows<0>(line, src_rows, rows, count, nch);
  }
}

// Writes `count` samples of lane group r * nch .. of `line` (lanes L wide)
// as one row of `cols` * nch values per strip into the strip-major buffer:
// strip s's row starts at strips + s * strip_stride, the strips being
// `cols` samples wide (the last may be narrower; its remaining lanes are
// zeroed).
template <int kNch>
void unpack_row(float* strips, std::ptrdiff_t strip_stride, const float* line, int L, int r, int count, int cols,
                int nch) {
  const int n = kNch > 0 ? kNch : nch;
  for (int x0 = 0, s = 0; x0 < count; x0 += cols, ++s) {
    float* d = strips + std::ptrdiff_t(s) * strip_stride;
    const int m = std::min(cols, count - x0);
    const float* l = line + std::ptrdiff_t(x0) * L + r * n;
    for (int x = 0; x < m; ++x, l += L, d += n)
      for (int c = 0; c < n; ++c) d[c] = l[c];
    for (int j = m * n; j < cols * n; ++j, ++d) *d = 0.0f;
  }
}

void unpack(float* strips, std::ptrdiff_t strip_stride, const float* line, int L, int r, int count, int cols,
            int nch) {
  switch (nch) {
    case 1: return unpack_row<1>(strips, strip_stride, line, L, r, count, cols, nch);
    case 4: return unpack_row<4>(strips, strip_stride, line, L, r, count, cols, nch);
    default: return unpack_row<0>(strips, strip_stride, line, L, r, count, cols, nch);
  }
}

}  // namespace

int gaussian_blur_support(float sigma) {
  if (!(sigma > 0)) return 0;
  if (sigma < kBoxMinSigma) return int(std::ceil(3.0f * sigma));
  return kBoxPasses * (extended_box(sigma).r + 1);
}

Status gaussian_blur(ImageView dst, ConstImageView src, float sigma_x, float sigma_y, Roi roi, int nthreads) {
  if (!dst.valid()) return Status::bad_input("gaussian_blur: invalid destination image");
  if (roi.empty()) roi = dst.bounds();
  if (!dst.bounds().contains(roi)) return Status::bad_input("gaussian_blur: roi outside the destination image");
  for (float s : {sigma_x, sigma_y})
    if (!std::isfinite(s) || s < 0 || s > kMaxSigma)
      return Status::bad_param("gaussian_blur: sigma " + std::to_string(s) + " outside [0, " +
                               std::to_string(int(kMaxSigma)) + "]");
  const int nch = dst.nchannels();
  if (src.valid() && src.nchannels() != nch)
    return Status::bad_input("gaussian_blur: source has " + std::to_string(src.nchannels()) +
                             " channels, destination " + std::to_string(nch));

  const int mx = gaussian_blur_support(sigma_x), my = gaussian_blur_support(sigma_y);
  const LineFilter fx(sigma_x), fy(sigma_y);
  const int width = roi.width();

  // Horizontal pass into `tmp`, which covers roi grown vertically by the
  // vertical pass' support, stored strip by strip: strip s holds columns
  // [roi.x1 + s * cols, + cols) of every row, contiguous and with the
  // vertical filter's zero padding above and below, so the vertical pass
  // filters it in place with sequential memory access. Groups of rows are
  // filtered side by side as lanes; every lane is computed alone, so any
  // grouping or thread split gives the same result.
  const Roi tmp_roi(roi.x1, roi.y1 - my, roi.x2, roi.y2 + my);
  const int tmp_h = tmp_roi.height();
  const int cols = group_of(kColumnLanes, nch, kColumnLanes), col_lanes = cols * nch;
  const int nstrips = (width + cols - 1) / cols;
  const int vpad = fy.pad();
  const std::ptrdiff_t strip_stride = std::ptrdiff_t(tmp_h + 2 * vpad) * col_lanes;
  // Every value of tmp is written below (rows by the horizontal pass, pads
  // here), so it is left uninitialised.
  Scratch tmp(size_t(nstrips) * size_t(strip_stride));
  for (int st = 0; st < nstrips; ++st) {
    float* t = tmp.data() + std::ptrdiff_t(st) * strip_stride;
    std::fill(t, t + std::ptrdiff_t(vpad) * col_lanes, 0.0f);
    std::fill(t + std::ptrdiff_t(vpad + tmp_h) * col_lanes, t + strip_stride, 0.0f);
  }
  float* const rows0 = tmp.data() + std::ptrdiff_t(vpad) * col_lanes;  // row tmp_roi.y1 of strip 0

  const int line_x1 = roi.x1 - mx, line_len = width + 2 * mx;
  const int rows = group_of(kRowLanes, nch, 1), row_lanes = rows * nch;
  const int ngroups = (tmp_h + rows - 1) / rows;
  const Roi sb = src.valid() ? src.bounds() : Roi();
  const int xa = std::clamp(sb.x1, line_x1, line_x1 + line_len), xb = std::clamp(sb.x2, xa, line_x1 + line_len);
  parallel_for(0, ngroups, nthreads, [&](int g0, int g1) {
    const int pad = fx.pad();
    const size_t size = size_t(line_len + 2 * pad) * size_t(row_lanes);
    Scratch a(size, true), b(size, true);
    std::vector<float> ring;
    float* const line = a.data() + size_t(pad) * size_t(row_lanes);
    const float* src_rows[kRowLanes];
    for (int g = g0; g < g1; ++g) {
      const int y0 = tmp_roi.y1 + g * rows, nrows = std::min(rows, tmp_roi.y2 - y0);
      for (int r = 0; r < rows; ++r) {
        const int y = y0 + r;
        src_rows[r] = (r < nrows && y >= sb.y1 && y < sb.y2 && xb > xa) ? src.pixel(xa, y) : nullptr;
      }
      std::fill(line, line + size_t(xa - line_x1) * size_t(row_lanes), 0.0f);
      std::fill(line + size_t(xb - line_x1) * size_t(row_lanes), line + size_t(line_len) * size_t(row_lanes), 0.0f);
      pack(line + size_t(xa - line_x1) * size_t(row_lanes), src_rows, rows, xb - xa, nch);
      const float* res = fx.run(a.data(), b.data(), line_len, row_lanes, ring) + size_t(pad) * size_t(row_lanes);
      for (int r = 0; r < nrows; ++r)
        unpack(rows0 + std::ptrdiff_t(y0 + r - tmp_roi.y1) * col_lanes, strip_stride,
               res + size_t(mx) * size_t(row_lanes), row_lanes, r, width, cols, nch);
    }
  });

  // Vertical pass over the strips, in place, into dst.
  parallel_for(0, nstrips, nthreads, [&](int s0, int s1) {
    Scratch scratch(size_t(strip_stride), true);
    std::vector<float> ring;
    for (int st = s0; st < s1; ++st) {
      float* strip = tmp.data() + std::ptrdiff_t(st) * strip_stride;
      const int x0 = roi.x1 + st * cols, x1 = std::min(roi.x2, x0 + cols);
      const int n = (x1 - x0) * nch;
      const float* res = fy.run(strip, scratch.data(), tmp_h, col_lanes, ring) + std::ptrdiff_t(vpad) * col_lanes;
      const float* first = res + std::ptrdiff_t(roi.y1 - tmp_roi.y1) * col_lanes;
      for (int y = roi.y1; y < roi.y2; ++y) {
        const float* r = first + std::ptrdiff_t(y - roi.y1) * col_lanes;
        float* d = dst.pixel(x0, y);
        if (n == kColumnLanes)
          for (int j = 0; j < kColumnLanes; ++j) d[j] = r[j];
        else
          for (int j = 0; j < n; ++j) d[j] = r[j];
      }
    }
  });
  return Status::ok();
}

}  // namespace celfx
