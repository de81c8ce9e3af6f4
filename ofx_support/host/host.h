// SPDX-License-Identifier: Apache-2.0
#pragma once
// celfx::host — a small, strict OpenFX image-effect host.
//
// It finds bundles, loads and describes plugins, creates instances, feeds
// their input clips from caller-supplied frames and runs every image-effect
// action. It is what `celfx` (the command-line runner) and the conformance
// tests use to drive OFX plugins, ours and third-party ones alike.
//
//   celfx::host::PluginCache cache;
//   cache.scan_default();                        // OFX_PLUGIN_PATH, /usr/OFX/Plugins
//   for (auto& d : cache.diagnostics()) std::cerr << d << "\n";
//   celfx::host::Plugin* p = cache.find("org.celfx.ShadowCaster");
//   auto inst = p->create_instance();            // General context preferred, else Filter
//   if (!inst) { std::cerr << inst.status().message(); return 1; }
//   Instance& fx = *inst.value();
//   fx.connect("Source", ClipSource::still(image));
//   fx.set_value("size", 4.0);
//   fx.set_key("angle", 10, 45.0);
//   celfx::Image out(fx.region_of_definition(10, 1.0).value(), 4);
//   Status s = fx.render(10, 1.0, out.bounds(), out.view()).status();
//
// Coordinates. Regions handed in and out as celfx::Roi are render-scaled
// pixels (the frame celfx core works in, see core/image/roi.h); RectD values
// are OFX canonical coordinates. With pixel aspect ratio `par` and render
// scale `s`: pixel x = canonical x * s / par, pixel y = canonical y * s.
//
// Errors. No call throws across this API except Result::value() on a failed
// result (HostError). A failed action's message names the plugin, the action
// and quotes every message the plugin posted while it ran.
//
// Threads. render(), region_of_definition(), regions_of_interest(),
// is_identity() and frames_needed() may be called from several threads at
// once on one instance; the host serialises render calls itself when the
// plugin is not FullySafe (InstanceSafe: per instance; Unsafe: per plugin).
// Every other Instance call must come from one thread at a time.
//
// Lifetimes. A Plugin lives as long as its PluginCache; an Instance keeps its
// plugin's binary loaded, so it may outlive the cache (OfxActionUnload and
// dlclose run when the last user is gone).

#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/image/image.h"
#include "core/image/roi.h"
#include "core/status.h"

namespace celfx::host {

// ---------------------------------------------------------------------------
// Results and errors

/// Thrown only by Result<T>::value() when the result failed.
class HostError : public std::runtime_error {
 public:
  HostError(const std::string& message, int ofx_status) : std::runtime_error(message), ofx_status_(ofx_status) {}
  /// The kOfxStat* code behind the failure (kOfxStatFailed, kOfxStatErrMemory, ...).
  int ofx_status() const { return ofx_status_; }

 private:
  int ofx_status_;
};

/// What an action produced: a Status (ok or failed, with a message), the raw
/// kOfxStat* code the plugin returned, and on success a value.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value, int ofx_status = 0) : value_(std::move(value)), ofx_status_(ofx_status) {}  // NOLINT
  static Result failure(celfx::Status status, int ofx_status) {
    Result r;
    r.status_ = std::move(status);
    r.ofx_status_ = ofx_status;
    return r;
  }
  bool ok() const { return status_.is_ok(); }
  explicit operator bool() const { return ok(); }
  const celfx::Status& status() const { return status_; }
  int ofx_status() const { return ofx_status_; }
  /// The value; throws HostError carrying the status message when failed.
  T& value() {
    check();
    return *value_;
  }
  const T& value() const {
    check();
    return *value_;
  }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() { return value(); }
  const T& operator*() const { return value(); }

 private:
  Result() = default;
  void check() const {
    if (!ok() || !value_) throw HostError(status_.message(), ofx_status_);
  }
  std::optional<T> value_;
  celfx::Status status_;
  int ofx_status_ = 0;
};

/// Result of an action that returns nothing but its status.
template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(celfx::Status status, int ofx_status) : status_(std::move(status)), ofx_status_(ofx_status) {}
  static Result failure(celfx::Status status, int ofx_status) { return Result(std::move(status), ofx_status); }
  bool ok() const { return status_.is_ok(); }
  explicit operator bool() const { return ok(); }
  const celfx::Status& status() const { return status_; }
  int ofx_status() const { return ofx_status_; }
  /// Throws HostError when failed.
  void value() const {
    if (!ok()) throw HostError(status_.message(), ofx_status_);
  }

 private:
  celfx::Status status_;
  int ofx_status_ = 0;
};

