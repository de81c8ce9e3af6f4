// SPDX-License-Identifier: Apache-2.0
#pragma once
// AutoShade's schema: clip, layer and parameter names, and how parameter
// values become core/toon's ShadeParams. The geometry is core/autoshade, the
// shading core/toon; the node (autoshade_node.cpp) only connects them.

#include <memory>

#include "core/effect/effect.h"
#include "core/toon/toon.h"

namespace celfx::autoshade_node {

// Clips.
inline constexpr const char* kSource = "Source";  // labelled Flats
inline constexpr const char* kLines = "Lines";
inline constexpr const char* kGuides = "Guides";
inline constexpr const char* kHair = "Hair";
inline constexpr const char* kRamp = "Ramp";
inline constexpr const char* kNormals = "Normals";

// Output layers.
inline constexpr const char* kShadedLayer = "shaded";
inline constexpr const char* kNormalsLayer = "N";
inline constexpr const char* kHeightLayer = "height";
inline constexpr const char* kShadeLayer = "shade";
inline constexpr const char* kHighlightLayer = "highlight";
inline constexpr const char* kVectorsLayer = "vectors";

// Parameters: lines and surface (core/autoshade).
inline constexpr const char* kLinesFrom = "linesFrom";
inline constexpr const char* kLineThreshold = "lineThreshold";
inline constexpr const char* kTolerance = "tolerance";
inline constexpr const char* kMinRegion = "minRegion";
inline constexpr const char* kSurfaces = "surfaces";
inline constexpr const char* kModel = "model";
inline constexpr const char* kMagnitude = "magnitude";
inline constexpr const char* kRotation = "rotation";
inline constexpr const char* kPattern = "magnitudePattern";
inline constexpr const char* kInterior = "interiorStrokes";
inline constexpr const char* kInteriorMagnitude = "interiorMagnitude";
inline constexpr const char* kTJunctionDamping = "tJunctionDamping";
inline constexpr const char* kTJunctionRadius = "tJunctionRadius";
inline constexpr const char* kGuideMagnitude = "guideMagnitude";
inline constexpr const char* kHairMagnitude = "hairMagnitude";
inline constexpr const char* kFidelity = "fidelity";
inline constexpr const char* kHeightScale = "heightScale";
// Lights (§4.1.42): light 1 (the key light, which also makes the stylised
// highlight) has unsuffixed names; lights 2-4 add a digit.
inline constexpr int kMaxLights = 4;
inline constexpr const char* kLightType[kMaxLights] = {"lightType", "light2Type", "light3Type", "light4Type"};
inline constexpr const char* kLightDirection[kMaxLights] = {"lightDirection", "light2Direction", "light3Direction",
                                                            "light4Direction"};
inline constexpr const char* kLightWeight[kMaxLights] = {"lightWeight", "light2Weight", "light3Weight",
                                                         "light4Weight"};
inline constexpr const char* kLightPosition[kMaxLights] = {"lightPosition", "light2Position", "light3Position",
                                                           "light4Position"};
inline constexpr const char* kLightDistance[kMaxLights] = {"lightDistance", "light2Distance", "light3Distance",
                                                           "light4Distance"};
inline constexpr const char* kSpotTarget[kMaxLights] = {"spotTarget", "light2SpotTarget", "light3SpotTarget",
                                                        "light4SpotTarget"};
inline constexpr const char* kSpotCutoff[kMaxLights] = {"spotCutoff", "light2SpotCutoff", "light3SpotCutoff",
                                                        "light4SpotCutoff"};
inline constexpr const char* kSpotFalloff[kMaxLights] = {"spotFalloff", "light2SpotFalloff", "light3SpotFalloff",
                                                         "light4SpotFalloff"};
// Ramp (§4.1.41).
inline constexpr const char* kShadeThreshold = "shadeThreshold";
inline constexpr const char* kHighlightThreshold = "highlightThreshold";
inline constexpr const char* kRimThreshold = "rimThreshold";
inline constexpr const char* kSoftness = "softness";
inline constexpr const char* kShadeTint = "shadeTint";
inline constexpr const char* kHighlightTint = "highlightTint";
inline constexpr const char* kHighlightStrength = "highlightStrength";
inline constexpr const char* kRimColour = "rimColour";
inline constexpr const char* kRampApply = "rampApply";
// Highlight (Anjyo & Hiramitsu).
inline constexpr const char* kHighlightStyle = "highlightStyle";
inline constexpr const char* kHighlightSize = "highlightSize";
inline constexpr const char* kHighlightTranslate = "highlightTranslate";
inline constexpr const char* kHighlightScale = "highlightScale";
inline constexpr const char* kHighlightSplit = "highlightSplit";
inline constexpr const char* kHighlightSquare = "highlightSquare";
inline constexpr const char* kHighlightSoftness = "highlightSoftness";
inline constexpr const char* kCrescentOffset = "crescentOffset";
inline constexpr const char* kCrescentSize = "crescentSize";

enum LinesFrom { kLinesAuto = 0, kLinesAlpha = 1, kLinesLuminance = 2 };
enum Model { kModelDivergenceFree = 0, kModelHarmonic = 1 };
enum SurfacesFrom { kSurfacesLines = 0, kSurfacesColourRegions = 1 };
enum Pattern { kPatternConstant = 0, kPatternRampUp = 1, kPatternRampDown = 2, kPatternTaper = 3 };
enum Interior { kInteriorPerpendicular = 0, kInteriorParallel = 1, kInteriorIgnore = 2 };
/// Light 1 has no Off; lights 2-4 start Off.
enum LightTypeChoice { kLightOff = 0, kLightDirectional = 1, kLightPoint = 2, kLightSpot = 3 };

EffectDesc describe();
/// A new instance of the node (autoshade_node.cpp).
std::unique_ptr<Effect> make_effect();

/// The shading parameters at one time (spatial ones already at the render
/// scale, as the adapter hands them over).
toon::ShadeParams shade_params(const ParamValues& v);

}  // namespace celfx::autoshade_node
