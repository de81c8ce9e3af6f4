// SPDX-License-Identifier: Apache-2.0
// The OpenEXR header check read_layers makes before OpenEXR allocates what a
// header claims (exr_header.h).
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "core/io/exr_header.h"
#include "core/io/exr_io.h"
#include "io_test_util.h"

namespace celfx {
namespace {

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::string le32(int32_t v) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[size_t(i)] = char((uint32_t(v) >> (8 * i)) & 0xffu);
  return s;
}

// Magic, version 2 (single part), one attribute, end of header.
std::string one_attribute_header(int32_t claimed, const std::string& value) {
  return le32(20000630) + le32(2) + std::string("comments\0string\0", 16) + le32(claimed) + value + '\0';
}

TEST(ExrHeader, RealFilesPass) {
  for (const char* f : {"exr/Beachball_singlepart.0001.exr", "exr/Beachball_multipart.0001.exr",
                        "exr/DisplayWindow_t01.exr"}) {
    const std::string bytes = file_bytes(test::data_path(f));
    ASSERT_FALSE(bytes.empty()) << f;
    EXPECT_TRUE(check_exr_header_sizes(bytes, bytes.size(), f)) << f;
  }
}

TEST(ExrHeader, AttributeLargerThanTheFileFails) {
  const std::string ok = one_attribute_header(2, "hi");
  EXPECT_TRUE(check_exr_header_sizes(ok, ok.size(), "ok.exr"));
  const std::string bad = one_attribute_header(1768685568, "hi");
  const Status s = check_exr_header_sizes(bad, bad.size(), "bad.exr");
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  EXPECT_NE(s.message().find("bad.exr: malformed OpenEXR header: attribute 'comments' (string) claims 1768685568"),
            std::string::npos)
      << s.message();
  EXPECT_FALSE(check_exr_header_sizes(one_attribute_header(-1, ""), 40, "neg.exr"));
}

TEST(ExrHeader, OtherFormatsAndShortPrefixesPass) {
  EXPECT_TRUE(check_exr_header_sizes("\x89PNG\r\n\x1a\n", 8, "a.png"));
  // A prefix that ends inside the header: OpenEXR reports truncation itself.
  const std::string bad = one_attribute_header(1768685568, "hi");
  EXPECT_TRUE(check_exr_header_sizes(bad.substr(0, 20), 1u << 31, "cut.exr"));
}

TEST(ExrHeader, ReadLayersRefusesBeforeOpenExrAllocates) {
  const std::string dir = test::fresh_out_dir("exr_header");
  const std::string path = dir + "/claims.exr";
  {
    std::ofstream out(path, std::ios::binary);
    out << one_attribute_header(1768685568, "hi");
  }
  LayerSet set;
  const Status s = read_layers(set, path);
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  EXPECT_NE(s.message().find("claims 1768685568 bytes"), std::string::npos) << s.message();
}

}  // namespace
}  // namespace celfx
