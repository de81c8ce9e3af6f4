// SPDX-License-Identifier: Apache-2.0
// The glue on drawn keys, without a host: locks found and matched, the
// interval's first frame is key A and its last lands on key B's joints, the
// deformed contours never cross themselves, and bad keys fail naming the
// key frame and the lock.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/io/exr_io.h"
#include "core/skeleton/skeleton.h"
#include "core/hair/interval_plan.h"
#include "core/io/sequence.h"
#include "core/io/temp_file.h"
#include "core/vector/contours.h"
#include "plugins/HairInbetween/tests/keys.h"

using namespace celfx;
using namespace celfx::hair;
using namespace celfx::vector;
using hair_test::draw_keys;

namespace {

bool crosses(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  auto cr = [](const Vec2& u, const Vec2& v) { return u.x() * v.y() - u.y() * v.x(); };
  const double d1 = cr(b - a, c - a), d2 = cr(b - a, d - a), d3 = cr(d - c, a - c), d4 = cr(d - c, b - c);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 && d4 != 0;
}

bool simple(const std::vector<Vec2>& p) {
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 2; j < p.size(); ++j)
      if (!(i == 0 && j == p.size() - 1) && crosses(p[i], p[(i + 1) % p.size()], p[j], p[(j + 1) % p.size()]))
        return false;
  return true;
}

}  // namespace

TEST(HairGlue, LocksAreConnectedRegionsInReadingOrder) {
  auto key = draw_keys(hair_test::hanging());
  std::vector<KeyLock> locks;
  ASSERT_TRUE(split_locks(locks, key->cview(), 1));
  ASSERT_EQ(locks.size(), 2u);
  EXPECT_LT(locks[0].top_left.x(), locks[1].top_left.x());  // same top row: left first
  std::vector<int> m;
  std::vector<KeyLock> b;
  ASSERT_TRUE(split_locks(b, draw_keys(hair_test::blown())->cview(), 13));
  ASSERT_TRUE(match_locks(m, locks, b, 1, 13));
  EXPECT_EQ(m, (std::vector<int>{0, 1}));
}

TEST(HairGlue, IntervalStartsAtKeyALandsOnKeyBAndNeverSelfIntersects) {
  auto a = draw_keys(hair_test::hanging()), b = draw_keys(hair_test::blown());
  HairParams p;
  hair::IntervalCache cache;
  IntervalPlan plan;
  ASSERT_TRUE(build_interval_plan(plan, a->cview(), b->cview(), 1, 13, p, cache));
  ASSERT_EQ(plan.locks.size(), 2u);
  EXPECT_EQ(plan.frames, 12);
  for (size_t l = 0; l < plan.locks.size(); ++l) {
    const auto& lock = *plan.locks[l];
    ASSERT_EQ(lock.motion->joints.size(), 13u);  // the requested count: 11 in-betweens and the keys
    EXPECT_LT(lock.motion->final_position_error, 1e-6);
    for (size_t k = 0; k < lock.key_a_joints.size(); ++k) {
      EXPECT_LT((lock.motion->joints[0][k] - lock.key_a_joints[k]).norm(), 1e-9);
      EXPECT_LT((lock.motion->joints[12][k] - lock.key_b_joints[k]).norm(), 1e-6);
    }
    std::vector<Vec2> c0, prev;
    for (int f = 0; f <= plan.frames; ++f) {
      std::vector<Vec2> c;
      ASSERT_TRUE(deformed_contour(c, plan, l, f));
      EXPECT_TRUE(simple(c)) << "lock " << l << " frame " << f;
      if (f == 0) c0 = c;
      if (f > 0) {
        double moved = 0;
        for (size_t i = 0; i < c.size(); ++i) moved = std::max(moved, (c[i] - prev[i]).norm());
        EXPECT_GT(moved, 0.02) << "frame " << f << " equals frame " << f - 1;
      }
      prev = c;
    }
    // Frame 0's contour is the rest mesh's: the key, undeformed.
    const auto& mesh = lock.arap.mesh();
    for (size_t i = 0; i < c0.size(); ++i) EXPECT_LT((c0[i] - mesh.vertices[size_t(mesh.contour[i])]).norm(), 1e-6);
  }
  // Identical inputs share one simulation per lock.
  IntervalPlan again;
  ASSERT_TRUE(build_interval_plan(again, a->cview(), b->cview(), 1, 13, p, cache));
  EXPECT_EQ(cache.computations(), 2u);
  EXPECT_EQ(again.locks[0]->motion.get(), plan.locks[0]->motion.get());
}

