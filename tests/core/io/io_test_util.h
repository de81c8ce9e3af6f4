// SPDX-License-Identifier: Apache-2.0
#pragma once
// Helpers shared by the core/io tests.

#include <Imath/half.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/io/layers.h"

namespace celfx::test {

inline std::string data_path(const std::string& rel) { return std::string(CELFX_TEST_DATA) + "/" + rel; }

/// A fresh, empty directory under CELFX_TEST_OUT for one test.
inline std::string fresh_out_dir(const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(CELFX_TEST_OUT) / "core_io" / name;
  std::error_code ec;
  fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);
  fs::remove_all(dir, ec);
  fs::create_directories(dir);
  return dir.string();
}

/// Every entry of `dir` (names only), sorted.
inline std::vector<std::string> dir_entries(const std::string& dir) {
  std::vector<std::string> names;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

/// A deterministic value per (layer seed, x, y, channel): mixes signs,
/// magnitudes and fractions so that exact comparison means something.
inline float test_value(int seed, int x, int y, int c) {
  uint32_t h = uint32_t(seed) * 2654435761u ^ uint32_t(x) * 40503u ^ uint32_t(y) * 2246822519u ^ uint32_t(c) * 3266489917u;
  h ^= h >> 15;
  h *= 2246822519u;
  h ^= h >> 13;
  const float unit = float(h & 0xFFFFFF) / float(0x1000000);  // [0, 1)
  switch (h >> 30) {
    case 0: return unit;
    case 1: return -unit * 3.0f;
    case 2: return unit * 1000.0f;
    default: return unit * 1e-3f;
  }
}

inline float as_half(float v) { return float(Imath::half(v)); }

inline Layer make_layer(const std::string& name, std::vector<std::string> channels, const Roi& bounds,
                        StorageType storage, int seed) {
  Layer l;
  l.name = name;
  l.storage = storage;
  l.image = Image(bounds, int(channels.size()));
  l.channels = std::move(channels);
  for (int y = bounds.y1; y < bounds.y2; ++y)
    for (int x = bounds.x1; x < bounds.x2; ++x)
      for (int c = 0; c < l.image.nchannels(); ++c) l.image.pixel(x, y)[c] = test_value(seed, x, y, c);
  return l;
}

/// Compares `got` with `want` over want's bounds (exactly for Float storage,
/// to the half rounding of the value for Half), and expects zeros anywhere
/// else inside got's bounds. Returns the number of mismatches (first few are
/// reported).
inline int compare_layer(const Layer& want, const Layer& got, bool lossless = true) {
  int bad = 0;
  EXPECT_EQ(got.channels, want.channels) << want.name;
  EXPECT_EQ(got.storage, want.storage) << want.name;
  EXPECT_TRUE(got.image.bounds().contains(want.image.bounds())) << want.name << " " << got.image.bounds();
  if (got.channels != want.channels || !got.image.bounds().contains(want.image.bounds())) return 1;
  const Roi& gb = got.image.bounds();
  for (int y = gb.y1; y < gb.y2; ++y)
    for (int x = gb.x1; x < gb.x2; ++x)
      for (int c = 0; c < got.image.nchannels(); ++c) {
        const float g = got.image.pixel(x, y)[c];
        float w = 0.0f;
        if (want.image.bounds().contains(x, y)) {
          w = want.image.pixel(x, y)[c];
          if (want.storage == StorageType::Half) w = as_half(w);
        }
        const bool ok = lossless ? g == w : std::abs(g - w) <= 0.02f * std::max(1.0f, std::abs(w));
        if (!ok && ++bad <= 5)
          ADD_FAILURE() << "layer " << want.name << " pixel (" << x << "," << y << ") channel " << c << ": got " << g
                        << " want " << w;
      }
  return bad;
}

}  // namespace celfx::test
