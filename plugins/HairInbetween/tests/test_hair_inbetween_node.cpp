// SPDX-License-Identifier: Apache-2.0
// The HairInbetween bundle through our host (and celfx): the schema; any
// frame order, tiling and thread count give the same pixels; at a key the
// output is the key; one key, and past the last key, the free motion;
// keyFrames for hosts that fill gaps; render scale; and bad input failing with the key frame and lock named, nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <string>
#include <tuple>

#include "core/io/exr_io.h"
#include "ofx_support/host/host.h"
#include "plugins/HairInbetween/schema.h"
#include "plugins/HairInbetween/tests/keys.h"
#include "plugins/HairInbetween/tests/node.h"

using namespace celfx;
using namespace celfx::host;
namespace fs = std::filesystem;

namespace {

using hair_test::Frames;
using hair_test::max_diff;
using hair_test::Node;
using hair_test::same;

Frames interval(int gaps = 3) {
  Frames f{hair_test::draw_keys(hair_test::hanging())};
  for (int i = 0; i < gaps; ++i) f.push_back(nullptr);
  f.push_back(hair_test::draw_keys(hair_test::blown()));
  return f;
}

}  // namespace

TEST(HairInbetweenSchema, DescribesKeysLayersAndParameters) {
  const EffectDesc d = hair_inbetween::describe();
  ASSERT_TRUE(d.validate()) << d.validate().message();
  EXPECT_EQ(d.id, "org.celfx.HairInbetween");
  ASSERT_EQ(d.clips.size(), 3u);
  EXPECT_TRUE(d.clips[0].temporal);
  EXPECT_EQ(d.clips[1].name, "Reference");  // Clone motion's
  EXPECT_TRUE(d.clips[1].optional);
  EXPECT_TRUE(d.clips[1].temporal);
  EXPECT_EQ(d.clips[2].name, "Collider");  // the head and body, per frame
  EXPECT_TRUE(d.clips[2].optional);
  EXPECT_TRUE(d.clips[2].temporal);
  ASSERT_NE(d.find_param("mode"), nullptr);
  EXPECT_EQ(d.find_param("mode")->options, (std::vector<std::string>{"In-between", "Clone motion"}));
  EXPECT_EQ(hair_inbetween::parse_control_joints("0 3,5"), (std::vector<int>{0, 3, 5}));
  EXPECT_THROW(hair_inbetween::parse_control_joints("1.5"), Error);
  EXPECT_THROW(hair_inbetween::parse_control_joints("-1"), Error);
  EXPECT_TRUE(d.temporal_access);
  ASSERT_EQ(d.outputs.size(), 2u);
  EXPECT_EQ(d.outputs[0].name, "hair");
  EXPECT_EQ(d.outputs[1].name, "hairMatte");
  EXPECT_EQ(d.outputs[1].channels, (std::vector<std::string>{"R", "G", "B", "A"}));
  ASSERT_NE(d.find_param("anchor"), nullptr);
  EXPECT_EQ(d.find_param("anchor")->spatial_kind, Spatial::Position);
  EXPECT_TRUE(d.find_param("anchor")->animates);
  EXPECT_EQ(hair_inbetween::parse_key_frames("13, 1;7"), (std::vector<double>{1, 7, 13}));
  EXPECT_THROW(hair_inbetween::parse_key_frames("1,x"), Error);
  EXPECT_THROW(hair_inbetween::parse_key_frames("1.5"), Error);
  const auto roots = hair_inbetween::parse_lock_roots("lock1=120,40; fringe.left@13 = 200 38;2=8,9", 0.5);
  ASSERT_EQ(roots.size(), 3u);
  EXPECT_EQ(roots[0].lock, "lock1");
  EXPECT_TRUE(roots[0].any_key);
  EXPECT_EQ(roots[0].at, Eigen::Vector2d(60, 20));
  EXPECT_EQ(roots[1].lock, "fringe.left");
  EXPECT_FALSE(roots[1].any_key);
  EXPECT_EQ(roots[1].key, 13);
  EXPECT_EQ(roots[1].at, Eigen::Vector2d(100, 19));
  EXPECT_THROW(hair_inbetween::parse_lock_roots("lock1", 1), Error);
  EXPECT_THROW(hair_inbetween::parse_lock_roots("lock1=1", 1), Error);
  EXPECT_THROW(hair_inbetween::parse_lock_roots("lock1@1.5=1,2", 1), Error);
  EXPECT_THROW(hair_inbetween::parse_lock_roots("lock1=1,2;lock1=3,4", 1), Error);
}

