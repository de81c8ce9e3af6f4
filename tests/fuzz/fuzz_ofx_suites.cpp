// SPDX-License-Identifier: Apache-2.0
// The host's property, parameter and (descriptor part of the) image effect
// suites, driven by a sequence of calls a plugin could make: the input is a
// program, one opcode byte per call followed by its arguments. A run starts
// as DescribeInContext does (context descriptor, suites fetched through the
// host's own fetchSuite), may turn into an instance of what it described
// (read_descriptor + make_instance_handle, as create_instance does) and may
// enter a render action. Handles passed are those the host handed out, NULL,
// a handle of another kind (a parameter where a property set is expected...)
// or a zeroed block: the host must answer every call with an OFX status,
// never crash, and the strings it returns must be readable. (A pointer to
// freed or unmapped memory is beyond what any host can check.) Variadic
// parameter calls pass what the parameter's type takes, as the spec requires
// of a plugin: a host cannot check the types of C variadic arguments.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "celfx_ofx/ofx.h"
#include "fuzz_bytes.h"
#include "ofx_support/host/internal.h"

namespace {

using namespace celfx::host::detail;
using celfx::fuzz::FuzzBytes;

const char* const kPropNames[] = {
    kOfxPropType, kOfxPropName, kOfxPropLabel, kOfxPropShortLabel, kOfxPropLongLabel, kOfxPropTime,
    kOfxPropIsInteractive, kOfxPropPluginDescription, kOfxParamPropDefault, kOfxParamPropMin, kOfxParamPropMax,
    kOfxParamPropDisplayMin, kOfxParamPropDisplayMax, kOfxParamPropChoiceOption, kOfxParamPropAnimates,
    kOfxParamPropIsAnimating, kOfxParamPropSecret, kOfxParamPropEnabled, kOfxParamPropParent, kOfxParamPropHint,
    kOfxParamPropScriptName, kOfxParamPropPageChild, kOfxParamPropDoubleType, kOfxParamPropStringMode,
    kOfxParamPropType, kOfxParamPropEvaluateOnChange, kOfxParamPropDimensionLabel,
    kOfxImageEffectPropSupportedContexts, kOfxImageEffectPropSupportedPixelDepths,
    kOfxImageEffectPropSupportedComponents, kOfxImageEffectPluginRenderThreadSafety,
    kOfxImageEffectPropSupportsTiles, kOfxImageEffectPropTemporalClipAccess, kOfxImageEffectPropContext,
    kOfxImageEffectPluginPropGrouping, kOfxImageEffectPropClipPreferencesSlaveParam, kOfxImageClipPropOptional,
    kOfxImageClipPropIsMask, kOfxImageClipPropConnected, kOfxImageEffectPropRenderScale,
    kOfxImageEffectPropFrameRange, kOfxImageEffectPropPixelDepth, kOfxImageEffectPropComponents,
    kOfxImagePropPixelAspectRatio, kOfxImageEffectPluginPropSingleInstance, kFnOfxImageEffectPropMultiPlanar,
    kFnOfxImageEffectPropPassThroughComponents, kOfxImageEffectInstancePropSequentialRender,
};

const char* const kParamTypes[] = {
    kOfxParamTypeInteger, kOfxParamTypeDouble, kOfxParamTypeBoolean, kOfxParamTypeChoice, kOfxParamTypeRGBA,
    kOfxParamTypeRGB, kOfxParamTypeDouble2D, kOfxParamTypeInteger2D, kOfxParamTypeDouble3D,
    kOfxParamTypeInteger3D, kOfxParamTypeString, kOfxParamTypeCustom, kOfxParamTypeGroup, kOfxParamTypePage,
    kOfxParamTypePushButton,
};

const char* const kNames[] = {"size", "colour", "mode", "label", "page", "group", "Source", "Output", "Mask", ""};

template <typename T, size_t N>
constexpr size_t count(const T (&)[N]) {
  return N;
}

bool known_status(OfxStatus st) { return (st >= kOfxStatOK && st <= kOfxStatReplyDefault) || st == kOfxStatErrImageFormat; }

class Program {
 public:
  Program(const uint8_t* data, size_t size) : in_(data, size) {
    std::memset(zeros_, 0, sizeof zeros_);
    plugin_ = std::make_shared<PluginState>();
    plugin_->info.id = "org.celfx.Fuzz";
    plugin_->info.contexts = {kOfxImageEffectContextGeneral};
    effect_ = std::make_unique<EffectHandle>(plugin_.get(), nullptr, kOfxImageEffectContextGeneral,
                                             "effect descriptor of org.celfx.Fuzz", plugin_.get());
    define_effect_descriptor_props(effect_->props, "/nonexistent/Fuzz.ofx.bundle");
    args_ = std::make_unique<PropertySet>(SetKind::ActionArgs, "inArgs of the fuzzer's action", plugin_.get());
    args_->def_string(kOfxImageEffectPropContext, {kOfxImageEffectContextGeneral});
    args_->def_double(kOfxPropTime, {1.0});
    ctx_.plugin = plugin_.get();
    ctx_.sink = plugin_.get();
    ctx_.action = kOfxImageEffectActionDescribeInContext;
    previous_ = exchange_context(&ctx_);
    const OfxHost* host = host_struct();
    props_ = static_cast<const OfxPropertySuiteV1*>(host->fetchSuite(host->host, kOfxPropertySuite, 1));
    params_ = static_cast<const OfxParameterSuiteV1*>(host->fetchSuite(host->host, kOfxParameterSuite, 1));
    fx_ = static_cast<const OfxImageEffectSuiteV1*>(host->fetchSuite(host->host, kOfxImageEffectSuite, 1));
    CELFX_FUZZ_CHECK(props_ && params_ && fx_, "fetchSuite");
    CELFX_FUZZ_CHECK(!host->fetchSuite(host->host, kOfxPropertySuite, 99), "fetchSuite of a version that is not");
  }
  ~Program() { exchange_context(previous_); }

