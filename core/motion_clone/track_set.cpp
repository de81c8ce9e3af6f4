// SPDX-License-Identifier: Apache-2.0
#include "core/motion_clone/track_set.h"

#include "core/algo/same_bits.h"
#include "core/image/hash.h"
#include "core/motion_clone/torque_file.h"

namespace celfx::motion_clone {

Status make_track_set(std::shared_ptr<const TrackSet>& out, std::vector<TorqueTrack> tracks,
                      const std::vector<std::string>& names, const CloneSettings& s) {
  auto set = std::make_shared<TrackSet>();
  for (size_t i = 0; i < tracks.size(); ++i) {
    if (Status st = apply_control_settings(tracks[i], s, names[i]); !st) return st;
    set->hash = fnv1a(encode_torque_track(tracks[i]), set->hash ^ i);
  }
  set->tracks = std::move(tracks);
  out = std::move(set);
  return Status::ok();
}

Status load_track_set(std::shared_ptr<const TrackSet>& out, const std::string& list, const CloneSettings& s) {
  std::vector<TorqueTrack> tracks;
  std::vector<std::string> names;
  if (Status st = read_torque_files(tracks, names, list); !st)
    return st.code() == StatusCode::BadParam ? Status::bad_param("loadTorques: " + st.message())
                                             : Status::bad_input("loadTorques: " + st.message());
  return make_track_set(out, std::move(tracks), names, s);
}

Status save_track_set(const TrackSet& set, const std::string& save, const std::function<void(const std::string&)>& log) {
  for (size_t i = 0; i < set.tracks.size(); ++i) {
    const std::string path = torque_file_path(save, i + 1, set.tracks.size());
    if (Status s = write_torque_file(path, set.tracks[i]); !s) return Status::bad_input("saveTorques: " + s.message());
    log("saveTorques: reference lock " + std::to_string(i + 1) + " written to '" + path + "'");
  }
  return Status::ok();
}

bool TrackKey::operator==(const TrackKey& o) const {
  return same_bits(first, o.first) && same_bits(last, o.last) && reference == o.reference &&
         control_count == o.control_count && control_joints == o.control_joints && save == o.save && frames == o.frames;
}

void TrackCache::begin_sequence() {
  std::lock_guard<std::mutex> lock(mutex_);
  in_sequence_ = true;
  sequence_.clear();
}

void TrackCache::end_sequence() {
  std::lock_guard<std::mutex> lock(mutex_);
  in_sequence_ = false;
  sequence_.clear();
}

bool TrackCache::in_sequence() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return in_sequence_;
}

std::shared_ptr<const TrackSet> TrackCache::for_sequence(const TrackKey& settings) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (!in_sequence_) return nullptr;
  return sequence_.find(settings).value_or(nullptr);
}

void TrackCache::keep_for_sequence(const TrackKey& settings, const std::shared_ptr<const TrackSet>& set) {
  std::lock_guard<std::mutex> lock(mutex_);
  if (in_sequence_) sequence_.insert(settings, set);
}

std::shared_ptr<const TrackSet> TrackCache::find(const TrackKey& key, const TrackKey& settings) {
  std::shared_ptr<const TrackSet> set = recent_.find(key).value_or(nullptr);
  if (set) keep_for_sequence(settings, set);
  return set;
}

void TrackCache::insert(const TrackKey& key, const TrackKey& settings, const std::shared_ptr<const TrackSet>& set) {
  recent_.insert(key, set);
  keep_for_sequence(settings, set);
}

}  // namespace celfx::motion_clone
