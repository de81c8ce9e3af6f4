// SPDX-License-Identifier: Apache-2.0
#include "ofx_support/runner/frame_writer.h"

#include <algorithm>
#include <exception>
#include <string>

namespace celfx::runner {

FrameWriter::FrameWriter(bool overlap, size_t max_waiting)
    : overlap_(overlap), max_waiting_(std::max<size_t>(1, max_waiting)) {
  if (overlap_) thread_ = std::thread([this] { run(); });
}

FrameWriter::~FrameWriter() {
  if (!overlap_) return;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

Status FrameWriter::write_now(int frame, const Write& write) {
  Status s;
  try {
    s = write();
  } catch (const std::exception& e) {  // a write must not take the thread, and the run, down
    s = Status::error("frame " + std::to_string(frame) + ": " + e.what());
  }
  return s;
}

Status FrameWriter::submit(int frame, Write write) {
  if (!overlap_) {
    if (!failure_) return failure_;
    failure_ = write_now(frame, write);
    return failure_;
  }
  std::unique_lock<std::mutex> lock(mutex_);
  // The frame being written counts: with max_waiting 1 (the default) one
  // frame is in flight while the caller renders the next, never two.
  changed_.wait(lock, [&] { return !failure_ || queue_.size() + (busy_ ? 1 : 0) < max_waiting_; });
  if (!failure_) return failure_;
  queue_.emplace_back(frame, std::move(write));
  changed_.notify_all();
  return Status::ok();
}

Status FrameWriter::finish() {
  if (!overlap_) return failure_;
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return !failure_ || (queue_.empty() && !busy_); });
  return failure_;
}

void FrameWriter::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stopping_ || !queue_.empty(); });
    if (queue_.empty() || !failure_) {
      if (stopping_ || !failure_) break;  // after a failure the rest is dropped
      continue;
    }
    auto [frame, write] = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    Status s = write_now(frame, write);
    lock.lock();
    busy_ = false;
    if (!s && failure_) failure_ = std::move(s);
    changed_.notify_all();
  }
  queue_.clear();
}

}  // namespace celfx::runner