  void run() {
    for (int calls = 0; calls < 256 && !in_.empty(); ++calls) step();
  }

 private:
  EffectHandle& effect() { return instance_ ? *instance_->effect : *effect_; }

  // Any property set the host handed out so far, or something that is not one.
  OfxPropertySetHandle prop_set() {
    switch (in_.pick(8)) {
      case 0: return nullptr;
      case 1: return reinterpret_cast<OfxPropertySetHandle>(zeros_);
      case 2: return reinterpret_cast<OfxPropertySetHandle>(effect().handle());  // wrong kind
      case 3: return host_props().handle();
      case 4: return args_->handle();
      case 5: return effect().params.props.handle();
      default: {
        std::vector<PropertySet*> sets{&effect().props};
        for (const auto& p : effect().params.params) sets.push_back(&p->props);
        for (const auto& c : effect().clips) sets.push_back(&c->props);
        return sets[in_.pick(sets.size())]->handle();
      }
    }
  }
  // A parameter, with its type (null when the handle is not a parameter).
  OfxParamHandle param(const ParamTypeDesc*& type) {
    type = nullptr;
    const auto& ps = effect().params.params;
    switch (in_.pick(5)) {
      case 0: return nullptr;
      case 1: return reinterpret_cast<OfxParamHandle>(zeros_);
      case 2: return reinterpret_cast<OfxParamHandle>(effect().params.props.handle());  // wrong kind
      default:
        if (ps.empty()) return nullptr;
        Param* p = ps[in_.pick(ps.size())].get();
        type = p->type;
        return p->handle();
    }
  }
  OfxParamSetHandle param_set() {
    switch (in_.pick(4)) {
      case 0: return nullptr;
      case 1: return reinterpret_cast<OfxParamSetHandle>(zeros_);
      case 2: return reinterpret_cast<OfxParamSetHandle>(effect().props.handle());
      default: return effect().params.handle();
    }
  }
  OfxImageEffectHandle effect_handle() {
    switch (in_.pick(4)) {
      case 0: return nullptr;
      case 1: return reinterpret_cast<OfxImageEffectHandle>(zeros_);
      default: return effect().handle();
    }
  }
  // A name from the spec's lists most of the time, else the fuzzer's own.
  std::string name(const char* const* list, size_t n) {
    if (in_.pick(4) != 0) return list[in_.pick(n)];
    return in_.string(48);
  }
  std::string prop_name() { return name(kPropNames, count(kPropNames)); }
  // NULL sometimes, as a careless plugin passes.
  const char* maybe_null(const std::string& s) { return in_.pick(8) == 0 ? nullptr : s.c_str(); }
  int index() {
    const uint8_t b = in_.byte();
    return b < 200 ? b % 10 : (b < 250 ? -1 : in_.int32());
  }
  double number() { return in_.flag() ? double(int8_t(in_.byte())) : in_.any_double(); }

