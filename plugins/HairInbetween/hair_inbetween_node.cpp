// SPDX-License-Identifier: Apache-2.0
// HairInbetween glue: finds the key frames around the rendered time,
// fetches the keys (render action only), and renders the interval's frame
// from a plan built once per interval and kept (core/hair/interval_plan.h,
// core/motion_clone/plan_cache.h). No algorithm
// lives here.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "core/effect/clip_frames.h"
#include "core/motion_clone/plan_cache.h"
#include "core/motion_clone/track_set.h"
#include "ofx_support/plugin/bundle.h"
#include "core/image/hash.h"
#include "plugins/HairInbetween/schema.h"

namespace celfx::hair_inbetween {
namespace {

[[noreturn]] void fail(const Status& s) { throw Error(s.message(), s.code()); }

class HairInbetweenEffect final : public Effect {
 public:
  Roi region_of_definition(const ActionContext& ctx) const override {
    const auto range = ctx.inputs->frame_range(kSource);
    Roi r = ctx.inputs->region_of_definition(kSource, ctx.time);
    r = roi_union(r, ctx.inputs->region_of_definition(kSource, range.first));
    r = roi_union(r, ctx.inputs->region_of_definition(kSource, range.second));
    for (double k : parse_key_frames(ctx.params->string(kKeyFrames)))
      r = roi_union(r, ctx.inputs->region_of_definition(kSource, k));
    return r;
  }

  void regions_of_interest(const ActionContext& ctx, const Roi& /*window*/, RoiMap& rois) const override {
    // A lock's pixels may move anywhere in the frame: the whole keys.
    rois[kSource] = region_of_definition(ctx);
    if (mode_of(*ctx.params) == Mode::CloneMotion && ctx.inputs->connected(kReference)) {
      const auto range = ctx.inputs->frame_range(kReference);
      Roi r = ctx.inputs->region_of_definition(kReference, range.first);
      r = roi_union(r, ctx.inputs->region_of_definition(kReference, range.second));
      rois[kReference] = roi_union(r, ctx.inputs->region_of_definition(kReference, ctx.time));
    }
  }

  void frames_needed(const ActionContext& ctx, FramesMap& frames) const override {
    if (mode_of(*ctx.params) == Mode::CloneMotion) {
      // The whole reference (its motion is measured over every frame) unless
      // a saved track replaces it, and the first key.
      if (ctx.params->string(kLoadTorques).empty() && ctx.inputs->connected(kReference)) {
        const auto range = ctx.inputs->frame_range(kReference);
        frames[kReference].push_back({range.first, range.second});
      }
      const std::vector<double> keys = parse_key_frames(ctx.params->string(kKeyFrames));
      if (!ctx.params->string(kKeySVG).empty()) {
        frames[kSource].push_back({ctx.time, ctx.time});
      } else if (!keys.empty()) {
        frames[kSource].push_back({keys.front(), keys.front()});
      } else {
        const auto range = ctx.inputs->frame_range(kSource);
        frames[kSource].push_back({range.first, range.second});
      }
      return;
    }
    if (!ctx.params->string(kKeySVG).empty()) {  // Keys only sets the format
      frames[kSource].push_back({ctx.time, ctx.time});
      return;
    }
    const std::vector<double> keys = parse_key_frames(ctx.params->string(kKeyFrames));
    auto& f = frames[kSource];
    if (keys.empty()) {
      // Which frames hold keys is known only by fetching: all of them.
      const auto range = ctx.inputs->frame_range(kSource);
      f.push_back({range.first, range.second});
      return;
    }
    const auto [a, b] = interval_around(keys, ctx.time);
    f.push_back({a, a});
    if (b != a) f.push_back({b, b});
    // The sequence's first render fetches the keys of every interval of the
    // range Begin Sequence Render gave (simulate_sequence): declared too.
    if (ctx.params->string(kSimulationCache).empty()) return;
    std::optional<std::pair<double, double>> range;
    {
      std::lock_guard<std::mutex> lock(sequence_mutex_);
      range = sequence_;
    }
    if (!range) return;
    for (size_t i = 0; i < keys.size(); ++i) {
      const bool touches = (i + 1 < keys.size() && keys[i + 1] >= range->first && keys[i] <= range->second) ||
                           (i > 0 && keys[i - 1] <= range->second && keys[i] >= range->first);
      if (touches && keys[i] != a && keys[i] != b) f.push_back({keys[i], keys[i]});
    }
  }