using ActionResult = Result<void>;

// ---------------------------------------------------------------------------
// Geometry

/// A rectangle in OFX canonical coordinates (doubles, y up).
struct RectD {
  double x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  bool empty() const { return x2 <= x1 || y2 <= y1; }
  friend bool operator==(const RectD& a, const RectD& b) {
    return a.x1 == b.x1 && a.y1 == b.y1 && a.x2 == b.x2 && a.y2 == b.y2;
  }
};

/// Canonical → render-scaled pixels, rounded outwards (floor/ceil).
Roi to_pixels(const RectD& r, double scale_x, double scale_y, double par = 1.0);
/// Render-scaled pixels → canonical.
RectD to_canonical(const Roi& r, double scale_x, double scale_y, double par = 1.0);

using RoiMap = std::map<std::string, Roi, std::less<>>;
using FramesMap = std::map<std::string, std::vector<std::pair<double, double>>, std::less<>>;

// ---------------------------------------------------------------------------
// Messages posted by plugins (message suite v1/v2), and host warnings

enum class MessageType { Fatal, Error, Warning, Message, Log, Question };

struct Message {
  MessageType type = MessageType::Message;
  std::string id;    ///< the plugin's messageId (may be empty)
  std::string text;  ///< already formatted
  bool persistent = false;  ///< posted with setPersistentMessage
  /// true when the host itself wrote it, about something the plugin did
  /// (unknown property set, image not released, ...); the text says what.
  bool from_host = false;
};

/// "error", "warning", ... — for printing.
const char* to_string(MessageType type);

/// Called for every message as it arrives (from any thread), with the id of
/// the plugin that posted it.
using MessageCallback = std::function<void(const std::string& plugin_id, const Message& message)>;

// ---------------------------------------------------------------------------
// What a plugin declares

/// One plugin found in a bundle; filled from OfxGetPlugin and OfxActionDescribe.
struct PluginInfo {
  std::string id;  ///< pluginIdentifier
  unsigned version_major = 0, version_minor = 0;
  int api_version = 0;
  std::string label, group, description;
  std::string bundle_path;  ///< .../Name.ofx.bundle
  std::string binary_path;  ///< .../Name.ofx.bundle/Contents/Linux-x86-64/Name.ofx
  std::vector<std::string> contexts;  ///< kOfxImageEffectContext* strings, as declared
  bool supports_context(std::string_view context) const;
};

struct ClipInfo {
  std::string name, label;
  bool optional = false;
  bool is_mask = false;
  bool temporal = false;  ///< kOfxImageEffectPropTemporalClipAccess on the clip
  bool supports_tiles = true;
  std::vector<std::string> components;  ///< kOfxImageComponent* strings
  std::string field_extraction;
};

struct ParamInfo {
  std::string name;
  std::string type;  ///< kOfxParamType* string
  std::string label, hint, script_name;
  std::string parent;  ///< kOfxParamPropParent (a group), empty at top level
  std::string page;    ///< the Page param listing it (or one of its groups), empty if none
  int dimension = 0;   ///< components of the value: 1..4, 1 for strings, 0 for group/page/button
  std::array<double, 4> default_value{0, 0, 0, 0};
  std::string default_string;  ///< String and Custom params
  std::array<double, 4> min{0, 0, 0, 0}, max{0, 0, 0, 0};
  std::array<double, 4> display_min{0, 0, 0, 0}, display_max{0, 0, 0, 0};
  bool has_range = false;  ///< min/max/display values are meaningful (numeric types)
  std::vector<std::string> options;   ///< Choice
  std::vector<std::string> children;  ///< Page: kOfxParamPropPageChild
  std::string double_type;            ///< kOfxParamPropDoubleType (double types)
  std::string string_mode;            ///< kOfxParamPropStringMode (String)
  bool secret = false;
  bool animates = false;
  bool enabled = true;
  bool evaluate_on_change = true;
  bool is_string() const;   ///< String or Custom
  bool is_integer() const;  ///< Integer, Integer2D/3D, Boolean, Choice
  bool has_value() const;   ///< not Group / Page / PushButton
};

