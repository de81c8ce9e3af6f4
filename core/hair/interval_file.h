// SPDX-License-Identifier: Apache-2.0
#pragma once
// Interval simulations on disk (HairInbetween's simulationCache): so that
// the tasks of a farm job, or later runs, share one simulation of a key
// interval instead of each running it again.
//
// Format (version 1), native byte order (little-endian on every platform
// celfx builds for):
//   "celfxHSM" | u32 version | u32 entries
//   per entry: u32 key bytes, the key (interval_cache_key: every input and
//     parameter of the simulation) | u32 poses F, u32 joints J, F*J*2 f64 |
//     u32 angle vectors, each u32 n + n f64 | u32 n + n f64 arrival |
//     f64 final_angle_error, f64 final_position_error
//   u64 FNV-1a of everything before it.
// Every count is bounded (kMax*) and checked against the bytes left before
// anything is allocated, so a corrupt or hostile file costs at most a small
// multiple of its own size (the fuzz-style tests mutate a file and fix its
// checksum, to reach these checks). Doubles are stored bit for bit: a result read back is the one
// written, exactly.
//
// A file is a cache, never an authority: its entries are used only where
// their key equals the key of the simulation wanted (exact bytes), so a
// stale file (other keys, other parameters) is never used; a file that
// does not decode (truncated, corrupt, another version) is an error the
// caller reports as a warning before simulating again (HairInbetween does
// so and rewrites it).

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "core/hair/interval.h"
#include "core/status.h"

namespace celfx::hair {

inline constexpr std::uint32_t kIntervalFileVersion = 1;
inline constexpr std::uint32_t kMaxIntervalFileEntries = 4096;  ///< locks per interval
inline constexpr std::uint32_t kMaxIntervalKeyBytes = 1u << 22;
inline constexpr std::uint32_t kMaxIntervalPoses = 1u << 20;
inline constexpr std::uint32_t kMaxIntervalJoints = 1u << 12;

struct StoredInterval {
  std::string key;  ///< interval_cache_key(keys, params) of the simulation
  std::shared_ptr<const IntervalResult> result;
};

/// The file's bytes for `entries` (each result non-null).
std::string encode_interval_file(const std::vector<StoredInterval>& entries);
/// Decodes `bytes`; fails (BadInput) saying what is wrong, `out` then empty.
Status decode_interval_file(std::vector<StoredInterval>& out, std::string_view bytes);

/// Writes `entries` to `path` through a temporary file beside it and a
/// rename: a reader (another farm task) sees the old file or the new one,
/// never half of one. Fails naming the path.
Status write_interval_file(const std::string& path, const std::vector<StoredInterval>& entries);
/// Reads `path`: ok with `found` false when there is no such file; BadInput
/// naming the path when it cannot be read or decoded.
Status read_interval_file(std::vector<StoredInterval>& out, bool& found, const std::string& path);

}  // namespace celfx::hair
