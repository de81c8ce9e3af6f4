/* SPDX-License-Identifier: Apache-2.0 */
/* CPlanes: a third-party-style multi-planar OpenFX plugin in plain C99,
 * written only against the OpenFX C API and its multi-plane extension
 * (celfx_ofx/multiplane.h), to test celfx's host as Natron's plane suite
 * users exercise it. Filter context; Source and Output RGBA.
 *
 * GetClipComponents: Output produces the colour plane and the planes
 *   half  (R,G,B,A) = Source colour * 0.5
 *   lines (Y)       = Source's plane "Lines" (1 channel), 0 where it has none
 *   count (X,Y)     = X: render actions this instance ran so far, this one
 *                     included; Y: the status the host answered when the
 *                     plugin asked Source for plane "Secret", which it did
 *                     not declare (a strict host refuses it)
 * and needs on Source the colour plane and, when the clip has it, "Lines".
 * Render fills every plane kOfxImageEffectPropRenderPlanes lists (the colour
 * plane = Source colour) in this one call, each fetched with
 * clipGetImagePlane. */
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "celfx_ofx/ofx.h"

#define CPLANES_EXPORT __attribute__((visibility("default")))

static const char kPluginId[] = "org.celfx.test.CPlanes";
#define PLANE(name) "NatronOfxImageComponentsPlaneName_" name
static const char kHalf[] = PLANE("half") "_Channel_R_Channel_G_Channel_B_Channel_A";
static const char kLines[] = PLANE("lines") "_Channel_Y";
static const char kCount[] = PLANE("count") "_Channel_X_Channel_Y";
static const char kSourceLines[] = PLANE("Lines") "_Channel_Y";
static const char kSecret[] = PLANE("Secret") "_Channel_Y";

static OfxHost* gHost = NULL;
static const OfxPropertySuiteV1* gProp = NULL;
static const OfxImageEffectSuiteV1* gEffect = NULL;
static const FnOfxImageEffectPlaneSuiteV2* gPlanes = NULL;

typedef struct InstanceData {
  OfxImageClipHandle source, output;
  long renders;
} InstanceData;

typedef struct Img {
  OfxPropertySetHandle handle;
  float* data;
  int bounds[4];
  int row_bytes;
  int nc;
} Img;

static void set_host(OfxHost* host) { gHost = host; }

static OfxStatus on_load(void) {
  int multi = 0;
  if (!gHost) return kOfxStatErrMissingHostFeature;
  gProp = (const OfxPropertySuiteV1*)gHost->fetchSuite(gHost->host, kOfxPropertySuite, 1);
  gEffect = (const OfxImageEffectSuiteV1*)gHost->fetchSuite(gHost->host, kOfxImageEffectSuite, 1);
  if (!gProp || !gEffect) return kOfxStatErrMissingHostFeature;
  gProp->propGetInt(gHost->host, kFnOfxImageEffectPropMultiPlanar, 0, &multi);
  gPlanes = (const FnOfxImageEffectPlaneSuiteV2*)gHost->fetchSuite(gHost->host, kFnOfxImageEffectPlaneSuite, 2);
  /* This plugin needs the planes: without them it cannot load. */
  if (!multi || !gPlanes) return kOfxStatErrMissingHostFeature;
  return kOfxStatOK;
}

static OfxStatus describe(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props;
  OfxStatus st = gEffect->getPropertySet(effect, &props);
  if (st != kOfxStatOK) return st;
  gProp->propSetString(props, kOfxPropLabel, 0, "CPlanes");
  gProp->propSetString(props, kOfxImageEffectPropSupportedContexts, 0, kOfxImageEffectContextFilter);
  gProp->propSetString(props, kOfxImageEffectPropSupportedPixelDepths, 0, kOfxBitDepthFloat);
  gProp->propSetInt(props, kOfxImageEffectPropSupportsTiles, 0, 1);
  gProp->propSetString(props, kOfxImageEffectPluginRenderThreadSafety, 0, kOfxImageEffectRenderInstanceSafe);
  gProp->propSetInt(props, kFnOfxImageEffectPropMultiPlanar, 0, 1);
  gProp->propSetInt(props, kFnOfxImageEffectPropPassThroughComponents, 0, 0);
  return kOfxStatOK;
}

