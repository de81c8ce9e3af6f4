// SPDX-License-Identifier: Apache-2.0
// Reading the real files in tests/data (see tests/data/SOURCES.md), checked
// against OpenImageIO read directly.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "core/io/exr_io.h"
#include "io_test_util.h"

namespace celfx {
namespace {

namespace fs = std::filesystem;
using test::data_path;
using test::fresh_out_dir;

struct Raw {
  OIIO::ImageSpec spec;
  std::vector<float> px;  // file order: rows top-down, all channels
};

// Subimage `sub` of `path` as floats, straight from OIIO.
Raw read_raw(const std::string& path, int sub = 0) {
  Raw r;
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  EXPECT_TRUE(in) << OIIO::geterror();
  if (!in) return r;
  r.spec = in->spec(sub, 0);
  r.px.resize(size_t(r.spec.width) * r.spec.height * r.spec.nchannels);
  EXPECT_TRUE(in->read_image(sub, 0, 0, r.spec.nchannels, OIIO::TypeFloat, r.px.data())) << in->geterror();
  return r;
}

// Expects every file pixel of channels [c0, c0 + layer channels) at the
// flipped canonical position y' = dy0 + dy1 - y.
int compare_with_raw(const Raw& raw, int c0, const Layer& layer) {
  const OIIO::ImageSpec& s = raw.spec;
  const int flip = s.full_y + (s.full_y + s.full_height - 1);
  int bad = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x)
      for (int c = 0; c < layer.image.nchannels(); ++c) {
        const float want = raw.px[(size_t(y) * s.width + x) * s.nchannels + size_t(c0 + c)];
        const float* p = layer.image.view().pixel_checked(s.x + x, flip - (s.y + y));
        if (!p || !(p[c] == want || (std::isnan(want) && std::isnan(p[c])))) {
          if (++bad <= 5)
            ADD_FAILURE() << layer.name << " file pixel (" << x << "," << y << ") ch " << c << ": got "
                          << (p ? p[c] : -999.0f) << " want " << want;
        }
      }
  return bad;
}

TEST(RealFiles, DisplayWindowEqualsDataWindow) {
  LayerSet f;
  Status s = read_layers(f, data_path("exr/DisplayWindow_t01.exr"));
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(f.display_window, Roi(0, 0, 400, 300));
  ASSERT_EQ(f.layers.size(), 1u);
  const Layer& rgb = f.layers[0];
  EXPECT_EQ(rgb.name, "rgba");
  EXPECT_EQ(rgb.channels, (std::vector<std::string>{"R", "G", "B"}));
  EXPECT_EQ(rgb.storage, StorageType::Half);
  EXPECT_EQ(rgb.image.bounds(), Roi(0, 0, 400, 300));
  EXPECT_EQ(compare_with_raw(read_raw(data_path("exr/DisplayWindow_t01.exr")), 0, rgb), 0);
  EXPECT_EQ(f.metadata.get_string("oiio:ColorSpace"), "Linear");
  EXPECT_FALSE(f.metadata.contains("compression"));
}

TEST(RealFiles, DataWindowInsideDisplayWindowIsFlipped) {
  const std::string path = data_path("exr/DisplayWindow_t08.exr");
  LayerSet f;
  Status s = read_layers(f, path);
  ASSERT_TRUE(s) << s.message();
  EXPECT_EQ(f.display_window, Roi(0, 0, 501, 401));
  ASSERT_EQ(f.layers.size(), 1u);
  const Layer& rgb = f.layers[0];
  // File data window x 30..429, y 40..339 in a display window y 0..400:
  // canonical rows 400-339 = 61 .. 400-40 = 360.
  EXPECT_EQ(rgb.image.bounds(), Roi(30, 61, 430, 361));
  const Raw raw = read_raw(path);
  ASSERT_EQ(raw.spec.x, 30);
  ASSERT_EQ(raw.spec.y, 40);
  // One pixel checked by hand: file (x=30+17, y=40+5) lands at (47, 355).
  const size_t i = (size_t(5) * raw.spec.width + 17) * 3;
  EXPECT_EQ(rgb.image.pixel(47, 355)[0], raw.px[i + 0]);
  EXPECT_EQ(rgb.image.pixel(47, 355)[1], raw.px[i + 1]);
  EXPECT_EQ(rgb.image.pixel(47, 355)[2], raw.px[i + 2]);
  // The file's top data row is the layer's top row.
  EXPECT_EQ(rgb.image.pixel(30, 360)[0], raw.px[0]);
  EXPECT_EQ(compare_with_raw(raw, 0, rgb), 0);
}

TEST(RealFiles, BeachballSinglePartGroupsTwentyChannels) {
  const std::string path = data_path("exr/Beachball_singlepart.0001.exr");
  LayerSet f;
  Status s = read_layers(f, path);
  ASSERT_TRUE(s) << s.message();
  std::vector<std::pair<std::string, std::vector<std::string>>> want = {
      {"rgba", {"R", "G", "B", "A"}},
      {"depth", {"Z"}},
      {"disparityL", {"x", "y"}},
      {"disparityR", {"x", "y"}},
      {"forward.left", {"u", "v"}},
      {"forward.right", {"u", "v"}},
      {"left", {"R", "G", "B", "A", "Z"}},
      {"whitebarmask.left", {"mask"}},
      {"whitebarmask.right", {"mask"}},
  };
  ASSERT_EQ(f.layers.size(), want.size());
  const Raw raw = read_raw(path);
  EXPECT_EQ(f.display_window, Roi(0, 0, 2048, 1556));
  int c0 = 0;
  for (size_t i = 0; i < want.size(); ++i) {
    EXPECT_EQ(f.layers[i].name, want[i].first);
    EXPECT_EQ(f.layers[i].channels, want[i].second) << want[i].first;
    // Data window x 654..1564, y 245..1120 -> canonical rows 1555-1120 .. 1555-245.
    EXPECT_EQ(f.layers[i].image.bounds(), Roi(654, 435, 1565, 1311));
    EXPECT_EQ(compare_with_raw(raw, c0, f.layers[i]), 0) << want[i].first;
    c0 += int(want[i].second.size());
  }
  EXPECT_EQ(c0, 20);
  EXPECT_TRUE(f.metadata.contains("multiView"));
  EXPECT_FALSE(f.metadata.contains("name"));
}

TEST(RealFiles, BeachballMultiPartReadsEveryPart) {
  const std::string path = data_path("exr/Beachball_multipart.0001.exr");
  LayerSet f;
  Status s = read_layers(f, path);
  ASSERT_TRUE(s) << s.message();
  // Parts forward_left/forward_right both hold "forward.u/v" and
  // whitebarmask_left/right both "whitebarmask.mask": the clashing layers
  // take their part's name; the others keep theirs.
  const std::vector<std::string> names = {"rgba_right",  "depth_left", "forward_left",  "whitebarmask_left",
                                          "rgba_left",   "depth_right", "forward_right", "disparityL",
                                          "disparityR", "whitebarmask_right"};
  ASSERT_EQ(f.layers.size(), names.size());
  for (int part = 0; part < 10; ++part) {
    const Layer& l = f.layers[size_t(part)];
    SCOPED_TRACE(l.name);
    EXPECT_EQ(l.name, names[size_t(part)]);
    const Raw raw = read_raw(path, part);
    EXPECT_EQ(l.image.nchannels(), raw.spec.nchannels);
    const int flip = raw.spec.full_y + raw.spec.full_y + raw.spec.full_height - 1;
    EXPECT_EQ(l.image.bounds(), Roi(raw.spec.x, flip - (raw.spec.y + raw.spec.height - 1),
                                    raw.spec.x + raw.spec.width, flip - raw.spec.y + 1));
    EXPECT_EQ(compare_with_raw(raw, 0, l), 0);
    // The stereo view is per part, so it lives on the layer.
    EXPECT_EQ(l.metadata.get_string("view"), raw.spec.get_string_attribute("view"));
  }
  EXPECT_EQ(f.find("rgba_right")->channels, (std::vector<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(f.find("depth_left")->channels, (std::vector<std::string>{"Z"}));
  EXPECT_EQ(f.find("forward_left")->channels, (std::vector<std::string>{"u", "v"}));
  EXPECT_EQ(f.find("disparityL")->channels, (std::vector<std::string>{"x", "y"}));
  EXPECT_EQ(f.find("whitebarmask_right")->image.bounds().width(), 386);
  EXPECT_FALSE(f.metadata.contains("view"));
  EXPECT_EQ(f.metadata.get_string("oiio:ColorSpace"), "Linear");
  EXPECT_EQ(f.display_window, Roi(0, 0, 2048, 1556));
}

TEST(RealFiles, MultiPartSurvivesWriteAndRead) {
  const std::string dir = fresh_out_dir("beachball_rt");
  LayerSet f;
  ASSERT_TRUE(read_layers(f, data_path("exr/Beachball_multipart.0001.exr")));
  WriteOptions opt;
  opt.multipart = true;
  opt.compression = "zips";
  const std::string out = dir + "/beachball.exr";
  Status ws = write_layers(out, f, opt);
  ASSERT_TRUE(ws) << ws.message();
  LayerSet g;
  ASSERT_TRUE(read_layers(g, out));
  ASSERT_EQ(g.layers.size(), f.layers.size());
  for (size_t i = 0; i < f.layers.size(); ++i) {
    EXPECT_EQ(g.layers[i].name, f.layers[i].name);
    EXPECT_EQ(g.layers[i].metadata.get_string("view"), f.layers[i].metadata.get_string("view"));
    EXPECT_EQ(test::compare_layer(f.layers[i], g.layers[i]), 0) << f.layers[i].name;
    EXPECT_EQ(g.layers[i].image.bounds(), f.layers[i].image.bounds());
  }
}

TEST(RealFiles, DeepFileIsRejectedByName) {
  const std::string path = data_path("exr/v2_LowResLeftView_Trunks.exr");
  LayerSet f;
  Status s = read_layers(f, path);
  EXPECT_FALSE(s);
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("deep"), std::string::npos) << s.message();
}

TEST(RealFiles, TruncatedExrIsAnErrorNamingTheFile) {
  const std::string dir = fresh_out_dir("truncated");
  const std::string src = data_path("exr/Beachball_singlepart.0001.exr");
  std::ifstream in(src, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_GT(bytes.size(), 1000u);
  for (size_t keep : {bytes.size() / 2, size_t(300), size_t(10)}) {
    SCOPED_TRACE(keep);
    const std::string path = dir + "/cut_" + std::to_string(keep) + ".exr";
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::streamsize(keep));
    LayerSet f;
    Status s = read_layers(f, path);
    EXPECT_FALSE(s);
    EXPECT_EQ(s.code(), StatusCode::BadInput);
    EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
    EXPECT_TRUE(f.layers.empty());
  }
}

TEST(RealFiles, PngIsFlippedAndNotConverted) {
  const std::string path = data_path("characters/tux_walk/walk-0.png");
  LayerSet f;
  Status s = read_layers(f, path);
  ASSERT_TRUE(s) << s.message();
  ASSERT_EQ(f.layers.size(), 1u);
  const Layer& l = f.layers[0];
  EXPECT_EQ(l.name, "rgba");
  EXPECT_EQ(l.channels, (std::vector<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(l.image.bounds(), Roi(0, 0, 64, 80));
  EXPECT_EQ(f.display_window, Roi(0, 0, 64, 80));
  EXPECT_EQ(f.metadata.get_string("oiio:ColorSpace"), "sRGB");
  EXPECT_EQ(f.metadata.get_int("oiio:UnassociatedAlpha"), 1);

  // The raw 8-bit codes, straight from OIIO.
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  ASSERT_TRUE(in);
  std::vector<unsigned char> codes(64 * 80 * 4);
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeUInt8, codes.data()));
  int bad = 0, partial_alpha = 0;
  for (int y = 0; y < 80; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 4; ++c) {
        const unsigned char code = codes[(size_t(y) * 64 + x) * 4 + c];
        // PNG row 0 (top) is canonical row 79 (top).
        const float v = l.image.pixel(x, 79 - y)[c];
        bad += v != float(code) / 255.0f;
        bad += v < 0.0f || v > 1.0f;
        partial_alpha += c == 3 && code > 0 && code < 255;
      }
  EXPECT_EQ(bad, 0);
  EXPECT_GT(partial_alpha, 0);  // soft edges exist, and were not premultiplied away
}

TEST(RealFiles, OneChannelPngAndJpeg) {
  LayerSet mask;
  Status s = read_layers(mask, data_path("silhouettes/horse_binary_fg255.png"));
  ASSERT_TRUE(s) << s.message();
  ASSERT_EQ(mask.layers.size(), 1u);
  EXPECT_EQ(mask.layers[0].name, "y");
  EXPECT_EQ(mask.layers[0].channels, std::vector<std::string>{"Y"});
  EXPECT_EQ(mask.layers[0].image.bounds(), Roi(0, 0, 400, 328));
  for (int y = 0; y < 328; y += 7)
    for (int x = 0; x < 400; x += 7) {
      const float v = mask.layers[0].image.pixel(x, y)[0];
      EXPECT_TRUE(v == 0.0f || v == 1.0f) << v;
    }

  LayerSet jpg;
  s = read_layers(jpg, data_path("backgrounds/bg_meadow.jpg"));
  ASSERT_TRUE(s) << s.message();
  ASSERT_EQ(jpg.layers.size(), 1u);
  EXPECT_EQ(jpg.layers[0].name, "rgba");
  EXPECT_EQ(jpg.layers[0].channels, (std::vector<std::string>{"R", "G", "B"}));
  EXPECT_EQ(jpg.display_window, Roi(0, 0, 1280, 720));
  EXPECT_EQ(jpg.metadata.get_string("oiio:ColorSpace"), "sRGB");
}

TEST(RealFiles, EveryExrInTheDataFolder) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(data_path("exr"))) {
    if (e.path().extension() != ".exr") continue;
    ++n;
    LayerSet f;
    Status s = read_layers(f, e.path().string());
    const bool deep = e.path().filename().string().find("v2_") == 0;
    EXPECT_EQ(bool(s), !deep) << e.path() << ": " << s.message();
    if (s) {
      EXPECT_FALSE(f.layers.empty());
      for (const Layer& l : f.layers) EXPECT_EQ(size_t(l.image.nchannels()), l.channels.size());
    }
  }
  EXPECT_EQ(n, 5);
}

}  // namespace
}  // namespace celfx