  void expect(OfxStatus st, const char* call) {
    CELFX_FUZZ_CHECK(known_status(st), std::string(call) + " returned " + std::to_string(st));
  }
  void readable(OfxStatus st, const char* s, const char* call) {
    expect(st, call);
    if (st == kOfxStatOK) CELFX_FUZZ_CHECK(s != nullptr && std::strlen(s) < (1u << 20), call);
  }

  void property_call(int op) {
    const OfxPropertySetHandle h = prop_set();
    const std::string n = prop_name();
    const char* np = maybe_null(n);
    const int i = index();
    const bool null_out = in_.pick(16) == 0;
    switch (op) {
      case 0: expect(props_->propSetPointer(h, np, i, in_.flag() ? zeros_ : nullptr), "propSetPointer"); break;
      case 1: {
        const std::string v = in_.string();
        expect(props_->propSetString(h, np, i, maybe_null(v)), "propSetString");
        break;
      }
      case 2: expect(props_->propSetDouble(h, np, i, number()), "propSetDouble"); break;
      case 3: expect(props_->propSetInt(h, np, i, in_.int32()), "propSetInt"); break;
      case 4: {
        void* v[8] = {zeros_, nullptr, zeros_, nullptr, zeros_, nullptr, zeros_, nullptr};
        expect(props_->propSetPointerN(h, np, i > 8 ? 8 : i, null_out ? nullptr : v), "propSetPointerN");
        break;
      }
      case 5: {
        std::string s[8];
        const char* v[8];
        for (int k = 0; k < 8; ++k) {
          s[k] = k < 2 ? in_.string(16) : std::string("x");
          v[k] = s[k].c_str();
        }
        expect(props_->propSetStringN(h, np, i > 8 ? 8 : i, null_out ? nullptr : v), "propSetStringN");
        break;
      }
      case 6: {
        double v[8];
        for (double& x : v) x = number();
        expect(props_->propSetDoubleN(h, np, i > 8 ? 8 : i, null_out ? nullptr : v), "propSetDoubleN");
        break;
      }
      case 7: {
        int v[8];
        for (int& x : v) x = in_.int32();
        expect(props_->propSetIntN(h, np, i > 8 ? 8 : i, null_out ? nullptr : v), "propSetIntN");
        break;
      }
      case 8: {
        void* v = nullptr;
        expect(props_->propGetPointer(h, np, i, null_out ? nullptr : &v), "propGetPointer");
        break;
      }
      case 9: {
        char* v = nullptr;
        const OfxStatus st = props_->propGetString(h, np, i, null_out ? nullptr : &v);
        if (null_out) expect(st, "propGetString"); else readable(st, v, "propGetString");
        break;
      }
      case 10: {
        double v = 0;
        expect(props_->propGetDouble(h, np, i, null_out ? nullptr : &v), "propGetDouble");
        break;
      }
      case 11: {
        int v = 0;
        expect(props_->propGetInt(h, np, i, null_out ? nullptr : &v), "propGetInt");
        break;
      }
      case 12: {
        void* v[8] = {};
        expect(props_->propGetPointerN(h, np, i > 8 ? 8 : i, null_out ? nullptr : v), "propGetPointerN");
        break;
      }
      case 13: {
        char* v[8] = {};
        const int c = i > 8 ? 8 : i;
        const OfxStatus st = props_->propGetStringN(h, np, c, null_out ? nullptr : v);
        expect(st, "propGetStringN");
        if (st == kOfxStatOK && !null_out)
          for (int k = 0; k < c; ++k) readable(st, v[k], "propGetStringN");
        break;
      }
      case 14: {
        double v[8] = {};
        expect(props_->propGetDoubleN(h, np, i > 8 ? 8 : i, null_out ? nullptr : v), "propGetDoubleN");
        break;
      }
      case 15: {
        int v[8] = {};
        expect(props_->propGetIntN(h, np, i > 8 ? 8 : i, null_out ? nullptr : v), "propGetIntN");
        break;
      }
      case 16: expect(props_->propReset(h, np), "propReset"); break;
      default: {
        int c = 0;
        const OfxStatus st = props_->propGetDimension(h, np, null_out ? nullptr : &c);
        expect(st, "propGetDimension");
        if (st == kOfxStatOK) CELFX_FUZZ_CHECK(c >= 0, n);
        break;
      }
    }
  }

