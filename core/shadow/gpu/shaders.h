// SPDX-License-Identifier: Apache-2.0
#pragma once
// GLSL ES 3.00 sources of the two passes of the GPU shadow path. Conventions
// (shared with light_space.h): world units are pixels, the billboard is
// z = 0, pixel (x, y)'s sample point is (x + 0.5, y + 0.5).
//
// The sources have no #version line: the renderer prepends
// "#version 300 es" and "#define PACKED 1" where float colour targets exist
// (EXT_color_buffer_float): the shadow map's depth is then copied next to
// the coverage in one RG32F texel, so a PCF tap is one fetch; else
// PACKED 0: coverage in R8 (quantised to 1/255), depth read from the depth
// texture itself.

namespace celfx::shadow::gpu::glsl {

/// Pass 1, per light: the billboard quad (z = 0, covering the caster box)
/// seen from the light.
inline constexpr const char* kShadowVertex = R"(
layout(location = 0) in vec2 a_world;   // billboard point (x, y, 0)
uniform mat4 u_clip_from_world;
out vec2 v_world;
void main() {
  v_world = a_world;
  gl_Position = u_clip_from_world * vec4(a_world, 0.0, 1.0);
}
)";

/// Writes depth (fixed function) and the caster's bilinearly filtered alpha
/// as coverage; fragments with no alpha are discarded, so they leave the
/// cleared depth (1, nothing there) and coverage 0.
inline constexpr const char* kShadowFragment = R"(
precision highp float;
precision highp int;
uniform highp sampler2D u_alpha;   // R32F, texel (i, j) = pixel u_alpha_origin + (i, j)
uniform ivec2 u_alpha_origin;
uniform ivec2 u_alpha_size;        // texels in use (the texture may be larger)
in vec2 v_world;
layout(location = 0) out vec4 o_coverage;

float texel(ivec2 ij) {
  if (any(lessThan(ij, ivec2(0))) || any(greaterThanEqual(ij, u_alpha_size))) return 0.0;
  return texelFetch(u_alpha, ij, 0).r;
}

void main() {
  // Bilinear: pixel (x, y) is sampled at (x + 0.5, y + 0.5).
  vec2 st = v_world - vec2(u_alpha_origin) - 0.5;
  vec2 i0 = floor(st);
  vec2 f = st - i0;
  ivec2 ij = ivec2(i0);
  float a = mix(mix(texel(ij), texel(ij + ivec2(1, 0)), f.x),
                mix(texel(ij + ivec2(0, 1)), texel(ij + ivec2(1, 1)), f.x), f.y);
  if (!(a > 0.0)) discard;
#if PACKED
  o_coverage = vec4(gl_FragCoord.z, min(a, 1.0), 0.0, 1.0);
#else
  o_coverage = vec4(min(a, 1.0), 0.0, 0.0, 1.0);
#endif
}
)";

/// Pass 2: a full-screen triangle over one output tile.
inline constexpr const char* kViewVertex = R"(
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";

/// Per fragment: the eye ray of the display pixel, its analytic hit on the
/// receiving plane (the ground, or an object's plane z = depth where the
/// object map says so), for each light on that plane's lit side the hit projected into each light's shadow map and
/// percentage-closer filtered: 4x4 taps weighted as a 3-texel box at the
/// sub-texel position ([1-f, 1, 1, f] / 3 per axis), each tap contributing
/// coverage * (receiver deeper than the stored occluder). The mean over the
/// lights is the shadow value in [0, 1].
inline constexpr const char* kViewFragment = R"(
precision highp float;
precision highp int;
precision highp sampler2DArray;
#define MAX_LIGHTS 8
uniform vec2 u_tile_origin;      // sample point of the tile's pixel (0, 0)
uniform bool u_ortho;
uniform vec3 u_eye;
uniform vec3 u_dir;
uniform vec4 u_ground;           // n.xyz, d
uniform float u_lateral;
uniform bool u_has_objects;
uniform highp sampler2D u_objects;  // RG32F over the tile: r > 0.5 = object, g = its depth
uniform int u_nlights;
uniform mat4 u_light[MAX_LIGHTS];
uniform float u_bias[MAX_LIGHTS];
uniform int u_lights_ground[MAX_LIGHTS];  // 1: on the ground's lit side
uniform vec4 u_light_h[MAX_LIGHTS];       // (L, 1) or (-D, 0): tests an object plane's lit side
uniform float u_weight;          // 1 / (number of lights in the scene)
uniform sampler2DArray u_depth;     // DEPTH_COMPONENT32F, one layer per light (PACKED 0)
uniform sampler2DArray u_coverage;  // PACKED: RG32F (depth, coverage); else R8 coverage
uniform ivec2 u_map_size;        // texels in use (the textures may be larger)
layout(location = 0) out vec4 o_shadow;