TEST(HairInbetweenNode, KeysAreKeysAndInbetweensMove) {
  const Frames f = interval();
  Node n(f);
  ASSERT_TRUE(n.fx);
  const Image k1 = n.render(1), k5 = n.render(5), m3 = n.render(3);
  ASSERT_TRUE(k1.view().valid() && k5.view().valid() && m3.view().valid());
  for (int c = 0; c < 4; ++c) {
    EXPECT_EQ(max_diff(k1, f[0]->cview(), c, c), 0) << c;
    EXPECT_EQ(max_diff(k5, f[4]->cview(), c, c), 0) << c;
  }
  EXPECT_GT(max_diff(m3, f[0]->cview()), 0.5);
  EXPECT_GT(max_diff(m3, f[4]->cview()), 0.5);
  // hairMatte carries hair's alpha in every channel.
  const Image matte = n.render(3, 1);
  ASSERT_TRUE(matte.view().valid());
  for (int c = 0; c < 4; ++c) EXPECT_EQ(max_diff(matte, m3.cview(), c, 3), 0) << c;
}

TEST(HairInbetweenNode, AnyOrderTilesAndThreadsGiveTheSamePixels) {
  const Frames f = interval();
  Node forward(f, false, 1), backward(f, true, 2);
  ASSERT_TRUE(forward.fx && backward.fx);
  std::vector<Image> a, b(5);
  for (int t = 1; t <= 5; ++t) a.push_back(forward.render(t));
  for (int t = 5; t >= 1; --t) b[size_t(t - 1)] = backward.render(t);
  for (int t = 1; t <= 5; ++t) {
    ASSERT_TRUE(a[size_t(t - 1)].view().valid() && b[size_t(t - 1)].view().valid()) << t;
    EXPECT_TRUE(same(a[size_t(t - 1)], b[size_t(t - 1)])) << "frame " << t;
  }
}

TEST(HairInbetweenNode, KeyFramesOverrideForHostsThatFillGaps) {
  // A host that holds key A over the gap: every frame has an image.
  Frames f = interval();
  for (int i = 1; i <= 3; ++i) f[size_t(i)] = f[0];
  Node held(f);
  ASSERT_TRUE(held.fx);
  // Without Key Frames every frame is a key: frame 3 is the held drawing.
  EXPECT_EQ(max_diff(held.render(3), f[0]->cview()), 0);
  ASSERT_TRUE(held.fx->set_value("keyFrames", "1,5").is_ok());
  Node gaps(interval());
  ASSERT_TRUE(gaps.fx);
  // With them, frame 3 is the in-between the gapped sequence gives.
  EXPECT_TRUE(same(held.render(3), gaps.render(3)));
}

TEST(HairInbetweenNode, RenderScaleHalvesTheFrame) {
  Node n(interval());
  ASSERT_TRUE(n.fx);
  const Image full = n.render(3), half = n.render(3, 0, 0.5);
  ASSERT_TRUE(full.view().valid() && half.view().valid());
  EXPECT_EQ(half.bounds().width(), 80);
  EXPECT_EQ(half.bounds().height(), 72);
  // The half-scale matte covers what the full one does (2x2 blocks).
  int either = 0;
  const double overlap = hair_test::half_scale_overlap(full, half, &either);
  ASSERT_GT(either, 100);
  EXPECT_GT(overlap, 0.7);
}

