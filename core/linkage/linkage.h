// SPDX-License-Identifier: Apache-2.0
#pragma once
// core/linkage: the planar linkage HairInbetween simulates for each hair
// lock, a serial chain or a tree for a forked lock (Fig. 3-11) (thesis
// §3.2.3: §3.2.31 physical properties, §3.2.32 forward dynamics with a
// moving base).
//
// Rules every function of the module follows; each states its exceptions:
//  - Units: lengths in pixels of the canonical frame (x right, y UP), time
//    in seconds, angles in radians counter-clockwise. Masses follow eq.
//    3-13 with a density per cubic pixel, so forces and torques are in
//    those units too (gravity defaults to 980 px/s^2: a pixel is a
//    centimetre).
//  - The linkage is a tree (chain.h; a serial chain is the tree with
//    parent[i] = i - 1). Joint i (0-based) sits at the inboard end of link
//    i, the end of link parent[i]; q(i) is link i's angle relative to its
//    parent link (to the base for a root link), so the absolute angle of
//    link i is the base angle plus the q of i and of all its ancestors.
//  - Spatial quantities are planar spatial vectors (spatial2d.h) in a
//    world-fixed frame whose origin is the base point at that instant.
//  - The destination comes first. Hot-loop functions (the dynamics) do not
//    check their inputs and return nothing; their preconditions (sizes) are
//    documented. Functions that build models from user input return Status.
//  - Deterministic: no threads, no randomness but the seeded gusts, which
//    use their own portable generator.

#include "core/linkage/base_motion.h"
#include "core/linkage/chain.h"
#include "core/linkage/dense_dynamics.h"
#include "core/linkage/forward_dynamics.h"
#include "core/linkage/joint_torques.h"
#include "core/linkage/kinematics.h"
#include "core/linkage/simulator.h"
#include "core/linkage/spatial2d.h"
#include "core/linkage/wind.h"
