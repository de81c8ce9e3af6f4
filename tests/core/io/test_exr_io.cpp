// SPDX-License-Identifier: Apache-2.0
// Writing and reading synthetic frames; error paths.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/io/exr_io.h"
#include "io_test_util.h"

namespace celfx {
namespace {

namespace fs = std::filesystem;
using test::compare_layer;
using test::dir_entries;
using test::fresh_out_dir;
using test::make_layer;

// rgba (half) over the display window, shadow (float) inside it, N (float)
// sticking out of it on every side, depth (float), all with their own data
// windows, plus frame metadata of three types.
LayerSet synthetic_frame() {
  LayerSet f;
  f.display_window = Roi(0, 0, 64, 48);
  f.pixel_aspect = 2.0f;
  f.put(make_layer("rgba", {"R", "G", "B", "A"}, Roi(0, 0, 64, 48), StorageType::Half, 1));
  f.put(make_layer("shadow", {"R", "G", "B", "A"}, Roi(10, 5, 40, 30), StorageType::Float, 2));
  f.put(make_layer("N", {"X", "Y", "Z"}, Roi(-4, -3, 70, 52), StorageType::Float, 3));
  f.put(make_layer("depth", {"Z"}, Roi(3, 20, 33, 47), StorageType::Float, 4));
  f.put(make_layer("matte", {"mask"}, Roi(60, 40, 64, 48), StorageType::Half, 5));
  f.metadata.attribute("celfx:shot", "sq010_sh020");
  f.metadata.attribute("celfx:take", 7);
  f.metadata.attribute("celfx:gain", 1.25f);
  return f;
}

void expect_metadata_kept(const LayerSet& got) {
  EXPECT_EQ(got.metadata.get_string("celfx:shot"), "sq010_sh020");
  EXPECT_EQ(got.metadata.get_int("celfx:take"), 7);
  EXPECT_EQ(got.metadata.getattributetype("celfx:take"), OIIO::TypeInt);
  EXPECT_EQ(got.metadata.get_float("celfx:gain"), 1.25f);
  EXPECT_EQ(got.metadata.getattributetype("celfx:gain"), OIIO::TypeFloat);
  // Structural attributes are recomputed, never carried as metadata.
  EXPECT_FALSE(got.metadata.contains("compression"));
  EXPECT_FALSE(got.metadata.contains("PixelAspectRatio"));
  EXPECT_FALSE(got.metadata.contains("oiio:subimages"));
}

void expect_no_temp_files(const std::string& dir) {
  for (const std::string& n : dir_entries(dir)) EXPECT_EQ(n.find(".celfx-tmp"), std::string::npos) << n;
}

TEST(ExrIo, SinglePartRoundTripIsExact) {
  const std::string dir = fresh_out_dir("single_part");
  const LayerSet src = synthetic_frame();
  for (const char* comp : {"zip", "zips", "piz", "none", "rle", "zip:9"}) {
    SCOPED_TRACE(comp);
    const std::string path = dir + "/frame_" + std::string(comp).substr(0, 4) + ".exr";
    WriteOptions opt;
    opt.compression = comp;
    Status ws = write_layers(path, src, opt);
    ASSERT_TRUE(ws) << ws.message();
    LayerSet got;
    Status rs = read_layers(got, path);
    ASSERT_TRUE(rs) << rs.message();
    EXPECT_EQ(got.display_window, src.display_window);
    EXPECT_EQ(got.pixel_aspect, 2.0f);
    ASSERT_EQ(got.layers.size(), src.layers.size());
    const Roi uni = src.data_window();
    EXPECT_EQ(uni, Roi(-4, -3, 70, 52));
    for (const Layer& want : src.layers) {
      const Layer* g = got.find(want.name);
      ASSERT_NE(g, nullptr) << want.name;
      EXPECT_EQ(g->image.bounds(), uni) << want.name;  // one part: the union data window, zero padded
      EXPECT_EQ(compare_layer(want, *g), 0) << want.name;
    }
    expect_metadata_kept(got);
  }
  expect_no_temp_files(dir);
}

TEST(ExrIo, MultiPartRoundTripKeepsEachDataWindow) {
  const std::string dir = fresh_out_dir("multi_part");
  LayerSet src = synthetic_frame();
  src.find("shadow")->metadata.attribute("view", "left");  // per-part attribute
  const std::string path = dir + "/frame.exr";
  WriteOptions opt;
  opt.multipart = true;
  opt.compression = "piz";
  Status ws = write_layers(path, src, opt);
  ASSERT_TRUE(ws) << ws.message();

  {  // the file really has one named part per layer
    auto in = OIIO::ImageInput::open(path);
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().get_int_attribute("oiio:subimages"), 5);
    std::vector<std::string> names;
    for (int s = 0; s < 5; ++s) names.push_back(in->spec(s, 0).get_string_attribute("oiio:subimagename"));
    EXPECT_EQ(names, (std::vector<std::string>{"rgba", "shadow", "N", "depth", "matte"}));
  }