/// Everything DescribeInContext produced.
struct EffectDescriptor {
  std::string context;
  std::vector<ClipInfo> clips;  ///< in definition order (Output included)
  std::vector<ParamInfo> params;  ///< in definition order
  std::string thread_safety;      ///< kOfxImageEffectRender{Unsafe,InstanceSafe,FullySafe}
  bool host_frame_threading = false;
  bool single_instance = false;
  bool supports_tiles = true;
  bool supports_multi_resolution = true;
  bool temporal_clip_access = false;
  bool supports_multiple_clip_depths = false;
  bool supports_multiple_clip_pars = false;
  int sequential_render = 0;  ///< 0 never needed, 1 required, 2 if possible
  std::string grouping;
  std::vector<std::string> pixel_depths;  ///< kOfxBitDepth* strings
  std::vector<std::string> clip_preferences_slave_params;
  /// kFnOfxImageEffectPropMultiPlanar: the plugin answers GetClipComponents
  /// and renders several planes in one render action (render_planes()).
  bool multi_planar = false;
  int pass_through_components = 0;  ///< kFnOfxImageEffectPropPassThroughComponents
  const ClipInfo* find_clip(std::string_view name) const;
  const ParamInfo* find_param(std::string_view name) const;
};

// ---------------------------------------------------------------------------
// Parameter values

enum class Interpolation { Constant, Linear, Smooth };

/// A value for any parameter type: up to 4 numbers (doubles; ints, booleans
/// and choice indices as whole numbers) or a string.
struct ParamValue {
  std::array<double, 4> v{0, 0, 0, 0};
  int count = 0;  ///< numbers given
  std::string s;
  bool is_string = false;

  ParamValue() = default;
  ParamValue(double x) : v{x, 0, 0, 0}, count(1) {}                 // NOLINT
  ParamValue(int x) : v{double(x), 0, 0, 0}, count(1) {}            // NOLINT
  ParamValue(bool x) : v{x ? 1.0 : 0.0, 0, 0, 0}, count(1) {}       // NOLINT
  ParamValue(const char* x) : s(x ? x : ""), is_string(true) {}     // NOLINT
  ParamValue(std::string x) : s(std::move(x)), is_string(true) {}   // NOLINT
  ParamValue(std::initializer_list<double> xs);                     // NOLINT
  static ParamValue numbers(const double* xs, int n);
  double operator[](int i) const { return v[size_t(i)]; }
};

// ---------------------------------------------------------------------------
// Input clips

/// One frame a ClipSource hands the host: a full-resolution (render scale 1)
/// image whose bounds are in canonical pixels (its region of definition);
/// 4 channels (RGBA), 3 (RGB, alpha 1 is added) or 1 (alpha).
/// A plane of a clip besides its colour image (an OpenEXR layer): its name
/// and its 1 to 4 channel names.
struct PlaneInfo {
  std::string name;
  std::vector<std::string> channels;
};

/// One plane of a Frame: `image` has channels.size() channels, bounds as
/// for Frame::image.
struct FramePlane {
  PlaneInfo info;
  std::shared_ptr<const celfx::Image> image;
};

struct Frame {
  std::shared_ptr<const celfx::Image> image;
  bool premultiplied = true;
  double pixel_aspect = 1.0;
  /// The frame's other planes, handed to multi-planar plugins through
  /// clipGetImagePlane (by name; a plane missing here → kOfxStatFailed).
  std::vector<FramePlane> planes;
};

/// Where an input clip's frames come from. `fetch` may be called from several
/// threads at once and must then be thread-safe; it returns std::nullopt when
/// there is no frame at that time (the plugin then gets kOfxStatFailed from
/// clipGetImage, as the spec says for an image that is not available).
struct ClipSource {
  std::function<std::optional<Frame>(double time)> fetch;
  double first_frame = 0, last_frame = 0;  ///< the clip's frame range
  double frame_rate = 24;
  /// The region of definition at a time, in canonical coordinates; when
  /// unset, the bounds of the frame fetch() returns (none → empty).
  std::function<std::optional<RectD>(double time)> rod;
  /// Components the frames have ("OfxImageComponentRGBA" or
  /// "OfxImageComponentAlpha"); the default is what still() and sequence()
  /// see in their first image, RGBA otherwise.
  std::string components;
  bool premultiplied = true;  ///< reported as the clip's premultiplication
  /// The planes the clip offers besides colour (its planes-present property,
  /// kFnOfxImageEffectPropComponentsPresent); each frame's Frame::planes
  /// holds their pixels.
  std::vector<PlaneInfo> planes;

