// SPDX-License-Identifier: Apache-2.0
#pragma once
// The ShadowCaster node's whole CPU pipeline (thesis §4.2), so the plugin
// only maps its parameters and clips onto these structs.
//
//   alpha --simplify (eq. 4.4)--> project (§4.2.22) --range fade--> soften
//   (eq. 4.4 blur, contact hardening) --image lag (eq. 4.6)--> x opacity
//   (eq. 4.3) = shadow matte --> shadow / character / comp layers
//
// Every parameter is a plain value for one frame (the host evaluates
// animation); nothing is carried between frames, so any frame renders
// alone: the auto ground level comes from a reference frame the caller
// analyses, the overhead lights follow this frame's own median point.
// Pixel-valued parameters and coordinates are at the render scale
// (params_at_render_scale converts canonical ones).

#include <array>
#include <functional>
#include <optional>
#include <vector>

#include "core/image/image.h"
#include "core/shadow/alpha_analysis.h"
#include "core/shadow/scene.h"
#include "core/status.h"

namespace celfx::shadow {

struct ShadowCasterParams {
  /// The light, by azimuth, elevation and distance around an origin on the
  /// ground line, (origin_x, ground level, 0): its direction from there is
  /// (cos(el) sin(az), sin(el), -cos(el) cos(az)), so azimuth 0 puts it in
  /// front of the character (camera side: the shadow falls behind), 90 on
  /// its right (+x: the shadow falls left), 180 behind it; elevation 90 is
  /// straight above. A point light sits at origin + distance * direction; a
  /// directional one shines along -direction from infinitely far, and its
  /// distance only sets |QL| for the penumbra of contact hardening.
  struct LightParams {
    LightKind kind = LightKind::Point;
    double azimuth_deg = 30;
    double elevation_deg = 45;
    double distance = 3000;          ///< pixels
    std::optional<double> origin_x;  ///< pixels; unset: the display window's centre
  } light;

  /// The virtual ground (§4.2.23, §4.2.32, scene.h's Ground).
  struct GroundParams {
    /// true: the level is the reference frame's lowest opaque row
    /// (ShadowCasterInputs::reference_ground_level, else this frame's);
    /// false: `level`.
    bool auto_level = true;
    double level = 0;          ///< manual level, pixels (y of the ground line)
    double lateral = 0;        ///< shadow shift along x, pixels
    double gradient_deg = 0;   ///< tilt up from level ground (a wall behind at 90)
    double rotation_deg = 0;   ///< about the view axis: 90 a side wall, 180 a ceiling
    std::optional<double> pivot_x;  ///< the rotation's pivot x; unset: the light origin's x
  } ground;

  /// The camera: field of view (0 = orthographic oblique) and downward
  /// elevation; centred on the display window (camera_for_display).
  struct CameraParams {
    double fov_deg = 30;
    double elevation_deg = 20;
  } camera;

  /// Overhead lighting (§4.2.32, overhead.h).
  struct OverheadParams {
    double threshold_deg = 10;  ///< angle from straight above within which it applies
    int count = 4;              ///< virtual lights (0: never replace the light)
    double spread = 150;        ///< their circle's radius, pixels
  } overhead;

  /// Distance-based opacity (eq. 4.3): I = initial (1 - d), d automatic
  /// (the lowest opaque row's height over the ground, relative to the
  /// display's top) or manual.
  struct OpacityParams {
    double initial = 1.0;        ///< Iv, in [0, 1]
    bool auto_distance = true;
    double manual_distance = 0;  ///< d when not automatic, in [0, 1]
  } opacity;

  std::array<float, 3> colour{0, 0, 0};  ///< shadow colour, linear RGB

  double simplification_sigma = 0;  ///< Gaussian on the alpha before projection (eq. 4.4), pixels
  double blur_sigma = 0;            ///< Gaussian on the shadow after it (eq. 4.4), pixels

  /// Contact hardening (contact_hardening.h): sharp at the feet, softer
  /// with distance from the caster.
  struct SoftnessParams {
    double light_size = 0;  ///< the light's diameter, pixels (0: off)
    double max_sigma = 40;  ///< cap of the added blur, pixels
  } softness;

  /// Image lag (eq. 4.6, image_lag.h).
  struct LagParams {
    double dir_x = 1, dir_y = 0;  ///< Lp (need not be unit)
    double step = 0;              ///< Ps, pixels (0: off)
    int repetitions = 0;          ///< T
    double fade = 0.7;            ///< weight ratio of successive copies
  } lag;

  /// Fade along the shadow (distance_fade.h), distances from the contact.
  struct RangeFadeParams {
    double start = 0, end = 0;  ///< pixels
    double tip_fade = 0;        ///< 0: off, 1: the tip vanishes
  } range;

