// SPDX-License-Identifier: Apache-2.0
#pragma once
// Internals of celfx::host shared between its translation units. Nothing here
// is public API.
//
// Every OFX handle is a pointer to one of the C++ objects below, whose first
// member is a magic number, so that a handle of the wrong kind (or NULL) is
// answered with kOfxStatErrBadHandle instead of being misused.

#include <atomic>
#include <cstdint>
#include <cstring>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <unordered_set>
#include <vector>

#include "celfx_ofx/ofx.h"
#include "ofx_support/host/host.h"

namespace celfx::host::detail {

enum : uint32_t {
  kMagicPropSet = 0xCE1F0001u,
  kMagicEffect = 0xCE1F0002u,
  kMagicClip = 0xCE1F0003u,
  kMagicParam = 0xCE1F0004u,
  kMagicParamSet = 0xCE1F0005u,
  kMagicMemory = 0xCE1F0006u,
  kMagicMutex = 0xCE1F0007u,
  kMagicDead = 0xDEADDEADu,
};

struct ActionContext;

/// Whether the 4 bytes at `p` hold `magic`. Read as raw bytes, so a handle of
/// the wrong kind is rejected without a member access through a bad pointer.
inline bool has_magic(const void* p, uint32_t magic) {
  if (!p) return false;
  uint32_t m;
  std::memcpy(&m, p, sizeof m);
  return m == magic;
}

// ---------------------------------------------------------------------------
// Messages

/// Collects messages for a plugin (during load/describe) or an instance.
class MessageSink {
 public:
  virtual ~MessageSink() = default;
  /// Records and forwards one message; thread-safe.
  virtual void post(const Message& message) = 0;
  virtual const std::string& sink_plugin_id() const = 0;
  /// A host warning about the plugin, posted once per `key`.
  void warn_once(const std::string& key, const std::string& text);
  /// A host warning, every time.
  void warn(const std::string& text);

 private:
  std::mutex warned_mutex_;
  std::set<std::string> warned_;
};

/// Posts `m` to `sink` and, when the current thread runs an action for that
/// sink, to the action's list (which failure messages quote).
void deliver(MessageSink* sink, const Message& m);

// ---------------------------------------------------------------------------
// Properties

enum class PropType { Pointer, String, Double, Int };
const char* prop_type_name(PropType t);

struct Property {
  PropType type = PropType::Int;
  int fixed_dim = -1;  ///< -1: variable dimension
  std::vector<void*> p;
  std::vector<std::string> s;
  std::vector<double> d;
  std::vector<int> i;
  std::shared_ptr<const Property> defaults;  ///< for propReset
  int size() const;
  void resize(int n);
};

enum class SetKind {
  Generic, Host, EffectDescriptor, EffectInstance, ClipDescriptor, ClipInstance,
  ParamDescriptor, ParamInstance, ParamSet, Image, ActionArgs
};

class PropertySet {
 public:
  PropertySet(SetKind kind, std::string what, MessageSink* sink = nullptr);
  virtual ~PropertySet();
  PropertySet(const PropertySet&) = delete;
  PropertySet& operator=(const PropertySet&) = delete;

  /// The handle is the address of a small standard-layout header inside the
  /// set (magic + back pointer), so checking a handle never touches a
  /// polymorphic object through a bad pointer.
  OfxPropertySetHandle handle() { return reinterpret_cast<OfxPropertySetHandle>(&header_); }
  /// nullptr unless `h` is a live property set.
  static PropertySet* from(OfxPropertySetHandle h);

  SetKind kind() const { return kind_; }
  const std::string& what() const { return what_; }
  void set_what(std::string w) { what_ = std::move(w); }
  MessageSink* sink() const { return sink_; }
  void set_sink(MessageSink* s) { sink_ = s; }

  // --- definition, host side. fixed_dim -2: fixed to the number of values given.
  void def_int(const std::string& name, std::vector<int> values, int fixed_dim = -2);
  void def_double(const std::string& name, std::vector<double> values, int fixed_dim = -2);
  void def_string(const std::string& name, std::vector<std::string> values, int fixed_dim = -2);
  void def_pointer(const std::string& name, std::vector<void*> values, int fixed_dim = -2);
  /// Copies every property of `other` (replacing same-named ones).
  void copy_from(const PropertySet& other);
  bool has(std::string_view name) const;