TEST(HairInbetweenNode, OneKeyHangsStillAndAnyFrameAloneIsTheSequencesFrame) {
  // One key (the thesis' second case, core/hair/free_motion.h): with the
  // defaults (a still head, gravity, no wind) the key is the rest state, so
  // every frame after it is the key's drawing where it was.
  const Frames f{hair_test::draw_keys(hair_test::hanging())};
  Node n(f);
  ASSERT_TRUE(n.fx);
  const Image key = n.render(1);
  ASSERT_TRUE(key.view().valid());
  for (double t : {2.0, 30.0, 60.0}) {
    std::string err;
    const Image later = n.render(t, 0, 1.0, &err);
    ASSERT_TRUE(later.view().valid()) << t << ": " << err;
    EXPECT_LT(max_diff(later, key.cview()), 0.02) << t;  // the warp's resampling only
  }
  // Frame 30 alone (a fresh instance: its run is 48 frames) is frame 30
  // of the same run reached through frames 2..30 (24, then 48).
  Node alone(f);
  ASSERT_TRUE(alone.fx);
  const Image a = alone.render(30);
  Node seq(f);
  for (int t = 2; t < 30; ++t) ASSERT_TRUE(seq.render(t).view().valid());
  EXPECT_TRUE(same(a, seq.render(30)));
}

TEST(HairInbetweenNode, PastTheLastKeyTheLocksMoveOnFromIt) {
  // Before: key B held. Now the free motion from key B (wind blows, so the
  // locks move on after it instead of freezing).
  Node n(interval());
  ASSERT_TRUE(n.fx);
  ASSERT_TRUE(n.fx->set_value("windSpeed", 400.0).is_ok());
  const Image b = n.render(5), later = n.render(12);
  ASSERT_TRUE(b.view().valid() && later.view().valid());
  EXPECT_GT(max_diff(later, b.cview()), 0.3);
}

TEST(HairInbetweenNode, BadInputNamesTheKey) {
  {  // a lock in one key only
    auto s = hair_test::blown();
    s.push_back({{15, 60}, 0, 0, 40, 8});
    Frames f = interval();
    f[4] = hair_test::draw_keys(s);
    Node n(f);
    ASSERT_TRUE(n.fx);
    std::string err;
    EXPECT_FALSE(n.render(1, 0, 1.0, &err).view().valid());
    EXPECT_NE(err.find("lock 3 of key frame 5"), std::string::npos) << err;
  }
}

TEST(HairInbetweenCli, BadKeysExitNonZeroAndWriteNothing) {
  const fs::path dir = fs::path(CELFX_TEST_OUT) / "hair_inbetween_cli";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string celfx = std::string(CELFX_BIN_DIR) + "/celfx --plugin-path " + CELFX_BUNDLE_DIR + " ";
  const std::string extra = celfx + std::string(CELFX_TEST_DATA) + "/hair/bad/extra.####.exr" +
                            " --frames 1-5 --fx org.celfx.HairInbetween -o " + (dir / "extra.####.exr").string() +
                            " > " + (dir / "extra.log").string() + " 2>&1";
  EXPECT_NE(std::system(extra.c_str()), 0);
  const std::string data = CELFX_TEST_DATA;
  const std::string svg = celfx + data + "/hair/plate.exr --frames 1-5 --fx org.celfx.HairInbetween 'keySVG=1:" + data +
                          "/hair/svg/a.svg;5:" + data + "/hair/svg/malformed.svg' -o " +
                          (dir / "svg.####.exr").string() + " > " + (dir / "svg.log").string() + " 2>&1";
  EXPECT_NE(std::system(svg.c_str()), 0);
  {
    std::ifstream log(dir / "svg.log");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("keySVG: key frame 5"), std::string::npos) << text;
    EXPECT_NE(text.find("malformed SVG"), std::string::npos) << text;
  }
  for (int f = 1; f <= 5; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "%04d.exr", f);
    EXPECT_FALSE(fs::exists(dir / ("extra." + std::string(name))));
    EXPECT_FALSE(fs::exists(dir / ("svg." + std::string(name))));
  }
}

