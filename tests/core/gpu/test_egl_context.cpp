// SPDX-License-Identifier: Apache-2.0
// The headless EGL context renders into a framebuffer and reads it back. On a
// machine without EGL the test is skipped with the reason, never failed: GPU
// paths fall back to the CPU there.
#include <gtest/gtest.h>

#include <EGL/egl.h>
#include <GLES3/gl3.h>

#include "core/gpu/egl_context.h"

using celfx::gpu::EglContext;

TEST(EglContext, ClearsAFramebufferAndReadsItBack) {
  std::unique_ptr<EglContext> ctx;
  celfx::Status s = EglContext::create(ctx);
  if (!s) GTEST_SKIP() << "no EGL here: " << s.message();
  ASSERT_TRUE(ctx->make_current().is_ok());
  EXPECT_FALSE(ctx->renderer().empty());
  GLuint tex = 0, fbo = 0;
  glGenTextures(1, &tex);
  glBindTexture(GL_TEXTURE_2D, tex);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glGenFramebuffers(1, &fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
  ASSERT_EQ(glCheckFramebufferStatus(GL_FRAMEBUFFER), GLenum(GL_FRAMEBUFFER_COMPLETE));
  glClearColor(1.0f, 0.5f, 0.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  unsigned char px[4] = {0, 0, 0, 0};
  glReadPixels(1, 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
  EXPECT_EQ(px[0], 255);
  EXPECT_NEAR(px[1], 128, 1);
  EXPECT_EQ(px[2], 0);
  glDeleteFramebuffers(1, &fbo);
  glDeleteTextures(1, &tex);
  ctx->release_current();
}

// A plugin's GPU work runs on its host's threads; a host with its own
// context current there must find it current again afterwards.
TEST(EglContext, ScopeRestoresTheThreadsPreviousContext) {
  std::unique_ptr<EglContext> host, ours;
  celfx::Status s = EglContext::create(host);
  if (!s) GTEST_SKIP() << "no EGL here: " << s.message();
  ASSERT_TRUE(EglContext::create(ours).is_ok());
  ASSERT_TRUE(host->make_current().is_ok());
  ASSERT_EQ(eglGetCurrentContext(), host->native_context());
  {
    EglContext::Scope scope(*ours);
    ASSERT_TRUE(scope.status().is_ok());
    EXPECT_EQ(eglGetCurrentContext(), ours->native_context());
    {
      EglContext::Scope nested(*ours);  // re-entrant: the inner scope puts ours back
      EXPECT_EQ(eglGetCurrentContext(), ours->native_context());
    }
    EXPECT_EQ(eglGetCurrentContext(), ours->native_context());
  }
  EXPECT_EQ(eglGetCurrentContext(), host->native_context());
  // Destroying ours while the host's is current leaves the host's alone.
  ours.reset();
  EXPECT_EQ(eglGetCurrentContext(), host->native_context());
  host->release_current();
  EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
}

TEST(EglContext, ScopeWithNothingCurrentLeavesNothingCurrent) {
  std::unique_ptr<EglContext> ours;
  celfx::Status s = EglContext::create(ours);
  if (!s) GTEST_SKIP() << "no EGL here: " << s.message();
  ASSERT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
  {
    EglContext::Scope scope(*ours);
    EXPECT_EQ(eglGetCurrentContext(), ours->native_context());
  }
  EXPECT_EQ(eglGetCurrentContext(), EGL_NO_CONTEXT);
}
