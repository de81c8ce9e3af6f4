// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/layers.h"

#include <algorithm>
#include <cstdint>
#include <cstring>

#include "core/shadow/bilinear.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace celfx::shadow::detail {
namespace {

// A row of an RGBA image over [x1, x2): its pixels where y is inside the
// bounds, and the x range they cover.
struct RowSpan {
  const float* p = nullptr;  // pixel xa
  int xa = 0, xb = 0;
  RowSpan(ConstImageView v, int y, int x1, int x2) {
    if (!v.valid() || y < v.bounds().y1 || y >= v.bounds().y2) return;
    xa = std::max(x1, v.bounds().x1);
    xb = std::min(x2, v.bounds().x2);
    if (xa < xb) p = v.pixel(xa, y);
  }
  bool has(int x) const { return p && x >= xa && x < xb; }
  const float* at(int x) const { return p + std::ptrdiff_t(x - xa) * 4; }
};


#if defined(__SSE2__)
// Stores pixel v at d, except where both are all zero bits: d then holds v
// already, and a page no one writes stays unallocated. A host's output
// image fresh from the system (celfx's Image) reads as zeros and takes
// memory only where written; the layers cover a fraction of the region of
// definition they are asked for (the shadow, the character), so skipping
// zeros over zeros keeps the rest of them free (issue 20: ShadowCaster's
// three layers over its region of definition were 4 RGBA frames of a
// 1080p render's peak). Reading d costs a load; any host gets the same
// pixels.
inline void store_unless_zeros(float* d, __m128 v) {
  const __m128i z = _mm_setzero_si128();
  if (_mm_movemask_epi8(_mm_cmpeq_epi32(_mm_castps_si128(v), z)) == 0xFFFF &&
      _mm_movemask_epi8(_mm_cmpeq_epi32(_mm_castps_si128(_mm_loadu_ps(d)), z)) == 0xFFFF)
    return;
  _mm_storeu_ps(d, v);
}
#else
// The four values of v at d, unless they and d are all zero bits (the SSE2
// version says why).
inline void store_unless_zeros(float* d, const float* v) {
  std::uint32_t vb[4], db[4];
  std::memcpy(vb, v, sizeof vb);
  std::memcpy(db, d, sizeof db);
  if ((vb[0] | vb[1] | vb[2] | vb[3] | db[0] | db[1] | db[2] | db[3]) == 0) return;
  std::memcpy(d, v, sizeof vb);
}
#endif

}  // namespace

void write_layers(const ShadowCasterOutputs& dst, ConstImageView character, ConstImageView background,
                  ConstImageView matte, float opacity, const std::array<float, 3>& colour, const Roi& window, int y0,
                  int y1) {
  const int x1 = window.x1, x2 = window.x2;
  const Roi mb = matte.valid() ? matte.bounds() : Roi();
  for (int y = y0; y < y1; ++y) {
    const RowSpan ch(character, y, x1, x2), bg(background, y, x1, x2);
    const float* m = (!mb.empty() && y >= mb.y1 && y < mb.y2) ? matte.pixel(mb.x1, y) : nullptr;
    const int ma = m ? std::clamp(mb.x1, x1, x2) : x2, mz = m ? std::clamp(mb.x2, ma, x2) : x2;
    float* so = dst.shadow.valid() ? dst.shadow.pixel(x1, y) : nullptr;
    float* co = dst.character.valid() ? dst.character.pixel(x1, y) : nullptr;
    float* cp = dst.comp.valid() ? dst.comp.pixel(x1, y) : nullptr;
#if defined(__SSE2__)
    // Ordinary stores, not streaming ones: _mm_stream_ps of one pixel into
    // each of three outputs in turn leaves write-combining lines partly
    // filled, and on the AMD EPYC guest we measure on (bench/
    // shadow_caster_bench) that made this pass 35x slower than plain stores
    // at 4K (1.6-2.6 s a frame against ~80 ms; issue 20's profile: 88% of
    // the frame in this loop).
    const __m128 cv = _mm_set_ps(1.0f, colour[2], colour[1], colour[0]), one = _mm_set1_ps(1.0f);
    for (int x = x1; x < x2; ++x) {
      const int i = x - x1;
      const float a = (x >= ma && x < mz) ? opacity * clean_unit(m[x - mb.x1]) : 0.0f;
      const __m128 va = _mm_set1_ps(a);
      const __m128 s = _mm_mul_ps(cv, va);
      if (so) store_unless_zeros(so + std::ptrdiff_t(i) * 4, s);
      const __m128 c = ch.has(x) ? _mm_loadu_ps(ch.at(x)) : _mm_setzero_ps();
      if (co) store_unless_zeros(co + std::ptrdiff_t(i) * 4, c);
      if (!cp) continue;
      const __m128 b = bg.has(x) ? _mm_loadu_ps(bg.at(x)) : _mm_setzero_ps();
      const __m128 sb = _mm_add_ps(s, _mm_mul_ps(_mm_sub_ps(one, va), b));
      const __m128 ca = _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 3, 3, 3));
      store_unless_zeros(cp + std::ptrdiff_t(i) * 4, _mm_add_ps(c, _mm_mul_ps(_mm_sub_ps(one, ca), sb)));
    }
#else
    static const float kZero[4] = {0, 0, 0, 0};
    for (int x = x1; x < x2; ++x) {
      const std::ptrdiff_t i = std::ptrdiff_t(x - x1) * 4;
      const float a = (x >= ma && x < mz) ? opacity * clean_unit(m[x - mb.x1]) : 0.0f;
      const float s[4] = {colour[0] * a, colour[1] * a, colour[2] * a, a};
      const float* c = ch.has(x) ? ch.at(x) : kZero;
      const float* b = bg.has(x) ? bg.at(x) : kZero;
      float comp[4];
      for (int k = 0; k < 4; ++k) comp[k] = c[k] + (1.0f - c[3]) * (s[k] + (1.0f - a) * b[k]);
      if (so) store_unless_zeros(so + i, s);
      if (co) store_unless_zeros(co + i, c);
      if (cp) store_unless_zeros(cp + i, comp);
    }
#endif
  }
}

}  // namespace celfx::shadow::detail