// Multi-layer keys through celfx: one lock per layer, the same in-betweens
// as the alpha regions give for the same locks; a layer missing from one
// key fails naming the key frame and the lock, and writes nothing.
TEST(HairInbetweenCli, LayeredKeysOneLockPerLayer) {
  const fs::path dir = fs::path(CELFX_TEST_OUT) / "hair_inbetween_layers";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string data = CELFX_TEST_DATA;
  const std::string celfx = std::string(CELFX_BIN_DIR) + "/celfx --plugin-path " + CELFX_BUNDLE_DIR + " ";
  const std::string missing = celfx + data + "/hair/layered/missing.####.exr --frames 1-13 --fx org.celfx.HairInbetween -o " +
                              (dir / "missing.####.exr").string() + " > " + (dir / "missing.log").string() + " 2>&1";
  EXPECT_NE(std::system(missing.c_str()), 0);
  {
    std::ifstream log(dir / "missing.log");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("key frame 13 has no lock 'fringe.left'"), std::string::npos) << text;
  }
  // A lock drawn only in the later key: celfx offers the layers of every
  // key (not only the first frame's), so the node sees it and names both.
  fs::create_directories(dir / "late");
  fs::copy_file(fs::path(data) / "hair/layered/missing.0013.exr", dir / "late/k.0001.exr");  // lock1 only
  fs::copy_file(fs::path(data) / "hair/layered/keys.0013.exr", dir / "late/k.0013.exr");     // lock1, fringe.left
  const std::string late = celfx + (dir / "late/k.####.exr").string() + " --frames 1-13 --fx org.celfx.HairInbetween -o " +
                           (dir / "late.####.exr").string() + " > " + (dir / "late.log").string() + " 2>&1";
  EXPECT_NE(std::system(late.c_str()), 0);
  {
    std::ifstream log(dir / "late.log");
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("lock 'fringe.left' is in key frame 13 but not key frame 1"), std::string::npos) << text;
    EXPECT_NE(text.find("key frame 1 has no lock 'fringe.left'"), std::string::npos) << text;
  }
  for (int f = 1; f <= 13; ++f) {
    char name[32];
    std::snprintf(name, sizeof name, "missing.%04d.exr", f);
    EXPECT_FALSE(fs::exists(dir / name)) << name;
    std::snprintf(name, sizeof name, "late.%04d.exr", f);
    EXPECT_FALSE(fs::exists(dir / name)) << name;
  }
  const std::string layered = celfx + data + "/hair/layered/keys.####.exr --frames 1-13 --fx org.celfx.HairInbetween -o " +
                              (dir / "layered.####.exr").string() + " > " + (dir / "layered.log").string() + " 2>&1";
  ASSERT_EQ(std::system(layered.c_str()), 0);
  const std::string regions = celfx + data + "/hair/keys.####.exr --frames 1-13 --fx org.celfx.HairInbetween -o " +
                              (dir / "regions.####.exr").string() + " > " + (dir / "regions.log").string() + " 2>&1";
  ASSERT_EQ(std::system(regions.c_str()), 0);
  LayerSet l, r;
  ASSERT_TRUE(read_layers(l, (dir / "layered.0006.exr").string()));
  ASSERT_TRUE(read_layers(r, (dir / "regions.0006.exr").string()));
  const Layer* hl = l.find("hair");
  const Layer* hr = r.find("hair");
  ASSERT_TRUE(hl && hr);
  double ink = 0;
  for (int y = hl->image.bounds().y1; y < hl->image.bounds().y2; ++y)
    for (int x = hl->image.bounds().x1; x < hl->image.bounds().x2; ++x) ink += hl->image.pixel(x, y)[3];
  EXPECT_GT(ink, 1000);
  EXPECT_LT(max_diff(hl->image, hr->image.cview()), 1e-3);
}

