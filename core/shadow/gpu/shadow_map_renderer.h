// SPDX-License-Identifier: Apache-2.0
#pragma once
// The GPU path of ShadowCaster (thesis §4.2.22): an actual shadow map,
// rendered headless through EGL + OpenGL ES 3 (core/gpu/egl_context.h).
//
//  1. Shadow-map pass, per light: the billboard (a quad on z = 0 covering
//     the caster's alpha support) is drawn from the light with the depth
//     test into a depth texture, and into a coverage texture holding the
//     caster's bilinearly filtered alpha (alpha-weighted coverage rather
//     than a 0.5 threshold, so the soft alpha the CPU path filters survives;
//     fragments without alpha are discarded). With float targets the depth
//     is copied beside the coverage (RG32F) so a PCF tap is one fetch. Point
//     lights: off-axis perspective; directional: oblique orthographic; both
//     with the map plane parallel to the billboard (light_space.h), at 2
//     texels per caster pixel (less for casters too large for
//     GL_MAX_TEXTURE_SIZE or 8 Mtexels).
//  2. View pass, a full-screen pass over the output region: per display
//     pixel the eye ray of scene.h's camera, its analytic hit on the ground
//     (or an object plane), projected into each shadow map and compared with
//     its depth by percentage-closer filtering (4x4 taps, a 3-texel box at
//     the sub-texel position), each passing tap weighted by its coverage;
//     the mean over the lights (8 per pass, more in further passes). Only
//     the part of the output the shadow can reach is drawn (the CPU path's
//     exact shadow_region, for the caster grown by the PCF footprint), the
//     rest is set to 0; it is drawn in tiles of at most 2048 pixels (and
//     the viewport).
//
// The result is read back as float where EXT_color_buffer_float allows a
// float render target (Mesa, every desktop driver), else as 8-bit (values
// quantised to 1/255).
//
// Agreement with the CPU path (shadow_on_plane in core/shadow/, whose
// geometry this path shares): interiors match exactly; edges differ by the
// PCF box (about 1.5 caster pixels wide) against the CPU's exact bilinear
// alpha. Stated tolerance, tested on the golden scenes
// (tests/core/shadow_gpu): at most 2% of pixels differ by more than 0.1 and
// the mean absolute difference is below 0.01 (measured: at most 0.1% and
// 0.0009).

#include <memory>
#include <mutex>
#include <string>

#include "core/image/image.h"
#include "core/shadow/scene.h"
#include "core/status.h"

namespace celfx::shadow::gpu {

class ShadowMapRenderer {
 public:
  /// Creates the EGL context and compiles the programs; on failure dst stays
  /// empty and the Status says why (callers fall back to the CPU path).
  static Status create(std::unique_ptr<ShadowMapRenderer>& dst);
  struct Options {
    bool float_targets = true;  ///< false: the 8-bit path even where float targets exist (tests)
  };
  static Status create(std::unique_ptr<ShadowMapRenderer>& dst, const Options& options);
  ~ShadowMapRenderer();
  ShadowMapRenderer(const ShadowMapRenderer&) = delete;
  ShadowMapRenderer& operator=(const ShadowMapRenderer&) = delete;

  /// Writes the shadow matte (0 lit .. 1 fully shadowed) of `scene` cast by
  /// `caster_alpha` (its alpha channel: the last one) into channel 0 of dst
  /// over `roi` (empty: all of dst; clipped to dst). Other channels and
  /// pixels outside roi are left untouched. Thread-safe: calls are
  /// serialised on the one context. Empty alpha, or lights that cast nothing
  /// (in the billboard plane, below the ground), give zeros.
  Status render(ImageView dst, ConstImageView caster_alpha, const Scene& scene, const Roi& roi);

  /// GL_RENDERER of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const;
  /// Whether results are read back as float (else 8-bit).
  bool float_output() const;
  /// Caps the tile edge (tests use it to exercise tiling); 0 = the viewport.
  void set_max_tile(int pixels);

  struct Impl;

 private:
  ShadowMapRenderer() = default;
  std::unique_ptr<Impl> impl_;
  mutable std::mutex mutex_;
};

}  // namespace celfx::shadow::gpu
