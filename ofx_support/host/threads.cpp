// SPDX-License-Identifier: Apache-2.0
// Multi-thread suite v1.
//
// multiThread(func, n, arg) calls func(i, n, arg) for every i in [0, n) and
// returns when all have returned. It starts min(n, threads) threads, where
// `threads` is Instance::set_threads of the instance whose action is running
// (the machine's cores otherwise); with 1 — or when called from a spawned
// thread — it runs every index serially on the calling thread, so a plugin
// that waits on nothing never deadlocks. Spawned threads inherit the action
// context, so clipGetImage, abort, messages... work from them.
//
// Mutexes are recursive; lockCount > 0 locks that many times at creation.
// Unlocking a mutex the calling thread does not hold answers kOfxStatFailed.
#include <condition_variable>
#include <thread>

#include "ofx_support/host/internal.h"

namespace celfx::host::detail {

namespace {
thread_local bool t_spawned = false;
thread_local unsigned t_index = 0;
}  // namespace

unsigned hardware_threads() {
  const unsigned n = std::thread::hardware_concurrency();
  return n ? n : 1;
}

unsigned configured_threads() {
  ActionContext* ctx = current_context();
  if (ctx && ctx->instance) {
    const unsigned n = ctx->instance->threads.load();
    if (n) return n;
  }
  return hardware_threads();
}

namespace {

void run_serial(OfxThreadFunctionV1 func, unsigned begin, unsigned n, void* arg) {
  const bool was_spawned = t_spawned;
  const unsigned was_index = t_index;
  for (unsigned i = begin; i < n; ++i) {
    t_spawned = true;
    t_index = i;
    func(i, n, arg);
  }
  t_spawned = was_spawned;
  t_index = was_index;
}

OfxStatus multiThread(OfxThreadFunctionV1 func, unsigned int n, void* arg) {
  if (!func) return kOfxStatErrValue;
  if (n == 0) return kOfxStatOK;
  const unsigned workers = std::min(n, configured_threads());
  if (t_spawned || workers <= 1) {
    run_serial(func, 0, n, arg);
    return kOfxStatOK;
  }
  ActionContext* ctx = current_context();
  std::atomic<unsigned> next{0};
  auto work = [&] {
    exchange_context(ctx);
    t_spawned = true;
    for (;;) {
      const unsigned i = next.fetch_add(1);
      if (i >= n) break;
      t_index = i;
      func(i, n, arg);
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(workers);
  try {
    for (unsigned w = 0; w < workers; ++w) pool.emplace_back(work);
  } catch (const std::system_error&) {
    // Could not start every thread: the ones running share the work; with
    // none, the calling thread does it.
  }
  for (auto& t : pool) t.join();
  if (pool.empty()) {
    // No thread started: indices not taken yet run here.
    const unsigned start = next.load();
    run_serial(func, start, n, arg);
  }
  return kOfxStatOK;
}

OfxStatus multiThreadNumCPUs(unsigned int* n) {
  if (!n) return kOfxStatErrValue;
  *n = configured_threads();
  return kOfxStatOK;
}

OfxStatus multiThreadIndex(unsigned int* index) {
  if (!index) return kOfxStatErrValue;
  *index = t_spawned ? t_index : 0;
  return kOfxStatOK;
}

int multiThreadIsSpawnedThread() { return t_spawned ? 1 : 0; }

struct HostMutex {
  uint32_t magic = kMagicMutex;
  std::mutex m;
  std::condition_variable cv;
  std::thread::id owner;
  int count = 0;

  void lock() {
    std::unique_lock<std::mutex> l(m);
    const auto me = std::this_thread::get_id();
    if (count > 0 && owner == me) {
      ++count;
      return;
    }
    cv.wait(l, [&] { return count == 0; });
    owner = me;
    count = 1;
  }
  bool try_lock() {
    std::lock_guard<std::mutex> l(m);
    const auto me = std::this_thread::get_id();
    if (count > 0 && owner != me) return false;
    owner = me;
    ++count;
    return true;
  }
  bool unlock() {
    std::lock_guard<std::mutex> l(m);
    if (count == 0 || owner != std::this_thread::get_id()) return false;
    if (--count == 0) {
      owner = std::thread::id();
      cv.notify_one();
    }
    return true;
  }
};

HostMutex* mutex_from(OfxMutexHandle h) {
  return has_magic(h, kMagicMutex) ? reinterpret_cast<HostMutex*>(h) : nullptr;
}

OfxStatus mutexCreate(OfxMutexHandle* out, int lock_count) {
  if (!out) return kOfxStatErrValue;
  auto* m = new (std::nothrow) HostMutex;
  if (!m) return kOfxStatErrMemory;
  for (int k = 0; k < lock_count; ++k) m->lock();
  *out = reinterpret_cast<OfxMutexHandle>(m);
  return kOfxStatOK;
}

OfxStatus mutexDestroy(const OfxMutexHandle h) {
  HostMutex* m = mutex_from(h);
  if (!m) return kOfxStatErrBadHandle;
  m->magic = kMagicDead;
  delete m;
  return kOfxStatOK;
}

OfxStatus mutexLock(const OfxMutexHandle h) {
  HostMutex* m = mutex_from(h);
  if (!m) return kOfxStatErrBadHandle;
  m->lock();
  return kOfxStatOK;
}

OfxStatus mutexUnLock(const OfxMutexHandle h) {
  HostMutex* m = mutex_from(h);
  if (!m) return kOfxStatErrBadHandle;
  return m->unlock() ? kOfxStatOK : kOfxStatFailed;
}

OfxStatus mutexTryLock(const OfxMutexHandle h) {
  HostMutex* m = mutex_from(h);
  if (!m) return kOfxStatErrBadHandle;
  return m->try_lock() ? kOfxStatOK : kOfxStatFailed;
}

}  // namespace

const OfxMultiThreadSuiteV1 g_multithread_suite = {
    multiThread, multiThreadNumCPUs, multiThreadIndex, multiThreadIsSpawnedThread,
    mutexCreate, mutexDestroy,       mutexLock,        mutexUnLock,
    mutexTryLock,
};

}  // namespace celfx::host::detail
