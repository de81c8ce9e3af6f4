// SPDX-License-Identifier: Apache-2.0
#pragma once
// Pixel formats of host images, and how an output layer fills the Output clip.
//
// celfx computes in float. The plugins declare only float pixels, so a host
// that follows the declaration never sends anything else; should a host send
// 8-bit, 16-bit or half images anyway, inputs are converted to float and the
// output is converted back, instead of being misread.
//
// Output layers: a layer with n channels is packed into the first n channels
// of the RGBA Output image; channels n..2 are set to 0 and, when n < 4, alpha
// is set to 1 so that hosts show the layer opaque instead of invisible (a
// 3-channel normal layer N.XYZ shows as RGB = XYZ, A = 1; a 1-channel depth
// layer as R = Z, G = B = 0, A = 1). Into an RGB image the first three of
// those go; into an Alpha image goes the alpha, or the layer's only channel
// for a 1-channel layer.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/image/image.h"

namespace celfx::ofx {

enum class Depth { Byte, Short, Half, Float };

/// The depth named by an OFX bit-depth string; std::nullopt for others.
std::optional<Depth> parse_depth(std::string_view ofx_depth);

/// An image as the host lays it out.
struct HostImage {
  void* data = nullptr;  ///< pixel (bounds.x1, bounds.y1)
  Roi bounds;
  std::ptrdiff_t row_bytes = 0;
  int nchannels = 0;
  Depth depth = Depth::Float;
};

/// Converts a non-float host image into an owned float image (same bounds and
/// channels, values normalised to 0..1 for the integer depths).
Image to_float(const HostImage& src);

/// Writes `layer` (1 to 4 channels) over layer.bounds() into `dst`, packed as
/// described above and converted to dst's depth.
void write_layer(ConstImageView layer, const HostImage& dst);

float half_to_float(uint16_t h);
uint16_t float_to_half(float f);

}  // namespace celfx::ofx