  // --- host-side access: missing or mistyped properties give the default
  int get_int(std::string_view name, int index = 0, int def = 0) const;
  double get_double(std::string_view name, int index = 0, double def = 0) const;
  std::string get_string(std::string_view name, int index = 0, const std::string& def = "") const;
  void* get_pointer(std::string_view name, int index = 0) const;
  std::vector<int> get_ints(std::string_view name) const;
  std::vector<double> get_doubles(std::string_view name) const;
  std::vector<std::string> get_strings(std::string_view name) const;
  int dimension(std::string_view name) const;  ///< -1 when missing
  /// Host-side setters define the property (variable dimension) when missing.
  void set_int(const std::string& name, int value, int index = 0);
  void set_double(const std::string& name, double value, int index = 0);
  void set_string(const std::string& name, const std::string& value, int index = 0);
  void set_pointer(const std::string& name, void* value, int index = 0);
  void set_ints(const std::string& name, const std::vector<int>& values);
  void set_doubles(const std::string& name, const std::vector<double>& values);
  void set_strings(const std::string& name, const std::vector<std::string>& values);

  /// A set the plugin may read but not change (the host's own description,
  /// images): every propSet and propReset on it is kOfxStatErrValue, warned
  /// once per property.
  void set_read_only_to_plugin(bool on) { read_only_to_plugin_ = on; }

  // --- the property suite (plugin side)
  OfxStatus ofx_set(const char* name, int index, PropType t, const void* value);
  OfxStatus ofx_set_n(const char* name, int count, PropType t, const void* values);
  OfxStatus ofx_get(const char* name, int index, PropType t, void* value);
  OfxStatus ofx_get_n(const char* name, int count, PropType t, void* values);
  OfxStatus ofx_reset(const char* name);
  OfxStatus ofx_dimension(const char* name, int* count);

 private:
  Property* find_locked(std::string_view name);
  const Property* find_locked(std::string_view name) const;
  Property& host_prop_locked(const std::string& name, PropType t);
  OfxStatus check_plugin_access(const char* name, PropType t, Property*& prop, bool setting);

  struct Header {
    uint32_t magic;
    PropertySet* self;
  };
  Header header_{kMagicPropSet, this};
  SetKind kind_;
  std::string what_;
  MessageSink* sink_;
  bool read_only_to_plugin_ = false;
  mutable std::mutex mutex_;
  std::map<std::string, Property, std::less<>> props_;
};

// Property tables (prop_defs.cpp).
void define_host_props(PropertySet& ps);
void define_effect_descriptor_props(PropertySet& ps, const std::string& file_path);
void define_effect_instance_props(PropertySet& ps, const std::string& context);
void define_clip_descriptor_props(PropertySet& ps, const std::string& name);
void define_clip_instance_props(PropertySet& ps);
struct ParamTypeDesc;
void define_param_props(PropertySet& ps, const ParamTypeDesc& type, const std::string& name);
void define_image_props(PropertySet& ps);
void define_param_set_props(PropertySet& ps);

// ---------------------------------------------------------------------------
// Parameters

enum class ParamKind {
  Integer, Double, Boolean, Choice, RGBA, RGB, Double2D, Integer2D, Double3D, Integer3D,
  String, Custom, Group, Page, PushButton
};

struct ParamTypeDesc {
  const char* name;
  ParamKind kind;
  int dim;          ///< value components (1 for strings, 0 without value)
  bool is_double;   ///< components are doubles
  bool is_int;      ///< components are ints (Integer*, Boolean, Choice)
  bool is_string;   ///< String, Custom
  bool has_range;   ///< min/max/display min/max
};
/// nullptr for an unknown type name.
const ParamTypeDesc* find_param_type(std::string_view name);

struct Key {
  double time = 0;
  std::array<double, 4> v{0, 0, 0, 0};
  std::string s;
  Interpolation interp = Interpolation::Linear;
};

class ParamSet;
struct EffectHandle;

class Param {
 public:
  Param(ParamSet* set, const ParamTypeDesc* type, std::string name, bool is_instance, MessageSink* sink);
  ~Param();
  OfxParamHandle handle() { return reinterpret_cast<OfxParamHandle>(this); }
  static Param* from(OfxParamHandle h);

