// SPDX-License-Identifier: Apache-2.0
#pragma once
// Scratch memory for intermediate buffers, one pool per binary (a program,
// or each plugin bundle, which links its own copy of core/algo) shared by
// gaussian_blur (blur.cpp) and the ShadowCaster pipeline (core/shadow's
// ScratchImage): buffers a stage writes whole are left uninitialised and
// taken from blocks kept between calls, because a first touch of fresh
// memory costs a page fault per 4 KB (about 10 ms per 4K single-channel
// frame here), more than the filtering itself.
//
// Cap: at most kScratchCapBytes (64 MB: two 4K single-channel frames, or
// eight 1080p ones) are kept while not in use; a block given back beyond it
// evicts the oldest kept blocks, and one larger than the cap is freed. So
// a binary holds at most 64 MB of scratch between renders, and during one
// what the render uses (the buffers in use are not capped: a render needs
// what it needs) plus at most 64 MB of kept blocks it does not reuse.
// release_scratch() frees what is kept.

#include <algorithm>
#include <cstddef>
#include <memory>
#include <mutex>
#include <vector>

namespace celfx {

constexpr size_t kScratchCapBytes = size_t(64) << 20;

namespace scratch_detail {

struct Block {
  std::unique_ptr<float[]> data;
  size_t size = 0;  // floats
};

struct Pool {
  std::mutex mutex;
  std::vector<Block> kept;  // oldest first
  size_t kept_floats = 0;
  size_t used_floats = 0;
  size_t peak_floats = 0;
};

inline Pool& pool() {
  static Pool p;
  return p;
}

}  // namespace scratch_detail

/// At least n floats, uninitialised: the smallest kept block that holds
/// them without wasting over half, else fresh memory. `size` receives the
/// block's size, to pass back to give_scratch_block.
inline std::unique_ptr<float[]> take_scratch_block(size_t n, size_t& size) {
  scratch_detail::Pool& p = scratch_detail::pool();
  {
    std::lock_guard<std::mutex> lock(p.mutex);
    size_t best = p.kept.size();
    for (size_t i = 0; i < p.kept.size(); ++i)
      if (p.kept[i].size >= n && p.kept[i].size <= 2 * n + 1024 &&
          (best == p.kept.size() || p.kept[i].size < p.kept[best].size))
        best = i;
    if (best < p.kept.size()) {
      scratch_detail::Block b = std::move(p.kept[best]);
      p.kept.erase(p.kept.begin() + std::ptrdiff_t(best));
      p.kept_floats -= b.size;
      p.used_floats += b.size;
      p.peak_floats = std::max(p.peak_floats, p.used_floats);
      size = b.size;
      return std::move(b.data);
    }
    p.used_floats += n;
    p.peak_floats = std::max(p.peak_floats, p.used_floats);
  }
  size = n;
  return std::unique_ptr<float[]>(new float[n]);
}

/// Gives a block back to be kept (within the cap) or freed.
inline void give_scratch_block(std::unique_ptr<float[]> block, size_t size) {
  if (!block) return;
  scratch_detail::Pool& p = scratch_detail::pool();
  std::vector<scratch_detail::Block> freed;  // freed outside the lock
  std::lock_guard<std::mutex> lock(p.mutex);
  p.used_floats -= std::min(p.used_floats, size);
  constexpr size_t cap = kScratchCapBytes / sizeof(float);
  if (size > cap) return;  // freed with `block`
  size_t evict = 0;
  while (p.kept_floats + size > cap && evict < p.kept.size()) p.kept_floats -= p.kept[evict++].size;
  for (size_t i = 0; i < evict; ++i) freed.push_back(std::move(p.kept[i]));
  p.kept.erase(p.kept.begin(), p.kept.begin() + std::ptrdiff_t(evict));
  p.kept.push_back(scratch_detail::Block{std::move(block), size});
  p.kept_floats += size;
}

/// Bytes kept for reuse (not in use): at most kScratchCapBytes.
inline size_t scratch_bytes_held() {
  scratch_detail::Pool& p = scratch_detail::pool();
  std::lock_guard<std::mutex> lock(p.mutex);
  return p.kept_floats * sizeof(float);
}

/// Bytes taken and not yet given back.
inline size_t scratch_bytes_in_use() {
  scratch_detail::Pool& p = scratch_detail::pool();
  std::lock_guard<std::mutex> lock(p.mutex);
  return p.used_floats * sizeof(float);
}

/// The most bytes in use at once since the last reset_scratch_peak().
inline size_t scratch_peak_bytes_in_use() {
  scratch_detail::Pool& p = scratch_detail::pool();
  std::lock_guard<std::mutex> lock(p.mutex);
  return p.peak_floats * sizeof(float);
}

inline void reset_scratch_peak() {
  scratch_detail::Pool& p = scratch_detail::pool();
  std::lock_guard<std::mutex> lock(p.mutex);
  p.peak_floats = p.used_floats;
}

/// Frees every kept block (scratch_bytes_held() is then 0).
inline void release_scratch() {
  std::vector<scratch_detail::Block> freed;
  scratch_detail::Pool& p = scratch_detail::pool();
  std::lock_guard<std::mutex> lock(p.mutex);
  freed.swap(p.kept);
  p.kept_floats = 0;
}

}  // namespace celfx
