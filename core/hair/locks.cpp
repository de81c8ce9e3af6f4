// SPDX-License-Identifier: Apache-2.0
#include "core/hair/locks.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <string>

#include "core/image/components.h"

namespace celfx::hair {
namespace {

constexpr int kMinLockPixels = 4;  // smaller regions are specks of dust, not locks
constexpr const char* kOwnHairLayer = "hair";  // the node's output layers (plugins/HairInbetween/schema.h)
constexpr const char* kOwnMatteLayer = "hairMatte";

bool has_interior(const KeyLock& lock) {
  const Roi& b = lock.mask.bounds();
  for (int y = b.y1 + 1; y < b.y2 - 1; ++y)
    for (int x = b.x1 + 1; x < b.x2 - 1; ++x) {
      bool all = true;
      for (int dy = -1; dy <= 1 && all; ++dy)
        for (int dx = -1; dx <= 1 && all; ++dx) all = lock.mask.pixel(x + dx, y + dy)[0] > 0.5f;
      if (all) return true;
    }
  return false;
}


}  // namespace

std::string point_text(const Vec2& p) {
  return "(" + std::to_string(long(std::floor(p.x()))) + ", " + std::to_string(long(std::floor(p.y()))) + ")";
}

std::string frame_name(double f) {
  const double r = std::round(f);
  return r == f ? std::to_string(long(r)) : std::to_string(f);
}

std::string lock_name(size_t i, double frame) {
  return "lock " + std::to_string(i + 1) + " of key frame " + frame_name(frame);
}

std::string lock_name(const KeyLock& l, size_t i, double frame) {
  if (l.name.empty()) return lock_name(i, frame);
  return "lock '" + l.name + "' of key frame " + frame_name(frame);
}

Status split_locks(std::vector<KeyLock>& locks, ConstImageView key, double key_frame) {
  locks.clear();
  if (!key.valid() || key.nchannels() != 4)
    return Status::bad_input("key frame " + frame_name(key_frame) + ": not an RGBA image");
  const Roi& r = key.bounds();
  const int w = r.width(), h = r.height();
  auto ink = [&](int x, int y) {
    const float a = key.pixel(x, y)[3];
    return std::isfinite(a) && a > 0.0f;
  };
  struct Region {
    std::vector<std::array<int, 2>> pixels;
    Roi box;
    Vec2 first;
  };
  std::vector<Region> regions;
  // Reading order: from the top row (largest y: the frame is y up) down,
  // left to right; so the grid's row 0 is the frame's top row.
  auto at = [&](size_t i) { return std::array<int, 2>{r.x1 + int(i % size_t(w)), r.y2 - 1 - int(i / size_t(w))}; };
  std::vector<int32_t> label;
  label_components(label, w, h, Connectivity::Eight, [&](size_t i) { const auto p = at(i); return ink(p[0], p[1]); },
                   [&](int, const std::vector<size_t>& cells) {
                     Region reg;
                     const auto seed = at(cells.front());
                     reg.first = Vec2(seed[0], seed[1]);
                     reg.box = Roi(seed[0], seed[1], seed[0] + 1, seed[1] + 1);
                     for (size_t i : cells) {
                       const auto p = at(i);
                       reg.pixels.push_back(p);
                       reg.box = roi_union(reg.box, Roi(p[0], p[1], p[0] + 1, p[1] + 1));
                     }
                     regions.push_back(std::move(reg));
                   });
  for (const Region& reg : regions) {
    if (int(reg.pixels.size()) < kMinLockPixels) continue;
    KeyLock l;
    const Roi box = reg.box.expanded(kLockMargin);
    l.pixels = Image(box, 4);
    l.mask = Image(box, 1);
    for (const auto& p : reg.pixels) {
      const float* s = key.pixel(p[0], p[1]);
      float* d = l.pixels.pixel(p[0], p[1]);
      for (int c = 0; c < 4; ++c) d[c] = std::isfinite(s[c]) ? s[c] : 0.0f;
      l.mask.pixel(p[0], p[1])[0] = s[3] > 0.5f ? 1.0f : 0.0f;
    }
    l.pixel_count = int(reg.pixels.size());
    l.top_left = reg.first;
    locks.push_back(std::move(l));
  }
  return Status::ok();
}

std::vector<std::vector<long>> lock_overlaps(const std::vector<KeyLock>& a, const std::vector<KeyLock>& b) {
  std::vector<std::vector<long>> overlap(a.size(), std::vector<long>(b.size(), 0));
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) {
      const Roi o = roi_intersection(a[i].pixels.bounds(), b[j].pixels.bounds());
      long n = 0;
      for (int y = o.y1; y < o.y2; ++y)
        for (int x = o.x1; x < o.x2; ++x) n += a[i].pixels.pixel(x, y)[3] > 0 && b[j].pixels.pixel(x, y)[3] > 0;
      overlap[i][j] = n;
    }
  return overlap;
}

