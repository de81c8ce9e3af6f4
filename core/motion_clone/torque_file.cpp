// SPDX-License-Identifier: Apache-2.0
#include "core/motion_clone/torque_file.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/io/temp_file.h"
#include "core/motion_clone/json_reader.h"

namespace celfx::motion_clone {

namespace {

void put_number(std::string& o, double v) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  o.append(buf, r.ptr);
}

void put_array(std::string& o, const double* v, int n) {
  o += '[';
  for (int i = 0; i < n; ++i) {
    if (i) o += ", ";
    put_number(o, v[i]);
  }
  o += ']';
}

// Decoding: each check names the file and the field.
class Checker {
 public:
  Checker(const std::string& name) : name_(name) {}
  Status error(const std::string& field, const std::string& what) const {
    return Status::bad_input(name_ + ": " + (field.empty() ? "" : field + ": ") + what);
  }
  Status number(double& out, const JsonValue& v, const std::string& field) const {
    if (v.type != JsonValue::Type::Number)
      return error(field, std::string("a number expected, found ") + json_type_name(v.type));
    out = v.number;
    return Status::ok();
  }
  Status positive(double& out, const JsonValue& v, const std::string& field) const {
    if (Status s = number(out, v, field); !s) return s;
    if (!(out > 0)) return error(field, "must be > 0");
    return Status::ok();
  }
  Status numbers(std::vector<double>& out, const JsonValue& v, const std::string& field, int expect) const {
    out.clear();
    if (v.type != JsonValue::Type::Array)
      return error(field, std::string("an array expected, found ") + json_type_name(v.type));
    if (v.array.size() > size_t(kMaxTrackJoints))
      return error(field, "more than " + std::to_string(kMaxTrackJoints) + " joints");
    if (expect >= 0 && v.array.size() != size_t(expect))
      return error(field, std::to_string(v.array.size()) + " values, " + std::to_string(expect) + " expected (one per joint)");
    for (size_t i = 0; i < v.array.size(); ++i) {
      double x = 0;
      if (Status s = number(x, v.array[i], field + "[" + std::to_string(i) + "]"); !s) return s;
      out.push_back(x);
    }
    return Status::ok();
  }

 private:
  std::string name_;
};

}  // namespace

std::string encode_torque_track(const TorqueTrack& t) {
  const int n = t.joints();
  std::string o = "{\n  \"format\": \"";
  o += kTorqueFileFormat;
  o += "\",\n  \"version\": " + std::to_string(kTorqueFileVersion) + ",\n  \"fps\": ";
  put_number(o, t.fps);
  o += ",\n  \"reference_length\": ";
  put_number(o, t.reference_length);
  o += ",\n  \"radius\": ";
  put_number(o, t.radius);
  o += ",\n  \"density\": ";
  put_number(o, t.density);
  o += ",\n  \"fraction\": ";
  put_array(o, t.fraction.data(), n);
  o += ",\n  \"inertia\": ";
  put_array(o, t.inertia.data(), n);
  o += ",\n  \"rest_angle\": ";
  put_array(o, t.rest_angle.data(), n);
  o += ",\n  \"control_joints\": [";
  for (size_t i = 0; i < t.control_joints.size(); ++i) o += (i ? ", " : "") + std::to_string(t.control_joints[i]);
  o += "],\n  \"torque\": [";
  for (int f = 0; f < t.frames(); ++f) {
    o += f ? ",\n    " : "\n    ";
    put_array(o, t.torque[size_t(f)].data(), int(t.torque[size_t(f)].size()));
  }
  o += "\n  ]\n}\n";
  return o;
}

