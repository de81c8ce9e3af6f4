// SPDX-License-Identifier: Apache-2.0
#include "ofx_support/runner/pipeline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "celfx_ofx/celfx_protocol.h"
#include "core/effect/effect.h"
#include "core/io/exr_io.h"
#include "ofx_support/runner/param_text.h"
#include "ofx_support/runner/timings.h"

namespace celfx::runner {
namespace {

// Stacks kept around the frame being written: nodes that read neighbouring
// frames (image lag, in-betweens) find them built; farther ones are rebuilt.
constexpr double kKeepFrames = 4;
constexpr const char* kRGBA = "OfxImageComponentRGBA";

std::string frame_text(double t) {
  std::ostringstream os;
  os << t;
  return os.str();
}

std::string dims(const Roi& r) { return std::to_string(r.width()) + "x" + std::to_string(r.height()); }

// Every layer of 1 to 4 channels as a plane a multi-planar node may fetch
// (the first of two with the same name).
template <typename Layers, typename Get>
std::vector<host::FramePlane> planes_of(const Layers& layers, Get get) {
  std::vector<host::FramePlane> out;
  for (const auto& l : layers) {
    std::shared_ptr<const Layer> layer = get(l);
    if (!layer || layer->channels.empty() || layer->channels.size() > 4) continue;
    bool dup = false;
    for (const auto& p : out) dup = dup || p.info.name == layer->name;
    if (dup) continue;
    out.push_back({{layer->name, layer->channels}, std::shared_ptr<const Image>(layer, &layer->image)});
  }
  return out;
}

std::vector<host::PlaneInfo> infos(const std::vector<host::FramePlane>& planes) {
  std::vector<host::PlaneInfo> out;
  for (const auto& p : planes) out.push_back(p.info);
  return out;
}

Roi scaled(const Roi& r, double s) {
  if (s == 1.0) return r;
  return Roi(int(std::floor(r.x1 * s)), int(std::floor(r.y1 * s)), int(std::ceil(r.x2 * s)), int(std::ceil(r.y2 * s)));
}

}  // namespace

const std::shared_ptr<const Layer>* Stack::find(const std::string& name) const {
  for (const auto& l : layers)
    if (l->name == name) return &l;
  return nullptr;
}

void Stack::put(std::shared_ptr<const Layer> layer) {
  for (auto& l : layers)
    if (l->name == layer->name) {
      l = std::move(layer);
      return;
    }
  layers.push_back(std::move(layer));
}

std::vector<OutputLayer> parse_output_layers(const std::string& spec) {
  std::vector<OutputLayer> out;
  std::istringstream is(spec);
  std::string item;
  while (std::getline(is, item, ';')) {
    const auto colon = item.find(':');
    if (item.empty() || colon == std::string::npos) continue;
    OutputLayer l;
    l.name = item.substr(0, colon);
    std::string chans = item.substr(colon + 1);
    if (const auto c2 = chans.find(':'); c2 != std::string::npos) {
      l.storage = chans.substr(c2 + 1) == "float" ? StorageType::Float : StorageType::Half;
      chans = chans.substr(0, c2);
    }
    std::istringstream cs(chans);
    std::string c;
    while (std::getline(cs, c, ',')) l.channels.push_back(c);
    if (!l.name.empty() && !l.channels.empty() && l.channels.size() <= 4) out.push_back(l);
  }
  return out;
}

struct Pipeline::Node {
  size_t index = 0;
  std::string plugin_id;
  std::unique_ptr<host::Instance> instance;
  std::vector<OutputLayer> outputs;
  size_t default_output = 0;
  bool has_layer_choice = false;
  std::string shared_work;  ///< what the node declares under kCelfxParamSharedWork; empty: nothing
  /// Multi-planar in this host: every output layer in one render action,
  /// output i into the plane plane_names[i] ("" the colour plane).
  bool planes = false;
  std::vector<std::string> plane_names;
  // Selecting the output layer and rendering it are one step.
  std::mutex mutex;
  // Why the last fetch of an input failed, to explain a plugin's failure.
  std::mutex fetch_mutex;
  std::string fetch_error;

