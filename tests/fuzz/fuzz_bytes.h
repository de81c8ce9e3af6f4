// SPDX-License-Identifier: Apache-2.0
#pragma once
// FuzzBytes: reads typed values off the front of a fuzzer's input, the way
// LLVM's FuzzedDataProvider does, but in a few lines of our own so that the
// targets also build with gcc (the Release and Sanitize trees run every
// corpus and regression input through the standalone driver). Once the bytes
// run out every read gives zero / empty, so a target always terminates.

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace celfx::fuzz {

class FuzzBytes {
 public:
  FuzzBytes(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  bool empty() const { return pos_ >= size_; }
  size_t remaining() const { return size_ - pos_; }

  uint8_t byte() { return empty() ? 0 : data_[pos_++]; }
  bool flag() { return (byte() & 1) != 0; }
  /// A value in [0, n) (n >= 1), from one byte: choices among small lists.
  size_t pick(size_t n) { return n <= 1 ? 0 : byte() % n; }

  template <typename T>
  T raw() {
    T v{};
    const size_t n = remaining() < sizeof v ? remaining() : sizeof v;
    if (n) std::memcpy(&v, data_ + pos_, n);
    pos_ += n;
    return v;
  }
  int32_t int32() { return raw<int32_t>(); }
  /// Any double, NaN and infinities included: hosts must cope with them.
  double any_double() { return raw<double>(); }

  /// A string of at most `max_len` bytes: a length byte, then the bytes.
  std::string string(size_t max_len = 64) {
    size_t n = byte();
    if (n > max_len) n = max_len;
    if (n > remaining()) n = remaining();
    std::string s(reinterpret_cast<const char*>(data_ + pos_), n);
    pos_ += n;
    return s;
  }
  /// The bytes not read yet.
  std::string rest() {
    std::string s(reinterpret_cast<const char*>(data_ + pos_), remaining());
    pos_ = size_;
    return s;
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

/// `text` cut at each byte `sep` (empty pieces kept): argv from the bytes.
inline std::vector<std::string> split_bytes(const std::string& text, char sep) {
  std::vector<std::string> out(1);
  for (char c : text) {
    if (c == sep) {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

/// Aborts (a finding, for libFuzzer and the standalone driver alike) when a
/// property the target checks does not hold. `what` says which.
[[noreturn]] void property_failed(const char* what, const std::string& detail);

/// A folder of this process's own under the system's temporary folder
/// (created by the first call, removed at exit): targets that must hand a
/// library a file write it there, never anywhere else.
const std::string& private_temp_dir(const char* tag);
#define CELFX_FUZZ_CHECK(cond, detail) \
  do {                                 \
    if (!(cond)) ::celfx::fuzz::property_failed(#cond, (detail)); \
  } while (0)

}  // namespace celfx::fuzz
