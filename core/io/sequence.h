// SPDX-License-Identifier: Apache-2.0
#pragma once
// Image sequences: frame-number patterns in file names, and frame ranges.
//
// A pattern holds at most one frame-number token:
//   name.####.exr   a run of N '#' (or '@', or a mix) = frame zero-padded to
//   name.@@@@.exr   N digits ("#" alone: width 1, i.e. no padding)
//   name.%04d.exr   printf style: %d, %Nd, %0Nd (width N, zero padded)
// Anything else is a plain filename (not a sequence); a '%' not followed by
// a conversion is literal ("100%.png"). Numbers are formatted
// as printf's "%0*d" does: a longer number is not cut ("####" and 12345 give
// "12345") and a negative one keeps its sign inside the width (-1 -> "-001").
// Failure messages name the pattern or range text given.

#include <string>
#include <vector>

#include "core/status.h"

namespace celfx {

class FramePattern {
 public:
  FramePattern() = default;

  /// Parses `text` into `dst`. A name without a token is a valid, non-sequence
  /// pattern. Fails (BadParam) on two or more tokens, a '%' conversion
  /// other than %d / %Nd / %0Nd (such as "%s" or "%x"), or a width over 99
  /// (%100d, or a run of more than 99 '#'/'@').
  static Status parse(FramePattern& dst, const std::string& text);

  bool is_sequence() const { return width_ >= 0; }
  /// The path of `frame`; the pattern itself when it is not a sequence.
  std::string path(int frame) const;
  /// Frames whose files exist in the pattern's directory, ascending; only
  /// names path(frame) would produce count. Empty when the directory cannot
  /// be read or the pattern is not a sequence.
  std::vector<int> frames_on_disk() const;

  const std::string& pattern() const { return pattern_; }
  const std::string& prefix() const { return prefix_; }  ///< text before the token
  const std::string& suffix() const { return suffix_; }  ///< text after the token
  int width() const { return width_; }                   ///< digits of padding; -1: not a sequence

 private:
  std::string pattern_, prefix_, suffix_;
  int width_ = -1;
};

/// Expands a frame range into `dst`: "5", "1-10", "1-10x2" (every 2nd frame
/// from 1: 1 3 5 7 9), or a comma-separated list of those ("1-5,8,10-20x5");
/// frames may be negative ("-5--1"). Frames come out in the order written.
/// Fails (BadParam) on empty or malformed text, a step below 1, or an end
/// before the start.
Status parse_frame_range(std::vector<int>& dst, const std::string& text);

/// `pattern` with its frame token ("####" or "@@@@": zero-padded to the
/// run's length; "%d", "%04d") replaced by `frame`: the path of one frame of
/// a file the node writes (contourExport, simulationCache). Fails
/// (BadParam, naming `what`) on no token, or a pattern FramePattern::parse
/// refuses (more than one token, %s, ...).
Status frame_path(std::string& out, const std::string& pattern, long frame, const std::string& what);

}  // namespace celfx