  /// Depth of each object's plane (§4.2.35, scene.h's ObjectPlane), pixels
  /// behind the billboard; object i of the inputs uses depth i (0 if absent).
  std::vector<double> object_depths;
};

/// A background object's matte: channel `channel` > 0.5 marks the object.
struct ObjectMatte {
  ConstImageView matte;
  int channel = 0;
};

struct ShadowCasterInputs {
  ConstImageView character;   ///< Source, RGBA premultiplied: the caster is its alpha
  ConstImageView background;  ///< optional RGBA plate (invalid: none)
  std::vector<ObjectMatte> objects;  ///< optional, one per object plane
  Roi display_window;         ///< the frame at render scale: camera centre, opacity top, region limit
  /// The lowest opaque row of the reference frame (lowest_opaque_row), for
  /// the auto ground level; unset: this frame's own.
  std::optional<double> reference_ground_level;
  /// This frame's analyse_alpha of the character's alpha (channel 3) over
  /// the whole frame (not only the window).
  AlphaAnalysis analysis;
};

/// The three layers (§4.2.4 "Output Setting"), RGBA premultiplied, each
/// holding the window; an invalid view is not written.
///  - shadow: A = the shadow matte, RGB = colour * A;
///  - character: the Source pixels, unchanged;
///  - comp: character over (shadow over background), so with no background
///    it is character over shadow.
struct ShadowCasterOutputs {
  ImageView shadow, character, comp;
};

/// `p` with its pixel-valued parameters and coordinates (distances, sigmas,
/// levels, origins, spread, steps, ranges, depths) multiplied by
/// `render_scale`; angles, counts and fractions unchanged.
ShadowCasterParams params_at_render_scale(const ShadowCasterParams& p, double render_scale);

/// Checks every parameter (finite, in range); the message names the first
/// bad one.
Status validate(const ShadowCasterParams& p);

/// The scene of this frame: camera for the display window, ground at the
/// resolved level, the light or its overhead virtual lights (anchored at
/// the analysis' median point), the object planes.
Scene shadow_caster_scene(const ShadowCasterParams& p, const ShadowCasterInputs& in);

/// This frame's opacity I (eq. 4.3).
double shadow_caster_opacity(const ShadowCasterParams& p, const ShadowCasterInputs& in);

/// The region of definition: the character's and background's bounds and
/// every pixel the shadow can reach (shadow_region, grown by the blurs and
/// the lag). Only the inputs' bounds are read, so views without pixels do.
Roi shadow_caster_region_of_definition(const ShadowCasterParams& p, const ShadowCasterInputs& in);

/// A region that holds shadow_caster_region_of_definition(p, in') for every
/// in' whose character alpha lies inside in.character.bounds() (any lowest
/// opaque row, any median point) and whose reference ground level, when
/// `reference_bounds` is set, is any row of it (when unset: the level is any
/// row of the character bounds, or p's manual level). Reads bounds only;
/// for region actions, where hosts give no images. (A reference frame with
/// no opaque row gives no reference level: pass it unset then, as the
/// render falls back to this frame's own.)
///
/// How: the shadow is bounded (shadow_region_bound) over the scene at the
/// lowest level the frame can have, moved up through the level range (the
/// light rises with its ground line, so the scene but the camera and caster
/// is translated: see shadow_region.h for the argument), caster = the
/// character bounds grown by the simplification. Where overhead lights can
/// take over (may_be_overhead), their circle moves across the character's
/// width (the median point's range) and their height follows the alpha's
/// top, which is no translation of the ground: their shadow on the ground
/// is bounded by the whole limit (below), on object planes exactly as a
/// move parallel to the plane. An auto level with no opaque row is the
/// display window's bottom (as in the render), bounded as one more level.
/// The bound lies within the character's and background's bounds and the
/// display window scaled by 2 about its centre (shadow_region's limit),
/// grown by the blurs' support and swept by the lag; it equals the exact
/// region when nothing can move (manual or one-row reference level, alpha
/// filling its bounds, no overhead possible).
Roi shadow_caster_region_bound(const ShadowCasterParams& p, const ShadowCasterInputs& in,
                               const std::optional<Roi>& reference_bounds);

/// What render_shadow_caster reads of each input to render `window`, from
/// bounds alone (for region actions, where hosts give no images): which
/// caster and object pixels the projection reads depends on this frame's
/// ground level and overhead lights (its analysis), so the caster is the
/// character's whole bounds (as its analysis reads anyway) and the objects
/// all of theirs where a shadow can be (the display window scaled by 2 about
/// its centre, shadow_region's limit); the background is read over `window`
/// only. Rendering with each input holding only these regions gives the
/// pixels of full inputs.
struct ShadowCasterRegionsOfInterest {
  Roi character;   ///< in.character's bounds
  Roi caster;      ///< the same (kept for callers that read it)
  Roi background;  ///< `window`
  /// shadow_region_limit(in.display_window), within the union of the
  /// object mattes' bounds when in.objects is not empty (bounds-only views
  /// will do); with no objects given, the limit alone.
  Roi objects;
};
ShadowCasterRegionsOfInterest shadow_caster_regions_of_interest(const ShadowCasterParams& p,
                                                                const ShadowCasterInputs& in, const Roi& window);

/// Renders the three layers over `window` in one pass over the heavy work
/// (one projection and one set of blurs shared by all three). `aborted` is
/// polled from the calling thread between stages and every block of rows;
/// when it returns true the render stops with Status::aborted() (outputs
/// partly written). An empty alpha gives no shadow and no error.
/// Character and background may have different bounds (each reads 0
/// outside its own). The character's own pixels pass through to `character`
/// and `comp` unchanged, non-finite values included; the shadow never
/// carries them (shadow.h). Outputs may not alias inputs.
///
/// `projector`, when set, replaces the CPU projection (shadow_on_plane) for
/// the matte: the GPU path (core/shadow/gpu's ShadowMapRenderer::render has
/// this shape) renders the scene's shadow of `caster` into channel 0 of
/// `matte` over `roi`. The receiver distances that contact hardening and the
/// distance fade need still come from the CPU path.
using ShadowProjector =
    std::function<Status(ImageView matte, ConstImageView caster, const Scene& scene, const Roi& roi)>;
Status render_shadow_caster(ShadowCasterOutputs& dst, const ShadowCasterInputs& in, const ShadowCasterParams& p,
                            const Roi& window, int nthreads = 0, const std::function<bool()>& aborted = {},
                            const ShadowProjector& projector = {});

}  // namespace celfx::shadow
