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
 * org.celfx.test.StrictProbe (Filter, tiles, fully thread-safe): what a strict
 *   host must catch, one "mode" each (the host tests run it both ways):
 *     0 copy          copies Source into the render window, as it should
 *     1 fetchInRoD    fetches Source in GetRegionOfDefinition
 *     2 fetchInRoI    fetches Source in GetRegionsOfInterest
 *     3 fetchInPrefs  fetches Source in GetClipPreferences
 *     4 readOutside   declares the render window as its RoI, then asks for
 *                     Source over the window grown by 4 pixels
 *     5 writeOutside  writes the whole Output image, not its render window
 *     6 leaveHalf     writes the upper half rows of the render window only
 *     7 tiles         writes its render window's x1, y1, width, height into
 *                     R, G, B, A of every pixel of it (the tiles, seen)
 *   A fetch in modes 1-3 that gets an image (a permissive host) makes render
 *   write 1 in R where mode 0 would copy; so a test sees what it got.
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

/* StrictProbe: 1 once a fetch outside render got an image. */
static volatile int gProbeFetched = 0;

static OfxStatus fetch_suites(void) {
  if (!gHost) return kOfxStatErrMissingHostFeature;
  gProp = (const OfxPropertySuiteV1*)gHost->fetchSuite(gHost->host, kOfxPropertySuite, 1);
  gEffect = (const OfxImageEffectSuiteV1*)gHost->fetchSuite(gHost->host, kOfxImageEffectSuite, 1);
  gParam = (const OfxParameterSuiteV1*)gHost->fetchSuite(gHost->host, kOfxParameterSuite, 1);
  gMessage = (const OfxMessageSuiteV1*)gHost->fetchSuite(gHost->host, kOfxMessageSuite, 1);
  return gProp && gEffect && gParam && gMessage ? kOfxStatOK : kOfxStatErrMissingHostFeature;
}

/* The value of the choice parameter `name`; `fallback` without one. */
static int choice_value(OfxImageEffectHandle effect, const char* name, int fallback) {
  OfxParamSetHandle params;
  OfxParamHandle p;
  int v = fallback;
  gEffect->getParamSet(effect, &params);
  if (gParam->paramGetHandle(params, name, &p, NULL) != kOfxStatOK) return fallback;
  gParam->paramGetValue(p, &v);
  return v;
}

static int behaviour(OfxImageEffectHandle effect) { return choice_value(effect, "behaviour", kFail); }

/* A float Filter labelled `label`: its effect properties. */
static OfxPropertySetHandle describe_filter(OfxImageEffectHandle effect, const char* label) {
  OfxPropertySetHandle props;
  gEffect->getPropertySet(effect, &props);
  gProp->propSetString(props, kOfxPropLabel, 0, label);
  gProp->propSetString(props, kOfxImageEffectPropSupportedContexts, 0, kOfxImageEffectContextFilter);
  gProp->propSetString(props, kOfxImageEffectPropSupportedPixelDepths, 0, kOfxBitDepthFloat);
  return props;
}

