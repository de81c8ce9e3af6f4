// SPDX-License-Identifier: Apache-2.0
#include "core/shadow/scratch.h"

#include <mutex>
#include <vector>

namespace celfx::shadow::detail {
namespace {

struct Block {
  std::unique_ptr<float[]> data;
  size_t size = 0;
};

struct Pool {
  std::mutex mutex;
  std::vector<Block> blocks;
  size_t kept = 0;  // floats
};

Pool& pool() {
  static Pool p;
  return p;
}

}  // namespace

std::unique_ptr<float[]> take_scratch(size_t n, size_t& size) {
  Pool& p = pool();
  {
    std::lock_guard<std::mutex> lock(p.mutex);
    // The smallest kept block that holds n floats without wasting over half.
    size_t best = p.blocks.size();
    for (size_t i = 0; i < p.blocks.size(); ++i)
      if (p.blocks[i].size >= n && p.blocks[i].size <= 2 * n + 1024 &&
          (best == p.blocks.size() || p.blocks[i].size < p.blocks[best].size))
        best = i;
    if (best < p.blocks.size()) {
      Block b = std::move(p.blocks[best]);
      p.blocks.erase(p.blocks.begin() + std::ptrdiff_t(best));
      p.kept -= b.size;
      size = b.size;
      return std::move(b.data);
    }
  }
  size = n;
  return std::unique_ptr<float[]>(new float[n]);
}

void give_scratch(std::unique_ptr<float[]> block, size_t size) {
  if (!block) return;
  Pool& p = pool();
  std::lock_guard<std::mutex> lock(p.mutex);
  if ((p.kept + size) * sizeof(float) > kScratchPoolBytes) return;  // freed here
  p.kept += size;
  p.blocks.push_back(Block{std::move(block), size});
}

}  // namespace celfx::shadow::detail
