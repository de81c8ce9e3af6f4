// SPDX-License-Identifier: Apache-2.0
// Interval files (simulationCache): a result read back is bit for bit the
// one written; a file of other inputs is never used for these; truncated,
// corrupt or oversized files are errors (never a crash, never a huge
// allocation); IntervalCache::insert serves a read result without running
// the simulation.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "core/hair/interval_cache.h"
#include "tests/core/hair/interval_keys.h"
#include "core/hair/interval_file.h"

using namespace celfx;
using namespace celfx::hair;

namespace {

// Appends the FNV-1a 64 checksum the format ends with (written here from the
// format's description, not taken from the code under test), so that edited
// bytes reach the structural checks behind it.
void append_checksum(std::string& b) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
  b.append(reinterpret_cast<const char*>(&h), 8);
}
using test::keys_for;

StoredInterval simulated(double bend, const IntervalParams& p) {
  auto r = std::make_shared<IntervalResult>();
  EXPECT_TRUE(simulate_interval(*r, keys_for(bend), p));
  return StoredInterval{interval_cache_key(keys_for(bend), p), r};
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_bit_exact(const IntervalResult& a, const IntervalResult& b) {
  ASSERT_EQ(a.joints.size(), b.joints.size());
  for (size_t f = 0; f < a.joints.size(); ++f) {
    ASSERT_EQ(a.joints[f].size(), b.joints[f].size());
    for (size_t j = 0; j < a.joints[f].size(); ++j) {
      EXPECT_TRUE(same_bits(a.joints[f][j].x(), b.joints[f][j].x()));
      EXPECT_TRUE(same_bits(a.joints[f][j].y(), b.joints[f][j].y()));
    }
  }
  ASSERT_EQ(a.angles.size(), b.angles.size());
  for (size_t f = 0; f < a.angles.size(); ++f) {
    ASSERT_EQ(a.angles[f].size(), b.angles[f].size());
    for (Eigen::Index i = 0; i < a.angles[f].size(); ++i) EXPECT_TRUE(same_bits(a.angles[f][i], b.angles[f][i]));
  }
  ASSERT_EQ(a.arrival.size(), b.arrival.size());
  for (size_t i = 0; i < a.arrival.size(); ++i) EXPECT_TRUE(same_bits(a.arrival[i], b.arrival[i]));
  EXPECT_TRUE(same_bits(a.final_angle_error, b.final_angle_error));
  EXPECT_TRUE(same_bits(a.final_position_error, b.final_position_error));
}

std::string temp_path(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string("celfx_interval_file_") + name)).string();
}
}  // namespace

TEST(IntervalFile, RoundTripIsBitExact) {
  IntervalParams p;
  p.frames = 7;
  p.sim.wind.speed = 3;
  const std::vector<StoredInterval> in = {simulated(4, p), simulated(-2.5, p)};
  const std::string path = temp_path("round_trip");
  ASSERT_TRUE(write_interval_file(path, in));
  std::vector<StoredInterval> out;
  bool found = false;
  ASSERT_TRUE(read_interval_file(out, found, path));
  EXPECT_TRUE(found);
  ASSERT_EQ(out.size(), 2u);
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(out[i].key, in[i].key);
    expect_bit_exact(*out[i].result, *in[i].result);
  }
  std::remove(path.c_str());
  ASSERT_TRUE(read_interval_file(out, found, path));
  EXPECT_FALSE(found);
  EXPECT_TRUE(out.empty());
}

// What was stored for other keys or parameters is never served for these:
// the cache looks results up by the exact key, so the stale one is a miss
// and the simulation runs.
TEST(IntervalFile, StaleKeyIsNotUsed) {
  IntervalParams p;
  p.frames = 6;
  std::vector<StoredInterval> out;
  ASSERT_TRUE(decode_interval_file(out, encode_interval_file({simulated(3, p)})));
  IntervalCache cache;
  for (const StoredInterval& e : out) cache.insert(e.key, e.result);
  std::shared_ptr<const IntervalResult> got;
  ASSERT_TRUE(cache.get(got, keys_for(3), p));  // the same inputs: read, not run
  EXPECT_EQ(cache.computations(), 0u);
  EXPECT_EQ(got.get(), out[0].result.get());
  IntervalParams q = p;
  q.convergence.cycles += 0.25;
  ASSERT_TRUE(cache.get(got, keys_for(3), q));  // other parameters: simulated
  EXPECT_EQ(cache.computations(), 1u);
  EXPECT_NE(got.get(), out[0].result.get());
  ASSERT_TRUE(cache.get(got, keys_for(3.5), p));  // other keys: simulated
  EXPECT_EQ(cache.computations(), 2u);
}

