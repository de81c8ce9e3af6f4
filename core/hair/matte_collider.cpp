// SPDX-License-Identifier: Apache-2.0
#include "core/hair/matte_collider.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/algo/parallel.h"
#include "core/image/hash.h"
#include "core/skeleton/distance_transform.h"

namespace celfx::hair {

namespace {

// The signed distance field of `matte` over `box` (render-scaled pixels).
std::vector<float> signed_distance(ConstImageView matte, int channel, const Roi& box) {
  const int w = box.width(), h = box.height();
  std::vector<unsigned char> inside(size_t(w) * size_t(h), 0), outside(inside.size(), 1);
  const Roi on = roi_intersection(box, matte.bounds());
  for (int y = on.y1; y < on.y2; ++y)
    for (int x = on.x1; x < on.x2; ++x) {
      const size_t i = size_t(y - box.y1) * size_t(w) + size_t(x - box.x1);
      inside[i] = matte.pixel(x, y)[channel] > 0.5f;
      outside[i] = !inside[i];
    }
  const skeleton::FeatureTransform to_inside = skeleton::euclidean_feature_transform(inside, w, h);
  const skeleton::FeatureTransform to_outside = skeleton::euclidean_feature_transform(outside, w, h);
  std::vector<float> field(inside.size());
  // No seed on one side (all inside or all outside): the distance is
  // infinite there, which the float keeps.
  for (size_t i = 0; i < field.size(); ++i)
    field[i] = float(inside[i] ? -(to_outside.distance[i] - 0.5) : to_inside.distance[i] - 0.5);
  return field;
}

}  // namespace

double MatteCollider::distance(const Vec2& p, double t, Vec2& gradient) const {
  gradient = Vec2::Zero();
  constexpr double kFar = std::numeric_limits<double>::infinity();
  // Cell centres at (x1 + i + 0.5, y1 + j + 0.5) of the render-scaled grid.
  const double u = p.x() * scale_ - box_.x1 - 0.5, v = p.y() * scale_ - box_.y1 - 0.5;
  const int w = box_.width(), h = box_.height();
  if (!(u >= 0 && v >= 0 && u <= w - 1 && v <= h - 1)) return kFar;
  const int i = std::min(int(u), w - 2 < 0 ? 0 : w - 2), j = std::min(int(v), h - 2 < 0 ? 0 : h - 2);
  const double fx = w > 1 ? u - i : 0, fy = h > 1 ? v - j : 0;
  const int i1 = std::min(i + 1, w - 1), j1 = std::min(j + 1, h - 1);
  const double ft = std::clamp(t / frame_time_, 0.0, double(field_.size() - 1));
  const size_t f0 = size_t(std::floor(ft)), f1 = std::min(f0 + 1, field_.size() - 1);
  const double wt = ft - double(f0);
  auto corner = [&](int x, int y) {
    const size_t k = size_t(y) * size_t(w) + size_t(x);
    const double a = field_[f0][k];
    return wt > 0 ? a + wt * (double(field_[f1][k]) - a) : a;
  };
  const double d00 = corner(i, j), d10 = corner(i1, j), d01 = corner(i, j1), d11 = corner(i1, j1);
  if (!std::isfinite(d00 + d10 + d01 + d11)) return kFar;  // a frame with nothing inside
  const double d = (1 - fy) * ((1 - fx) * d00 + fx * d10) + fy * ((1 - fx) * d01 + fx * d11);
  // d/dp of the bilinear field, in full-resolution pixels: the scale
  // cancels (field and coordinates are both render-scaled).
  gradient = Vec2((1 - fy) * (d10 - d00) + fy * (d11 - d01), (1 - fx) * (d01 - d00) + fx * (d11 - d10));
  return d / scale_;
}

Status build_matte_collider(std::shared_ptr<const MatteCollider>& out, const std::vector<ConstImageView>& mattes,
                            int channel, double frame_time, double scale, const Roi& reach, int threads) {
  out.reset();
  if (mattes.empty()) return Status::bad_input("Collider: no frames");
  if (!(frame_time > 0) || !std::isfinite(frame_time)) return Status::bad_param("Collider: the frame time must be > 0");
  if (!(scale > 0) || !std::isfinite(scale)) return Status::bad_param("Collider: the render scale must be > 0");
  for (size_t f = 0; f < mattes.size(); ++f)
    if (channel < 0 || channel >= mattes[f].nchannels())
      return Status::bad_input("Collider: frame " + std::to_string(f) + " has " +
                               std::to_string(mattes[f].nchannels()) + " channels, no channel " +
                               std::to_string(channel));
  if (reach.empty()) return Status::ok();
  const Roi box(int(std::floor(reach.x1 * scale)) - 1, int(std::floor(reach.y1 * scale)) - 1,
                int(std::ceil(reach.x2 * scale)) + 1, int(std::ceil(reach.y2 * scale)) + 1);
  auto c = std::make_shared<MatteCollider>();
  c->box_ = box;
  c->scale_ = scale;
  c->frame_time_ = frame_time;
  c->field_.resize(mattes.size());
  parallel_for(0, int(mattes.size()), std::max(1, threads), [&](int b, int e) {
    for (int f = b; f < e; ++f) c->field_[size_t(f)] = signed_distance(mattes[size_t(f)], channel, box);
  });
  bool any = false;
  for (const auto& field : c->field_)
    for (float d : field) any = any || d < 0;
  if (!any) return Status::ok();
  std::uint64_t hash = fnv1a("celfx.hair.collider.1");
  for (const auto& field : c->field_)
    hash = fnv1a(std::string_view(reinterpret_cast<const char*>(field.data()), field.size() * sizeof(float)), hash);
  for (int v : {box.x1, box.y1, box.x2, box.y2}) hash = hash_mix(hash, std::uint64_t(std::int64_t(v)));
  hash = hash_double(frame_time, hash_double(scale, hash));
  c->hash_ = hash;
  out = std::move(c);
  return Status::ok();
}

Roi collider_reach(const std::vector<KeyLock>& locks, double scale, const std::vector<Vec2>& head) {
  Roi ink;
  double diagonal = 0;
  for (const KeyLock& l : locks) {
    const Roi b = l.pixels.bounds();
    ink = roi_union(ink, b);
    diagonal = std::max(diagonal, std::hypot(double(b.width()), double(b.height())));
  }
  if (ink.empty() || !(scale > 0)) return Roi();
  // Full resolution: the ink's box, grown by the longest lock.
  double x1 = ink.x1 / scale - diagonal / scale, y1 = ink.y1 / scale - diagonal / scale;
  double x2 = ink.x2 / scale + diagonal / scale, y2 = ink.y2 / scale + diagonal / scale;
  if (!head.empty()) {
    double lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0;
    for (const Vec2& p : head) {
      const Vec2 d = p - head.front();
      lo_x = std::min(lo_x, d.x()), hi_x = std::max(hi_x, d.x());
      lo_y = std::min(lo_y, d.y()), hi_y = std::max(hi_y, d.y());
    }
    x1 += lo_x, x2 += hi_x, y1 += lo_y, y2 += hi_y;
  }
  return Roi(int(std::floor(x1)), int(std::floor(y1)), int(std::ceil(x2)), int(std::ceil(y2)));
}

}  // namespace celfx::hair
