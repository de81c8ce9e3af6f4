// SPDX-License-Identifier: Apache-2.0
#include "ofx_support/runner/output.h"

#include <algorithm>
#include <cctype>

#include "core/color/color.h"
#include "core/io/exr_io.h"
#include "ofx_support/runner/inputs.h"
#include "ofx_support/runner/text.h"

namespace celfx::runner {
namespace {

bool is_exr(const std::string& path) {
  return to_lower(path.substr(path.find_last_of('.') + 1)) == "exr";
}

}  // namespace

Status write_preview(const std::string& path, const LayerSet& frame, const std::string& layer_name) {
  const std::string name = layer_name.empty() ? std::string(kMainLayer) : layer_name;
  const Layer* layer = frame.find(name);
  if (!layer) {
    std::string have;
    for (const auto& l : frame.layers) have += (have.empty() ? "" : ", ") + l.name;
    return Status::bad_param("no layer '" + name + "' to write to " + path + " (layers: " + have + ")");
  }
  // Share the layer's pixels with rgba_of_layer without copying them.
  std::shared_ptr<const Layer> keep(std::shared_ptr<const Layer>(), layer);
  std::shared_ptr<const Image> rgba = rgba_of_layer(keep);
  std::shared_ptr<const ColorConfig> cfg;
  try {
    cfg = ColorConfig::default_config();
  } catch (const Error& e) {
    return Status::error(e.what());
  }
  Image display(rgba->bounds(), 4);
  const std::string d = cfg->default_display();
  if (Status s = apply_display_view(display.view(), rgba->cview(), d, cfg->default_view(d)); !s)
    return Status::error(path + ": " + s.message(), s.code());
  return write_image(path, display.cview(), {"R", "G", "B", "A"}, frame.display_window);
}

Status write_frame(const std::string& path, const LayerSet& frame, const std::string& layer,
                   const OutputOptions& options) {
  if (!is_exr(path)) return write_preview(path, frame, layer);
  WriteOptions wo;
  wo.compression = options.compression;
  if (!options.data_type.empty()) wo.storage = options.data_type == "half" ? StorageType::Half : StorageType::Float;
  return write_layers(path, frame, wo);
}

}  // namespace celfx::runner
