// SPDX-License-Identifier: Apache-2.0
#include "plugins/AutoShade/schema.h"

#include <string>

namespace celfx::autoshade_node {
namespace {

constexpr const char* kPageSurface = "Surface";
constexpr const char* kPageLights = "Lights";
constexpr const char* kPageRamp = "Ramp";
constexpr const char* kPageHighlight = "Highlight";

void add_light(std::vector<ParamDesc>& p, int i) {
  const bool key = i == 0;
  const std::string n = key ? "Light" : "Light " + std::to_string(i + 1);
  std::vector<std::string> types = {"Directional", "Point", "Spot"};
  if (!key) types.insert(types.begin(), "Off");
  p.push_back(ParamDesc::choice(kLightType[i], n + " Type", types, 0).on_page(kPageLights)
                  .with_hint(key ? "The key light (it also makes the stylised highlight): directional, point or "
                                   "spot (section 4.1.42)."
                                 : "An extra light. Directional lights average their s = N.L by weight; point and "
                                   "spot lights take the largest s; with both kinds the larger of the two."));
  p.push_back(ParamDesc::real3d(kLightDirection[i], n + " Direction", key ? -0.5 : 0.5, 0.5, 0.7)
                  .range(-1e6, 1e6).display(-1, 1).on_page(kPageLights)
                  .with_hint("Directional: direction towards the light, x right, y up, z towards the viewer (any "
                             "length). The default key light is upper left, in front."));
  p.push_back(ParamDesc::real(kLightWeight[i], n + " Weight", 1).range(0, 1e6).display(0, 4).on_page(kPageLights)
                  .with_hint("Directional: weight in the weighted average of s."));
  p.push_back(ParamDesc::real2d(kLightPosition[i], n + " Position", 200, 900).range(-1e7, 1e7).display(0, 1920)
                  .spatial(Spatial::Position).on_page(kPageLights)
                  .with_hint("Point and spot: position of the light over the picture, in pixels."));
  p.push_back(ParamDesc::real(kLightDistance[i], n + " Distance", 1500).range(-1e7, 1e7).display(0, 5000)
                  .spatial().on_page(kPageLights)
                  .with_hint("Point and spot: height of the light in front of the picture plane, in pixels."));
  p.push_back(ParamDesc::real2d(kSpotTarget[i], n + " Spot Target", 960, 540).range(-1e7, 1e7).display(0, 1920)
                  .spatial(Spatial::Position).on_page(kPageLights)
                  .with_hint("Spot: the point on the picture plane it aims at (the cone's axis)."));
  p.push_back(ParamDesc::real(kSpotCutoff[i], n + " Spot Cut-off", 30).range(0.01, 180).display(1, 90)
                  .on_page(kPageLights)
                  .with_hint("Spot: half angle of the cone in degrees; outside it s = 0 (section 4.1.42)."));
  p.push_back(ParamDesc::real(kSpotFalloff[i], n + " Spot Falloff", 5).range(0, 180).display(0, 45)
                  .on_page(kPageLights)
                  .with_hint("Spot: s fades to 0 over this many degrees inside the cut-off (0: hard edge)."));
}

}  // namespace

EffectDesc describe() {
  EffectDesc d;
  d.id = "org.celfx.AutoShade";
  d.label = "AutoShade";
  d.group = "celfx";
  d.help =
      "Anime-style shade and highlight for line art and flat colours (Sugisaki 2010, section 4.1). Vectors "
      "are set on the strokes, inpainted over each region with a divergence-free constraint (eq. 4.2), "
      "integrated into a surface, and toon-shaded with a 2D texture indexed by s = N.L and t = N.E "
      "(the thesis' four colours are line, shade, base, highlight; the default, made from each pixel's flat "
      "colour, draws shade and base with a stylised highlight and no line band: rimThreshold=0.2 "
      "highlightStyle=1 (Band) gives the four). A Normals input skips the geometry (2.5D relight). "
      "Outputs: shaded (default), N, height, shade and highlight mattes, vectors (orientation map).";
  d.clips.push_back({kSource, "Flats", "Flat colours of the character (RGBA; alpha = the character).", false,
                     {Components::RGBA}});
  d.clips.push_back({kLines, "Lines",
                     "The line art, registered with Flats: lines in the alpha, or dark lines on light paper "
                     "(see Lines From). Needed unless Normals is connected.",
                     true, {Components::RGBA}});
  d.clips.push_back({kGuides, "Guides", "Optional guide strokes (alpha) that add initial vectors (section 4.1.31).",
                     true, {Components::RGBA}});
  d.clips.push_back({kHair, "Hair",
                     "Optional hair matte (alpha): skeletons of its locks become extra strokes with tangent "
                     "vectors, for sharp hair shade (section 4.1.5).",
                     true, {Components::RGBA}});
  d.clips.push_back({kRamp, "Ramp",
                     "Optional toon texture replacing the default four-colour ramp: x is s = N.L from -1 (left) "
                     "to 1 (right), y is t = N.E from 0 (bottom) to 1 (top).",
                     true, {Components::RGBA}});
  d.clips.push_back({kNormals, "Normals",
                     "Optional unit normals in RGB (x right, y up, z to the viewer): relights them and skips the "
                     "geometry.",
                     true, {Components::RGBA}});

  auto& p = d.params;
  // Lines and surface (§4.1.31-4.1.32; core/autoshade).
  p.push_back(ParamDesc::choice(kLinesFrom, "Lines From", {"Auto", "Alpha", "Luminance"}, kLinesAuto)
                  .on_page(kPageSurface)
                  .with_hint("Where the Lines clip holds its strokes: the alpha, or the darkness of opaque "
                             "paper (1 - luminance). Auto: the alpha unless it is 1 everywhere."));
  p.push_back(ParamDesc::real(kLineThreshold, "Line Threshold", 0.5).range(0.001, 1).on_page(kPageSurface)
                  .with_hint("Line strength from which a pixel is line art."));
  p.push_back(ParamDesc::real(kTolerance, "Flat Tolerance", 0.04).range(0, 1).display(0, 0.3).on_page(kPageSurface)
                  .with_hint("Largest channel difference from a region's colour (scene-linear) within one flat "
                             "region: each connected area of one flat colour is one surface."));
  p.push_back(ParamDesc::integer(kMinRegion, "Min Region", 16).range(1, 1000000).display(1, 500).on_page(kPageSurface)
                  .with_hint("Regions of fewer pixels (antialiasing, specks) join their nearest region."));
  p.push_back(ParamDesc::choice(kSurfaces, "Surfaces", {"Lines", "Colour regions"}, kSurfacesLines)
                  .on_page(kPageSurface)
                  .with_hint("What bounds a surface: the line art (flat colours that meet without a line between "
                             "them are one surface, their colours still pick the shade per pixel), or every "
                             "connected area of one flat colour on its own."));
  p.push_back(ParamDesc::choice(kModel, "Model", {"Divergence-free (eq. 4.2)", "Harmonic (eq. 4.1)"},
                                kModelDivergenceFree)
                  .on_page(kPageSurface)
                  .with_hint("Vector inpainting: H1 with the divergence-free constraint on the tangent field "
                             "t = (n2, -n1) (eq. 4.2, the thesis' model) or the plain harmonic extension (eq. 4.1)."));
  p.push_back(ParamDesc::real(kMagnitude, "Magnitude", 1).range(0, 100).display(0, 4).on_page(kPageSurface)
                  .with_hint("Slope of the initial vectors on region boundaries: how steeply the surface falls "
                             "at the outlines (0: flat)."));
  p.push_back(ParamDesc::real(kRotation, "Rotation", 0).range(-360, 360).display(-180, 180).on_page(kPageSurface)
                  .with_hint("Rotates every initial stroke vector counter-clockwise, in degrees (Fig. 4-6)."));
  p.push_back(ParamDesc::choice(kPattern, "Magnitude Pattern", {"Constant", "Ramp up", "Ramp down", "Taper"}, 0)
                  .on_page(kPageSurface)
                  .with_hint("Magnitude along each stroke (Fig. 4-6): constant, rising or falling from its start, "
                             "or 0 at both ends."));
  p.push_back(ParamDesc::choice(kInterior, "Interior Strokes", {"Perpendicular", "Parallel", "Ignore"}, 0)
                  .on_page(kPageSurface)
                  .with_hint("Vectors on strokes inside a region: perpendicular to the stroke (a fold), along it, "
                             "or none."));
  p.push_back(ParamDesc::real(kInteriorMagnitude, "Interior Magnitude", 0.5).range(0, 100).display(0, 4)
                  .on_page(kPageSurface).with_hint("Slope of the vectors on interior strokes."));
  p.push_back(ParamDesc::real(kTJunctionDamping, "T-junction Damping", 0.8).range(0, 1).on_page(kPageSurface)
                  .with_hint("Fraction of the magnitude removed on the occluded contour at a T-junction, so "
                             "it does not disturb the contour in front (section 4.1.31)."));
  p.push_back(ParamDesc::real(kTJunctionRadius, "T-junction Radius", 12).range(0, 10000).display(0, 100)
                  .spatial().on_page(kPageSurface)
                  .with_hint("Pixels along the occluded contour over which the damping fades out."));
  p.push_back(ParamDesc::real(kGuideMagnitude, "Guide Magnitude", 1).range(0, 100).display(0, 4)
                  .on_page(kPageSurface)
                  .with_hint("Slope of a Guides pixel of alpha 1 (its RGB gives the direction on the colour "
                             "wheel)."));
  p.push_back(ParamDesc::real(kHairMagnitude, "Hair Magnitude", 1).range(0, 100).display(0, 4)
                  .on_page(kPageSurface)
                  .with_hint("Slope of the tangent vectors along the skeletons of the Hair matte's locks."));
  p.push_back(ParamDesc::real(kFidelity, "Fidelity", 20).range(0.001, 1e6).display(1, 100).on_page(kPageSurface)
                  .with_hint("Eta of eqs. 4.1/4.2: weight of the initial vectors against smoothness."));
  p.push_back(ParamDesc::real(kHeightScale, "Height Scale", 1).range(0, 1e3).display(0, 4).on_page(kPageSurface)
                  .with_hint("Multiplies the heights; the normals tilt with it."));

  for (int i = 0; i < kMaxLights; ++i) add_light(p, i);

  // Ramp (§4.1.41).
  p.push_back(ParamDesc::real(kShadeThreshold, "Shade Threshold", 0.4).range(-1, 1).on_page(kPageRamp)
                  .with_hint("s = N.L below which the default ramp gives shade."));
  p.push_back(ParamDesc::real(kHighlightThreshold, "Highlight Threshold", 0.93).range(-1, 1).on_page(kPageRamp)
                  .with_hint("s above which the Band highlight style gives highlight."));
  p.push_back(ParamDesc::real(kRimThreshold, "Rim Line Threshold", 0).range(0, 1).on_page(kPageRamp)
                  .with_hint("t = N.E below which the ramp gives the line colour (a rim line at the silhouette; "
                             "0: none, the drawn lines are enough)."));
  p.push_back(ParamDesc::real(kSoftness, "Band Softness", 0.02).range(0, 1).display(0, 0.3).on_page(kPageRamp)
                  .with_hint("Half width of the band edges in s units: 0 is a hard cel edge."));
  p.push_back(ParamDesc::rgb(kShadeTint, "Shade Tint", 0.45, 0.42, 0.62).range(0, 10).display(0, 1)
                  .on_page(kPageRamp).with_hint("Multiplies a region's flat colour in the shade (scene-linear)."));
  p.push_back(ParamDesc::rgb(kHighlightTint, "Highlight Tint", 1, 0.97, 0.9).range(0, 100).display(0, 1)
                  .on_page(kPageRamp).with_hint("Colour the highlight mixes towards (scene-linear)."));
  p.push_back(ParamDesc::real(kHighlightStrength, "Highlight Strength", 0.55).range(0, 1).on_page(kPageRamp)
                  .with_hint("Highlight = mix(flat colour, Highlight Tint, strength)."));
  p.push_back(ParamDesc::rgb(kRimColour, "Rim Line Colour", 0, 0, 0).range(0, 100).display(0, 1)
                  .on_page(kPageRamp).with_hint("Colour of the ramp's line band."));
  p.push_back(ParamDesc::choice(kRampApply, "Ramp Image", {"Multiply flats", "Replace"}, 0).on_page(kPageRamp)
                  .with_hint("How a Ramp clip applies: its colour times each region's flat colour, or its colour "
                             "alone (the thesis' single texture)."));

  // Highlight (Anjyo & Hiramitsu 2003).
  p.push_back(ParamDesc::choice(kHighlightStyle, "Highlight Style", {"Off", "Band (s above threshold)", "Stylised"}, 2)
                  .on_page(kPageHighlight)
                  .with_hint("Stylised: a specular highlight of the key light shaped in the tangent frame "
                             "(translate, scale, split, square, crescent)."));
  p.push_back(ParamDesc::real(kHighlightSize, "Size", 0.02).range(0, 2).display(0, 0.3).on_page(kPageHighlight)
                  .with_hint("Highlight where N.H >= 1 - size (H: the key light's half vector)."));
  p.push_back(ParamDesc::real2d(kHighlightTranslate, "Translate", 0, 0).range(-10, 10).display(-1, 1)
                  .on_page(kPageHighlight).with_hint("Moves the highlight along the surface (u right, v up)."));
  p.push_back(ParamDesc::real2d(kHighlightScale, "Stretch", 0, 0).range(-10, 0.99).display(-1, 0.95)
                  .on_page(kPageHighlight)
                  .with_hint("Directional scaling: > 0 stretches the highlight along u or v, < 0 narrows it."));
  p.push_back(ParamDesc::real2d(kHighlightSplit, "Split", 0, 0).range(0, 10).display(0, 0.5).on_page(kPageHighlight)
                  .with_hint("Parts the highlight in two along u or v."));
  p.push_back(ParamDesc::real(kHighlightSquare, "Square", 0).range(0, 1).on_page(kPageHighlight)
                  .with_hint("Squares the highlight's shape."));
  p.push_back(ParamDesc::real(kHighlightSoftness, "Edge Softness", 0.01).range(0, 1).display(0, 0.1)
                  .on_page(kPageHighlight).with_hint("Width of the highlight's edge in N.H units (0: hard)."));
  p.push_back(ParamDesc::real2d(kCrescentOffset, "Crescent Offset", 0, 0).range(-10, 10).display(-0.5, 0.5)
                  .on_page(kPageHighlight)
                  .with_hint("Cuts a copy of the highlight moved by this much out of it: the crescent highlight "
                             "of Fig. 4-2 (0, 0: off)."));
  p.push_back(ParamDesc::real(kCrescentSize, "Crescent Size", 1).range(0, 10).display(0, 2).on_page(kPageHighlight)
                  .with_hint("Size of the cut-out copy relative to the highlight."));

  d.outputs.push_back({kShadedLayer, {"R", "G", "B", "A"}, "Shaded"});
  // Geometric data is stored as float (normals and heights feed relighting
  // and displacement downstream); colour and mattes as half.
  d.outputs.push_back({kNormalsLayer, {"X", "Y", "Z"}, "Normals", LayerStorage::Float});
  d.outputs.push_back({kHeightLayer, {"Y"}, "Height", LayerStorage::Float});
  d.outputs.push_back({kShadeLayer, {"A"}, "Shade matte"});
  d.outputs.push_back({kHighlightLayer, {"A"}, "Highlight matte"});
  d.outputs.push_back({kVectorsLayer, {"R", "G", "B", "A"}, "Orientation map"});
  d.default_output = 0;
  return d;
}

toon::ShadeParams shade_params(const ParamValues& v) {
  toon::ShadeParams p;
  for (int i = 0; i < kMaxLights; ++i) {
    int type = v.choice(kLightType[i]);
    if (i == 0) ++type;  // light 1 has no Off
    if (type == kLightOff) continue;
    toon::Light l;
    l.kind = type == kLightDirectional ? toon::LightKind::Directional
             : type == kLightPoint     ? toon::LightKind::Point
                                       : toon::LightKind::Spot;
    const auto dir = v.vec(kLightDirection[i]);
    l.direction = {dir[0], dir[1], dir[2]};
    l.weight = v.real(kLightWeight[i]);
    l.position = {v.real(kLightPosition[i], 0), v.real(kLightPosition[i], 1), v.real(kLightDistance[i])};
    l.target = {v.real(kSpotTarget[i], 0), v.real(kSpotTarget[i], 1), 0};
    l.cutoff_deg = v.real(kSpotCutoff[i]);
    l.falloff_deg = v.real(kSpotFalloff[i]);
    p.lights.push_back(l);
  }
  toon::RampParams& r = p.ramp;
  r.shade_threshold = v.real(kShadeThreshold);
  r.highlight_threshold = v.real(kHighlightThreshold);
  r.line_threshold = v.real(kRimThreshold);
  r.softness = v.real(kSoftness);
  auto rgb = [&](const char* name) {
    const auto c = v.vec(name);
    return std::array<float, 3>{float(c[0]), float(c[1]), float(c[2])};
  };
  r.shade_tint = rgb(kShadeTint);
  r.highlight_tint = rgb(kHighlightTint);
  r.highlight_strength = v.real(kHighlightStrength);
  r.line_colour = rgb(kRimColour);
  r.apply = v.choice(kRampApply) == 1 ? toon::RampApply::Replace : toon::RampApply::Multiply;
  toon::HighlightParams& h = p.highlight;
  const int style = v.choice(kHighlightStyle);
  h.style = style == 0 ? toon::HighlightStyle::Off : style == 1 ? toon::HighlightStyle::Band
                                                                : toon::HighlightStyle::Stylised;
  h.size = v.real(kHighlightSize);
  h.translate_u = v.real(kHighlightTranslate, 0);
  h.translate_v = v.real(kHighlightTranslate, 1);
  h.scale_u = v.real(kHighlightScale, 0);
  h.scale_v = v.real(kHighlightScale, 1);
  h.split_u = v.real(kHighlightSplit, 0);
  h.split_v = v.real(kHighlightSplit, 1);
  h.square = v.real(kHighlightSquare);
  h.softness = v.real(kHighlightSoftness);
  h.crescent_u = v.real(kCrescentOffset, 0);
  h.crescent_v = v.real(kCrescentOffset, 1);
  h.crescent_size = v.real(kCrescentSize);
  return p;
}

}  // namespace celfx::autoshade_node
