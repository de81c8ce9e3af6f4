// SPDX-License-Identifier: Apache-2.0
#include "core/linkage/collider.h"

namespace celfx::linkage {

std::vector<char> contact_exemptions(const LinkTree& chain, const ChainKinematics& k, const Vec2& base_position,
                                     const std::vector<double>& radius, const Collider& collider, double t) {
  std::vector<char> exempt(size_t(chain.size()) * kContactSamples, 0);
  Vec2 g;
  for (size_t i = 0; i < size_t(chain.size()); ++i)
    for (int s = 0; s < kContactSamples; ++s)
      exempt[i * kContactSamples + size_t(s)] =
          collider.distance(contact_sample(k, chain, base_position, i, s), t, g) < radius[i];
  return exempt;
}

void add_contact_forces(std::vector<Force>& f, const LinkTree& chain, const ChainKinematics& k,
                        const Vec2& base_position, const std::vector<double>& radius, const Collider& collider,
                        double t, double h, const std::vector<char>& exempt) {
  const double omega = kContactOmega / h;
  for (size_t i = 0; i < size_t(chain.size()); ++i) {
    const double m = chain.mass[i] / kContactSamples;
    const double stiffness = m * omega * omega, damping = 2 * kContactDamping * m * omega;
    for (int s = 0; s < kContactSamples; ++s) {
      if (!exempt.empty() && exempt[i * kContactSamples + size_t(s)]) continue;
      const Vec2 p = contact_sample(k, chain, base_position, i, s);
      Vec2 g;
      const double d = collider.distance(p, t, g);
      if (!(d < radius[i])) continue;
      const double gn = g.norm();
      if (!(gn > 0)) continue;
      const Vec2 n = g / gn;
      const Vec2 rel = p - base_position;  // the frame of k
      const double vn = point_velocity(k.velocity[i], rel).dot(n);
      const double push = stiffness * (radius[i] - d) - damping * vn;
      if (push > 0) f[i] += force_at(push * n, rel);
    }
  }
}

}  // namespace celfx::linkage
