// SPDX-License-Identifier: Apache-2.0
#pragma once
// Temporary files that become a frame by a rename, so a reader (or a
// re-queued farm task) never sees a half-written frame.
//
// A file for `dir/name.ext` is written as `dir/.name.ext.celfx-tmp-PID-N.ext`:
// hidden, and never a name a frame pattern produces. Temporaries still being
// written are listed in a fixed table, so a signal handler can delete them
// (remove_temporaries_in_flight); one left behind by a killed process
// (SIGKILL) is deleted by the next run that writes the same frame
// (remove_stale_temporaries).

#include <string>

#include "core/status.h"

namespace celfx {

/// "." + the file name of `final_path` + ".celfx-tmp-": what every
/// temporary of that destination starts with, in its directory.
std::string temporary_name_prefix(const std::string& final_path);

/// A temporary next to the destination, deleted unless committed.
class TempFile {
 public:
  explicit TempFile(const std::string& final_path);
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile();

  const std::string& path() const { return path_; }
  /// Renames the temporary to `final_path` (atomic within a file system).
  Status commit(const std::string& final_path);

 private:
  std::string path_;
  int slot_ = -1;  // in the in-flight table; -1 when the table was full
  bool committed_ = false;
};

/// Writes `bytes` to `path` through a TempFile and a rename: a reader sees
/// the old file or the new one, never half of one, and concurrent writers
/// of the same bytes (render threads, farm tasks) are harmless. Fails,
/// BadInput, as "cannot write '<path>': <reason>".
Status write_file_atomically(const std::string& path, const std::string& bytes);

/// Deletes every temporary of this process still being written. Safe to call
/// from a signal handler (unlink(2) only, no allocation, no locks).
void remove_temporaries_in_flight() noexcept;

/// Deletes temporaries of `final_path` whose writing process no longer runs
/// (a process killed mid-write cannot clean up after itself). Returns how
/// many were deleted.
int remove_stale_temporaries(const std::string& final_path);

}  // namespace celfx
