// SPDX-License-Identifier: Apache-2.0
// Glue of the GPU shadow path: context, GL objects (cached between frames,
// grown as needed), the two passes and the tiled read-back. The geometry is
// in light_space.cpp, the GLSL in shaders.h.
#include "core/shadow/gpu/shadow_map_renderer.h"

#include <GLES3/gl3.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "core/gpu/egl_context.h"
#include "core/shadow/gpu/gl_program.h"
#include "core/shadow/gpu/light_space.h"
#include "core/shadow/gpu/shaders.h"
#include "core/shadow/shadow_region.h"

namespace celfx::shadow::gpu {
namespace {

constexpr int kMaxLightsPerPass = 8;  // MAX_LIGHTS of the view shader
constexpr int kMaxTile = 2048;        // tile edge cap (bounds the read-back buffer)

bool has_extension(const char* name) {
  GLint n = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &n);
  for (GLint i = 0; i < n; ++i) {
    const auto* e = reinterpret_cast<const char*>(glGetStringi(GL_EXTENSIONS, GLuint(i)));
    if (e && std::strcmp(e, name) == 0) return true;
  }
  return false;
}

void set_nearest(GLenum target) {
  glTexParameteri(target, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(target, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(target, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(target, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
}

/// (Re)creates an immutable 2D texture of at least w x h; keeps the old one
/// when it is big enough.
void grow_texture_2d(GLuint& tex, int& cap_w, int& cap_h, int w, int h, GLenum internal) {
  if (tex && w <= cap_w && h <= cap_h) return;
  cap_w = std::max(w, cap_w);
  cap_h = std::max(h, cap_h);
  if (tex) glDeleteTextures(1, &tex);
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexStorage2D(GL_TEXTURE_2D, 1, internal, cap_w, cap_h);
  set_nearest(GL_TEXTURE_2D);
}

// The renderer's context, current for one call on the host's thread, and
// the host's own context (if it had one current there) put back after.
using Current = celfx::gpu::EglContext::Scope;

}  // namespace

struct ShadowMapRenderer::Impl {
  std::unique_ptr<celfx::gpu::EglContext> ctx;
  bool float_output = false;
  GLint max_texture = 0, max_viewport[2] = {0, 0};
  int max_tile = 0;
  GLuint shadow_program = 0, view_program = 0;
  GLint u_shadow_matrix = -1, u_alpha_origin = -1, u_alpha_size = -1;
  GLuint quad_vao = 0, quad_vbo = 0, empty_vao = 0, shadow_fbo = 0, out_fbo = 0;
  GLuint alpha_tex = 0, depth_array = 0, coverage_array = 0, out_tex = 0, objects_tex = 0;
  int alpha_cap[2] = {0, 0}, map_cap[3] = {0, 0, 0}, out_cap[2] = {0, 0}, objects_cap[2] = {0, 0};
  std::vector<float> staging;
  std::vector<unsigned char> staging8;

  Status init(bool allow_float);
  void destroy();
  void grow_maps(int w, int h, int layers);
  void upload_alpha(ConstImageView alpha, int channel, const Roi& box);
  Status shadow_pass(const LightSpace& ls, int layer, const Roi& box, const MapSize& map);
  Status view_pass(ImageView dst, const Roi& tile, const ViewModel& view, const Scene& scene,
                   const std::vector<const LightSpace*>& lights, float weight, const MapSize& map, bool accumulate);
};

Status ShadowMapRenderer::Impl::init(bool allow_float) {
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &max_texture);
  glGetIntegerv(GL_MAX_VIEWPORT_DIMS, max_viewport);
  float_output = allow_float && has_extension("GL_EXT_color_buffer_float");
  const std::string head = std::string("#version 300 es\n#define PACKED ") + (float_output ? "1" : "0") + "\n";
  Status s = build_program((head + glsl::kShadowVertex).c_str(), (head + glsl::kShadowFragment).c_str(),
                           "shadow-map", shadow_program);
  if (!s) return s;
  s = build_program((head + glsl::kViewVertex).c_str(), (head + glsl::kViewFragment).c_str(), "view", view_program);
  if (!s) return s;
  u_shadow_matrix = glGetUniformLocation(shadow_program, "u_clip_from_world");
  u_alpha_origin = glGetUniformLocation(shadow_program, "u_alpha_origin");
  u_alpha_size = glGetUniformLocation(shadow_program, "u_alpha_size");
  glUseProgram(shadow_program);
  glUniform1i(glGetUniformLocation(shadow_program, "u_alpha"), 0);
  glUseProgram(view_program);
  glUniform1i(glGetUniformLocation(view_program, "u_depth"), 0);
  glUniform1i(glGetUniformLocation(view_program, "u_coverage"), 1);
  glUniform1i(glGetUniformLocation(view_program, "u_objects"), 2);
  glUseProgram(0);
  glGenVertexArrays(1, &quad_vao);
  glGenVertexArrays(1, &empty_vao);
  glGenBuffers(1, &quad_vbo);
  glBindVertexArray(quad_vao);
  glBindBuffer(GL_ARRAY_BUFFER, quad_vbo);
  glBufferData(GL_ARRAY_BUFFER, 8 * sizeof(float), nullptr, GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glBindVertexArray(0);
  glGenFramebuffers(1, &shadow_fbo);
  glGenFramebuffers(1, &out_fbo);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  return gl_check("initialisation");
}

void ShadowMapRenderer::Impl::destroy() {
  GLuint textures[] = {alpha_tex, depth_array, coverage_array, out_tex, objects_tex};
  glDeleteTextures(5, textures);
  GLuint fbos[] = {shadow_fbo, out_fbo};
  glDeleteFramebuffers(2, fbos);
  GLuint vaos[] = {quad_vao, empty_vao};
  glDeleteVertexArrays(2, vaos);
  glDeleteBuffers(1, &quad_vbo);
  if (shadow_program) glDeleteProgram(shadow_program);
  if (view_program) glDeleteProgram(view_program);
}

void ShadowMapRenderer::Impl::grow_maps(int w, int h, int layers) {
  if (depth_array && w <= map_cap[0] && h <= map_cap[1] && layers <= map_cap[2]) return;
  map_cap[0] = std::max(w, map_cap[0]);
  map_cap[1] = std::max(h, map_cap[1]);
  map_cap[2] = std::max(layers, map_cap[2]);
  GLuint old[] = {depth_array, coverage_array};
  glDeleteTextures(2, old);
  glGenTextures(1, &depth_array);
  glBindTexture(GL_TEXTURE_2D_ARRAY, depth_array);
  glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, GL_DEPTH_COMPONENT32F, map_cap[0], map_cap[1], map_cap[2]);
  set_nearest(GL_TEXTURE_2D_ARRAY);
  glTexParameteri(GL_TEXTURE_2D_ARRAY, GL_TEXTURE_COMPARE_MODE, GL_NONE);
  glGenTextures(1, &coverage_array);
  glBindTexture(GL_TEXTURE_2D_ARRAY, coverage_array);
  glTexStorage3D(GL_TEXTURE_2D_ARRAY, 1, float_output ? GL_RG32F : GL_R8, map_cap[0], map_cap[1], map_cap[2]);
  set_nearest(GL_TEXTURE_2D_ARRAY);
}

void ShadowMapRenderer::Impl::upload_alpha(ConstImageView alpha, int channel, const Roi& box) {
  const int w = box.width(), h = box.height();
  grow_texture_2d(alpha_tex, alpha_cap[0], alpha_cap[1], w, h, GL_R32F);
  staging.assign(size_t(w) * size_t(h), 0.0f);
  const Roi in = roi_intersection(box, alpha.bounds());
  for (int y = in.y1; y < in.y2; ++y) {
    const float* p = alpha.pixel(in.x1, y) + channel;
    float* q = staging.data() + size_t(y - box.y1) * size_t(w) + size_t(in.x1 - box.x1);
    for (int x = in.x1; x < in.x2; ++x, p += alpha.nchannels()) *q++ = clean_alpha(*p);  // as the CPU reads it
  }
  glBindTexture(GL_TEXTURE_2D, alpha_tex);
  glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RED, GL_FLOAT, staging.data());
}

Status ShadowMapRenderer::Impl::shadow_pass(const LightSpace& ls, int layer, const Roi& box, const MapSize& map) {
  glBindFramebuffer(GL_FRAMEBUFFER, shadow_fbo);
  glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, coverage_array, 0, layer);
  glFramebufferTextureLayer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, depth_array, 0, layer);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return Status::error("GPU shadow: the shadow-map framebuffer is incomplete");
  glViewport(0, 0, map.width, map.height);
  glClearColor(float_output ? 1.0f : 0.0f, 0, 0, 0);  // PACKED: (far depth, no coverage)
  glClearDepthf(1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  const float quad[8] = {float(box.x1), float(box.y1), float(box.x2), float(box.y1),
                         float(box.x1), float(box.y2), float(box.x2), float(box.y2)};
  glUseProgram(shadow_program);
  glUniformMatrix4fv(u_shadow_matrix, 1, GL_FALSE, ls.clip_from_world.data());
  glUniform2i(u_alpha_origin, box.x1, box.y1);
  glUniform2i(u_alpha_size, box.width(), box.height());
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, alpha_tex);
  glBindVertexArray(quad_vao);
  glBindBuffer(GL_ARRAY_BUFFER, quad_vbo);
  glBufferSubData(GL_ARRAY_BUFFER, 0, sizeof quad, quad);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glDisable(GL_DEPTH_TEST);
  return gl_check("the shadow-map pass");
}

