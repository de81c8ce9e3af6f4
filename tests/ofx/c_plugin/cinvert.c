/* SPDX-License-Identifier: Apache-2.0 */
/* CInvert: a third-party-style OpenFX plugin in plain C99, written only
 * against the OpenFX C API (the ABI declarations in ofx_support/abi), used to
 * test celfx's OFX host as any outside plugin would exercise it.
 *
 *   out.rgb = lerp(src.rgb, (1 - src.rgb) * tint, mix * mask)
 *   out.a   = mode RGBA ? lerp(src.a, 1 - src.a, mix * mask) : src.a
 * where src is sampled `shift` pixels to the left (so the RoD moves right by
 * `shift` and the RoI left by `shift`). Mode "Unsupported" is refused: the
 * render posts an error message and fails.
 *
 * Contexts Filter and General (General adds an optional Alpha "Mask").
 * Renders rows on the host's threads when the multi-thread suite exists,
 * serially otherwise, and polls abort every few rows. */
#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "celfx_ofx/ofx.h"

#define CINVERT_EXPORT __attribute__((visibility("default")))

static const char kPluginId[] = "org.celfx.test.CInvert";
static const char kMix[] = "mix";
static const char kMode[] = "mode";
static const char kShift[] = "shift";
static const char kTint[] = "tint";
static const char kClamp[] = "clampOutput";
static const char kReset[] = "reset";
static const char kAnalyse[] = "analyse";
static const char kAdvanced[] = "advanced";
static const char kPage[] = "Controls";
static const char kMaskClip[] = "Mask";

enum { kModeRGB = 0, kModeRGBA = 1, kModeUnsupported = 2 };

static OfxHost* gHost = NULL;
static const OfxPropertySuiteV1* gProp = NULL;
static const OfxImageEffectSuiteV1* gEffect = NULL;
static const OfxParameterSuiteV1* gParam = NULL;
static const OfxMultiThreadSuiteV1* gThread = NULL;
static const OfxMessageSuiteV1* gMessage = NULL;
static const OfxMessageSuiteV2* gMessage2 = NULL;
static const OfxProgressSuiteV1* gProgress = NULL;
static const OfxTimeLineSuiteV1* gTimeline = NULL;
static const OfxMemorySuiteV1* gMemory = NULL;

typedef struct InstanceData {
  OfxImageClipHandle source, mask, output;
  OfxParamHandle mix, mode, shift, tint, clamp;
} InstanceData;

static void set_host(OfxHost* host) { gHost = host; }

static OfxStatus on_load(void) {
  if (!gHost) return kOfxStatErrMissingHostFeature;
  gProp = (const OfxPropertySuiteV1*)gHost->fetchSuite(gHost->host, kOfxPropertySuite, 1);
  gEffect = (const OfxImageEffectSuiteV1*)gHost->fetchSuite(gHost->host, kOfxImageEffectSuite, 1);
  gParam = (const OfxParameterSuiteV1*)gHost->fetchSuite(gHost->host, kOfxParameterSuite, 1);
  if (!gProp || !gEffect || !gParam) return kOfxStatErrMissingHostFeature;
  /* Optional suites: work without them. Message v2 starts like v1. */
  gThread = (const OfxMultiThreadSuiteV1*)gHost->fetchSuite(gHost->host, kOfxMultiThreadSuite, 1);
  gMessage2 = (const OfxMessageSuiteV2*)gHost->fetchSuite(gHost->host, kOfxMessageSuite, 2);
  gMessage = (const OfxMessageSuiteV1*)gHost->fetchSuite(gHost->host, kOfxMessageSuite, 1);
  gProgress = (const OfxProgressSuiteV1*)gHost->fetchSuite(gHost->host, kOfxProgressSuite, 1);
  gTimeline = (const OfxTimeLineSuiteV1*)gHost->fetchSuite(gHost->host, kOfxTimeLineSuite, 1);
  gMemory = (const OfxMemorySuiteV1*)gHost->fetchSuite(gHost->host, kOfxMemorySuite, 1);
  return kOfxStatOK;
}