  /// The same image at every time in [first, last].
  static ClipSource still(std::shared_ptr<const celfx::Image> image, double first = 0, double last = 0,
                          bool premultiplied = true);
  /// frames[i] at time first + i; no frame elsewhere; null entries are gaps.
  static ClipSource sequence(std::vector<std::shared_ptr<const celfx::Image>> frames, double first = 0,
                             bool premultiplied = true);
};

/// How the host lays out the input images it hands a plugin (for tests of
/// plugins' handling of bounds and rowBytes).
struct ImageLayout {
  /// RoiClipped: bounds = the region asked for (or the plugin's RoI) ∩ RoD,
  /// as hosts do for tiled renders. Whole: bounds = the clip's whole RoD.
  enum class Bounds { RoiClipped, Whole } bounds = Bounds::RoiClipped;
  int margin = 0;          ///< grow the bounds by this many pixels (still clipped to the RoD)
  int row_padding = 0;     ///< extra bytes at the end of every row
  bool top_down = false;   ///< store rows top-down: negative rowBytes
};

struct ClipPreferences {
  struct Clip {
    std::string components;  ///< kOfxImageComponent*
    std::string depth;       ///< kOfxBitDepth*
    double pixel_aspect = 1.0;
  };
  std::map<std::string, Clip, std::less<>> clips;  ///< every clip, Output included
  std::string output_premultiplication;            ///< kOfxImageOpaque / PreMultiplied / UnPreMultiplied
  double frame_rate = 24;
  bool continuous_samples = false;
  bool frame_varying = false;
  std::string field_order;
};

struct Identity {
  std::string clip;  ///< the input clip the output equals
  double time = 0;   ///< at this time
};

// ---------------------------------------------------------------------------
// Instances

class Plugin;
namespace detail {
struct InstanceState;
struct PluginState;
}  // namespace detail

/// One effect instance in one context.
class Instance {
 public:
  ~Instance();  ///< runs kOfxActionDestroyInstance
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  const std::string& plugin_id() const;
  const std::string& context() const;
  const EffectDescriptor& descriptor() const;

  // --- clips
  /// Connects an input clip (replacing any previous source). Fails for an
  /// unknown clip or the Output clip. Clip preferences are re-run lazily.
  celfx::Status connect(const std::string& clip, ClipSource source);
  celfx::Status disconnect(const std::string& clip);
  bool connected(const std::string& clip) const;
  /// Layout of the input images handed to the plugin (default: RoiClipped, tight).
  void set_image_layout(const ImageLayout& layout);
  /// When on, render() first fills the window with a NaN pattern and, after
  /// the plugin returns, posts a host warning counting the pixels it left
  /// unwritten (they stay NaN). Off by default.
  void set_check_output(bool on);
  /// Strict mode: the host behaves as the strictest real hosts may, so that
  /// tests catch what a rich host forgives.
  ///  - Images only inside the render action: a plugin that calls
  ///    clipGetImage in any other action (Natron answers such a fetch by
  ///    asking for the region of definition again, and recurses) gets no
  ///    image, and that action fails with a message naming the clip.
  ///  - Pixels only inside the declared regions of interest: an input image
  ///    holds its clip's RoI for the render (the render window when the
  ///    plugin declared none) and nothing more, whatever region is asked.
  ///    A render that asks for a region outside its declared RoI gets no
  ///    image, and fails naming the clip.
  ///  - Renders cut into 2D tiles of uneven sizes (some one pixel wide,
  ///    none dividing the frame), each with its own GetRegionsOfInterest and
  ///    Render, in a random order seeded by `seed` (and the time), from
  ///    several threads at once (for plugins that support tiles and declare
  ///    FullySafe; others get one tile, the whole window).
  ///  - Each tile renders into its own output buffer, filled with a NaN
  ///    pattern with a guard band around the tile: a pixel of the render
  ///    window left unwritten, or one written outside it, fails the render
  ///    with a message naming the clip and the window.
  /// Off by default; `celfx` turns it on with CELFX_HOST_STRICT=1.
  void set_strict(bool on, uint32_t seed = 22);

