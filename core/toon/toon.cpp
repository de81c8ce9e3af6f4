// SPDX-License-Identifier: Apache-2.0
#include "core/toon/toon.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <string>

#include "core/algo/parallel.h"

namespace celfx::toon {
namespace {

constexpr double kPi = 3.14159265358979323846;

double dot(const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 sub(const Vec3& a, const Vec3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
Vec3 add(const Vec3& a, const Vec3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
Vec3 mul(const Vec3& a, double k) { return {a.x * k, a.y * k, a.z * k}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
double length(const Vec3& a) { return std::sqrt(dot(a, a)); }
Vec3 normalised(const Vec3& a, const Vec3& fallback = {0, 0, 1}) {
  const double l = length(a);
  return l > 1e-12 ? mul(a, 1.0 / l) : fallback;
}
bool finite(const Vec3& a) { return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z); }

double smoothstep(double e0, double e1, double x) {
  if (e1 <= e0) return x < e0 ? 0.0 : 1.0;
  const double t = std::clamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3 - 2 * t);
}
// Weight of "x above threshold" with an edge of half width `soft`.
double above(double threshold, double soft, double x) { return smoothstep(threshold - soft, threshold + soft, x); }

// Direction towards the light from surface point x, and the spot factor
// (1 inside the cone, 0 outside, the falloff ramp in between).
Vec3 towards_light(const Light& l, const Vec3& x, double* spot_factor) {
  if (spot_factor) *spot_factor = 1.0;
  if (l.kind == LightKind::Directional) return normalised(l.direction);
  const Vec3 v2 = sub(l.position, x);
  if (l.kind == LightKind::Spot && spot_factor) {
    const Vec3 v1 = sub(l.position, l.target);
    const double c = dot(normalised(v1), normalised(v2));
    const double angle = std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / kPi;
    if (angle > l.cutoff_deg) *spot_factor = 0.0;
    else if (l.falloff_deg > 0) *spot_factor = std::clamp((l.cutoff_deg - angle) / l.falloff_deg, 0.0, 1.0);
  }
  return normalised(v2);
}

std::array<float, 3> mix(const std::array<float, 3>& a, const std::array<float, 3>& b, double w) {
  const float wf = float(w);
  return {a[0] + (b[0] - a[0]) * wf, a[1] + (b[1] - a[1]) * wf, a[2] + (b[2] - a[2]) * wf};
}
std::array<float, 3> times(const std::array<float, 3>& a, const std::array<float, 3>& b) {
  return {a[0] * b[0], a[1] * b[1], a[2] * b[2]};
}

struct Bands {
  double shade = 0, highlight = 0, line = 0;
};

Bands band_weights(const RampParams& r, double s, double t) {
  Bands b;
  b.shade = 1.0 - above(r.shade_threshold, r.softness, s);
  b.highlight = above(r.highlight_threshold, r.softness, s);
  b.line = r.line_threshold > 0 ? 1.0 - above(r.line_threshold, r.softness, t) : 0.0;
  return b;
}

// The four colours of the default texture, mixed by band weights.
std::array<float, 3> compose(const RampParams& r, const std::array<float, 3>& flat, double w_shade, double w_hl,
                             double w_line) {
  std::array<float, 3> c = mix(flat, times(flat, r.shade_tint), w_shade);
  c = mix(c, mix(flat, r.highlight_tint, r.highlight_strength), w_hl * (1.0 - w_shade));
  return mix(c, r.line_colour, w_line);
}

// The A&H operations on the half vector h in the frame (du, dv, n).
Vec3 styled_half_vector(const HighlightParams& p, Vec3 h, const Vec3& du, const Vec3& dv, double tu, double tv) {
  h = normalised(add(h, add(mul(du, tu), mul(dv, tv))));
  if (p.scale_u != 0 || p.scale_v != 0)
    h = normalised(sub(h, add(mul(du, p.scale_u * dot(h, du)), mul(dv, p.scale_v * dot(h, dv)))));
  if (p.split_u != 0 || p.split_v != 0) {
    const double su = dot(h, du) >= 0 ? 1.0 : -1.0, sv = dot(h, dv) >= 0 ? 1.0 : -1.0;
    h = normalised(sub(h, add(mul(du, p.split_u * su), mul(dv, p.split_v * sv))));
  }
  if (p.square > 0) {
    // Squaring: the tangential part p of h is measured by max(|pu|, |pv|)
    // instead of |p|, so the edge N·H' = 1 - size becomes a square (blended by
    // `square`).
    const double pu = dot(h, du), pv = dot(h, dv), pl = std::hypot(pu, pv);
    if (pl > 1e-12) {
      const double k = p.square * (1.0 - std::max(std::fabs(pu), std::fabs(pv)) / pl);
      h = normalised(sub(h, add(mul(du, k * pu), mul(dv, k * pv))));
    }
  }
  return h;
}

}  // namespace

Status validate(const ShadeParams& p) {
  if (p.lights.empty()) return Status::bad_param("lights: at least one light is needed");
  double wsum = 0;
  bool any_dir = false;
  for (size_t i = 0; i < p.lights.size(); ++i) {
    const Light& l = p.lights[i];
    const std::string name = "light " + std::to_string(i + 1);
    if (!finite(l.direction) || !finite(l.position) || !finite(l.target) || !std::isfinite(l.cutoff_deg) ||
        !std::isfinite(l.falloff_deg) || !std::isfinite(l.weight))
      return Status::bad_param(name + ": values must be finite");
    if (l.kind == LightKind::Directional) {
      if (length(l.direction) < 1e-9) return Status::bad_param(name + ": direction must not be zero");
      if (l.weight < 0) return Status::bad_param(name + ": weight must be >= 0");
      wsum += l.weight;
      any_dir = true;
    }
    if (l.kind == LightKind::Spot) {
      if (!(l.cutoff_deg > 0 && l.cutoff_deg <= 180)) return Status::bad_param(name + ": cut-off must be in (0, 180]");
      if (l.falloff_deg < 0) return Status::bad_param(name + ": falloff must be >= 0");
      if (length(sub(l.position, l.target)) < 1e-9)
        return Status::bad_param(name + ": spot position and target must differ");
    }
  }
  if (any_dir && !(wsum > 0)) return Status::bad_param("lights: directional weights sum to 0");
  const RampParams& r = p.ramp;
  for (double v : {r.shade_threshold, r.highlight_threshold, r.line_threshold, r.softness, r.highlight_strength})
    if (!std::isfinite(v)) return Status::bad_param("ramp: values must be finite");
  if (r.softness < 0) return Status::bad_param("ramp: softness must be >= 0");
  const HighlightParams& h = p.highlight;
  for (double v : {h.size, h.translate_u, h.translate_v, h.scale_u, h.scale_v, h.split_u, h.split_v, h.square,
                   h.softness, h.crescent_u, h.crescent_v, h.crescent_size})
    if (!std::isfinite(v)) return Status::bad_param("highlight: values must be finite");
  if (h.scale_u >= 1 || h.scale_v >= 1) return Status::bad_param("highlight: scale must be below 1");
  if (h.size < 0 || h.softness < 0 || h.crescent_size < 0)
    return Status::bad_param("highlight: size, softness and crescent size must be >= 0");
  return Status::ok();
}

double light_coordinate(const std::vector<Light>& lights, const Vec3& n, const Vec3& x) {
  double wsum = 0, wacc = 0, best = -1;
  bool any_dir = false, any_local = false;
  for (const Light& l : lights) {
    double factor = 1;
    const Vec3 L = towards_light(l, x, &factor);
    const double s = dot(n, L);
    if (l.kind == LightKind::Directional) {
      any_dir = true;
      wsum += l.weight;
      wacc += l.weight * s;
    } else {
      any_local = true;
      best = std::max(best, s * factor);
    }
  }
  double s = -1;
  if (any_dir && wsum > 0) s = wacc / wsum;
  if (any_local) s = any_dir ? std::max(s, best) : best;
  return std::clamp(s, -1.0, 1.0);
}

double stylised_highlight(const HighlightParams& h, const Light& key, const Vec3& n, const Vec3& x) {
  if (h.style != HighlightStyle::Stylised) return 0;
  double factor = 1;
  const Vec3 L = towards_light(key, x, &factor);
  if (factor <= 0) return 0;
  const Vec3 H = normalised(add(L, Vec3{0, 0, 1}));
  // Tangent frame: du is the picture's x projected onto the tangent plane.
  Vec3 du = sub(Vec3{1, 0, 0}, mul(n, n.x));
  if (length(du) < 1e-6) du = sub(Vec3{0, 1, 0}, mul(n, n.y));
  du = normalised(du);
  const Vec3 dv = cross(n, du);
  const Vec3 h1 = styled_half_vector(h, H, du, dv, h.translate_u, h.translate_v);
  double w = above(1.0 - h.size, h.softness, dot(n, h1));
  if (w > 0 && (h.crescent_u != 0 || h.crescent_v != 0)) {
    const Vec3 h2 = styled_half_vector(h, H, du, dv, h.translate_u + h.crescent_u, h.translate_v + h.crescent_v);
    w *= 1.0 - above(1.0 - h.size * h.crescent_size, h.softness, dot(n, h2));
  }
  return w * factor;
}

std::array<float, 3> default_ramp(const RampParams& r, const std::array<float, 3>& flat, double s, double t,
                                  float* shade, float* highlight) {
  const Bands b = band_weights(r, s, t);
  if (shade) *shade = float(b.shade);
  if (highlight) *highlight = float(b.highlight * (1.0 - b.shade));
  return compose(r, flat, b.shade, b.highlight, b.line);
}

std::array<float, 3> ramp_lookup(ConstImageView ramp, double s, double t) {
  const Roi& b = ramp.bounds();
  const double u = std::clamp((s + 1) * 0.5, 0.0, 1.0) * b.width() - 0.5;
  const double v = std::clamp(t, 0.0, 1.0) * b.height() - 0.5;
  const int x0 = int(std::floor(u)), y0 = int(std::floor(v));
  const double fx = u - x0, fy = v - y0;
  auto texel = [&](int x, int y, int c) {
    x = std::clamp(x + b.x1, b.x1, b.x2 - 1);
    y = std::clamp(y + b.y1, b.y1, b.y2 - 1);
    const float* p = ramp.pixel(x, y);
    if (ramp.nchannels() >= 4) return p[3] > 0 ? double(p[c]) / p[3] : 0.0;  // straight colour
    return double(p[std::min(c, ramp.nchannels() - 1)]);
  };
  std::array<float, 3> out{};
  for (int c = 0; c < 3; ++c)
    out[size_t(c)] = float((texel(x0, y0, c) * (1 - fx) + texel(x0 + 1, y0, c) * fx) * (1 - fy) +
                           (texel(x0, y0 + 1, c) * (1 - fx) + texel(x0 + 1, y0 + 1, c) * fx) * fy);
  return out;
}

Status toon_shade(const ShadeOutputs& out, const ShadeInputs& in, const ShadeParams& p, const Roi& roi_in,
                  int nthreads, const std::function<bool()>& aborted) {
  if (!in.normals.valid() || in.normals.nchannels() < 3) return Status::bad_input("normals: need 3 channels (X, Y, Z)");
  if (!in.flats.valid() || in.flats.nchannels() != 4) return Status::bad_input("flats: need an RGBA image");
  if (in.lines.valid() && in.lines.nchannels() != 4) return Status::bad_input("lines: need an RGBA image");
  if (out.shaded.valid() && out.shaded.nchannels() != 4) return Status::bad_input("shaded: need 4 channels");
  if (Status s = validate(p); !s) return s;
  if (in.ramp.valid())
    for (int y = in.ramp.bounds().y1; y < in.ramp.bounds().y2; ++y)
      for (int x = in.ramp.bounds().x1; x < in.ramp.bounds().x2; ++x)
        for (int c = 0; c < in.ramp.nchannels(); ++c)
          if (!std::isfinite(in.ramp.pixel(x, y)[c]))
            return Status::bad_input("ramp: non-finite texel at (" + std::to_string(x) + ", " + std::to_string(y) +
                                     ")");
  Roi roi = roi_in;
  if (roi.empty()) {
    for (const ImageView* v : {&out.shaded, &out.shade, &out.highlight})
      if (v->valid()) roi = roi_union(roi, v->bounds());
  }
  if (roi.empty()) return Status::ok();
  for (const ImageView* v : {&out.shaded, &out.shade, &out.highlight})
    if (v->valid() && !v->bounds().contains(roi)) return Status::bad_input("outputs: roi is outside an output's bounds");

  const Light& key = p.lights.front();
  std::atomic<bool> bad_normal{false}, stop{false};
  std::atomic<int> bad_x{0}, bad_y{0};
  parallel_for(roi.y1, roi.y2, nthreads, [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      if (stop.load(std::memory_order_relaxed)) return;
      if (aborted && aborted()) { stop = true; return; }
      for (int x = roi.x1; x < roi.x2; ++x) {
        const float* f = in.flats.pixel_checked(x, y);
        const float a = f ? std::clamp(f[3], 0.0f, 1.0f) : 0.0f;
        float rgba[4] = {0, 0, 0, 0};
        float w_shade = 0, w_hl = 0;
        if (a > 0) {
          const float* np = in.normals.pixel_checked(x, y);
          Vec3 n{0, 0, 1};
          if (np) n = {np[0], np[1], np[2]};
          if (!finite(n)) {
            if (!bad_normal.exchange(true)) { bad_x = x; bad_y = y; }
            stop = true;
            return;
          }
          n = normalised(n);
          const float* hp = in.height.valid() ? in.height.pixel_checked(x, y) : nullptr;
          const Vec3 pos{x + 0.5, y + 0.5, hp && std::isfinite(hp[0]) ? double(hp[0]) : 0.0};
          const double s = light_coordinate(p.lights, n, pos);
          const double t = std::clamp(n.z, 0.0, 1.0);
          const std::array<float, 3> flat{f[0] / a, f[1] / a, f[2] / a};
          const Bands b = band_weights(p.ramp, s, t);
          double hl = 0;
          switch (p.highlight.style) {
            case HighlightStyle::Off: break;
            case HighlightStyle::Band: hl = b.highlight; break;
            case HighlightStyle::Stylised: hl = stylised_highlight(p.highlight, key, n, pos); break;
          }
          hl *= 1.0 - b.shade;
          std::array<float, 3> c;
          if (in.ramp.valid()) {
            const std::array<float, 3> tex = ramp_lookup(in.ramp, s, t);
            c = p.ramp.apply == RampApply::Multiply ? times(flat, tex) : tex;
            if (p.highlight.style == HighlightStyle::Stylised)
              c = mix(c, mix(flat, p.ramp.highlight_tint, p.ramp.highlight_strength), hl);
          } else {
            c = compose(p.ramp, flat, b.shade, hl, b.line);
          }
          for (int k = 0; k < 3; ++k) rgba[k] = c[size_t(k)] * a;
          rgba[3] = a;
          w_shade = float(b.shade) * a;
          w_hl = float(hl) * a;
        }
        if (out.shaded.valid()) {
          const float* l = in.lines.valid() ? in.lines.pixel_checked(x, y) : nullptr;
          float* d = out.shaded.pixel(x, y);
          const float la = l ? std::clamp(l[3], 0.0f, 1.0f) : 0.0f;
          for (int k = 0; k < 4; ++k) d[k] = (l ? l[k] : 0.0f) + (1.0f - la) * rgba[k];
        }
        if (out.shade.valid()) out.shade.pixel(x, y)[0] = w_shade;
        if (out.highlight.valid()) out.highlight.pixel(x, y)[0] = w_hl;
      }
    }
  });
  if (bad_normal)
    return Status::bad_input("normals: non-finite normal at (" + std::to_string(bad_x.load()) + ", " +
                             std::to_string(bad_y.load()) + ")");
  if (stop) return Status::aborted();
  return Status::ok();
}

std::array<float, 3> orientation_colour(double vx, double vy) {
  const double sat = std::min(1.0, std::hypot(vx, vy));
  double hue = sat > 0 ? std::atan2(vy, vx) * 180.0 / kPi : 0.0;
  if (hue < 0) hue += 360.0;
  // HSV with value 1: channel = 1 - sat * clamp(min(k, 4 - k), 0, 1), k = (n + hue / 60) mod 6.
  auto f = [hue](double n) {
    const double k = std::fmod(n + hue / 60.0, 6.0);
    return std::clamp(std::min(k, 4.0 - k), 0.0, 1.0);
  };
  return {float(1.0 - sat * f(5)), float(1.0 - sat * f(3)), float(1.0 - sat * f(1))};
}

void sphere_normals(ImageView dst, double cx, double cy, double r) {
  const Roi& b = dst.bounds();
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      const double dx = (x + 0.5 - cx) / r, dy = (y + 0.5 - cy) / r, d2 = dx * dx + dy * dy;
      float* p = dst.pixel(x, y);
      const bool inside = d2 < 1.0;
      p[0] = inside ? float(dx) : 0.0f;
      p[1] = inside ? float(dy) : 0.0f;
      p[2] = inside ? float(std::sqrt(1.0 - d2)) : 1.0f;
      if (dst.nchannels() > 3) p[3] = inside ? 1.0f : 0.0f;
    }
}

}  // namespace celfx::toon