Status decode_torque_track(TorqueTrack& out, std::string_view text, const std::string& name) {
  out = TorqueTrack{};
  const Checker c(name);
  JsonValue doc;
  if (Status s = parse_json(doc, text); !s) return c.error("", "not valid JSON: " + s.message());
  if (doc.type != JsonValue::Type::Object)
    return c.error("", std::string("a JSON object expected, found ") + json_type_name(doc.type));
  static const char* const kFields[] = {"format", "version", "fps", "reference_length", "radius", "density",
                                        "fraction", "inertia", "rest_angle", "control_joints", "torque"};
  for (const auto& kv : doc.object) {
    bool known = false;
    for (const char* f : kFields) known = known || kv.first == f;
    if (!known) return c.error("\"" + kv.first + "\"", "unknown field");
  }
  for (const char* f : kFields)
    if (!doc.find(f)) return c.error("\"" + std::string(f) + "\"", "missing");
  auto field = [&](const char* f) -> const JsonValue& { return *doc.find(f); };

  const JsonValue& format = field("format");
  if (format.type != JsonValue::Type::String || format.string != kTorqueFileFormat)
    return c.error("\"format\"", std::string("must be the string \"") + kTorqueFileFormat + "\"");
  double version = 0;
  if (Status s = c.number(version, field("version"), "\"version\""); !s) return s;
  if (version != kTorqueFileVersion)
    return c.error("\"version\"", "unsupported version (this build reads " + std::to_string(kTorqueFileVersion) + ")");
  TorqueTrack t;
  if (Status s = c.positive(t.fps, field("fps"), "\"fps\""); !s) return s;
  if (Status s = c.positive(t.reference_length, field("reference_length"), "\"reference_length\""); !s) return s;
  if (Status s = c.positive(t.radius, field("radius"), "\"radius\""); !s) return s;
  if (Status s = c.positive(t.density, field("density"), "\"density\""); !s) return s;
  if (Status s = c.numbers(t.fraction, field("fraction"), "\"fraction\"", -1); !s) return s;
  const int n = t.joints();
  if (n < 1) return c.error("\"fraction\"", "the lock needs at least one joint");
  if (t.fraction[0] != 0) return c.error("\"fraction\"[0]", "must be 0 (the root)");
  for (int j = 1; j < n; ++j)
    if (!(t.fraction[size_t(j)] > t.fraction[size_t(j) - 1]) || !(t.fraction[size_t(j)] < 1))
      return c.error("\"fraction\"[" + std::to_string(j) + "]", "fractions must increase strictly and stay below 1");
  if (Status s = c.numbers(t.inertia, field("inertia"), "\"inertia\"", n); !s) return s;
  for (int j = 0; j < n; ++j)
    if (!(t.inertia[size_t(j)] > 0)) return c.error("\"inertia\"[" + std::to_string(j) + "]", "must be > 0");
  if (Status s = c.numbers(t.rest_angle, field("rest_angle"), "\"rest_angle\"", n); !s) return s;

  const JsonValue& cj = field("control_joints");
  if (cj.type != JsonValue::Type::Array)
    return c.error("\"control_joints\"", std::string("an array expected, found ") + json_type_name(cj.type));
  for (size_t i = 0; i < cj.array.size(); ++i) {
    const std::string f = "\"control_joints\"[" + std::to_string(i) + "]";
    double v = 0;
    if (Status s = c.number(v, cj.array[i], f); !s) return s;
    if (v != std::floor(v) || v < 0 || v >= n) return c.error(f, "a joint index in 0-" + std::to_string(n - 1) + " expected");
    if (!t.control_joints.empty() && int(v) <= t.control_joints.back()) return c.error(f, "joints must increase");
    t.control_joints.push_back(int(v));
  }
  if (!t.control_joints.empty() && (t.control_joints.front() != 0 || t.control_joints.back() != n - 1 ||
                                    t.control_joints.size() < 2))
    return c.error("\"control_joints\"", "must hold the root (0) and the tip (" + std::to_string(n - 1) + ")");

  const JsonValue& tq = field("torque");
  if (tq.type != JsonValue::Type::Array)
    return c.error("\"torque\"", std::string("an array expected, found ") + json_type_name(tq.type));
  if (tq.array.size() < size_t(kMinReferenceFrames))
    return c.error("\"torque\"", std::to_string(tq.array.size()) + " frames; at least " +
                                     std::to_string(kMinReferenceFrames) + " are needed");
  if (tq.array.size() > size_t(kMaxTrackFrames))
    return c.error("\"torque\"", "more than " + std::to_string(kMaxTrackFrames) + " frames");
  std::vector<double> row;
  for (size_t f = 0; f < tq.array.size(); ++f) {
    if (Status s = c.numbers(row, tq.array[f], "\"torque\"[" + std::to_string(f) + "]", n); !s) return s;
    t.torque.push_back(Eigen::Map<const Eigen::VectorXd>(row.data(), n));
  }
  out = std::move(t);
  return Status::ok();
}

Status write_torque_file(const std::string& path, const TorqueTrack& track) {
  // Only a track the reader takes back: finite numbers (JSON has no NaN),
  // one torque per joint.
  auto finite = [](const std::vector<double>& v) {
    for (double x : v)
      if (!std::isfinite(x)) return false;
    return true;
  };
  if (!std::isfinite(track.fps) || !std::isfinite(track.reference_length) || !std::isfinite(track.radius) ||
      !std::isfinite(track.density) || !finite(track.fraction) || !finite(track.inertia) || !finite(track.rest_angle))
    return Status::bad_input(path + ": the track holds a number that is not finite; not written");
  for (int f = 0; f < track.frames(); ++f)
    if (track.torque[size_t(f)].size() != track.joints() || !track.torque[size_t(f)].allFinite())
      return Status::bad_input(path + ": torque frame " + std::to_string(f) +
                               " is not one finite torque per joint; not written");
  if (Status s = write_file_atomically(path, encode_torque_track(track)); !s)
    return Status::error(path + ": " + s.message(), s.code());
  return Status::ok();
}

Status read_torque_file(TorqueTrack& out, const std::string& path) {
  out = TorqueTrack{};
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::bad_input(path + ": cannot be opened");
  std::ostringstream ss;
  ss << f.rdbuf();
  if (f.bad()) return Status::bad_input(path + ": cannot be read");
  return decode_torque_track(out, ss.str(), path);
}

Status read_torque_files(std::vector<TorqueTrack>& tracks, std::vector<std::string>& names, const std::string& list) {
  tracks.clear();
  names.clear();
  std::string rest = list;
  while (!rest.empty()) {
    const size_t at = rest.find(';');
    std::string path = rest.substr(0, at);
    rest = at == std::string::npos ? std::string() : rest.substr(at + 1);
    path.erase(0, path.find_first_not_of(" \t"));
    path.erase(path.find_last_not_of(" \t") + 1);
    if (path.empty()) continue;
    TorqueTrack t;
    if (Status s = read_torque_file(t, path); !s) return s;
    tracks.push_back(std::move(t));
    names.push_back("torque track '" + path + "'");
  }
  if (tracks.empty()) return Status::bad_param("'" + list + "' names no file");
  return Status::ok();
}

std::string torque_file_path(const std::string& path, size_t n, size_t count) {
  if (count == 1) return path;
  const size_t slash = path.find_last_of('/'), dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash) || dot == slash + 1)
    return path + "." + std::to_string(n);
  return path.substr(0, dot) + "." + std::to_string(n) + path.substr(dot);
}

}  // namespace celfx::motion_clone
