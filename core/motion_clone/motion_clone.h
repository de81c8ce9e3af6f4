// SPDX-License-Identifier: Apache-2.0
#pragma once
// core/motion_clone: the reference mode of HairInbetween (thesis §3.1, §5.1):
// clone the motion of a lock (or of grass, fire: any moving matte) in an
// existing sequence onto another character's lock.
//
//  1. reference_angles.h: a linkage fitted once on the first frame's
//     skeleton (§3.1.23), then per frame the angles of that chain laid on
//     the frame's trunk.
//  2. torque_track.h: per joint and frame the angular acceleration (eq. 3.5,
//     constant between frames) and torque H = I theta'' (eqs. 3.6, 3.7).
//  3. control_points.h: torques kept at the animator's control points only
//     and spline-interpolated along the chain between them (§3.1.32).
//  4. clone_motion.h: I theta'' = H / L + k I (theta0 - theta) on the target
//     lock (eqs. 3-8, 3-9), RK4 (eq. 3.4), the reference's torque profile
//     resampled along normalised arc length onto the target's joints.
//  5. torque_file.h: the track as a small JSON file (a motion library, §1.2).
//
// Rules (as core/linkage's, linkage.h): canonical pixel frame (x right, y
// up), seconds, radians counter-clockwise. Angles here are ABSOLUTE link
// angles (the direction of link j from the +x axis), §3.1.22's spherical
// coordinates restricted to the plane: each segment turns about its inboard
// joint as a fulcrum, independently of the others (the thesis' "virtual
// equations"). The destination comes first; functions that take user input
// return a Status whose message names the bad frame, joint or field.
// Deterministic, no threads, no shared state.

#include "core/motion_clone/clone_motion.h"
#include "core/motion_clone/control_points.h"
#include "core/motion_clone/reference_angles.h"
#include "core/motion_clone/torque_file.h"
#include "core/motion_clone/torque_track.h"
