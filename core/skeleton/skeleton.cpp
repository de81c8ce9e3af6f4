// SPDX-License-Identifier: Apache-2.0
#include "core/skeleton/skeleton.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <utility>

#include "core/skeleton/distance_transform.h"
#include "core/skeleton/skeleton_graph.h"
#include "core/skeleton/skeleton_growing.h"

namespace celfx::skeleton {

namespace {

// The root is the end whose first tenth of the trunk is thicker.
constexpr double kRootProbeFraction = 0.1;

Status check_params(const SkeletonParams& p) {
  if (p.partition_vertices < 3)
    return Status::bad_param("extract_skeleton: partition_vertices must be >= 3, not " +
                             std::to_string(p.partition_vertices));
  if (!(p.prune_area_loss >= 0 && p.prune_area_loss <= 1))
    return Status::bad_param("extract_skeleton: prune_area_loss must lie in [0, 1]");
  if (p.joint_count < 2)
    return Status::bad_param("extract_skeleton: joint_count must be >= 2, not " + std::to_string(p.joint_count));
  return Status::ok();
}

// DCE keeps sharp turns however close together they are; a link shorter
// than this fraction of the mean link (a thinning hook at a blunt end, say)
// is merged, and the count made up by splitting the longest links.
constexpr double kMinLinkFraction = 0.5;

// Indices into `trunk` (increasing, first and last kept) respaced so that no
// link is shorter than kMinLinkFraction of the mean, keeping their number.
std::vector<int> respace_joints(std::vector<int> idx, const Polyline& trunk) {
  if (idx.size() < 3) return idx;
  const size_t count = idx.size();
  const double min_link = kMinLinkFraction * polyline_length(trunk) / double(count - 1);
  auto dist = [&](int a, int b) { return (trunk[size_t(a)] - trunk[size_t(b)]).norm(); };
  // Each pass removes one joint, or splits one link; at most 2 * count passes
  // are needed, the bound guards against cycling.
  for (size_t pass = 0; pass < 4 * count; ++pass) {
    size_t shortest = 0;
    double dmin = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k + 1 < idx.size(); ++k)
      if (dist(idx[k], idx[k + 1]) < dmin) {
        dmin = dist(idx[k], idx[k + 1]);
        shortest = k;
      }
    if (idx.size() == count && dmin >= min_link) break;
    if (idx.size() == count) {
      // Drop the interior end of the short link (the later one on a tie).
      const size_t drop = shortest + 1 == idx.size() - 1 ? shortest : shortest + 1;
      if (drop == 0) break;
      idx.erase(idx.begin() + std::ptrdiff_t(drop));
    } else {
      // Split the longest link at its middle trunk cell.
      size_t longest = 0;
      double dmax = -1;
      for (size_t k = 0; k + 1 < idx.size(); ++k)
        if (idx[k + 1] - idx[k] >= 2 && dist(idx[k], idx[k + 1]) > dmax) {
          dmax = dist(idx[k], idx[k + 1]);
          longest = k;
        }
      if (dmax < 0) break;
      idx.insert(idx.begin() + std::ptrdiff_t(longest + 1), (idx[longest] + idx[longest + 1]) / 2);
      if (dist(idx[longest], idx[longest + 1]) < min_link) break;  // the trunk is too short to do better
    }
  }
  return idx;
}

// The medial axis stops short of a lock's ends, and at a blunt end (the cut
// root) it forks to the two corners, of which DSE keeps one, differently
// in two keys. So each end is re-aimed: the trunk within kEndSkip times
// the largest radius near that end is dropped, and replaced by the
// straight continuation of the next stretch (kEndFit radii long, fitted by
// its principal direction) out to the shape's boundary. Both keys of a lock
// then end on the same edge, a pixel inside it. (Near-end radii: those
// within the trunk's first kEndProbe of its length.)
constexpr double kEndSkip = 1.5;
constexpr double kEndFit = 3.0;
constexpr double kEndProbe = 0.15;
// The re-aimed end is walked in steps of this many pixels, while its cell
// is at least kEndInset from the contour's cell centres (so the end lies
// strictly inside the contour polygon, as a mesh handle must).
constexpr double kEndStep = 0.5;
constexpr double kEndInset = 1.0;
// Trunk smoothing: passes of a (2 h + 1)-point moving average, ends fixed,
// so that DCE sees the lock's bends rather than the pixel staircase.
constexpr int kSmoothPasses = 2;
constexpr int kSmoothHalfWidth = 2;

void reaim_front(Polyline& trunk, std::vector<double>& radius, const MaskGrid& shape,
                 const std::vector<double>& cell_radius) {
  const size_t n = trunk.size();
  if (n < 4) return;
  std::vector<double> arc(n, 0.0);
  for (size_t k = 1; k < n; ++k) arc[k] = arc[k - 1] + (trunk[k] - trunk[k - 1]).norm();
  const double total = arc.back();
  double rmax = 0;
  for (size_t k = 0; k < n && arc[k] <= kEndProbe * total; ++k) rmax = std::max(rmax, radius[k]);
  const double a = std::min(kEndSkip * rmax, total / 3), b = std::min(a + kEndFit * std::max(rmax, 1.0), total / 2);
  const size_t ia = size_t(std::lower_bound(arc.begin(), arc.end(), a) - arc.begin());
  const size_t ib = size_t(std::lower_bound(arc.begin(), arc.end(), b) - arc.begin());
  if (ib >= n || ib < ia + 2) return;
  // Principal direction of trunk[ia..ib], pointing to the front.
  Vec2 mean = Vec2::Zero();
  for (size_t k = ia; k <= ib; ++k) mean += trunk[k];
  mean /= double(ib - ia + 1);
  double sxx = 0, sxy = 0, syy = 0;
  for (size_t k = ia; k <= ib; ++k) {
    const Vec2 d = trunk[k] - mean;
    sxx += d.x() * d.x();
    sxy += d.x() * d.y();
    syy += d.y() * d.y();
  }
  const double angle = 0.5 * std::atan2(2 * sxy, sxx - syy);
  Vec2 dir(std::cos(angle), std::sin(angle));
  if (dir.dot(trunk[ia] - trunk[ib]) < 0) dir = -dir;
  auto cell_of = [&](const Vec2& p, int& i, int& j) {
    i = int(std::floor(p.x() - shape.x0));
    j = int(std::floor(p.y() - shape.y0));
    return shape.at(i, j);
  };
  Polyline ext;
  std::vector<double> ext_r;
  for (int step = 1;; ++step) {
    const Vec2 q = trunk[ia] + (step * kEndStep) * dir;
    int i = 0, j = 0;
    if (!cell_of(q, i, j) || cell_radius[size_t(j) * size_t(shape.width) + size_t(i)] < kEndInset + 0.5) break;
    if (step % 2 == 0) {  // one point per pixel of length
      ext.push_back(q);
      ext_r.push_back(cell_radius[size_t(j) * size_t(shape.width) + size_t(i)]);
    }
  }
  Polyline t(ext.rbegin(), ext.rend());
  std::vector<double> r(ext_r.rbegin(), ext_r.rend());
  t.insert(t.end(), trunk.begin() + std::ptrdiff_t(ia), trunk.end());
  r.insert(r.end(), radius.begin() + std::ptrdiff_t(ia), radius.end());
  trunk = std::move(t);
  radius = std::move(r);
}

// The tip carried on along the lock's centre line (SkeletonParams::
// tip_width): from the trunk's end, a step of kTipStep px along its
// direction, then the point moved across it to the alpha-weighted centre of
// the cross-section there (bilinear alpha over +-kTipReach px, a line of
// kTipSamples), while that cross-section holds tip_width px of ink. The
// ink across a lock and its centre are what a box filter keeps (a proxy's
// pixels average it), so the end found on a proxy's alpha is the one found
// at full size; a thresholded mask's width, which moves by whole pixels
// along a slowly tapering tail, is not.
constexpr double kTipStep = 1.0;
constexpr double kTipReach = 6.0;
constexpr int kTipSamples = 49;
constexpr int kTipMaxSteps = 4096;

double bilinear(ConstImageView img, int channel, const Vec2& p) { return sample_bilinear(img, channel, p.x(), p.y()); }

// The ink across the lock at `q` (alpha summed along the normal of `dir`,
// pixels) and its centre's offset along that normal.
std::pair<double, double> cross_section(ConstImageView alpha, int channel, const Vec2& q, const Vec2& dir) {
  const Vec2 nrm(-dir.y(), dir.x());
  const double dt = 2 * kTipReach / (kTipSamples - 1);
  double ink = 0, moment = 0;
  for (int k = 0; k < kTipSamples; ++k) {
    const double t = -kTipReach + k * dt;
    const double a = bilinear(alpha, channel, q + t * nrm) * dt;
    ink += a;
    moment += a * t;
  }
  return {ink, ink > 0 ? moment / ink : 0.0};
}

void march_tip(Polyline& trunk, std::vector<double>& radius, ConstImageView alpha, int channel, double tip_width) {
  auto end_direction = [&trunk]() {
    const Vec2 d = trunk.back() - trunk[trunk.size() - 4];
    return d.norm() < 1e-9 ? Vec2(0, 0) : Vec2(d.normalized());
  };
  if (trunk.size() < 4) return;
  // An end already past where the ink is tip_width wide is cut back to it.
  while (trunk.size() > 4) {
    const Vec2 d = end_direction();
    if (d.isZero() || cross_section(alpha, channel, trunk.back(), d).first >= tip_width) break;
    trunk.pop_back();
    radius.pop_back();
  }
  Vec2 dir = end_direction();
  if (dir.isZero()) return;
  // The end on the centre of its cross-section, then on along the lock.
  const auto [ink0, off0] = cross_section(alpha, channel, trunk.back(), dir);
  if (ink0 >= tip_width) trunk.back() += off0 * Vec2(-dir.y(), dir.x());
  Vec2 p = trunk.back();
  for (int step = 0; step < kTipMaxSteps; ++step) {
    const Vec2 q = p + kTipStep * dir;
    const auto [ink, off] = cross_section(alpha, channel, q, dir);
    if (ink < tip_width) break;
    const Vec2 next = q + off * Vec2(-dir.y(), dir.x());
    const Vec2 d = next - p;
    if (d.norm() < 1e-9) break;
    dir = (0.5 * dir + 0.5 * d.normalized()).normalized();  // damped: one noisy section does not turn it
    p = next;
    trunk.push_back(p);
    radius.push_back(0.5 * ink);
  }
}

// A root on the contour (SkeletonParams::root_on_contour) refined on the
// alpha: from the nearest boundary cell's centre `c`, the point of the
// alpha's 0.5 line nearest `anchor` (Newton steps onto the line along the
// gradient, then along its tangent to the anchor's foot), half a pixel
// inside it as a boundary cell's centre is. The cell centre moves by whole
// pixels with the drawing's sampling (2.2 px between a key and its proxy),
// the line does not. `c` itself when the alpha has no usable line there.
Vec2 refine_root_on_alpha(const Vec2& c, const Vec2& anchor, ConstImageView alpha, int channel) {
  auto value_at = [&](double x, double y) { return bilinear(alpha, channel, Vec2(x, y)) - 0.5; };
  auto gradient = [&](const Vec2& q) {
    const double h = 0.25, x = q.x(), y = q.y();
    const double gx = (value_at(x + h, y) - value_at(x - h, y)) / (2 * h);
    const double gy = (value_at(x, y + h) - value_at(x, y - h)) / (2 * h);
    return Vec2(gx, gy);
  };
  // q moved onto the 0.5 line along the gradient; false when it does not get there.
  auto onto_line = [&](Vec2& q) {
    for (int k = 0; k < 8; ++k) {
      const Vec2 g = gradient(q);
      if (g.squaredNorm() < 1e-6) return false;
      Vec2 d = (value_at(q.x(), q.y()) / g.squaredNorm()) * g;
      if (d.norm() > 0.5) d *= 0.5 / d.norm();
      q -= d;
    }
    return std::abs(value_at(q.x(), q.y())) < 0.01;
  };
  Vec2 p = c;
  if (!onto_line(p)) return c;
  for (int it = 0; it < 32; ++it) {
    const Vec2 n = gradient(p).normalized(), t(-n.y(), n.x());
    double along = t.dot(anchor - p);
    along = std::clamp(along, -0.5, 0.5);
    bool moved = false;
    for (int half = 0; half < 6 && !moved; ++half, along *= 0.5) {
      Vec2 q = p + along * t;
      if (onto_line(q) && (q - anchor).norm() < (p - anchor).norm() - 1e-4) {
        p = q;
        moved = true;
      }
    }
    if (!moved) break;
  }
  if ((p - c).norm() > 3) return c;
  const Vec2 g = gradient(p);
  return g.squaredNorm() < 1e-6 ? c : Vec2(p + 0.5 * g.normalized());
}

void smooth_polyline(Polyline& p) {
  const int n = int(p.size());
  for (int pass = 0; pass < kSmoothPasses; ++pass) {
    const Polyline src = p;
    for (int k = 1; k + 1 < n; ++k) {
      // The window shrinks near the ends so that it stays centred.
      const int h = std::min({kSmoothHalfWidth, k, n - 1 - k});
      Vec2 sum = Vec2::Zero();
      for (int d = -h; d <= h; ++d) sum += src[size_t(k + d)];
      p[size_t(k)] = sum / double(2 * h + 1);
    }
  }
}

double mean_radius(const std::vector<double>& r, size_t from, size_t to) {
  double s = 0;
  for (size_t k = from; k < to; ++k) s += r[k];
  return to > from ? s / double(to - from) : 0.0;
}

// The trunk re-rooted at `root`: cut at its point nearest the root (the
// first of equals), the root joined to it by a straight run of points about
// a pixel apart (a root within half a pixel of it replaces it).
int reroot_trunk(Polyline& trunk, std::vector<double>& radius, const Vec2& root) {
  if (trunk.empty()) return 0;
  size_t k = 0;
  for (size_t i = 1; i < trunk.size(); ++i)
    if ((trunk[i] - root).squaredNorm() < (trunk[k] - root).squaredNorm()) k = i;
  const double off = (trunk[k] - root).norm();
  // A root off the trunk (a corner of a cut end) joins it as far along as
  // it is off it: the first link leans into the lock instead of standing
  // across it as a short stub.
  if (off >= 0.5)
    for (double along = 0; k + 2 < trunk.size() && along < off; ++k) along += (trunk[k + 1] - trunk[k]).norm();
  const int joins = int(k);
  const double gap = (trunk[k] - root).norm();
  Polyline t;
  std::vector<double> r;
  const double rk = k < radius.size() ? radius[k] : 0.0;
  if (gap < 0.5) {
    t.push_back(root);
    r.push_back(rk);
    ++k;
  } else {
    const int steps = std::max(1, int(std::lround(gap)));
    for (int s = 0; s < steps; ++s) {
      t.push_back(root + (double(s) / steps) * (trunk[k] - root));
      r.push_back(rk);
    }
  }
  t.insert(t.end(), trunk.begin() + std::ptrdiff_t(k), trunk.end());
  if (k <= radius.size()) r.insert(r.end(), radius.begin() + std::ptrdiff_t(std::min(k, radius.size())), radius.end());
  trunk = std::move(t);
  radius = std::move(r);
  return joins;
}

// The unit direction of `p` at index i (towards its end), over a few points.
Vec2 direction_at(const Polyline& p, size_t i) {
  if (p.size() < 2) return Vec2(0, -1);
  const size_t a = i >= 2 ? i - 2 : 0, b = std::min(p.size() - 1, i + 3);
  Vec2 d = p[b] - p[a];
  if (d.norm() < 1e-9) d = p.back() - p.front();
  return d.norm() < 1e-9 ? Vec2(0, -1) : Vec2(d.normalized());
}

// Index and point at arclength fraction f of p.
std::pair<size_t, Vec2> at_fraction(const Polyline& p, double f) {
  const double total = polyline_length(p);
  double walked = 0;
  for (size_t i = 1; i < p.size(); ++i) {
    const double l = (p[i] - p[i - 1]).norm();
    if (walked + l >= f * total && l > 0) return {i - 1, p[i - 1] + ((f * total - walked) / l) * (p[i] - p[i - 1])};
    walked += l;
  }
  return {p.empty() ? 0 : p.size() - 1, p.empty() ? Vec2(0, 0) : p.back()};
}

}  // namespace

