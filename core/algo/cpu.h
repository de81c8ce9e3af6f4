// SPDX-License-Identifier: Apache-2.0
#pragma once
// Processor features chosen at run time: celfx is built for baseline
// x86-64 (SSE2) and runs on processors without AVX2, so a faster path is
// compiled for its target alone (__attribute__((target("avx2")))) and taken
// only where cpu_has_avx2() says the processor has it. Such paths do the
// same operations in the same order as the baseline ones, with no fused
// multiply-add (the target enables AVX2, not FMA), so they give the same
// bits. CELFX_NO_AVX2=1 in the environment takes the baseline paths on any
// processor, so a machine with AVX2 can check that they agree.

#include <cstdlib>

#if defined(__x86_64__) && defined(__GNUC__)
#define CELFX_AVX2_TARGET 1
#endif

namespace celfx {

/// Whether the processor has AVX2 (false where CELFX_AVX2_TARGET is not
/// defined: nothing is compiled for it).
inline bool cpu_has_avx2() {
#if defined(CELFX_AVX2_TARGET)
  static const bool yes = __builtin_cpu_supports("avx2") && !std::getenv("CELFX_NO_AVX2");
  return yes;
#else
  return false;
#endif
}

}  // namespace celfx
