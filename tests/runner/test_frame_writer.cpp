// SPDX-License-Identifier: Apache-2.0
// FrameWriter: frames are written in the order given, off the caller's
// thread, and the first failure stops the run with every earlier frame whole.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>
#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

#include "ofx_support/runner/frame_writer.h"

namespace celfx::runner {
namespace {

struct Log {
  std::mutex mutex;
  std::vector<int> written;
  std::vector<std::thread::id> threads;
};

FrameWriter::Write writes(Log& log, int frame, bool fails = false) {
  return [&log, frame, fails]() -> Status {
    // Slow enough that the caller gets ahead of the writer.
    std::this_thread::sleep_for(std::chrono::milliseconds(frame % 3 == 0 ? 5 : 1));
    std::lock_guard<std::mutex> lock(log.mutex);
    log.threads.push_back(std::this_thread::get_id());
    if (fails) return Status::error("frame " + std::to_string(frame) + ": disk full");
    log.written.push_back(frame);
    return Status::ok();
  };
}

class FrameWriterModes : public ::testing::TestWithParam<bool> {};

TEST_P(FrameWriterModes, WritesInOrder) {
  Log log;
  {
    FrameWriter w(GetParam());
    for (int f = 1; f <= 20; ++f) ASSERT_TRUE(w.submit(f, writes(log, f))) << f;
    ASSERT_TRUE(w.finish());
  }
  std::vector<int> all;
  for (int f = 1; f <= 20; ++f) all.push_back(f);
  EXPECT_EQ(log.written, all);
  for (std::thread::id t : log.threads)
    EXPECT_EQ(t == std::this_thread::get_id(), !GetParam()) << "overlap writes on a thread of its own, else in submit";
}

TEST_P(FrameWriterModes, FirstFailureStopsTheRunAndNamesTheFrame) {
  Log log;
  FrameWriter w(GetParam());
  Status last;
  int submitted = 0;
  for (int f = 1; f <= 50 && last; ++f, ++submitted) last = w.submit(f, writes(log, f, f == 5));
  const Status end = w.finish();
  ASSERT_FALSE(end);
  EXPECT_NE(end.message().find("frame 5: disk full"), std::string::npos) << end.message();
  // Every frame before the failure is written; none after it.
  EXPECT_EQ(log.written, (std::vector<int>{1, 2, 3, 4}));
  // The caller learns of it within the frames that can wait (one) plus the
  // one being written.
  EXPECT_LE(submitted, 5 + 2);
}

TEST(FrameWriter, DestructionWaitsForEveryFrameGiven) {
  Log log;
  {
    FrameWriter w(true, 4);
    for (int f = 1; f <= 6; ++f) ASSERT_TRUE(w.submit(f, writes(log, f)));
  }  // a caller stopping on an error of its own: no finish()
  EXPECT_EQ(log.written, (std::vector<int>{1, 2, 3, 4, 5, 6}));
}

TEST(FrameWriter, AThrowingWriteIsAFailureNotACrash) {
  FrameWriter w(true);
  ASSERT_TRUE(w.submit(7, []() -> Status { throw std::runtime_error("bad_alloc-like"); }));
  const Status s = w.finish();
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("frame 7"), std::string::npos) << s.message();
}

INSTANTIATE_TEST_SUITE_P(Overlap, FrameWriterModes, ::testing::Bool(),
                         [](const auto& p) { return p.param ? "Overlapped" : "InSubmit"; });

}  // namespace
}  // namespace celfx::runner
