// SPDX-License-Identifier: Apache-2.0
#pragma once
// Reference angles (thesis §3.1.23): the motion data of a reference lock.
//
// The linkage is fitted ONCE, on the first frame: its joints are that
// frame's skeleton joints (core/skeleton, DCE of the trunk), kept as
// arc-length fractions s_0 = 0 < s_1 < ... < s_n = 1 of the trunk and as
// link lengths. Frame t's chain is the same chain laid on frame t's trunk:
// the joints are that trunk's points at the fractions s_j
// (skeleton::resample_at_fractions), and the angles are
//
//   theta_j(t) = atan2(p_{j+1} - p_j),   j = 0 .. n-1   (absolute, radians)
//
// unwrapped in time (each within pi of the previous frame's), so a lock that
// swings past +-pi does not jump by 2 pi. Shapes: n links, n + 1 joints,
// F frames; angles[t] has n entries.
//
// A frame without a trunk (the lock left the picture, was occluded, or its
// matte was empty) holds the previous frame's angles and adds a warning
// naming the frame: the acceleration there is then what eq. 3.5 makes of a
// still lock. The first frame must have one (it is the fit).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/skeleton/polyline.h"
#include "core/skeleton/skeleton.h"
#include "core/status.h"

namespace celfx::motion_clone {

using skeleton::Polyline;
using skeleton::Vec2;

/// The linkage fitted on the first frame.
struct ReferenceFit {
  std::vector<double> fractions;  ///< n + 1 joint arc-length fractions, 0 first, 1 last
  std::vector<double> lengths;    ///< n link lengths on the first frame, px
  double total_length = 0;        ///< trunk length on the first frame, px
  int links() const { return int(lengths.size()); }
};

/// Fits the linkage on the first frame: `joints` (>= 2, root first) lying on
/// `trunk` (root first), e.g. a Skeleton's joints and trunk. Fails on fewer
/// than two joints, a trunk of zero length, or joints that coincide.
Status fit_reference(ReferenceFit& out, const Polyline& trunk, const Polyline& joints);
/// The same from a skeleton (its trunk and joints).
Status fit_reference(ReferenceFit& out, const skeleton::Skeleton& first_frame);

struct ReferenceAngles {
  ReferenceFit fit;
  std::vector<Eigen::VectorXd> angles;  ///< F frames of n absolute link angles
  std::vector<int> held_frames;         ///< frames whose lock was missing
  std::vector<std::string> warnings;    ///< one per run of missing frames
  int frames() const { return int(angles.size()); }
};

/// The angles of `fit`'s chain on every frame's trunk; trunks[t] == nullptr
/// (or a trunk of zero length) is a missing lock, held as described above.
/// Fails when the first frame is missing or a trunk is degenerate where the
/// joints land (coincident joints), naming the frame.
Status measure_reference_angles(ReferenceAngles& out, const ReferenceFit& fit,
                                const std::vector<const Polyline*>& trunks);

/// Both steps from skeletons (nullptr: the lock is missing on that frame):
/// the fit on skeletons[0], then the angles on every trunk. Extract every
/// frame's skeleton with the same root (SkeletonParams::root, or root_hint)
/// so that every trunk runs root first.
Status measure_reference_angles(ReferenceAngles& out, const std::vector<const skeleton::Skeleton*>& skeletons);

}  // namespace celfx::motion_clone
