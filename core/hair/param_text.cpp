// SPDX-License-Identifier: Apache-2.0
#include "core/hair/param_text.h"

#include <algorithm>
#include <cmath>

#include "core/io/number_text.h"
#include "core/status.h"

namespace celfx::hair {
namespace {

std::vector<std::string> split(const std::string& s, const std::string& seps) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (seps.find(c) != std::string::npos) {
      if (!cur.empty()) out.push_back(cur);
      cur.clear();
    } else {
      cur.push_back(c);
    }
  }
  if (!cur.empty()) out.push_back(cur);
  return out;
}

double number(const std::string& s, const std::string& what) {
  const std::optional<double> v = parse_number(s);
  if (!v) throw Error(what + ": '" + s + "' is not a number", StatusCode::BadParam);
  return *v;
}

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t"), b = s.find_last_not_of(" \t");
  return a == std::string::npos ? std::string() : s.substr(a, b - a + 1);
}

}  // namespace

std::vector<LockRoot> parse_lock_roots(const std::string& text, double render_scale) {
  std::vector<LockRoot> out;
  for (const std::string& raw : split(text, ";")) {
    const std::string entry = trim(raw);
    if (entry.empty()) continue;
    const size_t eq = entry.find('=');
    if (eq == std::string::npos)
      throw Error("lockRoots: entry '" + entry + "' is not 'lock=x,y' or 'lock@frame=x,y'", StatusCode::BadParam);
    LockRoot r;
    std::string name = trim(entry.substr(0, eq));
    if (const size_t at = name.rfind('@'); at != std::string::npos) {
      const double k = number(trim(name.substr(at + 1)), "lockRoots: the key frame of '" + entry + "'");
      if (k != std::round(k)) throw Error("lockRoots: key frame " + name.substr(at + 1) + " of '" + entry +
                                          "' is not a whole frame", StatusCode::BadParam);
      r.key = k;
      r.any_key = false;
      name = trim(name.substr(0, at));
    }
    if (name.empty()) throw Error("lockRoots: entry '" + entry + "' names no lock", StatusCode::BadParam);
    const std::vector<std::string> xy = split(entry.substr(eq + 1), ", \t");
    if (xy.size() != 2)
      throw Error("lockRoots: the root of '" + entry + "' is not 'x,y'", StatusCode::BadParam);
    r.lock = name;
    r.at = Vec2(number(xy[0], "lockRoots: '" + entry + "'"), number(xy[1], "lockRoots: '" + entry + "'")) * render_scale;
    for (const LockRoot& o : out)
      if (o.lock == r.lock && o.any_key == r.any_key && o.key == r.key)
        throw Error("lockRoots: lock '" + name + "' has two roots" + (r.any_key ? "" : " at key frame " + std::to_string(long(r.key))),
                    StatusCode::BadParam);
    out.push_back(r);
  }
  return out;
}

std::vector<double> parse_key_frames(const std::string& text) {
  std::vector<double> keys;
  for (const std::string& f : split(text, ", ;\t")) {
    const double v = number(f, "keyFrames");
    if (v != std::round(v))
      throw Error("keyFrames: '" + f + "' is not a whole frame", StatusCode::BadParam);
    keys.push_back(v);
  }
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  return keys;
}

std::vector<ImpulseSpec> parse_impulses(const std::string& text) {
  std::vector<ImpulseSpec> out;
  for (const std::string& entry : split(text, ";")) {
    const std::vector<std::string> f = split(entry, ", \t");
    if (f.size() != 4)
      throw Error("impulses: entry '" + entry + "' is not 'link frame ix iy'", StatusCode::BadParam);
    ImpulseSpec s;
    s.link = int(number(f[0], "impulses"));
    s.frame = number(f[1], "impulses");
    s.impulse = Vec2(number(f[2], "impulses"), number(f[3], "impulses"));
    if (s.link < 0) throw Error("impulses: link " + f[0] + " is negative", StatusCode::BadParam);
    out.push_back(s);
  }
  return out;
}

std::vector<int> parse_control_joints(const std::string& text) {
  std::vector<int> out;
  for (const std::string& f : split(text, ", ;\t")) {
    const double v = number(f, "controlJoints");
    if (v != std::round(v) || v < 0 || v > 1e6)
      throw Error("controlJoints: '" + f + "' is not a joint number (0 = the root's)", StatusCode::BadParam);
    out.push_back(int(v));
  }
  return out;
}

}  // namespace celfx::hair
