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

Status make_cylinder_chain(SerialChain& chain, const std::vector<double>& lengths, double radius, double density) {
  if (lengths.empty()) return Status::bad_input("make_cylinder_chain: a chain needs at least one link");
  if (!(radius > 0) || !(density > 0) || !std::isfinite(radius) || !std::isfinite(density))
    return Status::bad_param("make_cylinder_chain: radius and density must be positive");
  chain = SerialChain{};
  for (size_t i = 0; i < lengths.size(); ++i) {
    if (!(lengths[i] > 0) || !std::isfinite(lengths[i]))
      return Status::bad_input("make_cylinder_chain: link " + std::to_string(i) + " has length " +
                               std::to_string(lengths[i]));
    const LinkInertia li = cylinder_link_inertia(lengths[i], radius, density);
    chain.length.push_back(lengths[i]);
    chain.mass.push_back(li.mass);
    chain.inertia.push_back(li.inertia);
  }
  return Status::ok();
}

std::vector<Vec2> joint_positions(const SerialChain& chain, const BaseState& base, const Eigen::VectorXd& q) {
  std::vector<Vec2> p;
  p.reserve(size_t(chain.size()) + 1);
  p.push_back(base.position);
  double theta = base.angle;
  for (int i = 0; i < chain.size(); ++i) {
    theta += q(i);
    const SinCos sc = sincos_of(theta);
    p.push_back(p.back() + chain.length[size_t(i)] * Vec2(sc.c, sc.s));
  }
  return p;
}

Status chain_from_joints(SerialChain& chain, Eigen::VectorXd& q, const std::vector<Vec2>& joints, double base_angle,
                         double radius, double density) {
  if (joints.size() < 2) return Status::bad_input("chain_from_joints: a chain needs two or more joints");
  std::vector<double> lengths;
  q.resize(Eigen::Index(joints.size() - 1));
  double prev = base_angle;
  for (size_t i = 0; i + 1 < joints.size(); ++i) {
    const Vec2 d = joints[i + 1] - joints[i];
    const double len = d.norm();
    if (!(len > 0)) return Status::bad_input("chain_from_joints: joints " + std::to_string(i) + " and " +
                                             std::to_string(i + 1) + " coincide");
    lengths.push_back(len);
    const double theta = std::atan2(d.y(), d.x());
    q(Eigen::Index(i)) = wrap_angle(theta - prev);
    prev = theta;
  }
  return make_cylinder_chain(chain, lengths, radius, density);
}

}  // namespace celfx::linkage