static void post_error(OfxImageEffectHandle effect, const char* text) {
  if (gMessage) gMessage->message(effect, kOfxMessageError, "", "%s: %s", kPluginId, text);
}

static OfxStatus describe(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props;
  OfxStatus st = gEffect->getPropertySet(effect, &props);
  if (st != kOfxStatOK) return st;
  gProp->propSetString(props, kOfxPropLabel, 0, "CInvert");
  gProp->propSetString(props, kOfxImageEffectPluginPropGrouping, 0, "celfx/test");
  gProp->propSetString(props, kOfxPropPluginDescription, 0, "Inverts colours, with a mix (C test plugin)");
  gProp->propSetString(props, kOfxImageEffectPropSupportedContexts, 0, kOfxImageEffectContextFilter);
  gProp->propSetString(props, kOfxImageEffectPropSupportedContexts, 1, kOfxImageEffectContextGeneral);
  gProp->propSetString(props, kOfxImageEffectPropSupportedPixelDepths, 0, kOfxBitDepthFloat);
  gProp->propSetInt(props, kOfxImageEffectPropSupportsTiles, 0, 1);
  gProp->propSetInt(props, kOfxImageEffectPropSupportsMultiResolution, 0, 1);
  gProp->propSetInt(props, kOfxImageEffectPropTemporalClipAccess, 0, 0);
  gProp->propSetInt(props, kOfxImageEffectPluginPropHostFrameThreading, 0, 0);
  gProp->propSetString(props, kOfxImageEffectPluginRenderThreadSafety, 0, kOfxImageEffectRenderFullySafe);
  return kOfxStatOK;
}

static OfxPropertySetHandle define_param(OfxParamSetHandle params, const char* type, const char* name,
                                         const char* label, const char* hint, const char* parent) {
  OfxPropertySetHandle p = NULL;
  if (gParam->paramDefine(params, type, name, &p) != kOfxStatOK) return NULL;
  gProp->propSetString(p, kOfxPropLabel, 0, label);
  if (hint) gProp->propSetString(p, kOfxParamPropHint, 0, hint);
  if (parent) gProp->propSetString(p, kOfxParamPropParent, 0, parent);
  return p;
}

