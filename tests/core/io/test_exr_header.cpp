// SPDX-License-Identifier: Apache-2.0
// The OpenEXR header check read_layers makes before OpenEXR allocates what a
// header claims (exr_header.h).
#include <OpenImageIO/imagebuf.h>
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

// OpenImageIO 2.4 aborts on such a channel (fuzz_image_read,
// regress/image_read/openexr-channel-pixel-type-aborts-oiio).
TEST(ExrHeader, UndefinedPixelTypeFails) {
  auto header = [](uint32_t pixel_type) {
    const std::string chlist = std::string("G\0", 2) + le32(int32_t(pixel_type)) + std::string(4, '\0') +
                               le32(1) + le32(1) + '\0';
    return le32(20000630) + le32(2) + std::string("channels\0chlist\0", 16) + le32(int32_t(chlist.size())) +
           chlist + '\0';
  };
  EXPECT_TRUE(check_exr_header_sizes(header(1), header(1).size(), "half.exr"));
  const Status s = check_exr_header_sizes(header(0xfb00), header(0xfb00).size(), "odd.exr");
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  EXPECT_NE(s.message().find("odd.exr: malformed OpenEXR header: channel 'G' has pixel type 64256"),
            std::string::npos)
      << s.message();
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

// A header may claim a plausible size that the bytes cannot hold (found by
// fuzz_image_read: 60 bytes read as a 12546 x 2521 WebP); whatever the
// format, read_layers refuses what is over OpenImageIO's own image size
// limit before it allocates the frame.
TEST(ExrHeader, ReadLayersHonoursTheImageSizeLimit) {
  const std::string path = test::fresh_out_dir("image_size_limit") + "/big.exr";
  OIIO::ImageBuf big(OIIO::ImageSpec(300, 300, 4, OIIO::TypeDesc::HALF));  // 1.4 MB as float
  ASSERT_TRUE(big.write(path));
  LayerSet set;
  EXPECT_TRUE(read_layers(set, path));
  const int before = OIIO::get_int_attribute("limits:imagesize_MB");
  OIIO::attribute("limits:imagesize_MB", 1);
  const Status s = read_layers(set, path);
  OIIO::attribute("limits:imagesize_MB", before);
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  EXPECT_NE(s.message().find("300 x 300 x 4 channels is 1 MB as float, over the limit of 1 MB"), std::string::npos)
      << s.message();
}

}  // namespace
}  // namespace celfx