  /// Value at `time` (keys interpolated); locks.
  ParamValue evaluate(double time) const;
  /// Stores `v` as the constant value (clamped); keys are kept unless `clear_keys`.
  void set_constant(const ParamValue& v, bool clear_keys);
  /// Adds or replaces a key (clamped).
  void set_key(double time, const ParamValue& v, Interpolation interp);
  /// Sets at `time` as hosts do for paramSetValue: a key when animated, else the constant.
  void set_current(double time, const ParamValue& v, Interpolation interp);
  /// A pointer to a copy of `s` that stays valid as long as the param.
  const char* intern(const std::string& s) const;
  /// Clamps numbers to kOfxParamPropMin/Max.
  ParamValue clamped(const ParamValue& v) const;
  void update_animating_prop();
  /// Deletes every key, keeping the last key's value as the constant value.
  void delete_all_keys();

  uint32_t magic = kMagicParam;
  std::string name;
  const ParamTypeDesc* type;
  PropertySet props;
  ParamSet* set;
  bool is_instance;
  mutable std::mutex mutex;
  std::array<double, 4> value{0, 0, 0, 0};
  std::string svalue;
  std::vector<Key> keys;  ///< sorted by time
  mutable std::set<std::string> string_pool;
};

class ParamSet {
 public:
  ParamSet(EffectHandle* effect, std::string what, MessageSink* sink);
  ~ParamSet();
  OfxParamSetHandle handle() { return reinterpret_cast<OfxParamSetHandle>(this); }
  static ParamSet* from(OfxParamSetHandle h);
  Param* find(std::string_view name) const;

  uint32_t magic = kMagicParamSet;
  EffectHandle* effect;
  PropertySet props;
  std::vector<std::unique_ptr<Param>> params;  ///< definition order
  std::map<std::string, Param*, std::less<>> by_name;
  int edit_depth = 0;
};

/// Interpolation at `time` over sorted keys (doubles smooth/linear/step, others step).
ParamValue interpolate(const std::vector<Key>& keys, double time, const ParamTypeDesc& type);
/// Checks (and normalises) a value the host API sets on `p`; the error names the param.
celfx::Status validate_value(const Param& p, ParamValue& v);
/// Called after the plugin changed a parameter's value (paramSetValue...).
void note_plugin_edit(Param& p);

// ---------------------------------------------------------------------------
// Effects and clips

struct PluginState;
struct InstanceState;

struct ClipHandle {
  ClipHandle(EffectHandle* effect, std::string name, bool is_instance, MessageSink* sink);
  ~ClipHandle();
  OfxImageClipHandle handle() { return reinterpret_cast<OfxImageClipHandle>(this); }
  static ClipHandle* from(OfxImageClipHandle h);
  std::shared_ptr<const ClipSource> source() const;
  void set_source(std::shared_ptr<const ClipSource> s);

  uint32_t magic = kMagicClip;
  std::string name;
  EffectHandle* effect;
  bool is_instance;
  bool is_output;
  PropertySet props;

 private:
  mutable std::mutex source_mutex_;
  std::shared_ptr<const ClipSource> source_;
};

struct EffectHandle {
  EffectHandle(PluginState* plugin, InstanceState* instance, std::string context, std::string what,
               MessageSink* sink);
  ~EffectHandle();
  OfxImageEffectHandle handle() { return reinterpret_cast<OfxImageEffectHandle>(this); }
  static EffectHandle* from(const void* h);
  ClipHandle* find_clip(std::string_view name) const;

  uint32_t magic = kMagicEffect;
  PluginState* plugin;
  InstanceState* instance;  ///< nullptr for descriptors
  std::string context;      ///< empty for the Describe descriptor
  PropertySet props;
  ParamSet params;
  std::vector<std::unique_ptr<ClipHandle>> clips;  ///< definition order
};

// ---------------------------------------------------------------------------
// Plugins and instances

struct Library {
  void* handle = nullptr;
  std::string path;
  ~Library();
};

struct PluginState : MessageSink {
  ~PluginState() override;
  void post(const Message& message) override;
  const std::string& sink_plugin_id() const override { return info.id; }
  /// Describes in `context` once ("" = default_context()); the descriptor or a failure.
  Result<const EffectDescriptor*> describe_in_context(const std::string& context);
  /// The context descriptor handle (after a successful describe_in_context).
  const EffectHandle* context_descriptor(const std::string& context);
  std::string default_context() const;

  std::shared_ptr<Library> lib;  ///< first member: unloaded last
  OfxPlugin* ofx = nullptr;
  PluginInfo info;
  bool loaded = false;
  std::unique_ptr<EffectHandle> descriptor;
  std::map<std::string, std::unique_ptr<EffectHandle>> context_descriptors;
  std::map<std::string, std::unique_ptr<EffectDescriptor>> described;
  std::mutex describe_mutex;
  std::mutex unsafe_render_mutex;  ///< serialises renders of Unsafe plugins
  mutable std::mutex messages_mutex;
  std::vector<Message> messages;
  MessageCallback callback;
};

struct InstanceState : MessageSink {
  void post(const Message& message) override;
  const std::string& sink_plugin_id() const override { return plugin->info.id; }