  LayerSet got;
  Status rs = read_layers(got, path);
  ASSERT_TRUE(rs) << rs.message();
  ASSERT_EQ(got.layers.size(), src.layers.size());
  for (size_t i = 0; i < src.layers.size(); ++i) {
    const Layer& want = src.layers[i];
    const Layer& g = got.layers[i];  // part order is layer order
    EXPECT_EQ(g.name, want.name);
    EXPECT_EQ(g.image.bounds(), want.image.bounds()) << want.name;
    EXPECT_EQ(compare_layer(want, g), 0) << want.name;
  }
  EXPECT_EQ(got.display_window, src.display_window);
  expect_metadata_kept(got);
  EXPECT_EQ(got.find("shadow")->metadata.get_string("view"), "left");
  EXPECT_FALSE(got.metadata.contains("view"));
  EXPECT_FALSE(got.find("rgba")->metadata.contains("view"));
  expect_no_temp_files(dir);
}

TEST(ExrIo, StorageOptionOverridesEveryLayer) {
  const std::string dir = fresh_out_dir("storage_option");
  const LayerSet src = synthetic_frame();  // half and float layers
  for (StorageType want : {StorageType::Half, StorageType::Float}) {
    for (bool multipart : {false, true}) {
      SCOPED_TRACE(std::string(want == StorageType::Half ? "half" : "float") + (multipart ? ", multipart" : ""));
      const std::string path = dir + "/frame.exr";
      WriteOptions opt;
      opt.storage = want;
      opt.multipart = multipart;
      ASSERT_TRUE(write_layers(path, src, opt));
      LayerSet got;
      ASSERT_TRUE(read_layers(got, path));
      ASSERT_EQ(got.layers.size(), src.layers.size());
      for (const Layer& l : got.layers) EXPECT_EQ(l.storage, want) << l.name;
      // Float keeps every value; half rounds each to the nearest half.
      for (const Layer& l : src.layers) {
        Layer stored = l;
        stored.storage = want;
        EXPECT_EQ(compare_layer(stored, *got.find(l.name)), 0) << l.name;
      }
    }
  }
}

TEST(ExrIo, ClashingAndUnnamedChannelsReadAndWriteBack) {
  // Bare R/G/B/A beside rgba.R/G/B/A, and ".Y" (no layer name): every
  // channel is read, and what is read writes back to the same layers.
  const std::string dir = fresh_out_dir("clashing_names");
  const std::string path = dir + "/clash.exr", again = dir + "/again.exr";
  const std::vector<std::string> names = {"R", "G", "B", "A", "rgba.R", "rgba.G", "rgba.B", "rgba.A", ".Y"};
  {
    OIIO::ImageSpec spec(4, 3, int(names.size()), OIIO::TypeFloat);
    spec.channelnames = names;
    spec.alpha_channel = 3;
    std::vector<float> px(size_t(4 * 3) * names.size());
    for (size_t i = 0; i < px.size(); ++i) px[i] = float(i % names.size()) + 0.5f;  // channel k holds k + 0.5
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out && out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeFloat, px.data()));
    ASSERT_TRUE(out->close());
  }
  LayerSet got;
  ASSERT_TRUE(read_layers(got, path));
  const Layer* main = got.find("rgba");
  const Layer* second = got.find("rgba_2");
  const Layer* unnamed = got.find("");
  ASSERT_TRUE(main && second && unnamed);
  EXPECT_EQ(got.layers.size(), 3u);
  EXPECT_EQ(main->channels, (std::vector<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(second->channels, (std::vector<std::string>{"R", "G", "B", "A"}));
  EXPECT_EQ(unnamed->channels, (std::vector<std::string>{"Y"}));
  EXPECT_EQ(main->image.pixel(1, 1)[0], 0.5f);     // bare R
  EXPECT_EQ(second->image.pixel(1, 1)[0], 4.5f);   // rgba.R
  EXPECT_EQ(unnamed->image.pixel(1, 1)[0], 8.5f);  // .Y
  ASSERT_TRUE(write_layers(again, got));
  LayerSet back;
  ASSERT_TRUE(read_layers(back, again));
  ASSERT_EQ(back.layers.size(), got.layers.size());
  for (const Layer& l : got.layers) {
    const Layer* b = back.find(l.name);
    ASSERT_NE(b, nullptr) << l.name;
    EXPECT_EQ(compare_layer(l, *b), 0) << l.name;
  }
  WriteOptions parts;
  parts.multipart = true;
  const Status st = write_layers(dir + "/parts.exr", got, parts);
  EXPECT_FALSE(st);
  EXPECT_NE(st.message().find("has no name"), std::string::npos) << st.message();
}

// read_layer_headers names the layers and channels read_layers gives,
// single- and multi-part, from the header alone.
TEST(ExrIo, LayerHeadersAreWhatReadLayersGives) {
  const std::string dir = fresh_out_dir("layer_headers");
  const LayerSet src = synthetic_frame();
  for (bool multipart : {false, true}) {
    const std::string path = dir + (multipart ? "/multi.exr" : "/single.exr");
    WriteOptions opt;
    opt.multipart = multipart;
    ASSERT_TRUE(write_layers(path, src, opt));
    LayerSet got;
    ASSERT_TRUE(read_layers(got, path));
    std::vector<LayerHeader> headers;
    ASSERT_TRUE(read_layer_headers(headers, path));
    ASSERT_EQ(headers.size(), got.layers.size()) << multipart;
    for (size_t i = 0; i < headers.size(); ++i) {
      EXPECT_EQ(headers[i].name, got.layers[i].name) << multipart;
      EXPECT_EQ(headers[i].channels, got.layers[i].channels) << got.layers[i].name;
    }
  }
  std::vector<LayerHeader> none;
  EXPECT_FALSE(read_layer_headers(none, dir + "/absent.exr"));
}

TEST(ExrIo, LossyCompressionStillReadsBack) {
  const std::string dir = fresh_out_dir("lossy");
  const LayerSet src = synthetic_frame();
  for (const char* comp : {"dwaa", "dwab", "b44", "pxr24"}) {
    SCOPED_TRACE(comp);
    WriteOptions opt;
    opt.compression = comp;
    opt.multipart = true;
    const std::string path = dir + "/" + comp + ".exr";
    ASSERT_TRUE(write_layers(path, src, opt));
    LayerSet got;
    ASSERT_TRUE(read_layers(got, path));
    ASSERT_EQ(got.layers.size(), src.layers.size());
    for (const Layer& l : got.layers) EXPECT_EQ(l.image.bounds(), src.find(l.name)->image.bounds());
  }
}

TEST(ExrIo, TiledAndUintChannelsAreRead) {
  // A tiled file with an odd size, an offset data window, a float layer and a
  // uint id channel (ids convert by value, not normalised).
  const std::string dir = fresh_out_dir("tiled");
  const std::string path = dir + "/tiled.exr";
  const int w = 37, h = 29, nch = 3;
  {
    OIIO::ImageSpec spec(w, h, nch, OIIO::TypeFloat);
    spec.x = 5;
    spec.y = 7;
    spec.full_x = 0;
    spec.full_y = 0;
    spec.full_width = 50;
    spec.full_height = 40;
    spec.tile_width = 16;
    spec.tile_height = 16;
    spec.channelnames = {"P.X", "P.Y", "id"};
    spec.channelformats = {OIIO::TypeFloat, OIIO::TypeFloat, OIIO::TypeUInt};
    spec.attribute("compression", "zip");
    std::vector<unsigned char> px(size_t(w) * h * 12);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        unsigned char* p = &px[(size_t(y) * w + x) * 12];
        const float fx = float(x) + 0.25f, fy = -float(y);
        const uint32_t id = uint32_t(100000 + y * 1000 + x);
        std::memcpy(p, &fx, 4);
        std::memcpy(p + 4, &fy, 4);
        std::memcpy(p + 8, &id, 4);
      }
    auto out = OIIO::ImageOutput::create(path);
    ASSERT_TRUE(out);
    ASSERT_TRUE(out->open(path, spec));
    ASSERT_TRUE(out->write_image(OIIO::TypeUnknown, px.data())) << out->geterror();
    ASSERT_TRUE(out->close());
  }
  LayerSet got;
  Status rs = read_layers(got, path);
  ASSERT_TRUE(rs) << rs.message();
  ASSERT_EQ(got.layers.size(), 2u);
  const Layer* p = got.find("P");
  const Layer* id = got.find("id");
  ASSERT_TRUE(p && id);
  EXPECT_EQ(p->storage, StorageType::Float);
  EXPECT_EQ(id->storage, StorageType::Float);
  // dy0 + dy1 = 0 + 39: file rows 7..35 -> canonical 32..4.
  EXPECT_EQ(p->image.bounds(), Roi(5, 4, 42, 33));
  int bad = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int cx = 5 + x, cy = 39 - (7 + y);
      bad += p->image.pixel(cx, cy)[0] != float(x) + 0.25f;
      bad += p->image.pixel(cx, cy)[1] != -float(y);
      bad += id->image.pixel(cx, cy)[0] != float(100000 + y * 1000 + x);
    }
  EXPECT_EQ(bad, 0);
}

