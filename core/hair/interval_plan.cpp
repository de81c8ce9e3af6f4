// SPDX-License-Identifier: Apache-2.0
#include "core/hair/interval_plan.h"

#include "core/skeleton/lock_tree.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/algo/over.h"
#include "core/algo/parallel.h"
#include "core/algo/same_bits.h"
#include "core/deform/warp.h"
#include "core/hair/interval_file.h"
#include "core/io/sequence.h"
#include "core/skeleton/skeleton.h"

namespace celfx::hair {
namespace {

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

// An empty plan of the interval frame_a..frame_b (whole frames apart).
Status start_plan(IntervalPlan& plan, double frame_a, double frame_b, const HairParams& params) {
  plan = IntervalPlan();
  const double frames_d = frame_b - frame_a;
  if (!(frames_d >= 1) || frames_d != std::round(frames_d))
    return Status::bad_input("key frames " + frame_name(frame_a) + " and " + frame_name(frame_b) +
                             " are not whole frames apart");
  plan.frame_a = frame_a, plan.frame_b = frame_b, plan.frames = int(frames_d);
  plan.scale = params.render_scale > 0 ? params.render_scale : 1.0;
  plan.arap.iterations = params.arap_iterations;
  return Status::ok();
}

}  // namespace

Status build_interval_plan(IntervalPlan& plan, ConstImageView key_a, ConstImageView key_b, double frame_a,
                           double frame_b, const HairParams& params, hair::IntervalCache& cache) {
  plan = IntervalPlan();
  if (key_a.bounds().width() != key_b.bounds().width() || key_a.bounds().height() != key_b.bounds().height())
    return Status::bad_input("keys of different sizes: key frame " + frame_name(frame_a) + " is " +
                             std::to_string(key_a.bounds().width()) + "x" + std::to_string(key_a.bounds().height()) +
                             ", key frame " + frame_name(frame_b) + " is " + std::to_string(key_b.bounds().width()) +
                             "x" + std::to_string(key_b.bounds().height()));
  if (Status s = start_plan(plan, frame_a, frame_b, params); !s) return s;

  std::vector<KeyLock> la, lb;
  if (Status s = split_locks(la, key_a, frame_a); !s) return s;
  if (Status s = split_locks(lb, key_b, frame_b); !s) return s;
  if (la.empty()) return Status::bad_input("key frame " + frame_name(frame_a) + " has no lock (its alpha is empty)");
  if (lb.empty()) return Status::bad_input("key frame " + frame_name(frame_b) + " has no lock (its alpha is empty)");
  std::vector<int> b_of_a;
  if (Status s = match_locks(b_of_a, la, lb, frame_a, frame_b); !s) return s;
  return build_interval_plan_from_locks(plan, std::move(la), std::move(lb), b_of_a, frame_a, frame_b, params, cache);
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
  if (Status s = start_plan(plan, frame_a, frame_b, params); !s) return s;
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
    if (Status s = rooted_skeleton(sa, la[i], root_a, params.joint_count, scale); !s)
      return Status::bad_input(lock_name(la[i], i, frame_a) + ": skeleton: " + s.message());
    SkeletonRoot root_b{rb ? std::optional<Vec2>(rb->at) : std::nullopt, anchor_b, &sa, ra != nullptr};
    if (Status s = rooted_skeleton(sb, lb[j], root_b, params.joint_count, scale); !s)
      return Status::bad_input(lock_name(lb[j], j, frame_b) + ": skeleton: " + s.message());
    if (sa.joints.size() < 2 || sb.trunk.size() < 2)
      return Status::bad_input((sa.joints.size() < 2 ? lock_name(la[i], i, frame_a) : lock_name(lb[j], j, frame_b)) +
                               " is too small for a linkage (its skeleton has under two points)");
    const skeleton::Polyline jb = skeleton::resample_at_fractions(sb.trunk, skeleton::arclength_fractions(sa.joints));

    auto lock = std::make_unique<IntervalPlan::Lock>();
    lock->key_a_joints.assign(sa.joints.begin(), sa.joints.end());
    lock->key_b_joints.assign(jb.begin(), jb.end());
    // A forked lock whose keys fork alike moves as a tree (Fig. 3-11),
    // key B's branches matched to key A's; else along its trunk.
    std::vector<int> parent;
    std::vector<double> radii = skeleton::link_radii(sa);
    if (params.forked_locks) {
      skeleton::LockTree ta, tb;
      bool matched = false;
      if (Status s = skeleton::lock_tree_joints(ta, sa); !s)
        return Status::bad_input(lock_name(la[i], i, frame_a) + ": " + s.message());
      if (!ta.branches.empty()) {
        if (Status s = skeleton::corresponding_tree(tb, matched, ta, sb, jb); !s)
          return Status::bad_input(lock_name(lb[j], j, frame_b) + ": " + s.message());
      }
      if (matched) {
        lock->key_a_joints.assign(ta.points.begin(), ta.points.end());
        lock->key_b_joints.assign(tb.points.begin(), tb.points.end());
        parent = ta.parent;
        radii = skeleton::tree_link_radii(sa, ta);
      }
    }

    if (Status s = init_lock_mesh(*lock, la[i], params.mesh_spacing); !s)
      return Status::bad_input(lock_name(la[i], i, frame_a) + ": " + s.message());
    lock->id = lock_id(i);
    {
      skeleton::Polyline outline_b;
      if (Status s = mesh_outline(outline_b, lb[j]); !s) return Status::bad_input(lock_name(lb[j], j, frame_b) + ": " + s.message());
      lock->key_b_contour = deform::resample_closed(std::vector<Vec2>(outline_b.begin(), outline_b.end()), params.mesh_spacing);
      deform::LockMesh mesh_b;
      deform::LockMeshParams mp;
      mp.spacing = params.mesh_spacing;
      if (Status s = deform::build_lock_mesh(mesh_b, outline_b, lock->key_b_joints, mp); !s)
        return Status::bad_input(lock_name(lb[j], j, frame_b) + ": mesh: " + s.message());
      if (Status s = lock->arap_b.init(mesh_b); !s)
        return Status::bad_input(lock_name(lb[j], j, frame_b) + ": ARAP: " + s.message());
      lock->key_b = std::make_shared<const KeyLock>(lb[j]);
    }

    // The simulation runs in full-resolution pixels, whatever the scale.
    hair::LockKeys keys;
    for (const Vec2& p : lock->key_a_joints) keys.key_a.push_back(p / scale);
    for (const Vec2& p : lock->key_b_joints) keys.key_b.push_back(p / scale);
    keys.parent = parent;
    hair::IntervalParams ip = params.interval;
    // featureOversample k: the same interval at k times the frame rate.
    const int k = std::max(1, params.feature_oversample);
    ip.frames = plan.frames * k;
    ip.fps = params.interval.fps * k;
    ip.head.clear();
    if (path)
      for (const Vec2& h : params.head_path) ip.head.push_back(h / scale);
    if (ip.collider)
      for (double r : radii) ip.contact_radius.push_back(r / scale);
    if (Status s = lock_impulses(ip.impulses, params.impulses, int(keys.key_a.size()) - 1, params.interval.fps,
                                 lock_name(la[i], i, frame_a));
        !s)
      return s;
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
  // The first failing lock in stacking order, on any thread count.
  if (Status s = parallel_for_each(int(la.size()), std::max(1, params.threads),
                                   [&](int i) { return build_lock(size_t(i)); });
      !s)
    return s;
  for (size_t i = 0; i < la.size(); ++i) {
    if (!built[i]) return Status::error("lock " + std::to_string(i + 1) + " was not built");
    plan.locks.push_back(std::move(built[i]));
  }
  return Status::ok();
}

namespace {

// The vertices of `arap`'s mesh (key A's, or key B's with `key_b`) with
// its handles on frame f's joints.
Status frame_vertices(std::vector<Vec2>& out, const IntervalPlan& plan, const IntervalPlan::Lock& lock, int f,
                      bool key_b = false) {
  if (f < 0 || f > plan.frames || size_t(f) >= lock.motion->joints.size())
    return Status::bad_param("frame " + std::to_string(f) + " outside the interval");
  std::vector<Vec2> handles;
  for (const Vec2& p : lock.motion->joints[size_t(f)]) handles.push_back(p * plan.scale);
  return (key_b ? lock.arap_b : lock.arap).deform(out, handles, plan.arap);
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
        over_pixel(dst.pixel(x, y), s, nc);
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

Status render_interval_frame(const IntervalPlan& plan, int f, ImageView dst, const std::function<bool()>& aborted) {
  const Roi win = dst.bounds();
  const int nc = dst.nchannels();
  if (nc != 4 && nc != 1) return Status::bad_param("destination: 4 or 1 channels");
  for (int y = win.y1; y < win.y2; ++y) std::fill(dst.pixel(win.x1, y), dst.pixel(win.x1, y) + win.width() * nc, 0.0f);
  std::vector<float> buf, buf_b;
  std::vector<char> written;
  std::vector<Vec2> verts, verts_b;
  const double weight_b = key_b_weight(f, plan.frames);
  for (const auto& lp : plan.locks) {
    if (aborted && aborted()) return Status::aborted();
    const IntervalPlan::Lock& lock = *lp;
    if (Status s = frame_vertices(verts, plan, lock, f); !s) return s;
    const bool blend = lock.key_b && weight_b > 0;
    if (blend)
      if (Status s = frame_vertices(verts_b, plan, lock, f, true); !s) return s;
    // The lock's pixels: its deformed meshes' box within the window.
    const Roi box = blend ? roi_union(deform::warped_box(verts, win), deform::warped_box(verts_b, win))
                          : deform::warped_box(verts, win);
    if (box.empty()) continue;
    const size_t w = size_t(box.width());
    deform::warp_mesh(buf, written, lock.arap.mesh(), verts, lock.key->pixels, box);
    if (blend) {
      // Premultiplied, so a mix of the two drawings is their mix.
      deform::warp_mesh(buf_b, written, lock.arap_b.mesh(), verts_b, lock.key_b->pixels, box);
      const float wb = float(weight_b), wa = 1.0f - wb;
      for (size_t i = 0; i < buf.size(); ++i) buf[i] = wa * buf[i] + wb * buf_b[i];
    }
    // Over, in stacking order.
    for (int y = box.y1; y < box.y2; ++y) {
      float* d = dst.pixel(box.x1, y);
      for (int x = 0; x < box.width(); ++x, d += nc) {
        const float* s = &buf[(size_t(y - box.y1) * w + size_t(x)) * 4];
        if (s[3] == 0 && s[0] == 0 && s[1] == 0 && s[2] == 0) continue;
        over_pixel(d, s, nc);
      }
    }
  }
  return Status::ok();
}

double key_b_weight(int f, int frames) {
  if (frames < 2) return 0;
  const double u = std::clamp((2.0 * f - frames) / double(frames), 0.0, 1.0);
  return u * u * (3 - 2 * u);
}

Status render_at_time(const IntervalPlan& plan, double t, ImageView dst, const std::function<void(int)>& draw_key,
                      const std::function<bool()>& aborted, bool clone) {
  const double a = plan.frame_a, b = plan.frame_b;
  if (t <= a || std::round(t) == a) {
    draw_key(0);
  } else if (clone) {
    return render_interval_frame(plan, std::min(plan.frames, int(std::lround(t - a))), dst, aborted);
  } else if (t >= b || std::round(t) == b) {
    draw_key(1);
  } else {
    return render_interval_frame(plan, int(std::lround(t - a)), dst, aborted);
  }
  return Status::ok();
}

std::pair<double, double> interval_around(const std::vector<double>& keys, double t) {
  if (keys.size() < 2) return {keys.empty() ? t : keys[0], keys.empty() ? t : keys[0]};
  size_t i = 0;
  while (i + 2 < keys.size() && keys[i + 1] <= t) ++i;
  return {keys[i], keys[i + 1]};
}

std::vector<double> keys_needed(const std::vector<double>& keys, double t,
                                const std::optional<std::pair<double, double>>& sequence) {
  const auto [a, b] = interval_around(keys, t);
  std::vector<double> out{a};
  if (b != a) out.push_back(b);
  if (!sequence) return out;
  for (size_t i = 0; i < keys.size(); ++i) {
    const bool touches = (i + 1 < keys.size() && keys[i + 1] >= sequence->first && keys[i] <= sequence->second) ||
                         (i > 0 && keys[i - 1] <= sequence->second && keys[i] >= sequence->first);
    if (touches && keys[i] != a && keys[i] != b) out.push_back(keys[i]);
  }
  return out;
}

void copy_key(ConstImageView key, ImageView dst) {
  const Roi& win = dst.bounds();
  const int nc = dst.nchannels();
  for (int y = win.y1; y < win.y2; ++y) {
    float* d = dst.pixel(win.x1, y);
    for (int x = win.x1; x < win.x2; ++x, d += nc) {
      const float* s = key.pixel_checked(x, y);
      if (nc == 1)
        d[0] = s ? s[3] : 0.0f;
      else
        for (int c = 0; c < 4; ++c) d[c] = s ? s[c] : 0.0f;
    }
  }
}

void alpha_to_grey(ImageView dst) {
  if (dst.nchannels() != 4) return;
  const Roi& r = dst.bounds();
  for (int y = r.y1; y < r.y2; ++y) {
    float* d = dst.pixel(r.x1, y);
    for (int x = 0; x < r.width(); ++x, d += 4) d[0] = d[1] = d[2] = d[3];
  }
}

Status interval_file_path(std::string& out, const std::string& pattern, double a) {
  // No frame token: one file per interval, named by its first key.
  FramePattern p;
  if (FramePattern::parse(p, pattern) && !p.is_sequence()) {
    out = pattern + "." + frame_name(a);
    return Status::ok();
  }
  return frame_path(out, pattern, std::lround(a), "simulationCache");
}

Status build_plan_with_file(IntervalPlan& plan, const std::string& path, IntervalCache& cache,
                            const std::function<Status(IntervalPlan&)>& build, std::vector<std::string>& warnings,
                            std::string& note) {
  std::vector<StoredInterval> stored;
  if (!path.empty()) {
    bool found = false;
    if (Status s = read_interval_file(stored, found, path); !s)
      warnings.push_back("simulationCache: " + s.message() + ": simulating again and rewriting it");
    for (const StoredInterval& e : stored) cache.insert(e.key, e.result);
  }
  const size_t before = cache.computations();
  if (Status s = build(plan); !s) return s;
  if (path.empty()) return Status::ok();
  const size_t run = cache.computations() - before;
  bool complete = stored.size() == plan.locks.size();
  for (const auto& l : plan.locks) {
    bool held = false;
    for (const StoredInterval& e : stored) held = held || e.key == l->simulation_key;
    complete = complete && held;
  }
  if (!complete) {
    std::vector<StoredInterval> out;
    for (const auto& l : plan.locks) out.push_back({l->simulation_key, l->simulation});
    if (Status s = write_interval_file(path, out); !s) return Status::bad_input("simulationCache: " + s.message());
  }
  note = "simulationCache: key frames " + frame_name(plan.frame_a) + "-" + frame_name(plan.frame_b) + ": " +
         std::to_string(run) + " of " + std::to_string(plan.locks.size()) + " simulations run, " +
         (complete ? "read from '" : "written to '") + path + "'";
  return Status::ok();
}

bool same_plan_params(const HairParams& x, const HairParams& y) {
  auto same_vec = [](const Vec2& u, const Vec2& v) { return same_bits(u.x(), v.x()) && same_bits(u.y(), v.y()); };
  auto same_impulse = [&](const ImpulseSpec& u, const ImpulseSpec& v) {
    return u.link == v.link && same_bits(u.frame, v.frame) && same_vec(u.impulse, v.impulse);
  };
  auto same_root = [&](const LockRoot& u, const LockRoot& v) {
    return u.lock == v.lock && same_bits(u.key, v.key) && u.any_key == v.any_key && same_vec(u.at, v.at);
  };
  return same_bits(x.render_scale, y.render_scale) && x.auto_anchor == y.auto_anchor && same_vec(x.anchor, y.anchor) &&
         x.joint_count == y.joint_count && x.forked_locks == y.forked_locks &&
         same_bits(x.mesh_spacing, y.mesh_spacing) &&
         x.arap_iterations == y.arap_iterations && x.feature_oversample == y.feature_oversample &&
         std::equal(x.impulses.begin(), x.impulses.end(), y.impulses.begin(), y.impulses.end(), same_impulse) &&
         std::equal(x.head_path.begin(), x.head_path.end(), y.head_path.begin(), y.head_path.end(), same_vec) &&
         std::equal(x.roots.begin(), x.roots.end(), y.roots.begin(), y.roots.end(), same_root) &&
         interval_cache_key(LockKeys{}, x.interval) == interval_cache_key(LockKeys{}, y.interval);
}

Status lock_impulses(std::vector<linkage::Impulse>& out, const std::vector<ImpulseSpec>& specs, int links,
                     double fps, const std::string& what) {
  out.clear();
  for (const ImpulseSpec& im : specs) {
    if (im.link >= links)
      return Status::bad_param("impulses: link " + std::to_string(im.link) + " but " + what + " has links 0.." +
                               std::to_string(links - 1));
    linkage::Impulse li;
    li.link = im.link;
    li.time = im.frame / fps;
    li.impulse = im.impulse;
    out.push_back(li);
  }
  return Status::ok();
}

void sample_interval_paths(HairParams& p, double a, double b, const std::function<AnimatedValues(double t)>& at) {
  p.head_path.clear();
  p.interval.forcing.clear();
  if (b - a != std::round(b - a) || b - a < 1) return;
  const int k = std::max(1, p.feature_oversample);
  const int n = int(std::lround(b - a)) * k;
  std::vector<Forcing> forcing;
  bool varies = false;
  for (int i = 0; i <= n; ++i) {
    const AnimatedValues v = at(a + double(i) / double(k));
    if (!p.auto_anchor) p.head_path.push_back(v.anchor);
    forcing.push_back(v.forcing);
    varies = varies || forcing.back() != forcing.front();
  }
  set_forcing(p.interval, forcing.front());
  if (varies) p.interval.forcing = std::move(forcing);
}

}  // namespace celfx::hair
