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
#include <cstdio>
#include <atomic>
#include <mutex>
#include <sstream>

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
  const OutputLayerDesc& layer = d.outputs[read_output_layer(inst, s, time)];

  ImageRef out = fetch_image(s.shared_from_this(), inst.output.handle, time, nullptr);
  if (!out) throw Error("the host gave no Output image at time " + std::to_string(time));
  const HostImage dst = image_layout(s, out.get(), kOfxImageEffectOutputClipName);
  if (!dst.data) throw Error("the host gave an Output image without pixels");
  if (!dst.bounds.contains(window))
    throw Error("the Output image bounds " + str(dst.bounds) + " do not contain the render window " + str(window));
  if (window.empty()) return kOfxStatOK;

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

  if (dst.depth == Depth::Float && dst.nchannels == 4 && layer.channels.size() == 4) {
    ImageView view(static_cast<float*>(dst.data), dst.bounds, 4, dst.row_bytes);
    inst.effect->render(ctx, layer.name, view.cropped(window));
  } else {
    Image tmp(window, int(layer.channels.size()));
    inst.effect->render(ctx, layer.name, tmp.view());
    write_layer(tmp.cview(), dst);
  }
  return kOfxStatOK;
}

}  // namespace celfx::ofx