  void note_fetch_error(const std::string& e) {
    std::lock_guard<std::mutex> lock(fetch_mutex);
    fetch_error = e;
  }
  std::string take_fetch_error() {
    std::lock_guard<std::mutex> lock(fetch_mutex);
    return std::exchange(fetch_error, std::string());
  }
};

Pipeline::~Pipeline() {
  // Instances go before the readers their clip sources point into.
  nodes_.clear();
}

Status Pipeline::create(std::unique_ptr<Pipeline>& dst, const Job& job, host::PluginCache& cache,
                        std::shared_ptr<FrameReader> input, std::pair<int, int> range, const Options& options) {
  std::unique_ptr<Pipeline> p(new Pipeline);
  p->options_ = options;
  p->input_ = std::move(input);
  {
    std::shared_ptr<const LayerSet> first;
    if (Status s = p->input_->read(first, range.first); !s) return s;
    if (!first) return Status::bad_input("no file for the first frame " + std::to_string(range.first) + " of " +
                                         p->input_->spec());
    p->display_window_ = first->display_window;
    p->input_planes_ = infos(planes_of(first->layers, [&first](const Layer& l) {
      return std::shared_ptr<const Layer>(first, &l);
    }));
    // A sequence's later frames may hold layers the first has not (key
    // drawings: a lock drawn only in a later key), and a clip offers one
    // list of planes for all its frames: the union over the frames on disk
    // in the range, from their headers (pixels are read when fetched; a
    // frame without a plane answers "no such plane at this time").
    if (p->input_->is_sequence())
      for (int f : p->input_->frames_on_disk()) {
        if (f <= range.first || f > range.second) continue;
        std::vector<LayerHeader> headers;
        if (!read_layer_headers(headers, p->input_->path(f))) continue;  // reading the frame reports it
        for (const LayerHeader& h : headers) {
          if (h.channels.empty() || h.channels.size() > 4) continue;
          bool dup = false;
          for (const auto& pl : p->input_planes_) dup = dup || pl.name == h.name;
          if (!dup) p->input_planes_.push_back({h.name, h.channels});
        }
      }
  }
  Pipeline* self = p.get();
  for (size_t k = 0; k < job.fx.size(); ++k) {
    const FxSpec& fx = job.fx[k];
    host::Plugin* plugin = cache.find(fx.plugin_id);
    if (!plugin) {
      std::string known;
      for (const auto& info : cache.plugins()) known += (known.empty() ? "" : ", ") + info.id;
      return Status::bad_param("unknown plugin '" + fx.plugin_id + "' (found: " + (known.empty() ? "none" : known) +
                               "; see celfx list)");
    }
    auto inst = plugin->create_instance();
    if (!inst) return inst.status();
    auto node = std::make_unique<Node>();
    node->index = k;
    node->plugin_id = fx.plugin_id;
    node->instance = std::move(inst.value());
    host::Instance& fxi = *node->instance;
    const host::EffectDescriptor& desc = fxi.descriptor();
    fxi.set_threads(unsigned(options.threads));
    // CELFX_HOST_STRICT=1: the host's strict mode (images only in render and
    // only within the declared RoIs, tiled renders from several threads), so
    // tests render every case as the strictest hosts would.
    if (const char* strict = std::getenv("CELFX_HOST_STRICT"); strict && *strict && std::string(strict) != "0") {
      fxi.set_strict(true);
      fxi.set_check_output(true);  // a pixel left unwritten fails the render there (per tile)
    }
    // Warnings always reach the user (e.g. a GPU path falling back to the
    // CPU); everything else only with -v. Errors come back with the failed
    // action's status, so they are not printed twice.
    if (options.log)
      fxi.set_message_callback([log = options.log, verbose = options.verbose](const std::string& id,
                                                                             const host::Message& m) {
        if (verbose || m.type == host::MessageType::Warning)
          log(id + ": " + host::to_string(m.type) + ": " + m.text);
      });

    // Output layers: as the celfx adapter publishes them; a third-party
    // plugin's are the planes it produces (below), or its single output
    // becomes the main layer.
    const host::ParamInfo* layers_spec = desc.find_param(kCelfxParamOutputLayers);
    if (layers_spec) node->outputs = parse_output_layers(layers_spec->default_string);
    if (node->outputs.empty()) node->outputs.push_back({kMainLayer, {"R", "G", "B", "A"}});
    if (const host::ParamInfo* choice = desc.find_param(kCelfxParamOutputLayer)) {
      node->has_layer_choice = true;
      node->default_output = size_t(std::max(0.0, choice->default_value[0]));
      if (node->default_output >= node->outputs.size()) node->default_output = 0;
    }

    // The project is the input's display window (ShadowCaster's camera).
    fxi.set_project(host::RectD{double(self->display_window_.x1), double(self->display_window_.y1),
                                double(self->display_window_.x2), double(self->display_window_.y2)});

    for (const std::string& text : fx.assignments) {
      ParamAssignment a;
      if (Status s = parse_assignment(a, text, desc, fx.plugin_id); !s) return s;
      if (Status s = apply_assignment(fxi, a); !s) return s;
    }
    if (const host::ParamInfo* shared = desc.find_param(kCelfxParamSharedWork); shared && shared->is_string()) {
      node->shared_work = shared->default_string.empty() ? "work shared by every frame" : shared->default_string;
      // Switched by another parameter: none while that one is empty.
      if (const host::ParamInfo* sw = desc.find_param(kCelfxParamSharedWorkSwitch); sw && sw->is_string()) {
        auto v = fxi.value(sw->default_string, double(range.first));
        if (!v || v->s.empty()) node->shared_work.clear();
      }
    }
    if (options.gpu && desc.find_param(kCelfxParamUseGPU))
      if (Status s = fxi.set_value(kCelfxParamUseGPU, true); !s) return s;

    std::vector<std::pair<std::string, FrameReader*>> node_readers;  // this node's --clip readers
    for (const host::ClipInfo& clip : desc.clips) {
      if (clip.name == "Output") continue;
      host::ClipSource src;
      src.first_frame = range.first;
      src.last_frame = range.second;
      src.components = kRGBA;
      const ClipSpec* attached = nullptr;
      for (const auto& c : fx.clips)
        if (c.clip == clip.name) attached = &c;
      if (attached) {
        std::unique_ptr<FrameReader> reader;
        // Errors name the clip as well as the file: a chain reads many.
        auto named = [&clip](const Status& s) { return Status::error("clip " + clip.name + ": " + s.message(), s.code()); };
        if (Status s = FrameReader::open(reader, attached->path, ""); !s) return named(s);
        // A sequence is a clip of its own frames (a reference whose motion
        // is measured over all of them), a single file of every frame.
        const std::pair<int, int> own = reader->frame_range(range);
        src.first_frame = own.first;
        src.last_frame = own.second;
        const int probe_frame = reader->is_sequence() ? own.first : range.first;
        std::shared_ptr<const LayerSet> probe;
        if (Status s = reader->read(probe, probe_frame); !s) return named(s);
        // Its frames keep their own size and region of definition, as in
        // any host (a reference is another character's animation, a ramp
        // texture a small image): the node uses the pixels where they are.
        if (probe) {
          const std::string want = attached->layer.empty() ? std::string(kMainLayer) : attached->layer;
          src.planes = infos(planes_of(probe->layers, [&probe](const Layer& l) {
            return std::shared_ptr<const Layer>(probe, &l);
          }));
          if (!probe->find(want)) {
            std::string have;
            for (const auto& l : probe->layers) have += (have.empty() ? "" : ", ") + l.name;
            return Status::bad_input("clip " + clip.name + ": " + reader->path(probe_frame) + " has no layer '" +
                                     want + "' (it has: " + have + ")");
          }
        }
        FrameReader* r = reader.get();
        const std::string layer = attached->layer.empty() ? std::string(kMainLayer) : attached->layer;
        Node* n = node.get();
        src.fetch = [r, layer, n, clip_name = clip.name](double t) -> std::optional<host::Frame> {
          std::shared_ptr<const LayerSet> set;
          if (Status s = r->read(set, int(std::lround(t))); !s) {
            n->note_fetch_error("clip " + clip_name + ": " + s.message());
            return std::nullopt;
          }
          if (!set) return std::nullopt;
          const Layer* l = set->find(layer);
          if (!l) return std::nullopt;
          std::shared_ptr<const Layer> keep(set, l);
          host::Frame f{rgba_of_layer(keep), true, set->pixel_aspect, {}};
          f.planes = planes_of(set->layers, [&set](const Layer& x) { return std::shared_ptr<const Layer>(set, &x); });
          return f;
        };
        node_readers.emplace_back(clip.name, r);
        self->attached_.push_back(std::move(reader));
      } else {
        const bool is_source = clip.name == "Source";
        // The planes it offers: the input's layers and the earlier nodes'
        // outputs (known without rendering anything).
        src.planes = self->input_planes_;
        for (const auto& earlier : self->nodes_)
          for (const OutputLayer& o : earlier->outputs) {
            bool dup = false;
            for (const auto& pl : src.planes) dup = dup || pl.name == o.name;
            if (!dup && !o.channels.empty() && o.channels.size() <= 4) src.planes.push_back({o.name, o.channels});
          }
        if (!is_source) {
          std::shared_ptr<const Stack> probe;
          if (Status s = self->stack_before(probe, k, range.first); !s) return s;
          if (!find_layer_nocase(probe->layers, clip.name)) {
            if (clip.optional) continue;  // unconnected, as a host leaves an unplugged input
            return Status::bad_input("clip " + clip.name + " of " + fx.plugin_id + " needs a layer named '" +
                                     clip.name + "' or --clip " + clip.name + "=FILE");
          }
        }
        Node* n = node.get();
        const std::string name = clip.name;
        src.fetch = [self, k, n, name, is_source](double t) -> std::optional<host::Frame> {
          std::shared_ptr<const Stack> st;
          if (Status s = self->stack_before(st, k, t); !s) {
            n->note_fetch_error(s.message());
            return std::nullopt;
          }
          std::shared_ptr<const Layer> layer;
          if (is_source) {
            if (auto* l = st->find(st->current)) {
              layer = *l;
            } else if (st->has_input && st->current == kMainLayer && !st->layers.empty()) {
              // A file with layers and no RGBA (a key whose locks are
              // layers, say) reads as hosts read it: transparent black RGBA
              // over its frame (and any layer outside it), the layers as
              // planes; not as a missing frame, which the node would take
              // for no key.
              Roi window = st->display_window;
              for (const auto& each : st->layers) window = roi_union(window, each->image.bounds());
              auto empty = std::make_shared<Layer>();
              empty->name = kMainLayer;
              empty->channels = {"R", "G", "B", "A"};
              empty->image = Image(window, 4);
              layer = std::move(empty);
            }
          } else {
            layer = find_layer_nocase(st->layers, name);
          }
          if (!layer) {
            // Absent for the plugin (it may cope: key drawings have gaps);
            // named for the user in case the plugin then fails.
            const int frame = int(std::lround(t));
            n->note_fetch_error(st->has_input ? "no layer for clip " + name + " at frame " + std::to_string(frame)
                                              : "no file " + self->input_->path(frame) + " for frame " +
                                                    std::to_string(frame));
            return std::nullopt;
          }
          host::Frame f{rgba_of_layer(layer), true, st->pixel_aspect, {}};
          f.planes = planes_of(st->layers, [](const std::shared_ptr<const Layer>& l) { return l; });
          return f;
        };
      }
      if (Status s = fxi.connect(clip.name, std::move(src)); !s) return s;
    }
    // A --clip file the node reads at the frame rendered only (frames
    // needed: that frame alone; ShadowCaster's Background) keeps one frame,
    // not eight: frames are rendered in order, the writer has its own copy,
    // and a frame asked for again is read again. Issue 20: the plate's
    // cache was one RGBA float frame per frame rendered, up to 8, of a
    // ShadowCaster render's memory.
    if (!node_readers.empty()) {
      const double t = double(range.first);
      if (auto needed = fxi.frames_needed(t); needed) {
        for (const auto& [name, reader] : node_readers) {
          auto it = needed.value().find(name);
          bool current_only = it != needed.value().end() && !it->second.empty();
          if (current_only)
            for (const auto& [a, b] : it->second) current_only = current_only && a == t && b == t;
          if (current_only) reader->keep_frames(1);
        }
      }
    }
    // Multi-plane: all output layers at once, when the node's planes are
    // its layers (CELFX_HOST_NO_MULTIPLANE=1 turns the suite off: the
    // Output Layer choice, one render per layer). Asked once the clips are
    // connected: a plugin may answer from the planes its inputs hold.
    if (fxi.multiplane()) {
      auto comps = fxi.clip_components(range.first);
      if (!comps) return comps.status();
      const auto& all_clips = comps.value();
      auto it = all_clips.find("Output");
      if (it != all_clips.end() && !layers_spec) {
        // A third-party multi-planar plugin: a layer for each plane it
        // produces, the colour plane as the main layer.
        node->outputs.clear();
        bool colour = false;
        for (const host::PlaneInfo& pl : it->second) {
          if (pl.name.empty() && std::exchange(colour, true)) continue;  // listed twice
          node->outputs.push_back(pl.name.empty() ? OutputLayer{kMainLayer, {"R", "G", "B", "A"}}
                                                  : OutputLayer{pl.name, pl.channels});
          node->plane_names.push_back(pl.name);
          if (pl.name.empty()) node->default_output = node->outputs.size() - 1;
        }
        node->planes = !node->outputs.empty();
        if (!node->planes) node->outputs.push_back({kMainLayer, {"R", "G", "B", "A"}});
      } else {
        bool all = it != all_clips.end();
        for (const OutputLayer& o : node->outputs) {
          bool found = false;
          if (all)
            for (const host::PlaneInfo& pl : it->second)
              found = found || (pl.name == o.name && pl.channels.size() == o.channels.size());
          all = all && found;
          node->plane_names.push_back(o.name);
        }
        node->planes = all;
      }
    }
    p->nodes_.push_back(std::move(node));
  }
  dst = std::move(p);
  return Status::ok();
}

Status Pipeline::stack_before(std::shared_ptr<const Stack>& dst, size_t node, double time) {
  std::promise<std::pair<Status, std::shared_ptr<const Stack>>> promise;
  StackFuture future;
  bool mine = false;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = stacks_.find({node, time});
    if (it != stacks_.end()) {
      future = it->second;
    } else {
      future = promise.get_future().share();
      stacks_.emplace(std::make_pair(node, time), future);
      mine = true;
    }
  }
  if (mine) {
    // Built outside the lock: building renders nodes, which may fetch other
    // frames from other threads.
    std::shared_ptr<const Stack> built;
    Status s;
    try {
      s = build(built, node, time);
    } catch (const std::exception& e) {
      s = Status::error(e.what());
    }
    promise.set_value({s, built});
  }
  const auto& result = future.get();
  dst = result.second;
  return result.first;
}