TEST(HairGlue, FeatureFramesKeepTheKeysAndTheCount) {
  auto a = draw_keys(hair_test::hanging()), b = draw_keys(hair_test::blown());
  HairParams p;
  p.feature_oversample = 4;
  hair::IntervalCache cache;
  IntervalPlan plan;
  ASSERT_TRUE(build_interval_plan(plan, a->cview(), b->cview(), 1, 7, p, cache));
  for (const auto& lock : plan.locks) {
    ASSERT_EQ(lock->motion->joints.size(), 7u);
    for (size_t k = 0; k < lock->key_a_joints.size(); ++k) {
      EXPECT_LT((lock->motion->joints[0][k] - lock->key_a_joints[k]).norm(), 1e-9);
      EXPECT_LT((lock->motion->joints[6][k] - lock->key_b_joints[k]).norm(), 1e-6);
    }
  }
}

TEST(HairGlue, BadKeysNameTheKeyFrameAndTheLock) {
  auto a = draw_keys(hair_test::hanging());
  HairParams p;
  hair::IntervalCache cache;
  IntervalPlan plan;
  {  // a lock in one key only
    auto s = hair_test::blown();
    s.push_back({{15, 60}, 0, 0, 40, 8});
    Status st = build_interval_plan(plan, a->cview(), draw_keys(s)->cview(), 1, 5, p, cache);
    ASSERT_FALSE(st);
    EXPECT_NE(st.message().find("lock 3 of key frame 5"), std::string::npos) << st.message();
    EXPECT_NE(st.message().find("no counterpart in key frame 1"), std::string::npos) << st.message();
  }
  {  // a lock with no interior: a 1 px line
    auto s = hair_test::blown();
    s[1].width = 0;
    Status st = build_interval_plan(plan, a->cview(), draw_keys(s)->cview(), 1, 5, p, cache);
    ASSERT_FALSE(st);
    EXPECT_NE(st.message().find("lock 2 of key frame 5"), std::string::npos) << st.message();
    EXPECT_NE(st.message().find("no interior"), std::string::npos) << st.message();
  }
  {  // keys of different sizes
    Status st = build_interval_plan(plan, a->cview(), draw_keys(hair_test::blown(), 170, 144)->cview(), 1, 5, p, cache);
    ASSERT_FALSE(st);
    EXPECT_NE(st.message().find("key frame 1 is 160x144, key frame 5 is 170x144"), std::string::npos) << st.message();
  }
  {  // an empty key
    Status st = build_interval_plan(plan, a->cview(), draw_keys({})->cview(), 1, 5, p, cache);
    ASSERT_FALSE(st);
    EXPECT_NE(st.message().find("key frame 5 has no lock"), std::string::npos) << st.message();
  }
  {  // an impulse on a link the locks do not have
    HairParams q;
    q.impulses.push_back({40, 2, Vec2(10, 0)});
    Status st = build_interval_plan(plan, a->cview(), draw_keys(hair_test::blown())->cview(), 1, 5, q, cache);
    ASSERT_FALSE(st);
    EXPECT_NE(st.message().find("impulses: link 40"), std::string::npos) << st.message();
  }
}