  std::shared_ptr<PluginState> plugin;
  std::string context;
  const EffectDescriptor* desc = nullptr;
  std::unique_ptr<EffectHandle> effect;
  bool created = false;

  mutable std::mutex messages_mutex;
  std::vector<Message> messages;
  std::optional<Message> persistent;
  MessageCallback callback;
  std::function<void(double, const std::string&)> progress;
  std::string progress_label;

  std::atomic<bool> abort{false};
  std::atomic<unsigned> threads{0};
  std::atomic<uint64_t> image_counter{0};
  std::atomic<bool> check_output{false};
  std::atomic<bool> strict{false};
  std::atomic<uint32_t> strict_seed{22};  // strict tiles' generator (split_tiles)

  mutable std::mutex state_mutex;  ///< guards the fields below
  double timeline_time = 0;
  std::optional<std::pair<double, double>> time_bounds;
  ImageLayout layout;
  bool prefs_valid = false;
  ClipPreferences prefs;
  bool in_sequence = false;
  bool project_set = false;
  std::vector<std::string> pending_plugin_edits;

  std::atomic<bool> multiplane{true};
  std::atomic<uint64_t> renders{0};
  /// GetClipComponents' last answer: clip -> plane strings (guarded by
  /// state_mutex; `planes_known` false until it ran).
  std::map<std::string, std::vector<std::string>, std::less<>> declared_planes;
  bool planes_known = false;

  std::mutex prefs_mutex;   ///< serialises running GetClipPreferences
  std::mutex render_mutex;  ///< serialises renders of InstanceSafe / sequential plugins
};

// ---------------------------------------------------------------------------
// Actions in flight

class ImageHandle;

/// What the current thread is doing for a plugin; plugin callbacks (suites)
/// read it. multiThread hands it to the threads it spawns.
struct ActionContext {
  PluginState* plugin = nullptr;
  InstanceState* instance = nullptr;
  MessageSink* sink = nullptr;
  const char* action = "";
  bool has_time = false;
  double time = 0;
  double scale_x = 1, scale_y = 1;
  bool rendering = false;
  bool in_rod = false;
  Roi window;
  celfx::ImageView output;
  std::map<std::string, RectD, std::less<>> rois;  ///< canonical, from GetRegionsOfInterest

  Roi output_rod;  ///< the effect's RoD (pixels) while rendering
  /// The output planes of a render_planes() action: plane string -> target.
  std::vector<std::pair<std::string, celfx::ImageView>> out_planes;
  /// Strict mode: what the plugin did that a strict host refuses (the action
  /// then fails with this text); guarded by `mutex`.
  std::string violation;

