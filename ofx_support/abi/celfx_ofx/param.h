/* SPDX-License-Identifier: Apache-2.0 */
/* OpenFX parameter API (see core.h for provenance). */
#ifndef CELFX_OFX_PARAM_H
#define CELFX_OFX_PARAM_H

#include "celfx_ofx/core.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct OfxParamStruct* OfxParamHandle;
typedef struct OfxParamSetStruct* OfxParamSetHandle;

static const char kOfxParameterSuite[] = "OfxParameterSuite";

/* The value arguments are C varargs: double / int (bool, choice) / char* for
 * strings; 2D and 3D and colour types pass one argument per component, and the
 * getters take pointers. */
typedef struct OfxParameterSuiteV1 {
  OfxStatus (*paramDefine)(OfxParamSetHandle paramSet, const char* paramType, const char* name,
                           OfxPropertySetHandle* propertySet);
  OfxStatus (*paramGetHandle)(OfxParamSetHandle paramSet, const char* name, OfxParamHandle* param,
                              OfxPropertySetHandle* propertySet);
  OfxStatus (*paramSetGetPropertySet)(OfxParamSetHandle paramSet, OfxPropertySetHandle* propHandle);
  OfxStatus (*paramGetPropertySet)(OfxParamHandle param, OfxPropertySetHandle* propHandle);
  OfxStatus (*paramGetValue)(OfxParamHandle paramHandle, ...);
  OfxStatus (*paramGetValueAtTime)(OfxParamHandle paramHandle, OfxTime time, ...);
  OfxStatus (*paramGetDerivative)(OfxParamHandle paramHandle, OfxTime time, ...);
  OfxStatus (*paramGetIntegral)(OfxParamHandle paramHandle, OfxTime time1, OfxTime time2, ...);
  OfxStatus (*paramSetValue)(OfxParamHandle paramHandle, ...);
  OfxStatus (*paramSetValueAtTime)(OfxParamHandle paramHandle, OfxTime time, ...);
  OfxStatus (*paramGetNumKeys)(OfxParamHandle paramHandle, unsigned int* numberOfKeys);
  OfxStatus (*paramGetKeyTime)(OfxParamHandle paramHandle, unsigned int nthKey, OfxTime* time);
  OfxStatus (*paramGetKeyIndex)(OfxParamHandle paramHandle, OfxTime time, int direction, int* index);
  OfxStatus (*paramDeleteKey)(OfxParamHandle paramHandle, OfxTime time);
  OfxStatus (*paramDeleteAllKeys)(OfxParamHandle paramHandle);
  OfxStatus (*paramCopy)(OfxParamHandle paramTo, OfxParamHandle paramFrom, OfxTime dstOffset,
                         const OfxRangeD* frameRange);
  OfxStatus (*paramEditBegin)(OfxParamSetHandle paramSet, const char* name);
  OfxStatus (*paramEditEnd)(OfxParamSetHandle paramSet);
} OfxParameterSuiteV1;

/* Parameter types. */
static const char kOfxParamTypeInteger[] = "OfxParamTypeInteger";
static const char kOfxParamTypeDouble[] = "OfxParamTypeDouble";
static const char kOfxParamTypeBoolean[] = "OfxParamTypeBoolean";
static const char kOfxParamTypeChoice[] = "OfxParamTypeChoice";
static const char kOfxParamTypeRGBA[] = "OfxParamTypeRGBA";
static const char kOfxParamTypeRGB[] = "OfxParamTypeRGB";
static const char kOfxParamTypeDouble2D[] = "OfxParamTypeDouble2D";
static const char kOfxParamTypeInteger2D[] = "OfxParamTypeInteger2D";
static const char kOfxParamTypeDouble3D[] = "OfxParamTypeDouble3D";
static const char kOfxParamTypeInteger3D[] = "OfxParamTypeInteger3D";
static const char kOfxParamTypeString[] = "OfxParamTypeString";
static const char kOfxParamTypeCustom[] = "OfxParamTypeCustom";
static const char kOfxParamTypeGroup[] = "OfxParamTypeGroup";
static const char kOfxParamTypePage[] = "OfxParamTypePage";
static const char kOfxParamTypePushButton[] = "OfxParamTypePushButton";