Status ShadowMapRenderer::Impl::view_pass(ImageView dst, const Roi& tile, const ViewModel& view, const Scene& scene,
                                          const std::vector<const LightSpace*>& lights, float weight,
                                          const MapSize& map, bool accumulate) {
  const int w = tile.width(), h = tile.height();
  grow_texture_2d(out_tex, out_cap[0], out_cap[1], w, h, float_output ? GL_R32F : GL_R8);
  glBindFramebuffer(GL_FRAMEBUFFER, out_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, out_tex, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return Status::error("GPU shadow: the output framebuffer is incomplete");
  const GLuint p = view_program;
  glUseProgram(p);
  glUniform2f(glGetUniformLocation(p, "u_tile_origin"), float(tile.x1 + kPixelCentre),
              float(tile.y1 + kPixelCentre));
  glUniform1i(glGetUniformLocation(p, "u_ortho"), view.ortho ? 1 : 0);
  glUniform3f(glGetUniformLocation(p, "u_eye"), float(view.eye[0]), float(view.eye[1]), float(view.eye[2]));
  glUniform3f(glGetUniformLocation(p, "u_dir"), float(view.dir[0]), float(view.dir[1]), float(view.dir[2]));
  glUniform4f(glGetUniformLocation(p, "u_ground"), float(view.ground.n[0]), float(view.ground.n[1]),
              float(view.ground.n[2]), float(view.ground.d));
  glUniform1f(glGetUniformLocation(p, "u_lateral"), float(view.lateral));
  std::vector<float> matrices, biases, homogeneous;
  std::vector<GLint> lights_ground;
  for (const LightSpace* ls : lights) {
    matrices.insert(matrices.end(), ls->clip_from_world.begin(), ls->clip_from_world.end());
    homogeneous.insert(homogeneous.end(), ls->homogeneous.begin(), ls->homogeneous.end());
    biases.push_back(ls->depth_bias);
    lights_ground.push_back(ls->lights_ground ? 1 : 0);
  }
  const auto n = GLsizei(lights.size());
  glUniform1i(glGetUniformLocation(p, "u_nlights"), n);
  glUniformMatrix4fv(glGetUniformLocation(p, "u_light"), n, GL_FALSE, matrices.data());
  glUniform1fv(glGetUniformLocation(p, "u_bias"), n, biases.data());
  glUniform1iv(glGetUniformLocation(p, "u_lights_ground"), n, lights_ground.data());
  glUniform4fv(glGetUniformLocation(p, "u_light_h"), n, homogeneous.data());
  glUniform1f(glGetUniformLocation(p, "u_weight"), weight);
  glUniform2i(glGetUniformLocation(p, "u_map_size"), map.width, map.height);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D_ARRAY, depth_array);
  glActiveTexture(GL_TEXTURE1);
  glBindTexture(GL_TEXTURE_2D_ARRAY, coverage_array);
  // The receiving surface per pixel: an object plane where an object's
  // matte covers it (the first object listed wins), else the ground.
  const bool objects = !scene.objects.empty();
  glUniform1i(glGetUniformLocation(p, "u_has_objects"), objects ? 1 : 0);
  if (objects) {
    grow_texture_2d(objects_tex, objects_cap[0], objects_cap[1], w, h, GL_RG32F);
    staging.assign(size_t(w) * size_t(h) * 2, 0.0f);
    for (int y = tile.y1; y < tile.y2; ++y)
      for (int x = tile.x1; x < tile.x2; ++x) {
        float* q = staging.data() + (size_t(y - tile.y1) * size_t(w) + size_t(x - tile.x1)) * 2;
        for (const ObjectPlane& o : scene.objects)
          if (o.matte.sample(x, y, o.channel) > 0.5f) {
            q[0] = 1.0f;
            q[1] = float(o.depth);
            break;
          }
      }
    glActiveTexture(GL_TEXTURE2);
    glBindTexture(GL_TEXTURE_2D, objects_tex);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, w, h, GL_RG, GL_FLOAT, staging.data());
  }
  glViewport(0, 0, w, h);
  glBindVertexArray(empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  Status s = gl_check("the view pass");
  if (!s) return s;
  // Read back (rows bottom-up, as the image frame) and write channel 0.
  staging.resize(size_t(w) * size_t(h) * 4);
  GLint read_format = 0, read_type = 0;
  glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_FORMAT, &read_format);
  glGetIntegerv(GL_IMPLEMENTATION_COLOR_READ_TYPE, &read_type);
  int stride = 4;
  if (float_output) {
    const bool red = read_format == GL_RED && read_type == GL_FLOAT;
    stride = red ? 1 : 4;
    glReadPixels(0, 0, w, h, red ? GL_RED : GL_RGBA, GL_FLOAT, staging.data());
  } else {
    staging8.resize(size_t(w) * size_t(h) * 4);
    glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, staging8.data());
    for (size_t i = 0; i < size_t(w) * size_t(h); ++i) staging[i * 4] = float(staging8[i * 4]) / 255.0f;
  }
  s = gl_check("reading the shadow back");
  if (!s) return s;
  const int nch = dst.nchannels();
  for (int y = 0; y < h; ++y) {
    const float* q = staging.data() + size_t(y) * size_t(w) * size_t(stride);
    float* d = dst.pixel(tile.x1, tile.y1 + y);
    for (int x = 0; x < w; ++x, q += stride, d += nch) *d = accumulate ? *d + *q : *q;
  }
  return Status::ok();
}

