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
//   EXR channel   Y (un-prefixed)  -> layer "y"      channels {Y}
//
// Naming rules (split_exr_channel_name implements them, exr_channel_name is
// their inverse, so a LayerSet survives write + read unchanged):
//  * The layer name is everything before the last '.', the channel name the
//    rest ("a.b.c" -> layer "a.b", channel "c").
//  * Un-prefixed R, G, B, A form "rgba"; un-prefixed Z forms "depth"; any other
//    un-prefixed channel forms its own layer named after the channel,
//    lower-cased ("Y" -> layer "y").
//  * Channels that map to the same layer name join that layer, in file order;
//    layers are listed in the order their first channel appears. A channel
//    whose layer already holds one of that name (bare "R" beside "rgba.R")
//    goes to "<layer>_2" ("_3", ...), so every channel is kept.
//  * ".R" (an empty prefix) forms a layer with no name, written ".R" again.
//  * Multi-part files: a part's channels are named as above, except that the
//    part's un-prefixed channels (R, G, B, A, Z, ...) form one layer named
//    after the part. When the same layer name comes out of several parts (the
//    stereo "forward.u" in parts "forward_left" and "forward_right"), each
//    clashing layer is renamed after its part: the part name itself when the
//    part holds that one layer, else "<part>.<layer>". Any clash left after
//    that (malformed files only) gets "_2", "_3", ... in file order.
//  * Non-EXR files (PNG, TIFF, JPEG, ...) hold one layer with every channel:
//    "rgba", or for a one-channel file the lower-cased channel name ("y").
//
// Every layer shares the frame's display window and pixel aspect; each has its
// own data window (Image bounds) and storage type for writing.

#include <string>
#include <vector>

#include <OpenImageIO/paramlist.h>

#include "core/image/image.h"

namespace celfx {

/// The conventional name of the main colour layer.
inline constexpr const char* kMainLayer = "rgba";
/// The layer that OpenEXR's un-prefixed "Z" channel forms.
inline constexpr const char* kDepthLayer = "depth";

/// How a layer is stored in a file. Computation is always float32.
/// Reading: half and 8-bit channels give Half, anything wider (float, uint,
/// 16-bit integer) gives Float, so writing back loses nothing.
enum class StorageType { Half, Float };

struct Layer {
  std::string name;                   ///< e.g. "rgba", "shadow", "N"
  std::vector<std::string> channels;  ///< short names: "R", "G", "B", "A", "X"...
  Image image;                        ///< nchannels == channels.size()
  StorageType storage = StorageType::Half;
  /// Attributes of the part this layer came from that not every part of the
  /// file shares (multi-part files only, e.g. the stereo "view"). Written into
  /// the layer's own part by a multi-part write, ignored by a single-part one.
  OIIO::ParamValueList metadata;

  /// Index of channel `c` ("A"), or -1.
  int channel_index(const std::string& c) const;
  /// Full EXR channel name of channel i: "R" for rgba, "Z" for depth's Z,
  /// "Y" for layer "y"'s Y, "shadow.A" otherwise. Empty when i is out of range.
  std::string exr_channel_name(size_t i) const;
};

struct LayerSet {
  /// Canonical frame (see roi.h). Read from a file, it is the file's display
  /// window (for the usual display window at (0,0), (0,0) is its bottom-left).
  Roi display_window;
  float pixel_aspect = 1.0f;
  std::vector<Layer> layers;      ///< file order is kept on write
  OIIO::ParamValueList metadata;  ///< attributes no node touches, kept verbatim

  Layer* find(const std::string& name);
  const Layer* find(const std::string& name) const;
  /// Adds `layer`, replacing a layer of the same name in place.
  Layer& put(Layer layer);
  /// The main colour layer ("rgba"), or nullptr.
  const Layer* main() const { return find(kMainLayer); }
  /// Union of every layer's bounds (the data window of a single-part write).
  Roi data_window() const;
};

/// An EXR channel name split by the single-part rules above.
struct SplitChannelName {
  std::string layer;    ///< "rgba", "depth", "shadow", "left.diffuse", "y"
  std::string channel;  ///< "R", "Z", "mask", "Y"
};
SplitChannelName split_exr_channel_name(const std::string& exr_name);

}  // namespace celfx
