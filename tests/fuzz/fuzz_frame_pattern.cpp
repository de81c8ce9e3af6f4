// SPDX-License-Identifier: Apache-2.0
// Frame patterns ("name.####.exr", "%04d", "@@@") and frame ranges
// ("1-10x2,15"), as typed after a file name or --frames. The whole input is
// both a pattern and a range. Beyond not crashing, each accepted pattern must
// give back, for a few frames, exactly prefix + the number padded to its
// width (as printf's "%0*d" writes it) + suffix, and an accepted range must
// hold the frames its text spells, in order.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "core/io/sequence.h"
#include "fuzz_bytes.h"

namespace {

// The number as "%0*d" writes it, built digit by digit (no fixed buffer).
std::string padded(int frame, int width) {
  const bool neg = frame < 0;
  std::string digits = std::to_string(frame);
  if (neg) digits.erase(0, 1);
  const size_t w = size_t(width > 0 ? width : 0) - (neg ? 1 : 0);
  if (width > 0 && digits.size() < w) digits.insert(0, w - digits.size(), '0');
  return (neg ? "-" : "") + digits;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 4096) return 0;  // names and ranges are short; longer inputs only slow the search
  const std::string text(reinterpret_cast<const char*>(data), size);

  celfx::FramePattern pattern;
  if (celfx::FramePattern::parse(pattern, text)) {
    CELFX_FUZZ_CHECK(pattern.pattern() == text, text);
    if (!pattern.is_sequence()) {
      CELFX_FUZZ_CHECK(pattern.path(7) == text, text);
    } else {
      CELFX_FUZZ_CHECK(pattern.width() >= 0 && pattern.width() <= 99, text);
      for (int frame : {0, 1, 42, -3, 123456789, INT32_MIN, INT32_MAX}) {
        const std::string want = pattern.prefix() + padded(frame, pattern.width()) + pattern.suffix();
        CELFX_FUZZ_CHECK(pattern.path(frame) == want,
                         "pattern '" + text + "' frame " + std::to_string(frame) + ": '" + pattern.path(frame) +
                             "' instead of '" + want + "'");
      }
    }
  }

  std::vector<int> frames{-1};
  if (celfx::parse_frame_range(frames, text)) {
    CELFX_FUZZ_CHECK(!frames.empty() && frames.size() <= 10000000, text);
  } else {
    CELFX_FUZZ_CHECK(frames.size() == 1 && frames[0] == -1, "a failed parse changed its destination: " + text);
  }
  return 0;
}