TEST(ExrIo, NonExrRoundTripAndLayerCount) {
  const std::string dir = fresh_out_dir("preview");
  LayerSet f;
  f.display_window = Roi(0, 0, 16, 8);
  Layer l = make_layer("rgba", {"R", "G", "B", "A"}, Roi(0, 0, 16, 8), StorageType::Half, 9);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 16; ++x)
      for (int c = 0; c < 4; ++c) l.image.pixel(x, y)[c] = float((x * 16 + y * 3 + c * 50) % 256) / 255.0f;
  f.put(l);
  f.metadata.attribute("oiio:UnassociatedAlpha", 1);  // values are straight: write as they are
  for (int bits : {8, 16}) {
    SCOPED_TRACE(bits);
    for (const char* ext : {".png", ".tif"}) {
      const std::string path = dir + "/preview" + std::to_string(bits) + ext;
      WriteOptions opt;
      opt.bits = bits;
      Status ws = write_layers(path, f, opt);
      ASSERT_TRUE(ws) << ws.message();
      LayerSet got;
      Status rs = read_layers(got, path);
      ASSERT_TRUE(rs) << rs.message();
      ASSERT_EQ(got.layers.size(), 1u);
      EXPECT_EQ(got.layers[0].name, "rgba");
      EXPECT_EQ(got.layers[0].storage, bits == 8 ? StorageType::Half : StorageType::Float);
      // k/255 survives 8 bits exactly; 16 bits to within a 16-bit step.
      const Layer& g = got.layers[0];
      ASSERT_EQ(g.image.bounds(), f.layers[0].image.bounds());
      float worst = 0;
      for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 16; ++x)
          for (int c = 0; c < 4; ++c)
            worst = std::max(worst, std::abs(g.image.pixel(x, y)[c] - f.layers[0].image.pixel(x, y)[c]));
      EXPECT_LE(worst, bits == 8 ? 0.0f : 1.0f / 65535.0f) << ext;
    }
  }
  {  // JPEG: written, 8 bits only
    WriteOptions opt;
    Layer rgb = make_layer("rgba", {"R", "G", "B"}, Roi(0, 0, 16, 8), StorageType::Half, 3);
    LayerSet j;
    j.display_window = Roi(0, 0, 16, 8);
    j.put(rgb);
    EXPECT_TRUE(write_layers(dir + "/p.jpg", j, opt));
    opt.bits = 16;
    Status s = write_layers(dir + "/p16.jpg", j, opt);
    EXPECT_EQ(s.code(), StatusCode::BadParam);
    EXPECT_NE(s.message().find("p16.jpg"), std::string::npos) << s.message();
  }
  f.put(make_layer("shadow", {"A"}, Roi(0, 0, 16, 8), StorageType::Half, 2));
  Status s = write_layers(dir + "/two.png", f);
  EXPECT_FALSE(s);
  EXPECT_EQ(s.code(), StatusCode::BadParam);
  EXPECT_NE(s.message().find("two.png"), std::string::npos) << s.message();
  EXPECT_FALSE(fs::exists(dir + "/two.png"));
  expect_no_temp_files(dir);
}

