// SPDX-License-Identifier: Apache-2.0
#pragma once
// The keys as HairInbetween's render fetches them (only there: Natron
// recurses otherwise): which frames are keys, a key's image, and one key's
// locks. Failures throw an Error naming the key frame (the adapter's
// exception firewall reports it).
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "core/effect/clip_frames.h"
#include "core/hair/locks.h"

namespace celfx::hair_inbetween {

/// The key frames in `range`: the frames where Keys has ink in its RGBA or
/// in any of `lock_layers` (core/hair find_key_frames). False when aborted.
bool find_keys(std::vector<double>& keys, ClipFrames& source, const std::vector<std::string>& lock_layers,
               std::pair<double, double> range, const std::function<bool()>& aborted);

/// Key k's image: there, and RGBA.
const InputImage& key_image(ClipFrames& source, double k);

/// One key's locks, to move with no key after them (Clone motion, the free
/// motion): its alpha regions ("raster"; `image` the key) or the lock layers
/// it has ("layers": a lock drawn only in a later key is not moved; `image`
/// null, the key is its locks composited), or an SVG key's ("svg").
struct OneKey {
  std::vector<hair::KeyLock> locks;
  const char* kind;
  Roi frame;
  double at;  ///< the key frame
  const ConstImageView* image;
};
OneKey one_key(ClipFrames& source, const std::vector<std::string>& lock_layers, double k);

}  // namespace celfx::hair_inbetween