  void render(const RenderContext& ctx, const std::string& layer, ImageView dst) override {
    simulate_sequence(ctx);
    render_layer(ctx, layer, dst, true);
  }

  // simulationCache and the farm's shared work. OFX lets a node fetch its
  // inputs only in the render action (Natron asks for the region of
  // definition again and recurses; our strict host refuses), so Begin
  // Sequence Render cannot simulate: it only notes the range, and the
  // sequence's first render simulates every interval the range touches
  // (fetching their keys there) and writes their files. `celfx
  // --shared-work-only` (a farm job's SharedWork step) begins the sequence
  // and renders its first frame for that; a Render task then finds every
  // interval on disk. Without a Begin Sequence (celfx's plain renders) each
  // interval is read or simulated and written when a frame first needs it.
  void begin_sequence(double first, double last) override {
    std::lock_guard<std::mutex> lock(sequence_mutex_);
    sequence_ = std::make_pair(first, last);
    tracks_.begin_sequence();
  }
  void end_sequence() override {
    std::lock_guard<std::mutex> lock(sequence_mutex_);
    sequence_.reset();
    tracks_.end_sequence();
  }

  // Every layer of a frame at once: the hair is rendered once (hairMatte is
  // its alpha) and the contours are exported once.
  void render_layers(const RenderContext& ctx, const std::vector<std::pair<std::string, ImageView>>& layers) override {
    const ImageView* hair = nullptr;
    for (const auto& [name, dst] : layers)
      if (name == kHairLayer && dst.nchannels() == 4) hair = &dst;
    simulate_sequence(ctx);
    bool exported = false;
    if (hair) {
      render_layer(ctx, kHairLayer, *hair, true);
      exported = true;
    }
    for (const auto& [name, dst] : layers) {
      if (hair && &dst == hair) continue;
      if (hair && name == kMatteLayer && dst.nchannels() == 4 && dst.bounds() == hair->bounds()) {
        if (ctx.aborted()) return;
        copy_key(*hair, dst);  // the hair's alpha in every channel
        alpha_to_grey(dst);
        continue;
      }
      render_layer(ctx, name, dst, !exported);
      exported = true;
    }
  }

 private:
  // The intervals of the range Begin Sequence Render gave (once: the
  // first render of the sequence takes it): one pixel of a frame of each,
  // which builds (and with simulationCache reads or writes) its plan.
  void simulate_sequence(const RenderContext& ctx) {
    if (ctx.params->string(kSimulationCache).empty() || mode_of(*ctx.params) == Mode::CloneMotion) return;
    std::optional<std::pair<double, double>> range;
    {
      std::lock_guard<std::mutex> lock(sequence_mutex_);
      range.swap(sequence_);
    }
    if (!range) return;
    Image scratch(Roi{0, 0, 1, 1}, 4);
    for (double t = std::ceil(range->first); t <= range->second;) {
      if (ctx.aborted()) return;
      const ParamValues values = ctx.values_at(t);
      RenderContext at = ctx;
      at.time = t;
      at.params = &values;
      at.window = scratch.bounds();
      std::pair<double, double> interval{t, t};
      render_layer(at, kHairLayer, scratch.view(), false, &interval);
      if (interval.second <= t) break;  // the last interval
      t = interval.second;
    }
  }

