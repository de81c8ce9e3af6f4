/* SPDX-License-Identifier: Apache-2.0 */
/* Deliberately misbehaving OpenFX plugins, plain C99 against the OpenFX C API,
 * for testing that celfx's host reports bad plugins clearly and carries on.
 *
 * org.celfx.test.Misbehaving (Filter): in describe it sets a misspelled
 *   property and a property with the wrong type; its "behaviour" choice picks
 *   what render does:
 *     0 fail     posts an error message, returns kOfxStatFailed
 *     1 nothing  returns kOfxStatOK without writing a pixel
 *     2 leak     fetches the Source image and never releases it
 *     3 badRoD   (render fine, but GetRegionOfDefinition returns NaNs)
 *     4 noTrap   returns kOfxStatReplyDefault from render
 * org.celfx.test.FailsDescribe: describe posts an error and fails.
 * org.celfx.test.FailsLoad: load fails.
 * org.celfx.test.OtherApi: not an image effect (another pluginApi). */
#include <math.h>
#include <stddef.h>
#include <string.h>

#include "celfx_ofx/ofx.h"

#define MISB_EXPORT __attribute__((visibility("default")))

enum { kFail = 0, kNothing = 1, kLeak = 2, kBadRoD = 3, kNoTrap = 4 };

static OfxHost* gHost = NULL;
static const OfxPropertySuiteV1* gProp = NULL;
static const OfxImageEffectSuiteV1* gEffect = NULL;
static const OfxParameterSuiteV1* gParam = NULL;
static const OfxMessageSuiteV1* gMessage = NULL;

static void set_host(OfxHost* host) { gHost = host; }

static OfxStatus fetch_suites(void) {
  if (!gHost) return kOfxStatErrMissingHostFeature;
  gProp = (const OfxPropertySuiteV1*)gHost->fetchSuite(gHost->host, kOfxPropertySuite, 1);
  gEffect = (const OfxImageEffectSuiteV1*)gHost->fetchSuite(gHost->host, kOfxImageEffectSuite, 1);
  gParam = (const OfxParameterSuiteV1*)gHost->fetchSuite(gHost->host, kOfxParameterSuite, 1);
  gMessage = (const OfxMessageSuiteV1*)gHost->fetchSuite(gHost->host, kOfxMessageSuite, 1);
  return gProp && gEffect && gParam && gMessage ? kOfxStatOK : kOfxStatErrMissingHostFeature;
}

static int behaviour(OfxImageEffectHandle effect) {
  OfxParamSetHandle params;
  OfxParamHandle p;
  int v = 0;
  gEffect->getParamSet(effect, &params);
  if (gParam->paramGetHandle(params, "behaviour", &p, NULL) != kOfxStatOK) return kFail;
  gParam->paramGetValue(p, &v);
  return v;
}

static OfxStatus misbehaving_describe(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props;
  gEffect->getPropertySet(effect, &props);
  gProp->propSetString(props, kOfxPropLabel, 0, "Misbehaving");
  gProp->propSetString(props, kOfxImageEffectPropSupportedContexts, 0, kOfxImageEffectContextFilter);
  gProp->propSetString(props, kOfxImageEffectPropSupportedPixelDepths, 0, kOfxBitDepthFloat);
  /* Bad plugins ignore these statuses; the host must survive both. */
  gProp->propSetInt(props, "OfxImageEffectPropSupportsTile", 0, 1);             /* misspelled */
  gProp->propSetString(props, kOfxImageEffectPropSupportsMultiResolution, 0, "yes"); /* wrong type */
  return kOfxStatOK;
}

static OfxStatus misbehaving_describe_in_context(OfxImageEffectHandle effect) {
  OfxPropertySetHandle clip, p;
  OfxParamSetHandle params;
  gEffect->clipDefine(effect, kOfxImageEffectSimpleSourceClipName, &clip);
  gProp->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0, kOfxImageComponentRGBA);
  gEffect->clipDefine(effect, kOfxImageEffectOutputClipName, &clip);
  gProp->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0, kOfxImageComponentRGBA);
  gEffect->getParamSet(effect, &params);
  if (gParam->paramDefine(params, kOfxParamTypeChoice, "behaviour", &p) != kOfxStatOK) return kOfxStatFailed;
  gProp->propSetString(p, kOfxParamPropChoiceOption, 0, "fail");
  gProp->propSetString(p, kOfxParamPropChoiceOption, 1, "nothing");
  gProp->propSetString(p, kOfxParamPropChoiceOption, 2, "leak");
  gProp->propSetString(p, kOfxParamPropChoiceOption, 3, "badRoD");
  gProp->propSetString(p, kOfxParamPropChoiceOption, 4, "noTrap");
  /* A default of the wrong type for a choice (int): the host must refuse it. */
  gProp->propSetDouble(p, kOfxParamPropDefault, 0, 0.0);
  return kOfxStatOK;
}

