// SPDX-License-Identifier: Apache-2.0
// Memory suite v1 and the image effect suite's image memory.
//
// Both keep a registry of live blocks, so freeing something that was not
// allocated here (or twice) answers kOfxStatErrBadHandle instead of
// corrupting the heap. Blocks are 64-byte aligned.
#include <cstdlib>
#include <cstring>
#include <unordered_map>
#include <unordered_set>

#include "ofx_support/host/internal.h"

namespace celfx::host::detail {

namespace {

constexpr size_t kAlign = 64;

void* aligned(size_t bytes) {
  const size_t n = ((bytes ? bytes : 1) + kAlign - 1) / kAlign * kAlign;
  return std::aligned_alloc(kAlign, n);
}

std::mutex g_mem_mutex;
std::unordered_set<void*>& live_blocks() {
  static auto* s = new std::unordered_set<void*>;  // leaked: outlives static destruction
  return *s;
}

OfxStatus memoryAlloc(void* /*handle*/, size_t bytes, void** out) {
  if (!out) return kOfxStatErrValue;
  *out = nullptr;
  void* p = aligned(bytes);
  if (!p) return kOfxStatErrMemory;
  std::lock_guard<std::mutex> lock(g_mem_mutex);
  live_blocks().insert(p);
  *out = p;
  return kOfxStatOK;
}

OfxStatus memoryFree(void* p) {
  {
    std::lock_guard<std::mutex> lock(g_mem_mutex);
    if (!p || !live_blocks().erase(p)) return kOfxStatErrBadHandle;
  }
  std::free(p);
  return kOfxStatOK;
}

struct ImageMemory {
  uint32_t magic = kMagicMemory;
  void* data = nullptr;
  size_t bytes = 0;
  int locks = 0;
};

std::unordered_set<ImageMemory*>& live_image_memory() {
  static auto* s = new std::unordered_set<ImageMemory*>;
  return *s;
}

ImageMemory* image_memory_from(OfxImageMemoryHandle h) {
  auto* m = reinterpret_cast<ImageMemory*>(h);
  if (!m || !live_image_memory().count(m)) return nullptr;
  return m;
}

}  // namespace

OfxStatus image_memory_alloc(OfxImageEffectHandle /*effect*/, size_t bytes, OfxImageMemoryHandle* out) {
  if (!out) return kOfxStatErrValue;
  *out = nullptr;
  auto* m = new (std::nothrow) ImageMemory;
  if (!m) return kOfxStatErrMemory;
  m->data = aligned(bytes);
  if (!m->data) {
    delete m;
    return kOfxStatErrMemory;
  }
  m->bytes = bytes;
  std::lock_guard<std::mutex> lock(g_mem_mutex);
  live_image_memory().insert(m);
  *out = reinterpret_cast<OfxImageMemoryHandle>(m);
  return kOfxStatOK;
}

OfxStatus image_memory_free(OfxImageMemoryHandle h) {
  ImageMemory* m;
  {
    std::lock_guard<std::mutex> lock(g_mem_mutex);
    m = image_memory_from(h);
    if (!m) return kOfxStatErrBadHandle;
    live_image_memory().erase(m);
  }
  std::free(m->data);
  m->magic = kMagicDead;
  delete m;
  return kOfxStatOK;
}

OfxStatus image_memory_lock(OfxImageMemoryHandle h, void** ptr) {
  std::lock_guard<std::mutex> lock(g_mem_mutex);
  ImageMemory* m = image_memory_from(h);
  if (!m) return kOfxStatErrBadHandle;
  if (!ptr) return kOfxStatErrValue;
  ++m->locks;
  *ptr = m->data;
  return kOfxStatOK;
}

OfxStatus image_memory_unlock(OfxImageMemoryHandle h) {
  std::lock_guard<std::mutex> lock(g_mem_mutex);
  ImageMemory* m = image_memory_from(h);
  if (!m) return kOfxStatErrBadHandle;
  if (m->locks > 0) --m->locks;
  return kOfxStatOK;
}

const OfxMemorySuiteV1 g_memory_suite = {memoryAlloc, memoryFree};

}  // namespace celfx::host::detail
