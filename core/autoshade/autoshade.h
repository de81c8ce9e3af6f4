// SPDX-License-Identifier: Apache-2.0
#pragma once
// AutoShade geometry: surface normals of a hand-drawn character from its
// flats and line art (thesis §4.1.2-4.1.3, hair §4.1.5). The toon shading
// that uses them (§4.1.4) lives in core/toon.
//
// Pipeline of estimate_surface (one concept per file of this folder):
//  1. regions.h      each connected area of one flat colour (within a
//                    tolerance) is a colour region; line pixels join the
//                    nearest. With Surfaces::Lines (the default) colour
//                    regions that meet without a stroke between them are
//                    merged into one surface (merge_unstroked_regions): a
//                    surface is bounded by the line art and the character's
//                    edge, not by a change of paint; the colours still pick
//                    the ramp per pixel (core/toon reads the flats).
//     strokes.h      line-art centrelines (thinning), traced into strokes:
//                    open / closed / connected, tangents, T-junctions.
//  2. initial_vectors.h  sparse vectors n* on the strokes (§4.1.31):
//                    region boundaries get the outward normal (occluding
//                    contours), interior strokes a perpendicular or parallel
//                    vector, scaled by magnitude patterns, rotated, damped
//                    near T-junctions, overridden by Guides, plus tangents
//                    along the skeletons of hair locks (§4.1.5,
//                    hair_strokes.h, with core/skeleton's extract_skeleton).
//  3. inpaint.h      dense vectors n by eq. 4.1 (H1) or eq. 4.2 (H1 with the
//                    divergence-free constraint on t = (n2, -n1)), per
//                    region, with multigrid.h: each region is solved alone
//                    on its bounding box, regions spread over the threads
//                    (the bits never depend on the thread count).
//  4. surface.h      the height whose gradient best fits n, and normals.
//
// Conventions (all images in the canonical frame, core/image/roi.h):
//  - Vectors n = (n1, n2) are in image axes (x right, y up). A vector points
//    where the surface falls: n = -grad(height), in height units per pixel,
//    so |n| is the slope (the thesis' "magnitude = steepness").
//  - Normals are unit, (x right, y up, z toward the viewer):
//    N = normalise(height_scale * n1, height_scale * n2, 1).
//  - Heights are in pixels times height_scale, 0 at each region's lowest
//    pixel; 0 outside every region.
//  - Colour wheel (Fig. 4-3; colour_wheel.h): the hue is the direction of a
//    vector, measured counter-clockwise from +x (0 deg red, 120 deg green,
//    240 deg blue), saturation its magnitude relative to a reference.
//
// Follows the rules of core/algo/algo.h (destination first, nthreads,
// Status result, identical bits for any thread count) except that there is
// no roi: the geometry of a frame is global (one stroke shapes its whole
// region), so estimate_surface always computes the whole frame, on the
// bounds of `flats`. Frames are independent: nothing is kept between calls.

#include <cstdint>
#include <functional>
#include <vector>

#include "core/image/image.h"
#include "core/status.h"

namespace celfx::autoshade {

/// How the Lines input is read as line strength in [0, 1].
enum class LinesFrom {
  Auto,       ///< Alpha when the image has an alpha channel with any value below 1, else Luminance
  Alpha,      ///< the last channel (alpha)
  Luminance,  ///< dark on light: 1 - Rec. 709 luminance of RGB (of channel 0 for 1-2 channels)
};

/// Which energy gives the dense vectors (§4.1.32).
enum class InpaintModel {
  H1,              ///< eq. 4.1: harmonic extension of the initial vectors, no constraint
  DivergenceFree,  ///< eq. 4.2: the same energy subject to div t = 0, t = (n2, -n1), i.e. curl n = 0
};

/// What bounds a surface (one solve domain, §4.1.32's region R).
enum class Surfaces {
  Lines,         ///< the line art: colour regions meeting without a stroke between them are one surface
  ColourRegions, ///< every connected area of one flat colour is a surface of its own
};

/// Vectors on strokes that lie inside a region (not on its boundary).
enum class InteriorStrokes {
  Perpendicular,  ///< perpendicular to the tangent, toward the stroke's convex side (a fold)
  Parallel,       ///< along the tangent, pointing down the image (toward -y)
  Ignore,         ///< interior strokes set no vectors
};

/// Magnitude along a stroke as a function of arc length s in [0, 1] (Fig. 4-6).
enum class MagnitudePattern {
  Constant,  ///< 1
  RampUp,    ///< s: from 0 at the stroke's start to 1 at its end
  RampDown,  ///< 1 - s
  Taper,     ///< sin(pi s): 0 at both ends, 1 in the middle
};

struct AutoShadeGeometryParams {
  // 1. Regions and strokes.
  float flat_tolerance = 0.04f;  ///< max |channel difference| from a region's seed colour (RGB, 0-1 units)
  int min_region_pixels = 16;    ///< smaller components, or ones under 3 px wide (antialiasing, specks), join their nearest region
  float flats_alpha_threshold = 0.5f;  ///< flats pixels with alpha below this are background (no region)
  LinesFrom lines_from = LinesFrom::Auto;
  float line_threshold = 0.5f;   ///< line strength from which a pixel is line art
  int tangent_window = 4;        ///< half-window, in centreline pixels, of tangent estimation
  Surfaces surfaces = Surfaces::Lines;