Status Pipeline::build(std::shared_ptr<const Stack>& dst, size_t node, double time) {
  auto out = std::make_shared<Stack>();
  if (node == 0) {
    const int frame = int(std::lround(time));
    std::shared_ptr<const LayerSet> set;
    if (Status s = input_->read(set, frame); !s) return s;
    out->display_window = scaled(display_window_, options_.scale);
    if (set) {
      if (set->display_window != display_window_)
        return Status::bad_input(input_->path(frame) + ": frame size " + dims(set->display_window) +
                                 " differs from the first frame's " + dims(display_window_));
      out->has_input = true;
      out->pixel_aspect = set->pixel_aspect;
      out->metadata = set->metadata;
      for (const Layer& l : set->layers) out->layers.push_back(std::shared_ptr<const Layer>(set, &l));
    }
  } else {
    std::shared_ptr<const Stack> before;
    if (Status s = stack_before(before, node - 1, time); !s) return s;
    *out = *before;
    if (Status s = render_node(*out, *nodes_[node - 1], time); !s) return s;
  }
  dst = out;
  return Status::ok();
}

Status Pipeline::render_node(Stack& out, Node& node, double time) {
  std::lock_guard<std::mutex> lock(node.mutex);
  // Render time: the actions' wall time less what they spent reading files
  // (attached clips are read on demand) and in the host's copies.
  const int64_t io0 = phase_ns(Phase::Read).load() + phase_ns(Phase::Colour).load() + host::copy_nanoseconds();
  const auto t0 = std::chrono::steady_clock::now();
  struct Account {
    int64_t io0;
    std::chrono::steady_clock::time_point t0;
    ~Account() {
      const int64_t wall =
          std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
      const int64_t io = phase_ns(Phase::Read).load() + phase_ns(Phase::Colour).load() + host::copy_nanoseconds() - io0;
      phase_ns(Phase::Render).fetch_add(std::max<int64_t>(0, wall - io));
    }
  } account{io0, t0};
  host::Instance& fx = *node.instance;
  const std::string where = node.plugin_id + " (node " + std::to_string(node.index + 1) + ") at frame " +
                            frame_text(time);
  auto failed = [&](const Status& s) {
    std::string msg = where + ": " + s.message();
    const std::string fetch = node.take_fetch_error();
    if (!fetch.empty()) msg += "\n  while reading its input: " + fetch;
    return Status::error(msg, s.code() == StatusCode::Ok ? StatusCode::Failed : s.code());
  };
  auto rod = fx.region_of_definition(time, options_.scale);
  if (!rod) return failed(rod.status());
  Roi bounds = rod.value();
  if (bounds.empty()) bounds = out.display_window;
  auto add = [&out, this](const OutputLayer& o, Image image) {
    auto layer = std::make_shared<Layer>();
    layer->name = o.name;
    layer->channels = o.channels;
    layer->storage = options_.node_storage.value_or(o.storage);
    // The region of definition is a bound the node gave before rendering
    // (ShadowCaster's holds any shadow of any alpha in its Source bounds):
    // what it covers is often a fraction of it. Zero borders cost a writer
    // compression time for nothing, and a reader reads zero outside the data
    // window anyway, so they go. A layer with nothing keeps one pixel, as an
    // EXR data window cannot be empty: inside the frame where it can be, so
    // that it does not stretch the file's window to a corner of the region.
    if (!options_.keep_data_window) {
      const Roi covered = nonzero_bounds(image.cview());
      const Roi in_frame = roi_intersection(image.bounds(), out.display_window);
      const Roi& b = in_frame.empty() ? image.bounds() : in_frame;
      const Roi keep = covered.empty() ? Roi(b.x1, b.y1, b.x1 + 1, b.y1 + 1) : covered;
      // Image::crop, which gives back the memory it leaves as rows move (a
      // copy would hold the kept pixels twice, beside the whole output).
      image.crop(keep);
    }
    layer->image = std::move(image);
    if (std::find(out.node_outputs.begin(), out.node_outputs.end(), o.name) == out.node_outputs.end())
      out.node_outputs.push_back(o.name);
    out.put(std::move(layer));
  };
  if (node.planes) {
    // One render action for every layer, each into an image of its own
    // channel count.
    std::vector<Image> images;
    std::vector<std::pair<std::string, ImageView>> planes;
    images.reserve(node.outputs.size());
    for (const OutputLayer& o : node.outputs) images.emplace_back(bounds, int(o.channels.size()));
    for (size_t i = 0; i < node.outputs.size(); ++i) planes.emplace_back(node.plane_names[i], images[i].view());
    if (auto r = fx.render_planes(time, options_.scale, bounds, planes); !r) return failed(r.status());
    for (size_t i = 0; i < node.outputs.size(); ++i) add(node.outputs[i], std::move(images[i]));
    out.current = node.outputs[node.default_output].name;
    return Status::ok();
  }
  for (size_t i = 0; i < node.outputs.size(); ++i) {
    const OutputLayer& o = node.outputs[i];
    if (node.has_layer_choice)
      if (Status s = fx.set_value(kCelfxParamOutputLayer, int(i)); !s) return failed(s);
    Image rgba(bounds, 4);
    if (auto r = fx.render(time, options_.scale, bounds, rgba.view()); !r) return failed(r.status());
    if (o.channels.size() == 4) {
      add(o, std::move(rgba));
    } else {
      Image img(bounds, int(o.channels.size()));
      for (int y = bounds.y1; y < bounds.y2; ++y)
        for (int x = bounds.x1; x < bounds.x2; ++x)
          for (size_t c = 0; c < o.channels.size(); ++c) img.pixel(x, y)[c] = rgba.pixel(x, y)[c];
      add(o, std::move(img));
    }
  }
  if (node.has_layer_choice)
    if (Status s = fx.set_value(kCelfxParamOutputLayer, int(node.default_output)); !s) return failed(s);
  out.current = node.outputs[node.default_output].name;
  return Status::ok();
}

