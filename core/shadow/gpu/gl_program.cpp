// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/gpu/gl_program.h"

#include <cstdio>
#include <vector>

namespace celfx::shadow::gpu {
namespace {

std::string info_log(GLuint object, bool is_program) {
  GLint len = 0;
  if (is_program)
    glGetProgramiv(object, GL_INFO_LOG_LENGTH, &len);
  else
    glGetShaderiv(object, GL_INFO_LOG_LENGTH, &len);
  std::vector<char> log(size_t(len > 1 ? len : 1), '\0');
  if (is_program)
    glGetProgramInfoLog(object, GLsizei(log.size()), nullptr, log.data());
  else
    glGetShaderInfoLog(object, GLsizei(log.size()), nullptr, log.data());
  return std::string(log.data());
}

GLuint compile(GLenum type, const char* source, const char* name, std::string& error) {
  GLuint shader = glCreateShader(type);
  glShaderSource(shader, 1, &source, nullptr);
  glCompileShader(shader);
  GLint ok = GL_FALSE;
  glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
  if (ok != GL_TRUE) {
    error = std::string("GPU shadow: ") + name + (type == GL_VERTEX_SHADER ? " vertex" : " fragment") +
            " shader does not compile: " + info_log(shader, false);
    glDeleteShader(shader);
    return 0;
  }
  return shader;
}

}  // namespace

Status build_program(const char* vertex, const char* fragment, const char* name, GLuint& program) {
  program = 0;
  std::string error;
  GLuint vs = compile(GL_VERTEX_SHADER, vertex, name, error);
  if (!vs) return Status::error(error);
  GLuint fs = compile(GL_FRAGMENT_SHADER, fragment, name, error);
  if (!fs) {
    glDeleteShader(vs);
    return Status::error(error);
  }
  GLuint p = glCreateProgram();
  glAttachShader(p, vs);
  glAttachShader(p, fs);
  glLinkProgram(p);
  glDeleteShader(vs);  // flagged; freed with the program
  glDeleteShader(fs);
  GLint ok = GL_FALSE;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (ok != GL_TRUE) {
    Status s = Status::error(std::string("GPU shadow: ") + name + " program does not link: " + info_log(p, true));
    glDeleteProgram(p);
    return s;
  }
  program = p;
  return Status::ok();
}

Status gl_check(const char* where) {
  GLenum e = glGetError();
  if (e == GL_NO_ERROR) return Status::ok();
  while (glGetError() != GL_NO_ERROR) {
  }
  const char* name = e == GL_INVALID_ENUM                    ? "GL_INVALID_ENUM"
                     : e == GL_INVALID_VALUE                 ? "GL_INVALID_VALUE"
                     : e == GL_INVALID_OPERATION             ? "GL_INVALID_OPERATION"
                     : e == GL_INVALID_FRAMEBUFFER_OPERATION ? "GL_INVALID_FRAMEBUFFER_OPERATION"
                     : e == GL_OUT_OF_MEMORY                 ? "GL_OUT_OF_MEMORY"
                                                             : nullptr;
  char buf[32];
  if (!name) {
    std::snprintf(buf, sizeof buf, "0x%04x", unsigned(e));
    name = buf;
  }
  return Status::error(std::string("GPU shadow: ") + name + " in " + where,
                       e == GL_OUT_OF_MEMORY ? StatusCode::OutOfMemory : StatusCode::Failed);
}

}  // namespace celfx::shadow::gpu