TEST(IntervalFile, TruncatedOrCorruptIsAnError) {
  IntervalParams p;
  p.frames = 5;
  const std::string bytes = encode_interval_file({simulated(2, p)});
  std::vector<StoredInterval> out;
  // Every truncation, and a flipped bit anywhere, is refused.
  for (size_t n = 0; n < bytes.size(); n += 7) {
    EXPECT_FALSE(decode_interval_file(out, std::string_view(bytes).substr(0, n))) << n;
    EXPECT_TRUE(out.empty());
  }
  for (size_t i = 0; i < bytes.size(); i += 13) {
    std::string b = bytes;
    b[i] = char(b[i] ^ 0x10);
    EXPECT_FALSE(decode_interval_file(out, b)) << i;
  }
  const std::string path = temp_path("truncated");
  {
    std::ofstream f(path, std::ios::binary);
    f << bytes.substr(0, bytes.size() / 2);
  }
  bool found = false;
  const Status s = read_interval_file(out, found, path);
  EXPECT_FALSE(s);
  EXPECT_TRUE(found);
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("truncated"), std::string::npos) << s.message();
  std::remove(path.c_str());
}

// Counts are checked against their bounds and the bytes left before any
// allocation: a valid checksum over absurd sizes is refused, not allocated.
TEST(IntervalFile, HugeCountsAreRefusedBeforeAllocating) {
  std::string b = encode_interval_file({});
  b.resize(b.size() - 8);
  const std::uint32_t huge = 0xffffffffu;
  std::memcpy(&b[12], &huge, 4);  // entries
  append_checksum(b);
  std::vector<StoredInterval> out;
  const Status s = decode_interval_file(out, b);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("entry count"), std::string::npos) << s.message();
}

// Past the checksum: bytes changed at random and the checksum made right
// again reach the parser's bounds checks; every such file decodes or is
// refused, and nothing decoded is larger than the file allows.
TEST(IntervalFile, MutatedBytesWithAValidChecksumNeverCrash) {
  IntervalParams p;
  p.frames = 4;
  const std::string good = encode_interval_file({simulated(2, p), simulated(-1, p)});
  std::uint64_t rng = 12345;
  auto next = [&rng] { return rng = rng * 6364136223846793005ull + 1442695040888963407ull; };
  size_t refused = 0;
  for (int i = 0; i < 3000; ++i) {
    std::string b = good.substr(0, good.size() - 8);
    const int edits = 1 + int(next() % 4);
    for (int e = 0; e < edits; ++e) {
      const size_t at = 12 + size_t(next() % (b.size() - 12));  // after magic and version
      b[at] = char(next() >> 56);
    }
    if (next() % 4 == 0) b.resize(12 + size_t(next() % (b.size() - 12)));
    append_checksum(b);
    std::vector<StoredInterval> out;
    if (!decode_interval_file(out, b)) {
      ++refused;
      EXPECT_TRUE(out.empty());
      continue;
    }
    size_t doubles = 0;
    for (const StoredInterval& s : out) {
      for (const auto& pose : s.result->joints) doubles += 2 * pose.size();
      for (const auto& a : s.result->angles) doubles += size_t(a.size());
      doubles += s.result->arrival.size();
    }
    EXPECT_LE(doubles * 8, b.size());
  }
  EXPECT_GT(refused, 0u);
}

// Poses of no joints take no bytes: a million of them is refused, not
// allocated.
TEST(IntervalFile, PosesWithoutJointsAreRefused) {
  auto r = std::make_shared<IntervalResult>();
  std::string b = encode_interval_file({StoredInterval{"k", r}});
  b.resize(b.size() - 8);
  const std::uint32_t many = 1u << 20;
  std::memcpy(&b[16 + 4 + 1], &many, 4);  // header, key length, key: the pose count
  append_checksum(b);
  std::vector<StoredInterval> out;
  const Status s = decode_interval_file(out, b);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find("pose sizes"), std::string::npos) << s.message();
}