Status Pipeline::evaluate(std::shared_ptr<const Stack>& dst, int frame) {
  return stack_before(dst, nodes_.size(), double(frame));
}

void Pipeline::forget_far_from(int frame) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = stacks_.begin(); it != stacks_.end();) {
    const bool ready = it->second.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    // Stacks after the last node are what evaluate() hands out, and no node
    // fetches them: once handed out (and copied for the writer) they go, so
    // a frame's outputs are not held twice.
    const bool final_stack = it->first.first == nodes_.size();
    if (ready && (final_stack || std::fabs(it->first.second - frame) > kKeepFrames))
      it = stacks_.erase(it);
    else
      ++it;
  }
}

std::vector<std::string> Pipeline::shared_work() const {
  std::vector<std::string> out;
  for (const auto& n : nodes_)
    if (!n->shared_work.empty()) out.push_back(n->plugin_id + ": " + n->shared_work);
  return out;
}

Status Pipeline::begin_sequence(int first, int last) {
  for (const auto& n : nodes_)
    if (auto r = n->instance->begin_sequence(first, last, 1.0, options_.scale); !r)
      return Status::error("node " + std::to_string(n->index + 1) + " (" + n->plugin_id +
                               "): Begin Sequence Render: " + r.status().message(),
                           r.status().code());
  return Status::ok();
}

