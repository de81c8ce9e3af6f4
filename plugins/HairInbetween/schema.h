// SPDX-License-Identifier: Apache-2.0
#pragma once
// HairInbetween's schema: clip, layer and parameter names, and how the
// parameter values become the glue's HairParams (core/hair/interval_plan.h). The
// algorithms are core/skeleton, core/linkage, core/hair and core/deform.

#include <string>
#include <vector>

#include "core/effect/effect.h"
#include "core/hair/interval_plan.h"
#include "core/hair/param_text.h"
#include "core/motion_clone/reference_locks.h"
#include "core/vector/contours.h"
#include "core/vector/svg_keys.h"

namespace celfx::hair_inbetween {

// The node's algorithm is core's: its locks, plans and Clone motion.
using namespace celfx::hair;
using namespace celfx::motion_clone;
using namespace celfx::vector;

// Clips.
inline constexpr const char* kSource = "Source";  // labelled Keys
inline constexpr const char* kReference = "Reference";  // Clone motion: the sequence whose motion is cloned
inline constexpr const char* kCollider = "Collider";    // the head and body the hair must not enter (a matte)

// Output layers.
inline constexpr const char* kHairLayer = "hair";
inline constexpr const char* kMatteLayer = "hairMatte";

// Parameters.
inline constexpr const char* kMode = "mode";
enum class Mode { Inbetween = 0, CloneMotion = 1 };
inline constexpr const char* kKeyFrames = "keyFrames";
inline constexpr const char* kKeySVG = "keySVG";
inline constexpr const char* kAutoAnchor = "autoAnchor";
inline constexpr const char* kAnchor = "anchor";
inline constexpr const char* kAnchorTrack = "anchorTrack";
inline constexpr const char* kLockRoots = "lockRoots";
inline constexpr const char* kContourExport = "contourExport";
inline constexpr const char* kSimulationCache = "simulationCache";
inline constexpr const char* kJointCount = "jointCount";
inline constexpr const char* kForkedLocks = "forkedLocks";
inline constexpr const char* kMeshSpacing = "meshSpacing";
inline constexpr const char* kArapIterations = "arapIterations";
inline constexpr const char* kFps = "fps";
inline constexpr const char* kGravity = "gravity";
inline constexpr const char* kLinkRadius = "linkRadius";
inline constexpr const char* kDensity = "density";
inline constexpr const char* kStiffness = "stiffness";
inline constexpr const char* kDamping = "damping";
inline constexpr const char* kRootGain = "rootGain";
inline constexpr const char* kMiddleGain = "middleGain";
inline constexpr const char* kTipGain = "tipGain";
inline constexpr const char* kLimit = "jointLimit";
inline constexpr const char* kWindDirection = "windDirection";
inline constexpr const char* kWindSpeed = "windSpeed";
inline constexpr const char* kGustAmplitude = "gustAmplitude";
inline constexpr const char* kGustPeriod = "gustPeriod";
inline constexpr const char* kGustSeed = "gustSeed";
inline constexpr const char* kImpulses = "impulses";
inline constexpr const char* kConvergence = "convergence";
inline constexpr const char* kConvergenceDistance = "convergenceDistance";
inline constexpr const char* kConvergenceStart = "convergenceStart";
inline constexpr const char* kConvergenceCycles = "convergenceCycles";
inline constexpr const char* kConvergenceMinFrequency = "convergenceMinFrequency";
inline constexpr const char* kConvergenceExponent = "convergenceExponent";
inline constexpr const char* kArriveAfter = "arriveAfter";
inline constexpr const char* kFeatureOversample = "featureOversample";
// Clone motion.
inline constexpr const char* kReferenceAutoAnchor = "referenceAutoAnchor";
inline constexpr const char* kReferenceAnchor = "referenceAnchor";
inline constexpr const char* kReferenceLock = "referenceLock";
inline constexpr const char* kControlPoints = "controlPoints";
inline constexpr const char* kControlJoints = "controlJoints";
inline constexpr const char* kCloneStiffness = "cloneStiffness";
inline constexpr const char* kRestoring = "restoring";
inline constexpr const char* kCloneDamping = "cloneDamping";
inline constexpr const char* kSaveTorques = "saveTorques";
inline constexpr const char* kLoadTorques = "loadTorques";

EffectDesc describe();

/// The parameters at one time (spatial ones at the render scale). Throws
/// Error naming a malformed keyFrames or impulses string.
HairParams hair_params(const ParamValues& v, double render_scale);

Mode mode_of(const ParamValues& v);

/// Clone motion's parameters: how the reference is measured (at the render
/// scale) and how its torques are re-applied. Throws Error naming a
/// malformed controlJoints.
ReferenceParams reference_params(const ParamValues& v, double render_scale);
CloneSettings clone_settings(const ParamValues& v);

/// The animatable dynamics at one time: gravity, wind direction, speed and
/// gust amplitude (the node reads them at every simulated frame).
hair::Forcing forcing_of(const ParamValues& v);

}  // namespace celfx::hair_inbetween
