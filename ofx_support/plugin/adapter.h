// SPDX-License-Identifier: Apache-2.0
#pragma once
// Internal to celfx_ofx_plugin: the pieces the OFX adapter's files share.
// Nothing here is part of a bundle's interface (that is bundle.h).
//
// Error handling: adapter code throws (celfx::Error for what an effect or a
// parameter got wrong, HostError when a host call failed) and the one
// exception firewall in entry.cpp turns every exception into an OFX status and
// a message. No function declared here may be called outside that firewall.

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "celfx_ofx/celfx_protocol.h"
#include "celfx_ofx/ofx.h"
#include "core/effect/effect.h"
#include "ofx_support/plugin/pixels.h"

namespace celfx::ofx {

/// The parameters the adapter adds to every node (params.cpp), in the order
/// it defines them: names no node may declare itself.
inline const std::vector<std::string>& adapter_params() {
  static const std::vector<std::string> names{kCelfxParamOutputLayer, kCelfxParamOutputLayers};
  return names;
}

/// A host call failed; `status` is what the action returns.
class HostError : public std::runtime_error {
 public:
  HostError(OfxStatus status, const std::string& what) : std::runtime_error(what), status_(status) {}
  OfxStatus status() const { return status_; }

 private:
  OfxStatus status_;
};

/// The host's suites. The property, image effect and parameter suites are
/// required; every other pointer is nullptr when the host lacks the suite.
struct HostSuites : std::enable_shared_from_this<HostSuites> {
  OfxHost* host = nullptr;
  const OfxPropertySuiteV1* prop = nullptr;
  const OfxImageEffectSuiteV1* effect = nullptr;
  const OfxParameterSuiteV1* param = nullptr;
  const OfxMemorySuiteV1* memory = nullptr;
  const OfxMultiThreadSuiteV1* thread = nullptr;
  const OfxMessageSuiteV2* message_v2 = nullptr;
  const OfxMessageSuiteV1* message_v1 = nullptr;  ///< set only when v2 is absent
  const OfxProgressSuiteV2* progress_v2 = nullptr;
  const OfxProgressSuiteV1* progress_v1 = nullptr;  ///< set only when v2 is absent
  /// The plane suite, only when the host also says it is multi-planar.
  const FnOfxImageEffectPlaneSuiteV2* plane = nullptr;

  bool has_required() const { return prop && effect && param; }
  /// Posts `text` through the message suite (v2, else v1) on `handle` (an
  /// effect instance, or nullptr); false when there is no message suite.
  bool post_message(void* handle, const char* type, const std::string& text) const noexcept;
  /// multiThreadNumCPUs, or 1 when the suite is absent or fails.
  unsigned cpu_count() const noexcept;
  /// An int property of the host descriptor, `def` when unreadable.
  int host_int(const char* name, int def) const noexcept;
};

/// Throws HostError "<what> (OFX status N)" for a failed host call; the action
/// returns kOfxStatErrMemory or kOfxStatErrBadHandle when that is what the host
/// said, else kOfxStatFailed.
[[noreturn]] void throw_host_error(OfxStatus status, const std::string& what);

/// Records the host (OfxPlugin::setHost and OfxSetHost).
void store_host(OfxHost* host) noexcept;
/// Fetches the suites from the recorded host anew (kOfxActionLoad).
std::shared_ptr<const HostSuites> fetch_suites();
/// The suites last fetched (fetching them first if no Load came yet);
/// nullptr when no host was ever recorded.
std::shared_ptr<const HostSuites> current_suites();

enum class Need { Required, Optional };

/// A property set read and written through the property suite. Required
/// accesses throw HostError naming the property when the host call fails;
/// optional setters ignore any failure (a host may not know the property) and
/// the getters with a default return it when the property cannot be read.
class Props {
 public:
  Props(const OfxPropertySuiteV1& suite, OfxPropertySetHandle handle) : s_(&suite), h_(handle) {}
  OfxPropertySetHandle handle() const { return h_; }

  void set_int(const char* name, int value, Need need = Need::Required, int index = 0) const;
  void set_double(const char* name, double value, Need need = Need::Required, int index = 0) const;
  void set_string(const char* name, const std::string& value, Need need = Need::Required, int index = 0) const;
  void set_pointer(const char* name, void* value, Need need = Need::Required) const;
  void set_ints(const char* name, const std::vector<int>& values, Need need = Need::Required) const;
  void set_doubles(const char* name, const std::vector<double>& values, Need need = Need::Required) const;
  void set_strings(const char* name, const std::vector<std::string>& values, Need need = Need::Required) const;

