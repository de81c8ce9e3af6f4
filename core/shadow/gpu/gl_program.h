// SPDX-License-Identifier: Apache-2.0
#pragma once
// Small GL helpers of the GPU shadow path: program building with the
// compiler's log in the Status, and GL error names. Call with a current
// context.

#include <GLES3/gl3.h>

#include <string>

#include "core/status.h"

namespace celfx::shadow::gpu {

/// Compiles and links a vertex + fragment program into `program` (0 on
/// failure, with the info log in the message).
Status build_program(const char* vertex, const char* fragment, const char* name, GLuint& program);

/// The pending GL error as a failed Status naming `where`, or ok.
Status gl_check(const char* where);

}  // namespace celfx::shadow::gpu