// The golden case's keys (tests/data/hair): the same facts, and the joints
// and deformed contours of every frame written to
// CELFX_TEST_OUT/hair_inbetween_frames.json (plugins/HairInbetween/
// make_strip.py draws the README's strip from them).
TEST(HairGlue, DataKeysSkeletonsAndFrames) {
  LayerSet a, b;
  ASSERT_TRUE(read_layers(a, std::string(CELFX_TEST_DATA) + "/hair/keys.0001.exr"));
  ASSERT_TRUE(read_layers(b, std::string(CELFX_TEST_DATA) + "/hair/keys.0013.exr"));
  ASSERT_TRUE(a.main() && b.main());
  HairParams p;
  hair::IntervalCache cache;
  IntervalPlan plan;
  ASSERT_TRUE(build_interval_plan(plan, a.main()->image.cview(), b.main()->image.cview(), 1, 13, p, cache));
  ASSERT_EQ(plan.locks.size(), 2u);
  std::ofstream out(std::string(CELFX_TEST_OUT) + "/hair_inbetween_frames.json");
  out << "{\"height\": " << a.main()->image.bounds().height() << ", \"locks\": [";
  for (size_t l = 0; l < plan.locks.size(); ++l) {
    const auto& lock = *plan.locks[l];
    EXPECT_LT(lock.motion->final_position_error, 1e-6);
    out << (l ? "," : "") << "{\"frames\": [";
    for (int f = 0; f <= plan.frames; ++f) {
      std::vector<Vec2> c;
      ASSERT_TRUE(deformed_contour(c, plan, l, f));
      EXPECT_TRUE(simple(c)) << "lock " << l << " frame " << f;
      out << (f ? "," : "") << "{\"joints\": [";
      for (size_t k = 0; k < lock.motion->joints[size_t(f)].size(); ++k)
        out << (k ? "," : "") << "[" << lock.motion->joints[size_t(f)][k].x() << "," << lock.motion->joints[size_t(f)][k].y() << "]";
      out << "], \"contour\": [";
      for (size_t k = 0; k < c.size(); ++k) out << (k ? "," : "") << "[" << c[k].x() << "," << c[k].y() << "]";
      out << "]}";
    }
    out << "], \"key_b_joints\": [";
    for (size_t k = 0; k < lock.key_b_joints.size(); ++k)
      out << (k ? "," : "") << "[" << lock.key_b_joints[k].x() << "," << lock.key_b_joints[k].y() << "]";
    out << "]}";
  }
  out << "]}\n";
}

// Roots: the contour point nearest the head anchor, by default the top
// centre of the locks (the roots at the top); an anchor below the locks
// roots them at their tips instead.
TEST(HairGlue, RootsFollowTheAnchor) {
  auto a = draw_keys(hair_test::hanging()), b = draw_keys(hair_test::blown());
  hair::IntervalCache cache;
  IntervalPlan top, bottom;
  HairParams p;
  ASSERT_TRUE(build_interval_plan(top, a->cview(), b->cview(), 1, 5, p, cache));
  p.auto_anchor = false;
  p.anchor = Vec2(80, 0);
  ASSERT_TRUE(build_interval_plan(bottom, a->cview(), b->cview(), 1, 5, p, cache));
  for (size_t l = 0; l < 2; ++l) {
    const auto& jt = top.locks[l]->key_a_joints;
    const auto& jb = bottom.locks[l]->key_a_joints;
    EXPECT_GT(jt.front().y(), 120) << l;  // the drawn roots are at y = 130
    EXPECT_GT(jt.front().y(), jt.back().y()) << l;
    EXPECT_LT(jb.front().y(), jb.back().y()) << l;
  }
}

// Multi-layer keys: a layer is a lock even where two locks touch (one
// region of the alpha), a matte layer takes the key's colour, and the
// main image and this node's outputs are not locks.
TEST(HairGlue, EachLayerIsOneLock) {
  EXPECT_EQ(lock_layer_names({"rgba", "lock1", "hair", "fringe.left", "hairMatte", "RGBA", "lock1"}),
            (std::vector<std::string>{"lock1", "fringe.left"}));
  const hair_test::Strand left{{66, 130}, 0.25, 0}, right{{94, 130}, -0.25, 0};  // they cross
  auto la = draw_keys({left}), ra = draw_keys({right});
  auto both = draw_keys({left, right});
  std::vector<KeyLock> regions;
  ASSERT_TRUE(split_locks(regions, both->cview(), 1));
  EXPECT_EQ(regions.size(), 1u);  // touching: one region of the alpha
  std::vector<KeyLock> a(2), b(2);
  ASSERT_TRUE(layer_lock(a[0], "lock1", la->cview(), both->cview(), 1));
  ASSERT_TRUE(layer_lock(a[1], "fringe.left", ra->cview(), both->cview(), 1));
  const hair_test::Strand left_b{{66, 130}, 0.6, -0.2, 86}, right_b{{94, 130}, 0.3, -0.2, 86};
  ASSERT_TRUE(layer_lock(b[0], "lock1", draw_keys({left_b})->cview(), both->cview(), 13));
  ASSERT_TRUE(layer_lock(b[1], "fringe.left", draw_keys({right_b})->cview(), both->cview(), 13));
  EXPECT_EQ(a[0].name, "lock1");
  EXPECT_GT(a[0].pixel_count, 300);
  std::vector<int> m;
  ASSERT_TRUE(match_locks_by_name(m, a, b, 1, 13));
  HairParams p;
  hair::IntervalCache cache;
  IntervalPlan plan;
  ASSERT_TRUE(build_interval_plan_from_locks(plan, a, b, m, 1, 13, p, cache));
  EXPECT_EQ(plan.locks.size(), 2u);

  // A matte layer: the key's RGBA times the matte.
  Image matte(la->bounds(), 1);
  for (int y = la->bounds().y1; y < la->bounds().y2; ++y)
    for (int x = la->bounds().x1; x < la->bounds().x2; ++x) matte.pixel(x, y)[0] = la->pixel(x, y)[3] > 0 ? 1.0f : 0.0f;
  KeyLock from_matte;
  ASSERT_TRUE(layer_lock(from_matte, "lock1", matte.cview(), la->cview(), 1));
  EXPECT_EQ(from_matte.pixel_count, a[0].pixel_count);
  const Roi r = from_matte.pixels.bounds();
  double d = 0;
  for (int y = r.y1; y < r.y2; ++y)
    for (int x = r.x1; x < r.x2; ++x)
      for (int c = 0; c < 4; ++c) d = std::max(d, double(std::abs(from_matte.pixels.pixel(x, y)[c] - a[0].pixels.pixel(x, y)[c])));
  EXPECT_EQ(d, 0.0);

  // Bad layers name the key frame and the lock.
  KeyLock bad;
  const Status empty = layer_lock(bad, "fringe.left", Image(la->bounds(), 4).cview(), la->cview(), 13);
  ASSERT_FALSE(empty);
  EXPECT_NE(empty.message().find("lock 'fringe.left'"), std::string::npos) << empty.message();
  EXPECT_NE(empty.message().find("key frame 13"), std::string::npos) << empty.message();
  const Status two = layer_lock(bad, "lock2", Image(la->bounds(), 2).cview(), la->cview(), 1);
  ASSERT_FALSE(two);
  EXPECT_NE(two.message().find("2 channels"), std::string::npos) << two.message();
}

