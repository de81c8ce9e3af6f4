// SPDX-License-Identifier: Apache-2.0
#pragma once
// The data of the GPU shadow path: the scene model of core/shadow/scene.h
// turned into what the two render passes need (no GL here, so it is tested
// on any machine).
//
//  - The view model: the eye (pinhole point or orthographic direction) and the
//    receiving plane, from the CPU path's own geometry (core/shadow/geometry.h)
//    so that both paths implement one model.
//  - One light space per light: a 4x4 clip-from-world matrix whose image
//    plane is parallel to the billboard (z = 0) and whose frustum covers the
//    caster box on it, so the shadow map is an unskewed, uniformly sampled
//    copy of the caster. Point lights get an off-axis perspective frustum
//    from the light; directional lights an oblique orthographic projection
//    along the light direction. The billboard lies at NDC depth 0 for both;
//    receivers beyond it (on the far side from the light) have NDC depth > 0.

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "core/image/image.h"
#include "core/shadow/geometry.h"
#include "core/shadow/scene.h"

namespace celfx::shadow::gpu {

using Mat4 = std::array<float, 16>;  ///< column-major, as glUniformMatrix4fv takes it

/// How display pixel (x, y) sees the scene: its eye ray starts at
/// (x + pixel_centre, y + pixel_centre, 0) and has direction `dir` (orthographic)
/// or (start - eye) (pinhole).
struct ViewModel {
  bool ortho = false;
  Vec3 eye{0, 0, -1};  ///< pinhole position
  Vec3 dir{0, 0, 1};   ///< orthographic ray direction
  Plane ground;
  double lateral = 0;  ///< x shift of the shadow on the receiving surfaces
};

/// Where pixel (x, y)'s sample point is: (x + kPixelCentre, y + kPixelCentre).
/// Display pixels and caster alpha pixels use the same convention.
constexpr double kPixelCentre = 0.5;

/// The view model of `scene` for a caster whose image bounds are `image`.
ViewModel view_model(const Scene& scene, const Roi& image);

/// The shadow map's light space for one light.
struct LightSpace {
  bool active = false;   ///< false: the light casts nothing anywhere (see `why`)
  bool lights_ground = false;  ///< the light is on the ground's lit side
  std::string why;       ///< the reason an inactive light casts nothing
  Mat4 clip_from_world{};
  float depth_bias = 0;  ///< NDC depth a receiver must exceed the occluder's by
  /// The light as a homogeneous point: (L, 1) for a point light, (-D, 0)
  /// (towards the light) for a directional one; a plane (n, d) is lit when
  /// n . xyz + d w > 0 (object planes are tested per pixel with it).
  std::array<float, 4> homogeneous{};
};

/// Light space of `light` for the billboard box `box` (world units = pixels
/// on z = 0). Inactive when the light lies in the billboard plane (a point
/// light within 1e-9 of z = 0, a directional light travelling parallel to
/// it), has a non-finite or zero position/direction (geometry.h's
/// casts_from_billboard), or the box is empty.
/// `lights_ground` says whether it is on the lit side of `ground`
/// (geometry.h's lights_side); a light on the other side casts nothing on the
/// ground but may still light object planes.
LightSpace light_space(const Light& light, const Plane& ground, const Roi& box);

/// Shadow-map size for a caster box of w x h pixels: `scale` texels per pixel
/// (2 by default), reduced so that neither side exceeds max_texture and the
/// map holds at most max_texels texels.
struct MapSize {
  int width = 0, height = 0;
};
MapSize shadow_map_size(int w, int h, int max_texture, double scale = 2.0, double max_texels = 8.0 * 1024 * 1024);

/// Alpha as both paths read it (core/shadow/shadow.h's rule): clamped to
/// [0, 1], non-finite values (NaN, inf) as 0.
inline float clean_alpha(float v) {
  if (!(v >= 0.0f)) return 0.0f;                  // negative or NaN
  return v <= 1.0f ? v : (std::isinf(v) ? 0.0f : 1.0f);
}

/// Smallest box holding every pixel of `alpha` channel `channel` above 0
/// (non-finite alpha reads as 0, as in the CPU path); empty when there is none.
Roi alpha_support(ConstImageView alpha, int channel);

/// Applies a column-major matrix to (x, y, z, 1); for tests.
std::array<double, 4> transform(const Mat4& m, const Vec3& p);

}  // namespace celfx::shadow::gpu
