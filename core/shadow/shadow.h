// SPDX-License-Identifier: Apache-2.0
#pragma once
// core/shadow: the CPU core of the ShadowCaster node (thesis §4.2) — a
// character layer's alpha cast as a shadow onto a virtual ground and onto
// background objects, then shaped into an anime-like shadow.
//
// The scene model (billboard, camera, ground, lights, object planes) is
// scene.h. Every image function here follows the rules of core/algo/algo.h
// (destination first, `roi` of the destination, `nthreads`, Status), plus
// these; each function documents only its exceptions:
//  - Pixel (x, y) is sampled at its centre (x + 0.5, y + 0.5).
//  - A matte (the shadow, an object's mask) is one channel in [0, 1].
//  - An alpha input's alpha is its last channel (A of RGBA, or the only
//    channel). Non-finite alpha (NaN, inf) reads as 0 and alpha is clamped
//    to [0, 1], so bad pixels never spread (the plugin reports them first).
//  - A pixel's value depends on neither roi nor nthreads: a tile renders
//    the same pixels as the whole frame, bitwise. (Functions that blur keep
//    this when roi starts at or before the input's first non-zero column
//    and row, and say so; render_shadow_caster arranges it.)
//
// Pipeline (shadow_caster.h runs it): analyse the alpha (alpha_analysis.h),
// simplify it (matte_blur.h, eq. 4.4), project it (shadow_on_plane.h,
// §4.2.22), fade it with distance (distance_fade.h), soften it
// (contact_hardening.h, or matte_blur for eq. 4.4's blur), lag it
// (image_lag.h, eq. 4.6), scale it by the distance opacity (opacity.h,
// eq. 4.3), composite.

#include "core/shadow/alpha_analysis.h"
#include "core/shadow/contact_hardening.h"
#include "core/shadow/distance_fade.h"
#include "core/shadow/geometry.h"
#include "core/shadow/image_lag.h"
#include "core/shadow/matte_blur.h"
#include "core/shadow/opacity.h"
#include "core/shadow/overhead.h"
#include "core/shadow/scene.h"
#include "core/shadow/shadow_caster.h"
#include "core/shadow/shadow_on_plane.h"
#include "core/shadow/shadow_region.h"
