// SPDX-License-Identifier: Apache-2.0
// kOfxImageEffectActionRender.
//
//  * The render window (pixels) must lie inside the Output image's bounds,
//    else the render fails with a message naming both.
//  * The layer chosen by the outputLayer parameter is rendered. A 4-channel
//    layer into a float RGBA Output image is rendered in place (the effect
//    writes the host's buffer, cropped to the window); any other layer is
//    rendered into a float image over the window and packed into the Output
//    as pixels.h describes (unused channels 0, alpha 1 for layers of fewer
//    than 4 channels).
//  * Fields: kOfxImageEffectPropFieldToRender is not looked at. Images are
//    fetched with the default field extraction (doubled lines), so the whole
//    frame is rendered whatever field is asked for; effects never see fields.
//  * RenderContext::aborted polls the image effect suite's abort(), and turns
//    true as well once the host's progress suite reports the user cancelled.
//  * RenderContext::progress starts the host's progress bar (v2, else v1) the
//    first time the effect reports progress and ends it after the render;
//    effects that report nothing open no progress bar. It may be called from
//    several threads.
//  * RenderContext::nthreads is the multi-thread suite's CPU count (1 when
//    the host has no such suite).
//  * Multi-plane (planes.cpp): when the node is multi-planar and the inArgs
//    list kFnOfxImageEffectPropRenderPlanes, every listed plane is fetched
//    with clipGetImagePlane and Effect::render_layers gets them all in one
//    call (the colour plane is the outputLayer choice's layer). A listed
//    plane that is not one of the node's layers fails the render naming it.
#include <algorithm>
#include <cstdio>
#include <atomic>
#include <mutex>
#include <sstream>

#include "ofx_support/planes.h"
#include "ofx_support/plugin/adapter.h"

namespace celfx::ofx {
namespace {

class Progress {
 public:
  Progress(const HostSuites& s, OfxImageEffectHandle h, std::string label) : s_(s), h_(h), label_(std::move(label)) {}
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;
  ~Progress() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!active_) return;
    if (s_.progress_v2) s_.progress_v2->progressEnd(h_);
    else if (s_.progress_v1) s_.progress_v1->progressEnd(h_);
  }

  void update(double fraction) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!started_) {
      started_ = true;
      if (s_.progress_v2)
        active_ = s_.progress_v2->progressStart(h_, label_.c_str(), "celfx.render") == kOfxStatOK;
      else if (s_.progress_v1)
        active_ = s_.progress_v1->progressStart(h_, label_.c_str()) == kOfxStatOK;
    }
    if (!active_) return;
    OfxStatus st = s_.progress_v2 ? s_.progress_v2->progressUpdate(h_, fraction)
                                  : s_.progress_v1->progressUpdate(h_, fraction);
    if (st == kOfxStatReplyNo) cancelled_ = true;
  }
  bool cancelled() const { return cancelled_; }

 private:
  const HostSuites& s_;
  OfxImageEffectHandle h_;
  std::string label_;
  std::mutex mutex_;
  bool started_ = false;  // guarded by mutex_
  bool active_ = false;   // guarded by mutex_
  std::atomic<bool> cancelled_{false};
};

std::string str(const Roi& r) {
  std::ostringstream os;
  os << r;
  return os.str();
}

}  // namespace

