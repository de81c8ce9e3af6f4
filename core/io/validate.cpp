// SPDX-License-Identifier: Apache-2.0
#include "core/io/validate.h"

#include <cmath>
#include <cstdint>

namespace celfx {
namespace {

struct FiniteScan {
  int64_t nan = 0, inf = 0;
  int x = 0, y = 0, c = 0;
  float value = 0.0f;
};

FiniteScan scan(ConstImageView v) {
  FiniteScan r;
  if (!v.valid()) return r;
  const Roi& b = v.bounds();
  const int n = v.nchannels();
  for (int y = b.y1; y < b.y2; ++y) {
    const float* p = v.pixel(b.x1, y);
    for (int i = 0, e = b.width() * n; i < e; ++i) {
      if (std::isfinite(p[i])) continue;
      if (r.nan + r.inf == 0) {
        r.x = b.x1 + i / n;
        r.y = y;
        r.c = i % n;
        r.value = p[i];
      }
      (std::isnan(p[i]) ? r.nan : r.inf) += 1;
    }
  }
  return r;
}

Status report(const FiniteScan& r, const std::string& context, const std::string& what,
              const std::string& channel) {
  if (r.nan + r.inf == 0) return Status::ok();
  std::string msg = context.empty() ? std::string() : context + ": ";
  msg += what + " has " + std::to_string(r.nan + r.inf) + " non-finite value" + (r.nan + r.inf == 1 ? "" : "s") +
         " (" + std::to_string(r.nan) + " NaN, " + std::to_string(r.inf) + " Inf); first: " +
         (std::isnan(r.value) ? "NaN" : (r.value > 0 ? "+Inf" : "-Inf")) + " at pixel (" + std::to_string(r.x) + ", " +
         std::to_string(r.y) + ") channel " + channel;
  return Status::bad_input(msg);
}

}  // namespace

Status check_finite(const Layer& layer, const std::string& context) {
  const FiniteScan r = scan(layer.image.view());
  const std::string ch = size_t(r.c) < layer.channels.size() ? "\"" + layer.channels[size_t(r.c)] + "\""
                                                             : std::to_string(r.c);
  return report(r, context, "layer \"" + layer.name + "\"", ch);
}

Status check_finite(const LayerSet& frame, const std::string& context) {
  for (const Layer& l : frame.layers) {
    Status s = check_finite(l, context);
    if (!s) return s;
  }
  return Status::ok();
}

Status check_finite(ConstImageView view, const std::string& context) {
  const FiniteScan r = scan(view);
  return report(r, context, "image", std::to_string(r.c));
}

}  // namespace celfx
