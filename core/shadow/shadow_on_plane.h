// SPDX-License-Identifier: Apache-2.0
#pragma once
// The shadow of the caster's alpha on the receiving surfaces (thesis
// §4.2.22, §4.2.35). Rules: see shadow.h.

#include "core/image/image.h"
#include "core/shadow/scene.h"
#include "core/status.h"

namespace celfx::shadow {

/// Writes the shadow matte of `scene` cast by `caster_alpha` into dst.
///
/// Per display pixel p: the receiving surface is the first object plane
/// whose matte covers p (matte > 0.5), else the ground; P is the point it
/// sees there (geometry.h's receiving_point, Ground::lateral applied). For
/// each light, Q is where P's segment to the light crosses the billboard
/// (billboard_crossing); the light's contribution is the caster alpha at Q,
/// bilinearly interpolated, and 0 when the light casts nothing at p (light
/// on the unlit side of the surface, light in the billboard plane, no
/// crossing, the surface not seen). dst is the mean over scene.lights. This
/// is the shadow-map test of §4.2.22 done analytically per pixel, so the
/// edges carry the alpha's own antialiasing and no shadow-map aliasing.
/// Where a pixel's footprint on the caster spans more than 4 caster pixels
/// along a display axis (a light near the vertical squeezing the shadow to
/// a pixel or less), the contribution is the mean over a grid of samples in
/// the pixel one caster pixel apart: the pixel's coverage, so a thin
/// shadow keeps its mass (its area) instead of vanishing between centres.
/// Elsewhere it is the one sample at the pixel centre.
///
/// Exceptions to the rules: dst has 1 channel; caster_alpha may have any
/// channel count (its last is the alpha) and may be invalid (an empty caster:
/// dst is 0). A pinhole camera with distance 0 takes its distance from the
/// height of caster_alpha's bounds (scene.h). A scene without lights casts
/// nothing. A camera with a non-finite fov or elevation is a BadParam.
Status shadow_on_plane(ImageView dst, ConstImageView caster_alpha, const Scene& scene, Roi roi = {},
                       int nthreads = 0);

/// The same, also writing per pixel, for contact hardening and distance
/// fade, into `distances` (2 channels, its bounds holding roi):
///  - channel 0: |PQ|, pixels: how far the receiving point is from the
///    caster along its way to the light (0 at the contact, growing along the
///    shadow);
///  - channel 1: |PQ| / |QL|, the penumbra ratio: a light of diameter s
///    gives a penumbra s |PQ| / |QL| wide. A directional light's |QL| is its
///    Light::distance (ratio 0 when that is 0).
/// Each is the mean over the lights whose crossing exists at p, 0 where no
/// light's does, so they are defined (and smooth) around the shadow too,
/// where the blur spreads it.
Status shadow_on_plane(ImageView dst, ImageView distances, ConstImageView caster_alpha, const Scene& scene,
                       Roi roi = {}, int nthreads = 0);

}  // namespace celfx::shadow
