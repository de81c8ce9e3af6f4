// SPDX-License-Identifier: Apache-2.0
#pragma once
// One key interval of HairInbetween end to end (thesis §3.2, Fig. 3-10):
// key images -> locks (locks.h: one per connected region of the alpha,
// matched across the two keys by overlap and order) -> skeletons and
// corresponded joints (lock_roots.h, core/skeleton) -> the simulated
// interval (interval.h, cached) -> each frame's ARAP-deformed mesh
// (core/deform) -> the key's pixels warped by it (core/deform/warp.h).
// tests/core/hair/test_pipeline.cpp runs it on drawn keys. Nothing here
// knows the host.

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "core/deform/deform.h"
#include "core/hair/interval.h"
#include "core/hair/feature_frames.h"
#include "core/hair/interval_cache.h"
#include "core/hair/lock_roots.h"
#include "core/hair/locks.h"
#include "core/image/image.h"
#include "core/status.h"

namespace celfx::hair {

struct ImpulseSpec {
  int link = 0;
  double frame = 0;  ///< frames after key A
  Vec2 impulse{0, 0};
};

struct HairParams {
  std::vector<double> key_frames;  ///< empty: the frames the Source has
  std::string key_svg;             ///< "frame:file.svg;..."; empty: raster keys
  bool auto_anchor = true;
  Vec2 anchor{0, 0};          ///< render-scaled pixels
  /// The anchor at every simulated frame of the interval (frames x
  /// featureOversample + 1 points, key A's first, key B's last),
  /// render-scaled; empty: `anchor` throughout. Unused with auto_anchor.
  std::vector<Vec2> head_path;
  std::vector<LockRoot> roots;  ///< lockRoots
  std::string contour_export;   ///< contourExport: a path pattern, empty for none
  std::string simulation_cache;  ///< simulationCache: a path (pattern), empty for none
  int joint_count = 8;
  /// forkedLocks: a lock whose skeleton forks moves as a tree (Fig. 3-11,
  /// skeleton::lock_tree_joints): in the free motion, and between keys
  /// whose drawings fork alike (skeleton::corresponding_tree; else along
  /// its trunk). Clone motion moves it along its trunk.
  bool forked_locks = true;
  double mesh_spacing = 4;    ///< render-scaled pixels
  int arap_iterations = 8;
  int feature_oversample = 1;
  double render_scale = 1;    ///< the simulation runs at full resolution
  int threads = 1;            ///< threads building an interval's locks (the result is the same on any count)
  IntervalParams interval;  ///< frames and impulses set per interval
  std::vector<ImpulseSpec> impulses;
};

/// `specs` as the linkage's impulses of one lock of `links` links (times in
/// seconds from the key at `fps`). Fails on a link beyond the lock's,
/// naming the lock as `what`.
Status lock_impulses(std::vector<linkage::Impulse>& out, const std::vector<ImpulseSpec>& specs, int links,
                     double fps, const std::string& what);

/// The animated values of one time of an interval: the anchor (used when
/// not automatic) and gravity and the wind.
struct AnimatedValues {
  Vec2 anchor{0, 0};
  Forcing forcing;
};

/// Sets p.head_path and p.interval's forcing for the interval a..b from the
/// values `at` every simulated frame (feature_oversample per frame):
/// key A's forcing when it does not change over the interval, else its path
/// (IntervalParams::forcing), so that every frame of the interval, rendered
/// alone or in any order, simulates the same interval (the values at the
/// rendered frame do not enter it). Clears both for a non-whole interval.
void sample_interval_paths(HairParams& p, double a, double b, const std::function<AnimatedValues(double t)>& at);

/// Whether a plan built with `x` is the one built with `y` (HairInbetween's
/// plan cache): every member compared, doubles bit for bit and `interval`
/// by interval_cache_key, but those the plan does not depend on or that its
/// cache key names otherwise: key_frames and key_svg (the key names the
/// interval's keys), contour_export, simulation_cache and threads. A new
/// member of HairParams (or ImpulseSpec, LockRoot) must be added here.
bool same_plan_params(const HairParams& x, const HairParams& y);

/// Everything one key interval needs to render any of its frames.
struct IntervalPlan {
  struct Lock {
    std::shared_ptr<const KeyLock> key;  ///< key A's lock
    deform::ArapDeformer arap;           ///< A's mesh, joints as handles
    /// Key B's lock and its mesh with key_b_joints as handles: B's drawing,
    /// warped onto the same joints, is blended in as the interval ends
    /// (key_b_weight), so the last in-between leads into key B without a
    /// pop. Null in a cloned motion (no key B).
    std::shared_ptr<const KeyLock> key_b;
    deform::ArapDeformer arap_b;
    std::shared_ptr<const IntervalResult> motion;  ///< full-resolution joints
    /// The simulation as run (every oversampled frame; `motion` picks from
    /// it) and its hair::interval_cache_key: what simulationCache stores.
    std::shared_ptr<const IntervalResult> simulation;
    std::string simulation_key;
    std::vector<Vec2> key_a_joints, key_b_joints;        ///< render-scaled
    std::string id;  ///< its name (layer, SVG id), or "1", "2", ...: key A's regions in reading order
    /// The keys' own outlines (alpha > 0 dilated by one, resampled every
    /// meshSpacing px), render-scaled: the contours exported at the keys.
    std::vector<Vec2> key_a_contour, key_b_contour;
  };
  std::vector<std::unique_ptr<Lock>> locks;  ///< in A's stacking (reading) order
  double frame_a = 0, frame_b = 0;
  int frames = 0;
  double scale = 1;
  deform::ArapParams arap;
};

/// How much of key B's drawing frame f of an interval of `frames` frames
/// shows (the rest is key A's, both warped onto the frame's joints): none
/// in the first half, then rising smoothly (smoothstep) to all of it at key
/// B, so that each step of the second half changes the drawing a little and
/// the key itself no more than the in-betweens before it (issue 23 part 6).
double key_b_weight(int f, int frames);

/// A plan lock's key-A side from its key_a_joints: the mesh over the lock's
/// outline (alpha > 0 dilated by one) with the joints as handles, its ARAP
/// factorisation and key_a_contour. Errors start "mesh: " or "ARAP: ".
Status init_lock_mesh(IntervalPlan::Lock& lock, const KeyLock& key, double mesh_spacing);

/// Builds the plan of the interval from key A (at frame_a) to key B (at
/// frame_b): the keys are render-scaled images of the same size. Uses
/// `cache` for the simulations. Fails with a message naming the key frame
/// and lock at fault.
Status build_interval_plan(IntervalPlan& plan, ConstImageView key_a, ConstImageView key_b, double frame_a,
                           double frame_b, const HairParams& params, IntervalCache& cache);

/// The same from locks already split and matched (SVG keys: one lock per
/// element, matched by id). `size_a`, `size_b`: the keys' frames.
Status build_interval_plan_from_locks(IntervalPlan& plan, std::vector<KeyLock> la, std::vector<KeyLock> lb,
                                      const std::vector<int>& b_of_a, double frame_a, double frame_b,
                                      const HairParams& params, IntervalCache& cache);

/// Frame `f` (0 = key A .. plan.frames = key B) of the interval into `dst`
/// (its bounds: the window; 4 channels = hair RGBA, 1 = the matte): every
/// lock's key-A pixels carried by its deformed mesh, composited over in
/// order. `aborted` is polled between locks.
Status render_interval_frame(const IntervalPlan& plan, int f, ImageView dst,
                             const std::function<bool()>& aborted = {});

/// The locks composited over, in order, into `dst` over its bounds (4
/// channels: RGBA; 1: alpha): an SVG key as one image.
void composite_locks(const std::vector<KeyLock>& locks, ImageView dst);

/// Every lock's outline at frame f (0 = key A .. plan.frames = key B): at
/// the keys their own outlines, in between key A's mesh outline deformed
/// (deformed_contour), in stacking order.
Status interval_contours(std::vector<LockContour>& out, const IntervalPlan& plan, int f);

/// The deformed contour (closed polygon, render-scaled) of lock `lock` at
/// frame f: for tests and vector outputs.
Status deformed_contour(std::vector<Vec2>& contour, const IntervalPlan& plan, size_t lock, int f);

/// Time `t` of the interval into `dst`: at (or before) key A, and at (or
/// after) key B unless `clone`, the key itself, drawn by `draw_key(0)` or
/// `draw_key(1)`; in between, render_interval_frame of the nearest frame
/// (`clone`: past the plan's last frame its last pose holds).
Status render_at_time(const IntervalPlan& plan, double t, ImageView dst, const std::function<void(int)>& draw_key,
                      const std::function<bool()>& aborted, bool clone = false);

/// The keys (a, b) of the interval holding t: the nearest ones around it,
/// the first or last interval outside the keys, and at a key the interval
/// that follows it (the one before for the last key). One key: (it, it).
std::pair<double, double> interval_around(const std::vector<double>& keys, double t);

/// The keys rendering time t needs: its interval's (a, then b), and with
/// `sequence` (the range whose every interval a sequence's first render
/// simulates) the keys of every interval that range touches, each once.
std::vector<double> keys_needed(const std::vector<double>& keys, double t,
                                const std::optional<std::pair<double, double>>& sequence);

/// A key's pixels over dst's bounds (zero outside the key): RGBA, or its
/// alpha into a one-channel destination (as render_interval_frame).
void copy_key(ConstImageView key, ImageView dst);
/// The matte of RGBA hair in place: its alpha in every channel (a grey
/// matte in RGB, as hosts show mattes). Other channel counts are left.
void alpha_to_grey(ImageView dst);

/// simulationCache's file for the interval starting at key frame `a`:
/// `pattern`'s frame token replaced by it (core/io/sequence frame_path), or
/// ".<a>" appended when it has none.
Status interval_file_path(std::string& out, const std::string& pattern, double a);

/// `build` (an interval's plan, its simulations taken from `cache`) with
/// the simulation file `path` behind the cache: what the file holds goes
/// into `cache` first (used only where its keys are exactly these
/// simulations'), and the file is (re)written unless it held all of them.
/// `warnings` gets a line when the file cannot be read (it is then
/// rewritten), `note` what was run, read or written. Fails with `build`'s
/// error, or naming the file when it cannot be written.
Status build_plan_with_file(IntervalPlan& plan, const std::string& path, IntervalCache& cache,
                            const std::function<Status(IntervalPlan&)>& build, std::vector<std::string>& warnings,
                            std::string& note);

}  // namespace celfx::hair