Status ShadowMapRenderer::create(std::unique_ptr<ShadowMapRenderer>& dst) { return create(dst, Options()); }

Status ShadowMapRenderer::create(std::unique_ptr<ShadowMapRenderer>& dst, const Options& options) {
  dst.reset();
  std::unique_ptr<ShadowMapRenderer> r(new ShadowMapRenderer);
  r->impl_ = std::make_unique<Impl>();
  Status s = celfx::gpu::EglContext::create(r->impl_->ctx);
  if (!s) return s;
  {
    Current current(*r->impl_->ctx);
    if (!current.status()) return current.status();
    s = r->impl_->init(options.float_targets);
    if (!s) {
      r->impl_->destroy();
      return s;
    }
  }
  dst = std::move(r);
  return Status::ok();
}

ShadowMapRenderer::~ShadowMapRenderer() {
  if (impl_ && impl_->ctx) {
    Current current(*impl_->ctx);
    if (current.status()) impl_->destroy();
  }
}

const std::string& ShadowMapRenderer::renderer() const { return impl_->ctx->renderer(); }
bool ShadowMapRenderer::float_output() const { return impl_->float_output; }
void ShadowMapRenderer::set_max_tile(int pixels) {
  std::lock_guard<std::mutex> lock(mutex_);
  impl_->max_tile = std::max(0, pixels);
}

