// SPDX-License-Identifier: Apache-2.0
// HairInbetween glue: the OFX actions; the render fetches the keys (only
// there) and draws the frame from a plan built once per interval and kept
// (core/hair/interval_plan.h, core/motion_clone/plan_cache.h and
// track_set.h). The algorithms are core's.
#include <algorithm>
#include <cmath>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>

#include "core/effect/clip_frames.h"
#include "core/hair/anchor_track.h"
#include "core/algo/lru_cache.h"
#include "core/algo/same_bits.h"
#include "core/hair/interval_file.h"
#include "core/hair/key_plan.h"
#include "core/hair/matte_collider.h"
#include "core/image/hash.h"
#include "core/motion_clone/plan_cache.h"
#include "core/motion_clone/track_set.h"
#include "ofx_support/plugin/bundle.h"
#include "plugins/HairInbetween/key_input.h"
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
    if (ctx.inputs->connected(kCollider)) rois[kCollider] = ctx.inputs->region_of_definition(kCollider, ctx.time);
  }

  void frames_needed(const ActionContext& ctx, FramesMap& frames) const override {
    const bool clone = mode_of(*ctx.params) == Mode::CloneMotion;
    // Clone motion: the whole reference (its motion is measured over every
    // frame) unless a saved track replaces it.
    if (clone && ctx.params->string(kLoadTorques).empty() && ctx.inputs->connected(kReference)) {
      const auto range = ctx.inputs->frame_range(kReference);
      frames[kReference].push_back({range.first, range.second});
    }
    // The Collider at every simulated frame: which those are depends on
    // the keys (known only by fetching): its whole range.
    if (!clone && ctx.inputs->connected(kCollider)) {
      const auto range = ctx.inputs->frame_range(kCollider);
      frames[kCollider].push_back({range.first, range.second});
    }
    auto& f = frames[kSource];
    if (!ctx.params->string(kKeySVG).empty()) {  // Keys only sets the format
      f.push_back({ctx.time, ctx.time});
      return;
    }
    const std::vector<double> keys = parse_key_frames(ctx.params->string(kKeyFrames));
    if (keys.empty()) {
      // Which frames hold keys is known only by fetching: all of them.
      const auto range = ctx.inputs->frame_range(kSource);
      f.push_back({range.first, range.second});
      return;
    }
    if (clone) {  // the first key's locks
      f.push_back({keys.front(), keys.front()});
      return;
    }
    // The sequence's first render fetches the keys of every interval of the
    // range Begin Sequence Render gave (simulate_sequence): declared too.
    std::optional<std::pair<double, double>> range;
    if (!ctx.params->string(kSimulationCache).empty()) {
      std::lock_guard<std::mutex> lock(sequence_mutex_);
      range = sequence_;
    }
    for (double k : keys_needed(keys, ctx.time, range)) f.push_back({k, k});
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
    in_sequence_ = true;
    sequence_colliders_.clear();
    tracks_.begin_sequence();
  }
  void end_sequence() override {
    std::lock_guard<std::mutex> lock(sequence_mutex_);
    sequence_.reset();
    in_sequence_ = false;
    sequence_colliders_.clear();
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
    // One pixel of the frame at t, with t's parameter values: builds its plan.
    auto simulate_at = [&](double t, std::pair<double, double>* interval) {
      const ParamValues values = ctx.values_at(t);
      RenderContext at = ctx;
      at.time = t;
      at.params = &values;
      at.window = scratch.bounds();
      render_layer(at, kHairLayer, scratch.view(), false, interval);
    };
    for (double t = std::ceil(range->first); t <= range->second;) {
      if (ctx.aborted()) return;
      std::pair<double, double> interval{t, t};
      simulate_at(t, &interval);
      if (interval.second <= t) break;  // the last interval
      t = interval.second;
    }
    // Past the last key, the free motion: one run to the range's end (a
    // frame within the last interval finds its plan kept).
    if (ctx.aborted()) return;
    simulate_at(range->second, nullptr);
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
    if (keys.empty() && !find_keys(keys, source, lock_layers, ctx.inputs->frame_range(kSource), ctx.aborted)) return;
    // Clone motion moves the first key's locks; one key, or a time past
    // the last key, the last key's (free motion).
    const bool clone = mode_of(*ctx.params) == Mode::CloneMotion;
    if (clone || keys.size() == 1 || ctx.time > keys.back())
      return render_one_key(ctx, layer, dst, params, clone, one_key(source, lock_layers, clone ? keys.front() : keys.back()));
    const auto [a, b] = interval_around(keys, ctx.time);
    if (interval) *interval = {a, b};
    const InputImage* ka = &key_image(source, a);
    const InputImage* kb = &key_image(source, b);
    read_paths(ctx, params, a, b);
    read_collider(ctx, params, a, b);
    if (!lock_layers.empty()) {  // a lock per layer, matched by name
      std::vector<KeyLock> la, lb;
      std::vector<int> b_of_a;
      if (Status s = layer_locks(la, lock_layers, ka->view, a, a, b, source.layer_view()); !s) fail(s);
      if (Status s = layer_locks(lb, lock_layers, kb->view, b, a, b, source.layer_view()); !s) fail(s);
      if (Status s = match_locks_by_name(b_of_a, la, lb, a, b); !s) fail(s);
      if (ctx.aborted()) return;
      return render_named_locks(ctx, layer, dst, params, "layers", ka->view.bounds(), la, lb, b_of_a, a, b);
    }

    // The plan validates the interval even at its keys, so that bad keys
    // fail every frame alike and nothing is half-written.
    std::shared_ptr<const IntervalPlan> plan =
        cached_plan(ctx, PlanKey::of_keys(ka->view, kb->view, a, b, params), [&](IntervalPlan& p) {
          return build_interval_plan(p, ka->view, kb->view, a, b, params, plans_.simulations());
        });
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

  // The anchor's and the forcing's paths over the interval a..b
  // (sample_interval_paths; values_at interpolates within a frame when
  // featureOversample asks for more than one a frame). anchorTrack, when
  // set, is the anchor (render-scaled here) and Auto Anchor is off.
  void read_paths(const RenderContext& ctx, HairParams& p, double a, double b) {
    const std::string file = ctx.params->string(kAnchorTrack);
    std::shared_ptr<const AnchorTrack> track;
    if (!file.empty()) {
      track = anchor_track(file);
      p.auto_anchor = false;
    }
    sample_interval_paths(p, a, b, [&](double t) {
      const ParamValues v = ctx.values_at(t);
      const Vec2 anchor = file.empty() ? Vec2(v.real(kAnchor, 0), v.real(kAnchor, 1))
                                       : Vec2(anchor_track_at(*track, t) * ctx.render_scale_x);
      return AnimatedValues{anchor, forcing_of(v)};
    });
  }

  // anchorTrack's file, parsed once per path, size and modification time
  // (read again when the tracker exports it anew).
  std::shared_ptr<const AnchorTrack> anchor_track(const std::string& file) {
    std::error_code ec;
    const auto stamp = std::filesystem::last_write_time(file, ec);
    const auto size = ec ? std::uintmax_t(0) : std::filesystem::file_size(file, ec);
    const TrackFileKey key{file, ec ? 0 : std::int64_t(stamp.time_since_epoch().count()), ec ? 0 : size};
    if (!ec)
      if (auto kept = anchor_tracks_.find(key)) return *kept;
    auto track = std::make_shared<AnchorTrack>();
    if (Status s = read_anchor_track(*track, file); !s) fail(s);
    if (!ec) anchor_tracks_.insert(key, track);
    return track;
  }

  // The Collider over frames a..b (its range's ends held) as the
  // simulation's collider (core/hair/matte_collider.h), frame a at time 0:
  // each frame fetched (in the render action only) and hashed, its field
  // built once per distinct matte (colliders_). Within a sequence (Begin
  // to End Sequence Render: the inputs do not change) the collider of a
  // range is kept, so a sequence fetches each range's frames once, not on
  // every frame's render. None when unconnected or nothing is covered.
  void read_collider(const RenderContext& ctx, HairParams& p, double a, double b) {
    if (!ctx.inputs->connected(kCollider)) return;
    const auto range = ctx.inputs->frame_range(kCollider);
    // The field reaches past the capsule's radius (render-scaled) at any scale.
    const int band = std::max(8, int(std::ceil(p.interval.sim.radius * ctx.render_scale_x)) + 4);
    const ColliderRange kept_as{a, b, ctx.render_scale_x, band};
    {
      std::lock_guard<std::mutex> lock(sequence_mutex_);
      if (in_sequence_)
        for (const auto& [r, c] : sequence_colliders_)
          if (r == kept_as) {
            p.interval.collider = c.first;
            p.interval.collider_id = c.second;
            return;
          }
    }
    std::vector<std::shared_ptr<const ColliderField>> fields;
    std::uint64_t id = hash_double(ctx.render_scale_x, hash_mix(fnv1a("celfx.hair.collider.1"), std::uint64_t(band)));
    for (double t = a; t <= b; t += 1) {
      if (ctx.aborted()) return;
      const double at = std::clamp(t, range.first, range.second);
      const Roi rod = ctx.inputs->region_of_definition(kCollider, at);
      std::optional<InputImage> image = rod.empty() ? std::nullopt : ctx.inputs->fetch(kCollider, at, rod);
      if (!image) {
        fields.push_back(std::make_shared<ColliderField>());
        id = hash_mix(id, 0);
        continue;
      }
      const std::uint64_t frame = hash_pixels(image->view, hash_mix(kFnvOffset, std::uint64_t(band)));
      id = hash_mix(id, frame);
      if (std::optional<std::shared_ptr<const ColliderField>> kept = colliders_.find(frame)) {
        fields.push_back(*kept);
        continue;
      }
      auto field = std::make_shared<ColliderField>();
      const int alpha = image->view.nchannels() == 4 ? 3 : 0;
      if (Status s = collider_field(*field, image->view, alpha, band); !s)
        fail(Status::bad_input("Collider frame " + frame_name(at) + ": " + s.message()));
      colliders_.insert(frame, field);
      fields.push_back(std::move(field));
    }
    std::shared_ptr<const MatteCollider> collider;
    if (Status s = MatteCollider::make(collider, std::move(fields), 1.0 / p.interval.fps, ctx.render_scale_x); !s)
      fail(s);
    {
      std::lock_guard<std::mutex> lock(sequence_mutex_);
      if (in_sequence_) sequence_colliders_.push_back({kept_as, {collider, id}});
    }
    if (!collider) return;
    p.interval.collider = std::move(collider);
    p.interval.collider_id = id;
  }

  // Locks found by name in both keys (layers or SVG ids): the interval's
  // plan, cached by the locks' pixels (`kind` and `frame` keep the two
  // sources apart), then the key itself or the in-between at ctx.time.
  void render_named_locks(const RenderContext& ctx, const std::string& layer, ImageView dst, const HairParams& params,
                          const char* kind, const Roi& frame, const std::vector<KeyLock>& la,
                          const std::vector<KeyLock>& lb, const std::vector<int>& b_of_a, double a, double b) {
    const PlanKey key = PlanKey::of_locks(kind, frame, {&la, &lb}, a, b, params);
    std::shared_ptr<const IntervalPlan> plan = cached_plan(ctx, key, [&](IntervalPlan& p) {
      return build_interval_plan_from_locks(p, la, lb, b_of_a, a, b, params, plans_.simulations());
    });
    write_contours(ctx, params, *plan);
    draw(ctx, layer, dst, *plan, [&](int k) { composite_locks(k ? lb : la, dst); });
  }

  void render_svg(const RenderContext& ctx, const std::string& layer, ImageView dst, HairParams params,
                  std::pair<double, double>* interval) {
    const bool clone = mode_of(*ctx.params) == Mode::CloneMotion;
    const Roi frame = ctx.inputs->region_of_definition(kSource, ctx.time);
    SvgInterval keys;
    if (Status s = svg_interval(keys, params.key_svg, ctx.time, frame, clone); !s) fail(s);
    if (keys.one_key)  // Clone motion, or one key or past the last: the free motion
      return render_one_key(ctx, layer, dst, params, clone, OneKey{std::move(keys.la), "svg", frame, keys.a, nullptr});
    if (interval) *interval = {keys.a, keys.b};
    read_paths(ctx, params, keys.a, keys.b);
    read_collider(ctx, params, keys.a, keys.b);
    if (ctx.aborted()) return;
    render_named_locks(ctx, layer, dst, params, "svg", frame, keys.la, keys.lb, keys.b_of_a, keys.a, keys.b);
  }

  // A key's locks moved with no key after them, and frame t - key of the
  // motion: at (and before) the key the key itself, past the plan's last
  // frame its last pose. `clone`: Clone motion, the torque tracks (measured
  // on the Reference, or read from files) driving them (core/motion_clone/
  // reference_locks.h). Else the free motion under the anchor's path,
  // gravity, wind and impulses (core/hair/key_plan.h build_free_plan), in a
  // run of free_plan_frames frames from the key, so that any frame rendered
  // alone runs a prefix of the same motion.
  void render_one_key(const RenderContext& ctx, const std::string& layer, ImageView dst, const HairParams& params,
                      bool clone, const OneKey& key) {
    HairParams p = params;
    if (clone) p.simulation_cache.clear();  // its files hold simulations
    PlanKey plan_key;
    std::function<Status(IntervalPlan&)> build;
    std::shared_ptr<const TrackSet> tracks;
    std::string free_file;  // the free motion's simulationCache file
    CloneSettings settings;
    if (clone) {
      settings = clone_settings(*ctx.params);
      tracks = torque_tracks(ctx, settings);
      if (!tracks) return;  // aborted
      // The roots are picked at the key: an animated anchor's value there,
      // so that every frame, rendered alone or in any order, clones the same.
      if (const std::string file = ctx.params->string(kAnchorTrack); !file.empty()) {
        p.auto_anchor = false;  // the tracked head at the key
        p.anchor = Vec2(anchor_track_at(*anchor_track(file), key.at) * ctx.render_scale_x);
      } else if (!p.auto_anchor) {
        const ParamValues at_key = ctx.values_at(key.at);
        p.anchor = Vec2(at_key.real(kAnchor, 0), at_key.real(kAnchor, 1));
      }
      plan_key = PlanKey::of_locks(std::string("clone/") + key.kind, key.frame, {&key.locks}, key.at, key.at, p);
      plan_key.tracks = tracks->hash;
      plan_key.clone = settings.clone;
      plan_key.reference_lock = settings.reference_lock;
      build = [&](IntervalPlan& out) { return build_clone_plan(out, key.locks, key.at, tracks->tracks, settings, p); };
    } else {
      int frames = free_plan_frames(key.at, ctx.time);
      // simulationCache: at least the run its file holds, which a longer
      // run (the sequence's end, the farm's shared work) wrote: any run is
      // a prefix of a longer one, so the frames are the same, and every
      // task of a job finds the one run on disk.
      if (!p.simulation_cache.empty()) {
        if (Status s = interval_file_path(free_file, p.simulation_cache, key.at); !s) fail(s);
        frames = free_run_frames(free_file, frames);
      }
      p.feature_oversample = 1;
      // One frame beyond the run: the head's spline there is a longer run's.
      read_paths(ctx, p, key.at, key.at + frames + 1);
      read_collider(ctx, p, key.at, key.at + frames);
      plan_key = PlanKey::of_locks(std::string("free/") + key.kind, key.frame, {&key.locks}, key.at, key.at + frames, p);
      build = [&, frames](IntervalPlan& out) {
        return build_free_plan(out, key.locks, key.at, frames, p, plans_.simulations());
      };
    }
    std::shared_ptr<const IntervalPlan> plan = cached_plan(ctx, plan_key, build);
    if (ctx.aborted()) return;
    if (!free_file.empty()) free_run_frames(free_file, plan->frames);
    write_contours(ctx, p, *plan, true);
    draw(ctx, layer, dst, *plan, [&](int) { key.image ? copy_key(*key.image, dst) : composite_locks(key.locks, dst); }, true);
  }

  // The longer of `frames` and the free-motion run simulationCache's file
  // `path` holds (its entries' poses; read once, then remembered with the
  // runs this process builds).
  int free_run_frames(const std::string& path, int frames) {
    std::lock_guard<std::mutex> lock(free_runs_mutex_);
    auto it = free_runs_.find(path);
    if (it == free_runs_.end()) {
      std::vector<StoredInterval> stored;
      bool found = false;
      int run = 0;
      if (read_interval_file(stored, found, path))  // unreadable: build_plan_with_file warns
        for (const StoredInterval& e : stored) run = std::max(run, int(e.result->joints.size()) - 1);
      it = free_runs_.emplace(path, run).first;
    }
    it->second = std::max(it->second, frames);
    return it->second;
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
    TrackKey key;
    key.first = std::ceil(range.first), key.last = range.second;
    key.reference = reference_params(*ctx.params, ctx.render_scale_x);
    key.control_count = settings.control_count, key.control_joints = settings.control_joints;
    key.save = ctx.params->string(kSaveTorques);
    std::deque<std::optional<InputImage>> images;  // held while measured
    ReferenceFrames ref;
    ref.frame = [&](double t) -> const ConstImageView* {
      const Roi rod = ctx.inputs->region_of_definition(kReference, t);
      images.push_back(rod.empty() ? std::nullopt : ctx.inputs->fetch(kReference, t, rod));
      return images.back() ? &images.back()->view : nullptr;
    };
    ref.aborted = ctx.aborted;
    ref.log = ctx.log, ref.warn = ctx.warn;
    if (Status s = measure_track_set(set, tracks_, key, settings, ref); !s) fail(s);
    return set;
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
  bool in_sequence_ = false;  ///< between Begin and End Sequence Render
  /// read_collider's colliders within a sequence, by the frames, scale and band (null: nothing covered).
  struct ColliderRange {
    double a = 0, b = 0, scale = 1;
    int band = 0;
    bool operator==(const ColliderRange& o) const {
      return same_bits(a, o.a) && same_bits(b, o.b) && same_bits(scale, o.scale) && band == o.band;
    }
  };
  std::vector<std::pair<ColliderRange, std::pair<std::shared_ptr<const MatteCollider>, std::uint64_t>>>
      sequence_colliders_;
  TrackCache tracks_;  ///< Clone motion's measured tracks
  /// The Collider's fields by the hash of each frame's pixels (and band):
  /// a sequence builds each frame's once.
  LruCache<std::uint64_t, std::shared_ptr<const ColliderField>> colliders_{128};
  PlanCache plans_;
  struct TrackFileKey {
    std::string path;
    std::int64_t stamp = 0;
    std::uintmax_t size = 0;
    bool operator==(const TrackFileKey& o) const { return path == o.path && stamp == o.stamp && size == o.size; }
  };
  LruCache<TrackFileKey, std::shared_ptr<const AnchorTrack>> anchor_tracks_{4};  ///< anchor_track's files
  std::mutex free_runs_mutex_;
  std::map<std::string, int> free_runs_;  ///< free_run_frames: each simulationCache file's run
};

}  // namespace
}  // namespace celfx::hair_inbetween

namespace celfx::ofx {
std::vector<EffectFactory> bundle_effects() {
  return {EffectFactory{hair_inbetween::describe,
                        [] { return std::make_unique<hair_inbetween::HairInbetweenEffect>(); }}};
}
}  // namespace celfx::ofx