static OfxStatus describe_in_context(OfxImageEffectHandle effect, OfxPropertySetHandle in_args) {
  char* context = NULL;
  OfxPropertySetHandle clip, p;
  OfxParamSetHandle params;
  int general;
  if (gProp->propGetString(in_args, kOfxImageEffectPropContext, 0, &context) != kOfxStatOK) return kOfxStatFailed;
  general = strcmp(context, kOfxImageEffectContextGeneral) == 0;

  /* The primary input first: hosts treat clip 0 as the main input. */
  gEffect->clipDefine(effect, kOfxImageEffectSimpleSourceClipName, &clip);
  gProp->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0, kOfxImageComponentRGBA);
  gProp->propSetString(clip, kOfxImageEffectPropSupportedComponents, 1, kOfxImageComponentAlpha);
  gProp->propSetInt(clip, kOfxImageEffectPropSupportsTiles, 0, 1);
  if (general) {
    gEffect->clipDefine(effect, kMaskClip, &clip);
    gProp->propSetString(clip, kOfxPropLabel, 0, "Mask");
    gProp->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0, kOfxImageComponentAlpha);
    gProp->propSetInt(clip, kOfxImageClipPropOptional, 0, 1);
    gProp->propSetInt(clip, kOfxImageClipPropIsMask, 0, 1);
  }
  gEffect->clipDefine(effect, kOfxImageEffectOutputClipName, &clip);
  gProp->propSetString(clip, kOfxImageEffectPropSupportedComponents, 0, kOfxImageComponentRGBA);
  gProp->propSetString(clip, kOfxImageEffectPropSupportedComponents, 1, kOfxImageComponentAlpha);

  gEffect->getParamSet(effect, &params);
  p = define_param(params, kOfxParamTypeDouble, kMix, "Mix", "0 keeps the input, 1 inverts fully", NULL);
  if (!p) return kOfxStatFailed;
  gProp->propSetDouble(p, kOfxParamPropDefault, 0, 1.0);
  gProp->propSetDouble(p, kOfxParamPropMin, 0, 0.0);
  gProp->propSetDouble(p, kOfxParamPropMax, 0, 1.0);
  gProp->propSetDouble(p, kOfxParamPropDisplayMin, 0, 0.0);
  gProp->propSetDouble(p, kOfxParamPropDisplayMax, 0, 1.0);
  gProp->propSetInt(p, kOfxParamPropAnimates, 0, 1);

  p = define_param(params, kOfxParamTypeChoice, kMode, "Mode", "Which channels to invert", NULL);
  if (!p) return kOfxStatFailed;
  gProp->propSetString(p, kOfxParamPropChoiceOption, 0, "RGB");
  gProp->propSetString(p, kOfxParamPropChoiceOption, 1, "RGBA");
  gProp->propSetString(p, kOfxParamPropChoiceOption, 2, "Unsupported");
  gProp->propSetInt(p, kOfxParamPropDefault, 0, kModeRGB);

  p = define_param(params, kOfxParamTypeRGB, kTint, "Tint", "Multiplies the inverted colour", NULL);
  if (!p) return kOfxStatFailed;
  gProp->propSetDouble(p, kOfxParamPropDefault, 0, 1.0);
  gProp->propSetDouble(p, kOfxParamPropDefault, 1, 1.0);
  gProp->propSetDouble(p, kOfxParamPropDefault, 2, 1.0);

  p = define_param(params, kOfxParamTypeGroup, kAdvanced, "Advanced", NULL, NULL);
  if (!p) return kOfxStatFailed;

  p = define_param(params, kOfxParamTypeInteger, kShift, "Shift", "Moves the image right by this many pixels",
                   kAdvanced);
  if (!p) return kOfxStatFailed;
  gProp->propSetInt(p, kOfxParamPropDefault, 0, 0);
  gProp->propSetInt(p, kOfxParamPropMin, 0, -1000);
  gProp->propSetInt(p, kOfxParamPropMax, 0, 1000);
  gProp->propSetInt(p, kOfxParamPropDisplayMin, 0, -100);
  gProp->propSetInt(p, kOfxParamPropDisplayMax, 0, 100);

  p = define_param(params, kOfxParamTypeBoolean, kClamp, "Clamp", "Clamps the result to [0, 1]", kAdvanced);
  if (!p) return kOfxStatFailed;
  gProp->propSetInt(p, kOfxParamPropDefault, 0, 0);

  p = define_param(params, kOfxParamTypePushButton, kReset, "Reset mix", "Sets the mix back to 1", NULL);
  if (!p) return kOfxStatFailed;

  p = define_param(params, kOfxParamTypePushButton, kAnalyse, "Analyse", "Reports on the clip (log message)",
                   NULL);
  if (!p) return kOfxStatFailed;

  p = define_param(params, kOfxParamTypePage, kPage, "Controls", NULL, NULL);
  if (!p) return kOfxStatFailed;
  gProp->propSetString(p, kOfxParamPropPageChild, 0, kMix);
  gProp->propSetString(p, kOfxParamPropPageChild, 1, kMode);
  gProp->propSetString(p, kOfxParamPropPageChild, 2, kTint);
  gProp->propSetString(p, kOfxParamPropPageChild, 3, kAdvanced);
  gProp->propSetString(p, kOfxParamPropPageChild, 4, kReset);
  gProp->propSetString(p, kOfxParamPropPageChild, 5, kAnalyse);
  return kOfxStatOK;
}

static InstanceData* instance_data(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props;
  void* data = NULL;
  if (gEffect->getPropertySet(effect, &props) != kOfxStatOK) return NULL;
  if (gProp->propGetPointer(props, kOfxPropInstanceData, 0, &data) != kOfxStatOK) return NULL;
  return (InstanceData*)data;
}

