// SPDX-License-Identifier: Apache-2.0
#pragma once
// ClipFrames: one action's fetches of one clip, each frame (and each layer
// of a frame) fetched once, whole (over its region of definition), and kept
// while the object lives. Not thread-safe: one per render call.

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "core/effect/effect.h"

namespace celfx {

class ClipFrames {
 public:
  ClipFrames(const Inputs& inputs, std::string clip) : inputs_(inputs), clip_(std::move(clip)) {}

  /// The clip's image at `t`; null when it has none there.
  const InputImage* at(double t);
  /// Layer `name` at `t`; null when the frame has no such layer (a host
  /// that gives the main image instead says so) or no image.
  const InputImage* layer(double t, const std::string& name);
  /// layer() as a function of (t, name) giving the layer's pixels (null
  /// when none), valid while this object lives.
  std::function<const ConstImageView*(double, const std::string&)> layer_view();

 private:
  const Inputs& inputs_;
  std::string clip_;
  std::map<double, InputImage> frames_;
  std::map<std::pair<double, std::string>, std::optional<InputImage>> layers_;
};

}  // namespace celfx
