// SPDX-License-Identifier: Apache-2.0
#include "core/algo/parallel.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace celfx {

int resolve_threads(int nthreads) {
  if (nthreads > 0) return nthreads;
  unsigned hw = std::thread::hardware_concurrency();
  return hw ? int(hw) : 1;
}

void parallel_for(int begin, int end, int nthreads, const std::function<void(int, int)>& body) {
  const int n = end - begin;
  if (n <= 0) return;
  const int nt = std::min(resolve_threads(nthreads), n);
  if (nt <= 1) {
    body(begin, end);
    return;
  }
  std::exception_ptr first_error;
  std::mutex error_mutex;
  auto run = [&](int b, int e) {
    try {
      body(b, e);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex);
      if (!first_error) first_error = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(size_t(nt - 1));
  for (int t = 1; t < nt; ++t) {
    int b = begin + int(int64_t(n) * t / nt), e = begin + int(int64_t(n) * (t + 1) / nt);
    threads.emplace_back(run, b, e);
  }
  run(begin, begin + int(int64_t(n) / nt));
  for (auto& th : threads) th.join();
  if (first_error) std::rethrow_exception(first_error);
}

Status parallel_for_each(int n, int nthreads, const std::function<Status(int)>& item) {
  std::vector<Status> status(size_t(std::max(0, n)), Status::ok());
  std::atomic<int> first_failed{n};
  parallel_for(0, n, nthreads, [&](int i0, int i1) {
    for (int i = i0; i < i1 && i < first_failed; ++i) {
      status[size_t(i)] = item(i);
      if (status[size_t(i)]) continue;
      int f = first_failed;
      while (i < f && !first_failed.compare_exchange_weak(f, i)) {
      }
    }
  });
  for (const Status& s : status)
    if (!s) return s;
  return Status::ok();
}

}  // namespace celfx
