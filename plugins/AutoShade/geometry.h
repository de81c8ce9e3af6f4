// SPDX-License-Identifier: Apache-2.0
#pragma once
// The geometry half of AutoShade, as the node sees it: the line art turned
// into the layer drawn over the result, and the per-frame surface (unit
// normals, height, orientation map) from core/autoshade, or from a given
// Normals image (2.5D relight: no solve).

#include <functional>
#include <vector>

#include "core/effect/effect.h"
#include "core/image/image.h"
#include "core/status.h"

namespace celfx::autoshade_node {

struct GeometryInputs {
  ConstImageView flats;    ///< RGBA premultiplied; alpha = the character
  ConstImageView lines;    ///< RGBA, registered with flats (optional when normals is given)
  ConstImageView guides;   ///< optional RGBA, strokes in alpha
  ConstImageView hair;     ///< optional RGBA, matte in alpha
  ConstImageView normals;  ///< optional RGBA, unit normals in RGB
};

/// The geometry parameters, as the schema's choices and values (mapped onto
/// core/autoshade's AutoShadeGeometryParams in geometry.cpp).
struct GeometryParams {
  int lines_from = 0;  ///< LinesFrom of schema.h
  double line_threshold = 0.5, tolerance = 0.04;
  int min_region = 16;
  int surfaces = 0;  ///< SurfacesFrom of schema.h
  int model = 0, pattern = 0, interior = 0;  ///< Model, Pattern, Interior of schema.h
  double magnitude = 1, rotation_deg = 0, interior_magnitude = 0.5;
  double tjunction_damping = 0.8, tjunction_radius = 12;
  double guide_magnitude = 1, hair_magnitude = 1, fidelity = 20, height_scale = 1;
};

struct Geometry {
  Image lines;    ///< RGBA premultiplied line art drawn over the shading
  Image normals;  ///< 3 channels: unit N (0, 0, 1 outside the character)
  Image height;   ///< 1 channel: surface height in (render-scaled) pixels, 0 outside
  Image vectors;  ///< RGBA premultiplied orientation map (Fig. 4-3 colour wheel), alpha = character
};

GeometryParams geometry_params(const ParamValues& v);
/// The values of `p` that change the geometry, for the cache key.
std::vector<double> geometry_params_key(const GeometryParams& p);

/// Lines as drawn: premultiplied RGBA of the Lines clip when its lines are in
/// the alpha, else black lines of coverage 1 - luminance. Auto takes the alpha
/// unless it is 1 everywhere (as core/autoshade reads the lines).
void lines_layer(Image& dst, ConstImageView lines, int lines_from);

/// Solves the frame's geometry. Messages name the clip at fault.
Status solve_geometry(Geometry& g, const GeometryInputs& in, const GeometryParams& p, int nthreads,
                      const std::function<bool()>& aborted);

}  // namespace celfx::autoshade_node
