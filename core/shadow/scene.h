// SPDX-License-Identifier: Apache-2.0
#pragma once
// The ShadowCaster scene (thesis §4.2): a character layer standing as a
// vertical billboard, a virtual receiving plane (the ground), background
// object planes, a light and a camera — all in one 3D frame built on the
// canonical pixel frame of the image:
//
//   x: right, y: up (pixels, render-scaled), z: away from the viewer.
//   The billboard is the plane z = 0; image pixel (x, y) IS the 3D point
//   (x, y, 0), so the character is seen at its own pixels whatever the camera.
//
// Pixel (x, y) is sampled at its centre (x + 0.5, y + 0.5), for display
// pixels and caster alpha pixels alike.
//
// Camera: it looks at the billboard from the front (z < 0), tilted down by
// `elevation_deg`. With fov_deg > 0 it is a pinhole at
// (centre_x, centre_y, 0) - distance * (0, -sin(elevation), cos(elevation)),
// `distance` = (height/2)/tan(fov/2) for a vertical field of view fov over
// an image `height` pixels tall (camera_for_display() in geometry.h fills
// centre and distance from the display window; a distance of 0 is derived
// from the height of the caster image); with fov_deg == 0 it is
// orthographic oblique: every eye ray has the direction
// (0, -sin(elevation), cos(elevation)). The display plane is z = 0, so an eye
// ray through display pixel p starts at (p.x, p.y, 0); a pinhole sees only
// what lies ahead of the eye (ray points beyond the pinhole).
//
// Ground: the plane through (pivot_x, ground_level, 0) whose normal is
// Rz(rotation) * (0, cos(gradient), -sin(gradient)): gradient 0 is level
// ground receding from the viewer (§4.2.23, "the lowest opaque row of the
// alpha" is the default level), gradient > 0 tilts it up towards a wall
// behind; rotation 90 turns it into a side wall (at x = pivot_x), 180 into a
// ceiling. The normal points to the lit side: a light on the other side
// casts nothing on it. The viewer may see either face.
//
// Shadow test (§4.2.22, done analytically instead of through a depth map):
// the ground point P seen at a display pixel is in shadow when the segment
// from P to the light crosses the billboard where the character is opaque;
// its darkness is the (simplified, filtered) alpha at that crossing point Q.
// Only the part of the segment strictly between P and the light counts, so
// a light in the billboard plane itself (a point light at z = 0, a
// directional light travelling parallel to it) casts nothing, and alpha
// below the receiving plane never casts onto it.
//
// Changes to the first version of this model (all additive; defaults keep
// the earlier meaning): Ground::pivot_x (the plane passed through x = 0),
// Light::distance (directional lights' distance for the penumbra of contact
// hardening), and the two lines above on pixel centres and on which object
// wins where mattes overlap.

#include <array>
#include <vector>

#include "core/image/image.h"

namespace celfx::shadow {

using Vec3 = std::array<double, 3>;

enum class LightKind { Point, Directional };

struct Light {
  LightKind kind = LightKind::Point;
  /// Point light: position. Directional: direction the light travels
  /// (towards the scene), need not be normalised.
  Vec3 position{0, 0, 0};
  /// Directional only: how far away the light is, in pixels, used where a
  /// distance to the light is needed (the penumbra ratio |PQ| / |QL| of
  /// contact hardening); 0 = infinitely far (no penumbra).
  double distance = 0;
};

struct Camera {
  double fov_deg = 30.0;       ///< 0 = orthographic oblique
  double elevation_deg = 20.0; ///< how far the camera looks down, (0, 90)
  double centre_x = 0, centre_y = 0;  ///< image centre the pinhole faces
  double distance = 0;                ///< derived from fov and image height when 0
};

struct Ground {
  double level = 0;          ///< y where the plane meets the billboard
  /// x shift of the shadow, pixels: the receiving point P is moved by
  /// (-lateral, 0, 0) before its segment to the light is tested, on every
  /// receiving surface (ground and object planes), so the shadow moves by
  /// `lateral` along x in the scene.
  double lateral = 0;
  double gradient_deg = 0;   ///< tilt up from level ground
  double rotation_deg = 0;   ///< rotation of the plane about the view axis
  double pivot_x = 0;        ///< x of the point (pivot_x, level, 0) the plane passes through
};

/// A background object (§4.2.35): where its matte covers the display, the
/// receiving surface is a plane facing the camera at depth `depth` (pixels
/// behind the billboard; negative = in front), instead of the ground. Its
/// lit side is the camera's (z < depth). Where several mattes cover a pixel
/// the first object listed wins.
struct ObjectPlane {
  ConstImageView matte;  ///< 1+ channels; channel `channel` > 0.5 marks the object
  int channel = 0;
  double depth = 0;
};

struct Scene {
  Camera camera;
  Ground ground;
  std::vector<Light> lights;  ///< several lights' shadows are averaged (overhead virtual lights)
  std::vector<ObjectPlane> objects;
};

}  // namespace celfx::shadow
