// SPDX-License-Identifier: Apache-2.0
#include "core/linkage/chain.h"

#include <cmath>

#include "core/linkage/sincos.h"
#include <string>

namespace celfx::linkage {

namespace {
constexpr double kPi = 3.14159265358979323846;

// The angle in (-pi, pi] equal to a modulo 2 pi.
double wrap_angle(double a) {
  a = std::remainder(a, 2 * kPi);
  return a <= -kPi ? a + 2 * kPi : a;
}
}  // namespace

LinkInertia cylinder_link_inertia(double length, double radius, double density) {
  LinkInertia li;
  li.mass = density * kPi * radius * radius * length;
  li.inertia = li.mass * length * length / 12.0;
  return li;
}

bool LinkTree::is_serial() const {
  for (size_t i = 0; i < parent.size(); ++i)
    if (parent[i] != int(i) - 1) return false;
  return true;
}

Status make_cylinder_tree(LinkTree& tree, const std::vector<double>& lengths, const std::vector<int>& parent,
                          double radius, double density) {
  if (lengths.empty()) return Status::bad_input("make_cylinder_tree: lengths: a linkage needs at least one link");
  if (parent.size() != lengths.size())
    return Status::bad_input("make_cylinder_tree: parent: " + std::to_string(parent.size()) + " parents for " +
                             std::to_string(lengths.size()) + " links");
  if (!(radius > 0) || !(density > 0) || !std::isfinite(radius) || !std::isfinite(density))
    return Status::bad_param("make_cylinder_tree: radius and density must be positive");
  for (size_t i = 0; i < parent.size(); ++i)
    if (parent[i] < -1 || parent[i] >= int(i))
      return Status::bad_input("make_cylinder_tree: parent: link " + std::to_string(i) + " hangs from " +
                               std::to_string(parent[i]) + " (must be -1 or an earlier link)");
  tree = LinkTree{};
  for (size_t i = 0; i < lengths.size(); ++i) {
    if (!(lengths[i] > 0) || !std::isfinite(lengths[i]))
      return Status::bad_input("make_cylinder_tree: lengths: link " + std::to_string(i) + " has length " +
                               std::to_string(lengths[i]));
    const LinkInertia li = cylinder_link_inertia(lengths[i], radius, density);
    tree.length.push_back(lengths[i]);
    tree.mass.push_back(li.mass);
    tree.inertia.push_back(li.inertia);
  }
  tree.parent = parent;
  return Status::ok();
}

Status make_cylinder_chain(LinkTree& tree, const std::vector<double>& lengths, double radius, double density) {
  if (lengths.empty()) return Status::bad_input("make_cylinder_chain: a chain needs at least one link");
  std::vector<int> parent(lengths.size());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = int(i) - 1;
  return make_cylinder_tree(tree, lengths, parent, radius, density);
}

std::vector<Vec2> joint_positions(const LinkTree& tree, const BaseState& base, const Eigen::VectorXd& q) {
  const size_t n = size_t(tree.size());
  std::vector<Vec2> p;
  p.reserve(n + 1);
  p.push_back(base.position);
  // theta[i]: link i's absolute angle; for a serial chain the running sum
  // base angle + q(0) + ... + q(i), added in the same order as ever.
  std::vector<double> theta(n);
  for (size_t i = 0; i < n; ++i) {
    const int par = tree.parent[i];
    theta[i] = (par < 0 ? base.angle : theta[size_t(par)]) + q(Eigen::Index(i));
    const SinCos sc = sincos_of(theta[i]);
    p.push_back(p[size_t(par + 1)] + tree.length[i] * Vec2(sc.c, sc.s));
  }
  return p;
}

Status tree_from_joints(LinkTree& tree, Eigen::VectorXd& q, const std::vector<Vec2>& points,
                        const std::vector<int>& parent, double base_angle, double radius, double density) {
  if (points.size() < 2) return Status::bad_input("tree_from_joints: points: a linkage needs two or more points");
  if (parent.size() + 1 != points.size())
    return Status::bad_input("tree_from_joints: parent: " + std::to_string(parent.size()) + " parents for " +
                             std::to_string(points.size()) + " points (needs one fewer)");
  const size_t n = parent.size();
  for (size_t i = 0; i < n; ++i)
    if (parent[i] < -1 || parent[i] >= int(i))
      return Status::bad_input("tree_from_joints: parent: link " + std::to_string(i) + " hangs from " +
                               std::to_string(parent[i]) + " (must be -1 or an earlier link)");
  std::vector<double> lengths(n), theta(n);
  q.resize(Eigen::Index(n));
  for (size_t i = 0; i < n; ++i) {
    const size_t from = size_t(parent[i] + 1);
    const Vec2 d = points[i + 1] - points[from];
    const double len = d.norm();
    if (!(len > 0)) return Status::bad_input("tree_from_joints: points " + std::to_string(from) + " and " +
                                             std::to_string(i + 1) + " coincide");
    lengths[i] = len;
    theta[i] = std::atan2(d.y(), d.x());
    q(Eigen::Index(i)) = wrap_angle(theta[i] - (parent[i] < 0 ? base_angle : theta[size_t(parent[i])]));
  }
  return make_cylinder_tree(tree, lengths, parent, radius, density);
}

Status chain_from_joints(LinkTree& tree, Eigen::VectorXd& q, const std::vector<Vec2>& joints, double base_angle,
                         double radius, double density) {
  if (joints.size() < 2) return Status::bad_input("chain_from_joints: a chain needs two or more joints");
  std::vector<int> parent(joints.size() - 1);
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = int(i) - 1;
  return tree_from_joints(tree, q, joints, parent, base_angle, radius, density);
}

}  // namespace celfx::linkage
