// SPDX-License-Identifier: Apache-2.0
#include "core/hair/matte_collider.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/skeleton/distance_transform.h"

namespace celfx::hair {

Status collider_field(ColliderField& out, ConstImageView matte, int channel, int band) {
  out = ColliderField{};
  if (channel < 0 || channel >= matte.nchannels())
    return Status::bad_input("Collider: the matte has " + std::to_string(matte.nchannels()) + " channels, no channel " +
                             std::to_string(channel));
  if (band < 1) return Status::bad_param("Collider: the band must be >= 1 pixel");
  out.band = float(band);
  const Roi b = matte.bounds();
  Roi covered;
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x)
      if (matte.pixel(x, y)[channel] > 0.5f) covered = roi_union(covered, Roi(x, y, x + 1, y + 1));
  if (covered.empty()) return Status::ok();
  const Roi box = covered.expanded(band);
  const int w = box.width(), h = box.height();
  std::vector<unsigned char> inside(size_t(w) * size_t(h), 0), outside(inside.size(), 1);
  for (int y = covered.y1; y < covered.y2; ++y)
    for (int x = covered.x1; x < covered.x2; ++x) {
      const size_t i = size_t(y - box.y1) * size_t(w) + size_t(x - box.x1);
      inside[i] = matte.pixel(x, y)[channel] > 0.5f;
      outside[i] = !inside[i];
    }
  // The band keeps outside cells on every side, so both transforms have seeds.
  const skeleton::FeatureTransform to_inside = skeleton::euclidean_feature_transform(inside, w, h);
  const skeleton::FeatureTransform to_outside = skeleton::euclidean_feature_transform(outside, w, h);
  out.box = box;
  out.distance.resize(inside.size());
  for (size_t i = 0; i < inside.size(); ++i)
    out.distance[i] = float(inside[i] ? -(to_outside.distance[i] - 0.5)
                                      : std::min(double(band), to_inside.distance[i] - 0.5));
  return Status::ok();
}

Status MatteCollider::make(std::shared_ptr<const MatteCollider>& out,
                           std::vector<std::shared_ptr<const ColliderField>> fields, double frame_time, double scale) {
  out.reset();
  if (fields.empty()) return Status::bad_input("Collider: no frames");
  if (!(frame_time > 0) || !std::isfinite(frame_time)) return Status::bad_param("Collider: the frame time must be > 0");
  if (!(scale > 0) || !std::isfinite(scale)) return Status::bad_param("Collider: the render scale must be > 0");
  bool any = false;
  for (const auto& f : fields) {
    if (!f) return Status::bad_input("Collider: a frame has no field");
    any = any || !f->box.empty();
  }
  if (!any) return Status::ok();
  auto c = std::make_shared<MatteCollider>();
  c->fields_ = std::move(fields);
  c->frame_time_ = frame_time;
  c->scale_ = scale;
  out = std::move(c);
  return Status::ok();
}

namespace {

// Field f's bilinear distance and gradient at render-scaled point (x, y).
double sample(const ColliderField& f, double x, double y, Vec2& gradient) {
  gradient = Vec2::Zero();
  const int w = f.box.width(), h = f.box.height();
  // Cell centres at (x1 + i + 0.5, y1 + j + 0.5).
  const double u = x - f.box.x1 - 0.5, v = y - f.box.y1 - 0.5;
  if (!(u >= 0 && v >= 0 && u < w - 1 && v < h - 1)) return f.band;
  const int i = int(u), j = int(v);
  const double fx = u - i, fy = v - j;
  const float* row0 = f.distance.data() + size_t(j) * size_t(w) + size_t(i);
  const float* row1 = row0 + w;
  const double d00 = row0[0], d10 = row0[1], d01 = row1[0], d11 = row1[1];
  gradient = Vec2((1 - fy) * (d10 - d00) + fy * (d11 - d01), (1 - fx) * (d01 - d00) + fx * (d11 - d10));
  return (1 - fy) * ((1 - fx) * d00 + fx * d10) + fy * ((1 - fx) * d01 + fx * d11);
}

}  // namespace

double MatteCollider::distance(const Vec2& p, double t, Vec2& gradient) const {
  const double ft = std::clamp(t / frame_time_, 0.0, double(fields_.size() - 1));
  const size_t f0 = size_t(std::floor(ft)), f1 = std::min(f0 + 1, fields_.size() - 1);
  const double wt = ft - double(f0);
  const double x = p.x() * scale_, y = p.y() * scale_;
  double d = sample(*fields_[f0], x, y, gradient);
  if (wt > 0) {
    Vec2 g1;
    const double d1 = sample(*fields_[f1], x, y, g1);
    d += wt * (d1 - d);
    gradient += wt * (g1 - gradient);
  }
  // Render-scaled distances to full resolution; the gradient is a ratio
  // of two render-scaled lengths, so the scale cancels in it.
  return d / scale_;
}

}  // namespace celfx::hair