  int get_int(const char* name, int index = 0) const;
  double get_double(const char* name, int index = 0) const;
  std::string get_string(const char* name, int index = 0) const;
  void* get_pointer(const char* name) const;
  int get_int_or(const char* name, int def, int index = 0) const;
  double get_double_or(const char* name, double def, int index = 0) const;
  std::string get_string_or(const char* name, const std::string& def, int index = 0) const;
  void* get_pointer_or(const char* name, void* def) const;
  /// The property's dimension, `def` when the host does not know it.
  int dimension_or(const char* name, int def) const;
  template <size_t N>
  std::array<double, N> get_doubles(const char* name) const {
    std::array<double, N> v{};
    for (size_t i = 0; i < N; ++i) v[i] = get_double(name, int(i));
    return v;
  }
  template <size_t N>
  std::array<int, N> get_ints(const char* name) const {
    std::array<int, N> v{};
    for (size_t i = 0; i < N; ++i) v[i] = get_int(name, int(i));
    return v;
  }

 private:
  void check(OfxStatus st, const char* name, const char* what, Need need) const;
  const OfxPropertySuiteV1* s_;
  OfxPropertySetHandle h_;
};

/// One published effect: its factory, its description (taken once) and the
/// OfxPlugin struct the host holds.
struct Plugin {
  EffectFactory factory;
  EffectDesc desc;
  OfxPlugin ofx{};
};

/// One effect instance, owned by the host through kOfxPropInstanceData.
/// Immutable after kOfxActionCreateInstance except for `effect` itself, whose
/// methods are made to be called concurrently.
struct Instance {
  struct Clip {
    OfxImageClipHandle handle = nullptr;
    OfxPropertySetHandle props = nullptr;
    const ClipDesc* desc = nullptr;  ///< nullptr for Output
  };
  const Plugin* plugin = nullptr;
  OfxImageEffectHandle handle = nullptr;
  std::unique_ptr<Effect> effect;
  std::map<std::string, Clip, std::less<>> inputs;
  Clip output;
  std::map<std::string, OfxParamHandle, std::less<>> params;  ///< the effect's and the adapter's

  const Clip& input(std::string_view name) const;  ///< throws Error for an unknown clip
  OfxParamHandle param(std::string_view name) const;  ///< throws Error for an unknown parameter
};

/// The property set and the parameter set of an effect descriptor or
/// instance; throw HostError when the host has none.
Props effect_props(const HostSuites& s, OfxImageEffectHandle effect);
OfxParamSetHandle effect_params(const HostSuites& s, OfxImageEffectHandle effect);

/// Time and render scale of an action, from its inArgs (scale 1 when absent).
struct ActionArgs {
  double time = 0;
  double scale_x = 1, scale_y = 1;
};
ActionArgs read_action_args(const Props& in_args);

// -- coordinates (coords.cpp) ------------------------------------------------
/// Canonical rectangle -> render-scaled pixels, rounding outwards. Values at
/// or beyond kOfxFlagInfiniteMin/Max (or too large to address) clamp to
/// +-kPixelLimit, so Roi arithmetic never overflows.
inline constexpr int kPixelLimit = 1 << 29;
Roi canonical_to_pixels(const OfxRectD& r, double scale_x, double scale_y);
/// Pixels -> canonical; +-kPixelLimit map back to the OFX infinite flags.
OfxRectD pixels_to_canonical(const Roi& r, double scale_x, double scale_y);
Roi rect_to_roi(const std::array<int, 4>& r);

// -- describe.cpp ------------------------------------------------------------
void describe(const Plugin& plugin, const HostSuites& s, OfxImageEffectHandle descriptor);
void describe_in_context(const Plugin& plugin, const HostSuites& s, OfxImageEffectHandle descriptor,
                         const Props& in_args);

// -- params.cpp --------------------------------------------------------------
void define_params(const EffectDesc& desc, const HostSuites& s, OfxParamSetHandle param_set);
/// The effect's parameters at `args.time`, spatial ones multiplied by the scale.
ParamValues read_params(const Instance& inst, const HostSuites& s, const ActionArgs& args);
/// Index of the output layer chosen at `time` (the default one when the value
/// is out of range).
size_t read_output_layer(const Instance& inst, const HostSuites& s, double time);
/// "name:C1,C2;name2:X,Y,Z": the value of the hidden kOfxOutputLayersSpecParam.
std::string output_layers_spec(const EffectDesc& desc);

// -- inputs.cpp --------------------------------------------------------------
/// An image fetched with clipGetImage; released when the last copy goes.
using ImageRef = std::shared_ptr<OfxPropertySetStruct>;
/// clipGetImage over `region` (canonical; nullptr for the host's default);
/// nullptr when the host has no image.
ImageRef fetch_image(const std::shared_ptr<const HostSuites>& s, OfxImageClipHandle clip, double time,
                     const OfxRectD* region);
/// The layout of a fetched image; throws Error (BadInput) naming `clip` for
/// pixel depths or components celfx does not handle.
HostImage image_layout(const HostSuites& s, OfxPropertySetHandle image, std::string_view clip);
/// A fetched image `img` (laid out as `im`) as the InputImage an effect
/// reads: float pixels in place (`img` held), other depths as a float copy.
InputImage input_image(const HostImage& im, ImageRef img, bool premultiplied);

/// Inputs over the instance's OFX clips at one render scale.
class ClipInputs final : public Inputs {
 public:
  ClipInputs(const Instance& inst, std::shared_ptr<const HostSuites> s, double scale_x, double scale_y)
      : inst_(inst), s_(std::move(s)), sx_(scale_x), sy_(scale_y) {}
  bool connected(std::string_view clip) const override;
  std::optional<InputImage> fetch(std::string_view clip, double time, const Roi& region) const override;
  Roi region_of_definition(std::string_view clip, double time) const override;
  std::pair<double, double> frame_range(std::string_view clip) const override;
  std::vector<std::string> layers(std::string_view clip) const override;
  std::optional<InputImage> fetch_layer(std::string_view clip, std::string_view layer, double time,
                                        const Roi& region, bool* fell_back) const override;

