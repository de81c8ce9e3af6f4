// SPDX-License-Identifier: Apache-2.0
#pragma once
// A lock's free motion from one key (thesis §5.2's second case, Figs. 5-9,
// 5-10: "animators draw the first key-frame and input the certain positions
// of the head at several key-frames"): with one key, and after the last key
// of a sequence, the chain starts at rest in the key's pose and is simulated
// (core/linkage) under the head's motion, gravity, wind and impulses, with
// eq. 3-16's springs towards the key's own angles. There is no target key:
// no convergence torque (eq. 3-19), no snap.
//
// Choices the thesis leaves open, made here:
//  - The key is the rest state. A lock drawn at 45 degrees would droop at
//    once under gravity with the springs alone (they balance gravity only
//    short of their rest angle), so the torque that holds the key pose
//    still under gravity (convergence.h holding_torque, without wind) is
//    added: the key is then the equilibrium, the lock stays drawn as it is
//    under a still head and settles back to it after the head stops. Wind
//    and impulses are not held against: they are what moves the lock.
//  - The head. The base goes as head(t) - head(0) from the key's root,
//    through a Catmull-Rom spline of the head's frames (interval.h
//    head_offset), its velocity and acceleration exact for that spline.
//  - Time. Frame f is the state at step round(f / (fps h)) of the fixed
//    step h; the head's and the forcing's frames lie 1/fps apart. Nothing
//    depends on `frames` but the length: a run of N frames is bitwise the
//    first N + 1 frames of any longer run with the same head and forcing
//    there (a head given one frame beyond the last, as
//    IntervalParams::head allows here, keeps the spline's last tangent the
//    longer run's). So a host may render any frame alone, from a run as
//    long as it likes.
//
// Shapes: key n + 1 joints (root first, canonical frame, full-resolution
// pixels; a forked lock's in the tree convention of core/linkage/chain.h);
// the result frames + 1 poses of n + 1 joints and n absolute angles;
// `arrival` empty.

#include <vector>

#include "core/hair/interval.h"
#include "core/status.h"

namespace celfx::hair {

/// Simulates `params.frames` frames from the key: params' fps, sim,
/// impulses (times from the key), head (frames + 1 or more points; empty
/// or still: the root stays) and forcing (frames + 1 or more; empty:
/// sim.gravity and sim.wind); its convergence is unused. Fails on a bad key
/// (under two joints, coincident joints) or parameters.
Status simulate_free_motion(IntervalResult& out, const std::vector<Vec2>& key, const IntervalParams& params);
/// The same for a forked lock: `key` in the tree convention of
/// core/linkage/chain.h (the root, then each link's end), link i hanging
/// from link parent[i] (empty: serial).
Status simulate_free_motion(IntervalResult& out, const std::vector<Vec2>& key, const std::vector<int>& parent,
                            const IntervalParams& params);

}  // namespace celfx::hair
