// SPDX-License-Identifier: Apache-2.0
// The torque track file: a measured track round-trips bit for bit through
// the text and through a file; a corrupt file fails with a message naming
// the file and the field.
#include <gtest/gtest.h>

#include <fstream>

#include "core/motion_clone/json_reader.h"
#include "core/motion_clone/motion_clone.h"
#include "reference_sim.h"

using namespace celfx;
using namespace celfx::motion_clone;

namespace {
TorqueTrack measured_track() {
  const test::SimulatedReference r = test::simulate_reference(6, 11.3, 20, 250);
  TorqueTrack t;
  EXPECT_TRUE(measure_torques(t, test::measure(r), r.fps, 1.7, 0.9));
  std::vector<int> c;
  EXPECT_TRUE(control_joints_explicit(c, t.joints(), {2}));
  EXPECT_TRUE(apply_control_points(t, c));
  return t;
}

void expect_same(const TorqueTrack& a, const TorqueTrack& b) {
  EXPECT_EQ(a.fps, b.fps);
  EXPECT_EQ(a.reference_length, b.reference_length);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.density, b.density);
  EXPECT_EQ(a.fraction, b.fraction);
  EXPECT_EQ(a.inertia, b.inertia);
  EXPECT_EQ(a.rest_angle, b.rest_angle);
  EXPECT_EQ(a.control_joints, b.control_joints);
  ASSERT_EQ(a.frames(), b.frames());
  for (int f = 0; f < a.frames(); ++f)
    for (int j = 0; j < a.joints(); ++j) EXPECT_EQ(a.torque[size_t(f)](j), b.torque[size_t(f)](j)) << f << " " << j;
}

// Replaces the first occurrence of `from` in the encoded track.
std::string edited(const std::string& text, const std::string& from, const std::string& to) {
  std::string s = text;
  const size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}
// Replaces the first item of the array that starts right after `prefix`.
std::string first_item(const std::string& text, const std::string& prefix, const std::string& to) {
  std::string s = text;
  const size_t at = s.find(prefix);
  EXPECT_NE(at, std::string::npos) << prefix;
  if (at == std::string::npos) return s;
  const size_t b = at + prefix.size(), e = s.find(',', b);
  s.replace(b, e - b, to);
  return s;
}
}  // namespace

TEST(TorqueFile, RoundTripIsExact) {
  const TorqueTrack t = measured_track();
  const std::string text = encode_torque_track(t);
  TorqueTrack back;
  ASSERT_TRUE(decode_torque_track(back, text, "mem"));
  expect_same(t, back);
  EXPECT_EQ(encode_torque_track(back), text);
  // Awkward doubles: subnormal, huge, negative zero, 0.1.
  TorqueTrack odd = t;
  odd.torque[1](0) = 4.9406564584124654e-324;
  odd.torque[1](1) = -1.7976931348623157e308;
  odd.torque[1](2) = -0.0;
  odd.torque[1](3) = 0.1;
  ASSERT_TRUE(decode_torque_track(back, encode_torque_track(odd), "mem"));
  expect_same(odd, back);
  EXPECT_TRUE(std::signbit(back.torque[1](2)));

  const std::string path = std::string(CELFX_TEST_OUT) + "/motion_clone_track.json";
  ASSERT_TRUE(write_torque_file(path, t));
  ASSERT_TRUE(read_torque_file(back, path));
  expect_same(t, back);
  // And it still drives the same motion.
  ClonedMotion a, b;
  const CloneTarget target{std::vector<double>(6, 11.3), Eigen::Map<const Eigen::VectorXd>(t.rest_angle.data(), 6)};
  ASSERT_TRUE(clone_motion(a, t, target));
  ASSERT_TRUE(clone_motion(b, back, target));
  EXPECT_EQ(test::max_angle_error(a.angles, b.angles), 0.0);
}

TEST(TorqueFile, MissingFileNamesThePath) {
  TorqueTrack t;
  const std::string path = std::string(CELFX_TEST_OUT) + "/no_such_track.json";
  const Status s = read_torque_file(t, path);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
}

