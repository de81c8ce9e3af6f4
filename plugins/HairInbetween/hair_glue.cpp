// SPDX-License-Identifier: Apache-2.0
#include "plugins/HairInbetween/hair_glue.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>

#include <unistd.h>

#include "core/skeleton/skeleton.h"

namespace celfx::hair_inbetween {
namespace {

constexpr int kMargin = 2;  // empty pixels around a lock's box: room for the dilated mesh outline
constexpr int kMinLockPixels = 4;
constexpr const char* kOwnHairLayer = "hair";  // schema.h's output layers (the glue does not include it)
constexpr const char* kOwnMatteLayer = "hairMatte";  // smaller regions are specks of dust, not locks


std::string at(const Vec2& p) {
  return "(" + std::to_string(long(std::floor(p.x()))) + ", " + std::to_string(long(std::floor(p.y()))) + ")";
}

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// Premultiplied RGBA of `img` at canonical point p, bilinear, zero outside.
void sample(const Image& img, const Vec2& p, float out[4]) {
  const double sx = p.x() - 0.5, sy = p.y() - 0.5;
  const double fx0 = std::floor(sx), fy0 = std::floor(sy);
  const int x0 = int(fx0), y0 = int(fy0);
  const double fx = sx - fx0, fy = sy - fy0;
  const Roi& b = img.bounds();
  double acc[4] = {0, 0, 0, 0};
  const double w[4] = {(1 - fx) * (1 - fy), fx * (1 - fy), (1 - fx) * fy, fx * fy};
  const int xs[4] = {x0, x0 + 1, x0, x0 + 1}, ys[4] = {y0, y0, y0 + 1, y0 + 1};
  for (int k = 0; k < 4; ++k) {
    if (w[k] == 0 || !b.contains(xs[k], ys[k])) continue;
    const float* s = img.pixel(xs[k], ys[k]);
    for (int c = 0; c < 4; ++c) acc[c] += w[k] * double(s[c]);
  }
  for (int c = 0; c < 4; ++c) out[c] = float(acc[c]);
}

// The outline the lock's mesh is built on: the alpha > 0 pixels dilated by
// one (3x3), so the antialiased fringe of the drawing lies inside it.
Status mesh_outline(skeleton::Polyline& contour, const KeyLock& lock) {
  const Roi& b = lock.pixels.bounds();
  skeleton::MaskGrid grid;
  grid.x0 = b.x1, grid.y0 = b.y1, grid.width = b.width(), grid.height = b.height();
  grid.inside.assign(size_t(grid.width) * size_t(grid.height), 0);
  for (int j = 0; j < grid.height; ++j)
    for (int i = 0; i < grid.width; ++i) {
      if (lock.pixels.pixel(b.x1 + i, b.y1 + j)[3] <= 0) continue;
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di) {
          const int ii = i + di, jj = j + dj;
          if (ii > 0 && jj > 0 && ii < grid.width - 1 && jj < grid.height - 1)
            grid.inside[size_t(jj) * size_t(grid.width) + size_t(ii)] = 1;
        }
    }
  std::vector<std::array<int, 2>> cells;
  skeleton::MaskGrid filled;
  return skeleton::outer_contour(contour, cells, filled, grid);
}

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
  std::vector<int> label(size_t(w) * size_t(h), -1);
  auto idx = [&](int x, int y) { return size_t(y - r.y1) * size_t(w) + size_t(x - r.x1); };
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
  std::vector<std::array<int, 2>> stack;
  // Reading order: from the top row (largest y: the frame is y up) down,
  // left to right.
  for (int y = r.y2 - 1; y >= r.y1; --y)
    for (int x = r.x1; x < r.x2; ++x) {
      if (label[idx(x, y)] >= 0 || !ink(x, y)) continue;
      const int id = int(regions.size());
      Region reg;
      reg.first = Vec2(x, y);
      reg.box = Roi(x, y, x + 1, y + 1);
      stack.push_back({x, y});
      label[idx(x, y)] = id;
      while (!stack.empty()) {
        const auto p = stack.back();
        stack.pop_back();
        reg.pixels.push_back(p);
        reg.box = roi_union(reg.box, Roi(p[0], p[1], p[0] + 1, p[1] + 1));
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int nx = p[0] + dx, ny = p[1] + dy;
            if (!r.contains(nx, ny) || label[idx(nx, ny)] >= 0 || !ink(nx, ny)) continue;
            label[idx(nx, ny)] = id;
            stack.push_back({nx, ny});
          }
      }
      regions.push_back(std::move(reg));
    }
  for (const Region& reg : regions) {
    if (int(reg.pixels.size()) < kMinLockPixels) continue;
    KeyLock l;
    const Roi box = reg.box.expanded(kMargin);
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
    return Status::bad_input(lock_name(worst, fm) + " (first pixel at " + at(more[worst].top_left) +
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
  const Roi box = ink.expanded(kMargin);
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

Status build_interval_plan(IntervalPlan& plan, ConstImageView key_a, ConstImageView key_b, double frame_a,
                           double frame_b, const HairParams& params, hair::IntervalCache& cache) {
  plan = IntervalPlan();
  if (key_a.bounds().width() != key_b.bounds().width() || key_a.bounds().height() != key_b.bounds().height())
    return Status::bad_input("keys of different sizes: key frame " + frame_name(frame_a) + " is " +
                             std::to_string(key_a.bounds().width()) + "x" + std::to_string(key_a.bounds().height()) +
                             ", key frame " + frame_name(frame_b) + " is " + std::to_string(key_b.bounds().width()) +
                             "x" + std::to_string(key_b.bounds().height()));
  const double frames_d = frame_b - frame_a;
  if (!(frames_d >= 1) || frames_d != std::round(frames_d))
    return Status::bad_input("key frames " + frame_name(frame_a) + " and " + frame_name(frame_b) +
                             " are not whole frames apart");
  plan.frame_a = frame_a, plan.frame_b = frame_b, plan.frames = int(frames_d);
  plan.scale = params.render_scale > 0 ? params.render_scale : 1.0;
  plan.arap.iterations = params.arap_iterations;

  std::vector<KeyLock> la, lb;
  if (Status s = split_locks(la, key_a, frame_a); !s) return s;
  if (Status s = split_locks(lb, key_b, frame_b); !s) return s;
  if (la.empty()) return Status::bad_input("key frame " + frame_name(frame_a) + " has no lock (its alpha is empty)");
  if (lb.empty()) return Status::bad_input("key frame " + frame_name(frame_b) + " has no lock (its alpha is empty)");
  std::vector<int> b_of_a;
  if (Status s = match_locks(b_of_a, la, lb, frame_a, frame_b); !s) return s;
  return build_interval_plan_from_locks(plan, std::move(la), std::move(lb), b_of_a, frame_a, frame_b, params, cache);
}

Vec2 top_centre(const std::vector<KeyLock>& locks) {
  double x1 = 1e300, x2 = -1e300, y2 = -1e300;
  for (const KeyLock& l : locks) {
    const Roi& b = l.pixels.bounds();
    x1 = std::min(x1, double(b.x1 + kMargin));
    x2 = std::max(x2, double(b.x2 - kMargin));
    y2 = std::max(y2, double(b.y2 - kMargin));
  }
  return Vec2(0.5 * (x1 + x2), y2);
}

Status check_lock_roots(const std::vector<LockRoot>& roots, const std::vector<std::string>& ids,
                        const std::string& keys) {
  for (const LockRoot& r : roots)
    if (std::find(ids.begin(), ids.end(), r.lock) == ids.end()) {
      std::string list;
      for (const std::string& id : ids) list += (list.empty() ? "" : ", ") + id;
      return Status::bad_param("lockRoots: no lock '" + r.lock + "' in " + keys + " (their locks: " + list + ")");
    }
  return Status::ok();
}

const LockRoot* given_root(const std::vector<LockRoot>& roots, const std::string& id, double frame) {
  const LockRoot* any = nullptr;
  for (const LockRoot& r : roots) {
    if (r.lock != id) continue;
    if (!r.any_key && r.key == frame) return &r;
    if (r.any_key && !any) any = &r;
  }
  return any;
}

Status check_lock_interior(const KeyLock& lock, const std::string& what) {
  if (has_interior(lock)) return Status::ok();
  return Status::bad_input(what + " (first pixel at " + at(lock.top_left) +
                           ") has no interior: a line or a dot, not a lock with a width");
}

Status check_root_on_lock(const LockRoot* root, const KeyLock& lock, size_t index, double frame, double scale) {
  if (!root) return Status::ok();
  // On the lock: within 2 px of its alpha > 0.5 pixels.
  const int x = int(std::floor(root->at.x())), y = int(std::floor(root->at.y()));
  for (int dy = -2; dy <= 2; ++dy)
    for (int dx = -2; dx <= 2; ++dx) {
      const float* m = lock.mask.cview().pixel_checked(x + dx, y + dy);
      if (m && m[0] > 0.5f) return Status::ok();
    }
  return Status::bad_param("lockRoots: root (" + num(root->at.x() / scale) + ", " + num(root->at.y() / scale) +
                           ") of lock '" + root->lock + "' is outside the lock in key frame " + frame_name(frame) +
                           " (" + lock_name(lock, index, frame) + ", first pixel at " + at(lock.top_left) + ")");
}

Status rooted_skeleton(skeleton::Skeleton& out, const KeyLock& lock, const SkeletonRoot& root, int joint_count) {
  skeleton::SkeletonParams sp;
  sp.joint_count = joint_count;
  // A point inside the lock is the root itself when it is exact; otherwise
  // (or just off the lock) the contour point nearest it.
  auto set_root = [&sp, &lock](const Vec2& p, bool exact) {
    const float* m = lock.mask.cview().pixel_checked(int(std::floor(p.x())), int(std::floor(p.y())));
    sp.root = p;
    sp.root_on_contour = !(exact && m && m[0] > 0.5f);
  };
  if (root.given) {
    set_root(*root.given, true);
  } else if (root.follow) {
    skeleton::SkeletonParams grown = sp;
    grown.root_hint = root.anchor;
    skeleton::Skeleton g;
    if (Status s = skeleton::extract_skeleton(g, lock.mask.cview(), 0, grown); !s) return s;
    set_root(skeleton::corresponding_root(*root.follow, g), root.follow_exact);
  } else {
    set_root(root.anchor, false);
  }
  return skeleton::extract_skeleton(out, lock.mask.cview(), 0, sp);
}

Status init_lock_mesh(IntervalPlan::Lock& lock, const KeyLock& key, double mesh_spacing) {
  skeleton::Polyline outline;
  if (Status s = mesh_outline(outline, key); !s) return s;
  deform::LockMesh mesh;
  deform::LockMeshParams mp;
  mp.spacing = mesh_spacing;
  if (Status s = deform::build_lock_mesh(mesh, outline, lock.key_a_joints, mp); !s)
    return Status::error("mesh: " + s.message(), s.code());
  if (Status s = lock.arap.init(mesh); !s) return Status::error("ARAP: " + s.message(), s.code());
  lock.key_a_contour.clear();
  for (int c : mesh.contour) lock.key_a_contour.push_back(mesh.vertices[size_t(c)]);
  return Status::ok();
}

Status build_interval_plan_from_locks(IntervalPlan& plan, std::vector<KeyLock> la, std::vector<KeyLock> lb,
                                      const std::vector<int>& b_of_a, double frame_a, double frame_b,
                                      const HairParams& params, hair::IntervalCache& cache) {
  plan = IntervalPlan();
  const double frames_d = frame_b - frame_a;
  if (!(frames_d >= 1) || frames_d != std::round(frames_d))
    return Status::bad_input("key frames " + frame_name(frame_a) + " and " + frame_name(frame_b) +
                             " are not whole frames apart");
  plan.frame_a = frame_a, plan.frame_b = frame_b, plan.frames = int(frames_d);
  plan.scale = params.render_scale > 0 ? params.render_scale : 1.0;
  plan.arap.iterations = params.arap_iterations;
  if (la.empty()) return Status::bad_input("key frame " + frame_name(frame_a) + " has no lock");
  if (b_of_a.size() != la.size()) return Status::bad_param("lock matching");

  const bool path = !params.auto_anchor && !params.head_path.empty();
  const int k_over = std::max(1, params.feature_oversample);
  if (path && params.head_path.size() != size_t(plan.frames * k_over) + 1)
    return Status::bad_param("anchor: " + std::to_string(params.head_path.size()) + " positions for the " +
                             std::to_string(plan.frames * k_over + 1) + " simulated frames of the interval");
  const Vec2 anchor_a = params.auto_anchor ? top_centre(la) : path ? params.head_path.front() : params.anchor;
  const Vec2 anchor_b = params.auto_anchor ? top_centre(lb) : path ? params.head_path.back() : params.anchor;
  const double scale = plan.scale;

  // lockRoots: every entry names a lock of these keys.
  auto lock_id = [&](size_t i) { return la[i].name.empty() ? std::to_string(i + 1) : la[i].name; };
  {
    std::vector<std::string> ids;
    for (size_t i = 0; i < la.size(); ++i) ids.push_back(lock_id(i));
    if (Status s = check_lock_roots(params.roots, ids, "key frames " + frame_name(frame_a) + " and " + frame_name(frame_b)); !s)
      return s;
  }

  // Each lock on its own (skeletons, mesh, ARAP factorisation, simulation):
  // on up to params.threads threads, the same result on any count.
  std::vector<std::unique_ptr<IntervalPlan::Lock>> built(la.size());
  std::vector<Status> status(la.size(), Status::ok());
  auto build_lock = [&](size_t i) -> Status {
    const size_t j = size_t(b_of_a[i]);
    if (Status s = check_lock_interior(la[i], lock_name(la[i], i, frame_a)); !s) return s;
    if (Status s = check_lock_interior(lb[j], lock_name(lb[j], j, frame_b)); !s) return s;
    skeleton::Skeleton sa, sb;
    const LockRoot* ra = given_root(params.roots, lock_id(i), frame_a);
    const LockRoot* rb = given_root(params.roots, lock_id(i), frame_b);
    if (Status s = check_root_on_lock(ra, la[i], i, frame_a, scale); !s) return s;
    if (Status s = check_root_on_lock(rb, lb[j], j, frame_b, scale); !s) return s;
    // Key A's root: the given point or the contour point nearest the
    // anchor; key B's the given point, or else the place of B's lock that
    // corresponds to A's root, so that both keys hang from the same place.
    SkeletonRoot root_a{ra ? std::optional<Vec2>(ra->at) : std::nullopt, anchor_a, nullptr, false};
    if (Status s = rooted_skeleton(sa, la[i], root_a, params.joint_count); !s)
      return Status::bad_input(lock_name(la[i], i, frame_a) + ": skeleton: " + s.message());
    SkeletonRoot root_b{rb ? std::optional<Vec2>(rb->at) : std::nullopt, anchor_b, &sa, ra != nullptr};
    if (Status s = rooted_skeleton(sb, lb[j], root_b, params.joint_count); !s)
      return Status::bad_input(lock_name(lb[j], j, frame_b) + ": skeleton: " + s.message());
    if (sa.joints.size() < 2 || sb.trunk.size() < 2)
      return Status::bad_input((sa.joints.size() < 2 ? lock_name(la[i], i, frame_a) : lock_name(lb[j], j, frame_b)) +
                               " is too small for a linkage (its skeleton has under two points)");
    const skeleton::Polyline jb = skeleton::resample_at_fractions(sb.trunk, skeleton::arclength_fractions(sa.joints));

    auto lock = std::make_unique<IntervalPlan::Lock>();
    lock->key_a_joints.assign(sa.joints.begin(), sa.joints.end());
    lock->key_b_joints.assign(jb.begin(), jb.end());

    if (Status s = init_lock_mesh(*lock, la[i], params.mesh_spacing); !s)
      return Status::bad_input(lock_name(la[i], i, frame_a) + ": " + s.message());
    lock->id = lock_id(i);
    {
      skeleton::Polyline outline_b;
      if (Status s = mesh_outline(outline_b, lb[j]); !s) return Status::bad_input(lock_name(lb[j], j, frame_b) + ": " + s.message());
      lock->key_b_contour = deform::resample_closed(std::vector<Vec2>(outline_b.begin(), outline_b.end()), params.mesh_spacing);
    }

    // The simulation runs in full-resolution pixels, whatever the scale.
    hair::LockKeys keys;
    for (const Vec2& p : lock->key_a_joints) keys.key_a.push_back(p / scale);
    for (const Vec2& p : lock->key_b_joints) keys.key_b.push_back(p / scale);
    hair::IntervalParams ip = params.interval;
    const int k = std::max(1, params.feature_oversample);
    ip.frames = plan.frames * k;
    ip.impulses.clear();
    ip.head.clear();
    if (path)
      for (const Vec2& h : params.head_path) ip.head.push_back(h / scale);
    const int links = int(keys.key_a.size()) - 1;
    for (const ImpulseSpec& im : params.impulses) {
      if (im.link >= links)
        return Status::bad_param("impulses: link " + std::to_string(im.link) + " but " + lock_name(la[i], i, frame_a) +
                                 " has links 0.." + std::to_string(links - 1));
      linkage::Impulse li;
      li.link = im.link;
      li.time = im.frame / ip.fps;
      li.impulse = im.impulse;
      ip.impulses.push_back(li);
    }
    std::shared_ptr<const hair::IntervalResult> sim;
    if (Status s = cache.get(sim, keys, ip); !s)
      return Status::error(lock_name(la[i], i, frame_a) + " to key frame " + frame_name(frame_b) + ": " + s.message(), s.code());
    lock->simulation = sim;
    lock->simulation_key = hair::interval_cache_key(keys, ip);
    if (k > 1) {
      auto picked = std::make_shared<hair::IntervalResult>();
      std::vector<int> idx;
      if (Status s = hair::select_interval_frames(*picked, idx, *sim, plan.frames + 1); !s)
        return Status::error(lock_name(la[i], i, frame_a) + ": feature frames: " + s.message(), s.code());
      sim = picked;
    }
    lock->motion = sim;
    lock->key = std::make_shared<const KeyLock>(std::move(la[i]));
    built[i] = std::move(lock);
    return Status::ok();
  };
  const size_t workers = std::min(la.size(), size_t(std::max(1, params.threads)));
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  auto work = [&] {
    for (size_t i; !failed && (i = next++) < la.size();) {
      status[i] = build_lock(i);
      if (!status[i]) failed = true;
    }
  };
  if (workers <= 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (size_t w = 0; w + 1 < workers; ++w) pool.emplace_back(work);
    work();
    for (auto& t : pool) t.join();
  }
  // The first failing lock in stacking order (locks after it may not have run).
  for (size_t i = 0; i < la.size(); ++i)
    if (!status[i]) return status[i];
  for (size_t i = 0; i < la.size(); ++i) {
    if (!built[i]) return Status::error("lock " + std::to_string(i + 1) + " was not built");
    plan.locks.push_back(std::move(built[i]));
  }
  return Status::ok();
}

namespace {

Status frame_vertices(std::vector<Vec2>& out, const IntervalPlan& plan, const IntervalPlan::Lock& lock, int f) {
  if (f < 0 || f > plan.frames || size_t(f) >= lock.motion->joints.size())
    return Status::bad_param("frame " + std::to_string(f) + " outside the interval");
  std::vector<Vec2> handles;
  for (const Vec2& p : lock.motion->joints[size_t(f)]) handles.push_back(p * plan.scale);
  return lock.arap.deform(out, handles, plan.arap);
}

}  // namespace

void composite_locks(const std::vector<KeyLock>& locks, ImageView dst) {
  const Roi win = dst.bounds();
  const int nc = dst.nchannels();
  for (int y = win.y1; y < win.y2; ++y) std::fill(dst.pixel(win.x1, y), dst.pixel(win.x1, y) + win.width() * nc, 0.0f);
  for (const KeyLock& l : locks) {
    const Roi o = roi_intersection(win, l.pixels.bounds());
    for (int y = o.y1; y < o.y2; ++y)
      for (int x = o.x1; x < o.x2; ++x) {
        const float* s = l.pixels.pixel(x, y);
        float* d = dst.pixel(x, y);
        const float k = 1.0f - s[3];
        if (nc == 4)
          for (int c = 0; c < 4; ++c) d[c] = s[c] + d[c] * k;
        else
          d[0] = s[3] + d[0] * k;
      }
  }
}

Status deformed_contour(std::vector<Vec2>& contour, const IntervalPlan& plan, size_t lock, int f) {
  contour.clear();
  if (lock >= plan.locks.size()) return Status::bad_param("lock index");
  std::vector<Vec2> v;
  if (Status s = frame_vertices(v, plan, *plan.locks[lock], f); !s) return s;
  for (int c : plan.locks[lock]->arap.mesh().contour) contour.push_back(v[size_t(c)]);
  return Status::ok();
}

Status interval_contours(std::vector<LockContour>& out, const IntervalPlan& plan, int f) {
  out.clear();
  if (f < 0 || f > plan.frames) return Status::bad_param("frame " + std::to_string(f) + " outside the interval");
  for (size_t l = 0; l < plan.locks.size(); ++l) {
    LockContour c;
    c.id = plan.locks[l]->id;
    if (f == 0) {
      c.points = plan.locks[l]->key_a_contour;
    } else if (f == plan.frames) {
      c.points = plan.locks[l]->key_b_contour;
    } else if (Status s = deformed_contour(c.points, plan, l, f); !s) {
      return s;
    }
    out.push_back(std::move(c));
  }
  return Status::ok();
}

namespace {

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

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", unsigned(static_cast<unsigned char>(c)));
      o += b;
    } else {
      o += c;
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

Status frame_path(std::string& out, const std::string& pattern, long frame, const std::string& what) {
  // Tokens: a run of '#'/'@', or %d / %Nd / %0Nd.
  size_t start = std::string::npos, len = 0;
  int width = 0;
  int tokens = 0;
  for (size_t i = 0; i < pattern.size();) {
    if (pattern[i] == '#' || pattern[i] == '@') {
      size_t j = i;
      while (j < pattern.size() && (pattern[j] == '#' || pattern[j] == '@')) ++j;
      ++tokens, start = i, len = j - i, width = int(j - i);
      i = j;
    } else if (pattern[i] == '%') {
      size_t j = i + 1;
      while (j < pattern.size() && std::isdigit(static_cast<unsigned char>(pattern[j]))) ++j;
      if (j < pattern.size() && pattern[j] == 'd') {
        ++tokens, start = i, len = j + 1 - i;
        width = j > i + 1 ? std::atoi(pattern.substr(i + 1, j - i - 1).c_str()) : 0;
        i = j + 1;
      } else {
        ++i;
      }
    } else {
      ++i;
    }
  }
  if (tokens != 1)
    return Status::bad_param(what + ": '" + pattern + "' needs one frame token (#### or %04d), it has " +
                             std::to_string(tokens));
  char num[64];
  std::snprintf(num, sizeof num, "%0*ld", std::min(width, 30), frame);
  out = pattern.substr(0, start) + num + pattern.substr(start + len);
  return Status::ok();
}

Status render_interval_frame(const IntervalPlan& plan, int f, ImageView dst, const std::function<bool()>& aborted) {
  const Roi win = dst.bounds();
  const int nc = dst.nchannels();
  if (nc != 4 && nc != 1) return Status::bad_param("destination: 4 or 1 channels");
  for (int y = win.y1; y < win.y2; ++y) std::fill(dst.pixel(win.x1, y), dst.pixel(win.x1, y) + win.width() * nc, 0.0f);
  std::vector<float> buf;
  std::vector<char> written;
  std::vector<Vec2> verts;
  for (const auto& lp : plan.locks) {
    if (aborted && aborted()) return Status::aborted();
    const IntervalPlan::Lock& lock = *lp;
    if (Status s = frame_vertices(verts, plan, lock, f); !s) return s;
    const deform::LockMesh& mesh = lock.arap.mesh();
    // The lock's pixels: its deformed mesh's box within the window.
    double bx1 = 1e300, by1 = 1e300, bx2 = -1e300, by2 = -1e300;
    for (const Vec2& v : verts) bx1 = std::min(bx1, v.x()), by1 = std::min(by1, v.y()), bx2 = std::max(bx2, v.x()), by2 = std::max(by2, v.y());
    const Roi box = roi_intersection(win, Roi(int(std::floor(bx1)) - 1, int(std::floor(by1)) - 1, int(std::ceil(bx2)) + 1,
                                              int(std::ceil(by2)) + 1));
    if (box.empty()) continue;
    const size_t w = size_t(box.width());
    buf.assign(size_t(box.npixels()) * 4, 0.0f);
    written.assign(size_t(box.npixels()), 0);
    for (const auto& t : mesh.triangles) {
      const Vec2 &d0 = verts[size_t(t[0])], &d1 = verts[size_t(t[1])], &d2 = verts[size_t(t[2])];
      const Vec2 &r0 = mesh.vertices[size_t(t[0])], &r1 = mesh.vertices[size_t(t[1])], &r2 = mesh.vertices[size_t(t[2])];
      const double area = cross(d1 - d0, d2 - d0);
      if (std::abs(area) < 1e-12) continue;
      const double minx = std::min({d0.x(), d1.x(), d2.x()}), maxx = std::max({d0.x(), d1.x(), d2.x()});
      const double miny = std::min({d0.y(), d1.y(), d2.y()}), maxy = std::max({d0.y(), d1.y(), d2.y()});
      const int x1 = std::max(box.x1, int(std::floor(minx - 0.5))), x2 = std::min(box.x2 - 1, int(std::ceil(maxx - 0.5)));
      const int y1 = std::max(box.y1, int(std::floor(miny - 0.5))), y2 = std::min(box.y2 - 1, int(std::ceil(maxy - 0.5)));
      for (int y = y1; y <= y2; ++y)
        for (int x = x1; x <= x2; ++x) {
          const size_t o = size_t(y - box.y1) * w + size_t(x - box.x1);
          if (written[o]) continue;
          const Vec2 c(x + 0.5, y + 0.5);
          const double w0 = cross(d2 - d1, c - d1) / area, w1 = cross(d0 - d2, c - d2) / area;
          const double w2 = 1.0 - w0 - w1;
          constexpr double eps = -1e-9;
          if (w0 < eps || w1 < eps || w2 < eps) continue;
          sample(lock.key->pixels, w0 * r0 + w1 * r1 + w2 * r2, &buf[o * 4]);
          written[o] = 1;
        }
    }
    // Over, in stacking order.
    for (int y = box.y1; y < box.y2; ++y) {
      float* d = dst.pixel(box.x1, y);
      for (int x = 0; x < box.width(); ++x, d += nc) {
        const float* s = &buf[(size_t(y - box.y1) * w + size_t(x)) * 4];
        if (s[3] == 0 && s[0] == 0 && s[1] == 0 && s[2] == 0) continue;
        const float k = 1.0f - s[3];
        if (nc == 4)
          for (int c = 0; c < 4; ++c) d[c] = s[c] + d[c] * k;
        else
          d[0] = s[3] + d[0] * k;
      }
    }
  }
  return Status::ok();
}

}  // namespace celfx::hair_inbetween
