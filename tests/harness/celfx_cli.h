// SPDX-License-Identifier: Apache-2.0
#pragma once
// Running the real `celfx` from a test, as a user runs it: the build tree's
// runner and bundles (CELFX_BIN_DIR, CELFX_BUNDLE_DIR, which celfx_add_gtest
// defines), no $OCIO (the shipped config), no progress bar, stdout and
// stderr captured together.

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace celfx::test {

struct CliRun {
  int code = -1;       ///< the exit status; -1 when celfx did not exit (a signal)
  int signal = 0;      ///< the signal that ended it, if one did
  std::string output;  ///< stdout and stderr together
};

/// Runs `cmd` through the shell, stdout and stderr together.
inline CliRun run_shell(const std::string& cmd) {
  CliRun r;
  FILE* p = popen((cmd + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.output.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.signal = WIFSIGNALED(status) ? WTERMSIG(status) : 0;
  return r;
}

/// Runs `celfx <args>` through the shell (args are quoted by the caller);
/// `env` is prepended as shell assignments ("NAME=value ...").
inline CliRun run_celfx(const std::string& args, const std::string& env = "") {
  return run_shell(env + " OFX_PLUGIN_PATH='" + std::string(CELFX_BUNDLE_DIR) + "' OCIO= '" +
                   std::string(CELFX_BIN_DIR) + "/celfx' --no-progress " + args);
}

inline bool contains(const std::string& hay, const std::string& needle) {
  return hay.find(needle) != std::string::npos;
}

}  // namespace celfx::test