// lockRoots: a root given per lock (and key) is where its trunk starts
// (here at the tips); one off the lock, or for a lock that is not there, is
// a clear error.
TEST(HairGlue, GivenRootsPickTheEnd) {
  auto a = draw_keys(hair_test::hanging()), b = draw_keys(hair_test::blown());
  hair::IntervalCache cache;
  HairParams p;
  IntervalPlan top;
  ASSERT_TRUE(build_interval_plan(top, a->cview(), b->cview(), 1, 5, p, cache));
  const Vec2 tip_a = top.locks[1]->key_a_joints.back(), tip_b = top.locks[1]->key_b_joints.back();
  p.roots = {{"2", 1, false, tip_a}, {"2", 5, false, tip_b}};
  IntervalPlan given;
  ASSERT_TRUE(build_interval_plan(given, a->cview(), b->cview(), 1, 5, p, cache));
  EXPECT_EQ(given.locks[0]->key_a_joints.front(), top.locks[0]->key_a_joints.front());  // lock 1: from the anchor
  const auto& j = given.locks[1]->key_a_joints;
  EXPECT_LT(j.front().y(), j.back().y());  // lock 2 rooted at its (lower) tip
  EXPECT_LT((j.front() - tip_a).norm(), 3.0);
  EXPECT_LT((given.locks[1]->key_b_joints.front() - tip_b).norm(), 3.0);

  IntervalPlan bad;
  p.roots = {{"1", 0, true, Vec2(5, 5)}};
  Status s = build_interval_plan(bad, a->cview(), b->cview(), 1, 5, p, cache);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("lockRoots: root (5, 5) of lock '1' is outside the lock in key frame 1"), std::string::npos)
      << s.message();
  p.roots = {{"1", 5, false, tip_a}};  // on lock 2 at key A, but given for key 5 and lock 1
  s = build_interval_plan(bad, a->cview(), b->cview(), 1, 5, p, cache);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("is outside the lock in key frame 5"), std::string::npos) << s.message();
  p.roots = {{"lock9", 0, true, tip_a}};
  s = build_interval_plan(bad, a->cview(), b->cview(), 1, 5, p, cache);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("lockRoots: no lock 'lock9'"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("their locks: 1, 2"), std::string::npos) << s.message();
}

