// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "core/io/validate.h"
#include "io_test_util.h"

namespace celfx {
namespace {

TEST(Validate, FiniteLayerPasses) {
  Layer l = test::make_layer("rgba", {"R", "G", "B", "A"}, Roi(-3, -2, 20, 10), StorageType::Half, 1);
  EXPECT_TRUE(check_finite(l, "plate.exr"));
  LayerSet f;
  f.put(l);
  EXPECT_TRUE(check_finite(f, "plate.exr"));
}

TEST(Validate, ReportsFirstNonFiniteAndCount) {
  Layer l = test::make_layer("shadow", {"R", "G", "B", "A"}, Roi(-3, -2, 20, 10), StorageType::Float, 2);
  l.image.pixel(5, 7)[1] = std::numeric_limits<float>::quiet_NaN();
  l.image.pixel(9, 8)[0] = std::numeric_limits<float>::infinity();  // later in scan order (row 8)
  l.image.pixel(-3, 9)[3] = -std::numeric_limits<float>::infinity();
  Status s = check_finite(l, "\"/renders/sh010.0042.exr\"");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  const std::string& m = s.message();
  EXPECT_NE(m.find("/renders/sh010.0042.exr"), std::string::npos) << m;
  EXPECT_NE(m.find("layer \"shadow\""), std::string::npos) << m;
  EXPECT_NE(m.find("3 non-finite values (1 NaN, 2 Inf)"), std::string::npos) << m;
  EXPECT_NE(m.find("NaN at pixel (5, 7) channel \"G\""), std::string::npos) << m;

  LayerSet f;
  f.put(test::make_layer("rgba", {"R"}, Roi(0, 0, 4, 4), StorageType::Half, 1));
  f.put(l);
  Status fs = check_finite(f, "frame 42");
  ASSERT_FALSE(fs);
  EXPECT_NE(fs.message().find("frame 42: layer \"shadow\""), std::string::npos) << fs.message();

  Status vs = check_finite(l.image.view(), "diff");
  ASSERT_FALSE(vs);
  EXPECT_NE(vs.message().find("(5, 7) channel 1"), std::string::npos) << vs.message();
}

TEST(Validate, InfinityAlone) {
  Layer l = test::make_layer("N", {"X", "Y", "Z"}, Roi(0, 0, 3, 3), StorageType::Float, 3);
  l.image.pixel(2, 0)[2] = -std::numeric_limits<float>::infinity();
  Status s = check_finite(l, "ctx");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("1 non-finite value (0 NaN, 1 Inf); first: -Inf at pixel (2, 0) channel \"Z\""),
            std::string::npos)
      << s.message();
}

}  // namespace
}  // namespace celfx
