// SPDX-License-Identifier: Apache-2.0
#pragma once
// Keys shared by the interval tests: a straight hanging lock (key A) and the
// same lock bent by `bend` pixels per joint (key B).
#include "core/hair/interval.h"

namespace celfx::hair::test {

inline LockKeys keys_for(double bend) {
  LockKeys k;
  k.key_a = {Vec2(0, 0), Vec2(0, -10), Vec2(0, -20), Vec2(0, -30)};
  k.key_b = {Vec2(0, 0), Vec2(bend, -10), Vec2(2 * bend, -19), Vec2(3 * bend, -28)};
  return k;
}

}  // namespace celfx::hair::test