static OfxStatus misbehaving_rod(OfxImageEffectHandle effect, OfxPropertySetHandle out_args) {
  double nan4[4];
  if (behaviour(effect) != kBadRoD) return kOfxStatReplyDefault;
  nan4[0] = nan4[1] = nan4[2] = nan4[3] = nan("");
  gProp->propSetDoubleN(out_args, kOfxImageEffectPropRegionOfDefinition, 4, nan4);
  return kOfxStatOK;
}

static OfxStatus misbehaving_render(OfxImageEffectHandle effect) {
  OfxImageClipHandle source;
  OfxPropertySetHandle img;
  OfxTime time = 0;
  switch (behaviour(effect)) {
    case kFail:
      gMessage->message(effect, kOfxMessageError, "misbehaving.fail", "render refused: %s (code %d)",
                        "this plugin always fails", 42);
      return kOfxStatFailed;
    case kNothing: return kOfxStatOK;
    case kLeak:
      gEffect->clipGetHandle(effect, kOfxImageEffectSimpleSourceClipName, &source, NULL);
      gEffect->clipGetImage(source, time, NULL, &img);
      return kOfxStatOK; /* img never released */
    case kNoTrap: return kOfxStatReplyDefault;
    default: return kOfxStatOK;
  }
}

static OfxStatus misbehaving_main(const char* action, const void* handle, OfxPropertySetHandle in_args,
                                  OfxPropertySetHandle out_args) {
  OfxImageEffectHandle effect = (OfxImageEffectHandle)handle;
  (void)in_args;
  if (strcmp(action, kOfxActionLoad) == 0) return fetch_suites();
  if (strcmp(action, kOfxActionDescribe) == 0) return misbehaving_describe(effect);
  if (strcmp(action, kOfxImageEffectActionDescribeInContext) == 0) return misbehaving_describe_in_context(effect);
  if (strcmp(action, kOfxImageEffectActionGetRegionOfDefinition) == 0) return misbehaving_rod(effect, out_args);
  if (strcmp(action, kOfxImageEffectActionRender) == 0) return misbehaving_render(effect);
  return kOfxStatReplyDefault;
}

static OfxStatus fails_describe_main(const char* action, const void* handle, OfxPropertySetHandle in_args,
                                     OfxPropertySetHandle out_args) {
  (void)in_args;
  (void)out_args;
  if (strcmp(action, kOfxActionLoad) == 0) return fetch_suites();
  if (strcmp(action, kOfxActionDescribe) == 0) {
    gMessage->message((void*)handle, kOfxMessageError, "", "cannot describe: licence file %s missing",
                      "/nonexistent/licence");
    return kOfxStatFailed;
  }
  return kOfxStatReplyDefault;
}

static OfxStatus fails_load_main(const char* action, const void* handle, OfxPropertySetHandle in_args,
                                 OfxPropertySetHandle out_args) {
  (void)handle;
  (void)in_args;
  (void)out_args;
  if (strcmp(action, kOfxActionLoad) == 0) return kOfxStatErrFatal;
  return kOfxStatReplyDefault;
}

static OfxStatus other_api_main(const char* action, const void* handle, OfxPropertySetHandle in_args,
                                OfxPropertySetHandle out_args) {
  (void)action;
  (void)handle;
  (void)in_args;
  (void)out_args;
  return kOfxStatFailed; /* never called by an image effect host */
}

static OfxPlugin gPlugins[] = {
    {kOfxImageEffectPluginApi, 1, "org.celfx.test.Misbehaving", 1, 0, set_host, misbehaving_main},
    {kOfxImageEffectPluginApi, 1, "org.celfx.test.FailsDescribe", 1, 0, set_host, fails_describe_main},
    {kOfxImageEffectPluginApi, 1, "org.celfx.test.FailsLoad", 1, 0, set_host, fails_load_main},
    {"OfxMeshEffectPluginAPI", 1, "org.celfx.test.OtherApi", 1, 0, set_host, other_api_main},
};

MISB_EXPORT int OfxGetNumberOfPlugins(void) { return (int)(sizeof gPlugins / sizeof gPlugins[0]); }

MISB_EXPORT OfxPlugin* OfxGetPlugin(int nth) {
  return nth >= 0 && nth < OfxGetNumberOfPlugins() ? &gPlugins[nth] : NULL;
}
