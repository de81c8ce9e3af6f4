// SPDX-License-Identifier: Apache-2.0
#include "ofx_support/runner/inputs.h"

#include <algorithm>
#include <cctype>

#include "core/color/color.h"
#include "ofx_support/runner/timings.h"
#include "core/io/exr_io.h"
#include "core/io/validate.h"
#include "ofx_support/runner/text.h"

namespace celfx::runner {
namespace {

}  // namespace

Status load_linear_frame(LayerSet& dst, const std::string& path, const std::string& colorspace) {
  {
    PhaseTimer t(Phase::Read);
    if (Status s = read_layers(dst, path); !s) return s;
  }
  PhaseTimer t(Phase::Colour);
  std::shared_ptr<const ColorConfig> cfg;
  try {
    cfg = ColorConfig::default_config();
  } catch (const Error& e) {
    return Status::error(e.what());
  }
  const std::string file_cs = dst.metadata.get_string("oiio:ColorSpace");
  const std::string from = colorspace.empty() ? cfg->guess_file_colorspace(file_cs, path) : cfg->resolve(colorspace);
  if (from.empty()) return Status::bad_param("unknown colour space '" + colorspace + "' for " + path);
  const std::string to = cfg->working_space();
  const bool straight = dst.metadata.get_int("oiio:UnassociatedAlpha", 0) != 0;
  for (Layer& l : dst.layers) {
    if (l.name != kMainLayer) continue;  // only colour is converted; data layers stay as they are
    if (from != to && !cfg->is_data(from) && l.image.nchannels() >= 3)
      if (Status s = convert_colorspace(l.image.view(), l.image.cview(), from, to); !s)
        return Status::error(path + ": " + s.message(), s.code());
    const int a = l.channel_index("A");
    if (straight && a >= 0) {
      const Roi& b = l.image.bounds();
      for (int y = b.y1; y < b.y2; ++y)
        for (int x = b.x1; x < b.x2; ++x) {
          float* p = l.image.pixel(x, y);
          for (int c = 0; c < l.image.nchannels(); ++c)
            if (c != a) p[c] *= p[a];
        }
    }
  }
  if (from != to) dst.metadata.attribute("oiio:ColorSpace", to);
  dst.metadata.remove("oiio:UnassociatedAlpha");
  return check_finite(dst, path);
}

Status FrameReader::open(std::unique_ptr<FrameReader>& dst, const std::string& spec, const std::string& colorspace) {
  std::unique_ptr<FrameReader> r(new FrameReader);
  if (Status s = FramePattern::parse(r->pattern_, spec); !s) return s;
  r->colorspace_ = colorspace;
  if (r->pattern_.is_sequence()) {
    r->frames_ = r->pattern_.frames_on_disk();
    if (r->frames_.empty()) return Status::bad_input("no file of the sequence " + spec + " exists");
  }
  dst = std::move(r);
  return Status::ok();
}

std::pair<int, int> FrameReader::frame_range(std::pair<int, int> fallback) const {
  if (!is_sequence() || frames_.empty()) return fallback;
  return {frames_.front(), frames_.back()};
}

Status FrameReader::read(std::shared_ptr<const LayerSet>& dst, int frame) {
  dst.reset();
  const int key = is_sequence() ? frame : 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = cache_.find(key);
    if (it != cache_.end()) {
      dst = it->second;
      return Status::ok();
    }
  }
  if (is_sequence() && !std::binary_search(frames_.begin(), frames_.end(), frame)) return Status::ok();
  auto set = std::make_shared<LayerSet>();
  if (Status s = load_linear_frame(*set, path(frame), colorspace_); !s) {
    // A sequence's error names its frame too (the file name holds it, but
    // render managers and users look for the frame number).
    if (is_sequence()) return Status::error("frame " + std::to_string(frame) + ": " + s.message(), s.code());
    return s;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  if (cache_.size() >= keep_) {
    // Drop the frame farthest from the one asked for.
    auto far = std::max_element(cache_.begin(), cache_.end(), [&](const auto& a, const auto& b) {
      return std::abs(a.first - key) < std::abs(b.first - key);
    });
    cache_.erase(far);
  }
  cache_[key] = set;
  dst = set;
  return Status::ok();
}

void FrameReader::keep_frames(size_t n) {
  std::lock_guard<std::mutex> lock(mutex_);
  keep_ = std::max<size_t>(1, n);
  while (cache_.size() > keep_) cache_.erase(cache_.begin());
}

std::shared_ptr<const Layer> find_layer_nocase(const std::vector<std::shared_ptr<const Layer>>& layers,
                                               const std::string& name) {
  const std::string n = to_lower(name);
  for (const auto& l : layers)
    if (to_lower(l->name) == n) return l;
  return nullptr;
}

std::shared_ptr<const Image> rgba_of_layer(const std::shared_ptr<const Layer>& layer) {
  const Layer& l = *layer;
  if (l.channels == std::vector<std::string>{"R", "G", "B", "A"})
    return std::shared_ptr<const Image>(layer, &layer->image);  // shares the pixels, keeps the layer alive
  const int a = l.channel_index("A");
  std::vector<int> colour;
  for (const char* names : {"RGB", "XYZ"}) {
    std::vector<int> idx;
    for (int k = 0; k < 3; ++k) idx.push_back(l.channel_index(std::string(1, names[k])));
    if (std::count(idx.begin(), idx.end(), -1) < 3) {
      colour = idx;
      break;
    }
  }
  if (colour.empty())
    for (int c = 0; c < int(l.channels.size()) && colour.size() < 3; ++c)
      if (c != a) colour.push_back(c);
  if (colour.size() == 1) colour = {colour[0], colour[0], colour[0]};
  auto img = std::make_shared<Image>(l.image.bounds(), 4);
  const Roi& b = l.image.bounds();
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      const float* s = l.image.pixel(x, y);
      float* d = img->pixel(x, y);
      for (size_t k = 0; k < 3; ++k) d[k] = k < colour.size() && colour[k] >= 0 ? s[colour[k]] : 0.0f;
      d[3] = a >= 0 ? s[a] : 1.0f;
    }
  return img;
}

}  // namespace celfx::runner
