// SPDX-License-Identifier: Apache-2.0
// EXR channel names to layers (layers.h): the input is a list of channel
// names, one per line. Each name is split; the split must put the name back
// together (layer "." channel, or the bare channel for the un-prefixed
// rules), and exr_channel_name of the layer built from the split must give a
// name that splits to the same layer and channel again, the invariant that
// lets a LayerSet survive write + read.
#include <cstdint>
#include <string>

#include "core/io/layers.h"
#include "fuzz_bytes.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 8192) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);
  celfx::LayerSet set;
  for (const std::string& name : celfx::fuzz::split_bytes(text, '\n')) {
    const celfx::SplitChannelName split = celfx::split_exr_channel_name(name);
    const bool prefixed = name.find('.') != std::string::npos;
    CELFX_FUZZ_CHECK(prefixed ? split.layer + "." + split.channel == name : split.channel == name, name);

    celfx::Layer* layer = set.find(split.layer);
    if (!layer) {
      celfx::Layer fresh;
      fresh.name = split.layer;
      layer = &set.put(std::move(fresh));
    }
    if (layer->channel_index(split.channel) < 0) layer->channels.push_back(split.channel);
    const size_t i = size_t(layer->channel_index(split.channel));
    const std::string written = layer->exr_channel_name(i);
    const celfx::SplitChannelName again = celfx::split_exr_channel_name(written);
    CELFX_FUZZ_CHECK(again.layer == split.layer && again.channel == split.channel,
                     "'" + name + "' -> layer '" + split.layer + "' channel '" + split.channel + "' -> written '" +
                         written + "' -> layer '" + again.layer + "' channel '" + again.channel + "'");
    CELFX_FUZZ_CHECK(layer->exr_channel_name(layer->channels.size()).empty(), name);
  }
  return 0;
}
