// SPDX-License-Identifier: Apache-2.0
#include "core/hair/anchor_track.h"

#include <algorithm>
#include <fstream>
#include <sstream>

#include "core/io/number_text.h"

namespace celfx::hair {

Status parse_anchor_track(AnchorTrack& out, const std::string& text, const std::string& where) {
  out = AnchorTrack{};
  std::istringstream lines(text);
  std::string line;
  for (int n = 1; std::getline(lines, line); ++n) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::replace_if(line.begin(), line.end(), [](char c) { return c == ',' || c == '\t'; }, ' ');
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string s; words >> s;) w.push_back(s);
    if (w.empty() || w[0][0] == '#') continue;
    const std::string at = where + " line " + std::to_string(n);
    if (w.size() != 3) return Status::bad_input(at + ": '" + line + "' is not 'frame x y'");
    double v[3];
    for (int i = 0; i < 3; ++i) {
      const std::optional<double> x = parse_number(w[size_t(i)]);
      if (!x) return Status::bad_input(at + ": '" + w[size_t(i)] + "' is not a number");
      v[i] = *x;
    }
    if (!out.frames.empty() && !(v[0] > out.frames.back()))
      return Status::bad_input(at + ": frame " + w[0] + " does not follow the frame before it");
    out.frames.push_back(v[0]);
    out.points.emplace_back(v[1], v[2]);
  }
  if (out.frames.empty()) return Status::bad_input(where + ": no 'frame x y' row");
  return Status::ok();
}

Status read_anchor_track(AnchorTrack& out, const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return Status::bad_input("anchorTrack: cannot read '" + path + "'");
  std::ostringstream text;
  text << f.rdbuf();
  return parse_anchor_track(out, text.str(), "anchorTrack '" + path + "'");
}

Eigen::Vector2d anchor_track_at(const AnchorTrack& track, double t) {
  if (track.frames.empty()) return Eigen::Vector2d::Zero();
  if (!(t > track.frames.front())) return track.points.front();
  if (!(t < track.frames.back())) return track.points.back();
  const size_t i = size_t(std::upper_bound(track.frames.begin(), track.frames.end(), t) - track.frames.begin());
  const double a = track.frames[i - 1], b = track.frames[i];
  const double x = (t - a) / (b - a);
  return track.points[i - 1] + x * (track.points[i] - track.points[i - 1]);
}

}  // namespace celfx::hair