Vec2 corresponding_root(const Skeleton& a, const Skeleton& b) {
  const Polyline& ta = a.grown_trunk.empty() ? a.trunk : a.grown_trunk;
  if (ta.empty() || b.trunk.empty()) return b.trunk.empty() ? a.root : b.trunk.front();
  const size_t ja = std::min(size_t(std::max(0, a.root_joins)), ta.size() - 1);
  double along = 0;
  for (size_t i = 1; i <= ja; ++i) along += (ta[i] - ta[i - 1]).norm();
  const double total = polyline_length(ta);
  const double f = total > 0 ? along / total : 0.0;
  const Vec2 ua = direction_at(ta, ja), na(-ua.y(), ua.x());
  const Vec2 off = a.root - ta[ja];
  const auto [jb, pb] = at_fraction(b.trunk, f);
  const Vec2 ub = direction_at(b.trunk, jb), nb(-ub.y(), ub.x());
  return pb + off.dot(ua) * ub + off.dot(na) * nb;
}

namespace {
Status extract(Skeleton& out, const MaskGrid& grid, const SkeletonParams& params, const ConstImageView* alpha,
               int channel);
}

Status extract_skeleton(Skeleton& out, ConstImageView mask, int channel, const SkeletonParams& params) {
  MaskGrid grid;
  if (Status s = mask_grid_from_image(grid, mask, channel); !s) return s;
  return extract(out, grid, params, &mask, channel);
}

