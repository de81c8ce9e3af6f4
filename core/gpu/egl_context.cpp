// SPDX-License-Identifier: Apache-2.0
#include "core/gpu/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GLES3/gl3.h>

#include <cstring>

namespace celfx::gpu {
namespace {

EGLDisplay open_display() {
  // Prefer the surfaceless platform (headless by construction); fall back to
  // the default display, which is what older drivers offer.
  auto get_platform_display =
      reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
  const char* exts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (get_platform_display && exts && std::strstr(exts, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay d = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d != EGL_NO_DISPLAY) return d;
  }
  return eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

}  // namespace

Status EglContext::create(std::unique_ptr<EglContext>& dst) {
  dst.reset();
  EGLDisplay display = open_display();
  if (display == EGL_NO_DISPLAY) return Status::error("EGL: no display available");
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return Status::error("EGL: eglInitialize failed");
  if (!eglBindAPI(EGL_OPENGL_ES_API)) {
    eglTerminate(display);
    return Status::error("EGL: OpenGL ES API not available");
  }
  const EGLint config_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint nconfigs = 0;
  if (!eglChooseConfig(display, config_attribs, &config, 1, &nconfigs) || nconfigs < 1) {
    // Surfaceless contexts need no surface type.
    const EGLint any_attribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_NONE};
    if (!eglChooseConfig(display, any_attribs, &config, 1, &nconfigs) || nconfigs < 1) {
      eglTerminate(display);
      return Status::error("EGL: no OpenGL ES 3 configuration");
    }
  }
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) {
    eglTerminate(display);
    return Status::error("EGL: could not create an OpenGL ES 3 context");
  }
  std::unique_ptr<EglContext> ctx(new EglContext);
  ctx->display_ = display;
  ctx->context_ = context;
  {
    Scope current(*ctx);
    if (!current.status()) return current.status();
    const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    ctx->renderer_ = renderer ? renderer : "unknown";
  }
  dst = std::move(ctx);
  return Status::ok();
}

EglContext::~EglContext() {
  if (display_) {
    // Unbind only if ours is current on this thread: a host's own context,
    // current here at exit, is left alone. A context current elsewhere is
    // destroyed when it is released there (EGL defers it).
    release_current();
    if (context_) eglDestroyContext(display_, context_);
    // No eglTerminate: every context of the process shares the one default
    // display, and terminating it would break the others (and unload the
    // driver before leak checkers run). EGL releases it at process exit.
  }
}

Status EglContext::make_current() {
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    return Status::error("EGL: eglMakeCurrent failed (surfaceless contexts unsupported?)");
  return Status::ok();
}

void EglContext::release_current() {
  if (context_ && eglGetCurrentContext() == context_)
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
}

EglContext::Scope::Scope(EglContext& ctx)
    : ctx_(ctx), prev_display_(eglGetCurrentDisplay()), prev_draw_(eglGetCurrentSurface(EGL_DRAW)),
      prev_read_(eglGetCurrentSurface(EGL_READ)), prev_context_(eglGetCurrentContext()),
      status_(ctx.make_current()) {}

EglContext::Scope::~Scope() {
  if (!status_) return;  // nothing was changed
  if (prev_context_ != EGL_NO_CONTEXT && prev_display_ != EGL_NO_DISPLAY) {
    eglMakeCurrent(static_cast<EGLDisplay>(prev_display_), static_cast<EGLSurface>(prev_draw_),
                   static_cast<EGLSurface>(prev_read_), static_cast<EGLContext>(prev_context_));
  } else {
    ctx_.release_current();
  }
}

}  // namespace celfx::gpu
