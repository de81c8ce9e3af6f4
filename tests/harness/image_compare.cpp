// SPDX-License-Identifier: Apache-2.0
#include "tests/harness/image_compare.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/io/exr_io.h"

namespace celfx::test {
namespace {

float read(const Layer& l, int x, int y, int c) { return l.image.view().sample(x, y, c); }

}  // namespace

std::string CompareResult::report() const {
  std::ostringstream os;
  for (const auto& e : structure_errors) os << "  structure: " << e << "\n";
  for (const auto& c : channels) {
    os << "  " << (c.pass ? "ok  " : "FAIL") << " " << c.layer << "." << c.channel << ": max " << c.max_error
       << " at (" << c.max_x << "," << c.max_y << "), mean " << c.mean_error << ", " << c.nfail << "/" << c.npixels
       << " over fail, " << c.nwarn << " over warn";
    if (c.nnonfinite) os << ", " << c.nnonfinite << " NaN/Inf mismatches";
    os << "\n";
  }
  os << (pass ? "PASS" : "FAILURE") << "\n";
  return os.str();
}

Status compare_layer_sets(CompareResult& dst, const LayerSet& result, const LayerSet& reference,
                          const CompareThresholds& t) {
  dst = CompareResult();
  if (result.display_window != reference.display_window) {
    std::ostringstream os;
    os << "display window " << result.display_window << " differs from the reference's "
       << reference.display_window;
    dst.structure_errors.push_back(os.str());
  }
  for (const auto& l : result.layers)
    if (!reference.find(l.name)) dst.structure_errors.push_back("layer '" + l.name + "' is not in the reference");
  // The `where` mask: the channel in either image (absent: every pixel).
  const Layer *mask_res = nullptr, *mask_ref = nullptr;
  int mask_c = -1;
  if (!t.where.empty()) {
    const size_t dot = t.where.rfind('.');
    const std::string layer = dot == std::string::npos ? std::string() : t.where.substr(0, dot);
    const std::string channel = dot == std::string::npos ? t.where : t.where.substr(dot + 1);
    mask_res = result.find(layer);
    mask_ref = reference.find(layer);
    if (mask_ref) {
      const auto it = std::find(mask_ref->channels.begin(), mask_ref->channels.end(), channel);
      if (it != mask_ref->channels.end()) mask_c = int(it - mask_ref->channels.begin());
    }
    if (!mask_res || !mask_ref || mask_c < 0 || mask_res->channels != mask_ref->channels)
      dst.structure_errors.push_back("the --where channel '" + t.where + "' is not in both images");
  }
  auto counted = [&](int x, int y) {
    if (mask_c < 0 || !mask_res || !mask_ref) return mask_c < 0 && t.where.empty();
    return read(*mask_res, x, y, mask_c) > 0.0f || read(*mask_ref, x, y, mask_c) > 0.0f;
  };
  for (const auto& ref : reference.layers) {
    const Layer* res = result.find(ref.name);
    if (!res) {
      dst.structure_errors.push_back("layer '" + ref.name + "' is missing from the result");
      continue;
    }
    if (res->channels != ref.channels) {
      dst.structure_errors.push_back("layer '" + ref.name + "' has other channels than the reference");
      continue;
    }
    const Roi area = roi_union(res->image.bounds(), ref.image.bounds());
    for (size_t c = 0; c < ref.channels.size(); ++c) {
      ChannelStats s;
      s.layer = ref.name;
      s.channel = ref.channels[c];
      double sum = 0;
      for (int y = area.y1; y < area.y2; ++y)
        for (int x = area.x1; x < area.x2; ++x) {
          if (!counted(x, y)) continue;
          const float a = read(*res, x, y, int(c)), b = read(ref, x, y, int(c));
          double e;
          if (!std::isfinite(a) || !std::isfinite(b)) {
            // Identical non-finite values (e.g. both +Inf, both NaN) match.
            const bool same = (std::isnan(a) && std::isnan(b)) || a == b;
            e = same ? 0.0 : std::numeric_limits<double>::infinity();
            if (!same) ++s.nnonfinite;
          } else {
            e = std::fabs(double(a) - double(b));
          }
          ++s.npixels;
          if (std::isfinite(e)) sum += e;
          if (e > s.max_error) {
            s.max_error = e;
            s.max_x = x;
            s.max_y = y;
          }
          if (e > t.fail) ++s.nfail;
          if (e > t.warn) ++s.nwarn;
        }
      s.mean_error = s.npixels ? sum / double(s.npixels) : 0.0;
      const double allowed = t.fail_percent / 100.0 * double(s.npixels);
      s.pass = s.nnonfinite == 0 && s.max_error <= t.hard_fail && double(s.nfail) <= allowed;
      dst.pass = dst.pass && s.pass;
      dst.channels.push_back(s);
    }
  }
  if (!dst.structure_errors.empty()) dst.pass = false;
  return Status::ok();
}

Status write_diff_image(const std::string& path, const LayerSet& result, const LayerSet& reference) {
  LayerSet diff;
  diff.display_window = reference.display_window;
  diff.pixel_aspect = reference.pixel_aspect;
  for (const auto& ref : reference.layers) {
    const Layer* res = result.find(ref.name);
    if (!res || res->channels != ref.channels) continue;
    Layer d;
    d.name = ref.name;
    d.channels = ref.channels;
    d.storage = StorageType::Float;
    d.image = Image(roi_union(res->image.bounds(), ref.image.bounds()), int(ref.channels.size()));
    const Roi& b = d.image.bounds();
    for (int y = b.y1; y < b.y2; ++y)
      for (int x = b.x1; x < b.x2; ++x)
        for (int c = 0; c < d.image.nchannels(); ++c)
          d.image.pixel(x, y)[c] = std::fabs(read(*res, x, y, c) - read(ref, x, y, c));
    diff.layers.push_back(std::move(d));
  }
  if (diff.layers.empty()) return Status::bad_input("no common layer to diff for " + path);
  return write_layers(path, diff);
}

}  // namespace celfx::test