std::vector<int> match_by_overlap(const std::vector<std::vector<long>>& overlap) {
  struct Pair {
    long n;
    size_t i, j;
  };
  std::vector<Pair> pairs;
  size_t nb = 0;
  for (size_t i = 0; i < overlap.size(); ++i) {
    nb = std::max(nb, overlap[i].size());
    for (size_t j = 0; j < overlap[i].size(); ++j)
      if (overlap[i][j] > 0) pairs.push_back({overlap[i][j], i, j});
  }
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& p, const Pair& q) { return p.n > q.n; });
  std::vector<int> b_of_a(overlap.size(), -1);
  std::vector<char> used(nb, 0);
  for (const Pair& p : pairs)
    if (b_of_a[p.i] < 0 && !used[p.j]) b_of_a[p.i] = int(p.j), used[p.j] = 1;
  return b_of_a;
}

Status match_locks(std::vector<int>& b_of_a, const std::vector<KeyLock>& a, const std::vector<KeyLock>& b,
                   double frame_a, double frame_b) {
  b_of_a.assign(a.size(), -1);
  const std::vector<std::vector<long>> overlap = lock_overlaps(a, b);
  if (a.size() != b.size()) {
    // Name the lock that has no counterpart: the one of the larger key
    // that overlaps least with the other key's locks.
    const bool a_more = a.size() > b.size();
    const auto& more = a_more ? a : b;
    size_t worst = 0;
    long worst_n = -1;
    for (size_t i = 0; i < more.size(); ++i) {
      long best = 0;
      for (size_t j = 0; j < (a_more ? b.size() : a.size()); ++j)
        best = std::max(best, a_more ? overlap[i][j] : overlap[j][i]);
      if (worst_n < 0 || best < worst_n) worst = i, worst_n = best;
    }
    const double fm = a_more ? frame_a : frame_b, fo = a_more ? frame_b : frame_a;
    return Status::bad_input(lock_name(worst, fm) + " (first pixel at " + point_text(more[worst].top_left) +
                             ") has no counterpart in key frame " + frame_name(fo) + ": key frame " +
                             frame_name(frame_a) + " has " + std::to_string(a.size()) + " locks, key frame " +
                             frame_name(frame_b) + " has " + std::to_string(b.size()));
  }
  // Greedy by overlap, then the rest in order.
  b_of_a = match_by_overlap(overlap);
  std::vector<char> used(b.size(), 0);
  for (int j : b_of_a)
    if (j >= 0) used[size_t(j)] = 1;
  size_t next = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    if (b_of_a[i] >= 0) continue;
    while (used[next]) ++next;
    b_of_a[i] = int(next);
    used[next] = 1;
  }
  return Status::ok();
}

bool finish_lock(KeyLock& lock) {
  const Roi& r = lock.pixels.bounds();
  Roi ink;
  bool any = false;
  Vec2 first(0, 0);
  int count = 0;
  for (int y = r.y2 - 1; y >= r.y1; --y)
    for (int x = r.x1; x < r.x2; ++x) {
      if (!(lock.pixels.pixel(x, y)[3] > 0)) continue;
      if (!any) first = Vec2(x, y), ink = Roi(x, y, x + 1, y + 1);
      any = true;
      ++count;
      ink = roi_union(ink, Roi(x, y, x + 1, y + 1));
    }
  if (!any) return false;
  const Roi box = ink.expanded(kLockMargin);
  Image px(box, 4), mask(box, 1);
  for (int y = ink.y1; y < ink.y2; ++y)
    for (int x = ink.x1; x < ink.x2; ++x) {
      const float* s = lock.pixels.pixel(x, y);
      std::copy(s, s + 4, px.pixel(x, y));
      mask.pixel(x, y)[0] = s[3] > 0.5f ? 1.0f : 0.0f;
    }
  lock.pixels = std::move(px);
  lock.mask = std::move(mask);
  lock.pixel_count = count;
  lock.top_left = first;
  return true;
}