static OfxStatus misbehaving_describe(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props = describe_filter(effect, "Misbehaving");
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


/* --- org.celfx.test.StrictProbe ------------------------------------------ */

enum { kCopy = 0, kFetchInRoD = 1, kFetchInRoI = 2, kFetchInPrefs = 3, kReadOutside = 4, kWriteOutside = 5,
       kLeaveHalf = 6, kTiles = 7 };

static int probe_mode(OfxImageEffectHandle effect) { return choice_value(effect, "mode", kCopy); }

static OfxStatus probe_describe(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props = describe_filter(effect, "StrictProbe");
  gProp->propSetInt(props, kOfxImageEffectPropSupportsTiles, 0, 1);
  gProp->propSetString(props, kOfxImageEffectPluginRenderThreadSafety, 0, kOfxImageEffectRenderFullySafe);
  return kOfxStatOK;
}

static OfxStatus probe_describe_in_context(OfxImageEffectHandle effect) {
  static const char* modes[] = {"copy", "fetchInRoD", "fetchInRoI", "fetchInPrefs", "readOutside",
                                "writeOutside", "leaveHalf", "tiles"};
  OfxPropertySetHandle clip, p;
  OfxParamSetHandle params;
  int i;
  gEffect->clipDefine(effect, kOfxImageEffectSimpleSourceClipName, &clip);
  gProp->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0, kOfxImageComponentRGBA);
  gProp->propSetInt(clip, kOfxImageEffectPropSupportsTiles, 0, 1);
  gEffect->clipDefine(effect, kOfxImageEffectOutputClipName, &clip);
  gProp->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0, kOfxImageComponentRGBA);
  gProp->propSetInt(clip, kOfxImageEffectPropSupportsTiles, 0, 1);
  gEffect->getParamSet(effect, &params);
  if (gParam->paramDefine(params, kOfxParamTypeChoice, "mode", &p) != kOfxStatOK) return kOfxStatFailed;
  for (i = 0; i < (int)(sizeof modes / sizeof modes[0]); ++i) gProp->propSetString(p, kOfxParamPropChoiceOption, i, modes[i]);
  return kOfxStatOK;
}

/* Fetches Source at `time` (over `region` when not NULL); remembers that a
 * fetch outside render got an image, releases it. */
static void probe_fetch(OfxImageEffectHandle effect, OfxTime time, const OfxRectD* region) {
  OfxImageClipHandle source;
  OfxPropertySetHandle img = NULL;
  gEffect->clipGetHandle(effect, kOfxImageEffectSimpleSourceClipName, &source, NULL);
  if (gEffect->clipGetImage(source, time, region, &img) == kOfxStatOK && img) {
    gProbeFetched = 1;
    gEffect->clipReleaseImage(img);
  }
}

static OfxStatus probe_render(OfxImageEffectHandle effect, OfxPropertySetHandle in_args) {
  const int mode = probe_mode(effect);
  OfxImageClipHandle source, output;
  OfxPropertySetHandle src = NULL, dst = NULL;
  OfxTime time = 0;
  OfxRectI win, sb, db;
  OfxRectD want;
  void *sp = NULL, *dp = NULL;
  int srb = 0, drb = 0, x, y, c, x1, x2, y1, y2;
  OfxStatus st;
  gProp->propGetDouble(in_args, kOfxPropTime, 0, &time);
  gProp->propGetIntN(in_args, kOfxImageEffectPropRenderWindow, 4, &win.x1);
  gEffect->clipGetHandle(effect, kOfxImageEffectSimpleSourceClipName, &source, NULL);
  gEffect->clipGetHandle(effect, kOfxImageEffectOutputClipName, &output, NULL);
  if (gEffect->clipGetImage(output, time, NULL, &dst) != kOfxStatOK) return kOfxStatFailed;
  if (mode == kReadOutside) {
    want.x1 = win.x1 - 4; want.y1 = win.y1 - 4; want.x2 = win.x2 + 4; want.y2 = win.y2 + 4;
    st = gEffect->clipGetImage(source, time, &want, &src);
  } else {
    st = gEffect->clipGetImage(source, time, NULL, &src);
  }
  if (st != kOfxStatOK) {
    gEffect->clipReleaseImage(dst);
    return kOfxStatFailed;
  }
  gProp->propGetPointer(src, kOfxImagePropData, 0, &sp);
  gProp->propGetInt(src, kOfxImagePropRowBytes, 0, &srb);
  gProp->propGetIntN(src, kOfxImagePropBounds, 4, &sb.x1);
  gProp->propGetPointer(dst, kOfxImagePropData, 0, &dp);
  gProp->propGetInt(dst, kOfxImagePropRowBytes, 0, &drb);
  gProp->propGetIntN(dst, kOfxImagePropBounds, 4, &db.x1);
  x1 = win.x1; y1 = win.y1; x2 = win.x2; y2 = win.y2;
  if (mode == kWriteOutside) { x1 = db.x1; y1 = db.y1; x2 = db.x2; y2 = db.y2; }
  if (mode == kLeaveHalf) y1 = (win.y1 + win.y2) / 2; /* OFX rows go up: the upper half */
  for (y = y1; y < y2; ++y) {
    float* d = (float*)((char*)dp + (ptrdiff_t)(y - db.y1) * drb) + (size_t)(x1 - db.x1) * 4;
    for (x = x1; x < x2; ++x, d += 4) {
      const int inside = x >= sb.x1 && x < sb.x2 && y >= sb.y1 && y < sb.y2;
      const float* s = inside ? (const float*)((const char*)sp + (ptrdiff_t)(y - sb.y1) * srb) + (size_t)(x - sb.x1) * 4 : NULL;
      if (mode == kTiles) {
        d[0] = (float)win.x1; d[1] = (float)win.y1; d[2] = (float)(win.x2 - win.x1); d[3] = (float)(win.y2 - win.y1);
        continue;
      }
      for (c = 0; c < 4; ++c) d[c] = s ? s[c] : 0.0f;
      if (gProbeFetched && (mode == kFetchInRoD || mode == kFetchInRoI || mode == kFetchInPrefs)) d[0] = 1.0f;
    }
  }
  gEffect->clipReleaseImage(src);
  gEffect->clipReleaseImage(dst);
  return kOfxStatOK;
}

