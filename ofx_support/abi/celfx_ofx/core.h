/* SPDX-License-Identifier: Apache-2.0 */
/* The OpenFX C ABI, core part: written for celfx from the public OpenFX
 * specification (Documentation/sources/Reference of the openfx repository).
 * Only names, values and layouts fixed by the specification appear here; they
 * must match byte for byte, since plugins and hosts string-compare them.
 *
 * String constants are `static const char[]` instead of macros so that they
 * are typed and scoped while staying usable from plain C (the C test plugin
 * includes these headers too). */
#ifndef CELFX_OFX_CORE_H
#define CELFX_OFX_CORE_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef int OfxStatus;
typedef double OfxTime;

typedef struct OfxPropertySetStruct* OfxPropertySetHandle;

typedef struct OfxHost {
  OfxPropertySetHandle host;
  const void* (*fetchSuite)(OfxPropertySetHandle host, const char* suiteName, int suiteVersion);
} OfxHost;

typedef OfxStatus(OfxPluginEntryPoint)(const char* action, const void* handle, OfxPropertySetHandle inArgs,
                                       OfxPropertySetHandle outArgs);

typedef struct OfxPlugin {
  const char* pluginApi;
  int apiVersion;
  const char* pluginIdentifier;
  unsigned int pluginVersionMajor;
  unsigned int pluginVersionMinor;
  void (*setHost)(OfxHost* host);
  OfxPluginEntryPoint* mainEntry;
} OfxPlugin;

/* The two functions every binary exports. */
typedef int (*OfxGetNumberOfPluginsFn)(void);
typedef OfxPlugin* (*OfxGetPluginFn)(int nth);

typedef struct OfxPointI { int x, y; } OfxPointI;
typedef struct OfxPointD { double x, y; } OfxPointD;
typedef struct OfxRangeI { int min, max; } OfxRangeI;
typedef struct OfxRangeD { double min, max; } OfxRangeD;
typedef struct OfxRectI { int x1, y1, x2, y2; } OfxRectI;
typedef struct OfxRectD { double x1, y1, x2, y2; } OfxRectD;

/* Status codes. */
enum {
  kOfxStatOK = 0,
  kOfxStatFailed = 1,
  kOfxStatErrFatal = 2,
  kOfxStatErrUnknown = 3,
  kOfxStatErrMissingHostFeature = 4,
  kOfxStatErrUnsupported = 5,
  kOfxStatErrExists = 6,
  kOfxStatErrFormat = 7,
  kOfxStatErrMemory = 8,
  kOfxStatErrBadHandle = 9,
  kOfxStatErrBadIndex = 10,
  kOfxStatErrValue = 11,
  kOfxStatReplyYes = 12,
  kOfxStatReplyNo = 13,
  kOfxStatReplyDefault = 14,
  kOfxStatErrImageFormat = 1000
};

/* Generic actions. */
static const char kOfxActionLoad[] = "OfxActionLoad";
static const char kOfxActionDescribe[] = "OfxActionDescribe";
static const char kOfxActionUnload[] = "OfxActionUnload";
static const char kOfxActionPurgeCaches[] = "OfxActionPurgeCaches";
static const char kOfxActionSyncPrivateData[] = "OfxActionSyncPrivateData";
static const char kOfxActionCreateInstance[] = "OfxActionCreateInstance";
static const char kOfxActionDestroyInstance[] = "OfxActionDestroyInstance";
static const char kOfxActionInstanceChanged[] = "OfxActionInstanceChanged";
static const char kOfxActionBeginInstanceChanged[] = "OfxActionBeginInstanceChanged";
static const char kOfxActionEndInstanceChanged[] = "OfxActionEndInstanceChanged";
static const char kOfxActionBeginInstanceEdit[] = "OfxActionBeginInstanceEdit";
static const char kOfxActionEndInstanceEdit[] = "OfxActionEndInstanceEdit";

/* Generic properties. */
static const char kOfxPropAPIVersion[] = "OfxPropAPIVersion";
static const char kOfxPropTime[] = "OfxPropTime";
static const char kOfxPropIsInteractive[] = "OfxPropIsInteractive";
static const char kOfxPluginPropFilePath[] = "OfxPluginPropFilePath";
static const char kOfxPropInstanceData[] = "OfxPropInstanceData";
static const char kOfxPropType[] = "OfxPropType";
static const char kOfxPropName[] = "OfxPropName";
static const char kOfxPropVersion[] = "OfxPropVersion";
static const char kOfxPropVersionLabel[] = "OfxPropVersionLabel";
static const char kOfxPropPluginDescription[] = "OfxPropPluginDescription";
static const char kOfxPropLabel[] = "OfxPropLabel";
static const char kOfxPropShortLabel[] = "OfxPropShortLabel";
static const char kOfxPropLongLabel[] = "OfxPropLongLabel";
static const char kOfxPropIcon[] = "OfxPropIcon";
static const char kOfxPropChangeReason[] = "OfxPropChangeReason";
static const char kOfxPropEffectInstance[] = "OfxPropEffectInstance";
static const char kOfxPropHostOSHandle[] = "OfxPropHostOSHandle";

static const char kOfxChangeUserEdited[] = "OfxChangeUserEdited";
static const char kOfxChangePluginEdited[] = "OfxChangePluginEdited";
static const char kOfxChangeTime[] = "OfxChangeTime";

/* Object types (values of kOfxPropType). */
static const char kOfxTypeImageEffectHost[] = "OfxTypeImageEffectHost";
static const char kOfxTypeImageEffect[] = "OfxTypeImageEffect";
static const char kOfxTypeImageEffectInstance[] = "OfxTypeImageEffectInstance";
static const char kOfxTypeParameter[] = "OfxTypeParameter";
static const char kOfxTypeParameterInstance[] = "OfxTypeParameterInstance";
static const char kOfxTypeClip[] = "OfxTypeClip";
static const char kOfxTypeImage[] = "OfxTypeImage";

#ifdef __cplusplus
}
#endif
#endif /* CELFX_OFX_CORE_H */
