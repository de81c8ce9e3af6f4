// SPDX-License-Identifier: Apache-2.0
#pragma once
// The hair locks of a key drawing (thesis §3.2.2: each lock is drawn as its
// own region): found as the connected regions of a raster key's alpha, or
// one per layer of a multi-layer key (or per SVG element, core/vector),
// matched across two keys by overlap or by name, and named in messages.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/image/image.h"
#include "core/status.h"

namespace celfx::hair {

using Vec2 = Eigen::Vector2d;

/// Empty pixels kept around a lock's box: room for the dilated mesh outline.
constexpr int kLockMargin = 2;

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

/// The locks of a multi-layer key at `t` (key a or b of an interval): one
/// per layer of `names` (layer_lock), `layer(t, name)` giving its image
/// (null: the key has no such layer). Fails naming the lock, the key that
/// lacks it (missing or empty layer) and the other key when that has it.
Status layer_locks(std::vector<KeyLock>& locks, const std::vector<std::string>& names, ConstImageView main, double t,
                   double a, double b, const std::function<const ConstImageView*(double, const std::string&)>& layer);

/// The locks of the multi-layer key at `t` that it has (layer_lock of
/// each layer of `names` with ink there): Clone motion's key, where a lock
/// drawn only in a later key is not cloned.
Status present_layer_locks(std::vector<KeyLock>& locks, const std::vector<std::string>& names, ConstImageView main,
                           double t, const std::function<const ConstImageView*(double, const std::string&)>& layer);

/// The frames of a clip from ceil(first) to last where `is_key` holds (a
/// drawing): the keys when none are given. Fails (BadInput) naming the
/// frames when none is; Status::aborted() when `aborted` says so.
Status find_key_frames(std::vector<double>& keys, double first, double last, const std::function<bool(double)>& is_key,
                       const std::function<bool()>& aborted);

/// The top centre of the union of a key's locks (their ink's extent, to a
/// fraction of a pixel: an edge pixel reaches as far as its alpha): the
/// automatic head anchor.
Vec2 top_centre(const std::vector<KeyLock>& locks);
/// The lock has an interior (a 3x3 block inside it): not a line or a dot.
/// Fails naming it as `what` (e.g. lock_name's) and its first pixel.
Status check_lock_interior(const KeyLock& lock, const std::string& what);

/// "13", or "12.500000" for a frame between frames: frames in messages.
std::string frame_name(double f);
/// "lock 2 of key frame 13" (index 1), or "lock 'fringe.left' of key frame
/// 13" for a named lock: locks in messages.
std::string lock_name(size_t index, double frame);
std::string lock_name(const KeyLock& lock, size_t index, double frame);

/// Whether a frame holds a drawing: RGBA with some alpha > 0 (a host that
/// fills the gaps between keys with empty frames gives frames whose alpha
/// is 0 everywhere: those are not keys). Not RGBA: true (the checks that
/// follow name it).
bool has_ink(ConstImageView v);
/// Whether a lock layer holds a lock: RGBA with some alpha, or a matte (one
/// channel) with some coverage; another channel count: true (layer_lock
/// names it).
bool layer_has_ink(ConstImageView v);

/// "(x, y)": a point (its pixel) in messages.
std::string point_text(const Vec2& p);

/// One lock's outline at one frame (closed polygon, render-scaled canonical
/// pixels).
struct LockContour {
  std::string id;
  std::vector<Vec2> points;
};


}  // namespace celfx::hair
