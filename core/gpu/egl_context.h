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
  /// thread at a time: callers serialise GPU work).
  Status make_current();
  void release_current();
  /// GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer() const { return renderer_; }

 private:
  EglContext() = default;
  void* display_ = nullptr;
  void* context_ = nullptr;
  std::string renderer_;
};

}  // namespace celfx::gpu