std::vector<std::string> lock_layer_names(const std::vector<std::string>& layers) {
  std::vector<std::string> out;
  for (const std::string& l : layers) {
    std::string low = l;
    for (char& c : low) c = char(std::tolower(static_cast<unsigned char>(c)));
    if (l.empty() || low == "rgba" || low == "color" || low == "colour" || l == kOwnHairLayer || l == kOwnMatteLayer ||
        l.rfind("uk.co.thefoundry.OfxImagePlane", 0) == 0)
      continue;
    if (std::find(out.begin(), out.end(), l) == out.end()) out.push_back(l);
  }
  return out;
}

Status layer_lock(KeyLock& lock, const std::string& name, ConstImageView layer, ConstImageView main,
                  double key_frame) {
  lock = KeyLock();
  lock.name = name;
  const std::string what = "lock '" + name + "' (layer '" + name + "') of key frame " + frame_name(key_frame);
  const int nc = layer.valid() ? layer.nchannels() : 0;
  if (nc != 4 && nc != 1)
    return Status::bad_input(what + " has " + std::to_string(nc) +
                             " channels: a lock layer is RGBA (the lock's pixels) or one matte channel");
  if (nc == 1 && (!main.valid() || main.nchannels() != 4))
    return Status::bad_input(what + " is a matte but the key has no RGBA image to take the lock's colour from");
  const Roi r = layer.bounds();
  lock.pixels = Image(r, 4);
  for (int y = r.y1; y < r.y2; ++y)
    for (int x = r.x1; x < r.x2; ++x) {
      const float* s = layer.pixel(x, y);
      float* d = lock.pixels.pixel(x, y);
      if (nc == 4) {
        for (int c = 0; c < 4; ++c) d[c] = std::isfinite(s[c]) ? s[c] : 0.0f;
      } else {
        const float m = std::isfinite(s[0]) ? std::clamp(s[0], 0.0f, 1.0f) : 0.0f;
        const float* k = main.pixel_checked(x, y);
        for (int c = 0; c < 4; ++c) d[c] = k && std::isfinite(k[c]) ? k[c] * m : 0.0f;
      }
    }
  if (!finish_lock(lock)) return Status::bad_input(what + " is empty (no pixel with alpha > 0)");
  return Status::ok();
}

Status match_locks_by_name(std::vector<int>& b_of_a, const std::vector<KeyLock>& a, const std::vector<KeyLock>& b,
                           double frame_a, double frame_b) {
  b_of_a.assign(a.size(), -1);
  for (size_t i = 0; i < a.size(); ++i) {
    for (size_t j = 0; j < b.size(); ++j)
      if (b[j].name == a[i].name) b_of_a[i] = int(j);
    if (b_of_a[i] < 0)
      return Status::bad_input(lock_name(a[i], i, frame_a) + " has no counterpart in key frame " +
                               frame_name(frame_b) + " (no element with id '" + a[i].name + "')");
  }
  for (size_t j = 0; j < b.size(); ++j)
    if (std::find(b_of_a.begin(), b_of_a.end(), int(j)) == b_of_a.end())
      return Status::bad_input(lock_name(b[j], j, frame_b) + " has no counterpart in key frame " +
                               frame_name(frame_a) + " (no element with id '" + b[j].name + "')");
  return Status::ok();
}

