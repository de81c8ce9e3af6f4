// SPDX-License-Identifier: Apache-2.0
#pragma once
// LayerSet: one frame as a stack of named layers, following OpenEXR channel
// naming conventions.
//
//   EXR channels  R G B A          -> layer "rgba"   channels {R, G, B, A}
//   EXR channels  shadow.R ... .A  -> layer "shadow" channels {R, G, B, A}
//   EXR channels  N.X N.Y N.Z      -> layer "N"      channels {X, Y, Z}
//   EXR channels  left.diffuse.R   -> layer "left.diffuse" channels {R}
//   EXR channel   Z                -> layer "depth"  channels {Z}  (OpenEXR's
//                                     convention for the main depth channel)
//
// The layer name is everything before the last '.', the channel name the rest;
// un-prefixed R/G/B/A form "rgba" and un-prefixed others their own
// single-channel layer named after the channel, lower-cased... except Z
// (depth). Multi-part files: a part's channels are named as above, and a part
// whose channels carry no prefix takes the part's name as layer name.
//
// Every layer shares the frame's display window and pixel aspect; each has its
// own data window (Image bounds) and storage type for writing.

#include <optional>
#include <string>
#include <vector>

#include <OpenImageIO/paramlist.h>

#include "core/image/image.h"

namespace celfx {

/// How a layer is stored in a file. Computation is always float32.
enum class StorageType { Half, Float };

struct Layer {
  std::string name;                   ///< e.g. "rgba", "shadow", "N"
  std::vector<std::string> channels;  ///< short names: "R", "G", "B", "A", "X"...
  Image image;                        ///< nchannels == channels.size()
  StorageType storage = StorageType::Half;

  /// Index of channel `c` ("A"), or -1.
  int channel_index(const std::string& c) const;
  /// Full EXR channel name of channel i: "R" for rgba, "shadow.A" otherwise.
  std::string exr_channel_name(size_t i) const;
};

struct LayerSet {
  Roi display_window;         ///< canonical frame; (0,0) is its bottom-left
  float pixel_aspect = 1.0f;
  std::vector<Layer> layers;  ///< file order is kept on write
  OIIO::ParamValueList metadata;  ///< attributes no node touches, kept verbatim

  Layer* find(const std::string& name);
  const Layer* find(const std::string& name) const;
  /// Adds `layer`, replacing a layer of the same name in place.
  Layer& put(Layer layer);
  /// The main colour layer ("rgba"), or nullptr.
  const Layer* main() const { return find("rgba"); }
};

/// The conventional name of the main colour layer.
inline constexpr const char* kMainLayer = "rgba";

}  // namespace celfx
