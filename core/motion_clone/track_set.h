// SPDX-License-Identifier: Apache-2.0
#pragma once
// Clone motion's torque tracks as HairInbetween uses them: control points
// applied, with their identity (a hash of their file text) for the plan
// cache; read from loadTorques or written to saveTorques; and TrackKey,
// what a set measured on a Reference depends on (its in-memory cache's key).

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "core/algo/lru_cache.h"
#include "core/motion_clone/reference_locks.h"
#include "core/motion_clone/torque_track.h"

namespace celfx::motion_clone {

struct TrackSet {
  std::vector<TorqueTrack> tracks;
  std::uint64_t hash = 0;  ///< of the tracks' file text: their identity in the plan cache
};

/// `tracks` (track i named names[i] in errors) with `s`'s control points
/// applied (apply_control_settings), and their hash.
Status make_track_set(std::shared_ptr<const TrackSet>& out, std::vector<TorqueTrack> tracks,
                      const std::vector<std::string>& names, const CloneSettings& s);
/// loadTorques' tracks (read_torque_files of `list`) made a set; errors
/// start "loadTorques: " (BadParam for a bad list, else BadInput).
Status load_track_set(std::shared_ptr<const TrackSet>& out, const std::string& list, const CloneSettings& s);
/// saveTorques: track i to torque_file_path(save, i + 1, count), `log`
/// told each; errors (BadInput) start "saveTorques: ".
Status save_track_set(const TrackSet& set, const std::string& save, const std::function<void(const std::string&)>& log);

/// A measured set's inputs: compared field by field (a new member must be
/// added to operator==).
struct TrackKey {
  double first = 0, last = 0;  ///< the Reference's frames
  ReferenceParams reference;
  int control_count = 0;
  std::vector<int> control_joints;
  std::string save;                   ///< saveTorques (a set is written once)
  std::vector<std::uint64_t> frames;  ///< each frame's hash_pixels (0: no image); empty within a sequence
  bool operator==(const TrackKey& o) const;
};

/// Measured sets kept in memory: the 4 most recent by TrackKey, and within a
/// sequence (begin_sequence to end_sequence: the inputs do not change)
/// every one by its settings alone (a TrackKey without frames), so that a
/// sequence fetches and measures its Reference once. Thread-safe.
class TrackCache {
 public:
  void begin_sequence();  ///< forgets the last sequence's sets
  void end_sequence();    ///< the same
  bool in_sequence() const;
  /// Within a sequence, the set kept for `settings`; else null.
  std::shared_ptr<const TrackSet> for_sequence(const TrackKey& settings);
  /// The set kept for `key` (then kept for the sequence under `settings`
  /// too); null when none.
  std::shared_ptr<const TrackSet> find(const TrackKey& key, const TrackKey& settings);
  /// Keeps `set` for `key`, and within a sequence for `settings`.
  void insert(const TrackKey& key, const TrackKey& settings, const std::shared_ptr<const TrackSet>& set);

 private:
  void keep_for_sequence(const TrackKey& settings, const std::shared_ptr<const TrackSet>& set);
  mutable std::mutex mutex_;
  bool in_sequence_ = false;
  LruCache<TrackKey, std::shared_ptr<const TrackSet>> sequence_{std::numeric_limits<size_t>::max()};
  LruCache<TrackKey, std::shared_ptr<const TrackSet>> recent_{4};
};

/// A Reference as measure_track_set reads it, from its host.
struct ReferenceFrames {
  /// Frame t's image (null: none there); the pointer stays valid until
  /// measure_track_set returns.
  std::function<const ConstImageView*(double t)> frame;
  std::function<bool()> aborted = [] { return false; };
  std::function<void(const std::string&)> log = [](const std::string&) {};
  std::function<void(const std::string&)> warn = [](const std::string&) {};
};

/// The set measured on frames settings.first..settings.last of `ref`
/// (settings.frames empty), control points `s` applied, written to
/// settings.save when set, and kept in `cache`. Within a sequence the set
/// kept for the same settings is reused without reading a frame (the
/// inputs do not change between Begin and End Sequence Render); otherwise
/// every frame is read and a set measured on the same pixels is reused.
/// `out` is null when aborted. Fails (BadInput) on a Reference of more
/// than kMaxTrackFrames frames, or as measure_reference does.
Status measure_track_set(std::shared_ptr<const TrackSet>& out, TrackCache& cache, const TrackKey& settings,
                         const CloneSettings& s, const ReferenceFrames& ref);

}  // namespace celfx::motion_clone
