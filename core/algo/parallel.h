// SPDX-License-Identifier: Apache-2.0
#pragma once
// Splitting work over threads so that the result never depends on the split.

#include <functional>

#include "core/status.h"

namespace celfx {

/// Threads to use for a request of `nthreads` (0 = hardware concurrency).
int resolve_threads(int nthreads);

/// Calls body(begin, end) over consecutive chunks covering [begin, end) on up
/// to `nthreads` threads (the calling thread takes part). Each index is
/// visited exactly once; chunks are contiguous and in no particular order, so
/// the body must treat indices independently. The first exception thrown by
/// a body is rethrown in the caller after every thread has finished.
void parallel_for(int begin, int end, int nthreads, const std::function<void(int, int)>& body);

/// Calls item(i) for i in [0, n) as parallel_for does, each returning a
/// Status, and returns the first failure in index order (ok when none):
/// items after a failed one may be skipped, every item before it runs, so
/// the failure reported is the same on any thread count.
Status parallel_for_each(int n, int nthreads, const std::function<Status(int)>& item);

}  // namespace celfx