static OfxStatus create_instance(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props;
  OfxParamSetHandle params;
  InstanceData* d = (InstanceData*)calloc(1, sizeof *d);
  if (!d) return kOfxStatErrMemory;
  gEffect->clipGetHandle(effect, kOfxImageEffectSimpleSourceClipName, &d->source, NULL);
  gEffect->clipGetHandle(effect, kOfxImageEffectOutputClipName, &d->output, NULL);
  if (gEffect->clipGetHandle(effect, kMaskClip, &d->mask, NULL) != kOfxStatOK) d->mask = NULL;
  gEffect->getParamSet(effect, &params);
  gParam->paramGetHandle(params, kMix, &d->mix, NULL);
  gParam->paramGetHandle(params, kMode, &d->mode, NULL);
  gParam->paramGetHandle(params, kShift, &d->shift, NULL);
  gParam->paramGetHandle(params, kTint, &d->tint, NULL);
  gParam->paramGetHandle(params, kClamp, &d->clamp, NULL);
  if (!d->source || !d->output || !d->mix || !d->mode || !d->shift || !d->tint || !d->clamp) {
    free(d);
    post_error(effect, "missing clip or parameter handles");
    return kOfxStatFailed;
  }
  gEffect->getPropertySet(effect, &props);
  gProp->propSetPointer(props, kOfxPropInstanceData, 0, d);
  return kOfxStatOK;
}

static OfxStatus destroy_instance(OfxImageEffectHandle effect) {
  OfxPropertySetHandle props;
  free(instance_data(effect));
  gEffect->getPropertySet(effect, &props);
  gProp->propSetPointer(props, kOfxPropInstanceData, 0, NULL);
  return kOfxStatOK;
}

static int shift_at(const InstanceData* d, OfxTime time) {
  int shift = 0;
  gParam->paramGetValueAtTime(d->shift, time, &shift);
  return shift;
}

static OfxStatus region_of_definition(OfxImageEffectHandle effect, OfxPropertySetHandle in_args,
                                      OfxPropertySetHandle out_args) {
  InstanceData* d = instance_data(effect);
  OfxTime time = 0;
  OfxRectD rod;
  double v[4];
  int shift;
  if (!d) return kOfxStatErrBadHandle;
  gProp->propGetDouble(in_args, kOfxPropTime, 0, &time);
  if (gEffect->clipGetRegionOfDefinition(d->source, time, &rod) != kOfxStatOK) return kOfxStatFailed;
  shift = shift_at(d, time);
  v[0] = rod.x1 + shift;
  v[1] = rod.y1;
  v[2] = rod.x2 + shift;
  v[3] = rod.y2;
  gProp->propSetDoubleN(out_args, kOfxImageEffectPropRegionOfDefinition, 4, v);
  return kOfxStatOK;
}

static OfxStatus regions_of_interest(OfxImageEffectHandle effect, OfxPropertySetHandle in_args,
                                     OfxPropertySetHandle out_args) {
  InstanceData* d = instance_data(effect);
  OfxTime time = 0;
  double roi[4], src[4];
  int shift;
  if (!d) return kOfxStatErrBadHandle;
  gProp->propGetDouble(in_args, kOfxPropTime, 0, &time);
  gProp->propGetDoubleN(in_args, kOfxImageEffectPropRegionOfInterest, 4, roi);
  shift = shift_at(d, time);
  src[0] = roi[0] - shift;
  src[1] = roi[1];
  src[2] = roi[2] - shift;
  src[3] = roi[3];
  gProp->propSetDoubleN(out_args, "OfxImageClipPropRoI_Source", 4, src);
  if (d->mask) gProp->propSetDoubleN(out_args, "OfxImageClipPropRoI_Mask", 4, roi);
  return kOfxStatOK;
}

static OfxStatus is_identity(OfxImageEffectHandle effect, OfxPropertySetHandle in_args,
                             OfxPropertySetHandle out_args) {
  InstanceData* d = instance_data(effect);
  OfxTime time = 0;
  double mix = 1;
  if (!d) return kOfxStatErrBadHandle;
  gProp->propGetDouble(in_args, kOfxPropTime, 0, &time);
  gParam->paramGetValueAtTime(d->mix, time, &mix);
  if (mix == 0.0 && shift_at(d, time) == 0) {
    gProp->propSetString(out_args, kOfxPropName, 0, kOfxImageEffectSimpleSourceClipName);
    gProp->propSetDouble(out_args, kOfxPropTime, 0, time);
    return kOfxStatOK;
  }
  return kOfxStatReplyDefault;
}