Status ShadowMapRenderer::render(ImageView dst, ConstImageView caster_alpha, const Scene& scene, const Roi& roi) {
  if (!dst.valid()) return Status::bad_input("GPU shadow: no destination image");
  if (!std::isfinite(scene.camera.fov_deg) || !std::isfinite(scene.camera.elevation_deg))
    return Status::bad_param("GPU shadow: the camera's field of view and elevation must be finite");
  const Roi area = roi.empty() ? dst.bounds() : roi_intersection(roi, dst.bounds());
  if (area.empty()) return Status::ok();
  auto fill_zero = [&] {
    for (int y = area.y1; y < area.y2; ++y)
      for (int x = area.x1; x < area.x2; ++x) dst.pixel(x, y)[0] = 0.0f;
  };
  const int channel = caster_alpha.valid() ? caster_alpha.nchannels() - 1 : 0;
  const Roi support = alpha_support(caster_alpha, channel);
  const ViewModel view = view_model(scene, caster_alpha.bounds());
  // Bilinear filtering reaches one pixel beyond the support.
  const Roi box = support.expanded(1);
  std::vector<LightSpace> spaces;
  std::vector<const LightSpace*> active;
  if (!support.empty()) {
    spaces.reserve(scene.lights.size());
    for (const Light& l : scene.lights) spaces.push_back(light_space(l, view.ground, box));
    for (const LightSpace& ls : spaces)
      if (ls.active && (ls.lights_ground || !scene.objects.empty())) active.push_back(&ls);
  }
  if (active.empty()) {
    fill_zero();
    return Status::ok();
  }

  // Only the part of the area the shadow can reach is rendered (the CPU
  // path's exact shadow_region, for a caster grown by the PCF footprint);
  // the rest is 0.
  Impl& im = *impl_;
  const MapSize map = shadow_map_size(box.width(), box.height(), im.max_texture);
  const double texels_per_pixel = std::min(double(map.width) / box.width(), double(map.height) / box.height());
  Scene resolved = scene;  // the pinhole distance fixed from the caster's height, as shadow_on_plane does
  if (scene.camera.fov_deg > 0) resolved.camera.distance = pinhole_distance(scene.camera, caster_alpha.bounds().height());
  const Roi reach = box.expanded(2 + int(std::ceil(2.0 / texels_per_pixel)));
  const Roi region = roi_intersection(shadow_region(resolved, reach, area, 1.0), area);
  fill_zero();
  if (region.empty()) return Status::ok();

  std::lock_guard<std::mutex> lock(mutex_);
  Current current(*im.ctx);
  if (!current.status()) return current.status();
  im.upload_alpha(caster_alpha, channel, box);
  const int batch = std::min(int(active.size()), kMaxLightsPerPass);
  im.grow_maps(map.width, map.height, batch);
  Status s = gl_check("allocating the shadow maps");
  if (!s) return s;
  int tile_w = std::min({kMaxTile, int(im.max_viewport[0]), int(im.max_texture)});
  int tile_h = std::min({kMaxTile, int(im.max_viewport[1]), int(im.max_texture)});
  if (im.max_tile > 0) tile_w = std::min(tile_w, im.max_tile), tile_h = std::min(tile_h, im.max_tile);
  const float weight = 1.0f / float(scene.lights.size());
  for (size_t first = 0; first < active.size(); first += size_t(batch)) {
    const std::vector<const LightSpace*> lights(active.begin() + std::ptrdiff_t(first),
                                                active.begin() + std::ptrdiff_t(std::min(active.size(), first + size_t(batch))));
    for (size_t i = 0; i < lights.size(); ++i) {
      s = im.shadow_pass(*lights[i], int(i), box, map);
      if (!s) return s;
    }
    for (int y = region.y1; y < region.y2; y += tile_h)
      for (int x = region.x1; x < region.x2; x += tile_w) {
        const Roi tile(x, y, std::min(x + tile_w, region.x2), std::min(y + tile_h, region.y2));
        s = im.view_pass(dst, tile, view, scene, lights, weight, map, first > 0);
        if (!s) return s;
      }
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return Status::ok();
}

}  // namespace celfx::shadow::gpu
