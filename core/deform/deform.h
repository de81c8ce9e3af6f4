// SPDX-License-Identifier: Apache-2.0
#pragma once
// core/deform: the shape of a hair lock carried along by its moving joints
// (thesis §3.2.22): a triangle mesh of the lock (lock_mesh.h) deformed
// as-rigid-as-possible with the joints as handles (arap.h).
//
// The thesis uses Igarashi et al.'s two-step closed-form solver; this
// module uses the local/global ARAP of Sorkine & Alexa 2007 in 2D instead
// (that solver may be patented): the same goal — each triangle fan moves as
// rigidly as it can — and, like Igarashi's, a factorisation made once per
// lock, since the handles (the joints) never change.
//
// Rules (as core/skeleton's): points in the canonical pixel frame (y up);
// destination first; a Status naming the bad argument; deterministic
// results; a deformation depends only on the handles' positions of that
// frame (never on the frames asked before), so frames can be asked in any
// order and from several threads at once.

#include "core/deform/arap.h"
#include "core/deform/lock_mesh.h"
