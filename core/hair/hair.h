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

#include "core/hair/convergence.h"
#include "core/hair/feature_frames.h"
#include "core/hair/interval.h"
#include "core/hair/interval_cache.h"
