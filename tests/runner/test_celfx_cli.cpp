// SPDX-License-Identifier: Apache-2.0
// celfx run as a user runs it: real files, real bundles, exit codes and
// messages. Every bad input must give a clear message naming the culprit, a
// non-zero exit and no output file.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <ostream>
#include <thread>
#include <sys/wait.h>

#include <OpenImageIO/imagebuf.h>

#include "core/io/exr_io.h"
#include "core/io/sequence.h"
#include "tests/harness/celfx_cli.h"
#include "tests/harness/image_compare.h"

namespace fs = std::filesystem;
using namespace celfx;

using celfx::test::CliRun;
using celfx::test::contains;

namespace {

const std::string kData = CELFX_TEST_DATA;
const std::string kOut = std::string(CELFX_TEST_OUT) + "/runner";

// celfx itself (tests/harness/celfx_cli.h), with this file's output folder made first.
CliRun run_celfx(const std::string& args, const std::string& env = "") {
  fs::create_directories(kOut);
  return celfx::test::run_celfx(args, env);
}

std::string out(const std::string& name) {
  const std::string p = kOut + "/" + name;
  fs::remove(p);
  return p;
}


LayerSet read(const std::string& path) {
  LayerSet s;
  Status st = read_layers(s, path);
  EXPECT_TRUE(st.is_ok()) << st.message();
  return s;
}

// A w x h float RGBA layer set (display window = data window unless
// `display` says otherwise), every pixel 0.5.
LayerSet rgba_set(int w, int h, Roi display = {}) {
  LayerSet s;
  s.display_window = display.empty() ? Roi(0, 0, w, h) : display;
  Layer l;
  l.name = "rgba";
  l.channels = {"R", "G", "B", "A"};
  l.storage = StorageType::Float;
  l.image = Image(Roi(0, 0, w, h), 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) l.image.pixel(x, y)[c] = 0.5f;
  s.layers.push_back(std::move(l));
  return s;
}

// A small RGBA EXR whose centre pixel can be poisoned in one channel; its
// display window is its data window unless `display` says otherwise.
std::string write_rgba(const std::string& name, int w, int h, float poison = 0.0f, int poison_channel = 1,
                       Roi display = {}) {
  LayerSet s = rgba_set(w, h, display);
  if (poison != 0.0f) s.layers[0].image.pixel(w / 2, h / 2)[poison_channel] = poison;
  const std::string path = kOut + "/" + name;
  EXPECT_TRUE(write_layers(path, s).is_ok());
  return path;
}

}  // namespace

TEST(CelfxCli, ListShowsBundlesIdentifierFirst) {
  CliRun r = run_celfx("list");
  ASSERT_EQ(r.code, 0) << r.output;
  // One line per plugin, identifier first, every node of the suite listed.
  for (const char* id : {"org.celfx.AutoShade", "org.celfx.Blur", "org.celfx.HairInbetween", "org.celfx.ShadowCaster"})
    EXPECT_TRUE(contains(r.output, std::string("\n") + id + "  ") || r.output.rfind(std::string(id) + "  ", 0) == 0)
        << id << " is not at the start of a line of:\n" << r.output;
}

TEST(CelfxCli, InfoDescribesClipsParamsLayers) {
  CliRun r = run_celfx("info org.celfx.Blur");
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* s : {"Source", "size", "Double2D", "channels", "Alpha only", "blur (R,G,B,A)", "range [0, 2000]"})
    EXPECT_TRUE(contains(r.output, s)) << s << "\n" << r.output;
  EXPECT_FALSE(contains(r.output, "celfxOutputLayers")) << "hidden parameters stay hidden";
  EXPECT_NE(run_celfx("info org.celfx.Nope").code, 0);
}

TEST(CelfxCli, PassthroughKeepsEveryLayer) {
  const std::string in = kData + "/exr/Beachball_singlepart.0001.exr", o = out("passthrough.exr");
  CliRun r = run_celfx("'" + in + "' -o '" + o + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  test::CompareResult cmp;
  test::CompareThresholds exact;
  exact.fail = 0;
  ASSERT_TRUE(test::compare_layer_sets(cmp, read(o), read(in), exact).is_ok());
  EXPECT_TRUE(cmp.pass) << cmp.report();
  EXPECT_GE(cmp.channels.size(), 20u);
}

// A clip attached from a file of another size keeps its own region of
// definition, as in any OFX host: canonical coordinates start at each
// image's bottom-left, so the node reads the clip's pixels where they are
// and the output holds them there (read back, both files are in those
// coordinates). A size mismatch was refused once ("differs from the
// input's"); a reference or a ramp is usually another size.
TEST(CelfxCli, AClipOfAnotherSizeIsUsedWhereItsPixelsAre) {
  const int w = 37, h = 23;  // not the input's 400x328, odd both ways
  LayerSet clip = rgba_set(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      float* p = clip.layers[0].image.pixel(x, y);
      p[0] = float(x) / w, p[1] = float(y) / h, p[2] = 0.25f, p[3] = 1.0f;
    }
  const std::string in = kOut + "/small_clip.exr", o = out("small_clip_blur.exr");
  fs::create_directories(kOut);
  ASSERT_TRUE(write_layers(in, clip).is_ok());
  CliRun r = run_celfx("'" + kData + "/silhouettes/horse.png' --fx org.celfx.Blur size=0,0 --clip 'Source=" + in +
                       "' -o '" + o + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  LayerSet s = read(o);
  EXPECT_EQ(s.display_window, Roi(0, 0, 400, 328));  // the input's frame
  const Layer* blur = s.find("blur");
  ASSERT_NE(blur, nullptr);
  ASSERT_TRUE(blur->image.bounds().contains(Roi(0, 0, w, h))) << blur->image.bounds();
  float worst = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c)
        worst = std::max(worst, std::abs(blur->image.pixel(x, y)[c] - clip.layers[0].image.pixel(x, y)[c]));
  EXPECT_LT(worst, 1e-3f) << "size 0 passes the clip through, stored as half";
  // Nothing outside the clip's pixels.
  const Roi b = blur->image.bounds();
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) {
      if (!Roi(0, 0, w, h).contains(x, y)) {
        ASSERT_EQ(blur->image.pixel(x, y)[3], 0.0f) << x << "," << y;
      }
    }
}