// An anchor path: a still one is the constant anchor, bit for bit; a
// moving one moves the in-betweens; one of the wrong length is refused.
TEST(HairGlue, AnchorPathMovesTheBase) {
  auto a = draw_keys(hair_test::hanging()), b = draw_keys(hair_test::blown());
  hair::IntervalCache cache;
  HairParams p;
  p.auto_anchor = false;
  p.anchor = Vec2(81, 140);
  IntervalPlan fixed, still, moving;
  ASSERT_TRUE(build_interval_plan(fixed, a->cview(), b->cview(), 1, 5, p, cache));
  p.head_path.assign(5, p.anchor);
  ASSERT_TRUE(build_interval_plan(still, a->cview(), b->cview(), 1, 5, p, cache));
  p.head_path = {Vec2(81, 140), Vec2(91, 140), Vec2(101, 140), Vec2(91, 140), Vec2(81, 140)};
  ASSERT_TRUE(build_interval_plan(moving, a->cview(), b->cview(), 1, 5, p, cache));
  for (size_t l = 0; l < 2; ++l)
    for (int f = 0; f <= 4; ++f) {
      std::vector<Vec2> cf, cs, cm;
      ASSERT_TRUE(deformed_contour(cf, fixed, l, f));
      ASSERT_TRUE(deformed_contour(cs, still, l, f));
      ASSERT_TRUE(deformed_contour(cm, moving, l, f));
      EXPECT_EQ(cf, cs) << l << " " << f;
      double dx = 0;
      for (size_t i = 0; i < cf.size(); ++i) dx += (cm[i] - cf[i]).x() / double(cf.size());
      if (f == 2) {
        EXPECT_GT(dx, 5.0) << l;  // the head is 20 px right at frame 2
      }
      if (f == 0 || f == 4) {
        EXPECT_LT(std::abs(dx), 1e-6) << l;
      }
    }
  p.head_path.pop_back();
  IntervalPlan bad;
  const Status s = build_interval_plan(bad, a->cview(), b->cview(), 1, 5, p, cache);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("anchor: 4 positions for the 5 simulated frames"), std::string::npos) << s.message();
}