  // paramGetValue and friends: out pointers as the type takes them, into a
  // block big enough for any (NULL now and then).
  OfxStatus get_value(int op, OfxParamHandle h) {
    alignas(16) unsigned char out[4][16] = {};
    void* o[4] = {out[0], out[1], out[2], out[3]};
    if (in_.pick(16) == 0) o[in_.pick(4)] = nullptr;
    const double t1 = number(), t2 = number();
    switch (op) {
      case 0: return params_->paramGetValue(h, o[0], o[1], o[2], o[3]);
      case 1: return params_->paramGetValueAtTime(h, t1, o[0], o[1], o[2], o[3]);
      case 2: return params_->paramGetDerivative(h, t1, o[0], o[1], o[2], o[3]);
      default: return params_->paramGetIntegral(h, t1, t2, o[0], o[1], o[2], o[3]);
    }
  }
  OfxStatus set_value(bool at_time, OfxParamHandle h, const ParamTypeDesc* type) {
    const double t = number();
    if (!type || type->dim == 0) {
      // Not a parameter (or one without a value): the host must refuse before
      // it reads any argument.
      return at_time ? params_->paramSetValueAtTime(h, t, 0.0) : params_->paramSetValue(h, 0.0);
    }
    if (type->is_string) {
      const std::string s = in_.string();
      const char* v = maybe_null(s);
      return at_time ? params_->paramSetValueAtTime(h, t, v) : params_->paramSetValue(h, v);
    }
    if (type->is_int) {
      const int a = in_.int32(), b = in_.int32(), c = in_.int32();
      return at_time ? params_->paramSetValueAtTime(h, t, a, b, c) : params_->paramSetValue(h, a, b, c);
    }
    const double a = number(), b = number(), c = number(), d = number();
    return at_time ? params_->paramSetValueAtTime(h, t, a, b, c, d) : params_->paramSetValue(h, a, b, c, d);
  }

  void parameter_call(int op) {
    const ParamTypeDesc* type = nullptr;
    switch (op) {
      case 0: {
        const std::string t = name(kParamTypes, count(kParamTypes));
        const std::string n = name(kNames, count(kNames));
        OfxPropertySetHandle out = nullptr;
        expect(params_->paramDefine(param_set(), maybe_null(t), maybe_null(n), in_.flag() ? &out : nullptr),
               "paramDefine");
        break;
      }
      case 1: {
        const std::string n = name(kNames, count(kNames));
        OfxParamHandle p = nullptr;
        OfxPropertySetHandle ps = nullptr;
        expect(params_->paramGetHandle(param_set(), maybe_null(n), in_.flag() ? &p : nullptr,
                                       in_.flag() ? &ps : nullptr),
               "paramGetHandle");
        break;
      }
      case 2: {
        OfxPropertySetHandle ps = nullptr;
        expect(params_->paramSetGetPropertySet(param_set(), in_.flag() ? &ps : nullptr), "paramSetGetPropertySet");
        break;
      }
      case 3: {
        OfxPropertySetHandle ps = nullptr;
        const OfxParamHandle h = param(type);
        expect(params_->paramGetPropertySet(h, in_.flag() ? &ps : nullptr), "paramGetPropertySet");
        break;
      }
      case 4: case 5: case 6: case 7: {
        const OfxParamHandle h = param(type);
        expect(get_value(op - 4, h), "paramGetValue*");
        break;
      }
      case 8: case 9: {
        const OfxParamHandle h = param(type);
        expect(set_value(op == 9, h, type), "paramSetValue*");
        break;
      }
      case 10: {
        unsigned n = 0;
        const OfxParamHandle h = param(type);
        expect(params_->paramGetNumKeys(h, in_.flag() ? &n : nullptr), "paramGetNumKeys");
        break;
      }
      case 11: {
        OfxTime t = 0;
        const OfxParamHandle h = param(type);
        expect(params_->paramGetKeyTime(h, unsigned(index()), in_.flag() ? &t : nullptr), "paramGetKeyTime");
        break;
      }
      case 12: {
        int k = 0;
        const OfxParamHandle h = param(type);
        const double t = number();
        expect(params_->paramGetKeyIndex(h, t, int(int8_t(in_.byte())), in_.flag() ? &k : nullptr),
               "paramGetKeyIndex");
        break;
      }
      case 13: {
        const OfxParamHandle h = param(type);
        expect(params_->paramDeleteKey(h, number()), "paramDeleteKey");
        break;
      }
      case 14: {
        const OfxParamHandle h = param(type);
        expect(params_->paramDeleteAllKeys(h), "paramDeleteAllKeys");
        break;
      }
      case 15: {
        const OfxParamHandle to = param(type);
        const OfxParamHandle from = param(type);
        OfxRangeD range{number(), number()};
        expect(params_->paramCopy(to, from, number(), in_.flag() ? &range : nullptr), "paramCopy");
        break;
      }
      case 16: {
        const std::string n = in_.string(16);
        expect(params_->paramEditBegin(param_set(), maybe_null(n)), "paramEditBegin");
        break;
      }
      default: expect(params_->paramEditEnd(param_set()), "paramEditEnd"); break;
    }
  }

