// SPDX-License-Identifier: Apache-2.0
// SVG keys: the keySVG list, locks read from id'd elements (librsvg +
// cairo), matched by id, and malformed files failing with the key named.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/vector/svg_keys.h"

using namespace celfx;
using namespace celfx::hair;
using namespace celfx::vector;
namespace fs = std::filesystem;

namespace {

fs::path write(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(CELFX_TEST_OUT) / "hair_svg_keys";
  fs::create_directories(dir);
  std::ofstream(dir / name) << text;
  return dir / name;
}

const char* kTwoLocks =
    "<svg xmlns='http://www.w3.org/2000/svg' width='100' height='80' viewBox='0 0 100 80'>"
    "<path id='left' d='M20 5 L32 5 L27 70 Z' fill='#603010' stroke='#100805' stroke-width='1.5'/>"
    "<g id='right'><path d='M60 5 L72 5 L70 60 Z' fill='#603010'/></g></svg>";

}  // namespace

TEST(SvgKeys, ParsesTheKeyList) {
  std::vector<std::pair<double, std::string>> k;
  ASSERT_TRUE(parse_key_svg(k, "13:b.svg; 1:a.svg"));
  ASSERT_EQ(k.size(), 2u);
  EXPECT_EQ(k[0].first, 1);
  EXPECT_EQ(k[0].second, "a.svg");
  EXPECT_EQ(k[1].second, "b.svg");
  Status s = parse_key_svg(k, "1:a.svg;b.svg");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("'b.svg' is not 'frame:file.svg'"), std::string::npos) << s.message();
  EXPECT_FALSE(parse_key_svg(k, "1.5:a.svg"));
  EXPECT_FALSE(parse_key_svg(k, "1:a.svg;1:b.svg"));
}

TEST(SvgKeys, OneLockPerIdInDocumentOrder) {
  if (!svg_supported()) GTEST_SKIP() << "built without librsvg/cairo";
  std::vector<KeyLock> locks;
  ASSERT_TRUE(rasterise_svg_locks(locks, write("two.svg", kTwoLocks).string(), Roi(0, 0, 100, 80), 1));
  ASSERT_EQ(locks.size(), 2u);
  EXPECT_EQ(locks[0].name, "left");
  EXPECT_EQ(locks[1].name, "right");
  // SVG y goes down, the canonical frame's up: the locks hang from the top.
  EXPECT_GT(locks[0].top_left.y(), 70);
  EXPECT_LT(locks[0].pixels.bounds().x2, 40);
  EXPECT_GT(locks[1].pixels.bounds().x1, 50);
  EXPECT_GT(locks[0].pixel_count, 300);
  // Twice the frame, twice the lock.
  std::vector<KeyLock> big;
  ASSERT_TRUE(rasterise_svg_locks(big, write("two.svg", kTwoLocks).string(), Roi(0, 0, 200, 160), 1));
  EXPECT_NEAR(double(big[0].pixel_count) / locks[0].pixel_count, 4.0, 0.5);
}

TEST(SvgKeys, BadFilesNameTheKey) {
  if (!svg_supported()) GTEST_SKIP() << "built without librsvg/cairo";
  std::vector<KeyLock> locks;
  Status s = rasterise_svg_locks(locks, write("bad.svg", "<svg><path id='a' d='M0 0 L1 1'</svg>").string(),
                                 Roi(0, 0, 50, 50), 13);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("key frame 13"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("malformed SVG"), std::string::npos) << s.message();
  s = rasterise_svg_locks(locks, (fs::path(CELFX_TEST_OUT) / "no_such.svg").string(), Roi(0, 0, 50, 50), 1);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("cannot open"), std::string::npos) << s.message();
  s = rasterise_svg_locks(locks,
                          write("noid.svg", "<svg xmlns='http://www.w3.org/2000/svg'><path d='M0 0 L9 9 L0 9 Z'/></svg>")
                              .string(),
                          Roi(0, 0, 50, 50), 1);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("has no id"), std::string::npos) << s.message();
  // One id per lock (fuzz_svg_keys, regress/svg_keys/repeated-id-makes-two-locks).
  s = rasterise_svg_locks(locks,
                          write("twice.svg", "<svg xmlns='http://www.w3.org/2000/svg'><circle id='c' cx='9' cy='9' r='4'/>"
                                             "<circle id='c' cx='30' cy='9' r='4'/></svg>")
                              .string(),
                          Roi(0, 0, 50, 50), 1);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("two elements under the root have the id 'c'"), std::string::npos) << s.message();
  // The same ids are needed in both keys.
  std::vector<KeyLock> a, b;
  ASSERT_TRUE(rasterise_svg_locks(a, write("two.svg", kTwoLocks).string(), Roi(0, 0, 100, 80), 1));
  std::string other = kTwoLocks;
  other.replace(other.find("id='right'"), 10, "id='fringe'");
  ASSERT_TRUE(rasterise_svg_locks(b, write("other.svg", other).string(), Roi(0, 0, 100, 80), 13));
  std::vector<int> m;
  s = match_locks_by_name(m, a, b, 1, 13);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("lock 'right' of key frame 1 has no counterpart in key frame 13"), std::string::npos)
      << s.message();
}
