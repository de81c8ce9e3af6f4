// SPDX-License-Identifier: Apache-2.0
// The multi-plane extension (docs/multiplane.md), plugin side: whether a node
// is multi-planar, kFnOfxImageEffectActionGetClipComponents, named layers of
// input clips through the plane suite, and the project the host gives.
//
//  * A node is multi-planar when the host has the plane suite (and says
//    kFnOfxImageEffectPropMultiPlanar) and EffectDesc::wants_planes().
//  * GetClipComponents: Output produces the colour plane (the layer the
//    outputLayer choice picks) and one Natron plane per output layer; each
//    connected input needs its colour plane and those of its planes present
//    (kFnOfxImageEffectPropComponentsPresent) that match ClipDesc::layers.
//    Planes the node does not produce pass through from Source.
//  * fetch_layer(clip, name): the plane of that name among the clip's planes
//    present, fetched with clipGetImagePlane; the colour image (fell_back)
//    when the name is empty, the host is not multi-planar, or the clip has
//    no such plane. Two planes present with the same name: the first wins.
#include "ofx_support/planes.h"
#include "ofx_support/plugin/adapter.h"

namespace celfx::ofx {
namespace {

std::vector<ofx_planes::PlaneDesc> planes_present(const HostSuites& s, OfxPropertySetHandle clip_props) {
  std::vector<ofx_planes::PlaneDesc> out;
  int n = 0;
  if (s.prop->propGetDimension(clip_props, kFnOfxImageEffectPropComponentsPresent, &n) != kOfxStatOK) return out;
  for (int i = 0; i < n; ++i) {
    char* v = nullptr;
    if (s.prop->propGetString(clip_props, kFnOfxImageEffectPropComponentsPresent, i, &v) != kOfxStatOK || !v) continue;
    if (auto p = ofx_planes::decode_plane(v)) {
      bool dup = false;
      for (const auto& q : out) dup = dup || q.name == p->name;
      if (!dup) out.push_back(*p);
    }
  }
  return out;
}

bool clip_connected(const HostSuites& s, const Instance::Clip& c) {
  return Props(*s.prop, c.props).get_int_or(kOfxImageClipPropConnected, 0) != 0;
}

}  // namespace

bool multi_planar(const Plugin& plugin, const HostSuites& s) { return s.plane && plugin.desc.wants_planes(); }

std::string output_plane(const OutputLayerDesc& layer) {
  return ofx_planes::encode_plane({layer.name, layer.channels, layer.label});
}

bool layer_matches(const std::vector<std::string>& patterns, std::string_view name) {
  for (const std::string& p : patterns) {
    if (!p.empty() && p.back() == '*') {
      if (name.substr(0, p.size() - 1) == std::string_view(p).substr(0, p.size() - 1)) return true;
    } else if (p == name) {
      return true;
    }
  }
  return false;
}

OfxStatus clip_components(Instance& inst, const HostSuites& s, const Props& in, const Props& out) {
  if (!multi_planar(*inst.plugin, s)) return kOfxStatReplyDefault;
  const EffectDesc& d = inst.plugin->desc;
  const std::string prefix = kFnOfxImageEffectActionGetClipComponentsPropString;
  std::vector<std::string> produced{kFnOfxImagePlaneColour};
  for (const OutputLayerDesc& o : d.outputs) {
    const std::string p = output_plane(o);
    if (!p.empty()) produced.push_back(p);
  }
  out.set_strings((prefix + kOfxImageEffectOutputClipName).c_str(), produced);
  for (const auto& [name, clip] : inst.inputs) {
    std::vector<std::string> needed{kFnOfxImagePlaneColour};
    if (clip.desc && !clip.desc->layers.empty() && clip_connected(s, clip))
      for (const auto& p : planes_present(s, clip.props))
        if (layer_matches(clip.desc->layers, p.name)) needed.push_back(ofx_planes::encode_plane({p.name, p.channels, ""}));
    out.set_strings((prefix + name).c_str(), needed, Need::Optional);
  }
  out.set_string(kFnOfxImageEffectPropPassThroughClip, kOfxImageEffectSimpleSourceClipName, Need::Optional);
  out.set_double(kFnOfxImageEffectPropPassThroughTime, in.get_double_or(kOfxPropTime, 0.0), Need::Optional);
  out.set_int(kFnOfxImageEffectPropPassThroughView, 0, Need::Optional);
  return kOfxStatOK;
}

Roi read_project(const HostSuites& s, const Instance& inst, const ActionArgs& args) {
  if (!inst.handle) return Roi();
  OfxPropertySetHandle h = nullptr;
  if (s.effect->getPropertySet(inst.handle, &h) != kOfxStatOK || !h) return Roi();
  Props p(*s.prop, h);
  const double w = p.get_double_or(kOfxImageEffectPropProjectSize, 0.0, 0);
  const double hgt = p.get_double_or(kOfxImageEffectPropProjectSize, 0.0, 1);
  if (!(w > 0) || !(hgt > 0)) return Roi();
  const double ox = p.get_double_or(kOfxImageEffectPropProjectOffset, 0.0, 0);
  const double oy = p.get_double_or(kOfxImageEffectPropProjectOffset, 0.0, 1);
  const double par = p.get_double_or(kOfxImageEffectPropProjectPixelAspectRatio, 1.0);
  OfxRectD r{ox, oy, ox + w, oy + hgt};
  (void)par;  // canonical x already includes the pixel aspect; celfx nodes work in square pixels
  return canonical_to_pixels(r, args.scale_x, args.scale_y);
}

std::vector<std::string> ClipInputs::layers(std::string_view clip) const {
  std::vector<std::string> out;
  const Instance::Clip& c = inst_.input(clip);
  if (!multi_planar(*inst_.plugin, *s_) || !clip_connected(*s_, c)) return out;
  for (const auto& p : planes_present(*s_, c.props)) out.push_back(p.name);
  return out;
}

std::optional<InputImage> ClipInputs::fetch_layer(std::string_view clip, std::string_view layer, double time,
                                                  const Roi& region, bool* fell_back) const {
  const Instance::Clip& c = inst_.input(clip);
  if (fell_back) *fell_back = true;
  if (layer.empty() || !multi_planar(*inst_.plugin, *s_)) return fetch(clip, time, region);
  if (!c.desc || !layer_matches(c.desc->layers, layer))
    throw Error("clip '" + std::string(clip) + "': layer '" + std::string(layer) +
                "' is not one the node declares it reads (ClipDesc::layers)");
  if (!clip_connected(*s_, c)) return std::nullopt;
  std::optional<ofx_planes::PlaneDesc> found;
  for (const auto& p : planes_present(*s_, c.props))
    if (p.name == layer) found = p;
  if (!found) return fetch(clip, time, region);
  const std::string plane = ofx_planes::encode_plane({found->name, found->channels, ""});
  OfxRectD r{};
  if (!region.empty()) r = pixels_to_canonical(region, sx_, sy_);
  OfxPropertySetHandle h = nullptr;
  const OfxStatus st = s_->plane->clipGetImagePlane(c.handle, time, 0, plane.c_str(), region.empty() ? nullptr : &r, &h);
  if (st != kOfxStatOK || !h) {
    if (st == kOfxStatFailed) return std::nullopt;  // no image there
    if (st == kOfxStatErrUnsupported) return fetch(clip, time, region);  // planes off in this host after all
    throw Error("clip '" + std::string(clip) + "': the host refused plane '" + std::string(layer) + "' (OFX status " +
                    std::to_string(st) + ")",
                StatusCode::BadInput);
  }
  auto s = s_;
  ImageRef img(h, [s](OfxPropertySetHandle i) { s->effect->clipReleaseImage(i); });
  HostImage im = image_layout(*s_, img.get(), clip);
  if (!im.data || im.bounds.empty()) return std::nullopt;
  if (im.nchannels != int(found->channels.size()))
    throw Error("clip '" + std::string(clip) + "', plane '" + std::string(layer) + "': the host sent " +
                    std::to_string(im.nchannels) + " channels, the plane has " +
                    std::to_string(found->channels.size()),
                StatusCode::BadInput);
  if (fell_back) *fell_back = false;
  return input_image(im, std::move(img), false);
}

}  // namespace celfx::ofx
