// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <fstream>

#include "core/io/sequence.h"
#include "io_test_util.h"

namespace celfx {
namespace {

FramePattern parsed(const std::string& text) {
  FramePattern p;
  Status s = FramePattern::parse(p, text);
  EXPECT_TRUE(s) << text << ": " << s.message();
  return p;
}

TEST(Sequence, HashPattern) {
  FramePattern p = parsed("/shots/sh010/comp.####.exr");
  EXPECT_TRUE(p.is_sequence());
  EXPECT_EQ(p.width(), 4);
  EXPECT_EQ(p.prefix(), "/shots/sh010/comp.");
  EXPECT_EQ(p.suffix(), ".exr");
  EXPECT_EQ(p.path(1), "/shots/sh010/comp.0001.exr");
  EXPECT_EQ(p.path(1234), "/shots/sh010/comp.1234.exr");
  EXPECT_EQ(p.path(12345), "/shots/sh010/comp.12345.exr");  // never cut
  EXPECT_EQ(p.path(-1), "/shots/sh010/comp.-001.exr");       // printf's %04d
  EXPECT_EQ(parsed("a.#.png").path(7), "a.7.png");
  EXPECT_EQ(parsed("a.##.png").path(7), "a.07.png");
}

TEST(Sequence, AtAndPrintfPatterns) {
  EXPECT_EQ(parsed("x.@@@@.exr").path(42), "x.0042.exr");
  EXPECT_EQ(parsed("x.@@@.exr").width(), 3);
  EXPECT_EQ(parsed("x.%04d.exr").path(42), "x.0042.exr");
  EXPECT_EQ(parsed("x.%4d.exr").path(42), "x.0042.exr");
  EXPECT_EQ(parsed("x.%d.exr").path(42), "x.42.exr");
  EXPECT_EQ(parsed("x_%06d").path(3), "x_000003");
}

// Found by fuzz_frame_pattern (regress/frame_pattern/printf-width-over-31):
// widths up to the limit of 99 are written whole, not cut at 31 digits.
TEST(Sequence, WidePaddingIsWrittenWhole) {
  EXPECT_EQ(parsed("x.%77d.exr").path(5), "x." + std::string(76, '0') + "5.exr");
  EXPECT_EQ(parsed("x.%99d").path(-5), "x.-" + std::string(97, '0') + "5");
  EXPECT_EQ(parsed("x." + std::string(99, '#')).path(1), "x." + std::string(98, '0') + "1");
  FramePattern p;
  const Status s = FramePattern::parse(p, "x." + std::string(100, '#') + ".exr");
  EXPECT_EQ(s.code(), StatusCode::BadParam);
  EXPECT_NE(s.message().find("too wide"), std::string::npos) << s.message();
}

TEST(Sequence, PlainFilenames) {
  for (const char* name : {"plate.exr", "/a/b/c.png", "100%.png", "a%.b"}) {
    FramePattern p = parsed(name);
    EXPECT_FALSE(p.is_sequence()) << name;
    EXPECT_EQ(p.path(5), name);
    EXPECT_TRUE(p.frames_on_disk().empty());
  }
}

TEST(Sequence, BadPatterns) {
  FramePattern p = parsed("keep.####.exr");
  for (const char* bad : {"a.##.b.##.exr", "a.%04d.####.exr", "a.%s.exr", "a.%04x.exr", "a.%0123d.exr"}) {
    Status s = FramePattern::parse(p, bad);
    EXPECT_EQ(s.code(), StatusCode::BadParam) << bad;
    EXPECT_NE(s.message().find(bad), std::string::npos) << s.message();
  }
  EXPECT_EQ(p.pattern(), "keep.####.exr");  // untouched on failure
}

TEST(Sequence, FramesOnDisk) {
  const std::string dir = test::fresh_out_dir("sequence");
  for (const char* name : {"shot.0001.exr", "shot.0002.exr", "shot.0010.exr", "shot.12345.exr", "shot.-003.exr",
                           "shot.001.exr",                       // wrong padding
                           "shot.00010.exr",                     // padded too far
                           "shot.abcd.exr", "shot.0005.exr.bak", "other.0003.exr",
                           ".shot.0004.exr.celfx-tmp-1-0.exr"})  // a write in progress
    std::ofstream(dir + "/" + name) << "x";
  std::filesystem::create_directory(dir + "/shot.0006.exr");
  FramePattern p = parsed(dir + "/shot.####.exr");
  EXPECT_EQ(p.frames_on_disk(), (std::vector<int>{-3, 1, 2, 10, 12345}));
  EXPECT_EQ(parsed(dir + "/shot.%04d.exr").frames_on_disk(), p.frames_on_disk());
  // "###": "001" and (printf never cuts) "12345"; "0001", "-003" are not ###.
  EXPECT_EQ(parsed(dir + "/shot.###.exr").frames_on_disk(), (std::vector<int>{1, 12345}));
  EXPECT_TRUE(parsed(dir + "/missing/shot.####.exr").frames_on_disk().empty());
}

TEST(Sequence, FrameRanges) {
  std::vector<int> f;
  ASSERT_TRUE(parse_frame_range(f, "5"));
  EXPECT_EQ(f, std::vector<int>{5});
  ASSERT_TRUE(parse_frame_range(f, "1-10"));
  EXPECT_EQ(f, (std::vector<int>{1, 2, 3, 4, 5, 6, 7, 8, 9, 10}));
  ASSERT_TRUE(parse_frame_range(f, "1-10x2"));
  EXPECT_EQ(f, (std::vector<int>{1, 3, 5, 7, 9}));
  ASSERT_TRUE(parse_frame_range(f, " 1-3, 8 ,10-20x5"));
  EXPECT_EQ(f, (std::vector<int>{1, 2, 3, 8, 10, 15, 20}));
  ASSERT_TRUE(parse_frame_range(f, "-2-1"));
  EXPECT_EQ(f, (std::vector<int>{-2, -1, 0, 1}));
  ASSERT_TRUE(parse_frame_range(f, "-5--4"));
  EXPECT_EQ(f, (std::vector<int>{-5, -4}));
  ASSERT_TRUE(parse_frame_range(f, "7-7"));
  EXPECT_EQ(f, std::vector<int>{7});
}

TEST(Sequence, BadFrameRanges) {
  std::vector<int> f = {99};
  for (const char* bad : {"", "  ", "a", "1-", "1-x2", "1-10x0", "1-10x-2", "10-1", "1,,2", "1-10y2", "5,", "1.5",
                          "99999999999"}) {
    Status s = parse_frame_range(f, bad);
    EXPECT_EQ(s.code(), StatusCode::BadParam) << "\"" << bad << "\"";
    EXPECT_NE(s.message().find("frame range \"" + std::string(bad) + "\""), std::string::npos) << s.message();
  }
  EXPECT_EQ(f, std::vector<int>{99});
}

TEST(Sequence, TenMillionFramesAtMost) {
  // The limit counts the item's own frames: 0-9999999 is 10,000,000 frames,
  // 0-10000000 one more (fuzz_frame_pattern found 10,000,001 accepted).
  std::vector<int> f;
  EXPECT_TRUE(parse_frame_range(f, "0-9999999"));
  EXPECT_EQ(f.size(), 10000000u);
  f = {99};
  for (const char* bad : {"0-10000000", "020477745-30477745", "1,0-9999999"}) {
    const Status s = parse_frame_range(f, bad);
    EXPECT_FALSE(s) << bad;
    EXPECT_NE(s.message().find("more than 10 million frames"), std::string::npos) << s.message();
  }
  EXPECT_EQ(f, std::vector<int>{99});
}

}  // namespace
}  // namespace celfx