  // 2. Initial vectors.
  float magnitude = 1.0f;        ///< slope of the initial vectors on region boundaries
  float rotation_deg = 0.0f;     ///< every initial stroke vector rotated counter-clockwise by this
  MagnitudePattern pattern = MagnitudePattern::Constant;
  InteriorStrokes interior = InteriorStrokes::Perpendicular;
  float interior_magnitude = 0.5f;  ///< slope on interior strokes
  float tjunction_damping = 0.8f;   ///< fraction of the magnitude removed at a T-junction's stem (0-1)
  float tjunction_radius = 12.0f;   ///< pixels along the stem over which the damping fades out
  float guide_magnitude = 1.0f;     ///< slope of a Guides pixel of alpha 1
  float hair_magnitude = 1.0f;      ///< slope of the tangent vectors along hair-lock skeletons

  // 3. Dense vectors.
  InpaintModel model = InpaintModel::DivergenceFree;
  float fidelity = 4.0f;            ///< eta of eqs. 4.1/4.2: weight of the initial vectors against smoothness
  double tolerance = 1e-4;          ///< relative residual at which each linear (CG) solve stops
  int max_iterations = 200;         ///< per linear solve
  double constraint_tolerance = 2e-3;  ///< eq. 4.2: |n - grad phi| / |n| (and its change) at which the iteration stops
  int max_outer_iterations = 24;    ///< eq. 4.2: augmented Lagrangian iterations (at most) on the finest grid

  // 4. Surface.
  float height_scale = 1.0f;        ///< multiplies heights; normals tilt with it

  /// Write the inspection images of AutoShadeGeometry (initial_vectors,
  /// region_ids, line_mask, field) too; false leaves them empty (a node
  /// that shows only normals, height and vectors spares their 58 MB a
  /// 1920x1080 frame).
  bool inspection_images = true;
};

/// Optional inputs; an invalid (default) view means absent. Same bounds as flats.
struct AutoShadeOptionalInputs {
  /// Guide strokes: RGB is a direction in the colour-wheel convention
  /// (colour_wheel.h), alpha (last channel) the magnitude times
  /// guide_magnitude. Painted pixels (alpha > 0) replace other initial vectors.
  ConstImageView guides;
  /// Hair matte (alpha = last channel, or channel 0 of a 1-channel image):
  /// each connected lock gets tangent vectors along its skeleton (§4.1.5).
  ConstImageView hair;
};

struct AutoShadeStats {
  int regions = 0;             ///< surfaces (solve domains)
  int colour_regions = 0;      ///< connected areas of one flat colour (= regions with Surfaces::ColourRegions)
  int strokes = 0;             ///< traced centreline strokes
  int open_strokes = 0, closed_strokes = 0, connected_strokes = 0;
  int t_junctions = 0;
  int hair_locks = 0;          ///< hair-lock skeleton branches that set vectors
  int64_t constrained_pixels = 0;  ///< pixels holding an initial vector
  // The dense vectors are solved region by region (inpaint.h); the
  // figures below are the worst region's, counts summed, energy summed.
  int iterations = 0;          ///< eq. 4.2: outer (augmented Lagrangian) iterations on a region's finest grid, the most of any region; eq. 4.1: CG iterations
  int linear_iterations = 0;   ///< CG iterations of every linear solve, all levels and regions
  double residual = 0.0;       ///< eq. 4.2: relative constraint residual |n - grad phi| / |n|; eq. 4.1: relative residual; the worst region's
  double surface_residual = 0.0;  ///< relative residual of the height's Poisson solve (eq. 4.1), the worst region's
  double energy = 0.0;         ///< the discrete energy of eqs. 4.1/4.2 (inpaint.h) of the dense vectors
  bool converged = false;
};

/// Everything estimate_surface writes; every image has the bounds of flats.
struct AutoShadeGeometry {
  Image normals;         ///< 3 channels: unit N (x right, y up, z to viewer); (0,0,1) outside regions
  Image height;          ///< 1 channel: height (pixels x height_scale), 0 outside regions
  Image vectors;         ///< 3 channels: colour-wheel picture of the dense vectors (white = 0)
  // Inspection images (empty unless params.inspection_images):
  Image initial_vectors; ///< 3 channels: colour wheel of the initial vectors, black where none
  Image region_ids;      ///< 1 channel: region index 1..regions, 0 outside every region
  Image line_mask;       ///< 1 channel: 1 on line-art pixels, 0 elsewhere
  Image field;           ///< 2 channels: the dense vectors n (n1, n2) themselves
  AutoShadeStats stats;
};

/// Estimates the surface of every region of a frame.
///  - `flats`: RGB or RGBA flat colours (>= 3 channels); its bounds set the
///    frame. Pixels with alpha below flats_alpha_threshold are background.
///  - `lines`: the line art, same bounds; read per params.lines_from.
///  - `optional`: guides and hair matte, same bounds when given.
/// Errors (BadInput): bounds that differ, too few channels, a non-finite
/// value (the message names the input); (BadParam): a parameter out of range.
/// Not errors, with defined results: no region (flat normals, zero height),
/// empty line art, regions one pixel wide or touching the frame border (the
/// frame border is not a contour: no vectors are set along it).
/// `aborted`, when set, is polled between steps and inside the solvers;
/// returns StatusCode::Aborted then.
Status estimate_surface(AutoShadeGeometry& out, ConstImageView flats, ConstImageView lines,
                        const AutoShadeOptionalInputs& optional, const AutoShadeGeometryParams& params,
                        int nthreads, const std::function<bool()>& aborted = {});

/// Checks params; the message names the first parameter out of range.
Status validate(const AutoShadeGeometryParams& params);

}  // namespace celfx::autoshade