/* Parameter properties. */
static const char kOfxParamPropType[] = "OfxParamPropType";
static const char kOfxParamPropScriptName[] = "OfxParamPropScriptName";
static const char kOfxParamPropHint[] = "OfxParamPropHint";
static const char kOfxParamPropDefault[] = "OfxParamPropDefault";
static const char kOfxParamPropAnimates[] = "OfxParamPropAnimates";
static const char kOfxParamPropIsAnimating[] = "OfxParamPropIsAnimating";
static const char kOfxParamPropIsAutoKeying[] = "OfxParamPropIsAutoKeying";
static const char kOfxParamPropPersistant[] = "OfxParamPropPersistant";
static const char kOfxParamPropEvaluateOnChange[] = "OfxParamPropEvaluateOnChange";
static const char kOfxParamPropPluginMayWrite[] = "OfxParamPropPluginMayWrite";
static const char kOfxParamPropCacheInvalidation[] = "OfxParamPropCacheInvalidation";
static const char kOfxParamPropSecret[] = "OfxParamPropSecret";
static const char kOfxParamPropCanUndo[] = "OfxParamPropCanUndo";
static const char kOfxParamPropEnabled[] = "OfxParamPropEnabled";
static const char kOfxParamPropDataPtr[] = "OfxParamPropDataPtr";
static const char kOfxParamPropParent[] = "OfxParamPropParent";
static const char kOfxParamPropGroupOpen[] = "OfxParamPropGroupOpen";
static const char kOfxParamPropPageChild[] = "OfxParamPropPageChild";
static const char kOfxParamPropChoiceOption[] = "OfxParamPropChoiceOption";
static const char kOfxParamPropMin[] = "OfxParamPropMin";
static const char kOfxParamPropMax[] = "OfxParamPropMax";
static const char kOfxParamPropDisplayMin[] = "OfxParamPropDisplayMin";
static const char kOfxParamPropDisplayMax[] = "OfxParamPropDisplayMax";
static const char kOfxParamPropIncrement[] = "OfxParamPropIncrement";
static const char kOfxParamPropDigits[] = "OfxParamPropDigits";
static const char kOfxParamPropDimensionLabel[] = "OfxParamPropDimensionLabel";
static const char kOfxParamPropDoubleType[] = "OfxParamPropDoubleType";
static const char kOfxParamPropDefaultCoordinateSystem[] = "OfxParamPropDefaultCoordinateSystem";
static const char kOfxParamPropStringMode[] = "OfxParamPropStringMode";
static const char kOfxParamPropStringFilePathExists[] = "OfxParamPropStringFilePathExists";

/* Values of kOfxParamPropDoubleType. */
static const char kOfxParamDoubleTypePlain[] = "OfxParamDoubleTypePlain";
static const char kOfxParamDoubleTypeAngle[] = "OfxParamDoubleTypeAngle";
static const char kOfxParamDoubleTypeScale[] = "OfxParamDoubleTypeScale";
static const char kOfxParamDoubleTypeTime[] = "OfxParamDoubleTypeTime";
static const char kOfxParamDoubleTypeAbsoluteTime[] = "OfxParamDoubleTypeAbsoluteTime";
static const char kOfxParamDoubleTypeX[] = "OfxParamDoubleTypeX";
static const char kOfxParamDoubleTypeXAbsolute[] = "OfxParamDoubleTypeXAbsolute";
static const char kOfxParamDoubleTypeY[] = "OfxParamDoubleTypeY";
static const char kOfxParamDoubleTypeYAbsolute[] = "OfxParamDoubleTypeYAbsolute";
static const char kOfxParamDoubleTypeXY[] = "OfxParamDoubleTypeXY";
static const char kOfxParamDoubleTypeXYAbsolute[] = "OfxParamDoubleTypeXYAbsolute";
static const char kOfxParamCoordinatesCanonical[] = "OfxParamCoordinatesCanonical";
static const char kOfxParamCoordinatesNormalised[] = "OfxParamCoordinatesNormalised";

/* Values of kOfxParamPropStringMode. */
static const char kOfxParamStringIsSingleLine[] = "OfxParamStringIsSingleLine";
static const char kOfxParamStringIsMultiLine[] = "OfxParamStringIsMultiLine";
static const char kOfxParamStringIsFilePath[] = "OfxParamStringIsFilePath";
static const char kOfxParamStringIsDirectoryPath[] = "OfxParamStringIsDirectoryPath";
static const char kOfxParamStringIsLabel[] = "OfxParamStringIsLabel";

/* Host parameter capabilities. */
static const char kOfxParamHostPropSupportsCustomInteract[] = "OfxParamHostPropSupportsCustomInteract";
static const char kOfxParamHostPropSupportsStringAnimation[] = "OfxParamHostPropSupportsStringAnimation";
static const char kOfxParamHostPropSupportsChoiceAnimation[] = "OfxParamHostPropSupportsChoiceAnimation";
static const char kOfxParamHostPropSupportsBooleanAnimation[] = "OfxParamHostPropSupportsBooleanAnimation";
static const char kOfxParamHostPropSupportsCustomAnimation[] = "OfxParamHostPropSupportsCustomAnimation";
static const char kOfxParamHostPropMaxParameters[] = "OfxParamHostPropMaxParameters";
static const char kOfxParamHostPropMaxPages[] = "OfxParamHostPropMaxPages";
static const char kOfxParamHostPropPageRowColumnCount[] = "OfxParamHostPropPageRowColumnCount";

#ifdef __cplusplus
}
#endif
#endif /* CELFX_OFX_PARAM_H */
