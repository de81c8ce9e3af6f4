// SPDX-License-Identifier: Apache-2.0
#pragma once
// Splitting work over threads so that the result never depends on the split.

#include <functional>

namespace celfx {

/// Threads to use for a request of `nthreads` (0 = hardware concurrency).
int resolve_threads(int nthreads);

/// Calls body(begin, end) over consecutive chunks covering [begin, end) on up
/// to `nthreads` threads (the calling thread takes part). Each index is
/// visited exactly once; chunks are contiguous and in no particular order, so
/// the body must treat indices independently. The first exception thrown by
/// a body is rethrown in the caller after every thread has finished.
void parallel_for(int begin, int end, int nthreads, const std::function<void(int, int)>& body);

}  // namespace celfx
