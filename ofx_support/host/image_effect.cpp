// SPDX-License-Identifier: Apache-2.0
// Image effect suite v1: effect and clip handles, clipGetImage /
// clipReleaseImage, clipGetRegionOfDefinition, abort.
//
// clipGetImage on an input clip fetches the frame from the clip's
// ClipSource (no frame → kOfxStatFailed), resamples it to the render scale
// (box filter), converts it to the clip's components (RGBA or Alpha float)
// and hands over bounds = (the region asked, else the plugin's RoI for this
// render, else the RoD) ∩ the RoD, laid out as Instance::set_image_layout
// says; padding bytes are filled with NaNs so a plugin reading them shows.
// On Output it hands the render's output buffer, only during a render and
// only at the render time. Images not released by the end of the action are
// freed with a warning.
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "ofx_support/host/internal.h"
#include "ofx_support/planes.h"

namespace celfx::host::detail {

// --- handles -------------------------------------------------------------------

ClipHandle::ClipHandle(EffectHandle* e, std::string n, bool instance, MessageSink* sink)
    : name(std::move(n)), effect(e), is_instance(instance), is_output(name == kOfxImageEffectOutputClipName),
      props(instance ? SetKind::ClipInstance : SetKind::ClipDescriptor,
            std::string(instance ? "clip instance '" : "clip descriptor '") + name + "'", sink) {}

ClipHandle::~ClipHandle() { magic = kMagicDead; }

ClipHandle* ClipHandle::from(OfxImageClipHandle h) {
  return has_magic(h, kMagicClip) ? reinterpret_cast<ClipHandle*>(h) : nullptr;
}

std::shared_ptr<const ClipSource> ClipHandle::source() const {
  std::lock_guard<std::mutex> lock(source_mutex_);
  return source_;
}

void ClipHandle::set_source(std::shared_ptr<const ClipSource> s) {
  std::lock_guard<std::mutex> lock(source_mutex_);
  source_ = std::move(s);
}

EffectHandle::EffectHandle(PluginState* p, InstanceState* inst, std::string ctx, std::string what,
                           MessageSink* sink)
    : plugin(p), instance(inst), context(std::move(ctx)),
      props(inst ? SetKind::EffectInstance : SetKind::EffectDescriptor, what, sink),
      params(this, "parameter set of " + what, sink) {}

EffectHandle::~EffectHandle() { magic = kMagicDead; }

EffectHandle* EffectHandle::from(const void* h) {
  return has_magic(h, kMagicEffect) ? static_cast<EffectHandle*>(const_cast<void*>(h)) : nullptr;
}

ClipHandle* EffectHandle::find_clip(std::string_view n) const {
  for (const auto& c : clips)
    if (c->name == n) return c.get();
  return nullptr;
}

// --- images ----------------------------------------------------------------------

namespace {
std::mutex g_images_mutex;
std::unordered_set<const void*>& live_images() {  // image handles
  static auto* s = new std::unordered_set<const void*>;
  return *s;
}
}  // namespace

ImageHandle::ImageHandle(std::string what, MessageSink* sink) : PropertySet(SetKind::Image, std::move(what), sink) {
  define_image_props(*this);
  set_read_only_to_plugin(true);
  std::lock_guard<std::mutex> lock(g_images_mutex);
  live_images().insert(handle());
}

ImageHandle::~ImageHandle() {
  {
    std::lock_guard<std::mutex> lock(g_images_mutex);
    live_images().erase(handle());
  }
  if (owner) {
    std::lock_guard<std::mutex> lock(owner->mutex);
    owner->images.erase(this);
  }
}

ImageHandle* ImageHandle::from(OfxPropertySetHandle h) {
  std::lock_guard<std::mutex> lock(g_images_mutex);
  if (!live_images().count(h)) return nullptr;
  return static_cast<ImageHandle*>(PropertySet::from(h));
}

namespace {

std::string unique_id(InstanceState* inst, const std::string& clip, double time) {
  std::ostringstream os;
  os << "celfx:" << static_cast<const void*>(inst) << ":" << clip << ":" << time << ":"
     << inst->image_counter.fetch_add(1);
  return os.str();
}

void set_rect(PropertySet& ps, const char* name, const Roi& r) { ps.set_ints(name, {r.x1, r.y1, r.x2, r.y2}); }

void adopt(ActionContext* ctx, ImageHandle* img) {
  if (!ctx) return;
  img->owner = ctx;
  std::lock_guard<std::mutex> lock(ctx->mutex);
  ctx->images.insert(img);
}

OfxStatus output_image(ClipHandle* clip, ActionContext* ctx, double time, OfxPropertySetHandle* out,
                       const char* plane = nullptr) {
  InstanceState* inst = clip->effect->instance;
  if (!ctx || ctx->instance != inst || !ctx->rendering) {
    inst->warn_once("output-outside-render", "plugin asked for the Output image outside a render");
    return kOfxStatFailed;
  }
  if (std::fabs(time - ctx->time) > 1e-6) {
    inst->warn_once("output-other-time", "plugin asked for the Output image at time " + std::to_string(time) +
                                             " while rendering time " + std::to_string(ctx->time));
    return kOfxStatFailed;
  }
  celfx::ImageView o = ctx->output;
  std::string comps = o.nchannels() == 1 ? kOfxImageComponentAlpha : kOfxImageComponentRGBA;
  if (plane && !ofx_planes::is_colour(plane)) {
    const celfx::ImageView* found = nullptr;
    for (const auto& [name, view] : ctx->out_planes)
      if (name == plane) found = &view;
    if (!found) {
      inst->warn_once(std::string("output-plane:") + plane,
                      "plugin asked for Output plane '" + std::string(plane) +
                          "', which this render did not ask for (kOfxImageEffectPropRenderPlanes)");
      return kOfxStatErrValue;
    }
    o = *found;
    comps = plane;
  } else if (!ctx->out_planes.empty()) {
    // render_planes(): the colour plane only when it was asked for.
    const celfx::ImageView* found = nullptr;
    for (const auto& [name, view] : ctx->out_planes)
      if (ofx_planes::is_colour(name)) found = &view;
    if (!found) {
      inst->warn_once("output-plane:colour", "plugin asked for the Output colour plane, which this render did not "
                                             "ask for (kOfxImageEffectPropRenderPlanes)");
      return kOfxStatErrValue;
    }
    o = *found;
  }
  auto* img = new ImageHandle("Output image", inst);
  img->set_pointer(kOfxImagePropData, o.origin());
  set_rect(*img, kOfxImagePropBounds, o.bounds());
  set_rect(*img, kOfxImagePropRegionOfDefinition, ctx->output_rod);
  img->set_int(kOfxImagePropRowBytes, int(o.row_bytes()));
  img->set_string(kOfxImageEffectPropComponents, comps);
  img->set_string(kOfxImageEffectPropPreMultiplication,
                  clip->props.get_string(kOfxImageEffectPropPreMultiplication, 0, kOfxImagePreMultiplied));
  img->set_double(kOfxImagePropPixelAspectRatio, clip->props.get_double(kOfxImagePropPixelAspectRatio, 0, 1.0));
  img->set_doubles(kOfxImageEffectPropRenderScale, {ctx->scale_x, ctx->scale_y});
  img->set_string(kOfxImagePropUniqueIdentifier, unique_id(inst, clip->name, time));
  adopt(ctx, img);
  *out = img->handle();
  return kOfxStatOK;
}

OfxStatus input_image(ClipHandle* clip, ActionContext* ctx, double time, const OfxRectD* region,
                      OfxPropertySetHandle* out, const char* plane = nullptr) {
  InstanceState* inst = clip->effect->instance;
  const bool ours = ctx && ctx->instance == inst;
  auto src = clip->source();
  if (!src) return kOfxStatFailed;  // not connected
  const double sx = ours ? ctx->scale_x : 1.0, sy = ours ? ctx->scale_y : 1.0;
  const bool strict = inst->strict.load();
  if (strict && !(ours && ctx->rendering)) {
    const std::string action = ours ? ctx->action : "no action of this instance";
    const std::string text = "plugin fetched an image of clip '" + clip->name + "' in " + action +
                             "; only the render action may fetch images (Natron answers such a fetch by asking "
                             "for the region of definition again, and recurses until the stack overflows)";
    inst->warn_once("strict-fetch:" + clip->name + ":" + action, text);
    if (ours) {
      std::lock_guard<std::mutex> lock(ctx->mutex);
      if (ctx->violation.empty()) ctx->violation = text;
    }
    return kOfxStatFailed;
  }
  if (ours && ctx->rendering && std::fabs(time - ctx->time) > 1e-6 && !inst->desc->temporal_clip_access &&
      clip->props.get_int(kOfxImageEffectPropTemporalClipAccess) == 0) {
    inst->warn_once("temporal:" + clip->name,
                    "plugin fetched clip '" + clip->name + "' at time " + std::to_string(time) + " while rendering time " +
                        std::to_string(ctx->time) + " without declaring kOfxImageEffectPropTemporalClipAccess");
  }
  std::optional<Frame> f = fetch_frame(*src, time, inst, clip->name);
  if (!f || !f->image || f->image->empty()) return kOfxStatFailed;
  // A plane other than colour: the frame's plane of that name, as it is.
  std::shared_ptr<const celfx::Image> pixels = f->image;
  std::string plane_comps;
  if (plane && !ofx_planes::is_colour(plane)) {
    const auto want_plane = ofx_planes::decode_plane(plane);
    if (!want_plane) {
      inst->warn_once(std::string("bad-plane:") + plane, "plugin asked clip '" + clip->name + "' for plane '" +
                                                             plane + "', which is not a plane string");
      return kOfxStatErrValue;
    }
    const FramePlane* fp = nullptr;
    for (const FramePlane& p : f->planes)
      if (p.info.name == want_plane->name) fp = &p;
    if (!fp || !fp->image || fp->image->empty()) return kOfxStatFailed;  // no such plane at this time
    if (fp->info.channels.size() != want_plane->channels.size() ||
        int(fp->info.channels.size()) != fp->image->nchannels()) {
      inst->warn_once(std::string("plane-channels:") + clip->name + ":" + plane,
                      "plugin asked clip '" + clip->name + "' for plane '" + want_plane->name + "' with " +
                          std::to_string(want_plane->channels.size()) + " channels; it has " +
                          std::to_string(fp->info.channels.size()));
      return kOfxStatErrValue;
    }
    pixels = fp->image;
    plane_comps = ofx_planes::encode_plane({fp->info.name, fp->info.channels, ""});
  }
  const double par = f->pixel_aspect > 0 ? f->pixel_aspect : 1.0;
  const RectD rod_c = source_rod(*src, time, par).value_or(RectD{});
  const Roi rod = to_pixels(rod_c, sx, sy, par);

  ImageLayout layout;
  {
    std::lock_guard<std::mutex> lock(inst->state_mutex);
    layout = inst->layout;
  }
  Roi want = rod;
  if (region) {
    want = to_pixels(RectD{region->x1, region->y1, region->x2, region->y2}, sx, sy, par);
  } else if (ours) {
    auto it = ctx->rois.find(clip->name);
    if (it != ctx->rois.end()) want = to_pixels(it->second, sx, sy, par);
  }
  if (strict) {
    // Only what the plugin declared for this render: its RoI for the clip
    // (the render window when it declared none). A region beyond it (within
    // the clip's RoD) is a read outside the RoI: no image, and the render
    // fails naming the clip.
    auto it = ctx->rois.find(clip->name);
    const Roi declared = it != ctx->rois.end() ? to_pixels(it->second, sx, sy, par) : ctx->window;
    const Roi asked = roi_intersection(want, rod);
    if (region && !asked.empty() && !declared.contains(asked)) {
      std::ostringstream os;
      os << "plugin asked clip '" << clip->name << "' in " << ctx->action << " for (" << asked.x1 << "," << asked.y1
         << ")-(" << asked.x2 << "," << asked.y2 << "), outside the region of interest it declared for it ("
         << declared.x1 << "," << declared.y1 << ")-(" << declared.x2 << "," << declared.y2
         << "); a tiling host has no pixels there";
      inst->warn_once("strict-roi:" + clip->name, os.str());
      std::lock_guard<std::mutex> lock(ctx->mutex);
      if (ctx->violation.empty()) ctx->violation = os.str();
      return kOfxStatFailed;
    }
    want = roi_intersection(want, declared);
  }
  const Roi bounds = layout.bounds == ImageLayout::Bounds::Whole && !strict
                         ? rod
                         : roi_intersection(want.expanded(strict ? 0 : std::max(0, layout.margin)), rod);
  if (bounds.empty()) return kOfxStatFailed;

  const std::string comps = plane_comps.empty()
                                ? clip->props.get_string(kOfxImageEffectPropComponents, 0, kOfxImageComponentRGBA)
                                : plane_comps;
  const int nc = !plane_comps.empty() ? pixels->nchannels() : comps == kOfxImageComponentAlpha ? 1 : 4;
  const size_t pad = size_t((std::max(0, layout.row_padding) + 3) / 4);  // in floats
  const size_t row_floats = size_t(bounds.width()) * size_t(nc) + pad;
  const size_t total = row_floats * size_t(bounds.height());

  auto* img = new (std::nothrow) ImageHandle("image of clip '" + clip->name + "'", inst);
  if (!img) return kOfxStatErrMemory;
  float* origin = nullptr;
  std::ptrdiff_t row_bytes = 0;
  // At full scale, with the frame's own layout and channel count, the plugin
  // reads the frame's pixels where they are: input images are read-only to
  // plugins (OFX), and a 1080p RGBA copy is ~10 ms a clip a frame. The test
  // layouts (padding, top-down) and strict mode, which must not show pixels
  // outside the declared RoI, keep the copy.
  const bool in_place = sx == 1.0 && sy == 1.0 && !strict && pad == 0 && !layout.top_down &&
                        nc == pixels->nchannels() && pixels->bounds().contains(bounds);
  if (in_place) {
    img->shared = pixels;
    origin = const_cast<float*>(pixels->pixel(bounds.x1, bounds.y1));
    row_bytes = pixels->row_bytes();
  } else {
    img->storage.reset(new (std::nothrow) float[total]);
    if (!img->storage) {
      delete img;
      return kOfxStatErrMemory;
    }
    // Row padding stays NaN, so a plugin that reads it shows.
    if (pad) std::fill(img->storage.get(), img->storage.get() + total, std::numeric_limits<float>::quiet_NaN());
    const std::ptrdiff_t rb = std::ptrdiff_t(row_floats * sizeof(float));
    origin = img->storage.get();
    row_bytes = rb;
    if (layout.top_down) {
      origin += row_floats * size_t(bounds.height() - 1);
      row_bytes = -rb;
    }
    celfx::ImageView view(origin, bounds, nc, row_bytes);
    resample_into(pixels->cview(), sx, sy, view);
  }

  img->set_pointer(kOfxImagePropData, origin);
  set_rect(*img, kOfxImagePropBounds, bounds);
  set_rect(*img, kOfxImagePropRegionOfDefinition, rod);
  img->set_int(kOfxImagePropRowBytes, int(row_bytes));
  img->set_string(kOfxImageEffectPropComponents, comps);
  img->set_string(kOfxImageEffectPropPreMultiplication,
                  nc == 1 || !plane_comps.empty() ? kOfxImageOpaque : (f->premultiplied ? kOfxImagePreMultiplied : kOfxImageUnPreMultiplied));
  img->set_double(kOfxImagePropPixelAspectRatio, par);
  img->set_doubles(kOfxImageEffectPropRenderScale, {sx, sy});
  img->set_string(kOfxImagePropUniqueIdentifier, unique_id(inst, clip->name, time));
  adopt(ours ? ctx : nullptr, img);
  *out = img->handle();
  return kOfxStatOK;
}

// --- the suite ----------------------------------------------------------------------

OfxStatus getPropertySet(OfxImageEffectHandle h, OfxPropertySetHandle* out) {
  EffectHandle* e = EffectHandle::from(h);
  if (!e) return kOfxStatErrBadHandle;
  if (!out) return kOfxStatErrValue;
  *out = e->props.handle();
  return kOfxStatOK;
}

OfxStatus getParamSet(OfxImageEffectHandle h, OfxParamSetHandle* out) {
  EffectHandle* e = EffectHandle::from(h);
  if (!e) return kOfxStatErrBadHandle;
  if (!out) return kOfxStatErrValue;
  *out = e->params.handle();
  return kOfxStatOK;
}

OfxStatus clipDefine(OfxImageEffectHandle h, const char* name, OfxPropertySetHandle* out) {
  EffectHandle* e = EffectHandle::from(h);
  if (!e) return kOfxStatErrBadHandle;
  if (!name || !*name) return kOfxStatErrValue;
  if (e->instance || e->context.empty()) {
    e->plugin->warn_once(std::string("clipDefine:") + name,
                         "plugin defined clip '" + std::string(name) + "' outside DescribeInContext");
    return kOfxStatErrUnsupported;
  }
  ClipHandle* c = e->find_clip(name);
  if (!c) {
    auto clip = std::make_unique<ClipHandle>(e, name, false, e->plugin);
    clip->props.set_what("clip descriptor '" + std::string(name) + "' of " + e->plugin->info.id);
    define_clip_descriptor_props(clip->props, name);
    c = clip.get();
    e->clips.push_back(std::move(clip));
  }
  if (out) *out = c->props.handle();
  return kOfxStatOK;
}

OfxStatus clipGetHandle(OfxImageEffectHandle h, const char* name, OfxImageClipHandle* clip,
                        OfxPropertySetHandle* props) {
  EffectHandle* e = EffectHandle::from(h);
  if (!e) return kOfxStatErrBadHandle;
  if (!name) return kOfxStatErrUnknown;
  ClipHandle* c = e->find_clip(name);
  if (!c) return kOfxStatErrUnknown;
  if (clip) *clip = c->handle();
  if (props) *props = c->props.handle();
  return kOfxStatOK;
}

OfxStatus clipGetPropertySet(OfxImageClipHandle h, OfxPropertySetHandle* out) {
  ClipHandle* c = ClipHandle::from(h);
  if (!c) return kOfxStatErrBadHandle;
  if (!out) return kOfxStatErrValue;
  *out = c->props.handle();
  return kOfxStatOK;
}

OfxStatus clipGetImage(OfxImageClipHandle h, OfxTime time, const OfxRectD* region, OfxPropertySetHandle* out) {
  ClipHandle* clip = ClipHandle::from(h);
  if (!clip || !clip->is_instance || !clip->effect->instance) return kOfxStatErrBadHandle;
  if (!out) return kOfxStatErrValue;
  *out = nullptr;
  if (!std::isfinite(time)) return kOfxStatErrValue;
  ActionContext* ctx = current_context();
  if (clip->is_output) return output_image(clip, ctx, time, out);
  return input_image(clip, ctx, time, region, out);
}

OfxStatus clipReleaseImage(OfxPropertySetHandle h) {
  ImageHandle* img = ImageHandle::from(h);
  if (!img) return kOfxStatErrBadHandle;
  delete img;
  return kOfxStatOK;
}

OfxStatus clipGetRegionOfDefinition(OfxImageClipHandle h, OfxTime time, OfxRectD* bounds) {
  ClipHandle* clip = ClipHandle::from(h);
  if (!clip || !clip->is_instance || !clip->effect->instance) return kOfxStatErrBadHandle;
  if (!bounds) return kOfxStatErrValue;
  InstanceState* inst = clip->effect->instance;
  RectD r;
  if (clip->is_output) {
    ActionContext* ctx = current_context();
    bool inside_rod = false;
    for (ActionContext* c = ctx; c; c = c->previous)
      if (c->instance == inst && c->in_rod) inside_rod = true;
    if (inside_rod) {
      inst->warn_once("output-rod-in-rod",
                      "plugin asked for the Output clip's RoD inside its own GetRegionOfDefinition");
      r = default_rod(*inst, time);
    } else {
      auto rod = instance_rod(*inst, time, 1.0, 1.0);
      r = rod.ok() ? rod.value() : default_rod(*inst, time);
    }
  } else if (auto src = clip->source()) {
    const double par = clip->props.get_double(kOfxImagePropPixelAspectRatio, 0, 1.0);
    r = source_rod(*src, time, par).value_or(RectD{});
  }
  *bounds = OfxRectD{r.x1, r.y1, r.x2, r.y2};
  return kOfxStatOK;
}

int abortFn(OfxImageEffectHandle h) {
  EffectHandle* e = EffectHandle::from(h);
  if (!e || !e->instance) return 0;
  return e->instance->abort.load() ? 1 : 0;
}

// --- the plane suite (FnOfxImageEffectPlaneSuiteV2) ---------------------------------

bool plane_suite_on(ClipHandle* clip) { return clip->effect->instance->multiplane.load(); }

OfxStatus clipGetImagePlane(OfxImageClipHandle h, OfxTime time, int view, const char* plane, const OfxRectD* region,
                            OfxPropertySetHandle* out) {
  ClipHandle* clip = ClipHandle::from(h);
  if (!clip || !clip->is_instance || !clip->effect->instance) return kOfxStatErrBadHandle;
  if (!out) return kOfxStatErrValue;
  *out = nullptr;
  if (!plane_suite_on(clip)) return kOfxStatErrUnsupported;
  if (!std::isfinite(time)) return kOfxStatErrValue;
  InstanceState* inst = clip->effect->instance;
  if (view != 0) {
    inst->warn_once("plane-view", "plugin asked for view " + std::to_string(view) + " (this host has one view, 0)");
    return kOfxStatErrBadIndex;
  }
  if (!plane) plane = kFnOfxImagePlaneColour;
  ActionContext* ctx = current_context();
  if (clip->is_output) return output_image(clip, ctx, time, out, plane);
  if (!ofx_planes::is_colour(plane)) {
    // Strict about what was declared: a plane GetClipComponents did not list
    // for this clip is refused (the plugin never said it needs it).
    bool declared = false, known = false;
    {
      std::lock_guard<std::mutex> lock(inst->state_mutex);
      known = inst->planes_known;
      auto it = inst->declared_planes.find(clip->name);
      if (it != inst->declared_planes.end()) {
        const auto want = ofx_planes::decode_plane(plane);
        for (const std::string& d : it->second) {
          const auto got = ofx_planes::decode_plane(d);
          if (d == plane || (want && got && got->name == want->name)) declared = true;
        }
      }
    }
    if (!known || !declared) {
      inst->warn_once(std::string("undeclared-plane:") + clip->name + ":" + plane,
                      "plugin asked clip '" + clip->name + "' for plane '" + plane +
                          "', which its GetClipComponents did not declare for that clip");
      return kOfxStatErrValue;
    }
  }
  return input_image(clip, ctx, time, region, out, plane);
}

OfxStatus planeClipGetRegionOfDefinition(OfxImageClipHandle h, OfxTime time, int view, OfxRectD* bounds) {
  ClipHandle* clip = ClipHandle::from(h);
  if (!clip || !clip->is_instance || !clip->effect->instance) return kOfxStatErrBadHandle;
  if (!plane_suite_on(clip)) return kOfxStatErrUnsupported;
  if (view != 0) return kOfxStatErrBadIndex;
  return clipGetRegionOfDefinition(h, time, bounds);
}

OfxStatus getViewCount(OfxImageEffectHandle h, int* n) {
  EffectHandle* e = EffectHandle::from(h);
  if (!e || !e->instance) return kOfxStatErrBadHandle;
  if (!n) return kOfxStatErrValue;
  *n = 1;
  return kOfxStatOK;
}

OfxStatus getViewName(OfxImageEffectHandle h, int view, const char** name) {
  EffectHandle* e = EffectHandle::from(h);
  if (!e || !e->instance) return kOfxStatErrBadHandle;
  if (!name) return kOfxStatErrValue;
  if (view != 0) return kOfxStatErrBadIndex;
  *name = "Main";
  return kOfxStatOK;
}

}  // namespace

const FnOfxImageEffectPlaneSuiteV2 g_plane_suite = {clipGetImagePlane, planeClipGetRegionOfDefinition, getViewCount,
                                                   getViewName};

const OfxImageEffectSuiteV1 g_image_effect_suite = {
    getPropertySet,     getParamSet,        clipDefine,          clipGetHandle,      clipGetPropertySet,
    clipGetImage,       clipReleaseImage,   clipGetRegionOfDefinition, abortFn,      image_memory_alloc,
    image_memory_free,  image_memory_lock,  image_memory_unlock,
};

}  // namespace celfx::host::detail
