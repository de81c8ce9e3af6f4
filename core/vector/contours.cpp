// SPDX-License-Identifier: Apache-2.0
#include "core/vector/contours.h"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/io/json_text.h"
#include "core/io/sequence.h"
#include "core/io/temp_file.h"

namespace celfx::vector {
namespace {

using hair::frame_name;
using hair::Vec2;

std::string fixed3(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.3f", std::abs(v) < 5e-4 ? 0.0 : v);
  return b;
}

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

// Full-resolution pixels of the frame, origin top left, y down.
Vec2 to_file(const Vec2& p, const Roi& frame, double scale) {
  return Vec2((p.x() - frame.x1) / scale, (frame.y2 - p.y()) / scale);
}

}  // namespace

std::string contours_svg(const std::vector<LockContour>& contours, const Roi& frame, double scale) {
  const std::string w = fixed3(frame.width() / scale), h = fixed3(frame.height() / scale);
  std::string o = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w +
                  "\" height=\"" + h + "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  for (const LockContour& c : contours) {
    o += "  <path id=\"" + xml_escape(c.id) + "\" fill=\"none\" stroke=\"black\" stroke-width=\"1\" d=\"";
    for (size_t i = 0; i < c.points.size(); ++i) {
      const Vec2 q = to_file(c.points[i], frame, scale);
      o += (i ? " L " : "M ") + fixed3(q.x()) + " " + fixed3(q.y());
    }
    o += " Z\"/>\n";
  }
  return o + "</svg>\n";
}

std::string contours_json(const std::vector<LockContour>& contours, const Roi& frame, double scale, double time,
                          bool at_key) {
  std::string o = "{\n  \"frame\": " + frame_name(time) + ",\n  \"width\": " + fixed3(frame.width() / scale) +
                  ",\n  \"height\": " + fixed3(frame.height() / scale) + ",\n  \"key\": " +
                  (at_key ? "true" : "false") + ",\n  \"locks\": [";
  for (size_t l = 0; l < contours.size(); ++l) {
    o += std::string(l ? "," : "") + "\n    {\"id\": \"" + json_escape(contours[l].id) + "\", \"points\": [";
    for (size_t i = 0; i < contours[l].points.size(); ++i) {
      const Vec2 q = to_file(contours[l].points[i], frame, scale);
      o += std::string(i ? ", " : "") + "[" + fixed3(q.x()) + ", " + fixed3(q.y()) + "]";
    }
    o += "]}";
  }
  return o + "\n  ]\n}\n";
}


Status export_contours(const std::string& pattern_in, const hair::IntervalPlan& plan, double t, const Roi& frame,
                       bool clone) {
  std::string pattern = pattern_in;
  for (const char* ext : {".json", ".svg"}) {
    const std::string e = ext;
    if (pattern.size() > e.size() && pattern.compare(pattern.size() - e.size(), e.size(), e) == 0)
      pattern.resize(pattern.size() - e.size());
  }
  const double a = plan.frame_a, b = plan.frame_b;
  const bool at_key = t <= a || std::round(t) == a || (!clone && (t >= b || std::round(t) == b));
  const int f = (t <= a || std::round(t) == a) ? 0 : (t >= b || std::round(t) == b) ? plan.frames : int(std::lround(t - a));
  std::vector<LockContour> contours;
  if (Status s = hair::interval_contours(contours, plan, f); !s) return s;
  const double scale = plan.scale;
  std::string base;
  if (Status s = frame_path(base, pattern, std::lround(t), "contourExport"); !s) return s;
  if (Status s = write_file_atomically(base + ".svg", contours_svg(contours, frame, scale)); !s)
    return Status::bad_input("contourExport: " + s.message());
  if (Status s = write_file_atomically(base + ".json", contours_json(contours, frame, scale, std::round(t), at_key)); !s)
    return Status::bad_input("contourExport: " + s.message());
  return Status::ok();
}

}  // namespace celfx::vector
