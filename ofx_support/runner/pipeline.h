// SPDX-License-Identifier: Apache-2.0
#pragma once
// The runner's evaluation: a chain of OFX instances over a stack of layers.
//
// The stack before node k at frame t is the input's layers at t plus the
// output layers of nodes 0..k-1 at t. It is built only when something asks
// for it — the output loop, or a node fetching one of its clips at some
// frame — the way a host pulls frames, so a node that reads other frames
// (image lag, key drawings) gets them and a sequence with gaps is usable.
// Built stacks are shared and kept for frames near the one being written.

#include <functional>
#include <future>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/io/layers.h"
#include "core/status.h"
#include "ofx_support/host/host.h"
#include "ofx_support/runner/command_line.h"
#include "ofx_support/runner/inputs.h"

namespace celfx::runner {

/// One frame's layers, shared between stacks without copying pixels.
struct Stack {
  Roi display_window;
  float pixel_aspect = 1.0f;
  OIIO::ParamValueList metadata;
  std::vector<std::shared_ptr<const Layer>> layers;
  std::string current = kMainLayer;  ///< the layer that feeds the next node's Source
  bool has_input = false;            ///< the input had a file at this frame
  std::vector<std::string> node_outputs;  ///< names of the layers nodes added

  const std::shared_ptr<const Layer>* find(const std::string& name) const;
  void put(std::shared_ptr<const Layer> layer);
};

/// Output layer of a node as the adapter publishes it.
struct OutputLayer {
  std::string name;
  std::vector<std::string> channels;
  StorageType storage = StorageType::Half;  ///< how the node wants it written
};
/// Parses the hidden "celfxOutputLayers" value "name:R,G,B,A;N:X,Y,Z:float"
/// (a third field names the storage, half when absent).
std::vector<OutputLayer> parse_output_layers(const std::string& spec);

class Pipeline {
 public:
  struct Options {
    double scale = 1.0;
    int threads = 0;
    bool gpu = false;
    bool verbose = false;
    std::optional<StorageType> node_storage;  ///< instead of what each node declares
    /// Keep node outputs at their region of definition; otherwise each is
    /// cropped to its non-zero pixels once rendered (nonzero_bounds).
    bool keep_data_window = false;
    std::function<void(const std::string&)> log;  ///< verbose lines and plugin messages
  };

  /// Sets up every node of `job` (plugins found in `cache`), checking
  /// parameters and clips before anything renders.
  static Status create(std::unique_ptr<Pipeline>& dst, const Job& job, host::PluginCache& cache,
                       std::shared_ptr<FrameReader> input, std::pair<int, int> frame_range, const Options& options);
  ~Pipeline();

  /// The full stack at `frame` after every node (what is written).
  Status evaluate(std::shared_ptr<const Stack>& dst, int frame);
  /// Forgets built stacks of frames farther than a few frames from `frame`,
  /// and every stack after the last node (evaluate()'s, which no node reads).
  void forget_far_from(int frame);

  /// Work shared by many frames, as the nodes that have some declare it
  /// (kCelfxParamSharedWork): "plugin id: what it is", one per node; empty: none.
  std::vector<std::string> shared_work() const;
  /// Does that work once for frames first..last: OFX Begin then End
  /// Sequence Render on those nodes.
  Status compute_shared_work(int first, int last);

  /// OFX Begin / End Sequence Render on every node, around the frames
  /// first..last a run renders, as hosts do: a node may keep what it
  /// measured over its inputs for the sequence (HairInbetween's clone
  /// reference) and do work shared by the frames in the first render.
  Status begin_sequence(int first, int last);
  Status end_sequence(int first, int last);

 private:
  struct Node;
  Pipeline() = default;
  Status stack_before(std::shared_ptr<const Stack>& dst, size_t node, double time);
  Status build(std::shared_ptr<const Stack>& dst, size_t node, double time);
  Status render_node(Stack& out, Node& node, double time);

  Options options_;
  std::shared_ptr<FrameReader> input_;
  std::vector<std::unique_ptr<Node>> nodes_;
  std::vector<std::unique_ptr<FrameReader>> attached_;
  Roi display_window_;  ///< of the first input frame: every frame must match
  std::vector<host::PlaneInfo> input_planes_;  ///< the input's layers of 1-4 channels: the first frame's, then any later frame's

  std::mutex mutex_;
  using StackFuture = std::shared_future<std::pair<Status, std::shared_ptr<const Stack>>>;
  std::map<std::pair<size_t, double>, StackFuture> stacks_;
};

}  // namespace celfx::runner