TEST(ExrIo, WriteImageConvenience) {
  const std::string dir = fresh_out_dir("write_image");
  Image img(Roi(2, 3, 12, 9), 2);
  for (int y = 3; y < 9; ++y)
    for (int x = 2; x < 12; ++x) {
      img.pixel(x, y)[0] = test::test_value(1, x, y, 0);
      img.pixel(x, y)[1] = test::test_value(1, x, y, 1);
    }
  const std::string path = dir + "/diff.exr";
  Status ws = write_image(path, img.view(), {"diff.R", "diff.G"}, Roi(0, 0, 20, 10));
  ASSERT_TRUE(ws) << ws.message();
  LayerSet got;
  ASSERT_TRUE(read_layers(got, path));
  ASSERT_EQ(got.layers.size(), 1u);
  EXPECT_EQ(got.display_window, Roi(0, 0, 20, 10));
  Layer want{"diff", {"R", "G"}, image_copy(img.view()), StorageType::Float, {}};
  EXPECT_EQ(compare_layer(want, got.layers[0]), 0);

  // A view of someone else's buffer with padded rows, written as a PNG
  // holding exactly the display window.
  std::vector<float> buf(64 * 5, 0.5f);
  ConstImageView view(buf.data(), Roi(0, 0, 4, 5), 3, 64 * sizeof(float));
  ASSERT_TRUE(write_image(dir + "/view.png", view, {"R", "G", "B"}, Roi(0, 0, 6, 5)));
  LayerSet png;
  ASSERT_TRUE(read_layers(png, dir + "/view.png"));
  ASSERT_EQ(png.layers[0].image.bounds(), Roi(0, 0, 6, 5));
  EXPECT_EQ(png.layers[0].image.pixel(3, 4)[2], 128.0f / 255.0f);
  EXPECT_EQ(png.layers[0].image.pixel(5, 4)[2], 0.0f);

  Status bad = write_image(dir + "/bad.exr", img.view(), {"R"}, Roi());
  EXPECT_EQ(bad.code(), StatusCode::BadParam);
  EXPECT_NE(bad.message().find("bad.exr"), std::string::npos);
  expect_no_temp_files(dir);
}

