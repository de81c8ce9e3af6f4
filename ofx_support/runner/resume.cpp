// SPDX-License-Identifier: Apache-2.0
#include "ofx_support/runner/resume.h"

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "core/io/exr_io.h"
#include "core/io/temp_file.h"

namespace celfx::runner {
namespace {

// Two message buffers, swapped when the frame changes, so the handler never
// reads one being formatted.
char g_messages[2][160];
std::atomic<int> g_current{-1};

void on_stop(int sig) {
  remove_temporaries_in_flight();
  const int i = g_current.load();
  char fallback[96];
  const char* msg = fallback;
  if (i >= 0) {
    msg = g_messages[i];
  } else {
    std::snprintf(fallback, sizeof fallback, "celfx: error: stopped by signal %d before the first frame\n", sig);
  }
  ssize_t ignored = ::write(STDERR_FILENO, msg, std::strlen(msg));
  (void)ignored;
  ::_exit(1);
}

}  // namespace

bool written_whole(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  LayerSet frame;
  return read_layers(frame, path).is_ok();
}

void install_stop_handler() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_stop;
  sigemptyset(&sa.sa_mask);
  for (int sig : {SIGTERM, SIGINT, SIGHUP}) {
    // A signal ignored when celfx started (nohup) stays ignored.
    struct sigaction old;
    if (sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaction(sig, &sa, nullptr);
  }
}

void set_stop_frame(int frame) {
  const int next = g_current.load() == 0 ? 1 : 0;
  std::snprintf(g_messages[next], sizeof g_messages[next],
                "celfx: error: frame %d: stopped by a signal; its partial output was deleted\n", frame);
  g_current.store(next);
}

}  // namespace celfx::runner
