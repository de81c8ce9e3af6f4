// SPDX-License-Identifier: Apache-2.0
#pragma once
// The effect description: everything a node declares about itself, once.
//
// One EffectDesc drives both the OFX plugin (ofx_support/plugin turns it into
// descriptors, clips and parameters) and everything that hosts it (`celfx`
// reads it back through OFX). Nothing here knows OFX.
//
// Coordinates are the canonical pixel frame (core/image/roi.h) scaled by the
// render scale: a render at scale 0.5 sees images and regions half as large.
// Parameters marked `spatial()` are declared in full-resolution pixels and are
// handed to render already multiplied by the render scale, so effect code
// never scales a parameter itself.

#include <array>
#include <cfloat>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/image/image.h"
#include "core/status.h"

namespace celfx {

enum class Components { RGBA, RGB, Alpha };

/// An input clip. clips[0] of an effect is its primary input and is named
/// "Source" so that every node works in the Filter context.
struct ClipDesc {
  std::string name;
  std::string label;
  std::string hint;
  bool optional = false;
  std::vector<Components> components = {Components::RGBA};
  bool temporal = false;  ///< reads frames other than the one rendered
  bool is_mask = false;
  /// Layers of this clip the node reads with Inputs::fetch_layer besides its
  /// main image: names, or patterns with a trailing '*' ("lock*"). A host
  /// with the multi-plane extension is told the node needs those of the
  /// clip's planes that match; others give fetch_layer's fallback.
  std::vector<std::string> layers;
};

enum class ParamType { Double, Int, Bool, Choice, Double2D, Double3D, RGB, RGBA, String, File };

/// How a spatial parameter relates to the image (drives render-scale and host
/// overlays): a size (`X`, `XY`) scales, a position (`XYAbsolute`) scales too
/// but hosts draw it as a point.
enum class Spatial { None, Size, Position };
/// The axis of a one-dimensional spatial parameter: a width or x position
/// (`X`, `XAbsolute`, scaled by the render scale in x) or a height or y
/// position (`Y`, `YAbsolute`, scaled in y).
enum class Axis { X, Y };

/// One typed parameter. Build with the named constructors and chain the
/// optional settings:
///   ParamDesc::real(kSize, "Size", 2.0).range(0, 1000).display(0, 100)
///       .spatial().hint("Standard deviation of the Gaussian, in pixels")
struct ParamDesc {
  std::string name;   ///< script name: a constant in the node's schema
  std::string label;
  std::string hint;
  std::string page = "Controls";
  ParamType type = ParamType::Double;
  std::array<double, 4> default_value{0, 0, 0, 0};
  std::string default_string;
  double min = -DBL_MAX, max = DBL_MAX;
  double display_min = -DBL_MAX, display_max = DBL_MAX;
  std::vector<std::string> options;  ///< Choice: option labels, index = value
  Spatial spatial_kind = Spatial::None;
  Axis axis = Axis::X;  ///< one-dimensional spatial parameters only
  bool animates = true;
  bool secret = false;

  static ParamDesc real(std::string name, std::string label, double def);
  static ParamDesc integer(std::string name, std::string label, int def);
  static ParamDesc boolean(std::string name, std::string label, bool def);
  static ParamDesc choice(std::string name, std::string label, std::vector<std::string> options, int def = 0);
  static ParamDesc real2d(std::string name, std::string label, double x, double y);
  static ParamDesc real3d(std::string name, std::string label, double x, double y, double z);
  static ParamDesc rgb(std::string name, std::string label, double r, double g, double b);
  static ParamDesc rgba(std::string name, std::string label, double r, double g, double b, double a);
  static ParamDesc string(std::string name, std::string label, std::string def = "");
  static ParamDesc file(std::string name, std::string label, std::string def = "");

  ParamDesc& range(double lo, double hi) { min = lo; max = hi; return *this; }
  ParamDesc& display(double lo, double hi) { display_min = lo; display_max = hi; return *this; }
  ParamDesc& with_hint(std::string h) { hint = std::move(h); return *this; }
  ParamDesc& on_page(std::string p) { page = std::move(p); return *this; }
  ParamDesc& spatial(Spatial s = Spatial::Size) { spatial_kind = s; return *this; }
  /// A spatial parameter measured along y (a height, a y position).
  ParamDesc& vertical() { axis = Axis::Y; return *this; }
  ParamDesc& not_animated() { animates = false; return *this; }
  ParamDesc& hidden() { secret = true; return *this; }

