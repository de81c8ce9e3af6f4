// SPDX-License-Identifier: Apache-2.0
#pragma once
// ByteWriter: scalars appended bit for bit in native byte order, the one
// encoding shared by an interval's cache key (interval_cache.cpp) and its
// file (interval_file.cpp).
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>

#include "core/hair/interval.h"  // Vec2

namespace celfx::hair {

class ByteWriter {
 public:
  template <typename T>
  void put(const T& v) {
    static_assert(std::is_arithmetic_v<T>, "scalars only");
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    s_.append(b, sizeof(T));
  }
  void put(const Vec2& v) {
    put(v.x());
    put(v.y());
  }
  void u32(size_t n) { put(std::uint32_t(n)); }
  void bytes(std::string_view b) { s_.append(b.data(), b.size()); }
  std::string& str() { return s_; }
  std::string take() { return std::move(s_); }

 private:
  std::string s_;
};

}  // namespace celfx::hair
