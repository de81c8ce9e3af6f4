// SPDX-License-Identifier: Apache-2.0
#pragma once
// ShadowCaster's schema: clip and parameter names, and how parameter values
// become core/shadow's ShadowCasterParams. The algorithm is core/shadow.

#include "core/effect/effect.h"
#include "core/shadow/shadow_caster.h"

namespace celfx::shadow_caster {

// Clips.
inline constexpr const char* kSource = "Source";  // labelled Character
inline constexpr const char* kBackground = "Background";
inline constexpr const char* kObjects = "Objects";
inline constexpr const char* kScribbles = "Scribbles";

// Output layers.
inline constexpr const char* kShadowLayer = "shadow";
inline constexpr const char* kCharacterLayer = "character";
inline constexpr const char* kCompLayer = "comp";

// Parameters.
inline constexpr const char* kLightType = "lightType";
inline constexpr const char* kLightAzimuth = "lightAzimuth";
inline constexpr const char* kLightElevation = "lightElevation";
inline constexpr const char* kLightDistance = "lightDistance";
inline constexpr const char* kGroundMode = "groundMode";
inline constexpr const char* kGroundReference = "groundReference";
inline constexpr const char* kGroundReferenceFrame = "groundReferenceFrame";
inline constexpr const char* kGroundLevel = "groundLevel";
inline constexpr const char* kGroundLateral = "groundLateral";
inline constexpr const char* kGroundGradient = "groundGradient";
inline constexpr const char* kGroundRotation = "groundRotation";
inline constexpr const char* kCameraFov = "cameraFov";
inline constexpr const char* kCameraElevation = "cameraElevation";
inline constexpr const char* kOverheadThreshold = "overheadThreshold";
inline constexpr const char* kOverheadCount = "overheadCount";
inline constexpr const char* kOverheadSpread = "overheadSpread";
inline constexpr const char* kOpacity = "opacity";
inline constexpr const char* kDistanceOpacity = "distanceOpacity";
inline constexpr const char* kManualDistance = "manualDistance";
inline constexpr const char* kShadowColor = "shadowColor";
inline constexpr const char* kSimplify = "simplify";
inline constexpr const char* kBlur = "blur";
inline constexpr const char* kLightSize = "lightSize";
inline constexpr const char* kMaxSoftness = "maxSoftness";
inline constexpr const char* kFadeStart = "fadeStart";
inline constexpr const char* kFadeEnd = "fadeEnd";
inline constexpr const char* kTipFade = "tipFade";
inline constexpr const char* kLagDirection = "lagDirection";
inline constexpr const char* kLagStep = "lagStep";
inline constexpr const char* kLagRepetitions = "lagRepetitions";
inline constexpr const char* kLagFade = "lagFade";
inline constexpr const char* kObjectsMode = "objectsMode";
inline constexpr const char* kObjectDepth[4] = {"object1Depth", "object2Depth", "object3Depth", "object4Depth"};
inline constexpr const char* kScribbleBound = "scribbleBound";

enum GroundMode { kGroundAuto = 0, kGroundManual = 1 };
enum GroundReference { kReferenceFirstFrame = 0, kReferenceFrameParam = 1, kReferenceCurrentFrame = 2 };
enum ObjectsMode { kObjectsChannels = 0, kObjectsId = 1 };
inline constexpr int kMaxObjects = 4;

EffectDesc describe();

/// The parameters at one time (spatial ones already at the render scale,
/// as the adapter hands them over).
shadow::ShadowCasterParams shadow_params(const ParamValues& v);

}  // namespace celfx::shadow_caster