float tap(int layer, ivec2 ij, ivec2 size, float receiver) {
  if (any(lessThan(ij, ivec2(0))) || any(greaterThanEqual(ij, size))) return 0.0;
  ivec3 t = ivec3(ij, layer);
#if PACKED
  vec2 dc = texelFetch(u_coverage, t, 0).rg;
  return receiver > dc.r * 2.0 - 1.0 ? dc.g : 0.0;  // window depth -> NDC
#else
  float occluder = texelFetch(u_depth, t, 0).r * 2.0 - 1.0;
  return receiver > occluder ? texelFetch(u_coverage, t, 0).r : 0.0;
#endif
}

/// Weight of tap k (0..3) of the 3-texel box at sub-texel offset f.
float box_weight(int k, float f) { return k == 0 ? 1.0 - f : (k == 3 ? f : 1.0); }

float pcf(int i, vec3 p, bool lit) {
  vec4 c = u_light[i] * vec4(p, 1.0);
  vec3 ndc = c.xyz / c.w;
  float receiver = ndc.z - u_bias[i];
  ivec2 size = u_map_size;
  vec2 st = (ndc.xy * 0.5 + 0.5) * vec2(size) - 0.5;  // texel space, centres on integers
  // Taps are needed only where the light reaches this surface, the point is
  // ahead of a point light (w > 0), farther than the nearest occluder (the
  // billboard, NDC depth 0 by construction of the light space) and its
  // footprint meets the map. The test sets the loop's trip count rather
  // than returning early, so that a SIMD rasteriser (llvmpipe) skips the
  // taps for whole blocks of pixels that need none.
  bool needed = lit && c.w > 0.0 && receiver > 0.0 && all(greaterThanEqual(st, vec2(-3.0))) &&
                all(lessThanEqual(st, vec2(size) + 2.0));
  int rows = needed ? 4 : 0;
  vec2 i0 = floor(st);
  vec2 f = st - i0;
  ivec2 base = ivec2(i0) - 1;
  float sum = 0.0;
  for (int y = 0; y < rows; ++y) {
    float row = 0.0;
    for (int x = 0; x < 4; ++x) row += box_weight(x, f.x) * tap(i, base + ivec2(x, y), size, receiver);
    sum += box_weight(y, f.y) * row;
  }
  return sum / 9.0;
}

void main() {
  ivec2 ip = ivec2(gl_FragCoord.xy);
  vec3 o = vec3(u_tile_origin + vec2(ip), 0.0);
  vec3 dir = u_ortho ? u_dir : o - u_eye;
  vec4 plane = u_ground;
  bool on_object = false;
  if (u_has_objects) {
    vec2 ob = texelFetch(u_objects, ip, 0).rg;
    on_object = ob.r > 0.5;
    if (on_object) plane = vec4(0.0, 0.0, -1.0, ob.g);  // z = depth, lit from the camera's side
  }
  float denom = dot(plane.xyz, dir);
  float t = denom != 0.0 ? -(dot(plane.xyz, o) + plane.w) / denom : 0.0;
  // No hit: ray parallel to the plane, or (pinhole) the plane behind the eye.
  if (denom == 0.0 || (!u_ortho && !(t > -1.0)) || isinf(t) || isnan(t)) {
    o_shadow = vec4(0.0);
    return;
  }
  vec3 p = o + t * dir;
  p.x -= u_lateral;
  float s = 0.0;
  for (int i = 0; i < u_nlights; ++i) {
    bool lit = on_object ? dot(plane, u_light_h[i]) > 0.0 : u_lights_ground[i] != 0;
    s += pcf(i, p, lit);
  }
  s *= u_weight;
  o_shadow = vec4(s > 0.0 ? min(s, 1.0) : 0.0, 0.0, 0.0, 1.0);  // NaN -> 0
}
)";

}  // namespace celfx::shadow::gpu::glsl