// Each corruption fails, its message naming the file and what is wrong.
TEST(TorqueFile, CorruptFilesNameFileAndField) {
  const std::string text = encode_torque_track(measured_track());
  struct Case {
    std::string text, expect;
  };
  const std::vector<Case> cases = {
      {text.substr(0, text.size() / 2), "not valid JSON: line"},
      {"", "not valid JSON: line 1, column 1"},
      {"[1, 2]", "a JSON object expected, found array"},
      {edited(text, "celfx.torque_track", "celfx.other"), "\"format\": must be the string"},
      {edited(text, "\"version\": 1", "\"version\": 2"), "\"version\": unsupported version"},
      {edited(text, "\"version\": 1", "\"version\": \"1\""), "\"version\": a number expected, found string"},
      {edited(text, "\"fps\": 24", "\"fps\": -24"), "\"fps\": must be > 0"},
      {edited(text, "\"inertia\"", "\"inertias\""), "\"inertias\": unknown field"},
      {edited(text, "\"fps\": 24,", ""), "\"fps\": missing"},
      {edited(text, "\"fraction\": [0,", "\"fraction\": [0.5,"), "\"fraction\"[0]: must be 0"},
      {edited(text, "\"fraction\": [0, ", "\"fraction\": [0, 0.99, "), "\"fraction\"[2]: fractions must increase"},
      {edited(text, "\"inertia\": [", "\"inertia\": [-1, "), "\"inertia\": 7 values, 6 expected"},
      {first_item(text, "\"inertia\": [", "null"), "\"inertia\"[0]: a number expected, found null"},
      {first_item(text, "\"rest_angle\": [", "-0x1p3"), "not valid JSON: line"},
      {first_item(text, "\"torque\": [\n    [", "\"x\""), "\"torque\"[0][0]: a number expected, found string"},
      {first_item(text, "\"torque\": [\n    [", "[1]"), "\"torque\"[0][0]: a number expected, found array"},
      {first_item(text, "\"inertia\": [", "0"), "\"inertia\"[0]: must be > 0"},
      {edited(text, "\"control_joints\": [0, 2, 5]", "\"control_joints\": [0, 2]"),
       "\"control_joints\": must hold the root (0) and the tip (5)"},
      {edited(text, "\"control_joints\": [0, 2, 5]", "\"control_joints\": [0, 2.5, 5]"),
       "\"control_joints\"[1]: a joint index in 0-5 expected"},
      {edited(text, "\"control_joints\": [0, 2, 5]", "\"control_joints\": [0, 7]"),
       "\"control_joints\"[1]: a joint index in 0-5 expected"},
      {edited(text, "\"torque\": [\n    [", "\"torque\": [\n    [\"x\", "), "\"torque\"[0]: 7 values, 6 expected"},
      {edited(text, "\"torque\": [\n    [", "\"torque\": [\n    [NaN, "), "not valid JSON: line"},
      {edited(text, "\"torque\": [\n    [", "\"torque\": [\n    [1e999, "), "out of range"},
      {edited(text, "\"version\": 1,", "\"version\": 1, \"version\": 1,"), "duplicate key \"version\""},
      {text + "x", "unexpected text after the JSON value"},
      {edited(text, "\n}\n", ",\n}\n"), "an object key (a string) expected"},
  };
  for (const Case& c : cases) {
    TorqueTrack t;
    const Status s = decode_torque_track(t, c.text, "shot12.torque.json");
    ASSERT_FALSE(s) << c.expect;
    EXPECT_EQ(s.code(), StatusCode::BadInput);
    EXPECT_EQ(s.message().rfind("shot12.torque.json: ", 0), 0u) << s.message();
    EXPECT_NE(s.message().find(c.expect), std::string::npos) << "expected \"" << c.expect << "\" in: " << s.message();
    EXPECT_EQ(t.frames(), 0);
  }
}

// Too few frames and a wrong row length in "torque".
TEST(TorqueFile, FrameCountsChecked) {
  TorqueTrack t = measured_track();
  t.torque.resize(2);
  TorqueTrack back;
  Status s = decode_torque_track(back, encode_torque_track(t), "f.json");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("\"torque\": 2 frames; at least 3"), std::string::npos) << s.message();
  t = measured_track();
  t.torque[3] = Eigen::VectorXd::Zero(5);
  s = decode_torque_track(back, encode_torque_track(t), "f.json");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("\"torque\"[3]: 5 values, 6 expected"), std::string::npos) << s.message();
}

// A hostile file: deep nesting is refused, not a stack overflow.
TEST(TorqueFile, DeepNestingRefused) {
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  JsonValue v;
  const Status s = parse_json(v, deep);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("nesting deeper than"), std::string::npos) << s.message();
  TorqueTrack t;
  EXPECT_FALSE(decode_torque_track(t, "{\"a\":" + deep + "}", "deep.json"));
  // Strings: escapes and \u pairs decode.
  ASSERT_TRUE(parse_json(v, "{\"k\": \"a\\n\\u00e9\\ud83d\\ude00\"}"));
  EXPECT_EQ(v.find("k")->string, "a\n\xc3\xa9\xf0\x9f\x98\x80");
  EXPECT_FALSE(parse_json(v, "{\"k\": \"\\ud83d\"}"));
}

// The writer refuses what the reader would: a NaN torque, a short row.
TEST(TorqueFile, WriterRefusesUnreadableTracks) {
  const std::string path = std::string(CELFX_TEST_OUT) + "/motion_clone_bad.json";
  TorqueTrack t = measured_track();
  t.torque[2](1) = std::nan("");
  Status s = write_torque_file(path, t);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("torque frame 2"), std::string::npos) << s.message();
  t = measured_track();
  t.torque[1].resize(3);
  EXPECT_FALSE(write_torque_file(path, t));
  std::ifstream f(path);
  EXPECT_FALSE(f.good());  // nothing left behind
}