 private:
  const Instance& inst_;
  std::shared_ptr<const HostSuites> s_;
  double sx_, sy_;
};

/// The project (offset + size) of the instance in render-scaled pixels;
/// empty when the host gives none.
Roi read_project(const HostSuites& s, const Instance& inst, const ActionArgs& args);

/// What an action hands the effect, gathered from its inArgs: time and scale,
/// the parameter values there, the clips, and the context pointing at them.
template <typename Context>
struct Evaluation {
  Evaluation(const Instance& inst, const HostSuites& s, const Props& in)
      : args(read_action_args(in)), values(read_params(inst, s, args)),
        inputs(inst, s.shared_from_this(), args.scale_x, args.scale_y) {
    ctx.time = args.time;
    ctx.render_scale_x = args.scale_x;
    ctx.render_scale_y = args.scale_y;
    ctx.params = &values;
    ctx.inputs = &inputs;
    ctx.nthreads = int(std::min(s.cpu_count(), 1024u));
    ctx.project = read_project(s, inst, args);
    ctx.params_at = [&inst, &s, a = args](double t) {
      ActionArgs at = a;
      at.time = t;
      return read_params(inst, s, at);
    };
  }
  Evaluation(const Evaluation&) = delete;
  Evaluation& operator=(const Evaluation&) = delete;

  ActionArgs args;
  ParamValues values;
  ClipInputs inputs;
  Context ctx;
};

// -- actions.cpp / render.cpp ------------------------------------------------
void create_instance(const Plugin& plugin, const HostSuites& s, OfxImageEffectHandle handle);
void destroy_instance(const HostSuites& s, OfxImageEffectHandle handle);
/// The instance behind a handle; throws HostError when it has none.
Instance& instance_of(const HostSuites& s, OfxImageEffectHandle handle);

OfxStatus region_of_definition(Instance& inst, const HostSuites& s, const Props& in, const Props& out);
OfxStatus regions_of_interest(Instance& inst, const HostSuites& s, const Props& in, const Props& out);
OfxStatus frames_needed(Instance& inst, const HostSuites& s, const Props& in, const Props& out);
OfxStatus is_identity(Instance& inst, const HostSuites& s, const Props& in, const Props& out);
OfxStatus clip_preferences(Instance& inst, const HostSuites& s, const Props& out);
OfxStatus begin_sequence(Instance& inst, const Props& in);
OfxStatus end_sequence(Instance& inst);
OfxStatus instance_changed(Instance& inst, const HostSuites& s, const Props& in);
OfxStatus render(Instance& inst, const HostSuites& s, const Props& in);
OfxStatus clip_components(Instance& inst, const HostSuites& s, const Props& in, const Props& out);
/// Whether this instance's node is multi-planar in this host (the host has
/// the plane suite and the node wants planes, EffectDesc::wants_planes).
bool multi_planar(const Plugin& plugin, const HostSuites& s);
/// The Natron plane string of an output layer.
std::string output_plane(const OutputLayerDesc& layer);
/// Whether a layer name matches one of a clip's `layers` (names, or
/// patterns ending in '*').
bool layer_matches(const std::vector<std::string>& patterns, std::string_view name);

/// OFX name of a component set, and the number of channels of an OFX one
/// (0 for a set celfx does not handle).
const char* components_name(Components c);
int components_count(std::string_view ofx_components);

}  // namespace celfx::ofx