  void render_layer(const RenderContext& ctx, const std::string& layer, ImageView dst, bool export_contours,
                    std::pair<double, double>* interval = nullptr) {
    HairParams params = hair_params(*ctx.params, ctx.render_scale_x);
    params.threads = ctx.nthreads > 0 ? ctx.nthreads : int(std::max(1u, std::thread::hardware_concurrency()));
    if (!export_contours) params.contour_export.clear();
    if (!params.key_svg.empty()) return render_svg(ctx, layer, dst, params, interval);
    // Multi-layer keys: every non-RGBA layer of the keys is one lock
    // (fetched here, in the render action only: Natron recurses otherwise).
    const std::vector<std::string> lock_layers = lock_layer_names(ctx.inputs->layers(kSource));
    ClipFrames source(*ctx.inputs, kSource);
    std::vector<double> keys = params.key_frames;
    auto is_key = [&](double t) {
      const InputImage* img = source.at(t);
      if (!img) return false;
      if (has_ink(img->view)) return true;
      for (const std::string& name : lock_layers)
        if (const InputImage* l = source.layer(t, name); l && layer_has_ink(l->view)) return true;
      return false;
    };
    if (keys.empty()) {
      const auto range = ctx.inputs->frame_range(kSource);
      for (double t = std::ceil(range.first); t <= range.second; t += 1.0) {
        if (ctx.aborted()) return;
        if (is_key(t)) keys.push_back(t);
      }
      if (keys.empty())
        fail(Status::bad_input("no key: Keys has no drawing (an image with alpha) in frames " + frame_name(range.first) + "-" +
                               frame_name(range.second)));
    }
    if (mode_of(*ctx.params) == Mode::CloneMotion) {
      // The first key's locks: its alpha regions, or its lock layers (those
      // it has: a lock drawn only in a later key is not cloned).
      const double k = keys.front();
      const InputImage* key = source.at(k);
      if (!key) fail(Status::bad_input("key frame " + frame_name(k) + ": Keys has no image there"));
      if (key->view.nchannels() != 4) fail(Status::bad_input("the key must be RGBA (key frame " + frame_name(k) + ")"));
      std::vector<KeyLock> locks;
      if (lock_layers.empty()) {
        if (Status s = split_locks(locks, key->view, k); !s) fail(s);
        return render_clone(ctx, layer, dst, params, "raster", key->view.bounds(), std::move(locks), k, &key->view);
      }
      for (const std::string& name : lock_layers) {
        const InputImage* img = source.layer(k, name);
        if (!img || !layer_has_ink(img->view)) continue;
        KeyLock l;
        if (Status s = layer_lock(l, name, img->view, key->view, k); !s) fail(s);
        locks.push_back(std::move(l));
      }
      return render_clone(ctx, layer, dst, params, "layers", key->view.bounds(), std::move(locks), k, nullptr);
    }
    if (keys.size() < 2)
      fail(Status::bad_input("one key only (frame " + frame_name(keys[0]) +
                             "): in-betweens need a key on each side (a sequence with files at the key "
                             "frames, or Key Frames)"));
    const auto [a, b] = interval_around(keys, ctx.time);
    if (interval) *interval = {a, b};
    const InputImage* ka = source.at(a);
    const InputImage* kb = source.at(b);
    if (!ka) fail(Status::bad_input("key frame " + frame_name(a) + ": Keys has no image there"));
    if (!kb) fail(Status::bad_input("key frame " + frame_name(b) + ": Keys has no image there"));
    if (ka->view.nchannels() != 4 || kb->view.nchannels() != 4)
      fail(Status::bad_input("the keys must be RGBA (key frames " + frame_name(a) + ", " + frame_name(b) + ")"));
    read_paths(ctx, params, a, b);
    if (!lock_layers.empty()) return render_layered(ctx, layer, dst, params, lock_layers, *ka, *kb, a, b, source);

    // The plan validates the interval even at its keys, so that bad keys
    // fail every frame alike and nothing is half-written.
    std::shared_ptr<const IntervalPlan> plan = plan_for(ctx, ka->view, kb->view, a, b, params);
    if (ctx.aborted()) return;
    write_contours(ctx, params, *plan);

    draw(ctx, layer, dst, *plan, [&](int k) { copy_key(k ? kb->view : ka->view, dst); });
  }

  // Time ctx.time of the plan (the keys drawn by `draw_key`), as
  // render_at_time gives it; hairMatte: the alpha in every channel.
  static void draw(const RenderContext& ctx, const std::string& layer, ImageView dst, const IntervalPlan& plan,
                   const std::function<void(int)>& draw_key, bool clone = false) {
    if (Status s = render_at_time(plan, ctx.time, dst, draw_key, ctx.aborted, clone); !s) {
      if (s.code() == StatusCode::Aborted) return;
      fail(s);
    }
    if (layer == kMatteLayer) alpha_to_grey(dst);
  }

  // contourExport (core/vector/contours.h); Clone motion (`clone`): only
  // key A is a key.
  static void write_contours(const RenderContext& ctx, const HairParams& p, const IntervalPlan& plan,
                             bool clone = false) {
    if (p.contour_export.empty()) return;
    const Roi frame = ctx.inputs->region_of_definition(kSource, plan.frame_a);
    if (Status s = export_contours(p.contour_export, plan, ctx.time, frame, clone); !s) fail(s);
  }

