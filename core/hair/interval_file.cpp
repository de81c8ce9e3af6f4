// SPDX-License-Identifier: Apache-2.0
#include "core/hair/interval_file.h"

#include "core/hair/byte_writer.h"
#include "core/image/hash.h"
#include "core/io/temp_file.h"

#include <cerrno>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

namespace celfx::hair {

namespace {

constexpr char kMagic[8] = {'c', 'e', 'l', 'f', 'x', 'H', 'S', 'M'};

// Reads from the bytes, every count checked against its bound and against
// the bytes left before the caller allocates for it.
class Reader {
 public:
  explicit Reader(std::string_view s) : s_(s) {}
  size_t left() const { return s_.size() - at_; }
  template <typename T>
  bool get(T& v) {
    if (left() < sizeof(T)) return false;
    std::memcpy(&v, s_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return true;
  }
  /// A count <= `max` whose `item_bytes`-sized items fit in what is left.
  bool count(std::uint32_t& n, std::uint32_t max, size_t item_bytes) {
    return get(n) && n <= max && size_t(n) * item_bytes <= left();
  }
  bool bytes(std::string& out, size_t n) {
    if (left() < n) return false;
    out.assign(s_.data() + at_, n);
    at_ += n;
    return true;
  }

 private:
  std::string_view s_;
  size_t at_ = 0;
};

}  // namespace

std::string encode_interval_file(const std::vector<StoredInterval>& entries) {
  ByteWriter w;
  w.bytes(std::string_view(kMagic, sizeof kMagic));
  w.put(kIntervalFileVersion);
  w.u32(entries.size());
  for (const StoredInterval& e : entries) {
    const IntervalResult& r = *e.result;
    w.u32(e.key.size());
    w.bytes(e.key);
    const size_t joints = r.joints.empty() ? 0 : r.joints[0].size();
    w.u32(r.joints.size());
    w.u32(joints);
    for (const auto& pose : r.joints)
      for (size_t j = 0; j < joints; ++j) w.put(pose[j].x()), w.put(pose[j].y());
    w.u32(r.angles.size());
    for (const Eigen::VectorXd& a : r.angles) {
      w.u32(size_t(a.size()));
      for (Eigen::Index i = 0; i < a.size(); ++i) w.put(a[i]);
    }
    w.u32(r.arrival.size());
    for (double v : r.arrival) w.put(v);
    w.put(r.final_angle_error);
    w.put(r.final_position_error);
  }
  w.put(fnv1a(w.str()));
  return std::move(w.str());
}

Status decode_interval_file(std::vector<StoredInterval>& out, std::string_view bytes) {
  out.clear();
  auto bad = [&out](const std::string& what) {
    out.clear();
    return Status::bad_input("not a simulation cache of this version (" + what + ")");
  };
  if (bytes.size() < sizeof kMagic + 8 + 8 || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0)
    return bad("no celfxHSM header");
  std::uint64_t sum;
  std::memcpy(&sum, bytes.data() + bytes.size() - 8, 8);
  const std::string_view body = bytes.substr(0, bytes.size() - 8);
  Reader r(body.substr(sizeof kMagic));
  std::uint32_t version = 0, n = 0;
  if (!r.get(version) || version != kIntervalFileVersion)
    return bad("version " + std::to_string(version) + ", this celfx reads " + std::to_string(kIntervalFileVersion));
  // The checksum after the version: a file of another version says so.
  if (fnv1a(body) != sum) return bad("checksum mismatch: truncated or corrupt");
  if (!r.count(n, kMaxIntervalFileEntries, 4 + 4 + 4 + 4 + 4 + 16)) return bad("entry count");
  for (std::uint32_t e = 0; e < n; ++e) {
    StoredInterval s;
    auto res = std::make_shared<IntervalResult>();
    std::uint32_t key_len = 0, poses = 0, joints = 0, na = 0, narr = 0;
    if (!r.count(key_len, kMaxIntervalKeyBytes, 1) || !r.bytes(s.key, key_len)) return bad("entry key");
    if (!r.count(poses, kMaxIntervalPoses, 0) || !r.count(joints, kMaxIntervalJoints, 0) ||
        size_t(poses) * joints * 16 > r.left() || (joints == 0 && poses != 0))  // empty poses would cost memory for no bytes
      return bad("pose sizes");
    res->joints.assign(poses, std::vector<Vec2>(joints));
    for (auto& pose : res->joints)
      for (Vec2& p : pose)
        if (!r.get(p.x()) || !r.get(p.y())) return bad("poses");
    if (!r.count(na, kMaxIntervalPoses, 4)) return bad("angle count");
    res->angles.resize(na);
    for (Eigen::VectorXd& a : res->angles) {
      std::uint32_t len = 0;
      if (!r.count(len, kMaxIntervalJoints, 8)) return bad("angle vector");
      a.resize(len);
      for (std::uint32_t i = 0; i < len; ++i) r.get(a[i]);
    }
    if (!r.count(narr, kMaxIntervalJoints, 8)) return bad("arrival count");
    res->arrival.resize(narr);
    for (double& v : res->arrival) r.get(v);
    if (!r.get(res->final_angle_error) || !r.get(res->final_position_error)) return bad("errors");
    s.result = std::move(res);
    out.push_back(std::move(s));
  }
  if (r.left() != 0) return bad(std::to_string(r.left()) + " bytes after the last entry");
  return Status::ok();
}

Status write_interval_file(const std::string& path, const std::vector<StoredInterval>& entries) {
  // Farm tasks (processes) and threads never share a temporary file;
  // the rename replaces the file whole.
  return write_file_atomically(path, encode_interval_file(entries));
}

Status read_interval_file(std::vector<StoredInterval>& out, bool& found, const std::string& path) {
  out.clear();
  found = false;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (errno == ENOENT) return Status::ok();
    return Status::bad_input("cannot read '" + path + "': " + std::strerror(errno));
  }
  found = true;
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return Status::bad_input("cannot read '" + path + "'");
  const std::string bytes = ss.str();
  if (Status s = decode_interval_file(out, bytes); !s) return Status::bad_input("'" + path + "': " + s.message());
  return Status::ok();
}

}  // namespace celfx::hair
