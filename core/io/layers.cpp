// SPDX-License-Identifier: Apache-2.0
#include "core/io/layers.h"

#include <algorithm>
#include <cctype>
#include <utility>

namespace celfx {

SplitChannelName split_exr_channel_name(const std::string& exr_name) {
  const size_t dot = exr_name.rfind('.');
  if (dot != std::string::npos) return {exr_name.substr(0, dot), exr_name.substr(dot + 1)};
  if (exr_name == "R" || exr_name == "G" || exr_name == "B" || exr_name == "A") return {kMainLayer, exr_name};
  if (exr_name == "Z") return {kDepthLayer, exr_name};
  std::string lower = exr_name;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char ch) { return char(std::tolower(ch)); });
  return {lower, exr_name};
}

int Layer::channel_index(const std::string& c) const {
  for (size_t i = 0; i < channels.size(); ++i)
    if (channels[i] == c) return int(i);
  return -1;
}

std::string Layer::exr_channel_name(size_t i) const {
  if (i >= channels.size()) return std::string();
  const std::string& c = channels[i];
  // Un-prefixed exactly when reading the bare name gives this layer back (a
  // layer with no name, read from ".R", is written ".R" again: bare "R"
  // would come back as "rgba").
  if (c.find('.') == std::string::npos && split_exr_channel_name(c).layer == name) return c;
  return name + "." + c;
}

Layer* LayerSet::find(const std::string& name) {
  for (Layer& l : layers)
    if (l.name == name) return &l;
  return nullptr;
}

const Layer* LayerSet::find(const std::string& name) const {
  for (const Layer& l : layers)
    if (l.name == name) return &l;
  return nullptr;
}

Layer& LayerSet::put(Layer layer) {
  if (Layer* existing = find(layer.name)) {
    *existing = std::move(layer);
    return *existing;
  }
  layers.push_back(std::move(layer));
  return layers.back();
}

Roi LayerSet::data_window() const {
  Roi r;
  for (const Layer& l : layers) r = roi_union(r, l.image.bounds());
  return r;
}

}  // namespace celfx
