// SPDX-License-Identifier: Apache-2.0
#pragma once
// core/toon: toon shading of a 2D drawing from per-pixel surface normals
// (thesis §4.1.4). The geometry (normals, height) comes from core/autoshade or
// from a Normals image; this module only lights and colours it.
//
// Frame and units: the canonical pixel frame (core/image/roi.h): x right, y
// up, z towards the viewer; the eye looks down -z, so E = (0, 0, 1).
// Normals are unit vectors in that frame. Heights and light positions are in
// pixels (render-scaled by the caller), height = z of the surface.
//
// §4.1.41: the colour of a pixel is a 2D texture lookup at
//   s = N·L  (horizontal axis, light),  t = N·E = N.z  (vertical axis, eye).
// The texture coordinate is u = (s + 1) / 2 (left edge s = -1, right edge
// s = 1) and v = t (bottom row t = 0, top row t = 1; rows bottom-up like every
// celfx image). Without a Ramp image the texture is the thesis' four colours
// made from each pixel's flat colour: line (t below lineThreshold), shade
// (s below shadeThreshold), base, highlight.
//
// §4.1.42 lights: directional, point and spot (spot: s = 0 outside the
// cut-off cone, with an optional soft falloff inside it). s of several
// directional lights is their weighted average; s of point and spot lights is
// the largest among them; with both kinds present s is the larger of the two.
//
// Stylised highlight (Anjyo & Hiramitsu 2003, "Stylized highlights for
// cartoon rendering and animation"): a highlight is where N·H' >= 1 - size,
// H' the key light's half vector moved in the tangent frame (du, dv) of the
// surface: translated, scaled per axis, split, squared; a second, offset copy
// subtracted from it makes the crescent highlight of Fig. 4-2.
//
// The functions follow the rules of core/algo/algo.h (destination first, roi
// of the destination, bitwise identical on any thread count, Status result).

#include <array>
#include <functional>
#include <vector>

#include "core/image/image.h"
#include "core/status.h"

