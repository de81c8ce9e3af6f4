// SPDX-License-Identifier: Apache-2.0
// Shared by every target, in both the libFuzzer and the standalone builds.
#include <stdlib.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "fuzz_bytes.h"

namespace celfx::fuzz {

void property_failed(const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz property failed: %s\n  %s\n", what, detail.c_str());
  std::abort();
}

namespace {
std::string& temp_dir() {
  static std::string dir;
  return dir;
}
void remove_temp_dir() {
  std::error_code ec;
  if (!temp_dir().empty()) std::filesystem::remove_all(temp_dir(), ec);
}
}  // namespace

const std::string& private_temp_dir(const char* tag) {
  if (temp_dir().empty()) {
    std::error_code ec;
    std::string tmpl = (std::filesystem::temp_directory_path(ec) / (std::string("celfx-fuzz-") + tag + "-XXXXXX")).string();
    if (!mkdtemp(tmpl.data())) std::abort();
    temp_dir() = tmpl;
    std::atexit(remove_temp_dir);
  }
  return temp_dir();
}

}  // namespace celfx::fuzz
