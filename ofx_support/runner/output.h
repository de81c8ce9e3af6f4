// SPDX-License-Identifier: Apache-2.0
#pragma once
// Writing what the runner produced: multi-layer EXR frames and display-
// referred PNG previews.

#include <string>

#include "core/io/layers.h"
#include "core/status.h"

namespace celfx::runner {

struct OutputOptions {
  std::string compression = "zip";
  std::string data_type;  ///< "half", "float" or "" (keep each layer's)
};

/// Writes `frame` to `path`. EXR: every layer. Other formats: the layer
/// `layer` (the main one when empty) through the OCIO display transform.
Status write_frame(const std::string& path, const LayerSet& frame, const std::string& layer,
                   const OutputOptions& options);

/// Writes `layer` of `frame` as a display-referred 8-bit image (PNG, JPEG).
Status write_preview(const std::string& path, const LayerSet& frame, const std::string& layer);

}  // namespace celfx::runner
