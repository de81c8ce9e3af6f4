/* SPDX-License-Identifier: Apache-2.0 */
/* OpenFX image effect API (see core.h for provenance). */
#ifndef CELFX_OFX_IMAGE_EFFECT_H
#define CELFX_OFX_IMAGE_EFFECT_H

#include "celfx_ofx/core.h"
#include "celfx_ofx/param.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct OfxImageEffectStruct* OfxImageEffectHandle;
typedef struct OfxImageClipStruct* OfxImageClipHandle;
typedef struct OfxImageMemoryStruct* OfxImageMemoryHandle;

static const char kOfxImageEffectPluginApi[] = "OfxImageEffectPluginAPI";
enum { kOfxImageEffectPluginApiVersion = 1 };

static const char kOfxImageEffectSuite[] = "OfxImageEffectSuite";

typedef struct OfxImageEffectSuiteV1 {
  OfxStatus (*getPropertySet)(OfxImageEffectHandle imageEffect, OfxPropertySetHandle* propHandle);
  OfxStatus (*getParamSet)(OfxImageEffectHandle imageEffect, OfxParamSetHandle* paramSet);
  OfxStatus (*clipDefine)(OfxImageEffectHandle imageEffect, const char* name, OfxPropertySetHandle* propertySet);
  OfxStatus (*clipGetHandle)(OfxImageEffectHandle imageEffect, const char* name, OfxImageClipHandle* clip,
                             OfxPropertySetHandle* propertySet);
  OfxStatus (*clipGetPropertySet)(OfxImageClipHandle clip, OfxPropertySetHandle* propHandle);
  OfxStatus (*clipGetImage)(OfxImageClipHandle clip, OfxTime time, const OfxRectD* region,
                            OfxPropertySetHandle* imageHandle);
  OfxStatus (*clipReleaseImage)(OfxPropertySetHandle imageHandle);
  OfxStatus (*clipGetRegionOfDefinition)(OfxImageClipHandle clip, OfxTime time, OfxRectD* bounds);
  int (*abort)(OfxImageEffectHandle imageEffect);
  OfxStatus (*imageMemoryAlloc)(OfxImageEffectHandle instanceHandle, size_t nBytes,
                                OfxImageMemoryHandle* memoryHandle);
  OfxStatus (*imageMemoryFree)(OfxImageMemoryHandle memoryHandle);
  OfxStatus (*imageMemoryLock)(OfxImageMemoryHandle memoryHandle, void** returnedPtr);
  OfxStatus (*imageMemoryUnlock)(OfxImageMemoryHandle memoryHandle);
} OfxImageEffectSuiteV1;

/* Actions. */
static const char kOfxImageEffectActionDescribeInContext[] = "OfxImageEffectActionDescribeInContext";
static const char kOfxImageEffectActionGetRegionOfDefinition[] = "OfxImageEffectActionGetRegionOfDefinition";
static const char kOfxImageEffectActionGetRegionsOfInterest[] = "OfxImageEffectActionGetRegionsOfInterest";
static const char kOfxImageEffectActionGetTimeDomain[] = "OfxImageEffectActionGetTimeDomain";
static const char kOfxImageEffectActionGetFramesNeeded[] = "OfxImageEffectActionGetFramesNeeded";
static const char kOfxImageEffectActionGetClipPreferences[] = "OfxImageEffectActionGetClipPreferences";
static const char kOfxImageEffectActionIsIdentity[] = "OfxImageEffectActionIsIdentity";
static const char kOfxImageEffectActionRender[] = "OfxImageEffectActionRender";
static const char kOfxImageEffectActionBeginSequenceRender[] = "OfxImageEffectActionBeginSequenceRender";
static const char kOfxImageEffectActionEndSequenceRender[] = "OfxImageEffectActionEndSequenceRender";

/* Contexts. */
static const char kOfxImageEffectContextGenerator[] = "OfxImageEffectContextGenerator";
static const char kOfxImageEffectContextFilter[] = "OfxImageEffectContextFilter";
static const char kOfxImageEffectContextGeneral[] = "OfxImageEffectContextGeneral";
static const char kOfxImageEffectContextTransition[] = "OfxImageEffectContextTransition";
static const char kOfxImageEffectContextPaint[] = "OfxImageEffectContextPaint";
static const char kOfxImageEffectContextRetimer[] = "OfxImageEffectContextRetimer";
static const char kOfxImageEffectContextReader[] = "OfxImageEffectContextReader";
static const char kOfxImageEffectContextWriter[] = "OfxImageEffectContextWriter";

/* Well-known clip names. */
static const char kOfxImageEffectOutputClipName[] = "Output";
static const char kOfxImageEffectSimpleSourceClipName[] = "Source";