static OfxStatus probe_main(const char* action, const void* handle, OfxPropertySetHandle in_args,
                            OfxPropertySetHandle out_args) {
  OfxImageEffectHandle effect = (OfxImageEffectHandle)handle;
  OfxTime time = 0;
  (void)out_args;
  if (strcmp(action, kOfxActionLoad) == 0) return fetch_suites();
  if (strcmp(action, kOfxActionDescribe) == 0) return probe_describe(effect);
  if (strcmp(action, kOfxImageEffectActionDescribeInContext) == 0) return probe_describe_in_context(effect);
  if (strcmp(action, kOfxImageEffectActionRender) == 0) return probe_render(effect, in_args);
  if (in_args) gProp->propGetDouble(in_args, kOfxPropTime, 0, &time);
  if (strcmp(action, kOfxImageEffectActionGetRegionOfDefinition) == 0 && probe_mode(effect) == kFetchInRoD)
    probe_fetch(effect, time, NULL);
  if (strcmp(action, kOfxImageEffectActionGetRegionsOfInterest) == 0 && probe_mode(effect) == kFetchInRoI)
    probe_fetch(effect, time, NULL);
  if (strcmp(action, kOfxImageEffectActionGetClipPreferences) == 0 && probe_mode(effect) == kFetchInPrefs)
    probe_fetch(effect, time, NULL);
  if (strcmp(action, kOfxActionCreateInstance) == 0) gProbeFetched = 0;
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
    {kOfxImageEffectPluginApi, 1, "org.celfx.test.StrictProbe", 1, 0, set_host, probe_main},
    {kOfxImageEffectPluginApi, 1, "org.celfx.test.FailsDescribe", 1, 0, set_host, fails_describe_main},
    {kOfxImageEffectPluginApi, 1, "org.celfx.test.FailsLoad", 1, 0, set_host, fails_load_main},
    {"OfxMeshEffectPluginAPI", 1, "org.celfx.test.OtherApi", 1, 0, set_host, other_api_main},
};

MISB_EXPORT int OfxGetNumberOfPlugins(void) { return (int)(sizeof gPlugins / sizeof gPlugins[0]); }

MISB_EXPORT OfxPlugin* OfxGetPlugin(int nth) {
  return nth >= 0 && nth < OfxGetNumberOfPlugins() ? &gPlugins[nth] : NULL;
}