  // The animatable parameters at every simulated frame of the interval
  // a..b (values_at interpolates within a frame when featureOversample
  // asks for more than one a frame): the anchor (when not automatic), whose
  // animation moves the head (moving base), and gravity and the wind. Those
  // are key A's value when they do not change over the interval, or their
  // path (hair::IntervalParams::forcing) when they do; either way every
  // frame of the interval, rendered alone or in any order, simulates the
  // same interval (the values at the rendered frame do not enter it).
  static void read_paths(const RenderContext& ctx, HairParams& p, double a, double b) {
    p.head_path.clear();
    p.interval.forcing.clear();
    if (b - a != std::round(b - a) || b - a < 1) return;
    const int k = std::max(1, p.feature_oversample);
    const int n = int(std::lround(b - a)) * k;
    std::vector<hair::Forcing> forcing;
    bool varies = false;
    for (int i = 0; i <= n; ++i) {
      const ParamValues v = ctx.values_at(a + double(i) / double(k));
      if (!p.auto_anchor) p.head_path.emplace_back(v.real(kAnchor, 0), v.real(kAnchor, 1));
      forcing.push_back(forcing_of(v));
      varies = varies || forcing.back() != forcing.front();
    }
    set_forcing(p.interval, forcing.front());
    if (varies) p.interval.forcing = std::move(forcing);
  }

  // Keys with lock layers: one lock per layer, matched by name; at a key
  // the output is its locks composited in the layers' order.
  void render_layered(const RenderContext& ctx, const std::string& layer, ImageView dst, const HairParams& params,
                      const std::vector<std::string>& names, const InputImage& ka, const InputImage& kb, double a,
                      double b, ClipFrames& source) {
    auto layer_image = [&](double t, const std::string& name) -> const ConstImageView* {
      const InputImage* img = source.layer(t, name);
      return img ? &img->view : nullptr;
    };
    std::vector<KeyLock> la, lb;
    if (Status s = layer_locks(la, names, ka.view, a, a, b, layer_image); !s) fail(s);
    if (Status s = layer_locks(lb, names, kb.view, b, a, b, layer_image); !s) fail(s);
    std::vector<int> b_of_a;
    if (Status s = match_locks_by_name(b_of_a, la, lb, a, b); !s) fail(s);
    if (ctx.aborted()) return;
    render_named_locks(ctx, layer, dst, params, "layers", ka.view.bounds(), la, lb, b_of_a, a, b);
  }

  // Locks found by name in both keys (layers or SVG ids): the interval's
  // plan, cached by the locks' pixels (`kind` and `frame` keep the two
  // sources apart), then the key itself or the in-between at ctx.time.
  void render_named_locks(const RenderContext& ctx, const std::string& layer, ImageView dst, const HairParams& params,
                          const char* kind, const Roi& frame, const std::vector<KeyLock>& la,
                          const std::vector<KeyLock>& lb, const std::vector<int>& b_of_a, double a, double b) {
    const PlanKey key = lock_key(kind, frame, {&la, &lb}, a, b, params);
    std::shared_ptr<const IntervalPlan> plan = cached_plan(ctx, key, [&](IntervalPlan& p) {
      return build_interval_plan_from_locks(p, la, lb, b_of_a, a, b, params, plans_.simulations());
    });
    write_contours(ctx, params, *plan);
    draw(ctx, layer, dst, *plan, [&](int k) { composite_locks(k ? lb : la, dst); });
  }