  void effect_call(int op) {
    switch (op) {
      case 0: {
        OfxPropertySetHandle ps = nullptr;
        expect(fx_->getPropertySet(effect_handle(), in_.flag() ? &ps : nullptr), "getPropertySet");
        break;
      }
      case 1: {
        OfxParamSetHandle ps = nullptr;
        expect(fx_->getParamSet(effect_handle(), in_.flag() ? &ps : nullptr), "getParamSet");
        break;
      }
      case 2: {
        const std::string n = name(kNames, count(kNames));
        OfxPropertySetHandle ps = nullptr;
        expect(fx_->clipDefine(effect_handle(), maybe_null(n), in_.flag() ? &ps : nullptr), "clipDefine");
        break;
      }
      case 3: {
        const std::string n = name(kNames, count(kNames));
        OfxImageClipHandle c = nullptr;
        OfxPropertySetHandle ps = nullptr;
        expect(fx_->clipGetHandle(effect_handle(), maybe_null(n), in_.flag() ? &c : nullptr,
                                  in_.flag() ? &ps : nullptr),
               "clipGetHandle");
        if (c) {
          OfxPropertySetHandle cps = nullptr;
          expect(fx_->clipGetPropertySet(c, &cps), "clipGetPropertySet");
        }
        break;
      }
      default: become_instance(); break;
    }
  }

  // What create_instance does after DescribeInContext; later calls go to the
  // instance (its descriptor stays alive, as the plugin's does).
  void become_instance() {
    if (instance_) {
      // Inside the instance: enter or leave a render action at some time.
      ctx_.rendering = !ctx_.rendering;
      ctx_.has_time = ctx_.rendering;
      ctx_.time = number();
      ctx_.action = ctx_.rendering ? kOfxImageEffectActionRender : kOfxActionInstanceChanged;
      return;
    }
    auto d = read_descriptor(*effect_, kOfxImageEffectContextGeneral);
    CELFX_FUZZ_CHECK(d != nullptr, "read_descriptor");
    descriptor_ = std::move(d);
    instance_ = std::make_unique<InstanceState>();
    instance_->plugin = plugin_;
    instance_->context = kOfxImageEffectContextGeneral;
    instance_->desc = descriptor_.get();
    instance_->effect = make_instance_handle(*plugin_, *instance_, *effect_);
    ctx_.instance = instance_.get();
    ctx_.sink = instance_.get();
    ctx_.action = kOfxActionCreateInstance;
  }

  void step() {
    const uint8_t op = in_.byte();
    if (op < 18 * 6) {
      property_call(op % 18);
    } else if (op < 18 * 6 + 18 * 7) {
      parameter_call((op - 18 * 6) % 18);
    } else {
      effect_call(op % 5);
    }
  }

  FuzzBytes in_;
  alignas(16) unsigned char zeros_[64];
  std::shared_ptr<PluginState> plugin_;
  std::unique_ptr<EffectHandle> effect_;
  std::unique_ptr<PropertySet> args_;
  std::unique_ptr<celfx::host::EffectDescriptor> descriptor_;
  std::unique_ptr<InstanceState> instance_;
  ActionContext ctx_;
  ActionContext* previous_ = nullptr;
  const OfxPropertySuiteV1* props_ = nullptr;
  const OfxParameterSuiteV1* params_ = nullptr;
  const OfxImageEffectSuiteV1* fx_ = nullptr;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;
  Program program(data, size);
  program.run();
  return 0;
}