TEST(CelfxCli, NodeAddsItsLayerBesideTheInput) {
  const std::string o = out("blur_chain.exr");
  CliRun r = run_celfx("'" + kData + "/silhouettes/horse.png' --fx org.celfx.Blur size=3,3 -o '" + o + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  LayerSet s = read(o);
  ASSERT_NE(s.find("rgba"), nullptr);
  ASSERT_NE(s.find("blur"), nullptr);
  EXPECT_EQ(s.display_window, Roi(0, 0, 400, 328));
  // The blurred layer grows by the blur's support.
  EXPECT_TRUE(s.find("blur")->image.bounds().contains(Roi(-5, -5, 405, 333)));
}

size_t count(const std::string& hay, const std::string& needle) {
  size_t n = 0;
  for (size_t at = hay.find(needle); at != std::string::npos; at = hay.find(needle, at + 1)) ++n;
  return n;
}

// The adapter logs every render action it runs ("<node>: render <layers>"),
// which -v prints: ShadowCaster's three layers come from one action per
// frame, and without the multi-plane suite from one per layer, with the same
// pixels.
TEST(CelfxCli, EveryNodeRendersOncePerFrame) {
  const std::string a = out("once.#.exr"), b = out("per_layer.#.exr");
  const std::string cmd = "-v '" + kData + "/characters/tux_small/walk-@.png' --frames 0-1 --fx org.celfx.ShadowCaster -o ";
  CliRun planes = run_celfx(cmd + "'" + a + "'");
  ASSERT_EQ(planes.code, 0) << planes.output;
  EXPECT_EQ(count(planes.output, "ShadowCaster: render "), 2u) << planes.output;
  EXPECT_EQ(count(planes.output, "ShadowCaster: render shadow,character,comp (planes)"), 2u) << planes.output;
  CliRun fallback = run_celfx(cmd + "'" + b + "'", "CELFX_HOST_NO_MULTIPLANE=1");
  ASSERT_EQ(fallback.code, 0) << fallback.output;
  EXPECT_EQ(count(fallback.output, "ShadowCaster: render "), 6u) << fallback.output;
  for (const char* f : {"0", "1"}) {
    test::CompareResult cmp;
    test::CompareThresholds exact;
    exact.fail = 0;
    ASSERT_TRUE(test::compare_layer_sets(cmp, read(kOut + "/once." + f + ".exr"), read(kOut + "/per_layer." + f + ".exr"),
                                         exact)
                    .is_ok());
    EXPECT_TRUE(cmp.pass) << cmp.report();
    EXPECT_GE(cmp.channels.size(), 16u);
  }
}

// Node outputs are stored as their nodes declare (half for ShadowCaster's
// colour and mattes); -d overrides every layer, --node-type node outputs.
TEST(CelfxCli, LayersAreStoredAsTheirNodesDeclare) {
  const std::string in = "'" + kData + "/characters/tux_small/walk-0.png' --fx org.celfx.ShadowCaster -o ";
  const std::string a = out("declared.exr"), b = out("all_float.exr"), c = out("nodes_float.exr");
  ASSERT_EQ(run_celfx(in + "'" + a + "'").code, 0);
  ASSERT_EQ(run_celfx(in + "'" + b + "' -d float").code, 0);
  ASSERT_EQ(run_celfx(in + "'" + c + "' --node-type float").code, 0);
  const LayerSet declared = read(a), all_float = read(b), nodes_float = read(c);
  for (const char* l : {"shadow", "character", "comp"}) {
    ASSERT_NE(declared.find(l), nullptr) << l;
    EXPECT_EQ(declared.find(l)->storage, StorageType::Half) << l;
    EXPECT_EQ(all_float.find(l)->storage, StorageType::Float) << l;
    EXPECT_EQ(nodes_float.find(l)->storage, StorageType::Float) << l;
  }
  EXPECT_EQ(all_float.find("rgba")->storage, StorageType::Float);
  EXPECT_EQ(nodes_float.find("rgba")->storage, declared.find("rgba")->storage);  // inputs keep theirs
}

// A proxy render writes the input's layers too, resampled to the scale,
// beside the node's, as a full render does; --no-proxy-layers only the node's.
TEST(CelfxCli, ProxyKeepsTheInputLayersResampled) {
  const std::string o = out("proxy_layers.exr");
  CliRun r = run_celfx("'" + kData + "/silhouettes/horse.png' --fx org.celfx.Blur size=3,3 --scale 0.5 -o '" + o + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  LayerSet s = read(o);
  ASSERT_NE(s.find("rgba"), nullptr);
  ASSERT_NE(s.find("blur"), nullptr);
  EXPECT_EQ(s.display_window, Roi(0, 0, 200, 164));
  EXPECT_TRUE(s.find("rgba")->image.bounds().contains(Roi(0, 0, 200, 164)));  // one part: the union of the layers
  EXPECT_GT(s.find("rgba")->image.cview().pixel(100, 82)[3], 0.0f);
  CliRun plain =
      run_celfx("'" + kData + "/silhouettes/horse.png' --fx org.celfx.Blur --scale 0.5 --no-proxy-layers -o '" + o + "'");
  ASSERT_EQ(plain.code, 0) << plain.output;
  EXPECT_EQ(read(o).find("rgba"), nullptr);
}

// ShadowCaster's camera frames the project (the input's display window): a
// character cropped to its bounding box casts the same shadow.
TEST(CelfxCli, ACroppedCharacterDoesNotMoveTheCamera) {
  const std::string full = out("char_full.exr"), crop = out("char_crop.exr");
  ASSERT_EQ(run_celfx("'" + kData + "/characters/tux_small/walk-0.png' -o '" + full + "'").code, 0);
  LayerSet s = read(full);
  Layer* rgba = s.find("rgba");
  ASSERT_NE(rgba, nullptr);
  const Roi box(50, 0, 120, 80);  // holds every opaque pixel of the walk frame
  ASSERT_TRUE(rgba->image.bounds().contains(box));
  Image cropped(box, 4);
  for (int y = box.y1; y < box.y2; ++y)
    for (int x = box.x1; x < box.x2; ++x)
      for (int c = 0; c < 4; ++c) cropped.pixel(x, y)[c] = rgba->image.pixel(x, y)[c];
  int outside = 0;  // the crop drops nothing opaque
  const Roi b = rgba->image.bounds();
  for (int y = b.y1; y < b.y2; ++y)
    for (int x = b.x1; x < b.x2; ++x) outside += !box.contains(Roi(x, y, x + 1, y + 1)) && rgba->image.pixel(x, y)[3] > 0;
  ASSERT_EQ(outside, 0);
  rgba->image = std::move(cropped);
  ASSERT_TRUE(write_layers(crop, s).is_ok());
  const std::string a = out("cam_full.exr"), c = out("cam_crop.exr");
  ASSERT_EQ(run_celfx("'" + full + "' --fx org.celfx.ShadowCaster --node-type float -o '" + a + "'").code, 0);
  ASSERT_EQ(run_celfx("'" + crop + "' --fx org.celfx.ShadowCaster --node-type float -o '" + c + "'").code, 0);
  const LayerSet la = read(a), lc = read(c);
  const Layer* sa = la.find("shadow");
  const Layer* sc = lc.find("shadow");
  ASSERT_TRUE(sa && sc);
  const Roi common = roi_intersection(sa->image.bounds(), sc->image.bounds());
  ASSERT_FALSE(common.empty());
  int differ = 0, shadow = 0;
  for (int y = common.y1; y < common.y2; ++y)
    for (int x = common.x1; x < common.x2; ++x) {
      differ += std::fabs(sa->image.pixel(x, y)[3] - sc->image.pixel(x, y)[3]) > 1e-5f;
      shadow += sa->image.pixel(x, y)[3] > 0.1f;
    }
  EXPECT_GT(shadow, 20);
  EXPECT_EQ(differ, 0);
}

TEST(CelfxCli, NodeOutputsAreWrittenOverThePixelsTheyCover) {
  // ShadowCaster's region of definition bounds any shadow of any alpha in its
  // Source: far more than one small character's shadow. The layers written
  // are cropped to what the node drew, without losing a pixel, unless
  // --keep-data-window asks for the whole region.
  const std::string in = "'" + kData + "/characters/tux_small/walk-0.png' --fx org.celfx.ShadowCaster --node-type float -o ";
  const std::string tight = out("dw_tight.exr"), whole = out("dw_whole.exr");
  ASSERT_EQ(run_celfx(in + "'" + tight + "'").code, 0);
  ASSERT_EQ(run_celfx(in + "'" + whole + "' --keep-data-window").code, 0);
  const LayerSet t = read(tight), w = read(whole);
  for (const char* name : {"shadow", "character", "comp"}) {
    const Layer* lt = t.find(name);
    const Layer* lw = w.find(name);
    ASSERT_TRUE(lt && lw) << name;
    // The file holds one part: each layer reads back over the union window,
    // so compare the covered pixels of the whole-window run instead.
    const Roi covered = nonzero_bounds(lw->image.cview());
    ASSERT_FALSE(covered.empty()) << name;
    EXPECT_TRUE(t.data_window().contains(covered)) << name;
    EXPECT_LT(t.data_window().npixels(), w.data_window().npixels()) << name;
  }
  // The input layer (rgba) keeps its file's window, the PNG's whole frame.
  Roi expected = t.display_window;
  for (const char* name : {"shadow", "character", "comp"}) expected = roi_union(expected, nonzero_bounds(w.find(name)->image.cview()));
  EXPECT_EQ(t.data_window(), expected) << "the input's window and what every node layer covers";
  test::CompareResult cmp;
  test::CompareThresholds exact;
  exact.fail = 0;
  ASSERT_TRUE(test::compare_layer_sets(cmp, t, w, exact).is_ok());
  EXPECT_TRUE(cmp.pass) << cmp.report();
}

TEST(CelfxCli, ANodeLayerWithNothingInItKeepsOnePixelInsideTheFrame) {
  // A transparent character casts no shadow: every node layer is zero. Each
  // keeps one pixel (an EXR window cannot be empty) inside the frame, so the
  // file's window stays the input's instead of reaching a corner of the
  // region of definition.
  LayerSet s;
  s.display_window = Roi(0, 0, 64, 48);
  Layer l;
  l.name = "rgba";
  l.channels = {"R", "G", "B", "A"};
  l.image = Image(s.display_window, 4);
  s.layers.push_back(std::move(l));
  const std::string in = kOut + "/transparent.exr";
  ASSERT_TRUE(write_layers(in, s).is_ok());
  const std::string tight = out("empty_tight.exr"), whole = out("empty_whole.exr");
  ASSERT_EQ(run_celfx("'" + in + "' --fx org.celfx.ShadowCaster -o '" + tight + "'").code, 0);
  ASSERT_EQ(run_celfx("'" + in + "' --fx org.celfx.ShadowCaster --keep-data-window -o '" + whole + "'").code, 0);
  EXPECT_EQ(read(tight).data_window(), s.display_window);
  EXPECT_FALSE(s.display_window.contains(read(whole).data_window())) << "the region of definition reaches beyond the frame";
}

TEST(CelfxCli, SameOutputOnAnyThreadCount) {
  const std::string a = out("t1.exr"), b = out("t2.exr");
  const std::string in = "'" + kData + "/silhouettes/horse.png' --fx org.celfx.Blur size=7,5 -o ";
  ASSERT_EQ(run_celfx(in + "'" + a + "' --threads 1").code, 0);
  ASSERT_EQ(run_celfx(in + "'" + b + "' --threads 2").code, 0);
  test::CompareResult cmp;
  test::CompareThresholds exact;
  exact.fail = 0;
  ASSERT_TRUE(test::compare_layer_sets(cmp, read(a), read(b), exact).is_ok());
  EXPECT_TRUE(cmp.pass) << cmp.report();
}

// The same run twice gives byte-identical files: the writer never stamps
// the time of writing (OpenImageIO's automatic EXR capDate / DateTime), so
// renders can be compared, cached and deduplicated by their bytes. The
// input (a PNG) has no date of its own; the runs are over a second apart.
TEST(CelfxCli, TwoRunsWriteTheSameBytes) {
  const std::string a = out("bytes1.exr"), b = out("bytes2.exr");
  const std::string in = "'" + kData + "/silhouettes/horse.png' --fx org.celfx.Blur size=3,3 -o ";
  ASSERT_EQ(run_celfx(in + "'" + a + "'").code, 0);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));
  ASSERT_EQ(run_celfx(in + "'" + b + "'").code, 0);
  auto bytes = [](const std::string& p) {
    std::ifstream f(p, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  };
  const std::string ba = bytes(a), bb = bytes(b);
  ASSERT_FALSE(ba.empty());
  EXPECT_TRUE(ba == bb) << "the two files differ";
}

TEST(CelfxCli, ChainsAThirdPartyPlugin) {
  if (!fs::exists(CELFX_TEST_PLUGIN_DIR)) GTEST_SKIP() << "no test plugins built";
  const std::string o = out("chain_c.exr");
  CliRun r = run_celfx("--plugin-path '" + std::string(CELFX_TEST_PLUGIN_DIR) + "' '" + kData +
                "/silhouettes/horse.png' --fx org.celfx.test.CInvert --fx org.celfx.Blur size=2,2 -o '" + o + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  LayerSet s = read(o);
  EXPECT_NE(s.find("blur"), nullptr);
  // The third-party node really ran: its output (the frame's main layer, which
  // Blur then read) is the inverse of the input wherever the input is opaque.
  const std::string in = out("chain_in.exr");
  ASSERT_EQ(run_celfx("'" + kData + "/silhouettes/horse.png' -o '" + in + "'").code, 0);
  LayerSet src = read(in);
  const Layer *a = src.find("rgba"), *b = s.find("rgba");
  ASSERT_TRUE(a && b);
  const Roi& box = a->image.bounds();
  int64_t opaque = 0;
  double worst = 0;
  for (int y = box.y1; y < box.y2; ++y)
    for (int x = box.x1; x < box.x2; ++x) {
      if (a->image.view().sample(x, y, 3) < 1.0f) continue;
      ++opaque;
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, double(std::fabs(b->image.view().sample(x, y, c) -
                                                   (1.0f - a->image.view().sample(x, y, c)))));
    }
  EXPECT_GT(opaque, 1000);
  EXPECT_LT(worst, 1e-3) << "CInvert's output is not 1 - input";  // the layer is stored as half
}

// A third-party multi-planar plugin (plain C, tests/ofx/c_plugin/cplanes.c):
// every plane its GetClipComponents says Output produces becomes a layer of
// the frame, all from one render action per frame.
TEST(CelfxCli, AThirdPartyPluginsPlanesAreWrittenAsLayers) {
  if (!fs::exists(CELFX_TEST_PLUGIN_DIR)) GTEST_SKIP() << "no test plugins built";
  CliRun r = run_celfx("--plugin-path '" + std::string(CELFX_TEST_PLUGIN_DIR) + "' '" + kData +
                       "/characters/tux_small/walk-@.png' --frames 0-1 --fx org.celfx.test.CPlanes -o '" +
                       out("cplanes.#.exr") + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  for (int f : {0, 1}) {
    LayerSet s = read(kOut + "/cplanes." + std::to_string(f) + ".exr");
    const Layer *rgba = s.find("rgba"), *half = s.find("half"), *count = s.find("count"), *lines = s.find("lines");
    ASSERT_TRUE(rgba && half && count && lines) << "frame " << f;
    EXPECT_EQ(count->channels, (std::vector<std::string>{"X", "Y"}));
    EXPECT_EQ(lines->channels, (std::vector<std::string>{"Y"}));
    const Roi& b = rgba->image.bounds();
    ASSERT_EQ(half->image.bounds(), b);
    double worst = 0;
    for (int y = b.y1; y < b.y2; ++y)
      for (int x = b.x1; x < b.x2; ++x) {
        for (int c = 0; c < 4; ++c)
          worst = std::max(worst, double(std::fabs(half->image.view().sample(x, y, c) -
                                                     0.5f * rgba->image.view().sample(x, y, c))));
        // One render action per frame: the instance's count of renders.
        ASSERT_EQ(count->image.view().sample(x, y, 0), float(f + 1)) << "frame " << f << " at " << x << "," << y;
      }
    EXPECT_LT(worst, 1e-3) << "half is not 0.5 * the colour plane";  // stored as half
  }
}

TEST(CelfxCli, PreviewGoesThroughTheDisplayTransform) {
  // An 8-bit sRGB image of four flat grey quadrants (64, 128, 192, 230).
  const int levels[4] = {64, 128, 192, 230};
  const std::string src = out("prev_src.png");
  {
    OIIO::ImageBuf img(OIIO::ImageSpec(64, 64, 4, OIIO::TypeDesc::UINT8));
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        const float v = float(levels[(y / 32) * 2 + x / 32]) / 255.0f, px[4] = {v, v, v, 1.0f};
        img.setpixel(x, y, px, 4);
      }
    ASSERT_TRUE(img.write(src));
  }
  const std::string o = out("prev.exr"), png = out("prev.png");
  CliRun r = run_celfx("'" + src + "' --fx org.celfx.Blur size=1,1 -o '" + o + "' --preview '" + png + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  ASSERT_TRUE(fs::exists(png));
  EXPECT_TRUE(contains(r.output, png)) << "celfx says where it wrote";
  // The EXR holds scene-linear values (sRGB 128 is linear 0.2158) and the
  // preview shows the display transform of them: the source's own 8-bit
  // values again at each quadrant's centre, where a 1 px blur changes nothing.
  OIIO::ImageBuf prev(png);
  ASSERT_TRUE(prev.read(0, 0, true, OIIO::TypeDesc::UINT8));
  LayerSet lin = read(o);
  const Layer* blur = lin.find("blur");
  ASSERT_NE(blur, nullptr);
  for (int q = 0; q < 4; ++q) {
    const int x = (q % 2) * 32 + 16, y = (q / 2) * 32 + 16;  // image rows top-down
    float p[4];
    prev.getpixel(x, y, p, 4);
    EXPECT_NEAR(p[0] * 255.0f, float(levels[q]), 1.5f) << "quadrant " << q;
    const double s = levels[q] / 255.0;
    const double linear = s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
    EXPECT_NEAR(blur->image.view().sample(x, 63 - y, 0), linear, 2e-3) << "quadrant " << q;  // canonical y up
  }
}

// Without an EGL device (here: glvnd finds no vendor library) a node asked
// for its GPU path renders on the CPU and says so once per instance, not
// once per frame and layer, and gives the CPU path's pixels.
TEST(CelfxCli, GpuFallbackIsWarnedOncePerInstance) {
  const std::string walk = "'" + kData + "/characters/tux_small/walk-@.png' --frames 0-2 ";
  const std::string gpu = kOut + "/fallback_gpu.#.exr", cpu = kOut + "/fallback_cpu.#.exr";
  CliRun r = run_celfx(walk + "--gpu --fx org.celfx.ShadowCaster -o '" + gpu + "'",
                       "__EGL_VENDOR_LIBRARY_FILENAMES=/dev/null");
  ASSERT_EQ(r.code, 0) << r.output;
  size_t warnings = 0;
  for (size_t p = 0; (p = r.output.find("rendering the shadow on the CPU", p)) != std::string::npos; ++p) ++warnings;
  EXPECT_EQ(warnings, 1u) << r.output;
  ASSERT_EQ(run_celfx(walk + "--fx org.celfx.ShadowCaster -o '" + cpu + "'").code, 0);
  for (int f = 0; f <= 2; ++f) {
    celfx::test::CompareResult c;
    const std::string n = std::to_string(f) + ".exr";
    ASSERT_TRUE(celfx::test::compare_layer_sets(c, read(kOut + "/fallback_gpu." + n), read(kOut + "/fallback_cpu." + n), {}).is_ok());
    EXPECT_TRUE(c.pass) << c.report();
  }
}

// --- bad input: message, non-zero exit, no output

// Exit status 2: the command line (a parameter, a value, an option);
// 1: the inputs or the render. Every case's message must name each of
// `expect` (the file, frame, clip, layer or parameter at fault).
struct BadCase {
  std::string name, args;
  int code;
  std::vector<std::string> expect;
};
void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class CelfxBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(CelfxBadInput, FailsClearlyAndWritesNothing) {
  const BadCase& c = GetParam();
  const std::string stem = "bad_" + c.name;
  const std::string o = kOut + "/" + stem + ".#.exr";
  std::string args = c.args;
  for (auto [key, value] : {std::pair<std::string, std::string>{"{data}", kData}, {"{out}", kOut}})
    for (size_t p; (p = args.find(key)) != std::string::npos;) args.replace(p, key.size(), value);
  for (const auto& e : fs::directory_iterator(kOut))  // a previous run's leftovers
    if (e.path().filename().string().rfind(stem + ".", 0) == 0) fs::remove(e.path());
  CliRun r = run_celfx(args + " -o '" + o + "'");
  EXPECT_EQ(r.signal, 0) << "celfx died of a signal:\n" << r.output;
  EXPECT_EQ(r.code, c.code) << r.output;
  for (const std::string& e : c.expect)
    EXPECT_TRUE(contains(r.output, e)) << "expected '" << e << "' in:\n" << r.output;
  EXPECT_TRUE(contains(r.output, "celfx: error:")) << r.output;
  for (const auto& e : fs::directory_iterator(kOut)) {
    const std::string f = e.path().filename().string();
    EXPECT_NE(f.rfind(stem + ".", 0), 0u) << "no output on failure: " << f;
    // Only this case's temporaries: CTest runs other cases (whose set-up
    // writes shared inputs through temporaries) at the same time.
    EXPECT_FALSE(f.find(stem) != std::string::npos && f.find(".celfx-tmp") != std::string::npos)
        << "temporary file left behind: " << f;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CelfxBadInput,
    ::testing::Values(
        BadCase{"missing_file", "'{data}/nope.exr'", 1, {"nope.exr", "no such file"}},
        BadCase{"missing_sequence", "'{data}/nope.####.exr'", 1, {"nope.####.exr"}},
        BadCase{"truncated", "'{out}/truncated.exr' --fx org.celfx.Blur", 1, {"truncated.exr"}},
        BadCase{"nan_pixel", "'{out}/nan.exr' --fx org.celfx.Blur", 1, {"nan.exr", "NaN", "channel \"G\""}},
        BadCase{"inf_pixel", "'{out}/inf.exr'", 1, {"inf.exr", "Inf"}},
        BadCase{"nan_at_a_frame", "'{out}/nanseq.#.exr' --frames 2-3 --fx org.celfx.Blur", 1, {"frame 2", "nanseq.2.exr", "NaN"}},
        BadCase{"unknown_param", "'{data}/silhouettes/horse.png' --fx org.celfx.Blur sigma=3", 2, {"unknown parameter 'sigma'"}},
        BadCase{"out_of_range", "'{data}/silhouettes/horse.png' --fx org.celfx.Blur size=5000,1", 2, {"'size'", "outside its range"}},
        BadCase{"wrong_dimension", "'{data}/silhouettes/horse.png' --fx org.celfx.Blur size=3", 2, {"'size'", "takes 2 numbers"}},
        BadCase{"bad_choice", "'{data}/silhouettes/horse.png' --fx org.celfx.Blur channels=Blue", 2, {"'channels'", "not one of its options"}},
        BadCase{"nan_value", "'{data}/silhouettes/horse.png' --fx org.celfx.Blur size=nan,1", 2, {"'size'", "not a finite number"}},
        BadCase{"unknown_plugin", "'{data}/silhouettes/horse.png' --fx org.celfx.Nope", 2, {"unknown plugin 'org.celfx.Nope'"}},
        BadCase{"missing_layer", "'{data}/silhouettes/horse.png' --fx org.celfx.Blur --clip 'Source={data}/silhouettes/horse_binary_fg255.png:shadow'", 1, {"clip Source", "no layer 'shadow'"}},
        BadCase{"mismatched_sequence", "'{out}/mixed.#.exr' --frames 2 --fx org.celfx.Blur", 1, {"mixed.2.exr", "differs from the first frame's"}},
        BadCase{"shadow_clip_missing_file", "'{data}/characters/tux_small/walk-0.png' --fx org.celfx.ShadowCaster --clip 'Background={out}/nope_plate.exr'", 1, {"clip Background", "nope_plate.exr", "no such file"}},
        BadCase{"shadow_clip_corrupt_file", "'{data}/characters/tux_small/walk-0.png' --fx org.celfx.ShadowCaster --clip 'Objects={out}/truncated.exr'", 1, {"clip Objects", "truncated.exr"}},
        BadCase{"shadow_nan_alpha", "'{out}/nan_alpha.exr' --fx org.celfx.ShadowCaster", 1, {"nan_alpha.exr", "NaN", "channel \"A\""}},
        BadCase{"shadow_bad_elevation", "'{data}/characters/tux_small/walk-0.png' --fx org.celfx.ShadowCaster lightElevation=120", 2, {"'lightElevation'", "outside its range"}},
        BadCase{"deep_file", "'{data}/exr/v2_LowResLeftView_Trunks.exr'", 1, {"v2_LowResLeftView_Trunks.exr"}},
        // AutoShade (moved from its own tests, which took any non-zero status)
        BadCase{"autoshade_no_lines", "'{data}/lineart/synthetic/blob_flats.png' --fx org.celfx.AutoShade", 1, {"Lines clip"}},
        BadCase{"autoshade_nan_ramp", "'{data}/lineart/synthetic/sphere_flats.png' --fx org.celfx.AutoShade --clip 'Normals={data}/lineart/synthetic/sphere_normals.exr' --clip 'Ramp={out}/ramp_nan.exr'", 1, {"ramp_nan.exr", "NaN"}},
        BadCase{"autoshade_nan_normals", "'{data}/lineart/synthetic/sphere_flats.png' --fx org.celfx.AutoShade --clip 'Normals={out}/normals_nan.exr'", 1, {"normals_nan.exr", "NaN"}},
        BadCase{"autoshade_zero_light", "'{data}/lineart/synthetic/sphere_flats.png' --fx org.celfx.AutoShade lightDirection=0,0,0 --clip 'Normals={data}/lineart/synthetic/sphere_normals.exr'", 1, {"light 1: direction"}},
        // HairInbetween (the same: moved here from its node tests)
        BadCase{"hair_anchor_track_missing", "'{data}/hair/keys.####.exr' --frames 1-3 --fx org.celfx.HairInbetween 'anchorTrack={out}/no_track.txt'", 1, {"anchorTrack: cannot read", "no_track.txt"}},
        BadCase{"hair_collider_missing_file", "'{data}/hair/keys.####.exr' --frames 1-3 --fx org.celfx.HairInbetween keyFrames=1 --clip 'Collider={out}/no_collider.exr'", 1, {"clip Collider", "no_collider.exr", "no such file"}},
        BadCase{"hair_extra_lock", "'{data}/hair/bad/extra.####.exr' --frames 1-5 --fx org.celfx.HairInbetween", 1, {"lock 3", "key frame"}},
        BadCase{"hair_malformed_svg", "'{data}/hair/plate.exr' --frames 1-5 --fx org.celfx.HairInbetween 'keySVG=1:{data}/hair/svg/a.svg;5:{data}/hair/svg/malformed.svg'", 1, {"keySVG: key frame 5", "malformed.svg", "malformed SVG"}},
        BadCase{"hair_layer_missing", "'{data}/hair/layered/missing.####.exr' --frames 1-13 --fx org.celfx.HairInbetween", 1, {"key frame 13 has no lock 'fringe.left'"}},
        BadCase{"hair_contour_no_folder", "'{data}/hair/keys.####.exr' --frames 1-13 --fx org.celfx.HairInbetween 'contourExport={out}/no/such/c.####'", 1, {"contourExport: cannot write", "no/such/c.0001.svg"}},
        BadCase{"hair_contour_no_token", "'{data}/hair/keys.####.exr' --frames 1-13 --fx org.celfx.HairInbetween 'contourExport={out}/c'", 1, {"contourExport", "needs one frame token"}},
        BadCase{"clone_short_reference", "'{data}/hair/keys.####.exr' --frames 1-12 --fx org.celfx.HairInbetween 'mode=Clone motion' --clip 'Reference={out}/hair_short_ref/ref.####.exr'", 1, {"Reference: 2 frames"}},
        BadCase{"clone_control_points", "'{data}/hair/keys.####.exr' --frames 1-12 --fx org.celfx.HairInbetween 'mode=Clone motion' controlPoints=12 --clip 'Reference={data}/hair/reference/ref.####.exr'", 1, {"controlPoints: reference lock 1"}},
        BadCase{"clone_no_torque_file", "'{data}/hair/keys.####.exr' --frames 1-12 --fx org.celfx.HairInbetween 'mode=Clone motion' 'loadTorques={out}/no_torques.json'", 1, {"loadTorques", "no_torques.json"}}),
    [](const ::testing::TestParamInfo<BadCase>& i) { return i.param.name; });

TEST(CelfxCli, MissingFrameOfASequenceIsAbsentAndNamed) {
  // Key-drawing sequences have gaps: a node sees the frame as absent (here
  // Blur's region of definition is then empty, so its output is black) and
  // the user is told which file was missing.
  write_rgba("gap.1.exr", 8, 8);
  write_rgba("gap.3.exr", 8, 8);
  const std::string o = kOut + "/gap_out.#.exr";
  CliRun r = run_celfx("'" + kOut + "/gap.#.exr' --frames 1-3 --fx org.celfx.Blur size=0.5,0.5 -o '" + o + "'");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(contains(r.output, "warning: frame 2: no input file " + kOut + "/gap.2.exr")) << r.output;
  LayerSet two = read(kOut + "/gap_out.2.exr"), one = read(kOut + "/gap_out.1.exr");
  ASSERT_NE(two.find("blur"), nullptr);
  EXPECT_EQ(two.find("rgba"), nullptr) << "no input layers at a missing frame";
  EXPECT_EQ(two.find("blur")->image.view().sample(4, 4, 3), 0.0f);
  EXPECT_GT(one.find("blur")->image.view().sample(4, 4, 3), 0.4f);
}

class CelfxBadInputFiles : public ::testing::Environment {
 public:
  void SetUp() override {
    fs::create_directories(kOut);
    // A truncated EXR: the first half of a real file.
    const std::string src = kData + "/exr/DisplayWindow_t01.exr";
    std::ifstream in(src, std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::ofstream(kOut + "/truncated.exr", std::ios::binary).write(bytes.data(), std::streamsize(bytes.size() / 2));
    write_rgba("nan.exr", 16, 16, NAN);
    write_rgba("nan_alpha.exr", 16, 16, NAN, 3);
    write_rgba("nanseq.1.exr", 16, 16);
    write_rgba("nanseq.2.exr", 16, 16, NAN);
    write_rgba("nanseq.3.exr", 16, 16);
    write_rgba("inf.exr", 16, 16, INFINITY);
    write_rgba("mixed.1.exr", 16, 16);
    write_rgba("mixed.2.exr", 20, 16);
    // AutoShade: a ramp and normals with one NaN.
    write_rgba("ramp_nan.exr", 4, 2, NAN, 1, Roi(0, 0, 96, 96));
    write_rgba("normals_nan.exr", 96, 96, NAN);
    // HairInbetween: a Reference of 2 frames.
    fs::create_directories(kOut + "/hair_short_ref");
    for (const char* f : {"ref.0001.exr", "ref.0002.exr"})
      fs::copy_file(kData + "/hair/reference/" + f, kOut + "/hair_short_ref/" + f, fs::copy_options::overwrite_existing);
  }
};
const auto* const kBadFiles = ::testing::AddGlobalTestEnvironment(new CelfxBadInputFiles);

// --- determinism: every node, through celfx, gives the same bits on 1, 2
// and 8 threads and with its frames rendered in reversed order (a node that
// keeps state between frames, or splits work by thread count, differs).
struct DeterminismCase {
  std::string name, input, frames, reversed, fx;
};
void PrintTo(const DeterminismCase& c, std::ostream* os) { *os << c.name; }

class CelfxDeterminism : public ::testing::TestWithParam<DeterminismCase> {};

TEST_P(CelfxDeterminism, SameBitsOnAnyThreadCountAndFrameOrder) {
  const DeterminismCase& c = GetParam();
  std::vector<int> frames;
  ASSERT_TRUE(parse_frame_range(frames, c.frames).is_ok());
  const std::string dir = kOut + "/determinism_" + c.name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  auto render = [&](const std::string& run, const std::string& order, int threads) {
    const CliRun r = run_celfx("'" + kData + "/" + c.input + "' --frames " + order + " --threads " +
                               std::to_string(threads) + " " + c.fx + " -o '" + dir + "/" + run + ".#.exr'");
    EXPECT_EQ(r.code, 0) << run << ":\n" << r.output;
  };
  render("t1", c.frames, 1);
  render("t2", c.frames, 2);
  render("t8", c.frames, 8);
  render("reversed", c.reversed, 2);
  test::CompareThresholds exact;
  exact.fail = 0;
  for (int f : frames)
    for (const char* run : {"t2", "t8", "reversed"}) {
      const std::string n = "." + std::to_string(f) + ".exr";
      test::CompareResult cmp;
      ASSERT_TRUE(test::compare_layer_sets(cmp, read(dir + "/" + run + n), read(dir + "/t1" + n), exact).is_ok());
      EXPECT_TRUE(cmp.pass) << c.name << " " << run << " frame " << f << " differs from 1 thread:\n" << cmp.report();
    }
}

INSTANTIATE_TEST_SUITE_P(
    EveryNode, CelfxDeterminism,
    ::testing::Values(
        DeterminismCase{"Blur", "characters/tux_walk/walk-@.png", "0-2", "2,1,0", "--fx org.celfx.Blur size=3,3"},
        DeterminismCase{"ShadowCaster", "characters/tux_small/walk-@.png", "0-2", "2,1,0",
                        "--fx org.celfx.ShadowCaster blur=2 --clip 'Background=" + kData +
                            "/backgrounds/small/meadow_192x108.png'"},
        DeterminismCase{"AutoShade", "lineart/synthetic/blob_flats.png", "1", "1",
                        "--fx org.celfx.AutoShade --clip 'Lines=" + kData + "/lineart/synthetic/blob_lines.png'"},
        DeterminismCase{"HairInbetween", "hair/keys.####.exr", "1-13x3", "13,10,7,4,1",
                        "--fx org.celfx.HairInbetween"}),
    [](const ::testing::TestParamInfo<DeterminismCase>& i) { return i.param.name; });