OfxStatus render(Instance& inst, const HostSuites& s, const Props& in) {
  const EffectDesc& d = inst.plugin->desc;
  Evaluation<RenderContext> e(inst, s, in);
  const double time = e.args.time;
  const Roi window = rect_to_roi(in.get_ints<4>(kOfxImageEffectPropRenderWindow));
  const OutputLayerDesc& chosen = d.outputs[read_output_layer(inst, s, time)];

  // The planes asked for: (layer, plane string) pairs; the colour plane alone
  // without the extension.
  std::vector<std::pair<const OutputLayerDesc*, std::string>> wanted;
  const int nplanes = multi_planar(*inst.plugin, s) ? in.dimension_or(kFnOfxImageEffectPropRenderPlanes, 0) : 0;
  for (int i = 0; i < nplanes; ++i) {
    const std::string plane = in.get_string(kFnOfxImageEffectPropRenderPlanes, i);
    if (ofx_planes::is_colour(plane)) {
      wanted.emplace_back(&chosen, plane);
      continue;
    }
    const auto desc = ofx_planes::decode_plane(plane);
    const OutputLayerDesc* found = nullptr;
    for (const OutputLayerDesc& o : d.outputs)
      if (desc && o.name == desc->name) found = &o;
    if (!found) throw Error("the host asked for Output plane '" + plane + "', which is none of this node's layers");
    wanted.emplace_back(found, plane);
  }
  const bool planes = !wanted.empty();
  if (!planes) wanted.emplace_back(&chosen, std::string());

  RenderContext& ctx = e.ctx;
  ctx.window = window;
  Progress progress(s, inst.handle, d.label);
  OfxImageEffectHandle h = inst.handle;
  ctx.aborted = [&s, &progress, h] { return progress.cancelled() || (s.effect->abort && s.effect->abort(h) != 0); };
  ctx.progress = [&progress](double fraction) { progress.update(fraction); };
  ctx.warn = [&s, h, label = d.label](const std::string& text) {
    if (!s.post_message(h, kOfxMessageWarning, label + ": " + text)) std::fprintf(stderr, "%s: %s\n", label.c_str(), text.c_str());
  };
  ctx.log = [&s, h, label = d.label](const std::string& text) { s.post_message(h, kOfxMessageLog, label + ": " + text); };

  // Every destination: in place when the host's image is float with the
  // layer's channel count, else a float image packed into it afterwards.
  struct Dest {
    const OutputLayerDesc* layer;
    ImageRef image;
    HostImage host;
    std::unique_ptr<Image> tmp;
    int same_as = -1;  ///< a layer asked for twice (colour and its own plane): copied from that one
    ImageView view;
  };
  std::vector<Dest> dests;
  std::vector<std::pair<std::string, ImageView>> layers;
  std::string names;
  for (const auto& [layer, plane] : wanted) {
    Dest dd;
    dd.layer = layer;
    if (planes) {
      OfxPropertySetHandle img = nullptr;
      const OfxStatus st = s.plane->clipGetImagePlane(inst.output.handle, time, 0, plane.c_str(), nullptr, &img);
      if (st != kOfxStatOK || !img)
        throw Error("the host gave no Output image for plane '" + layer->name + "' at time " + std::to_string(time));
      auto suites = s.shared_from_this();
      dd.image = ImageRef(img, [suites](OfxPropertySetHandle i) { suites->effect->clipReleaseImage(i); });
    } else {
      dd.image = fetch_image(s.shared_from_this(), inst.output.handle, time, nullptr);
      if (!dd.image) throw Error("the host gave no Output image at time " + std::to_string(time));
    }
    dd.host = image_layout(s, dd.image.get(), kOfxImageEffectOutputClipName);
    if (!dd.host.data) throw Error("the host gave an Output image without pixels");
    if (!dd.host.bounds.contains(window))
      throw Error("the Output image bounds " + str(dd.host.bounds) + " do not contain the render window " + str(window));
    const int n = int(layer->channels.size());
    ImageView view;
    if (dd.host.depth == Depth::Float && dd.host.nchannels == n) {
      view = ImageView(static_cast<float*>(dd.host.data), dd.host.bounds, n, dd.host.row_bytes).cropped(window);
    } else {
      dd.tmp = std::make_unique<Image>(window, n);
      view = dd.tmp->view();
    }
    if (window.empty()) continue;
    dd.view = view;
    for (size_t k = 0; k < dests.size(); ++k)
      if (dests[k].layer == layer && dests[k].same_as < 0) dd.same_as = int(k);
    if (dd.same_as < 0) {
      layers.emplace_back(layer->name, view);
      names += (names.empty() ? "" : ",") + layer->name;
    }
    dests.push_back(std::move(dd));
  }
  if (window.empty()) return kOfxStatOK;

  ctx.log("render " + names + (planes ? " (planes)" : ""));
  inst.effect->render_layers(ctx, layers);
  for (Dest& dd : dests) {
    if (dd.same_as >= 0) {
      const ImageView& from = dests[size_t(dd.same_as)].view;
      for (int y = window.y1; y < window.y2; ++y)
        std::copy(from.pixel(window.x1, y), from.pixel(window.x1, y) + size_t(window.width()) * size_t(from.nchannels()),
                  dd.view.pixel(window.x1, y));
    }
    if (dd.tmp) write_layer(dd.tmp->cview(), dd.host);
  }
  return kOfxStatOK;
}

}  // namespace celfx::ofx