/* The "analyse" button: what an analysis pass uses besides images, each
 * suite only if the host has it. */
static OfxStatus analyse(OfxImageEffectHandle effect) {
  double now = 0, first = 0, last = 0;
  void* scratch = NULL;
  OfxImageMemoryHandle mem = NULL;
  if (gProgress) {
    gProgress->progressStart(effect, "Analysing");
    gProgress->progressUpdate(effect, 0.5);
    gProgress->progressEnd(effect);
  }
  if (gTimeline) {
    gTimeline->getTime(effect, &now);
    gTimeline->getTimeBounds(effect, &first, &last);
  }
  if (gMemory && gMemory->memoryAlloc(effect, 1024, &scratch) == kOfxStatOK) {
    memset(scratch, 0, 1024);
    gMemory->memoryFree(scratch);
  }
  if (gEffect->imageMemoryAlloc(effect, 4096, &mem) == kOfxStatOK) {
    void* data = NULL;
    if (gEffect->imageMemoryLock(mem, &data) == kOfxStatOK) {
      memset(data, 0, 4096);
      gEffect->imageMemoryUnlock(mem);
    }
    gEffect->imageMemoryFree(mem);
  }
  if (gMessage) {
    gMessage->message(effect, kOfxMessageLog, "cinvert.analyse", "analysed at time %g of %g..%g", now, first, last);
  }
  if (gMessage2) gMessage2->setPersistentMessage(effect, kOfxMessageWarning, "", "analysis is stale after edits");
  return kOfxStatOK;
}

static OfxStatus instance_changed(OfxImageEffectHandle effect, OfxPropertySetHandle in_args) {
  char* type = NULL;
  char* name = NULL;
  InstanceData* d = instance_data(effect);
  if (!d) return kOfxStatErrBadHandle;
  gProp->propGetString(in_args, kOfxPropType, 0, &type);
  gProp->propGetString(in_args, kOfxPropName, 0, &name);
  if (type && name && strcmp(type, kOfxTypeParameter) == 0 && strcmp(name, kReset) == 0) {
    return gParam->paramSetValue(d->mix, 1.0);
  }
  if (type && name && strcmp(type, kOfxTypeParameter) == 0 && strcmp(name, kAnalyse) == 0) return analyse(effect);
  return kOfxStatOK;
}

/* --- render ------------------------------------------------------------- */

typedef struct Image {
  OfxPropertySetHandle handle;
  char* data;
  int bounds[4];
  int row_bytes;
  int nc;
} Image;

static OfxStatus fetch_image(OfxImageEffectHandle effect, OfxImageClipHandle clip, OfxTime time, Image* img) {
  char* comps = NULL;
  char* depth = NULL;
  void* data = NULL;
  OfxStatus st;
  memset(img, 0, sizeof *img);
  st = gEffect->clipGetImage(clip, time, NULL, &img->handle);
  if (st != kOfxStatOK) return st;
  gProp->propGetPointer(img->handle, kOfxImagePropData, 0, &data);
  gProp->propGetIntN(img->handle, kOfxImagePropBounds, 4, img->bounds);
  gProp->propGetInt(img->handle, kOfxImagePropRowBytes, 0, &img->row_bytes);
  gProp->propGetString(img->handle, kOfxImageEffectPropComponents, 0, &comps);
  gProp->propGetString(img->handle, kOfxImageEffectPropPixelDepth, 0, &depth);
  img->data = (char*)data;
  img->nc = comps && strcmp(comps, kOfxImageComponentAlpha) == 0 ? 1 : 4;
  if (!img->data || !depth || strcmp(depth, kOfxBitDepthFloat) != 0) {
    gEffect->clipReleaseImage(img->handle);
    img->handle = NULL;
    post_error(effect, "the host gave an image that is not float or has no data");
    return kOfxStatErrImageFormat;
  }
  return kOfxStatOK;
}

