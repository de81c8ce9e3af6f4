// SPDX-License-Identifier: Apache-2.0
// HairInbetween's simulation cache files (core/hair/interval_file.h): a farm
// task reads a file another task (or an old run, or a full disk) wrote. The
// first byte says whether the rest is taken as the whole file (odd) or as
// its body with the FNV-1a checksum appended here (even), so that the
// decoder's structural checks, behind the checksum, are reached too.
// A file that decodes must encode back to bytes that decode to the same
// entries (encode(decode(encode(d))) == encode(d)), and every entry must
// have a result.
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "core/hair/interval_file.h"

namespace {

// FNV-1a 64, as the file format specifies it (its last 8 bytes).
std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  std::string bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  if ((data[0] & 1) == 0) {
    const std::uint64_t sum = fnv1a(bytes);
    char tail[sizeof sum];
    std::memcpy(tail, &sum, sizeof sum);
    bytes.append(tail, sizeof sum);
  }
  std::vector<celfx::hair::StoredInterval> entries;
  if (!celfx::hair::decode_interval_file(entries, bytes)) {
    if (!entries.empty()) std::abort();  // a failure leaves nothing behind
    return 0;
  }
  for (const auto& e : entries)
    if (!e.result) std::abort();
  const std::string once = celfx::hair::encode_interval_file(entries);
  std::vector<celfx::hair::StoredInterval> again;
  if (!celfx::hair::decode_interval_file(again, once)) std::abort();
  if (again.size() != entries.size()) std::abort();
  for (size_t i = 0; i < entries.size(); ++i)
    if (again[i].key != entries[i].key) std::abort();
  if (celfx::hair::encode_interval_file(again) != once) std::abort();
  return 0;
}