  /// Number of components: 1, 2, 3 or 4 (0 for string types).
  int dimension() const;
  bool is_string() const { return type == ParamType::String || type == ParamType::File; }
};

/// How a host should store an output layer when it writes it to a file:
/// half for colour and mattes (what Nuke's Write defaults to), float for
/// geometric data (normals, heights, vectors, depth). `celfx -d` overrides it.
enum class LayerStorage { Half, Float };

/// One output layer an effect can produce, e.g. {"shadow", {"R","G","B","A"}}.
struct OutputLayerDesc {
  std::string name;
  std::vector<std::string> channels = {"R", "G", "B", "A"};
  std::string label;
  LayerStorage storage = LayerStorage::Half;
};

enum class ThreadSafety { Unsafe, InstanceSafe, FullySafe };
enum class SequentialRender { Never, Always, IfNeeded };

struct EffectDesc {
  std::string id;     ///< "org.celfx.ShadowCaster"
  std::string label;  ///< "ShadowCaster"
  std::string group = "celfx";
  std::string help;
  unsigned version_major = 1, version_minor = 0;
  std::vector<ClipDesc> clips;        ///< clips[0] is "Source"
  std::vector<ParamDesc> params;
  std::vector<OutputLayerDesc> outputs;  ///< outputs[default_output] shown by default
  int default_output = 0;
  ThreadSafety thread_safety = ThreadSafety::FullySafe;
  SequentialRender sequential = SequentialRender::Never;
  bool supports_tiles = true;
  bool temporal_access = false;  ///< any clip reads other frames

  const ParamDesc* find_param(std::string_view name) const;
  const ClipDesc* find_clip(std::string_view name) const;
  /// Several output layers, or a clip reading named layers: the adapter
  /// declares such a node multi-planar to hosts with the plane suite.
  bool wants_planes() const;
  /// Checks the description is coherent (unique names, none of `reserved`
  /// (the names a host adapter adds itself), first clip "Source", defaults
  /// inside ranges, at least one output). A plugin's describe fails with
  /// this message rather than publish a broken node.
  Status validate(const std::vector<std::string>& reserved = {}) const;
};

/// Layer name fetch_layer() takes as "the clip's main image" (its RGBA).
inline constexpr const char* kClipColourLayer = "";

/// Parameter values evaluated at one time, spatial ones already scaled.
class ParamValues {
 public:
  struct Value {
    std::array<double, 4> v{0, 0, 0, 0};
    std::string s;
  };
  void set(const std::string& name, Value value) { values_[name] = std::move(value); }

  /// Throws Error naming the parameter when it is missing.
  const Value& at(std::string_view name) const;
  double real(std::string_view name, int component = 0) const { return at(name).v[size_t(component)]; }
  int integer(std::string_view name, int component = 0) const;
  bool boolean(std::string_view name) const { return at(name).v[0] != 0.0; }
  int choice(std::string_view name) const { return integer(name); }
  std::array<double, 4> vec(std::string_view name) const { return at(name).v; }
  const std::string& string(std::string_view name) const { return at(name).s; }

 private:
  std::map<std::string, Value, std::less<>> values_;
};

/// An input image fetched from a host; keeps the host's image alive (and
/// releases it) for as long as the object lives.
struct InputImage {
  ConstImageView view;  ///< 4 channels for RGBA clips, 1 for Alpha
  std::shared_ptr<void> holder;
  bool premultiplied = true;
};

/// What an effect can ask of its host while it runs an action.
class Inputs {
 public:
  virtual ~Inputs() = default;
  virtual bool connected(std::string_view clip) const = 0;
  /// The clip's image at `time` over at least `region` (render-scaled
  /// pixels); std::nullopt when the clip is unconnected or the host has no
  /// frame there (e.g. a key-drawing sequence with gaps).
  virtual std::optional<InputImage> fetch(std::string_view clip, double time, const Roi& region) const = 0;
  /// The clip's region of definition at `time`, render-scaled; empty when unconnected.
  virtual Roi region_of_definition(std::string_view clip, double time) const = 0;
  /// First and last frame the clip has.
  virtual std::pair<double, double> frame_range(std::string_view clip) const = 0;