static void release_image(Image* img) {
  if (img->handle) gEffect->clipReleaseImage(img->handle);
  img->handle = NULL;
}

/* Pixel (x, y) of img, or NULL outside its bounds. Rows are rowBytes apart
 * (possibly negative), starting at (bounds.x1, bounds.y1). */
static const float* pixel(const Image* img, int x, int y) {
  if (!img->handle || x < img->bounds[0] || x >= img->bounds[2] || y < img->bounds[1] || y >= img->bounds[3])
    return NULL;
  return (const float*)(img->data + (ptrdiff_t)(y - img->bounds[1]) * img->row_bytes) +
         (ptrdiff_t)(x - img->bounds[0]) * img->nc;
}

typedef struct Job {
  OfxImageEffectHandle effect;
  Image src, mask, out;
  int window[4];
  double mix, tint[3];
  int mode, shift, clamp;
} Job;

static float clamp01(float v) { return v < 0.0f ? 0.0f : (v > 1.0f ? 1.0f : v); }

static void render_rows(const Job* j, int y0, int y1) {
  int x, y, c;
  for (y = y0; y < y1; ++y) {
    if (((y - y0) & 7) == 0 && gEffect->abort(j->effect)) return;
    for (x = j->window[0]; x < j->window[2]; ++x) {
      float in[4] = {0, 0, 0, 0};
      float* o = (float*)pixel(&j->out, x, y);
      const float* s = pixel(&j->src, x - j->shift, y);
      float m = (float)j->mix;
      if (!o) continue;
      if (s) {
        if (j->src.nc == 4) {
          for (c = 0; c < 4; ++c) in[c] = s[c];
        } else {
          in[3] = s[0];
        }
      }
      if (j->mask.handle) {
        const float* mk = pixel(&j->mask, x, y);
        m *= mk ? mk[0] : 0.0f;
      }
      if (j->out.nc == 4) {
        for (c = 0; c < 3; ++c) {
          const float inv = (1.0f - in[c]) * (float)j->tint[c];
          o[c] = in[c] + m * (inv - in[c]);
        }
        o[3] = j->mode == kModeRGBA ? in[3] + m * ((1.0f - in[3]) - in[3]) : in[3];
        if (j->clamp)
          for (c = 0; c < 4; ++c) o[c] = clamp01(o[c]);
      } else {
        o[0] = j->mode == kModeRGBA ? in[3] + m * ((1.0f - in[3]) - in[3]) : in[3];
        if (j->clamp) o[0] = clamp01(o[0]);
      }
    }
  }
}

static void render_thread(unsigned int index, unsigned int count, void* arg) {
  const Job* j = (const Job*)arg;
  const int h = j->window[3] - j->window[1];
  const int y0 = j->window[1] + (int)((long long)h * index / count);
  const int y1 = j->window[1] + (int)((long long)h * (index + 1) / count);
  render_rows(j, y0, y1);
}