namespace celfx::toon {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

enum class LightKind { Directional, Point, Spot };

struct Light {
  LightKind kind = LightKind::Directional;
  /// Directional: direction towards the light (any length, not zero).
  Vec3 direction{-0.5, 0.5, 0.7};
  /// Point and spot: position in pixels (z in front of the picture plane).
  Vec3 position{0, 0, 1000};
  /// Spot: the point it aims at; the cone axis is position - target (V1 of §4.1.42).
  Vec3 target{0, 0, 0};
  double cutoff_deg = 30;   ///< spot: half angle of the cone
  double falloff_deg = 0;   ///< spot: s fades to 0 over this many degrees inside the cut-off
  double weight = 1;        ///< directional: weight in the average (>= 0)
};

/// How a Ramp image combines with the flat colours.
enum class RampApply { Multiply, Replace };

struct RampParams {
  double shade_threshold = 0.4;       ///< s below: shade
  double highlight_threshold = 0.93;  ///< s above: highlight (band style)
  double line_threshold = 0.0;        ///< t below: line colour (0: no rim line)
  double softness = 0.02;             ///< half width of each band edge, in s (or t) units
  std::array<float, 3> shade_tint{0.45f, 0.42f, 0.62f};  ///< multiplies the flat colour
  std::array<float, 3> highlight_tint{1.0f, 0.97f, 0.9f};
  double highlight_strength = 0.55;   ///< highlight = mix(flat, tint, strength)
  std::array<float, 3> line_colour{0.0f, 0.0f, 0.0f};
  RampApply apply = RampApply::Multiply;
};

enum class HighlightStyle { Off, Band, Stylised };

struct HighlightParams {
  HighlightStyle style = HighlightStyle::Stylised;
  double size = 0.02;                ///< highlight where N·H' >= 1 - size
  double translate_u = 0, translate_v = 0;  ///< tangent-frame translation (A&H alpha, beta)
  double scale_u = 0, scale_v = 0;   ///< directional scaling in [0, 1): > 0 stretches along that axis
  double split_u = 0, split_v = 0;   ///< splitting: >0 parts the highlight in two along that axis
  double square = 0;                 ///< squaring in [0, 1]
  double softness = 0.01;            ///< edge width in N·H' units (0: hard)
  /// Crescent: a copy moved by (crescent_u, crescent_v) in the tangent frame
  /// and grown by crescent_size is cut out of the highlight (0, 0: off).
  double crescent_u = 0, crescent_v = 0;
  double crescent_size = 1.0;
};

struct ShadeParams {
  std::vector<Light> lights;  ///< at least one; lights[0] makes the highlight
  RampParams ramp;
  HighlightParams highlight;
};

/// Checks ranges (finite values, at least one light, non-zero directions,
/// weights >= 0 with a positive sum over directional lights, cut-off in
/// (0, 180]); the message names the field.
Status validate(const ShadeParams& p);

/// The light coordinate s = N·L of §4.1.42 for unit normal `n` at surface
/// point `x` (pixels), combining every light as the header says; in [-1, 1].
double light_coordinate(const std::vector<Light>& lights, const Vec3& n, const Vec3& x);

/// Stylised highlight weight in [0, 1] at unit normal `n` and point `x` for
/// the key light lights[0]. 0 when the style is not Stylised.
double stylised_highlight(const HighlightParams& h, const Light& key, const Vec3& n, const Vec3& x);

/// One texel of the default four-colour ramp for flat colour `flat` (straight,
/// not premultiplied) at (s, t). `shade` and `highlight` (optional) receive
/// the weights of those bands in [0, 1].
std::array<float, 3> default_ramp(const RampParams& r, const std::array<float, 3>& flat, double s, double t,
                                  float* shade = nullptr, float* highlight = nullptr);

/// Bilinear lookup of a Ramp texture (RGB of its first 3 channels, straight)
/// at u = (s + 1) / 2, v = t over its bounds, clamped at the edges.
std::array<float, 3> ramp_lookup(ConstImageView ramp, double s, double t);

struct ShadeInputs {
  ConstImageView normals;  ///< >= 3 channels: unit N (X, Y, Z); required
  ConstImageView height;   ///< optional, 1+ channels: surface z in pixels (point/spot lights); 0 if absent
  ConstImageView flats;    ///< RGBA premultiplied: flat colours and the character's coverage; required
  ConstImageView ramp;     ///< optional RGBA texture replacing the default ramp (must be finite)
  ConstImageView lines;    ///< optional RGBA premultiplied: the line art, drawn over `shaded`
};

struct ShadeOutputs {
  ImageView shaded;     ///< RGBA premultiplied: toon-shaded flats with the lines over them
  ImageView shade;      ///< 1+ channels: shade matte (channel 0), zero outside the character
  ImageView highlight;  ///< 1+ channels: highlight matte (channel 0), zero outside the character
};

/// Shades every requested (valid) output over `roi`. Where flats' alpha is 0
/// the character is absent: shaded is the lines alone, mattes are 0.
Status toon_shade(const ShadeOutputs& out, const ShadeInputs& in, const ShadeParams& p, const Roi& roi = {},
                  int nthreads = 0, const std::function<bool()>& aborted = {});

/// Colour wheel of Fig. 4-3 for a 2D vector (vx, vy) (x right, y up): hue is
/// the direction (0 deg, +x: red; 120 deg: green; 240 deg: blue), saturation
/// the length clamped to 1 (a zero vector is white), value 1. Straight RGB in [0, 1].
std::array<float, 3> orientation_colour(double vx, double vy);

/// Normals of a sphere of radius r (pixels) centred at (cx, cy), written as
/// unit N into channels 0-2 of dst over its bounds; outside the disc
/// N = (0, 0, 1) and channel 3 (when present) is the disc's coverage (0/1).
/// For tests, examples and the README.
void sphere_normals(ImageView dst, double cx, double cy, double r);

}  // namespace celfx::toon
