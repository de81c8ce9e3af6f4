// SPDX-License-Identifier: Apache-2.0
#pragma once
// The torque track file: a measured motion saved so that a library of
// motions can be built from existing shots (thesis §1.2, §5.1) and cloned
// later without the reference sequence. JSON, UTF-8, version 1:
//
//   {
//     "format": "celfx.torque_track",   // exactly this
//     "version": 1,                      // exactly 1
//     "fps": 24,                         // > 0, the reference's frame rate
//     "reference_length": 212.5,         // > 0, px, the reference lock on frame 0
//     "radius": 2, "density": 1,         // > 0, eq. 3-13's cylinder of the inertias
//     "fraction": [0, 0.14, ...],        // n >= 1 joint arc-length fractions:
//                                        //   0 first, strictly increasing, < 1
//     "inertia": [...],                  // n values > 0, I_j about joint j
//     "rest_angle": [...],               // n absolute link angles on frame 0, radians
//     "control_joints": [0, 3, 7],       // [] (every joint) or increasing joint
//                                        //   indices, 0 first and n - 1 last
//     "torque": [[...n], ...]            // F >= 3 frames of n torques H_j
//   }
//
// Every field is required and no other is allowed. Numbers are written by
// std::to_chars (the shortest text that reads back to the same double) and
// read by std::from_chars, so a track read back is the one written, bit for
// bit. Errors are BadInput and name the file and the field, e.g.
// "shot12.torque.json: \"torque\"[4][2]: a number expected, found string".
// Counts are bounded (kMaxTrackJoints, kMaxTrackFrames).

#include <string>
#include <string_view>
#include <vector>

#include "core/motion_clone/torque_track.h"
#include "core/status.h"

namespace celfx::motion_clone {

inline constexpr int kTorqueFileVersion = 1;
inline constexpr const char* kTorqueFileFormat = "celfx.torque_track";
inline constexpr int kMaxTrackJoints = 4096;
inline constexpr int kMaxTrackFrames = 1 << 20;

/// The file's text for `track`.
std::string encode_torque_track(const TorqueTrack& track);
/// Decodes `text`; `name` (the file's path) starts every error message.
/// `out` is empty after a failure.
Status decode_torque_track(TorqueTrack& out, std::string_view text, const std::string& name = "torque track");

/// Writes `track` to `path` (through a temporary file beside it and a
/// rename: a reader sees the old file or the new one). Fails, naming the
/// path, on a track with a non-finite number or a torque row of another
/// length (what the reader would refuse) and when it cannot write.
Status write_torque_file(const std::string& path, const TorqueTrack& track);
/// Reads and decodes `path`.
Status read_torque_file(TorqueTrack& out, const std::string& path);

/// Reads every file of `list` ("a.json; b.json": ';'-separated, blanks
/// trimmed), in order; `names` gets "torque track 'a.json'" for each.
/// Fails (BadParam) when it names no file, and with read_torque_file's
/// error otherwise.
Status read_torque_files(std::vector<TorqueTrack>& tracks, std::vector<std::string>& names, const std::string& list);

/// Where track `n` (1-based) of `count` is saved: `path` itself for one
/// track, else "motion.json" -> "motion.2.json" (".2" appended without an
/// extension).
std::string torque_file_path(const std::string& path, size_t n, size_t count);

}  // namespace celfx::motion_clone