  mutable std::mutex mutex;  ///< guards the two below (spawned threads post too)
  std::vector<Message> posted;
  std::unordered_set<ImageHandle*> images;
  ActionContext* previous = nullptr;
};

ActionContext* current_context();
/// Sets the current thread's context; returns the previous one.
ActionContext* exchange_context(ActionContext* ctx);

/// Runs one action: makes `ctx` current, calls the plugin, frees any image
/// the plugin did not release (with a warning). Never throws.
OfxStatus invoke_action(ActionContext& ctx, const void* handle, PropertySet* in, PropertySet* out);
/// The Status for an action's return code: ok for OK and ReplyDefault (and
/// whatever `accept` lists), else a message naming plugin, action, code and
/// everything posted.
celfx::Status action_status(const ActionContext& ctx, OfxStatus st, const std::string& detail = "");
bool is_failure(OfxStatus st);

// ---------------------------------------------------------------------------
// Images handed to plugins

class ImageHandle : public PropertySet {
 public:
  ImageHandle(std::string what, MessageSink* sink);
  ~ImageHandle() override;
  static ImageHandle* from(OfxPropertySetHandle h);  ///< nullptr unless a live image
  std::unique_ptr<float[]> storage;  ///< null for the output image (caller's memory)
  /// An input image handed out without a copy: the frame's own pixels, kept
  /// alive while the plugin holds the image (storage is then null).
  std::shared_ptr<const celfx::Image> shared;
  ActionContext* owner = nullptr;
};

/// Converts `src` (full-res frame, `src_channels` channels) into `dst`, a
/// view at render scale (sx, sy): box-filtered for scales below 1; channel
/// conversion RGBA/RGB/Alpha as documented in host.h.
void resample_into(const celfx::ConstImageView& src, double sx, double sy, const celfx::ImageView& dst);
/// Copies pixels of `src` into `dst` over their common bounds, converting channels.
void convert_copy(const celfx::ConstImageView& src, const celfx::ImageView& dst);
/// Fills `r` of `dst` with zeros.
void fill_zero(const celfx::ImageView& dst, const Roi& r);

/// A source's RoD at `time` (canonical): its rod() or its frame's bounds.
std::optional<RectD> source_rod(const ClipSource& s, double time, double par);
/// fetch() with exceptions caught (reported to `sink`).
std::optional<Frame> fetch_frame(const ClipSource& s, double time, MessageSink* sink, const std::string& clip);

// Instance actions other translation units need (instance.cpp).
Result<RectD> instance_rod(InstanceState& inst, double time, double sx, double sy);
/// The RoD the host assumes when the plugin does not say (Source / union / project).
RectD default_rod(InstanceState& inst, double time);
/// Runs GetClipPreferences when the clip setup changed; thread-safe.
celfx::Status ensure_prefs(InstanceState& inst);
/// Begin/InstanceChanged/End for a param or clip.
ActionResult run_instance_changed(InstanceState& inst, const std::string& name, const std::string& reason,
                                  double time, double scale);

// Image memory (memory.cpp), for the image effect suite.
OfxStatus image_memory_alloc(OfxImageEffectHandle effect, size_t bytes, OfxImageMemoryHandle* out);
OfxStatus image_memory_free(OfxImageMemoryHandle h);
OfxStatus image_memory_lock(OfxImageMemoryHandle h, void** ptr);
OfxStatus image_memory_unlock(OfxImageMemoryHandle h);

// ---------------------------------------------------------------------------
// Suites and the host

const void* fetch_suite(OfxPropertySetHandle host, const char* name, int version);
OfxHost* host_struct();
PropertySet& host_props();
extern const OfxPropertySuiteV1 g_property_suite;
extern const OfxImageEffectSuiteV1 g_image_effect_suite;
extern const OfxParameterSuiteV1 g_parameter_suite;
extern const OfxMemorySuiteV1 g_memory_suite;
extern const OfxMultiThreadSuiteV1 g_multithread_suite;
extern const OfxMessageSuiteV1 g_message_suite_v1;
extern const OfxMessageSuiteV2 g_message_suite_v2;
extern const OfxProgressSuiteV1 g_progress_suite_v1;
extern const OfxProgressSuiteV2 g_progress_suite_v2;
extern const OfxTimeLineSuiteV1 g_timeline_suite;
extern const FnOfxImageEffectPlaneSuiteV2 g_plane_suite;
/// Whether this process's host offers the plane suite: yes unless
/// CELFX_HOST_NO_MULTIPLANE=1 was set when it first asked.
bool multiplane_offered();

/// The sink for a handle the plugin passes to message/progress/timeline
/// suites (an effect descriptor or instance), else the current action's.
MessageSink* sink_for_handle(const void* handle);
/// The time paramGetValue means: the current action's time, else the instance's timeline time.
double current_time_for(const EffectHandle* effect);
/// Number of threads the multi-thread suite runs for the current thread's instance.
unsigned configured_threads();
unsigned hardware_threads();

// ---------------------------------------------------------------------------
// Plugin state helpers (plugin.cpp)

/// Reads an EffectDescriptor out of a context descriptor.
std::unique_ptr<EffectDescriptor> read_descriptor(const EffectHandle& e, const std::string& context);
/// setHost, OfxActionLoad and OfxActionDescribe of one plugin of a binary.
Result<std::shared_ptr<PluginState>> load_plugin(std::shared_ptr<Library> lib, OfxPlugin* plugin,
                                                 const std::string& bundle, const std::string& binary,
                                                 MessageCallback callback);
/// Sends InstanceChanged (kOfxChangePluginEdited) for parameters the plugin set itself.
void dispatch_plugin_edits(InstanceState& inst);
/// Builds the instance handle for a context descriptor.
std::unique_ptr<EffectHandle> make_instance_handle(PluginState& plugin, InstanceState& inst,
                                                   const EffectHandle& desc);

}  // namespace celfx::host::detail