static OfxStatus describe_in_context(OfxImageEffectHandle effect) {
  OfxPropertySetHandle clip;
  gEffect->clipDefine(effect, kOfxImageEffectSimpleSourceClipName, &clip);
  gProp->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0, kOfxImageComponentRGBA);
  gEffect->clipDefine(effect, kOfxImageEffectOutputClipName, &clip);
  gProp->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0, kOfxImageComponentRGBA);
  return kOfxStatOK;
}

static InstanceData* data_of(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props;
  void* p = NULL;
  if (gEffect->getPropertySet(effect, &props) != kOfxStatOK) return NULL;
  gProp->propGetPointer(props, kOfxPropInstanceData, 0, &p);
  return (InstanceData*)p;
}

static OfxStatus create_instance(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props;
  InstanceData* d = (InstanceData*)calloc(1, sizeof *d);
  if (!d) return kOfxStatErrMemory;
  gEffect->clipGetHandle(effect, kOfxImageEffectSimpleSourceClipName, &d->source, NULL);
  gEffect->clipGetHandle(effect, kOfxImageEffectOutputClipName, &d->output, NULL);
  gEffect->getPropertySet(effect, &props);
  gProp->propSetPointer(props, kOfxPropInstanceData, 0, d);
  return kOfxStatOK;
}

static OfxStatus destroy_instance(OfxImageEffectHandle effect) {
  free(data_of(effect));
  return kOfxStatOK;
}

/* Whether the clip's planes present hold `plane`. */
static int has_plane(OfxImageClipHandle clip, const char* plane) {
  OfxPropertySetHandle props;
  int n = 0, i;
  if (gEffect->clipGetPropertySet(clip, &props) != kOfxStatOK) return 0;
  if (gProp->propGetDimension(props, kFnOfxImageEffectPropComponentsPresent, &n) != kOfxStatOK) return 0;
  for (i = 0; i < n; ++i) {
    char* v = NULL;
    if (gProp->propGetString(props, kFnOfxImageEffectPropComponentsPresent, i, &v) == kOfxStatOK && v &&
        strcmp(v, plane) == 0)
      return 1;
  }
  return 0;
}

static OfxStatus clip_components(OfxImageEffectHandle effect, OfxPropertySetHandle out_args) {
  InstanceData* d = data_of(effect);
  char name[256];
  if (!d) return kOfxStatErrBadHandle;
  snprintf(name, sizeof name, "%s%s", kFnOfxImageEffectActionGetClipComponentsPropString,
           kOfxImageEffectOutputClipName);
  gProp->propSetString(out_args, name, 0, kFnOfxImagePlaneColour);
  gProp->propSetString(out_args, name, 1, kHalf);
  gProp->propSetString(out_args, name, 2, kLines);
  gProp->propSetString(out_args, name, 3, kCount);
  snprintf(name, sizeof name, "%s%s", kFnOfxImageEffectActionGetClipComponentsPropString,
           kOfxImageEffectSimpleSourceClipName);
  gProp->propSetString(out_args, name, 0, kFnOfxImagePlaneColour);
  if (has_plane(d->source, kSourceLines)) gProp->propSetString(out_args, name, 1, kSourceLines);
  return kOfxStatOK;
}

static OfxStatus get_plane(OfxImageClipHandle clip, double time, const char* plane, Img* img) {
  OfxStatus st;
  char* comps = NULL;
  memset(img, 0, sizeof *img);
  st = gPlanes->clipGetImagePlane(clip, time, 0, plane, NULL, &img->handle);
  if (st != kOfxStatOK) return st;
  gProp->propGetPointer(img->handle, kOfxImagePropData, 0, (void**)&img->data);
  gProp->propGetIntN(img->handle, kOfxImagePropBounds, 4, img->bounds);
  gProp->propGetInt(img->handle, kOfxImagePropRowBytes, 0, &img->row_bytes);
  gProp->propGetString(img->handle, kOfxImageEffectPropComponents, 0, &comps);
  img->nc = 4;
  if (comps && strcmp(comps, kOfxImageComponentAlpha) == 0) img->nc = 1;
  else if (comps && strstr(comps, "NatronOfxImageComponentsPlaneName_") == comps) {
    const char* p = comps;
    img->nc = 0;
    while ((p = strstr(p, "_Channel_")) != NULL) {
      ++img->nc;
      ++p;
    }
  }
  return kOfxStatOK;
}