  void render_svg(const RenderContext& ctx, const std::string& layer, ImageView dst, HairParams params,
                  std::pair<double, double>* interval) {
    std::vector<std::pair<double, std::string>> svgs;
    if (Status s = parse_key_svg(svgs, params.key_svg); !s) fail(s);
    if (mode_of(*ctx.params) == Mode::CloneMotion && !svgs.empty()) {
      const auto first = *std::min_element(svgs.begin(), svgs.end());
      const Roi frame = ctx.inputs->region_of_definition(kSource, ctx.time);
      if (frame.empty()) fail(Status::bad_input("keySVG: Keys sets the frame's format: connect an image there"));
      std::vector<KeyLock> locks;
      if (Status s = rasterise_svg_locks(locks, first.second, frame, first.first); !s) fail(s);
      return render_clone(ctx, layer, dst, params, "svg", frame, std::move(locks), first.first, nullptr);
    }
    if (svgs.size() < 2)
      fail(Status::bad_input("keySVG: one key only (frame " + frame_name(svgs.empty() ? ctx.time : svgs[0].first) +
                             "): in-betweens need a key on each side"));
    std::vector<double> keys;
    for (const auto& k : svgs) keys.push_back(k.first);
    const auto [a, b] = interval_around(keys, ctx.time);
    if (interval) *interval = {a, b};
    read_paths(ctx, params, a, b);
    const std::string& path_a = std::find_if(svgs.begin(), svgs.end(), [&](const auto& k) { return k.first == a; })->second;
    const std::string& path_b = std::find_if(svgs.begin(), svgs.end(), [&](const auto& k) { return k.first == b; })->second;
    const Roi frame = ctx.inputs->region_of_definition(kSource, ctx.time);
    if (frame.empty()) fail(Status::bad_input("keySVG: Keys sets the frame's format: connect an image there"));
    std::vector<KeyLock> la, lb;
    if (Status s = rasterise_svg_locks(la, path_a, frame, a); !s) fail(s);
    if (Status s = rasterise_svg_locks(lb, path_b, frame, b); !s) fail(s);
    std::vector<int> b_of_a;
    if (Status s = match_locks_by_name(b_of_a, la, lb, a, b); !s) fail(s);
    if (ctx.aborted()) return;
    render_named_locks(ctx, layer, dst, params, "svg", frame, la, lb, b_of_a, a, b);
  }

  // Clone motion: the torque tracks (measured on the Reference, or read
  // from files), the key's locks driven by them (core/motion_clone/reference_locks.h), and frame
  // t - key of the cloned motion: at (and before) the key frame the key
  // itself, after the track's last frame its last pose.
  void render_clone(const RenderContext& ctx, const std::string& layer, ImageView dst, const HairParams& params,
                    const char* kind, const Roi& frame, std::vector<KeyLock> locks, double key_frame,
                    const ConstImageView* key_image) {
    const CloneSettings settings = clone_settings(*ctx.params);
    const std::shared_ptr<const TrackSet> tracks = torque_tracks(ctx, settings);
    if (!tracks) return;  // aborted
    HairParams p = params;
    p.simulation_cache.clear();  // nothing is simulated
    // The roots are picked at the key: an animated anchor's value there, so
    // that every frame, rendered alone or in any order, clones the same.
    if (!p.auto_anchor) {
      const ParamValues at_key = ctx.values_at(key_frame);
      p.anchor = Vec2(at_key.real(kAnchor, 0), at_key.real(kAnchor, 1));
    }
    PlanKey key = lock_key(std::string("clone/") + kind, frame, {&locks}, key_frame, key_frame, p);
    key.tracks = tracks->hash;
    key.clone = settings.clone;
    key.reference_lock = settings.reference_lock;
    std::shared_ptr<const IntervalPlan> plan = cached_plan(ctx, key, [&](IntervalPlan& out) {
      return build_clone_plan(out, locks, key_frame, tracks->tracks, settings, p);
    });
    if (ctx.aborted()) return;
    write_contours(ctx, p, *plan, true);
    draw(ctx, layer, dst, *plan, [&](int) { key_image ? copy_key(*key_image, dst) : composite_locks(locks, dst); }, true);
  }