static OfxStatus render(OfxImageEffectHandle effect, OfxPropertySetHandle in_args) {
  InstanceData* d = instance_data(effect);
  OfxTime time = 0;
  double scale[2] = {1, 1};
  int shift = 0, rows;
  unsigned int ncpu = 1;
  Job job;
  OfxStatus st;
  if (!d) return kOfxStatErrBadHandle;
  memset(&job, 0, sizeof job);
  job.effect = effect;
  gProp->propGetDouble(in_args, kOfxPropTime, 0, &time);
  gProp->propGetIntN(in_args, kOfxImageEffectPropRenderWindow, 4, job.window);
  gProp->propGetDoubleN(in_args, kOfxImageEffectPropRenderScale, 2, scale);
  gParam->paramGetValueAtTime(d->mix, time, &job.mix);
  gParam->paramGetValueAtTime(d->mode, time, &job.mode);
  gParam->paramGetValueAtTime(d->shift, time, &shift);
  gParam->paramGetValueAtTime(d->tint, time, &job.tint[0], &job.tint[1], &job.tint[2]);
  gParam->paramGetValueAtTime(d->clamp, time, &job.clamp);
  job.shift = (int)floor(shift * scale[0] + 0.5);
  if (job.mode == kModeUnsupported) {
    post_error(effect, "mode 'Unsupported' is not supported; choose RGB or RGBA");
    return kOfxStatFailed;
  }

  st = fetch_image(effect, d->output, time, &job.out);
  if (st != kOfxStatOK) return st;
  if (job.window[0] < job.out.bounds[0] || job.window[1] < job.out.bounds[1] || job.window[2] > job.out.bounds[2] ||
      job.window[3] > job.out.bounds[3]) {
    post_error(effect, "the render window is not inside the output image");
    release_image(&job.out);
    return kOfxStatFailed;
  }
  /* No source image there: render as if it were transparent black. */
  st = fetch_image(effect, d->source, time, &job.src);
  if (st != kOfxStatOK && st != kOfxStatFailed) {
    release_image(&job.out);
    return st;
  }
  if (d->mask) {
    int connected = 0;
    OfxPropertySetHandle mprops;
    gEffect->clipGetPropertySet(d->mask, &mprops);
    gProp->propGetInt(mprops, kOfxImageClipPropConnected, 0, &connected);
    if (connected && fetch_image(effect, d->mask, time, &job.mask) != kOfxStatOK) job.mask.handle = NULL;
  }

  rows = job.window[3] - job.window[1];
  if (gThread && gThread->multiThreadNumCPUs(&ncpu) == kOfxStatOK && ncpu > 1 && rows > 1) {
    if (ncpu > (unsigned)rows) ncpu = (unsigned)rows;
    st = gThread->multiThread(render_thread, ncpu, &job);
    if (st != kOfxStatOK) render_rows(&job, job.window[1], job.window[3]);
  } else {
    render_rows(&job, job.window[1], job.window[3]);
  }
  release_image(&job.mask);
  release_image(&job.src);
  release_image(&job.out);
  return gEffect->abort(effect) ? kOfxStatFailed : kOfxStatOK;
}

static OfxStatus main_entry(const char* action, const void* handle, OfxPropertySetHandle in_args,
                            OfxPropertySetHandle out_args) {
  OfxImageEffectHandle effect = (OfxImageEffectHandle)handle;
  if (!action) return kOfxStatErrValue;
  if (strcmp(action, kOfxActionLoad) == 0) return on_load();
  if (strcmp(action, kOfxActionUnload) == 0) return kOfxStatOK;
  if (strcmp(action, kOfxActionDescribe) == 0) return describe(effect);
  if (strcmp(action, kOfxImageEffectActionDescribeInContext) == 0) return describe_in_context(effect, in_args);
  if (strcmp(action, kOfxActionCreateInstance) == 0) return create_instance(effect);
  if (strcmp(action, kOfxActionDestroyInstance) == 0) return destroy_instance(effect);
  if (strcmp(action, kOfxImageEffectActionGetRegionOfDefinition) == 0)
    return region_of_definition(effect, in_args, out_args);
  if (strcmp(action, kOfxImageEffectActionGetRegionsOfInterest) == 0)
    return regions_of_interest(effect, in_args, out_args);
  if (strcmp(action, kOfxImageEffectActionIsIdentity) == 0) return is_identity(effect, in_args, out_args);
  if (strcmp(action, kOfxActionInstanceChanged) == 0) return instance_changed(effect, in_args);
  if (strcmp(action, kOfxImageEffectActionRender) == 0) return render(effect, in_args);
  return kOfxStatReplyDefault;
}

static OfxPlugin gPlugin = {
    kOfxImageEffectPluginApi, kOfxImageEffectPluginApiVersion, kPluginId, 1, 2, set_host, main_entry,
};

CINVERT_EXPORT int OfxGetNumberOfPlugins(void) { return 1; }

CINVERT_EXPORT OfxPlugin* OfxGetPlugin(int nth) { return nth == 0 ? &gPlugin : NULL; }
