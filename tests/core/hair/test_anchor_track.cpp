// SPDX-License-Identifier: Apache-2.0
// anchorTrack's file (core/hair/anchor_track.h): a tracker's 'frame x y'
// rows read whatever the separators, linear between rows and held outside
// them, and bad rows named by line.
#include <gtest/gtest.h>

#include <string>

#include "core/hair/anchor_track.h"

using namespace celfx;
using namespace celfx::hair;

TEST(AnchorTrack, ReadsRowsAndInterpolatesLinearlyHeldOutside) {
  AnchorTrack t;
  ASSERT_TRUE(parse_anchor_track(t, "# tracker export\n\n1 10 20\r\n5,\t50, 20\n9\t50\t-20\n", "t.txt"));
  ASSERT_EQ(t.frames.size(), 3u);
  EXPECT_EQ(anchor_track_at(t, -3), Eigen::Vector2d(10, 20));  // held before
  EXPECT_EQ(anchor_track_at(t, 1), Eigen::Vector2d(10, 20));
  EXPECT_EQ(anchor_track_at(t, 3), Eigen::Vector2d(30, 20));    // half way
  EXPECT_EQ(anchor_track_at(t, 5), Eigen::Vector2d(50, 20));
  EXPECT_EQ(anchor_track_at(t, 8), Eigen::Vector2d(50, -10));
  EXPECT_EQ(anchor_track_at(t, 100), Eigen::Vector2d(50, -20));  // held after
}

TEST(AnchorTrack, BadRowsNameTheFileAndLine) {
  AnchorTrack t;
  Status s = parse_anchor_track(t, "1 2 3\n2 4\n", "head.txt");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("head.txt line 2"), std::string::npos) << s.message();
  s = parse_anchor_track(t, "1 2 3\n1 4 5\n", "head.txt");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("does not follow"), std::string::npos) << s.message();
  s = parse_anchor_track(t, "1 2 x3\n", "head.txt");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("'x3' is not a number"), std::string::npos) << s.message();
  EXPECT_FALSE(parse_anchor_track(t, "# nothing\n", "head.txt"));
  s = read_anchor_track(t, "/nonexistent/head.txt");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("anchorTrack: cannot read '/nonexistent/head.txt'"), std::string::npos);
}
