// SPDX-License-Identifier: Apache-2.0
// Which properties each OFX object carries, with their types, dimensions and
// defaults (ofxPropertiesByObject in the specification). A property missing
// here is unknown to the plugin (kOfxStatErrUnknown).
#include <cfloat>
#include <climits>

#include "ofx_support/host/internal.h"

namespace celfx::host::detail {

namespace {
// Names the ABI headers do not declare (interact and custom-param pointers,
// 1.4 additions); values from the specification.
constexpr const char* kOverlayInteractV1 = "OfxImageEffectPluginPropOverlayInteractV1";
constexpr const char* kParamInteractV1 = "OfxParamPropInteractV1";
constexpr const char* kParamInteractSize = "OfxParamPropInteractSize";
constexpr const char* kParamInteractSizeAspect = "OfxParamPropInteractSizeAspect";
constexpr const char* kParamInteractMinimumSize = "OfxParamPropInteractMinimumSize";
constexpr const char* kParamInteractPreferedSize = "OfxParamPropInteractPreferedSize";
constexpr const char* kParamCustomCallbackV1 = "OfxParamPropCustomCallbackV1";
constexpr const char* kParamShowTimeMarker = "OfxParamPropShowTimeMarker";
constexpr const char* kParamHasHostOverlayHandle = "OfxParamPropHasHostOverlayHandle";
constexpr const char* kParamUseHostOverlayHandle = "OfxParamPropUseHostOverlayHandle";
constexpr const char* kPluginParamPageOrder = "OfxPluginPropParamPageOrder";
constexpr const char* kParamSetNeedsSyncing = "OfxPropParamSetNeedsSyncing";
constexpr const char* kParamInvalidateValueChange = "OfxParamInvalidateValueChange";

void def_labels(PropertySet& ps, const std::string& label) {
  ps.def_string(kOfxPropLabel, {label});
  ps.def_string(kOfxPropShortLabel, {label});
  ps.def_string(kOfxPropLongLabel, {label});
}
}  // namespace

void define_host_props(PropertySet& ps) {
  ps.def_string(kOfxPropType, {kOfxTypeImageEffectHost});
  ps.def_string(kOfxPropName, {"org.celfx.host"});
  ps.def_string(kOfxPropLabel, {"celfx"});
  ps.def_int(kOfxPropVersion, {CELFX_VERSION_MAJOR, CELFX_VERSION_MINOR, CELFX_VERSION_PATCH}, -1);
  ps.def_string(kOfxPropVersionLabel, {CELFX_VERSION});
  ps.def_int(kOfxPropAPIVersion, {1, 4}, -1);
  ps.def_int(kOfxImageEffectHostPropIsBackground, {1});
  ps.def_int(kOfxImageEffectPropSupportsOverlays, {0});
  ps.def_int(kOfxImageEffectPropSupportsMultiResolution, {1});
  ps.def_int(kOfxImageEffectPropSupportsTiles, {1});
  ps.def_int(kOfxImageEffectPropTemporalClipAccess, {1});
  ps.def_string(kOfxImageEffectPropSupportedComponents, {kOfxImageComponentRGBA, kOfxImageComponentAlpha}, -1);
  ps.def_string(kOfxImageEffectPropSupportedContexts,
                {kOfxImageEffectContextFilter, kOfxImageEffectContextGeneral}, -1);
  ps.def_string(kOfxImageEffectPropSupportedPixelDepths, {kOfxBitDepthFloat}, -1);
  ps.def_int(kOfxImageEffectPropSupportsMultipleClipDepths, {0});
  ps.def_int(kOfxImageEffectPropSupportsMultipleClipPARs, {0});
  ps.def_int(kOfxImageEffectPropSetableFrameRate, {0});
  ps.def_int(kOfxImageEffectPropSetableFielding, {0});
  ps.def_int(kOfxImageEffectInstancePropSequentialRender, {2});
  ps.def_string(kOfxImageEffectHostPropNativeOrigin, {kOfxImageEffectHostPropNativeOriginBottomLeft});
  ps.def_string(kOfxImageEffectPropOpenGLRenderSupported, {"false"});
  ps.def_int(kOfxImageEffectPropRenderQualityDraft, {0});
  ps.def_int(kFnOfxImageEffectPropMultiPlanar, {multiplane_offered() ? 1 : 0});
  ps.def_int(kOfxParamHostPropSupportsCustomInteract, {0});
  ps.def_int(kOfxParamHostPropSupportsStringAnimation, {1});
  ps.def_int(kOfxParamHostPropSupportsChoiceAnimation, {1});
  ps.def_int(kOfxParamHostPropSupportsBooleanAnimation, {1});
  ps.def_int(kOfxParamHostPropSupportsCustomAnimation, {0});
  ps.def_int(kOfxParamHostPropMaxParameters, {-1});
  ps.def_int(kOfxParamHostPropMaxPages, {0});
  ps.def_int(kOfxParamHostPropPageRowColumnCount, {0, 0});
  ps.def_pointer(kOfxPropHostOSHandle, {nullptr});
}

void define_effect_descriptor_props(PropertySet& ps, const std::string& file_path) {
  ps.def_string(kOfxPropType, {kOfxTypeImageEffect});
  def_labels(ps, "");
  ps.def_int(kOfxPropVersion, {}, -1);
  ps.def_string(kOfxPropVersionLabel, {""});
  ps.def_string(kOfxPropPluginDescription, {""});
  ps.def_string(kOfxImageEffectPropSupportedContexts, {}, -1);
  ps.def_string(kOfxImageEffectPluginPropGrouping, {""});
  ps.def_int(kOfxImageEffectPluginPropSingleInstance, {0});
  ps.def_string(kOfxImageEffectPluginRenderThreadSafety, {kOfxImageEffectRenderInstanceSafe});
  ps.def_int(kOfxImageEffectPluginPropHostFrameThreading, {1});
  ps.def_pointer(kOverlayInteractV1, {nullptr});
  ps.def_int(kOfxImageEffectPropSupportsMultiResolution, {1});
  ps.def_int(kOfxImageEffectPropSupportsTiles, {1});
  ps.def_int(kOfxImageEffectPropTemporalClipAccess, {0});
  ps.def_string(kOfxImageEffectPropSupportedPixelDepths, {}, -1);
  ps.def_int(kOfxImageEffectPluginPropFieldRenderTwiceAlways, {1});
  ps.def_int(kOfxImageEffectPropSupportsMultipleClipDepths, {0});
  ps.def_int(kOfxImageEffectPropSupportsMultipleClipPARs, {0});
  ps.def_string(kOfxImageEffectPropClipPreferencesSlaveParam, {}, -1);
  ps.def_int(kOfxImageEffectInstancePropSequentialRender, {0});
  ps.def_int(kFnOfxImageEffectPropMultiPlanar, {0});
  ps.def_int(kFnOfxImageEffectPropPassThroughComponents, {0});
  ps.def_string(kOfxPluginPropFilePath, {file_path});
  ps.def_string(kOfxImageEffectPropOpenGLRenderSupported, {"false"});
  ps.def_int(kOfxImageEffectPropRenderQualityDraft, {0});
  ps.def_string(kOfxPropIcon, {"", ""});
  ps.def_string(kPluginParamPageOrder, {}, -1);
}

void define_effect_instance_props(PropertySet& ps, const std::string& context) {
  ps.def_string(kOfxPropType, {kOfxTypeImageEffectInstance});
  ps.def_string(kOfxImageEffectPropContext, {context});
  ps.def_pointer(kOfxPropInstanceData, {nullptr});
  ps.def_double(kOfxImageEffectPropProjectSize, {1920, 1080});
  ps.def_double(kOfxImageEffectPropProjectOffset, {0, 0});
  ps.def_double(kOfxImageEffectPropProjectExtent, {1920, 1080});
  ps.def_double(kOfxImageEffectPropProjectPixelAspectRatio, {1.0});
  ps.def_double(kOfxImageEffectInstancePropEffectDuration, {1.0});
  ps.def_double(kOfxImageEffectPropFrameRate, {24.0});
  ps.def_int(kOfxPropIsInteractive, {0});
}

void define_clip_descriptor_props(PropertySet& ps, const std::string& name) {
  ps.def_string(kOfxPropType, {kOfxTypeClip});
  ps.def_string(kOfxPropName, {name});
  def_labels(ps, name);
  ps.def_string(kOfxImageEffectPropSupportedComponents, {}, -1);
  ps.def_int(kOfxImageEffectPropTemporalClipAccess, {0});
  ps.def_int(kOfxImageClipPropOptional, {0});
  ps.def_string(kOfxImageClipPropFieldExtraction, {kOfxImageFieldDoubled});
  ps.def_int(kOfxImageClipPropIsMask, {0});
  ps.def_int(kOfxImageEffectPropSupportsTiles, {1});
}

void define_clip_instance_props(PropertySet& ps) {
  ps.def_string(kOfxImageEffectPropPixelDepth, {kOfxBitDepthFloat});
  ps.def_string(kOfxImageEffectPropComponents, {kOfxImageComponentRGBA});
  ps.def_string(kOfxImageClipPropUnmappedPixelDepth, {kOfxBitDepthFloat});
  ps.def_string(kOfxImageClipPropUnmappedComponents, {kOfxImageComponentRGBA});
  ps.def_string(kOfxImageEffectPropPreMultiplication, {kOfxImagePreMultiplied});
  ps.def_double(kOfxImagePropPixelAspectRatio, {1.0});
  ps.def_double(kOfxImageEffectPropFrameRate, {24.0});
  ps.def_double(kOfxImageEffectPropFrameRange, {0, 0});
  ps.def_string(kOfxImageClipPropFieldOrder, {kOfxImageFieldNone});
  ps.def_int(kOfxImageClipPropConnected, {0});
  ps.def_double(kOfxImageEffectPropUnmappedFrameRange, {0, 0});
  ps.def_double(kOfxImageEffectPropUnmappedFrameRate, {24.0});
  ps.def_int(kOfxImageClipPropContinuousSamples, {0});
  ps.def_string(kFnOfxImageEffectPropComponentsPresent, {kFnOfxImagePlaneColour}, -1);
}

void define_param_props(PropertySet& ps, const ParamTypeDesc& type, const std::string& name) {
  ps.def_string(kOfxPropType, {kOfxTypeParameter});
  ps.def_string(kOfxPropName, {name});
  def_labels(ps, name);
  ps.def_string(kOfxParamPropType, {type.name});
  ps.def_int(kOfxParamPropSecret, {0});
  ps.def_string(kOfxParamPropHint, {""});
  ps.def_string(kOfxParamPropScriptName, {name});
  ps.def_string(kOfxParamPropParent, {""});
  ps.def_int(kOfxParamPropEnabled, {1});
  ps.def_pointer(kOfxParamPropDataPtr, {nullptr});
  ps.def_string(kOfxPropIcon, {"", ""});
  ps.def_pointer(kParamInteractV1, {nullptr});
  ps.def_double(kParamInteractSize, {0, 0});
  ps.def_double(kParamInteractSizeAspect, {1.0});
  ps.def_int(kParamInteractMinimumSize, {10, 10});
  ps.def_int(kParamInteractPreferedSize, {10, 10});
  ps.def_int(kParamHasHostOverlayHandle, {0});
  ps.def_int(kParamUseHostOverlayHandle, {0});

  const bool valued = type.dim > 0;
  if (valued) {
    if (type.is_string) {
      ps.def_string(kOfxParamPropDefault, {""});
    } else if (type.is_int) {
      ps.def_int(kOfxParamPropDefault, std::vector<int>(size_t(type.dim), 0));
    } else {
      ps.def_double(kOfxParamPropDefault, std::vector<double>(size_t(type.dim), 0.0));
    }
    ps.def_int(kOfxParamPropAnimates, {type.kind == ParamKind::Custom ? 0 : 1});
    ps.def_int(kOfxParamPropIsAnimating, {0});
    ps.def_int(kOfxParamPropIsAutoKeying, {0});
    ps.def_int(kOfxParamPropPersistant, {1});
    ps.def_int(kOfxParamPropEvaluateOnChange, {1});
    ps.def_int(kOfxParamPropPluginMayWrite, {0});
    ps.def_string(kOfxParamPropCacheInvalidation, {kParamInvalidateValueChange});
    ps.def_int(kOfxParamPropCanUndo, {1});
  } else if (type.kind == ParamKind::PushButton) {
    ps.def_int(kOfxParamPropEvaluateOnChange, {0});
    ps.def_int(kOfxParamPropCanUndo, {1});
  }
  if (type.has_range) {
    const size_t n = size_t(type.dim);
    if (type.is_int) {
      ps.def_int(kOfxParamPropMin, std::vector<int>(n, INT_MIN));
      ps.def_int(kOfxParamPropMax, std::vector<int>(n, INT_MAX));
      ps.def_int(kOfxParamPropDisplayMin, std::vector<int>(n, INT_MIN));
      ps.def_int(kOfxParamPropDisplayMax, std::vector<int>(n, INT_MAX));
    } else {
      const bool colour = type.kind == ParamKind::RGB || type.kind == ParamKind::RGBA;
      ps.def_double(kOfxParamPropMin, std::vector<double>(n, colour ? 0.0 : -DBL_MAX));
      ps.def_double(kOfxParamPropMax, std::vector<double>(n, colour ? 1.0 : DBL_MAX));
      ps.def_double(kOfxParamPropDisplayMin, std::vector<double>(n, colour ? 0.0 : -DBL_MAX));
      ps.def_double(kOfxParamPropDisplayMax, std::vector<double>(n, colour ? 1.0 : DBL_MAX));
    }
  }
  if (type.is_double) {
    ps.def_double(kOfxParamPropIncrement, {1.0});
    ps.def_int(kOfxParamPropDigits, {2});
    if (type.kind != ParamKind::RGB && type.kind != ParamKind::RGBA) {
      ps.def_string(kOfxParamPropDoubleType, {kOfxParamDoubleTypePlain});
      ps.def_string(kOfxParamPropDefaultCoordinateSystem, {kOfxParamCoordinatesCanonical});
    }
    if (type.kind == ParamKind::Double) ps.def_int(kParamShowTimeMarker, {0});
  }
  if (type.dim > 1) {
    static const char* const xyzw[] = {"x", "y", "z", "w"};
    static const char* const rgba[] = {"r", "g", "b", "a"};
    const bool colour = type.kind == ParamKind::RGB || type.kind == ParamKind::RGBA;
    std::vector<std::string> labels;
    for (int k = 0; k < type.dim; ++k) labels.emplace_back(colour ? rgba[k] : xyzw[k]);
    ps.def_string(kOfxParamPropDimensionLabel, labels);
  }
  switch (type.kind) {
    case ParamKind::Choice: ps.def_string(kOfxParamPropChoiceOption, {}, -1); break;
    case ParamKind::String:
      ps.def_string(kOfxParamPropStringMode, {kOfxParamStringIsSingleLine});
      ps.def_int(kOfxParamPropStringFilePathExists, {1});
      break;
    case ParamKind::Custom: ps.def_pointer(kParamCustomCallbackV1, {nullptr}); break;
    case ParamKind::Group: ps.def_int(kOfxParamPropGroupOpen, {1}); break;
    case ParamKind::Page: ps.def_string(kOfxParamPropPageChild, {}, -1); break;
    default: break;
  }
}

void define_image_props(PropertySet& ps) {
  ps.def_string(kOfxPropType, {kOfxTypeImage});
  ps.def_string(kOfxImageEffectPropPixelDepth, {kOfxBitDepthFloat});
  ps.def_string(kOfxImageEffectPropComponents, {kOfxImageComponentRGBA});
  ps.def_string(kOfxImageEffectPropPreMultiplication, {kOfxImagePreMultiplied});
  ps.def_double(kOfxImageEffectPropRenderScale, {1.0, 1.0});
  ps.def_double(kOfxImagePropPixelAspectRatio, {1.0});
  ps.def_pointer(kOfxImagePropData, {nullptr});
  ps.def_int(kOfxImagePropBounds, {0, 0, 0, 0});
  ps.def_int(kOfxImagePropRegionOfDefinition, {0, 0, 0, 0});
  ps.def_int(kOfxImagePropRowBytes, {0});
  ps.def_string(kOfxImagePropField, {kOfxImageFieldNone});
  ps.def_string(kOfxImagePropUniqueIdentifier, {""});
}

void define_param_set_props(PropertySet& ps) { ps.def_int(kParamSetNeedsSyncing, {0}); }

}  // namespace celfx::host::detail
