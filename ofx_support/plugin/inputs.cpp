// SPDX-License-Identifier: Apache-2.0
// celfx::Inputs over OFX clips, and fetching host images.
//
// Float images are wrapped without copying: the view's origin is the host's
// data pointer (the pixel at bounds x1,y1), its row stride the host's
// rowBytes (padded or negative), its bounds the host's. Images in another
// depth are converted to an owned float image and released at once.
#include "ofx_support/plugin/adapter.h"

namespace celfx::ofx {
namespace {

bool is_connected(const HostSuites& s, const Instance::Clip& c) {
  return Props(*s.prop, c.props).get_int_or(kOfxImageClipPropConnected, 0) != 0;
}

}  // namespace

ImageRef fetch_image(const std::shared_ptr<const HostSuites>& s, OfxImageClipHandle clip, double time,
                     const OfxRectD* region) {
  OfxPropertySetHandle h = nullptr;
  if (s->effect->clipGetImage(clip, time, region, &h) != kOfxStatOK || !h) return nullptr;
  // The deleter keeps the suites alive for as long as the image.
  return ImageRef(h, [s](OfxPropertySetHandle img) { s->effect->clipReleaseImage(img); });
}

HostImage image_layout(const HostSuites& s, OfxPropertySetHandle image, std::string_view clip) {
  Props p(*s.prop, image);
  HostImage im;
  im.data = p.get_pointer(kOfxImagePropData);
  auto b = p.get_ints<4>(kOfxImagePropBounds);
  im.bounds = Roi(b[0], b[1], b[2], b[3]);
  im.row_bytes = p.get_int(kOfxImagePropRowBytes);
  const std::string comps = p.get_string(kOfxImageEffectPropComponents);
  im.nchannels = components_count(comps);
  if (im.nchannels == 0)
    throw Error("clip '" + std::string(clip) + "': the host sent an image with components '" + comps +
                    "', which celfx does not handle (RGBA, RGB and Alpha only)",
                StatusCode::BadInput);
  const std::string depth = p.get_string(kOfxImageEffectPropPixelDepth);
  auto d = parse_depth(depth);
  if (!d)
    throw Error("clip '" + std::string(clip) + "': the host sent an image of pixel depth '" + depth +
                    "', which celfx does not handle",
                StatusCode::BadInput);
  im.depth = *d;
  return im;
}

bool ClipInputs::connected(std::string_view clip) const { return is_connected(*s_, inst_.input(clip)); }

std::optional<InputImage> ClipInputs::fetch(std::string_view clip, double time, const Roi& region) const {
  const Instance::Clip& c = inst_.input(clip);
  if (!is_connected(*s_, c)) return std::nullopt;
  OfxRectD r{};
  if (!region.empty()) r = pixels_to_canonical(region, sx_, sy_);
  ImageRef img = fetch_image(s_, c.handle, time, region.empty() ? nullptr : &r);
  if (!img) return std::nullopt;
  HostImage im = image_layout(*s_, img.get(), clip);
  if (!im.data || im.bounds.empty()) return std::nullopt;

  const std::string premult =
      Props(*s_->prop, img.get()).get_string_or(kOfxImageEffectPropPreMultiplication, kOfxImagePreMultiplied);
  return input_image(im, std::move(img), premult != kOfxImageUnPreMultiplied);
}

InputImage input_image(const HostImage& im, ImageRef img, bool premultiplied) {
  InputImage out;
  out.premultiplied = premultiplied;
  if (im.depth == Depth::Float) {
    out.view = ConstImageView(static_cast<const float*>(im.data), im.bounds, im.nchannels, im.row_bytes);
    out.holder = std::move(img);
  } else {
    auto owned = std::make_shared<Image>(to_float(im));
    out.view = owned->cview();
    out.holder = std::move(owned);
  }
  return out;
}

Roi ClipInputs::region_of_definition(std::string_view clip, double time) const {
  const Instance::Clip& c = inst_.input(clip);
  if (!is_connected(*s_, c)) return Roi();
  OfxRectD r{};
  if (s_->effect->clipGetRegionOfDefinition(c.handle, time, &r) != kOfxStatOK) return Roi();
  return canonical_to_pixels(r, sx_, sy_);
}

std::pair<double, double> ClipInputs::frame_range(std::string_view clip) const {
  Props p(*s_->prop, inst_.input(clip).props);
  return {p.get_double_or(kOfxImageEffectPropFrameRange, 0.0, 0), p.get_double_or(kOfxImageEffectPropFrameRange, 0.0, 1)};
}

}  // namespace celfx::ofx