  // --- parameters
  /// Makes the parameter constant at `value` (deleting its keys). Numbers are
  /// clamped to the declared min/max; a Choice index out of range, a wrong
  /// kind of value or an unknown name fails.
  celfx::Status set_value(const std::string& param, const ParamValue& value);
  /// Adds (or replaces) a key. Doubles interpolate with `interp` between this
  /// key and the next; integers, booleans, choices and strings step. Values
  /// before the first key / after the last are the first / last key's.
  celfx::Status set_key(const std::string& param, double time, const ParamValue& value,
                        Interpolation interp = Interpolation::Linear);
  celfx::Status delete_keys(const std::string& param);
  /// The value at `time`, as paramGetValueAtTime gives it to the plugin.
  Result<ParamValue> value(const std::string& param, double time) const;
  std::vector<double> key_times(const std::string& param) const;

  // --- actions (every one returns the plugin's status; see the file comment)
  /// kOfxImageEffectActionGetRegionOfDefinition, canonical coordinates.
  Result<RectD> region_of_definition_canonical(double time, double scale = 1.0);
  /// The same, in render-scaled pixels.
  Result<Roi> region_of_definition(double time, double scale = 1.0);
  /// kOfxImageEffectActionGetRegionsOfInterest for a render-scaled window;
  /// pixel RoIs per input clip.
  Result<RoiMap> regions_of_interest(double time, double scale, const Roi& window);
  /// kOfxImageEffectActionGetFramesNeeded: frame ranges per input clip.
  Result<FramesMap> frames_needed(double time);
  /// kOfxImageEffectActionIsIdentity: std::nullopt when the plugin renders.
  Result<std::optional<Identity>> is_identity(double time, double scale, const Roi& window);
  /// kOfxImageEffectActionGetClipPreferences (the host's defaults applied).
  Result<ClipPreferences> clip_preferences();
  /// kOfxImageEffectActionGetTimeDomain (General context); the union of the
  /// inputs' frame ranges when the plugin does not answer.
  Result<std::pair<double, double>> time_domain();
  ActionResult begin_sequence(double first, double last, double step = 1.0, double scale = 1.0,
                              bool interactive = false);
  ActionResult end_sequence(double first, double last, double step = 1.0, double scale = 1.0,
                            bool interactive = false);
  /// kOfxImageEffectActionRender of `window` (render-scaled pixels) into
  /// `output`, which the caller owns and whose bounds must contain the window
  /// (4 channels, or 1 when the Output clip is Alpha). The host calls
  /// GetRegionsOfInterest first. For a plugin without tile support the whole
  /// RoD is rendered into a scratch image and the window copied out.
  ActionResult render(double time, double scale, const Roi& window, celfx::ImageView output);
  /// Planes a multi-planar plugin produces and needs, per clip (Output
  /// included): kFnOfxImageEffectActionGetClipComponents, plane strings
  /// decoded to names and channels (the colour plane is named "").
  Result<std::map<std::string, std::vector<PlaneInfo>, std::less<>>> clip_components(double time);
  /// One render action for several output planes: `planes` pairs a plane
  /// (its name, "" for colour) with the image to fill (channels = the
  /// plane's as GetClipComponents declared them, 4 for colour; bounds holding
  /// the window). Fails without calling the plugin when it is not
  /// multi-planar, when a plane is not one it declared on Output, or when
  /// multi-plane is off for this instance (set_multiplane).
  ActionResult render_planes(double time, double scale, const Roi& window,
                             const std::vector<std::pair<std::string, celfx::ImageView>>& planes);
  /// Multi-plane on (default) or off for this instance: off, the render
  /// action carries no plane list and clipGetImagePlane answers
  /// kOfxStatErrUnsupported, as in a host without the suite.
  void set_multiplane(bool on);
  bool multiplane() const;
  /// Render actions called on this instance so far (tiles count one each).
  uint64_t render_count() const;
  /// Begin/InstanceChanged/End for a parameter or a clip; `reason` is a
  /// kOfxChange* string (default user edited).
  ActionResult instance_changed(const std::string& name, const std::string& reason = "OfxChangeUserEdited",
                                double time = 0, double scale = 1.0);
  /// kOfxActionPurgeCaches and kOfxActionSyncPrivateData.
  ActionResult purge_caches();
  ActionResult sync_private_data();

