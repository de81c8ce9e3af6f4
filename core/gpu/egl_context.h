// SPDX-License-Identifier: Apache-2.0
#pragma once
// A headless OpenGL ES 3 context through EGL, for the GPU paths of nodes.
//
// No window system is needed: the context is made on Mesa's surfaceless
// platform (software rasteriser llvmpipe when there is no GPU) or on an EGL
// device, and renders into framebuffer objects. Creation failing is normal on
// machines without EGL: callers fall back to their CPU path and say so.

#include <memory>
#include <string>

#include "core/status.h"

namespace celfx::gpu {

class EglContext {
 public:
  /// Creates a context; on failure dst stays empty and the Status says why.
  static Status create(std::unique_ptr<EglContext>& dst);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  /// Binds the context to the calling thread (a context is current on one
  /// thread at a time: callers serialise GPU work). Prefer Scope, which puts
  /// back whatever the thread had current before: a plugin runs on its
  /// host's threads, and a host with an OpenGL viewer may have its own
  /// context current there.
  Status make_current();
  /// Unbinds this context from the calling thread if it is current there
  /// (and nothing else).
  void release_current();

  /// Makes the context current for the scope's lifetime, then restores the
  /// thread's previous EGL display, surfaces and context exactly.
  class Scope {
   public:
    explicit Scope(EglContext& ctx);
    ~Scope();
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;
    const Status& status() const { return status_; }

   private:
    EglContext& ctx_;
    void* prev_display_;
    void* prev_draw_;
    void* prev_read_;
    void* prev_context_;
    Status status_;
  };

  /// The EGLContext handle (for tests that check what is current).
  void* native_context() const { return context_; }
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const { return renderer_; }

 private:
  EglContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string renderer_;
};

}  // namespace celfx::gpu
