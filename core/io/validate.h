// SPDX-License-Identifier: Apache-2.0
#pragma once
// Pixel sanity checks on frames read from disk or about to be written.
//
// Shared rules: a failed Status (BadInput) starts with `context` (typically
// the file name, see exr_io.h), names the layer, the number of bad values and
// the first bad one: its canonical pixel position (x, y; y up, see roi.h) and
// channel. "First" is in scan order: bottom row first, left to right, channel
// by channel.

#include <string>

#include "core/image/image.h"
#include "core/io/layers.h"
#include "core/status.h"

namespace celfx {

/// Fails when any value of `layer` is NaN or infinite.
Status check_finite(const Layer& layer, const std::string& context);

/// Every layer of `frame`; the first layer with bad values is reported.
Status check_finite(const LayerSet& frame, const std::string& context);

/// Any float image; `context` should name what the pixels are (file, layer).
/// Channels are reported by index.
Status check_finite(ConstImageView view, const std::string& context);

}  // namespace celfx
