// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/layers.h"

#include <algorithm>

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
      if (so) _mm_storeu_ps(so + std::ptrdiff_t(i) * 4, s);
      const __m128 c = ch.has(x) ? _mm_loadu_ps(ch.at(x)) : _mm_setzero_ps();
      if (co) _mm_storeu_ps(co + std::ptrdiff_t(i) * 4, c);
      if (!cp) continue;
      const __m128 b = bg.has(x) ? _mm_loadu_ps(bg.at(x)) : _mm_setzero_ps();
      const __m128 sb = _mm_add_ps(s, _mm_mul_ps(_mm_sub_ps(one, va), b));
      const __m128 ca = _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 3, 3, 3));
      _mm_storeu_ps(cp + std::ptrdiff_t(i) * 4, _mm_add_ps(c, _mm_mul_ps(_mm_sub_ps(one, ca), sb)));
    }
#else
    static const float kZero[4] = {0, 0, 0, 0};
    for (int x = x1; x < x2; ++x) {
      const std::ptrdiff_t i = std::ptrdiff_t(x - x1) * 4;
      const float a = (x >= ma && x < mz) ? opacity * clean_unit(m[x - mb.x1]) : 0.0f;
      const float s[4] = {colour[0] * a, colour[1] * a, colour[2] * a, a};
      const float* c = ch.has(x) ? ch.at(x) : kZero;
      const float* b = bg.has(x) ? bg.at(x) : kZero;
      for (int k = 0; k < 4; ++k) {
        if (so) so[i + k] = s[k];
        if (co) co[i + k] = c[k];
        if (cp) cp[i + k] = c[k] + (1.0f - c[3]) * (s[k] + (1.0f - a) * b[k]);
      }
    }
#endif
  }
}

}  // namespace celfx::shadow::detail