Status Pipeline::end_sequence(int first, int last) {
  Status first_error = Status::ok();
  for (const auto& n : nodes_)  // every node, even after one fails
    if (auto r = n->instance->end_sequence(first, last, 1.0, options_.scale); !r && first_error)
      first_error = Status::error("node " + std::to_string(n->index + 1) + " (" + n->plugin_id +
                                      "): End Sequence Render: " + r.status().message(),
                                  r.status().code());
  return first_error;
}

Status Pipeline::compute_shared_work(int first, int last) {
  for (const auto& n : nodes_) {
    if (n->shared_work.empty()) continue;
    const std::string where = "node " + std::to_string(n->index + 1) + " (" + n->plugin_id + "): " + n->shared_work;
    if (auto r = n->instance->begin_sequence(first, last, 1.0, options_.scale); !r)
      return Status::error(where + ": " + r.status().message(), r.status().code());
    // The first frame is rendered (and dropped): OFX lets a node fetch its
    // inputs only in the render action (Natron recurses otherwise; our
    // strict host refuses), so a node told the range in Begin Sequence
    // Render does the work over all of it in its first render.
    std::shared_ptr<const Stack> dropped;
    if (Status s = stack_before(dropped, n->index + 1, double(first)); !s)
      return Status::error(where + ": frame " + std::to_string(first) + ": " + s.message(), s.code());
    if (auto r = n->instance->end_sequence(first, last, 1.0, options_.scale); !r)
      return Status::error(where + ": " + r.status().message(), r.status().code());
  }
  return Status::ok();
}

}  // namespace celfx::runner
