// SPDX-License-Identifier: Apache-2.0
#include "core/motion_clone/track_set.h"

#include <cmath>

#include "core/algo/same_bits.h"
#include "core/hair/locks.h"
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

Status measure_track_set(std::shared_ptr<const TrackSet>& out, TrackCache& cache, const TrackKey& settings,
                         const CloneSettings& s, const ReferenceFrames& ref) {
  using hair::frame_name;
  out.reset();
  if (!(settings.last - settings.first < double(kMaxTrackFrames)))
    return Status::bad_input("Reference: frames " + frame_name(settings.first) + "-" + frame_name(settings.last) +
                             " are too many to measure");
  if ((out = cache.for_sequence(settings))) return Status::ok();
  // Outside a sequence the Reference's pixels are its identity.
  std::vector<const ConstImageView*> views;
  TrackKey key = settings;
  for (double t = settings.first; t <= settings.last; t += 1.0) {
    if (ref.aborted()) return Status::ok();
    views.push_back(ref.frame(t));
    key.frames.push_back(views.back() ? hash_pixels(*views.back()) : std::uint64_t(0));
  }
  if ((out = cache.find(key, settings))) return Status::ok();
  std::vector<TorqueTrack> measured;
  std::vector<std::string> warnings;
  if (Status st = measure_reference(measured, warnings, views, settings.first, settings.reference); !st) return st;
  ref.log("Clone motion: Reference frames " + frame_name(settings.first) + "-" + frame_name(settings.last) +
          " measured" + (cache.in_sequence() ? " (kept for the sequence)" : ""));
  for (const std::string& w : warnings) ref.warn(w);
  std::vector<std::string> names;
  for (size_t i = 0; i < measured.size(); ++i) names.push_back("reference lock " + std::to_string(i + 1));
  std::shared_ptr<const TrackSet> set;
  if (Status st = make_track_set(set, std::move(measured), names, s); !st) return st;
  if (!settings.save.empty())
    if (Status st = save_track_set(*set, settings.save, ref.log); !st) return st;
  cache.insert(key, settings, set);
  out = std::move(set);
  return Status::ok();
}

}  // namespace celfx::motion_clone