  // The tracks to clone, control points applied: read from loadTorques, or
  // measured on every frame of the Reference (kept for the 4 most recent
  // references and settings) and, when measured, written to saveTorques.
  // Null when aborted.
  std::shared_ptr<const TrackSet> torque_tracks(const RenderContext& ctx, const CloneSettings& settings) {
    std::shared_ptr<const TrackSet> set;
    const std::string load = ctx.params->string(kLoadTorques);
    if (!load.empty()) {
      if (Status s = load_track_set(set, load, settings); !s) fail(s);
      return set;
    }
    if (!ctx.inputs->connected(kReference))
      fail(Status::bad_input("Clone motion needs a Reference: connect the sequence whose motion is cloned (or set "
                             "Load Torque Track)"));
    const auto range = ctx.inputs->frame_range(kReference);
    const double first = std::ceil(range.first);
    if (!(range.second - first < double(motion_clone::kMaxTrackFrames)))
      fail(Status::bad_input("Reference: frames " + frame_name(range.first) + "-" + frame_name(range.second) +
                             " are too many to measure"));
    TrackKey settings_key;
    settings_key.first = first, settings_key.last = range.second;
    settings_key.reference = reference_params(*ctx.params, ctx.render_scale_x);
    settings_key.control_count = settings.control_count, settings_key.control_joints = settings.control_joints;
    settings_key.save = ctx.params->string(kSaveTorques);
    // Within a sequence render the inputs do not change (OFX: between Begin
    // and End Sequence Render), so the reference is fetched and measured
    // once for the sequence, not once per frame (a reference of F frames
    // would otherwise be read F times over).
    if (auto kept = tracks_.for_sequence(settings_key)) return kept;
    // Otherwise the reference's pixels are its identity.
    std::vector<std::optional<InputImage>> images;
    TrackKey key = settings_key;
    for (double t = first; t <= range.second; t += 1.0) {
      if (ctx.aborted()) return nullptr;
      const Roi rod = ctx.inputs->region_of_definition(kReference, t);
      images.push_back(rod.empty() ? std::nullopt : ctx.inputs->fetch(kReference, t, rod));
      key.frames.push_back(images.back() ? hash_pixels(images.back()->view) : uint64_t(0));
    }
    if (auto kept = tracks_.find(key, settings_key)) return kept;
    std::vector<const ConstImageView*> views;
    for (const auto& img : images) views.push_back(img ? &img->view : nullptr);
    std::vector<motion_clone::TorqueTrack> measured;
    std::vector<std::string> warnings;
    if (Status s = measure_reference(measured, warnings, views, first, settings_key.reference); !s) fail(s);
    ctx.log("Clone motion: Reference frames " + frame_name(first) + "-" + frame_name(range.second) + " measured" +
            (tracks_.in_sequence() ? " (kept for the sequence)" : ""));
    for (const std::string& w : warnings) ctx.warn(w);
    std::vector<std::string> names;
    for (size_t i = 0; i < measured.size(); ++i) names.push_back("reference lock " + std::to_string(i + 1));
    if (Status s = make_track_set(set, std::move(measured), names, settings); !s) fail(s);
    if (!settings_key.save.empty())
      if (Status s = save_track_set(*set, settings_key.save, [&](const std::string& m) { ctx.log(m); }); !s) fail(s);
    tracks_.insert(key, settings_key, set);
    return set;
  }

  std::shared_ptr<const IntervalPlan> plan_for(const RenderContext& ctx, ConstImageView ka, ConstImageView kb,
                                               double a, double b, const HairParams& p) {
    PlanKey key;
    key.kind = "raster";
    key.locks = {{"", hash_pixels(ka)}, {"", hash_pixels(kb)}};
    key.a = a, key.b = b, key.params = p;
    return cached_plan(ctx, key, [&](IntervalPlan& plan) {
      return build_interval_plan(plan, ka, kb, a, b, p, plans_.simulations());
    });
  }

  // The key of a plan of locks found by name: theirs (`sets` in order).
  static PlanKey lock_key(std::string kind, const Roi& frame, std::initializer_list<const std::vector<KeyLock>*> sets,
                          double a, double b, const HairParams& p) {
    PlanKey key;
    key.kind = std::move(kind), key.frame = frame, key.a = a, key.b = b, key.params = p;
    for (const auto* locks : sets)
      for (const KeyLock& l : *locks) key.locks.emplace_back(l.name, hash_pixels(l.pixels.cview()));
    return key;
  }

  // The plan for `key` (the 8 most recent are kept), built by `build`.
  std::shared_ptr<const IntervalPlan> cached_plan(const RenderContext& ctx, const PlanKey& key,
                                                  const std::function<Status(IntervalPlan&)>& build) {
    std::shared_ptr<const IntervalPlan> plan;
    std::vector<std::string> warnings;
    std::string note;
    const Status built = plans_.get(plan, key, build, warnings, note);
    for (const std::string& w : warnings) ctx.warn(w);
    if (!built) fail(built);
    if (!note.empty()) ctx.log(note);
    return plan;
  }

  mutable std::mutex sequence_mutex_;
  std::optional<std::pair<double, double>> sequence_;  ///< Begin Sequence Render's range, until a render takes it
  TrackCache tracks_;  ///< Clone motion's measured tracks
  PlanCache plans_;
};

}  // namespace
}  // namespace celfx::hair_inbetween

namespace celfx::ofx {
std::vector<EffectFactory> bundle_effects() {
  return {EffectFactory{hair_inbetween::describe,
                        [] { return std::make_unique<hair_inbetween::HairInbetweenEffect>(); }}};
}
}  // namespace celfx::ofx
