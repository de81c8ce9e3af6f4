// SPDX-License-Identifier: Apache-2.0
#pragma once
// Contact with a collider: the head and body a lock must not enter (thesis
// §3.1.35, "hair to head and hair to body collision detection"), as a
// penalty force on the links.
//
// The thesis names the collision and gives no method; the choice made here:
//  - Each link is a capsule of radius r about its axis (the lock's own
//    half-width there, core/hair; the chain's cylinder radius when none is
//    given). It is
//    sampled at kContactSamples points along its length (the outboard end
//    included, the inboard end being the parent's outboard end); a sample
//    whose signed distance d to the collider is below r is in contact.
//  - A sample in contact gets a force along the collider's outward normal,
//    k (r - d) - c v_n (never pulling inwards), v_n its velocity along the
//    normal. k and c are those of a spring of angular frequency
//    kContactOmega / h and damping ratio kContactDamping on the sample's
//    share of its link's mass: stiff enough that a sample meeting the
//    collider at 600 px/s goes about 1 px into the capsule (r is 2 px by
//    default, so the joints stay outside the matte), and stable under the
//    simulator's explicit treatment of external forces (the effective mass
//    of a chain point is no less than about a quarter of its link's, which
//    keeps omega h under 1).
//  - Samples that are inside at the start (the key drawn over the head: a
//    root in the scalp, a fringe over the forehead) are exempt for the
//    whole run (contact_exemptions): the drawing says they overlap, and
//    pushing them out would move the key itself.
//
// The collider is given as a signed distance in world pixels (negative
// inside) and its gradient, at any time: core/hair/matte_collider.h builds
// one from a matte per frame.

#include <vector>

#include "core/linkage/chain.h"
#include "core/linkage/kinematics.h"

namespace celfx::linkage {

class Collider {
 public:
  virtual ~Collider() = default;
  /// The signed distance (px, negative inside) from world point p to the
  /// collider's boundary at time t (seconds, the simulation's), and its
  /// gradient (the outward normal where the distance is exact). A point
  /// far outside may get any distance above the contact range with a zero
  /// gradient.
  virtual double distance(const Vec2& p, double t, Vec2& gradient) const = 0;
};

/// Samples per link (along its length, at (s + 1) / kContactSamples).
constexpr int kContactSamples = 2;
/// The contact spring's omega h and damping ratio (see above).
constexpr double kContactOmega = 0.5;
constexpr double kContactDamping = 0.5;

/// World position of sample s (0 .. kContactSamples - 1) of link i.
inline Vec2 contact_sample(const ChainKinematics& k, const LinkTree& chain, const Vec2& base_position, size_t i,
                           int s) {
  return base_position + k.joint[i] + (double(s + 1) / kContactSamples) * chain.length[i] * k.direction[i];
}

/// Per sample (link-major, chain.size() x kContactSamples), whether it is
/// in contact (distance below its link's `radius`, one per link) in state
/// `k` at time t: the samples to exempt (OR it with another state's to
/// exempt both).
std::vector<char> contact_exemptions(const LinkTree& chain, const ChainKinematics& k, const Vec2& base_position,
                                     const std::vector<double>& radius, const Collider& collider, double t);

/// Adds the contact forces of the samples not `exempt` (empty: none) to f
/// (spatial forces in the frame of `k`, whose link velocities are world
/// velocities), for capsule radii `radius` (one per link) and the step h.
void add_contact_forces(std::vector<Force>& f, const LinkTree& chain, const ChainKinematics& k,
                        const Vec2& base_position, const std::vector<double>& radius, const Collider& collider,
                        double t, double h, const std::vector<char>& exempt);

}  // namespace celfx::linkage
