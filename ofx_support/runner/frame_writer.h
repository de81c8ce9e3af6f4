// SPDX-License-Identifier: Apache-2.0
#pragma once
// Writing frames while the next one renders. A frame's EXR write (mostly
// zip compression, which OpenEXR spreads over its own threads, but also the
// file I/O and the serial parts around it) leaves cores idle that the next
// frame's read, colour conversion and render can use, as a compositing app's
// render queue overlaps them. Frames are written on one thread of their own,
// in the order they are given, each through a temporary file and a rename
// (core/io), so a run stopped at any point leaves only whole frames.

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

#include "core/status.h"

namespace celfx::runner {

class FrameWriter {
 public:
  /// One frame's writes (its EXR and its previews, then whatever reports it
  /// done: progress); the status names the file.
  using Write = std::function<Status()>;

  /// `overlap` false writes each frame in submit() itself (one thread in all).
  /// At most `max_waiting` frames are in the writer, the one being written
  /// included, which bounds the memory it holds to max_waiting frames (the
  /// default: one frame written while the caller renders the next).
  explicit FrameWriter(bool overlap, size_t max_waiting = 1);
  /// Waits for the frames already given (a caller that stops early on an
  /// error of its own still gets every earlier frame written).
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// Queues frame `frame`, blocking while `max_waiting` frames are in the
  /// writer. Returns the first failure of any earlier write: from then on
  /// nothing more is written and the caller should stop.
  Status submit(int frame, Write write);
  /// Waits until every queued frame is written; the first failure, if any.
  Status finish();

 private:
  void run();
  Status write_now(int frame, const Write& write);

  const bool overlap_;
  const size_t max_waiting_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<int, Write>> queue_;
  bool busy_ = false, stopping_ = false;
  Status failure_;
  std::thread thread_;
};

}  // namespace celfx::runner
