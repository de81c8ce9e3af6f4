// SPDX-License-Identifier: Apache-2.0
#pragma once
// core/hair: the core of the HairInbetween node in simulation mode (thesis
// §3.2.33-34, results §5.2): per hair lock and key interval, the
// convergence-driven simulation of the lock's linkage (interval.h, with
// convergence.h), cached for hosts that render out of order
// (interval_cache.h), and the selection of the storyboard's number of
// frames from the simulated ones (feature_frames.h). The skeleton of each
// key's lock is core/skeleton's, its linkage core/linkage's, its shape
// deformation core/deform's.
//
// Rules (as core/linkage's, which these functions build on): units are
// pixels of the canonical frame (y up), seconds and radians; the
// destination comes first and the result is a Status naming the bad
// argument; results are deterministic, bitwise, whatever the thread or the
// order of requests.

// Putting it together (what plugins/HairInbetween does per lock and key
// interval; tests/core/hair/test_pipeline.cpp does it end to end):
//  1. skeleton::extract_skeleton of the lock's mask (or contour) at key A
//     and key B, with a root_hint at the head for both;
//  2. key A's joints; key B's by skeleton::resample_at_fractions(B.trunk,
//     skeleton::arclength_fractions(A.joints)), so joint k is the same
//     point of the lock in both keys;
//  3. IntervalCache::get (or simulate_interval) with LockKeys{A, B} and the
//     frame count: frames + 1 joint poses, frame 0 = A, last = B;
//     for feature frames, simulate k times the frames and keep frames + 1
//     of them by select_interval_frames;
//  4. deform::build_lock_mesh(A.contour, A joints) and ArapDeformer::init
//     once per lock; ArapDeformer::deform with each frame's joints gives
//     the frame's contour (mesh.contour's vertices), to fill or stroke.
//
#include "core/hair/convergence.h"
#include "core/hair/feature_frames.h"
#include "core/hair/interval.h"
#include "core/hair/interval_cache.h"