Vec2 top_centre(const std::vector<KeyLock>& locks) {
  // The ink's extent to a fraction of a pixel: an outermost row or column
  // of ink reaches as far into its pixel as its largest alpha (the
  // coverage of an antialiased or box-filtered edge), so a proxy's anchor
  // is the full-size one scaled, not moved by whole proxy pixels.
  double x1 = 1e300, x2 = -1e300, y2 = -1e300;
  for (const KeyLock& l : locks) {
    if (l.pixels.empty()) continue;
    const ConstImageView px = l.pixels.cview();
    const Roi& b = px.bounds();
    const int a = px.nchannels() - 1;
    for (int y = b.y1; y < b.y2; ++y)
      for (int x = b.x1; x < b.x2; ++x) {
        const double v = px.pixel(x, y)[a];
        if (!(v > 0)) continue;
        const double cover = std::min(v, 1.0);
        x1 = std::min(x1, x + 1 - cover);
        x2 = std::max(x2, x + cover);
        y2 = std::max(y2, y + cover);
      }
  }
  return Vec2(0.5 * (x1 + x2), y2);
}

Status check_lock_interior(const KeyLock& lock, const std::string& what) {
  if (has_interior(lock)) return Status::ok();
  return Status::bad_input(what + " (first pixel at " + point_text(lock.top_left) +
                           ") has no interior: a line or a dot, not a lock with a width");
}


bool has_ink(ConstImageView v) {
  if (v.nchannels() != 4) return true;
  const Roi& r = v.bounds();
  for (int y = r.y1; y < r.y2; ++y) {
    const float* p = v.pixel(r.x1, y);
    for (int x = 0; x < r.width(); ++x)
      if (p[4 * x + 3] > 0) return true;
  }
  return false;
}

bool layer_has_ink(ConstImageView v) {
  if (v.nchannels() == 4) return has_ink(v);
  if (v.nchannels() != 1) return true;
  const Roi& r = v.bounds();
  for (int y = r.y1; y < r.y2; ++y) {
    const float* p = v.pixel(r.x1, y);
    for (int x = 0; x < r.width(); ++x)
      if (p[x] > 0) return true;
  }
  return false;
}

Status layer_locks(std::vector<KeyLock>& locks, const std::vector<std::string>& names, ConstImageView main, double t,
                   double a, double b, const std::function<const ConstImageView*(double, const std::string&)>& layer) {
  locks.clear();
  for (const std::string& name : names) {
    const ConstImageView* img = layer(t, name);
    if (!img || !layer_has_ink(*img)) {
      // Name the key that has it too (the lock may be drawn only in a
      // later key: the layers are those of every key).
      std::string has;
      for (double o : {a, b})
        if (o != t && has.empty())
          if (const ConstImageView* other = layer(o, name); other && layer_has_ink(*other))
            has = "lock '" + name + "' is in key frame " + frame_name(o) + " but not key frame " + frame_name(t) + ": ";
      return Status::bad_input(has + "key frame " + frame_name(t) + " has no lock '" + name + "' (its layer '" + name +
                               "' is missing or empty there): each non-RGBA layer of the keys is one lock, and "
                               "every key needs every lock (key frames " + frame_name(a) + " and " + frame_name(b) +
                               ")");
    }
    KeyLock l;
    if (Status s = layer_lock(l, name, *img, main, t); !s) return s;
    locks.push_back(std::move(l));
  }
  return Status::ok();
}

Status present_layer_locks(std::vector<KeyLock>& locks, const std::vector<std::string>& names, ConstImageView main,
                           double t, const std::function<const ConstImageView*(double, const std::string&)>& layer) {
  locks.clear();
  for (const std::string& name : names) {
    const ConstImageView* img = layer(t, name);
    if (!img || !layer_has_ink(*img)) continue;
    KeyLock l;
    if (Status s = layer_lock(l, name, *img, main, t); !s) return s;
    locks.push_back(std::move(l));
  }
  return Status::ok();
}

Status find_key_frames(std::vector<double>& keys, double first, double last, const std::function<bool(double)>& is_key,
                       const std::function<bool()>& aborted) {
  keys.clear();
  for (double t = std::ceil(first); t <= last; t += 1.0) {
    if (aborted()) return Status::aborted();
    if (is_key(t)) keys.push_back(t);
  }
  if (keys.empty())
    return Status::bad_input("no key: Keys has no drawing (an image with alpha) in frames " + frame_name(first) + "-" +
                             frame_name(last));
  return Status::ok();
}

}  // namespace celfx::hair