// Contour export: the keys' own outlines at the keys, the deformed mesh
// outline between; files in full-resolution pixels, y down; frame tokens;
// failures name the path.
TEST(HairGlue, ContoursForVectorPipelines) {
  auto a = draw_keys(hair_test::hanging()), b = draw_keys(hair_test::blown());
  hair::IntervalCache cache;
  HairParams p;
  IntervalPlan plan;
  ASSERT_TRUE(build_interval_plan(plan, a->cview(), b->cview(), 1, 5, p, cache));
  std::vector<LockContour> c0, c2, c4;
  ASSERT_TRUE(interval_contours(c0, plan, 0));
  ASSERT_TRUE(interval_contours(c2, plan, 2));
  ASSERT_TRUE(interval_contours(c4, plan, 4));
  ASSERT_EQ(c0.size(), 2u);
  EXPECT_EQ(c0[0].id, "1");
  EXPECT_EQ(c0[1].id, "2");
  std::vector<Vec2> d2;
  ASSERT_TRUE(deformed_contour(d2, plan, 1, 2));
  EXPECT_EQ(c2[1].points, d2);
  // At a key: every point of its outline lies just outside the key's ink
  // (the ink dilated by one), on the lock's own side.
  for (const auto& [contours, key] : {std::pair{&c0, a}, std::pair{&c4, b}})
    for (const LockContour& c : *contours)
      for (const Vec2& q : c.points) {
        double best = 1e9;
        for (int y = 0; y < key->bounds().y2; ++y)
          for (int x = 0; x < key->bounds().x2; ++x)
            if (key->pixel(x, y)[3] > 0) best = std::min(best, (Vec2(x + 0.5, y + 0.5) - q).norm());
        EXPECT_LT(best, 2.0) << c.id;
      }
  EXPECT_FALSE(interval_contours(c0, plan, 5));

  // Files: full-resolution pixels, origin top left, y down.
  const Roi frame(0, 0, 80, 72);  // a half-scale frame of 160x144
  const std::vector<LockContour> one{{"lock \"1\"", {Vec2(10, 72), Vec2(20, 62), Vec2(10, 52)}}};
  const std::string json = contours_json(one, frame, 0.5, 7, false);
  EXPECT_NE(json.find("\"width\": 160.000"), std::string::npos) << json;
  EXPECT_NE(json.find("{\"id\": \"lock \\\"1\\\"\", \"points\": [[20.000, 0.000], [40.000, 20.000], [20.000, 40.000]]}"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find("\"frame\": 7"), std::string::npos) << json;
  const std::string svg = contours_svg(one, frame, 0.5);
  EXPECT_NE(svg.find("id=\"lock &quot;1&quot;\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("d=\"M 20.000 0.000 L 40.000 20.000 L 20.000 40.000 Z\""), std::string::npos) << svg;

  std::string path;
  ASSERT_TRUE(frame_path(path, "out/c.####", 7, "contourExport"));
  EXPECT_EQ(path, "out/c.0007");
  ASSERT_TRUE(frame_path(path, "out/c_%03d_x", 12, "contourExport"));
  EXPECT_EQ(path, "out/c_012_x");
  ASSERT_TRUE(frame_path(path, "c.#", 1234, "contourExport"));
  EXPECT_EQ(path, "c.1234");
  EXPECT_FALSE(frame_path(path, "out/c", 7, "contourExport"));
  const Status two = frame_path(path, "o##/c.####", 7, "contourExport");
  ASSERT_FALSE(two);
  EXPECT_NE(two.message().find("contourExport: 'o##/c.####' needs one frame token"), std::string::npos) << two.message();

  const std::string dir = std::string(CELFX_TEST_OUT) + "/hair_glue_contours";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(write_file_atomically(dir + "/c.json", json));
  std::ifstream in(dir + "/c.json");
  const std::string back((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(back, json);
  size_t files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left
  const Status bad = write_file_atomically(dir + "/no/such/c.json", json);
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.message().find("cannot write '" + dir + "/no/such/c.json'"), std::string::npos) << bad.message();
}
// Roots as the animator draws them: a root given at a point pins the
// lock's first joint there at every in-between (the lock hangs from where
// it attaches to the head), and the automatic root is the contour point of
// the lock nearest the anchor (key B's the same place on B's lock).
TEST(HairGlue, RootsPinTheFirstJoint) {
  auto a = draw_keys(hair_test::hanging()), b = draw_keys(hair_test::blown());
  hair::IntervalCache cache;
  HairParams p;
  const Vec2 pin(58.5, 128.5);  // inside lock 1 near its top in both keys
  p.roots = {{"1", 0, true, pin}};
  IntervalPlan plan;
  ASSERT_TRUE(build_interval_plan(plan, a->cview(), b->cview(), 1, 13, p, cache));
  const auto& lock = *plan.locks[0];
  EXPECT_LT((lock.key_a_joints.front() - pin).norm(), 1e-9);
  EXPECT_LT((lock.key_b_joints.front() - pin).norm(), 1e-9);
  for (int f = 0; f <= plan.frames; ++f) {
    EXPECT_LT((lock.motion->joints[size_t(f)].front() - pin).norm(), 1.0) << "frame " << f;
    std::vector<Vec2> c;
    ASSERT_TRUE(deformed_contour(c, plan, 0, f));
    EXPECT_TRUE(simple(c)) << "frame " << f;
  }

  // Automatic: the point of the lock's edge nearest the anchor (placed on
  // the alpha's 0.5 line, half a pixel inside it: within half a pixel of
  // as near as the nearest boundary cell centre, and on the lock).
  HairParams q;
  q.auto_anchor = false;
  q.anchor = Vec2(40, 150);  // up and left of both locks
  IntervalPlan autop;
  ASSERT_TRUE(build_interval_plan(autop, a->cview(), b->cview(), 1, 13, q, cache));
  std::vector<KeyLock> locks;
  ASSERT_TRUE(split_locks(locks, a->cview(), 1));
  ASSERT_EQ(locks.size(), 2u);
  for (size_t l = 0; l < 2; ++l) {
    skeleton::Skeleton s;
    ASSERT_TRUE(skeleton::extract_skeleton(s, locks[l].mask.cview(), 0));
    double best = 1e9;
    for (const Vec2& c : s.contour) best = std::min(best, (c - q.anchor).norm());
    const Vec2 root = autop.locks[l]->key_a_joints.front();
    EXPECT_NEAR((root - q.anchor).norm(), best, 0.5) << l;
    const float* m = locks[l].mask.cview().pixel_checked(int(std::floor(root.x())), int(std::floor(root.y())));
    EXPECT_TRUE(m && m[0] > 0.5f) << l;
    for (int f = 0; f <= autop.frames; ++f) {
      std::vector<Vec2> c;
      ASSERT_TRUE(deformed_contour(c, autop, l, f));
      EXPECT_TRUE(simple(c)) << "lock " << l << " frame " << f;
    }
  }
}
