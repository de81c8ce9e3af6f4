// SPDX-License-Identifier: Apache-2.0
#pragma once
// Scribble-based object matting (thesis §4.2.35): the animator paints rough
// strokes over a 2D background plate — red on the object that is to receive
// the shadow on its own virtual plane, blue on what is background — and
// matte_from_scribbles extracts that object as a soft matte with GrabCut
// (Rother et al. 2004, OpenCV's cv::grabCut) initialised from the strokes,
// followed by an edge refinement.
//
// The functions here follow the rules of core/algo/algo.h (destination first,
// a Status result whose message names the wrong argument, no aliasing), with
// these shared exceptions; each function documents only its own:
//  - There is no `roi`: a matte is a global solve over the whole plate, so
//    every function works on the full bounds of its sources.
//  - There is no `nthreads`: celfx's own loops run on the calling thread
//    (a small part of the cost; GrabCut is the rest). OpenCV parallelises
//    parts of GrabCut's k-means on its own pool (cv::setNumThreads, a
//    process-wide setting this module never changes); those loops are per
//    sample, so the result is bitwise identical for every OpenCV thread
//    count (tested).
//  - Deterministic: GrabCut seeds its GMMs with k-means++ drawn from the
//    calling thread's cv::theRNG(). matte_from_scribbles sets that generator
//    to a fixed seed for the call and restores the caller's state afterwards,
//    so equal inputs give bitwise equal mattes, on any thread, in any order
//    of calls, and the caller's random sequence is not disturbed.
//
// Scribbles are an RGBA (or RGB, alpha 1) image, premultiplied as everywhere
// in celfx, normally a separate paint layer over the plate. A pixel is
// classified by its unpremultiplied colour (see ScribbleThresholds), so
// anti-aliased stroke edges over transparency classify like their stroke;
// edges blended into an opaque plate fail the colour test and count as
// unknown, which is always safe.

#include <cstdint>

#include "core/image/image.h"
#include "core/status.h"