/* Host and effect descriptor properties. */
static const char kOfxImageEffectHostPropIsBackground[] = "OfxImageEffectHostPropIsBackground";
static const char kOfxImageEffectHostPropNativeOrigin[] = "OfxImageEffectHostPropNativeOrigin";
static const char kOfxImageEffectPropSupportsOverlays[] = "OfxImageEffectPropSupportsOverlays";
static const char kOfxImageEffectPropSupportsMultiResolution[] = "OfxImageEffectPropSupportsMultiResolution";
static const char kOfxImageEffectPropSupportsTiles[] = "OfxImageEffectPropSupportsTiles";
static const char kOfxImageEffectPropTemporalClipAccess[] = "OfxImageEffectPropTemporalClipAccess";
static const char kOfxImageEffectPropSupportedComponents[] = "OfxImageEffectPropSupportedComponents";
static const char kOfxImageEffectPropSupportedContexts[] = "OfxImageEffectPropSupportedContexts";
static const char kOfxImageEffectPropSupportedPixelDepths[] = "OfxImageEffectPropSupportedPixelDepths";
static const char kOfxImageEffectPropSupportsMultipleClipDepths[] = "OfxImageEffectPropSupportsMultipleClipDepths";
static const char kOfxImageEffectPropSupportsMultipleClipPARs[] = "OfxImageEffectPropSupportsMultipleClipPARs";
static const char kOfxImageEffectPropSetableFrameRate[] = "OfxImageEffectPropSetableFrameRate";
static const char kOfxImageEffectPropSetableFielding[] = "OfxImageEffectPropSetableFielding";
static const char kOfxImageEffectPluginPropGrouping[] = "OfxImageEffectPluginPropGrouping";
static const char kOfxImageEffectPluginPropSingleInstance[] = "OfxImageEffectPluginPropSingleInstance";
static const char kOfxImageEffectPluginPropHostFrameThreading[] = "OfxImageEffectPluginPropHostFrameThreading";
static const char kOfxImageEffectPluginPropFieldRenderTwiceAlways[] = "OfxImageEffectPluginPropFieldRenderTwiceAlways";
static const char kOfxImageEffectPluginRenderThreadSafety[] = "OfxImageEffectPluginRenderThreadSafety";
static const char kOfxImageEffectRenderUnsafe[] = "OfxImageEffectRenderUnsafe";
static const char kOfxImageEffectRenderInstanceSafe[] = "OfxImageEffectRenderInstanceSafe";
static const char kOfxImageEffectRenderFullySafe[] = "OfxImageEffectRenderFullySafe";
static const char kOfxImageEffectPropClipPreferencesSlaveParam[] = "OfxImageEffectPropClipPreferencesSlaveParam";
static const char kOfxImageEffectInstancePropSequentialRender[] = "OfxImageEffectInstancePropSequentialRender";
static const char kOfxImageEffectPropOpenGLRenderSupported[] = "OfxImageEffectPropOpenGLRenderSupported";

/* Effect instance properties. */
static const char kOfxImageEffectPropContext[] = "OfxImageEffectPropContext";
static const char kOfxImageEffectPropProjectSize[] = "OfxImageEffectPropProjectSize";
static const char kOfxImageEffectPropProjectOffset[] = "OfxImageEffectPropProjectOffset";
static const char kOfxImageEffectPropProjectExtent[] = "OfxImageEffectPropProjectExtent";
static const char kOfxImageEffectPropProjectPixelAspectRatio[] = "OfxImageEffectPropProjectPixelAspectRatio";
static const char kOfxImageEffectInstancePropEffectDuration[] = "OfxImageEffectInstancePropEffectDuration";
static const char kOfxImageEffectPropFrameRate[] = "OfxImageEffectPropFrameRate";

/* Clip properties. */
static const char kOfxImageEffectPropPixelDepth[] = "OfxImageEffectPropPixelDepth";
static const char kOfxImageEffectPropComponents[] = "OfxImageEffectPropComponents";
static const char kOfxImageEffectPropPreMultiplication[] = "OfxImageEffectPropPreMultiplication";
static const char kOfxImageEffectPropFrameRange[] = "OfxImageEffectPropFrameRange";
static const char kOfxImageEffectPropUnmappedFrameRange[] = "OfxImageEffectPropUnmappedFrameRange";
static const char kOfxImageEffectPropUnmappedFrameRate[] = "OfxImageEffectPropUnmappedFrameRate";
static const char kOfxImageClipPropUnmappedPixelDepth[] = "OfxImageClipPropUnmappedPixelDepth";
static const char kOfxImageClipPropUnmappedComponents[] = "OfxImageClipPropUnmappedComponents";
static const char kOfxImageClipPropOptional[] = "OfxImageClipPropOptional";
static const char kOfxImageClipPropIsMask[] = "OfxImageClipPropIsMask";
static const char kOfxImageClipPropConnected[] = "OfxImageClipPropConnected";
static const char kOfxImageClipPropFieldExtraction[] = "OfxImageClipPropFieldExtraction";
static const char kOfxImageClipPropFieldOrder[] = "OfxImageClipPropFieldOrder";
static const char kOfxImageClipPropContinuousSamples[] = "OfxImageClipPropContinuousSamples";
static const char kOfxImageEffectFrameVarying[] = "OfxImageEffectFrameVarying";