// The anchor is read at every frame of the interval: keyed to the same
// value it is the constant anchor, bit for bit; keyed to move right and
// back, the in-between moves right with it (the host's keyframes).
TEST(HairInbetweenNode, AnimatedAnchorMovesTheHead) {
  Node n(interval());
  ASSERT_TRUE(n.fx);
  ASSERT_TRUE(n.fx->set_value("autoAnchor", false).is_ok());
  ASSERT_TRUE(n.fx->set_value("anchor", {81.0, 140.0}).is_ok());
  const Image fixed = n.render(3);
  ASSERT_TRUE(fixed.view().valid());
  ASSERT_TRUE(n.fx->set_key("anchor", 1, {81.0, 140.0}).is_ok());
  ASSERT_TRUE(n.fx->set_key("anchor", 5, {81.0, 140.0}).is_ok());
  const Image still = n.render(3);
  EXPECT_TRUE(same(fixed, still));
  ASSERT_TRUE(n.fx->set_key("anchor", 3, {111.0, 140.0}).is_ok());
  const Image moved = n.render(3);
  ASSERT_TRUE(moved.view().valid());
  auto centroid_x = [](const Image& im) {
    double sx = 0, s = 0;
    for (int y = im.bounds().y1; y < im.bounds().y2; ++y)
      for (int x = im.bounds().x1; x < im.bounds().x2; ++x) sx += x * im.pixel(x, y)[3], s += im.pixel(x, y)[3];
    return sx / s;
  };
  EXPECT_GT(centroid_x(moved), centroid_x(fixed) + 10);  // the head is 30 px right at frame 3
  // The keys stay the keys.
  ASSERT_TRUE(n.fx->delete_keys("anchor").is_ok());
  ASSERT_TRUE(n.fx->set_value("anchor", {81.0, 140.0}).is_ok());
  const Image key_fixed = n.render(5);
  ASSERT_TRUE(n.fx->set_key("anchor", 1, {81.0, 140.0}).is_ok());
  ASSERT_TRUE(n.fx->set_key("anchor", 3, {111.0, 140.0}).is_ok());
  ASSERT_TRUE(n.fx->set_key("anchor", 5, {81.0, 140.0}).is_ok());
  EXPECT_TRUE(same(n.render(5), key_fixed));
}

// Animated dynamics are read at every simulated frame: a wind that rises
// over the interval (and turns) gives the same pixels whether the frames
// render in order, reversed, or each alone in a fresh instance; and it is
// not the wind of any one frame (the in-between differs from a constant
// wind at that frame's value).
TEST(HairInbetweenNode, AnimatedWindIsTheSameInAnyFrameOrder) {
  auto animate = [](Node& n) {
    return n.fx->set_key("windSpeed", 1, 0.0).is_ok() && n.fx->set_key("windSpeed", 5, 800.0).is_ok() &&
           n.fx->set_key("windDirection", 1, 0.0).is_ok() && n.fx->set_key("windDirection", 5, 30.0).is_ok() &&
           n.fx->set_key("gravity", 1, 980.0).is_ok() && n.fx->set_key("gravity", 5, 600.0).is_ok();
  };
  Node forward(interval()), backward(interval(), true, 2);
  ASSERT_TRUE(forward.fx && backward.fx);
  ASSERT_TRUE(animate(forward) && animate(backward));
  std::vector<Image> in_order, reversed(5);
  for (int t = 1; t <= 5; ++t) in_order.push_back(forward.render(t));
  for (int t = 5; t >= 1; --t) reversed[size_t(t - 1)] = backward.render(t);
  for (int t = 1; t <= 5; ++t) {
    Node alone(interval());
    ASSERT_TRUE(alone.fx && animate(alone));
    const Image one = alone.render(t);
    ASSERT_TRUE(one.view().valid() && in_order[size_t(t - 1)].view().valid() && reversed[size_t(t - 1)].view().valid());
    EXPECT_TRUE(same(in_order[size_t(t - 1)], reversed[size_t(t - 1)])) << "frame " << t;
    EXPECT_TRUE(same(in_order[size_t(t - 1)], one)) << "frame " << t;
  }
  Node constant(interval());
  ASSERT_TRUE(constant.fx);
  ASSERT_TRUE(constant.fx->set_value("windSpeed", 400.0).is_ok());
  ASSERT_TRUE(constant.fx->set_value("windDirection", 15.0).is_ok());
  ASSERT_TRUE(constant.fx->set_value("gravity", 790.0).is_ok());
  EXPECT_FALSE(same(constant.render(3), in_order[2]));
  // The non-animatable dynamics say so.
  for (const auto& d : celfx::hair_inbetween::describe().params) {
    const bool keyable = d.name == "anchor" || d.name == "gravity" || d.name == "windDirection" ||
                         d.name == "windSpeed" || d.name == "gustAmplitude";
    if (d.type == ParamType::String || d.secret) continue;
    EXPECT_EQ(d.animates, keyable) << d.name;
  }
}