namespace celfx {

/// Trimap values written by scribbles_to_trimap.
inline constexpr float kTrimapBackground = 0.0f;  ///< under a blue stroke
inline constexpr float kTrimapUnknown = 0.5f;     ///< no stroke (or an ambiguous colour)
inline constexpr float kTrimapObject = 1.0f;      ///< under a red stroke

/// How a scribble pixel is told to be red (object), blue (background) or
/// neither. With alpha A and unpremultiplied colour (R, G, B) = rgb / A, in
/// the values as given (celfx images are linear; pure stroke colours read the
/// same in any encoding):
///   red  : A > min_alpha and R >= min_level and G <= max_ratio*R and B <= max_ratio*R
///   blue : A > min_alpha and B >= min_level and R <= max_ratio*B and G <= max_ratio*B
/// Everything else (transparent, white, grey, magenta, pink, a plate colour)
/// is unknown. The ratio test is unchanged by a common scale, so straight
/// (unpremultiplied) scribbles classify the same way. NaN never classifies.
struct ScribbleThresholds {
  /// Pixels this transparent or more are unknown: the faintest anti-aliased
  /// fringe of a stroke carries too little colour to be trusted.
  float min_alpha = 0.1f;
  /// The dominant channel must reach this (linear; about 0.48 in sRGB), so
  /// dark reds and navy blues of a painted plate are not strokes.
  float min_level = 0.2f;
  /// Each other channel at most this fraction of the dominant one (linear;
  /// about 0.66 in sRGB): (1, 0.3, 0.3) is red, (1, 0.5, 0.5) pink is not.
  float max_ratio = 0.4f;
};

/// Classifies every pixel of `scribbles` into a one-channel trimap:
/// kTrimapObject under red strokes, kTrimapBackground under blue ones,
/// kTrimapUnknown elsewhere. dst is (re)allocated with the scribbles' bounds.
/// Exceptions to the rules: dst is an Image it allocates; scribbles have 3
/// (RGB, alpha taken as 1) or 4 (RGBA) channels; thresholds must be finite,
/// min_alpha in [0, 1), min_level in (0, 1e6], max_ratio in [0, 1).
Status scribbles_to_trimap(Image& dst, ConstImageView scribbles, const ScribbleThresholds& thresholds = {});

/// The edge refinement applied to GrabCut's hard (0/1) segmentation.
enum class MatteRefine : std::uint8_t {
  None,     ///< the hard segmentation as 0 and 1 (aliased)
  Feather,  ///< two passes of a (2r+1)^2 box mean: a soft ramp 4r+1 pixels wide
  Guided,   ///< guided filter (He et al. 2010) with the plate's colour as guide:
            ///< edges follow the plate's own edges, soft where it is soft
};

struct MatteOptions {
  ScribbleThresholds scribbles;
  /// GrabCut iterations (GMM re-estimation + graph cut), in [1, 50]. 5
  /// converges on ordinary plates; each costs about one graph cut.
  int iterations = 5;
  MatteRefine refine = MatteRefine::Guided;
  /// Refinement window radius r in pixels of the plate, in [0, 64] (0 = no
  /// refinement). Pixel-valued: a caller scales it with render scale.
  int refine_radius = 2;
  /// Guided filter regulariser, on the guide's sRGB-encoded values in [0, 1]:
  /// colour edges whose variance in a window is well above eps are kept
  /// sharp, weaker ones are smoothed. In (0, 1].
  float guided_eps = 1e-3f;
  /// When > 0 and the plate's longer side exceeds it, GrabCut runs on the
  /// plate box-averaged by the smallest integer factor f that brings the
  /// longer side to at most this (a stroke survives when it covers any
  /// pixel of a block), its segmentation is upsampled bilinearly, and the
  /// refinement runs at full size with a radius of at least f. GrabCut's cost
  /// falls with f^2; thin structures under about f pixels may be lost.
  /// 0 (the default) always runs at full size. In [0, 1e6], and >= 16 if set.
  int max_work_side = 0;
  /// GrabCut's colour models are global: without a bound, anything anywhere
  /// in the plate that looks like the object (the other trees of a row of
  /// autumn trees) joins the matte unless a blue stroke covers it. When
  /// true, every pixel outside the convex hull of all strokes, red and blue,
  /// is definite background, as outside GrabCut's rectangle: paint blue
  /// around the object and only the inside is searched (the object must lie
  /// within the strokes).
  bool bound_by_strokes = false;
};

/// Extracts the object marked by red strokes in `scribbles` from the plate
/// `image` as a matte in [0, 1] (1 = object) written to channel 0 of dst.
///
/// GrabCut input: the plate's linear RGB (premultiplied colour, i.e. over
/// black where it is not opaque; alpha is ignored) clamped to [0, 1] and
/// encoded with the sRGB transfer function to 8 bits, rounded to nearest —
/// GrabCut's colour models and its contrast term are built for display
/// referred 8-bit values, where linear light would crowd every dark colour
/// into a few codes. Values above 1 (highlights) clip to 255.
///
/// Initial labels: GC_FGD under red strokes, GC_BGD under blue ones,
/// GC_PR_FGD inside the convex hull of all red stroke pixels, GC_PR_BGD
/// elsewhere (GC_BGD outside the hull of all strokes with bound_by_strokes).
/// Definite labels are hard constraints; probable ones only seed the colour
/// models and are re-estimated by every iteration, so the object may grow
/// past the hull (and the hull of strokes on several objects may span the
/// gap between them). Then `iterations` GrabCut iterations, and the
/// refinement of opt.refine (which may soften, never move, pixels more than
/// about 2 * refine_radius from an edge of the segmentation: those keep their
/// exact 0 or 1).
///
/// Exceptions to the rules: `image` has 3 or 4 channels; `scribbles` has 3 or
/// 4 channels and exactly the image's bounds; dst has 1 channel and bounds
/// that contain the image's, of which exactly the image's bounds are
/// written. Fails (BadInput) when the scribbles hold no red or no blue
/// stroke, or when the strokes and hull give GrabCut fewer than 5 object or
/// background samples (one per GMM component).
Status matte_from_scribbles(ImageView dst, ConstImageView image, ConstImageView scribbles,
                            const MatteOptions& opt = {});

}  // namespace celfx