TEST(ExrIo, MissingFileIsNamed) {
  const std::string path = std::string(CELFX_TEST_OUT) + "/core_io/does/not/exist.exr";
  LayerSet got;
  got.put(make_layer("keep", {"A"}, Roi(0, 0, 1, 1), StorageType::Half, 1));
  Status s = read_layers(got, path);
  EXPECT_FALSE(s);
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
  EXPECT_NE(got.find("keep"), nullptr);  // destination untouched on failure
}

TEST(ExrIo, GarbageFileIsAnErrorNotACrash) {
  const std::string dir = fresh_out_dir("garbage");
  const std::string path = dir + "/garbage.exr";
  std::ofstream(path) << "this is not an image file at all";
  LayerSet got;
  Status s = read_layers(got, path);
  EXPECT_EQ(s.code(), StatusCode::BadInput);
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
}

TEST(ExrIo, WriteIntoMissingDirectoryFailsAndLeavesNothing) {
  const std::string dir = fresh_out_dir("missing_dir");
  const std::string path = dir + "/no/such/dir/frame.exr";
  Status s = write_layers(path, synthetic_frame());
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
  EXPECT_TRUE(dir_entries(dir).empty());
  Status si = write_image(dir + "/nope/x.png", synthetic_frame().layers[0].image.view(), {"R", "G", "B", "A"}, Roi());
  EXPECT_FALSE(si);
  EXPECT_TRUE(dir_entries(dir).empty());
}