  // --- host options
  /// Threads the multi-thread suite really runs (0 = the machine's cores);
  /// 1 runs every multiThread call serially on the calling thread.
  void set_threads(unsigned n);
  unsigned threads() const;
  void request_abort();  ///< abort() answers 1 from now on
  void clear_abort();
  bool abort_requested() const;
  /// progressStart/Update/End: fraction in [0, 1] and the label of the last start.
  void set_progress_callback(std::function<void(double fraction, const std::string& label)> cb);
  void set_message_callback(MessageCallback cb);
  /// The timeline time (timeline suite getTime / gotoTime) and bounds.
  void set_time(double time);
  double time() const;
  void set_time_bounds(double first, double last);
  /// Project size/offset/extent (canonical) and pixel aspect; default: the
  /// Source clip's RoD when connected, 1920x1080 otherwise.
  void set_project(double width, double height, double pixel_aspect = 1.0);
  /// The same with an offset: the project is `r` (canonical), e.g. the
  /// display window of the input a runner renders.
  void set_project(const RectD& r, double pixel_aspect = 1.0);

  /// Every message posted through this instance (and host warnings about it).
  std::vector<Message> messages() const;
  void clear_messages();
  /// The current persistent message, if any.
  std::optional<Message> persistent_message() const;

 private:
  friend class Plugin;
  explicit Instance(std::unique_ptr<detail::InstanceState> state);
  std::unique_ptr<detail::InstanceState> state_;
};

// ---------------------------------------------------------------------------
// Plugins and the cache

class Plugin {
 public:
  ~Plugin();
  Plugin(const Plugin&) = delete;
  Plugin& operator=(const Plugin&) = delete;

  const PluginInfo& info() const;
  /// The context create_instance() picks when given none: General if
  /// supported, else Filter, else the first declared.
  std::string default_context() const;
  /// Runs DescribeInContext once per context (lazily) and returns what it
  /// declared; "" = default_context().
  Result<const EffectDescriptor*> describe(const std::string& context = "");
  /// Creates an instance (kOfxActionCreateInstance) in `context`.
  Result<std::unique_ptr<Instance>> create_instance(const std::string& context = "");
  /// Messages posted during load/describe (and host warnings about them).
  std::vector<Message> messages() const;

 private:
  friend class PluginCache;
  explicit Plugin(std::shared_ptr<detail::PluginState> state);
  std::shared_ptr<detail::PluginState> state_;
};

class PluginCache {
 public:
  PluginCache();
  ~PluginCache();  ///< unloads every plugin no instance still uses
  PluginCache(const PluginCache&) = delete;
  PluginCache& operator=(const PluginCache&) = delete;

  /// Searches each directory recursively for *.ofx.bundle (names starting
  /// with '@' skipped), loads every binary, keeps its image-effect plugins
  /// after OfxActionLoad + OfxActionDescribe succeed. A broken bundle adds a
  /// diagnostic naming it and the scan goes on. A plugin id found twice keeps
  /// the higher version (first found on a tie). May be called again to add
  /// directories.
  void scan(const std::vector<std::string>& dirs);
  /// OFX_PLUGIN_PATH (':'-separated) then /usr/OFX/Plugins.
  void scan_default();
  /// Loads one bundle directory.
  void add_bundle(const std::string& bundle_path);

  const std::vector<PluginInfo>& plugins() const;
  Plugin* find(const std::string& id);
  /// One line per problem: "<bundle path>: <what is wrong>".
  const std::vector<std::string>& diagnostics() const;

  /// Receives messages posted during load/describe, and becomes the default
  /// callback of instances created afterwards.
  void set_message_callback(MessageCallback cb);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The directories scan_default() searches, in order.
std::vector<std::string> default_plugin_dirs();

/// Time this process's hosts spent copying pixels for plugins (input images
/// resampled and converted into their buffers, scratch outputs copied back),
/// summed over threads.
int64_t copy_nanoseconds();

/// Name of a kOfxStat* code ("kOfxStatFailed"), for messages.
const char* ofx_status_name(int status);

}  // namespace celfx::host
