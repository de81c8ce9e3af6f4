// SPDX-License-Identifier: Apache-2.0
// Instance: lifetime, clip connections, parameter values, host options and
// messages. The image-effect actions are in actions.cpp.
#include <algorithm>
#include <cmath>

#include "ofx_support/host/internal.h"
#include "ofx_support/planes.h"

namespace celfx::host {

using namespace detail;

// --- ClipSource helpers ----------------------------------------------------------

namespace {
std::string components_of(const celfx::Image* img) {
  return img && img->nchannels() == 1 ? kOfxImageComponentAlpha : kOfxImageComponentRGBA;
}
}  // namespace

ClipSource ClipSource::still(std::shared_ptr<const celfx::Image> image, double first, double last,
                             bool premultiplied) {
  ClipSource s;
  s.first_frame = first;
  s.last_frame = last;
  s.premultiplied = premultiplied;
  s.components = components_of(image.get());
  s.fetch = [image, first, last, premultiplied](double t) -> std::optional<Frame> {
    if (!image || t < first - 1e-9 || t > last + 1e-9) return std::nullopt;
    return Frame{image, premultiplied, 1.0};
  };
  s.rod = [image, first, last](double t) -> std::optional<RectD> {
    if (!image || t < first - 1e-9 || t > last + 1e-9) return std::nullopt;
    const Roi b = image->bounds();
    return RectD{double(b.x1), double(b.y1), double(b.x2), double(b.y2)};
  };
  return s;
}

ClipSource ClipSource::sequence(std::vector<std::shared_ptr<const celfx::Image>> frames, double first,
                                bool premultiplied) {
  auto shared = std::make_shared<const std::vector<std::shared_ptr<const celfx::Image>>>(std::move(frames));
  ClipSource s;
  s.first_frame = first;
  s.last_frame = first + double(shared->empty() ? 0 : shared->size() - 1);
  s.premultiplied = premultiplied;
  for (const auto& f : *shared) {
    if (f) {
      s.components = components_of(f.get());
      break;
    }
  }
  auto at = [shared, first](double t) -> std::shared_ptr<const celfx::Image> {
    const double k = std::round(t - first);
    if (std::fabs(t - first - k) > 1e-6 || k < 0 || k >= double(shared->size())) return nullptr;
    return (*shared)[size_t(k)];
  };
  s.fetch = [at, premultiplied](double t) -> std::optional<Frame> {
    auto img = at(t);
    if (!img) return std::nullopt;
    return Frame{img, premultiplied, 1.0};
  };
  s.rod = [at](double t) -> std::optional<RectD> {
    auto img = at(t);
    if (!img) return std::nullopt;
    const Roi b = img->bounds();
    return RectD{double(b.x1), double(b.y1), double(b.x2), double(b.y2)};
  };
  return s;
}

// --- lifetime --------------------------------------------------------------------------

Instance::Instance(std::unique_ptr<InstanceState> state) : state_(std::move(state)) {}

Instance::~Instance() {
  if (state_ && state_->created) {
    ActionContext ctx;
    ctx.plugin = state_->plugin.get();
    ctx.instance = state_.get();
    ctx.action = kOfxActionDestroyInstance;
    invoke_action(ctx, state_->effect->handle(), nullptr, nullptr);
    state_->created = false;
  }
}

const std::string& Instance::plugin_id() const { return state_->plugin->info.id; }
const std::string& Instance::context() const { return state_->context; }
const EffectDescriptor& Instance::descriptor() const { return *state_->desc; }

// --- clips -------------------------------------------------------------------------------

namespace {
celfx::Status no_clip(const InstanceState& st, const std::string& name) {
  std::string names;
  for (const auto& c : st.effect->clips) names += (names.empty() ? "" : ", ") + c->name;
  return celfx::Status::bad_param(st.plugin->info.id + ": no clip '" + name + "' (clips: " + names + ")");
}
}  // namespace

celfx::Status Instance::connect(const std::string& name, ClipSource source) {
  ClipHandle* clip = state_->effect->find_clip(name);
  if (!clip) return no_clip(*state_, name);
  if (clip->is_output) return celfx::Status::bad_param(plugin_id() + ": the Output clip cannot be connected");
  if (!source.fetch) return celfx::Status::bad_param(plugin_id() + ": ClipSource for '" + name + "' has no fetch");
  if (source.components.empty()) source.components = kOfxImageComponentRGBA;
  auto s = std::make_shared<const ClipSource>(std::move(source));
  PropertySet& p = clip->props;
  p.set_int(kOfxImageClipPropConnected, 1);
  p.set_doubles(kOfxImageEffectPropFrameRange, {s->first_frame, s->last_frame});
  p.set_doubles(kOfxImageEffectPropUnmappedFrameRange, {s->first_frame, s->last_frame});
  p.set_double(kOfxImageEffectPropFrameRate, s->frame_rate);
  p.set_double(kOfxImageEffectPropUnmappedFrameRate, s->frame_rate);
  p.set_string(kOfxImageEffectPropPreMultiplication,
               s->premultiplied ? kOfxImagePreMultiplied : kOfxImageUnPreMultiplied);
  p.set_string(kOfxImageClipPropUnmappedComponents, s->components);
  {
    std::vector<std::string> present{kFnOfxImagePlaneColour};
    for (const PlaneInfo& pl : s->planes) {
      const std::string enc = ofx_planes::encode_plane({pl.name, pl.channels, ""});
      if (!enc.empty()) present.push_back(enc);
    }
    p.set_strings(kFnOfxImageEffectPropComponentsPresent, present);
  }
  clip->set_source(s);
  bool set_project_from_source = false;
  {
    std::lock_guard<std::mutex> lock(state_->state_mutex);
    state_->prefs_valid = false;
    set_project_from_source = !state_->project_set && name == kOfxImageEffectSimpleSourceClipName;
  }
  if (set_project_from_source) {
    if (auto rod = source_rod(*s, s->first_frame, 1.0); rod && !rod->empty()) {
      PropertySet& ep = state_->effect->props;
      ep.set_doubles(kOfxImageEffectPropProjectSize, {rod->x2 - rod->x1, rod->y2 - rod->y1});
      ep.set_doubles(kOfxImageEffectPropProjectOffset, {rod->x1, rod->y1});
      ep.set_doubles(kOfxImageEffectPropProjectExtent, {rod->x2, rod->y2});
    }
    state_->effect->props.set_double(kOfxImageEffectInstancePropEffectDuration,
                                     s->last_frame - s->first_frame + 1);
  }
  return instance_changed(name, kOfxChangeUserEdited, time()).status();
}

celfx::Status Instance::disconnect(const std::string& name) {
  ClipHandle* clip = state_->effect->find_clip(name);
  if (!clip) return no_clip(*state_, name);
  if (clip->is_output) return celfx::Status::bad_param(plugin_id() + ": the Output clip cannot be disconnected");
  clip->set_source(nullptr);
  clip->props.set_int(kOfxImageClipPropConnected, 0);
  clip->props.set_strings(kFnOfxImageEffectPropComponentsPresent, {kFnOfxImagePlaneColour});
  {
    std::lock_guard<std::mutex> lock(state_->state_mutex);
    state_->prefs_valid = false;
  }
  return instance_changed(name, kOfxChangeUserEdited, time()).status();
}

bool Instance::connected(const std::string& name) const {
  ClipHandle* clip = state_->effect->find_clip(name);
  return clip && (clip->is_output || clip->source() != nullptr);
}

void Instance::set_image_layout(const ImageLayout& layout) {
  std::lock_guard<std::mutex> lock(state_->state_mutex);
  state_->layout = layout;
}

void Instance::set_check_output(bool on) { state_->check_output = on; }
void Instance::set_strict(bool on, uint32_t seed) {
  state_->strict = on;
  state_->strict_seed = seed;
}

// --- parameters --------------------------------------------------------------------------

namespace {
celfx::Status no_param(const InstanceState& st, const std::string& name) {
  return celfx::Status::bad_param(st.plugin->info.id + ": no parameter '" + name + "'");
}

void after_host_edit(InstanceState& st, const std::string& name) {
  const auto& slaves = st.desc->clip_preferences_slave_params;
  if (std::find(slaves.begin(), slaves.end(), name) != slaves.end()) {
    std::lock_guard<std::mutex> lock(st.state_mutex);
    st.prefs_valid = false;
  }
}
}  // namespace

celfx::Status Instance::set_value(const std::string& name, const ParamValue& value) {
  Param* p = state_->effect->params.find(name);
  if (!p) return no_param(*state_, name);
  ParamValue v = value;
  if (auto s = validate_value(*p, v); !s) return celfx::Status::bad_param(plugin_id() + ": " + s.message());
  p->set_constant(v, true);
  after_host_edit(*state_, name);
  return celfx::Status::ok();
}

celfx::Status Instance::set_key(const std::string& name, double t, const ParamValue& value, Interpolation interp) {
  Param* p = state_->effect->params.find(name);
  if (!p) return no_param(*state_, name);
  ParamValue v = value;
  if (auto s = validate_value(*p, v); !s) return celfx::Status::bad_param(plugin_id() + ": " + s.message());
  if (!std::isfinite(t)) return celfx::Status::bad_param(plugin_id() + ": key time is not finite");
  if (p->props.get_int(kOfxParamPropAnimates, 0, 0) == 0) {
    return celfx::Status::bad_param(plugin_id() + ": parameter '" + name + "' does not animate");
  }
  p->set_key(t, v, interp);
  after_host_edit(*state_, name);
  return celfx::Status::ok();
}

celfx::Status Instance::delete_keys(const std::string& name) {
  Param* p = state_->effect->params.find(name);
  if (!p) return no_param(*state_, name);
  p->delete_all_keys();
  after_host_edit(*state_, name);
  return celfx::Status::ok();
}

Result<ParamValue> Instance::value(const std::string& name, double t) const {
  Param* p = state_->effect->params.find(name);
  if (!p) return Result<ParamValue>::failure(no_param(*state_, name), kOfxStatErrUnknown);
  if (p->type->dim == 0) {
    return Result<ParamValue>::failure(celfx::Status::bad_param(plugin_id() + ": parameter '" + name +
                                                                "' has no value"),
                                       kOfxStatErrUnsupported);
  }
  ParamValue v = p->evaluate(t);
  if (p->type->is_int) {
    for (int c = 0; c < p->type->dim; ++c) v.v[size_t(c)] = std::round(v.v[size_t(c)]);
  }
  return v;
}

std::vector<double> Instance::key_times(const std::string& name) const {
  std::vector<double> out;
  if (Param* p = state_->effect->params.find(name)) {
    std::lock_guard<std::mutex> lock(p->mutex);
    for (const auto& k : p->keys) out.push_back(k.time);
  }
  return out;
}

// --- options -------------------------------------------------------------------------------

void Instance::set_threads(unsigned n) { state_->threads = n; }
unsigned Instance::threads() const {
  const unsigned n = state_->threads.load();
  return n ? n : hardware_threads();
}
void Instance::request_abort() { state_->abort = true; }
void Instance::clear_abort() { state_->abort = false; }
bool Instance::abort_requested() const { return state_->abort.load(); }

void Instance::set_progress_callback(std::function<void(double, const std::string&)> cb) {
  std::lock_guard<std::mutex> lock(state_->state_mutex);
  state_->progress = std::move(cb);
}

void Instance::set_message_callback(MessageCallback cb) {
  std::lock_guard<std::mutex> lock(state_->messages_mutex);
  state_->callback = std::move(cb);
}

void Instance::set_time(double t) {
  std::lock_guard<std::mutex> lock(state_->state_mutex);
  state_->timeline_time = t;
}

double Instance::time() const {
  std::lock_guard<std::mutex> lock(state_->state_mutex);
  return state_->timeline_time;
}

void Instance::set_time_bounds(double first, double last) {
  std::lock_guard<std::mutex> lock(state_->state_mutex);
  state_->time_bounds = std::make_pair(first, last);
}

void Instance::set_project(double width, double height, double pixel_aspect) {
  PropertySet& ep = state_->effect->props;
  ep.set_doubles(kOfxImageEffectPropProjectSize, {width, height});
  ep.set_doubles(kOfxImageEffectPropProjectOffset, {0, 0});
  ep.set_doubles(kOfxImageEffectPropProjectExtent, {width, height});
  ep.set_double(kOfxImageEffectPropProjectPixelAspectRatio, pixel_aspect > 0 ? pixel_aspect : 1.0);
  std::lock_guard<std::mutex> lock(state_->state_mutex);
  state_->project_set = true;
  state_->prefs_valid = false;
}

void Instance::set_project(const RectD& r, double pixel_aspect) {
  set_project(r.x2 - r.x1, r.y2 - r.y1, pixel_aspect);
  PropertySet& ep = state_->effect->props;
  ep.set_doubles(kOfxImageEffectPropProjectOffset, {r.x1, r.y1});
  ep.set_doubles(kOfxImageEffectPropProjectExtent, {r.x2, r.y2});
}

// --- messages ----------------------------------------------------------------------------

std::vector<Message> Instance::messages() const {
  std::lock_guard<std::mutex> lock(state_->messages_mutex);
  return state_->messages;
}

void Instance::clear_messages() {
  std::lock_guard<std::mutex> lock(state_->messages_mutex);
  state_->messages.clear();
}

std::optional<Message> Instance::persistent_message() const {
  std::lock_guard<std::mutex> lock(state_->messages_mutex);
  return state_->persistent;
}

}  // namespace celfx::host

namespace celfx::host {
void Instance::set_multiplane(bool on) { state_->multiplane.store(on); }
bool Instance::multiplane() const { return state_->multiplane.load() && state_->desc->multi_planar; }
uint64_t Instance::render_count() const { return state_->renders.load(); }
}  // namespace celfx::host