TEST(ExrIo, WriteIntoUnwritableDirectoryFailsAndLeavesNothing) {
  if (::geteuid() == 0) {
    // Root writes into read-only directories; /proc refuses new files to all.
    const std::string path = "/proc/self/celfx_io_test.exr";
    Status s = write_layers(path, synthetic_frame());
    EXPECT_FALSE(s);
    EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
    EXPECT_FALSE(fs::exists(path));
    return;
  }
  const std::string dir = fresh_out_dir("read_only");
  fs::permissions(dir, fs::perms::owner_read | fs::perms::owner_exec);
  const std::string path = dir + "/frame.exr";
  Status s = write_layers(path, synthetic_frame());
  fs::permissions(dir, fs::perms::owner_all);
  EXPECT_FALSE(s);
  EXPECT_NE(s.message().find(path), std::string::npos) << s.message();
  EXPECT_TRUE(dir_entries(dir).empty());
}

TEST(ExrIo, FailedWriteKeepsThePreviousFile) {
  const std::string dir = fresh_out_dir("keep_previous");
  const std::string path = dir + "/frame.exr";
  ASSERT_TRUE(write_layers(path, synthetic_frame()));
  const auto size_before = fs::file_size(path);
  LayerSet broken = synthetic_frame();
  broken.layers[1].channels.pop_back();  // 3 names for 4 channels
  Status s = write_layers(path, broken);
  EXPECT_EQ(s.code(), StatusCode::BadParam);
  EXPECT_NE(s.message().find("shadow"), std::string::npos) << s.message();
  EXPECT_EQ(fs::file_size(path), size_before);
  WriteOptions opt;
  opt.compression = "lzw";
  s = write_layers(path, synthetic_frame(), opt);
  EXPECT_EQ(s.code(), StatusCode::BadParam);
  EXPECT_NE(s.message().find("lzw"), std::string::npos) << s.message();
  EXPECT_EQ(dir_entries(dir), std::vector<std::string>{"frame.exr"});
}

TEST(ExrIo, DuplicateChannelNamesAreRejected) {
  const std::string dir = fresh_out_dir("dup");
  LayerSet f;
  f.display_window = Roi(0, 0, 4, 4);
  f.put(make_layer("depth", {"Z"}, Roi(0, 0, 4, 4), StorageType::Float, 1));
  f.layers.push_back(make_layer("depth", {"Z"}, Roi(0, 0, 4, 4), StorageType::Float, 2));
  Status s = write_layers(dir + "/dup.exr", f);
  EXPECT_EQ(s.code(), StatusCode::BadParam);
  EXPECT_NE(s.message().find("\"Z\""), std::string::npos) << s.message();
  WriteOptions mp;
  mp.multipart = true;
  s = write_layers(dir + "/dup.exr", f, mp);
  EXPECT_EQ(s.code(), StatusCode::BadParam);
  EXPECT_TRUE(dir_entries(dir).empty());
  LayerSet none;
  EXPECT_EQ(write_layers(dir + "/none.exr", none).code(), StatusCode::BadParam);
}

}  // namespace
}  // namespace celfx
