// SPDX-License-Identifier: Apache-2.0
// AutoShade run through celfx as a user runs it: real files, the real bundle.
// Inputs at the edge give a defined result. Bad input (exact exit code, the
// message naming the clip, no output) is in the one table of every node,
// CelfxBadInput (tests/runner/test_celfx_cli.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <sys/wait.h>

#include "core/io/exr_io.h"
#include "tests/harness/celfx_cli.h"

namespace fs = std::filesystem;
using namespace celfx;

using celfx::test::CliRun;
using celfx::test::contains;

namespace {

const std::string kData = std::string(CELFX_TEST_DATA) + "/lineart/synthetic";
const std::string kOut = std::string(CELFX_TEST_OUT) + "/autoshade_cli";

// celfx itself (tests/harness/celfx_cli.h), with this file's output folder made first.
CliRun run_celfx(const std::string& args) {
  fs::create_directories(kOut);
  return celfx::test::run_celfx(args);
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

// An RGBA float EXR of w x h filled with `fill` (alpha included); pixel
// (w/2, h/2) channel 1 set to `poison` when it is not 0.
std::string write_rgba(const std::string& name, int w, int h, float fill, float poison = 0.0f, Roi frame = {}) {
  LayerSet s;
  s.display_window = frame.empty() ? Roi(0, 0, w, h) : frame;
  Layer l;
  l.name = "rgba";
  l.channels = {"R", "G", "B", "A"};
  l.storage = StorageType::Float;
  l.image = Image(Roi(0, 0, w, h), 4);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 4; ++c) l.image.pixel(x, y)[c] = fill;
  if (poison != 0.0f) l.image.pixel(w / 2, h / 2)[1] = poison;
  s.layers.push_back(std::move(l));
  const std::string path = kOut + "/" + name;
  fs::create_directories(kOut);
  EXPECT_TRUE(write_layers(path, s).is_ok());
  return path;
}

const std::string kFx = " --fx org.celfx.AutoShade";

}  // namespace

TEST(AutoShadeCli, NoRegionsGiveTheLinesAlone) {
  const std::string empty = write_rgba("empty_flats.exr", 128, 128, 0.0f);
  const std::string o = out("noregions.exr");
  const CliRun r = run_celfx(empty + kFx + " --clip Lines=" + kData + "/blob_lines.png -o " + o);
  ASSERT_EQ(r.code, 0) << r.output;
  const LayerSet s = read(o);
  const Layer* shade = s.find("shade");
  const Layer* shaded = s.find("shaded");
  const Layer* n = s.find("N");
  ASSERT_TRUE(shade && shaded && n);
  double shade_sum = 0, line_alpha = 0;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      shade_sum += shade->image.pixel(x, y)[0];
      line_alpha += shaded->image.pixel(x, y)[3];
      EXPECT_EQ(n->image.pixel(x, y)[2], 1.0f) << "no surface: N faces the viewer";
    }
  EXPECT_EQ(shade_sum, 0.0);
  EXPECT_GT(line_alpha, 100.0) << "the lines are drawn";
}

TEST(AutoShadeCli, EmptyLinesStillShadeTheFlats) {
  const std::string lines = write_rgba("empty_lines.exr", 128, 128, 0.0f);
  const std::string o = out("emptylines.exr");
  const CliRun r = run_celfx(kData + "/blob_flats.png" + kFx + " --clip Lines=" + lines + " -o " + o);
  ASSERT_EQ(r.code, 0) << r.output;
  const LayerSet s = read(o);
  const Layer* n = s.find("N");
  ASSERT_TRUE(n);
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const float* p = n->image.pixel(x, y);
      ASSERT_TRUE(std::isfinite(p[0]) && std::isfinite(p[1]) && std::isfinite(p[2]));
      EXPECT_NEAR(p[0] * p[0] + p[1] * p[1] + p[2] * p[2], 1.0, 1e-4);
    }
}

TEST(AutoShadeCli, SamePixelsOnOneAndTwoThreads) {
  const std::string args = kData + "/blob_flats.png" + kFx + " --clip Lines=" + kData + "/blob_lines.png";
  const std::string o1 = out("t1.exr"), o2 = out("t2.exr");
  ASSERT_EQ(run_celfx(args + " --threads 1 -o " + o1).code, 0);
  ASSERT_EQ(run_celfx(args + " --threads 2 -o " + o2).code, 0);
  const LayerSet a = read(o1), b = read(o2);
  ASSERT_EQ(a.layers.size(), b.layers.size());
  for (size_t i = 0; i < a.layers.size(); ++i) {
    const Image& ia = a.layers[i].image;
    const Image& ib = b.layers[i].image;
    ASSERT_EQ(ia.bounds(), ib.bounds());
    EXPECT_EQ(0, std::memcmp(ia.data(), ib.data(), ia.npixels_bytes())) << a.layers[i].name;
  }
}

