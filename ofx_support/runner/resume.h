// SPDX-License-Identifier: Apache-2.0
#pragma once
// What makes a render resumable and stoppable on a farm: a frame already
// written whole is not rendered again (--skip-existing), and a render stopped
// by a signal leaves no partial file and says which frame it stopped on.

#include <string>

namespace celfx::runner {

/// True when `path` exists and every pixel of every part reads back (a file
/// cut short by a crash or a full disk does not).
bool written_whole(const std::string& path);

/// On SIGTERM, SIGINT or SIGHUP: deletes the temporaries being written,
/// prints the stop message (see set_stop_frame) as the last line on stderr
/// and exits with status 1.
void install_stop_handler();

/// The frame a stop now would interrupt, for the stop message.
void set_stop_frame(int frame);

}  // namespace celfx::runner