// contourExport through celfx: a folder that is not there (or a pattern
// without a frame token) fails naming it, with a non-zero exit and no frame
// written.
TEST(HairInbetweenCli, ContourExportFailsClearly) {
  const fs::path dir = fs::path(CELFX_TEST_OUT) / "hair_inbetween_contours";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string data = CELFX_TEST_DATA;
  const std::string celfx = std::string(CELFX_BIN_DIR) + "/celfx --plugin-path " + CELFX_BUNDLE_DIR + " ";
  for (const auto& [name, pattern, said] :
       {std::tuple<std::string, std::string, std::string>{"nodir", (dir / "no/such/c.####").string(),
                                                         "contourExport: cannot write '" + (dir / "no/such/c.0001.svg").string() + "'"},
        std::tuple<std::string, std::string, std::string>{"notoken", (dir / "c").string(), "needs one frame token"}}) {
    const std::string cmd = celfx + data + "/hair/keys.####.exr --frames 1-13 --fx org.celfx.HairInbetween 'contourExport=" +
                            pattern + "' -o " + (dir / (name + ".####.exr")).string() + " > " +
                            (dir / (name + ".log")).string() + " 2>&1";
    EXPECT_NE(std::system(cmd.c_str()), 0) << name;
    std::ifstream log(dir / (name + ".log"));
    const std::string text((std::istreambuf_iterator<char>(log)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find(said), std::string::npos) << text;
    for (int f = 1; f <= 13; ++f) {
      char file[64];
      std::snprintf(file, sizeof file, ".%04d.exr", f);
      EXPECT_FALSE(fs::exists(dir / (name + file))) << name << file;
    }
  }
}

// The Collider clip within a sequence (Begin to End Sequence Render, where
// the inputs do not change) is fetched once per simulated run, not on every
// frame's render; outside a sequence each render fetches the run's frames
// (a host may change them between renders). The pixels are the same.
TEST(HairInbetweenNode, ColliderIsFetchedOncePerRunWithinASequence) {
  const Frames keys{hair_test::draw_keys(hair_test::hanging())};
  auto disc = std::make_shared<Image>(Roi(0, 0, 160, 144), 4);
  for (int y = 0; y < 144; ++y)
    for (int x = 0; x < 160; ++x)
      if (std::hypot(x + 0.5 - 132, y + 0.5 - 96) < 20)
        for (int c = 0; c < 4; ++c) disc->pixel(x, y)[c] = 1;
  auto counting = [&](int& fetches) {
    ClipSource s = ClipSource::still(disc, 1, 30);
    auto inner = s.fetch;
    s.fetch = [inner, &fetches](double t) {
      ++fetches;
      return inner(t);
    };
    return s;
  };
  int in_seq = 0, alone = 0;
  Node a(keys), b(keys);
  ASSERT_TRUE(a.fx && b.fx);
  ASSERT_TRUE(a.fx->connect("Collider", counting(in_seq)).is_ok());
  ASSERT_TRUE(b.fx->connect("Collider", counting(alone)).is_ok());
  for (Node* n : {&a, &b}) {
    ASSERT_TRUE(n->fx->set_value("keyFrames", std::string("1")).is_ok());
    ASSERT_TRUE(n->fx->set_value("windSpeed", 400.0).is_ok());
  }
  ASSERT_TRUE(a.fx->begin_sequence(2, 12).status().is_ok());
  std::vector<Image> seq;
  for (int t = 2; t <= 12; ++t) seq.push_back(a.render(t));
  ASSERT_TRUE(a.fx->end_sequence(2, 12).status().is_ok());
  for (int t = 2; t <= 12; ++t) EXPECT_TRUE(same(seq[size_t(t - 2)], b.render(t))) << "frame " << t;
  // One run of 24 frames after the key: its 25 frames, fetched once
  // (the frames_needed and region actions fetch nothing).
  EXPECT_EQ(in_seq, 25);
  EXPECT_EQ(alone, 11 * 25);
}
