// SPDX-License-Identifier: Apache-2.0
// Shared by every target, in both the libFuzzer and the standalone builds.
#include <cstdio>
#include <cstdlib>

#include "fuzz_bytes.h"

namespace celfx::fuzz {

void property_failed(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz property failed: %s\n  %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace celfx::fuzz
