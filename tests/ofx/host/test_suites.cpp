// SPDX-License-Identifier: Apache-2.0
// The smaller suites: multi-thread (threads and mutexes), memory, and —
// through the C plugin's "analyse" button — progress, timeline, image
// memory and persistent messages.
#include <atomic>
#include <mutex>
#include <set>
#include <thread>

#include "ofx_support/host/internal.h"
#include "test_support.h"

namespace celfx::host::test {
namespace {

const OfxMultiThreadSuiteV1& mt() { return detail::g_multithread_suite; }

struct Calls {
  std::mutex m;
  std::multiset<unsigned> indices;
  std::set<unsigned> maxes;
  std::set<std::thread::id> threads;
  std::atomic<int> spawned{0};
  std::atomic<int> nested{0};
};

void record(unsigned i, unsigned n, void* arg) {
  auto* c = static_cast<Calls*>(arg);
  unsigned index = 99;
  mt().multiThreadIndex(&index);
  if (mt().multiThreadIsSpawnedThread()) ++c->spawned;
  std::lock_guard<std::mutex> lock(c->m);
  EXPECT_EQ(index, i);
  c->indices.insert(i);
  c->maxes.insert(n);
  c->threads.insert(std::this_thread::get_id());
}

void nested(unsigned, unsigned, void* arg) {
  auto* c = static_cast<Calls*>(arg);
  // A nested multiThread runs serially on this thread rather than deadlock.
  Calls inner;
  EXPECT_EQ(mt().multiThread(record, 3, &inner), kOfxStatOK);
  EXPECT_EQ(inner.indices.size(), 3u);
  EXPECT_EQ(inner.threads.size(), 1u);
  ++c->nested;
}

TEST(MultiThread, EveryIndexRunsOnceAndOffTheCallingThread) {
  Calls c;
  ASSERT_EQ(mt().multiThread(record, 7, &c), kOfxStatOK);
  EXPECT_EQ(c.indices, (std::multiset<unsigned>{0, 1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(c.maxes, std::set<unsigned>{7});
  EXPECT_EQ(c.spawned.load(), 7);
  EXPECT_EQ(c.threads.count(std::this_thread::get_id()), detail::hardware_threads() > 1 ? 0u : 1u);
  EXPECT_FALSE(mt().multiThreadIsSpawnedThread());
  unsigned index = 5, ncpu = 0;
  EXPECT_EQ(mt().multiThreadIndex(&index), kOfxStatOK);
  EXPECT_EQ(index, 0u);
  EXPECT_EQ(mt().multiThreadNumCPUs(&ncpu), kOfxStatOK);
  EXPECT_GE(ncpu, 1u);
  EXPECT_EQ(mt().multiThread(record, 0, &c), kOfxStatOK);
  EXPECT_EQ(mt().multiThread(nullptr, 2, &c), kOfxStatErrValue);
  Calls n;
  ASSERT_EQ(mt().multiThread(nested, 2, &n), kOfxStatOK);
  EXPECT_EQ(n.nested.load(), 2);
}

TEST(MultiThread, MutexesAreRecursiveAndOwned) {
  OfxMutexHandle m = nullptr;
  ASSERT_EQ(mt().mutexCreate(&m, 0), kOfxStatOK);
  EXPECT_EQ(mt().mutexLock(m), kOfxStatOK);
  EXPECT_EQ(mt().mutexLock(m), kOfxStatOK);  // recursive
  EXPECT_EQ(mt().mutexTryLock(m), kOfxStatOK);
  std::thread([&] {
    EXPECT_EQ(mt().mutexTryLock(m), kOfxStatFailed);  // held by the other thread
    EXPECT_EQ(mt().mutexUnLock(m), kOfxStatFailed);   // not ours to unlock
  }).join();
  EXPECT_EQ(mt().mutexUnLock(m), kOfxStatOK);
  EXPECT_EQ(mt().mutexUnLock(m), kOfxStatOK);
  EXPECT_EQ(mt().mutexUnLock(m), kOfxStatOK);
  EXPECT_EQ(mt().mutexUnLock(m), kOfxStatFailed);
  // Contended counting through the mutex.
  int counter = 0;
  std::vector<std::thread> pool;
  for (int k = 0; k < 4; ++k) {
    pool.emplace_back([&] {
      for (int i = 0; i < 1000; ++i) {
        mt().mutexLock(m);
        ++counter;
        mt().mutexUnLock(m);
      }
    });
  }
  for (auto& t : pool) t.join();
  EXPECT_EQ(counter, 4000);
  EXPECT_EQ(mt().mutexDestroy(m), kOfxStatOK);
  EXPECT_EQ(mt().mutexDestroy(nullptr), kOfxStatErrBadHandle);
  OfxMutexHandle locked = nullptr;
  ASSERT_EQ(mt().mutexCreate(&locked, 2), kOfxStatOK);  // created locked twice
  std::thread([&] { EXPECT_EQ(mt().mutexTryLock(locked), kOfxStatFailed); }).join();
  EXPECT_EQ(mt().mutexUnLock(locked), kOfxStatOK);
  EXPECT_EQ(mt().mutexUnLock(locked), kOfxStatOK);
  EXPECT_EQ(mt().mutexDestroy(locked), kOfxStatOK);
}

TEST(Memory, AllocAndFreeAreChecked) {
  const OfxMemorySuiteV1& mem = detail::g_memory_suite;
  void* p = nullptr;
  ASSERT_EQ(mem.memoryAlloc(nullptr, 1000, &p), kOfxStatOK);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(reinterpret_cast<uintptr_t>(p) % 64, 0u);
  std::memset(p, 1, 1000);
  EXPECT_EQ(mem.memoryFree(p), kOfxStatOK);
  EXPECT_EQ(mem.memoryFree(p), kOfxStatErrBadHandle);  // twice
  int local = 0;
  EXPECT_EQ(mem.memoryFree(&local), kOfxStatErrBadHandle);

  const OfxImageEffectSuiteV1& ie = detail::g_image_effect_suite;
  OfxImageMemoryHandle h = nullptr;
  ASSERT_EQ(ie.imageMemoryAlloc(nullptr, 4096, &h), kOfxStatOK);
  void* data = nullptr;
  ASSERT_EQ(ie.imageMemoryLock(h, &data), kOfxStatOK);
  std::memset(data, 2, 4096);
  EXPECT_EQ(ie.imageMemoryUnlock(h), kOfxStatOK);
  EXPECT_EQ(ie.imageMemoryFree(h), kOfxStatOK);
  EXPECT_EQ(ie.imageMemoryFree(h), kOfxStatErrBadHandle);
  EXPECT_EQ(ie.imageMemoryLock(h, &data), kOfxStatErrBadHandle);
}

TEST(Suites, AnalyseUsesProgressTimelineMemoryAndMessages) {
  auto inst = make_instance(kCInvert);
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(pattern(Roi(0, 0, 8, 8), 4), 0, 20)));
  inst->set_time(7);
  std::vector<std::pair<double, std::string>> progress;
  inst->set_progress_callback([&](double f, const std::string& label) { progress.emplace_back(f, label); });
  auto r = inst->instance_changed("analyse");
  ASSERT_TRUE(r) << r.status().message();
  ASSERT_EQ(progress.size(), 3u);
  EXPECT_EQ(progress[0], std::make_pair(0.0, std::string("Analysing")));
  EXPECT_EQ(progress[1], std::make_pair(0.5, std::string("Analysing")));
  EXPECT_EQ(progress[2], std::make_pair(1.0, std::string("Analysing")));
  bool logged = false;
  for (const auto& m : inst->messages()) {
    if (m.type == MessageType::Log && m.id == "cinvert.analyse") {
      logged = true;
      EXPECT_EQ(m.text, "analysed at time 7 of 0..20");
    }
  }
  EXPECT_TRUE(logged);
  auto persistent = inst->persistent_message();
  ASSERT_TRUE(persistent.has_value());
  EXPECT_EQ(persistent->text, "analysis is stale after edits");
  EXPECT_EQ(persistent->type, MessageType::Warning);
  inst->clear_messages();
  EXPECT_TRUE(inst->messages().empty());
}

}  // namespace
}  // namespace celfx::host::test