/* Prefixes of per-clip properties in action out-arguments: prefix + clip name. */
static const char kOfxImageClipPropRoI_[] = "OfxImageClipPropRoI_";
static const char kOfxImageClipPropFrameRange_[] = "OfxImageClipPropFrameRange_";
static const char kOfxImageClipPropComponents_[] = "OfxImageClipPropComponents_";
static const char kOfxImageClipPropDepth_[] = "OfxImageClipPropDepth_";
static const char kOfxImageClipPropPAR_[] = "OfxImageClipPropPAR_";

/* Action argument properties. */
static const char kOfxImageEffectPropFieldToRender[] = "OfxImageEffectPropFieldToRender";
static const char kOfxImageEffectPropRenderWindow[] = "OfxImageEffectPropRenderWindow";
static const char kOfxImageEffectPropRenderScale[] = "OfxImageEffectPropRenderScale";
static const char kOfxImageEffectPropFrameStep[] = "OfxImageEffectPropFrameStep";
static const char kOfxImageEffectPropSequentialRenderStatus[] = "OfxImageEffectPropSequentialRenderStatus";
static const char kOfxImageEffectPropInteractiveRenderStatus[] = "OfxImageEffectPropInteractiveRenderStatus";
static const char kOfxImageEffectPropRenderQualityDraft[] = "OfxImageEffectPropRenderQualityDraft";
static const char kOfxImageEffectPropRegionOfDefinition[] = "OfxImageEffectPropRegionOfDefinition";
static const char kOfxImageEffectPropRegionOfInterest[] = "OfxImageEffectPropRegionOfInterest";

/* Image properties. */
static const char kOfxImagePropData[] = "OfxImagePropData";
static const char kOfxImagePropBounds[] = "OfxImagePropBounds";
static const char kOfxImagePropRegionOfDefinition[] = "OfxImagePropRegionOfDefinition";
static const char kOfxImagePropRowBytes[] = "OfxImagePropRowBytes";
static const char kOfxImagePropField[] = "OfxImagePropField";
static const char kOfxImagePropUniqueIdentifier[] = "OfxImagePropUniqueIdentifier";
static const char kOfxImagePropPixelAspectRatio[] = "OfxImagePropPixelAspectRatio";

/* Values. */
static const char kOfxImageComponentNone[] = "OfxImageComponentNone";
static const char kOfxImageComponentRGBA[] = "OfxImageComponentRGBA";
static const char kOfxImageComponentRGB[] = "OfxImageComponentRGB";
static const char kOfxImageComponentAlpha[] = "OfxImageComponentAlpha";
static const char kOfxBitDepthNone[] = "OfxBitDepthNone";
static const char kOfxBitDepthByte[] = "OfxBitDepthByte";
static const char kOfxBitDepthShort[] = "OfxBitDepthShort";
static const char kOfxBitDepthHalf[] = "OfxBitDepthHalf";
static const char kOfxBitDepthFloat[] = "OfxBitDepthFloat";
static const char kOfxImageOpaque[] = "OfxImageOpaque";
static const char kOfxImagePreMultiplied[] = "OfxImageAlphaPremultiplied";
static const char kOfxImageUnPreMultiplied[] = "OfxImageAlphaUnPremultiplied";
static const char kOfxImageFieldNone[] = "OfxFieldNone";
static const char kOfxImageFieldBoth[] = "OfxFieldBoth";
static const char kOfxImageFieldLower[] = "OfxFieldLower";
static const char kOfxImageFieldUpper[] = "OfxFieldUpper";
static const char kOfxImageFieldSingle[] = "OfxFieldSingle";
static const char kOfxImageFieldDoubled[] = "OfxFieldDoubled";
static const char kOfxImageEffectHostPropNativeOriginBottomLeft[] = "kOfxImageEffectHostPropNativeOriginBottomLeft";

#ifdef __cplusplus
}
#endif
#endif /* CELFX_OFX_IMAGE_EFFECT_H */
