// SPDX-License-Identifier: Apache-2.0
// The process' scratch pool (blur_scratch.h): blocks are reused, what is
// kept stays within kScratchCapBytes, and use is counted.
#include <gtest/gtest.h>

#include "core/algo/blur.h"
#include "core/algo/blur_scratch.h"
#include "core/image/image.h"

using namespace celfx;

TEST(BlurScratch, KeptBlocksStayWithinTheCap) {
  release_scratch();
  const size_t start_use = scratch_bytes_in_use();
  // Ten 16 MB blocks in use at once, then all given back: 64 MB kept.
  const size_t n = (size_t(16) << 20) / sizeof(float);
  std::vector<std::pair<std::unique_ptr<float[]>, size_t>> blocks;
  for (int i = 0; i < 10; ++i) {
    size_t size = 0;
    auto b = take_scratch_block(n + size_t(i) * 1000, size);
    EXPECT_GE(size, n);
    blocks.emplace_back(std::move(b), size);
  }
  EXPECT_GE(scratch_bytes_in_use() - start_use, 10 * (size_t(16) << 20));
  for (auto& [b, size] : blocks) give_scratch_block(std::move(b), size);
  EXPECT_EQ(scratch_bytes_in_use(), start_use);
  EXPECT_LE(scratch_bytes_held(), kScratchCapBytes);
  EXPECT_GE(scratch_bytes_held(), kScratchCapBytes - (size_t(17) << 20)) << "the newest kept up to the cap";

  // A block larger than the cap is freed, not kept.
  size_t size = 0;
  auto big = take_scratch_block(kScratchCapBytes / sizeof(float) + 1, size);
  const size_t held = scratch_bytes_held();
  give_scratch_block(std::move(big), size);
  EXPECT_EQ(scratch_bytes_held(), held);

  release_scratch();
  EXPECT_EQ(scratch_bytes_held(), 0u);
}

TEST(BlurScratch, BlocksAreReused) {
  release_scratch();
  size_t size = 0;
  auto a = take_scratch_block(1000000, size);
  const float* where = a.get();
  give_scratch_block(std::move(a), size);
  EXPECT_EQ(scratch_bytes_held(), size * sizeof(float));
  auto b = take_scratch_block(900000, size);
  EXPECT_EQ(b.get(), where) << "a kept block that fits is taken again";
  EXPECT_EQ(scratch_bytes_held(), 0u);
  give_scratch_block(std::move(b), size);
  release_scratch();
}

// After blurs of many sizes (as a session renders), nothing is in use and
// what is kept is within the cap.
TEST(BlurScratch, BlurReturnsItsScratch) {
  const size_t use = scratch_bytes_in_use();
  for (int w : {64, 700, 1920, 333}) {
    Image src(Roi(0, 0, w, w / 5), 4), dst(Roi(0, 0, w, w / 5), 4);
    for (float sigma : {1.0f, 6.0f, 40.0f})
      ASSERT_TRUE(gaussian_blur(dst.view(), src.cview(), sigma, sigma, {}, 2).is_ok());
    EXPECT_EQ(scratch_bytes_in_use(), use);
    EXPECT_LE(scratch_bytes_held(), kScratchCapBytes);
  }
}