static void release(Img* img) {
  if (img->handle) gEffect->clipReleaseImage(img->handle);
  img->handle = NULL;
}

static float* px(const Img* img, int x, int y) {
  if (!img->handle || x < img->bounds[0] || x >= img->bounds[2] || y < img->bounds[1] || y >= img->bounds[3])
    return NULL;
  return (float*)((char*)img->data + (ptrdiff_t)(y - img->bounds[1]) * img->row_bytes) +
         (ptrdiff_t)(x - img->bounds[0]) * img->nc;
}

static OfxStatus render(OfxImageEffectHandle effect, OfxPropertySetHandle in_args) {
  InstanceData* d = data_of(effect);
  double time = 0;
  int window[4], n = 0, i, x, y, c;
  Img src, lines, secret;
  OfxStatus secret_status;
  if (!d) return kOfxStatErrBadHandle;
  ++d->renders;
  gProp->propGetDouble(in_args, kOfxPropTime, 0, &time);
  gProp->propGetIntN(in_args, kOfxImageEffectPropRenderWindow, 4, window);
  if (gProp->propGetDimension(in_args, kFnOfxImageEffectPropRenderPlanes, &n) != kOfxStatOK) n = 0;

  if (get_plane(d->source, time, kFnOfxImagePlaneColour, &src) != kOfxStatOK) src.handle = NULL;
  if (get_plane(d->source, time, kSourceLines, &lines) != kOfxStatOK || lines.nc != 1) release(&lines);
  secret_status = get_plane(d->source, time, kSecret, &secret);
  release(&secret);

  for (i = 0; i < (n > 0 ? n : 1); ++i) {
    char* plane = NULL;
    Img out;
    if (n > 0) gProp->propGetString(in_args, kFnOfxImageEffectPropRenderPlanes, i, &plane);
    if (!plane) plane = (char*)kFnOfxImagePlaneColour;
    if (get_plane(d->output, time, plane, &out) != kOfxStatOK) {
      release(&src);
      release(&lines);
      return kOfxStatFailed;
    }
    for (y = window[1]; y < window[3]; ++y)
      for (x = window[0]; x < window[2]; ++x) {
        float* o = px(&out, x, y);
        const float* s = px(&src, x, y);
        const float* l = px(&lines, x, y);
        if (!o) continue;
        if (strcmp(plane, kCount) == 0) {
          o[0] = (float)d->renders;
          o[1] = (float)secret_status;
        } else if (strcmp(plane, kLines) == 0) {
          o[0] = l ? l[0] : 0.0f;
        } else {
          const float k = strcmp(plane, kHalf) == 0 ? 0.5f : 1.0f;
          for (c = 0; c < 4; ++c) o[c] = s ? s[c] * k : 0.0f;
        }
      }
    release(&out);
  }
  release(&src);
  release(&lines);
  return kOfxStatOK;
}

static OfxStatus main_entry(const char* action, const void* handle, OfxPropertySetHandle in_args,
                            OfxPropertySetHandle out_args) {
  OfxImageEffectHandle effect = (OfxImageEffectHandle)handle;
  if (!action) return kOfxStatErrValue;
  if (strcmp(action, kOfxActionLoad) == 0) return on_load();
  if (strcmp(action, kOfxActionUnload) == 0) return kOfxStatOK;
  if (strcmp(action, kOfxActionDescribe) == 0) return describe(effect);
  if (strcmp(action, kOfxImageEffectActionDescribeInContext) == 0) return describe_in_context(effect);
  if (strcmp(action, kOfxActionCreateInstance) == 0) return create_instance(effect);
  if (strcmp(action, kOfxActionDestroyInstance) == 0) return destroy_instance(effect);
  if (strcmp(action, kFnOfxImageEffectActionGetClipComponents) == 0) return clip_components(effect, out_args);
  if (strcmp(action, kOfxImageEffectActionRender) == 0) return render(effect, in_args);
  return kOfxStatReplyDefault;
}

static OfxPlugin gPlugin = {
    kOfxImageEffectPluginApi, kOfxImageEffectPluginApiVersion, kPluginId, 1, 0, set_host, main_entry,
};

CPLANES_EXPORT int OfxGetNumberOfPlugins(void) { return 1; }

CPLANES_EXPORT OfxPlugin* OfxGetPlugin(int nth) { return nth == 0 ? &gPlugin : NULL; }
