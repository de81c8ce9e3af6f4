// SPDX-License-Identifier: Apache-2.0
#pragma once
// Input frames for the runner: files or frame sequences, read on demand,
// brought into the scene-linear working space with premultiplied alpha, and
// checked (NaN/Inf, sizes) with messages that name the file.

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/io/layers.h"
#include "core/io/sequence.h"
#include "core/status.h"

namespace celfx::runner {

class FrameReader {
 public:
  /// `spec` is a file or a frame pattern; `colorspace` overrides the colour
  /// space guessed from each file (empty: guess).
  static Status open(std::unique_ptr<FrameReader>& dst, const std::string& spec, const std::string& colorspace);

  bool is_sequence() const { return pattern_.is_sequence(); }
  const std::vector<int>& frames_on_disk() const { return frames_; }
  std::string path(int frame) const { return pattern_.path(frame); }
  const std::string& spec() const { return pattern_.pattern(); }
  /// First and last frame on disk; for a single file, `fallback` twice.
  std::pair<int, int> frame_range(std::pair<int, int> fallback) const;

  /// Reads `frame` (a single file answers every frame). dst is null when a
  /// sequence has no file at that frame. Keeps the few most recent frames
  /// (keep_frames): 8 by default, enough for nodes that look a few frames
  /// around the one rendered without holding a whole sequence in memory.
  Status read(std::shared_ptr<const LayerSet>& dst, int frame);
  /// How many recent frames read() keeps (default 8; at least 1).
  void keep_frames(size_t n);

 private:
  FrameReader() = default;
  FramePattern pattern_;
  std::vector<int> frames_;
  std::string colorspace_;
  std::mutex mutex_;
  std::map<int, std::shared_ptr<const LayerSet>> cache_;
  size_t keep_ = 8;
};

/// Reads `path` into dst as the runner feeds nodes: RGB of the main layer
/// converted from the file's colour space (or `colorspace`) to the working
/// space, straight alpha premultiplied, every layer checked for NaN/Inf.
Status load_linear_frame(LayerSet& dst, const std::string& path, const std::string& colorspace);

/// Finds a layer by name, ignoring case ("background" matches clip "Background").
std::shared_ptr<const Layer> find_layer_nocase(const std::vector<std::shared_ptr<const Layer>>& layers,
                                               const std::string& name);

/// The layer as 4-channel RGBA for an OFX clip: R,G,B (or X,Y,Z, or the first
/// three non-alpha channels; one channel is repeated) and A (1 when absent).
/// Shares the layer's pixels when it already is R,G,B,A.
std::shared_ptr<const Image> rgba_of_layer(const std::shared_ptr<const Layer>& layer);

}  // namespace celfx::runner