Status extract_skeleton(Skeleton& out, const Polyline& contour, const SkeletonParams& params) {
  MaskGrid grid;
  if (Status s = mask_grid_from_polygon(grid, contour); !s) return s;
  return extract_skeleton(out, grid, params);
}

Status extract_skeleton(Skeleton& out, const MaskGrid& grid, const SkeletonParams& params) {
  return extract(out, grid, params, nullptr, 0);
}

namespace {
Status extract(Skeleton& out, const MaskGrid& grid, const SkeletonParams& params, const ConstImageView* alpha,
               int channel) {
  out = Skeleton{};
  if (Status s = check_params(params); !s) return s;
  // 1. The lock: its largest component, filled, and its boundary cells.
  MaskGrid shape;
  std::vector<std::array<int, 2>> cells;
  if (Status s = outer_contour(out.contour, cells, shape, grid); !s) return s;
  const int w = shape.width, h = shape.height;
  const size_t n = size_t(w) * size_t(h);

  // 2. Contour partition by DCE (eq. 3-10).
  DceParams dp;
  dp.min_vertices = params.partition_vertices;
  dp.stop_when_convex = true;
  out.contour_partition = discrete_curve_evolution(out.contour, true, dp).kept;

  // 3. EDT to the contour cells, with each cell's nearest contour cell.
  std::vector<unsigned char> seed(n, 0);
  std::vector<int> segment(n, -1);
  const std::vector<int>& part = out.contour_partition;
  for (size_t k = 0; k < cells.size(); ++k) {
    const size_t c = size_t(cells[k][1]) * size_t(w) + size_t(cells[k][0]);
    if (seed[c]) continue;  // a cell the contour passes twice keeps its first segment
    seed[c] = 1;
    // Segment s runs from partition vertex s up to vertex s + 1; the part
    // before the first vertex closes the last segment.
    const auto it = std::upper_bound(part.begin(), part.end(), int(k));
    segment[c] = it == part.begin() ? int(part.size()) - 1 : int(it - part.begin()) - 1;
  }
  const FeatureTransform ft = euclidean_feature_transform(seed, w, h);

  // 4. Growing from the EDT maximum.
  GrowingInput gi;
  gi.shape = &shape;
  gi.transform = &ft;
  gi.segment_of_cell = &segment;
  CellSet skel = grow_skeleton(gi);

  // 5. DSE pruning. A disk reaches the edge of the cells that bound it.
  std::vector<double> radius(n, 0.0);
  for (size_t c = 0; c < n; ++c) radius[c] = shape.inside[c] ? ft.distance[c] + 0.5 : 0.0;
  DseParams sp;
  sp.max_area_loss = params.prune_area_loss;
  discrete_skeleton_evolution(skel, shape, radius, sp, &out.pruning);
  out.branches = trace_branches(skel, shape);

  // 6. The trunk, root first.
  std::vector<int> path = longest_path(skel, w, h);
  if (path.empty()) {
    // A shape too thin to have a ridge: its EDT maximum alone.
    size_t best = 0;
    for (size_t c = 0; c < n; ++c)
      if (shape.inside[c] && ft.distance[c] > ft.distance[best]) best = c;
    path.push_back(int(best));
  }
  auto centre = [&](int c) { return shape.centre(c % w, c / w); };
  bool flip = false;
  std::optional<Vec2> root = params.root;
  if (root && params.root_on_contour && !out.contour.empty()) {
    size_t best = 0;
    for (size_t i = 1; i < out.contour.size(); ++i)
      if ((out.contour[i] - *root).squaredNorm() < (out.contour[best] - *root).squaredNorm()) best = i;
    root = out.contour[best];
    if (alpha && params.root_on_alpha) root = refine_root_on_alpha(*root, *params.root, *alpha, channel);
  }
  const std::optional<Vec2> hint = root ? root : params.root_hint;
  if (hint) {
    flip = (centre(path.back()) - *hint).norm() < (centre(path.front()) - *hint).norm();
  } else {
    std::vector<double> r;
    for (int c : path) r.push_back(radius[size_t(c)]);
    const size_t probe = std::max<size_t>(1, size_t(double(r.size()) * kRootProbeFraction));
    flip = mean_radius(r, r.size() - probe, r.size()) > mean_radius(r, 0, probe);
  }
  if (flip) std::reverse(path.begin(), path.end());
  for (int c : path) {
    out.trunk.push_back(centre(c));
    out.trunk_radius.push_back(radius[size_t(c)]);
  }
  // Both ends re-aimed out to the boundary, then the staircase smoothed.
  for (int end = 0; end < 2; ++end) {
    reaim_front(out.trunk, out.trunk_radius, shape, radius);
    std::reverse(out.trunk.begin(), out.trunk.end());
    std::reverse(out.trunk_radius.begin(), out.trunk_radius.end());
  }
  if (alpha && params.tip_width > 0) march_tip(out.trunk, out.trunk_radius, *alpha, channel, params.tip_width);
  smooth_polyline(out.trunk);
  if (root) {
    out.grown_trunk = out.trunk;
    out.root_joins = reroot_trunk(out.trunk, out.trunk_radius, *root);
  }
  out.root = out.trunk.front();

  // 7. The joints: DCE of the open trunk.
  DceParams jp;
  jp.min_vertices = params.joint_count;
  out.joint_trunk_index = respace_joints(discrete_curve_evolution(out.trunk, false, jp).kept, out.trunk);
  for (int k : out.joint_trunk_index) out.joints.push_back(out.trunk[size_t(k)]);
  return Status::ok();
}
}  // namespace

std::vector<double> link_radii(const Skeleton& s) {
  std::vector<double> r;
  for (size_t j = 0; j + 1 < s.joint_trunk_index.size(); ++j) {
    const int a = std::max(0, s.joint_trunk_index[j]);
    const int b = std::min(int(s.trunk_radius.size()) - 1, s.joint_trunk_index[j + 1]);
    double sum = 0;
    int n = 0;
    for (int k = a; k <= b; ++k, ++n) sum += s.trunk_radius[size_t(k)];
    r.push_back(n > 0 ? sum / n : 0.0);
  }
  return r;
}

}  // namespace celfx::skeleton
