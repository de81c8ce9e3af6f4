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
// Camera: it looks at the billboard from the front (z < 0), tilted down by
// `elevation_deg`. With fov_deg > 0 it is a pinhole at distance
// (height/2)/tan(fov/2) from the image centre; with fov_deg == 0 it is
// orthographic oblique: every eye ray has the direction
// (0, -sin(elevation), cos(elevation)). The display plane is z = 0, so an eye
// ray through display pixel p starts at (p.x, p.y, 0).
//
// Ground: the plane through (0, ground_level, 0) whose normal is
// Rz(rotation) * (0, cos(gradient), -sin(gradient)): gradient 0 is level
// ground receding from the viewer (§4.2.23, "the lowest opaque row of the
// alpha" is the default level), gradient > 0 tilts it up towards a wall
// behind; rotation 90 turns it into a side wall, 180 into a ceiling.
//
// Shadow test (§4.2.22, done analytically instead of through a depth map):
// the ground point P seen at a display pixel is in shadow when the segment
// from P to the light crosses the billboard where the character is opaque;
// its darkness is the (simplified, filtered) alpha at that crossing point Q.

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
};

struct Camera {
  double fov_deg = 30.0;       ///< 0 = orthographic oblique
  double elevation_deg = 20.0; ///< how far the camera looks down, (0, 90)
  double centre_x = 0, centre_y = 0;  ///< image centre the pinhole faces
  double distance = 0;                ///< derived from fov and image height when 0
};

struct Ground {
  double level = 0;          ///< y where the plane meets the billboard
  double lateral = 0;        ///< x shift of the shadow (ground translation), pixels
  double gradient_deg = 0;   ///< tilt up from level ground
  double rotation_deg = 0;   ///< rotation of the plane about the view axis
};

/// A background object (§4.2.35): where its matte covers the display, the
/// receiving surface is a plane facing the camera at depth `depth` (pixels
/// behind the billboard; negative = in front), instead of the ground.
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