  /// Names of the layers (planes) the host offers on `clip` besides its main
  /// image, e.g. {"Lines", "Hair", "lock1"}; empty when the host offers none
  /// (no multi-plane support, or a clip without extra layers).
  virtual std::vector<std::string> layers(std::string_view /*clip*/) const { return {}; }
  /// Layer `layer` of the clip (its channels as the file has them, 1 to 4);
  /// with `layer` empty (kClipColourLayer), or when the host offers no such
  /// layer, the clip's main image as fetch() gives it (`fell_back` then says
  /// so when non-null). std::nullopt as for fetch().
  virtual std::optional<InputImage> fetch_layer(std::string_view clip, std::string_view /*layer*/, double time,
                                                const Roi& region, bool* fell_back = nullptr) const {
    if (fell_back) *fell_back = true;
    return fetch(clip, time, region);
  }
};

/// Everything an action is evaluated at.
struct ActionContext {
  double time = 0;
  double render_scale_x = 1, render_scale_y = 1;
  const ParamValues* params = nullptr;
  const Inputs* inputs = nullptr;
  int nthreads = 0;  ///< 0 = as many as the host allows
  /// The project (the host's frame: kOfxImageEffectPropProjectOffset and
  /// ProjectSize), render-scaled pixels; empty when the host gives none.
  Roi project;
  /// The parameters at another time (animated ones take their value there),
  /// spatial ones scaled as `params`; unset where the caller has no host
  /// (then values_at gives `params`). Throws Error as reading `params` does.
  std::function<ParamValues(double time)> params_at;
  ParamValues values_at(double t) const { return params_at ? params_at(t) : *params; }
};

struct RenderContext : ActionContext {
  Roi window;  ///< pixels to write, render-scaled
  std::function<bool()> aborted = [] { return false; };
  std::function<void(double)> progress = [](double) {};
  /// Tells the user something that is not an error (e.g. "no EGL device:
  /// rendering on the CPU"); hosts show it as a warning.
  std::function<void(const std::string&)> warn = [](const std::string&) {};
  /// Records something for whoever watches closely (which code path ran,
  /// what a solver reached); hosts keep it as a log message (`celfx -v`
  /// prints it), never in the user's way.
  std::function<void(const std::string&)> log = [](const std::string&) {};
};

using RoiMap = std::map<std::string, Roi, std::less<>>;
using FramesMap = std::map<std::string, std::vector<std::pair<double, double>>, std::less<>>;

/// One instance of a node. Methods may be called concurrently from several
/// host threads (effects declare FullySafe unless they say otherwise), so an
/// effect keeps no per-render state in members without a lock.
class Effect {
 public:
  virtual ~Effect() = default;

  /// Region the output covers. Default: the Source clip's.
  virtual Roi region_of_definition(const ActionContext& ctx) const;
  /// Input regions needed to render `window`. Default: `window` for every clip.
  virtual void regions_of_interest(const ActionContext& ctx, const Roi& window, RoiMap& rois) const;
  /// Frame ranges needed of each clip. Default: the rendered frame only.
  virtual void frames_needed(const ActionContext& ctx, FramesMap& frames) const;
  /// When the output equals a clip unchanged, its name (and the time to take
  /// it from); std::nullopt otherwise. Default: never.
  virtual std::optional<std::pair<std::string, double>> identity(const ActionContext& ctx, const Roi& window,
                                                                 const std::string& layer) const;
  /// Writes output layer `layer` over ctx.window into `dst` (bounds hold the
  /// window; channels = the layer's channel count, packed first into RGBA).
  /// Throws Error with a message naming what was wrong.
  virtual void render(const RenderContext& ctx, const std::string& layer, ImageView dst) = 0;
  /// Writes every layer of `layers` (name, destination as for render()) in
  /// one go, so that work they share is done once. Default: render() once
  /// per layer, in order. Hosts with the multi-plane extension (and `celfx`)
  /// call this once per frame with every layer they want.
  virtual void render_layers(const RenderContext& ctx, const std::vector<std::pair<std::string, ImageView>>& layers) {
    for (const auto& [name, dst] : layers) render(ctx, name, dst);
  }

  virtual void begin_sequence(double /*first*/, double /*last*/) {}
  virtual void end_sequence() {}
  /// A parameter changed in the host's UI or by the plugin itself.
  virtual void changed(const std::string& /*param*/, const ParamValues& /*values*/) {}
};

/// How a bundle publishes a node: its description and an instance factory.
struct EffectFactory {
  std::function<EffectDesc()> describe;
  std::function<std::unique_ptr<Effect>()> create;
};

}  // namespace celfx
