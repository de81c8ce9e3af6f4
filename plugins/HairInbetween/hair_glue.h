// SPDX-License-Identifier: Apache-2.0
#pragma once
// HairInbetween's glue over core/: key images -> locks (one per connected
// region of the alpha, matched across the two keys by overlap and order)
// -> skeletons and corresponded joints (core/skeleton) -> the simulated
// interval (core/hair, cached) -> each frame's ARAP-deformed mesh
// (core/deform) -> the key's pixels warped by it. The steps are
// core/hair/hair.h's; tests/core/hair/test_pipeline.cpp does the same on
// masks. Nothing here knows the host.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/deform/deform.h"
#include "core/hair/hair.h"
#include "core/image/image.h"
#include "core/io/temp_file.h"
#include "core/skeleton/skeleton.h"
#include "core/status.h"

namespace celfx::hair_inbetween {

using Vec2 = Eigen::Vector2d;

struct ImpulseSpec {
  int link = 0;
  double frame = 0;  ///< frames after key A
  Vec2 impulse{0, 0};
};

/// A lock's root given by the user (lockRoots): the lock's trunk, and so
/// its linkage, starts at `at` (the contour point nearest it when `at` lies
/// just off the lock), instead of the contour point nearest the anchor.
struct LockRoot {
  std::string lock;   ///< a layer or SVG id, or "1", "2", ... for key A's alpha regions in reading order
  double key = 0;     ///< the key frame it applies to
  bool any_key = true;  ///< every key (key is then unused)
  Vec2 at{0, 0};      ///< render-scaled pixels, canonical (y up), as the anchor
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
  double mesh_spacing = 4;    ///< render-scaled pixels
  int arap_iterations = 8;
  int feature_oversample = 1;
  double render_scale = 1;    ///< the simulation runs at full resolution
  int threads = 1;            ///< threads building an interval's locks (the result is the same on any count)
  hair::IntervalParams interval;  ///< frames and impulses set per interval
  std::vector<ImpulseSpec> impulses;
};

/// One lock of one key: its pixels (premultiplied RGBA, zero outside the
/// lock) and its outline.
struct KeyLock {
  Image pixels;          ///< over the lock's bounding box (+ margin)
  Image mask;            ///< 1 channel: 1 where the lock's alpha > 0.5
  int pixel_count = 0;   ///< pixels with alpha > 0
  Vec2 top_left{0, 0};   ///< its first pixel in reading order (top row, leftmost)
  std::string name;      ///< the SVG element's id; empty for a region of a raster key
};

/// Fills `mask` and `pixel_count` of a lock whose `pixels` are set, and
/// crops it to its ink (+ margin); `top_left` too. False when it has no ink.
bool finish_lock(KeyLock& lock);

/// The locks of a key: the 8-connected regions of alpha > 0, in reading
/// order of their first pixels. `key_frame` names the key in messages.
Status split_locks(std::vector<KeyLock>& locks, ConstImageView key, double key_frame);

/// [i][j]: the pixels where lock i of `a` and lock j of `b` both have alpha > 0.
std::vector<std::vector<long>> lock_overlaps(const std::vector<KeyLock>& a, const std::vector<KeyLock>& b);
/// For each lock i of A, the lock j of B it overlaps (`overlap`, as
/// lock_overlaps gives it): greedily, largest overlap first (ties in order),
/// each lock of B taken once; -1 for a lock of A left without one.
std::vector<int> match_by_overlap(const std::vector<std::vector<long>>& overlap);

/// For each lock of A, the index of its lock in B: largest overlap first,
/// the rest by order. Fails, naming the key frames and the lock, when the
/// counts differ.
Status match_locks(std::vector<int>& b_of_a, const std::vector<KeyLock>& a, const std::vector<KeyLock>& b,
                   double frame_a, double frame_b);

/// For each lock of A, the index of B's lock of the same name. Fails,
/// naming the lock and the key frame it is missing from, when the names
/// differ.
Status match_locks_by_name(std::vector<int>& b_of_a, const std::vector<KeyLock>& a, const std::vector<KeyLock>& b,
                           double frame_a, double frame_b);

/// The layers of a key clip that are locks (multi-layer keys): every name
/// but the main image's ("rgba", the colour plane) and this node's outputs
/// ("hair", "hairMatte"), in the order given (the stacking order).
std::vector<std::string> lock_layer_names(const std::vector<std::string>& layers);

/// The lock held by layer `name` of the key at `key_frame`: `layer` has 4
/// channels (the lock's premultiplied RGBA) or 1 (a matte: the lock is the
/// key's `main` RGBA times it). Fails naming the key frame and the layer
/// when it is empty or has another channel count.
Status layer_lock(KeyLock& lock, const std::string& name, ConstImageView layer, ConstImageView main,
                  double key_frame);

/// The top centre of the union of a key's locks: the automatic head anchor.
Vec2 top_centre(const std::vector<KeyLock>& locks);

/// Every lockRoots entry names one of `ids` (the locks of `keys`, e.g.
/// "key frames 1 and 13"); fails naming the entry and the locks there are.
Status check_lock_roots(const std::vector<LockRoot>& roots, const std::vector<std::string>& ids,
                        const std::string& keys);
/// The root given for lock `id` at key `frame`: an entry for that key
/// first, then one for every key; null when none.
const LockRoot* given_root(const std::vector<LockRoot>& roots, const std::string& id, double frame);
/// A given root lies on its lock (within 2 px of its alpha > 0.5); fails
/// naming the root (in full-resolution pixels: divided by `scale`), the lock
/// (`index` of the key at `frame`) and the key. A null root passes.
Status check_root_on_lock(const LockRoot* root, const KeyLock& lock, size_t index, double frame, double scale);
/// The lock has an interior (a 3x3 block inside it): not a line or a dot.
/// Fails naming it as `what` (e.g. lock_name's) and its first pixel.
Status check_lock_interior(const KeyLock& lock, const std::string& what);

/// "13", or "12.500000" for a frame between frames: frames in messages.
std::string frame_name(double f);
/// "lock 2 of key frame 13" (index 1), or "lock 'fringe.left' of key frame
/// 13" for a named lock: locks in messages.
std::string lock_name(size_t index, double frame);
std::string lock_name(const KeyLock& lock, size_t index, double frame);

/// Where a lock's linkage starts (its trunk's first point).
struct SkeletonRoot {
  std::optional<Vec2> given;  ///< pinned here (inside the lock; just off it: the nearest contour point)
  Vec2 anchor{0, 0};          ///< otherwise the contour point nearest it, or with `follow`...
  /// ...the place on this lock that corresponds to `follow`'s root (another
  /// drawing of the same lock, grown with a root: skeleton::corresponding_root;
  /// this lock is first grown with `anchor` as its root hint).
  const skeleton::Skeleton* follow = nullptr;
  bool follow_exact = false;  ///< the corresponding point is the root itself when inside (follow's was given)
};

/// The lock's skeleton (core/skeleton) with `joint_count` joints, rooted at
/// `root`. The errors are extract_skeleton's.
Status rooted_skeleton(skeleton::Skeleton& out, const KeyLock& lock, const SkeletonRoot& root, int joint_count);

/// Everything one key interval needs to render any of its frames.
struct IntervalPlan {
  struct Lock {
    std::shared_ptr<const KeyLock> key;  ///< key A's lock
    deform::ArapDeformer arap;           ///< A's mesh, joints as handles
    std::shared_ptr<const hair::IntervalResult> motion;  ///< full-resolution joints
    /// The simulation as run (every oversampled frame; `motion` picks from
    /// it) and its hair::interval_cache_key: what simulationCache stores.
    std::shared_ptr<const hair::IntervalResult> simulation;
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

/// A plan lock's key-A side from its key_a_joints: the mesh over the lock's
/// outline (alpha > 0 dilated by one) with the joints as handles, its ARAP
/// factorisation and key_a_contour. Errors start "mesh: " or "ARAP: ".
Status init_lock_mesh(IntervalPlan::Lock& lock, const KeyLock& key, double mesh_spacing);

/// Builds the plan of the interval from key A (at frame_a) to key B (at
/// frame_b): the keys are render-scaled images of the same size. Uses
/// `cache` for the simulations. Fails with a message naming the key frame
/// and lock at fault.
Status build_interval_plan(IntervalPlan& plan, ConstImageView key_a, ConstImageView key_b, double frame_a,
                           double frame_b, const HairParams& params, hair::IntervalCache& cache);

/// The same from locks already split and matched (SVG keys: one lock per
/// element, matched by id). `size_a`, `size_b`: the keys' frames.
Status build_interval_plan_from_locks(IntervalPlan& plan, std::vector<KeyLock> la, std::vector<KeyLock> lb,
                                      const std::vector<int>& b_of_a, double frame_a, double frame_b,
                                      const HairParams& params, hair::IntervalCache& cache);

/// Frame `f` (0 = key A .. plan.frames = key B) of the interval into `dst`
/// (its bounds: the window; 4 channels = hair RGBA, 1 = the matte): every
/// lock's key-A pixels carried by its deformed mesh, composited over in
/// order. `aborted` is polled between locks.
Status render_interval_frame(const IntervalPlan& plan, int f, ImageView dst,
                             const std::function<bool()>& aborted = {});

/// The locks composited over, in order, into `dst` over its bounds (4
/// channels: RGBA; 1: alpha): an SVG key as one image.
void composite_locks(const std::vector<KeyLock>& locks, ImageView dst);

/// One lock's outline at one frame (closed polygon, render-scaled canonical
/// pixels).
struct LockContour {
  std::string id;
  std::vector<Vec2> points;
};

/// Every lock's outline at frame f (0 = key A .. plan.frames = key B): at
/// the keys their own outlines, in between key A's mesh outline deformed
/// (deformed_contour), in stacking order.
Status interval_contours(std::vector<LockContour>& out, const IntervalPlan& plan, int f);

/// The contours as an SVG document (one closed <path> per lock, id = the
/// lock's id, stacking order) and as JSON ({"frame", "width", "height",
/// "key", "locks": [{"id", "points": [[x, y], ...]}]}), both in
/// full-resolution pixels of `frame` (render-scaled, divided by `scale`):
/// origin at its top left, y down, as SVG has it.
std::string contours_svg(const std::vector<LockContour>& contours, const Roi& frame, double scale);
std::string contours_json(const std::vector<LockContour>& contours, const Roi& frame, double scale, double time,
                          bool at_key);

/// `pattern` with its frame token ("####" or "@@@@": zero-padded to the
/// run's length; "%d", "%04d") replaced by `frame`. Fails (BadParam, naming
/// `what`) on no token or more than one.
Status frame_path(std::string& out, const std::string& pattern, long frame, const std::string& what);

/// write_file_atomically (core/io/temp_file.h) writes the contour files.
using celfx::write_file_atomically;

/// The deformed contour (closed polygon, render-scaled) of lock `lock` at
/// frame f: for tests and vector outputs.
Status deformed_contour(std::vector<Vec2>& contour, const IntervalPlan& plan, size_t lock, int f);

}  // namespace celfx::hair_inbetween
