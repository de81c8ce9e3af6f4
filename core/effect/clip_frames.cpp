// SPDX-License-Identifier: Apache-2.0
#include "core/effect/clip_frames.h"

namespace celfx {

const InputImage* ClipFrames::at(double t) {
  if (auto it = frames_.find(t); it != frames_.end()) return &it->second;
  const Roi rod = inputs_.region_of_definition(clip_, t);
  if (rod.empty()) return nullptr;
  std::optional<InputImage> img = inputs_.fetch(clip_, t, rod);
  if (!img) return nullptr;
  return &frames_.emplace(t, std::move(*img)).first->second;
}

const InputImage* ClipFrames::layer(double t, const std::string& name) {
  auto it = layers_.find({t, name});
  if (it == layers_.end()) {
    const Roi rod = inputs_.region_of_definition(clip_, t);
    bool fell_back = true;
    std::optional<InputImage> img;
    if (!rod.empty()) img = inputs_.fetch_layer(clip_, name, t, rod, &fell_back);
    if (fell_back) img.reset();
    it = layers_.emplace(std::make_pair(t, name), std::move(img)).first;
  }
  return it->second ? &*it->second : nullptr;
}

std::function<const ConstImageView*(double, const std::string&)> ClipFrames::layer_view() {
  return [this](double t, const std::string& name) -> const ConstImageView* {
    const InputImage* img = layer(t, name);
    return img ? &img->view : nullptr;
  };
}

}  // namespace celfx
