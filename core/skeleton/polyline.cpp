// SPDX-License-Identifier: Apache-2.0
#include "core/skeleton/polyline.h"

#include <algorithm>

namespace celfx::skeleton {

double polyline_length(const Polyline& p) {
  double len = 0;
  for (size_t i = 1; i < p.size(); ++i) len += (p[i] - p[i - 1]).norm();
  return len;
}

std::vector<double> arclength_fractions(const Polyline& p) {
  std::vector<double> f(p.size(), 0.0);
  for (size_t i = 1; i < p.size(); ++i) f[i] = f[i - 1] + (p[i] - p[i - 1]).norm();
  const double total = f.empty() ? 0.0 : f.back();
  if (total > 0) {
    for (double& v : f) v /= total;
    f.back() = 1.0;
  }
  return f;
}

Polyline resample_at_fractions(const Polyline& p, const std::vector<double>& fractions) {
  Polyline out;
  out.reserve(fractions.size());
  if (p.empty()) return out;
  const std::vector<double> f = arclength_fractions(p);
  for (double t : fractions) {
    t = std::clamp(t, 0.0, 1.0);
    // First vertex whose fraction is >= t; interpolate on the segment before it.
    const size_t j = size_t(std::lower_bound(f.begin(), f.end(), t) - f.begin());
    if (j == 0 || f.size() == 1) {
      out.push_back(p.front());
    } else if (j >= f.size()) {
      out.push_back(p.back());
    } else {
      const double span = f[j] - f[j - 1];
      const double a = span > 0 ? (t - f[j - 1]) / span : 0.0;
      out.push_back(p[j - 1] + a * (p[j] - p[j - 1]));
    }
  }
  return out;
}

}  // namespace celfx::skeleton
