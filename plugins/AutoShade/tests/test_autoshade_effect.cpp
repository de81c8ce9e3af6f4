// SPDX-License-Identifier: Apache-2.0
// The AutoShade effect driven as a host drives it, without OFX: region
// actions read bounds only, tiles rendered concurrently from several threads
// give the frame's pixels, an abort leaves nothing stale, and changed inputs
// are solved again.
#include <gtest/gtest.h>

#include <atomic>
#include <cstring>
#include <map>
#include <thread>

#include "core/io/exr_io.h"
#include "plugins/AutoShade/schema.h"

using namespace celfx;
using namespace celfx::autoshade_node;

namespace {

const std::string kData = std::string(CELFX_TEST_DATA) + "/lineart/synthetic";

class FakeInputs : public Inputs {
 public:
  std::map<std::string, std::shared_ptr<Image>, std::less<>> clips;
  std::map<std::string, Roi, std::less<>> rods;  ///< overrides: a region smaller than the image given
  mutable std::atomic<int> fetches{0};

  bool connected(std::string_view clip) const override { return clips.count(clip) > 0; }
  std::optional<InputImage> fetch(std::string_view clip, double, const Roi&) const override {
    ++fetches;
    auto it = clips.find(clip);
    if (it == clips.end()) return std::nullopt;
    InputImage im;
    im.view = it->second->cview();
    im.holder = it->second;
    return im;
  }
  Roi region_of_definition(std::string_view clip, double) const override {
    if (auto r = rods.find(clip); r != rods.end()) return r->second;
    auto it = clips.find(clip);
    return it == clips.end() ? Roi() : it->second->bounds();
  }
  std::pair<double, double> frame_range(std::string_view) const override { return {0, 0}; }
};

// A PNG as premultiplied RGBA (8-bit values / 255; no colour conversion).
std::shared_ptr<Image> load(const std::string& name) {
  LayerSet s;
  Status st = read_layers(s, kData + "/" + name);
  EXPECT_TRUE(st.is_ok()) << st.message();
  const Layer* l = s.main();
  EXPECT_TRUE(l && l->image.nchannels() == 4);
  auto img = std::make_shared<Image>(image_copy(l->image.cview()));
  for (int y = img->bounds().y1; y < img->bounds().y2; ++y)
    for (int x = img->bounds().x1; x < img->bounds().x2; ++x) {
      float* p = img->pixel(x, y);
      for (int c = 0; c < 3; ++c) p[c] *= p[3];
    }
  return img;
}

ParamValues defaults(const EffectDesc& d) {
  ParamValues v;
  for (const ParamDesc& p : d.params) {
    ParamValues::Value value;
    value.v = p.default_value;
    value.s = p.default_string;
    v.set(p.name, value);
  }
  return v;
}

struct Fixture {
  EffectDesc desc = describe();
  ParamValues params = defaults(desc);
  FakeInputs inputs;
  // The glue is under test, not the model: the harmonic model (eq. 4.1)
  // solves many times faster (these tests solve eight times, under ASan
  // too); `default_model` keeps the node's default (eq. 4.2), whose nested
  // solves are the ones a data race would break.
  explicit Fixture(bool default_model = false) {
    inputs.clips[kSource] = load("tjunction_flats.png");
    inputs.clips[kLines] = load("tjunction_lines.png");
    if (default_model) return;
    ParamValues::Value h1;
    h1.v = {double(kModelHarmonic), 0, 0, 0};
    params.set(kModel, h1);
  }
  RenderContext context(const Roi& window, int nthreads) const {
    RenderContext ctx;
    ctx.params = &params;
    ctx.inputs = &inputs;
    ctx.nthreads = nthreads;
    ctx.window = window;
    return ctx;
  }
  Roi frame() const { return inputs.clips.at(kSource)->bounds(); }
};

int channels_of(const EffectDesc& d, const std::string& layer) {
  for (const OutputLayerDesc& o : d.outputs)
    if (o.name == layer) return int(o.channels.size());
  return 0;
}

std::map<std::string, Image> render_all(Effect& fx, const Fixture& f, int nthreads) {
  std::map<std::string, Image> out;
  for (const OutputLayerDesc& o : f.desc.outputs) {
    Image img(f.frame(), int(o.channels.size()));
    fx.render(f.context(f.frame(), nthreads), o.name, img.view());
    out.emplace(o.name, std::move(img));
  }
  return out;
}

bool same_pixels(const Image& a, ConstImageView b, const Roi& r) {
  for (int y = r.y1; y < r.y2; ++y)
    if (std::memcmp(a.pixel(r.x1, y), b.pixel(r.x1, y), size_t(r.width()) * size_t(a.nchannels()) * sizeof(float)))
      return false;
  return true;
}

}  // namespace

TEST(AutoShadeEffect, RegionActionsReadBoundsOnly) {
  Fixture f;
  auto fx = make_effect();
  const RenderContext ctx = f.context(Roi(10, 10, 20, 20), 1);
  EXPECT_EQ(fx->region_of_definition(ctx), f.frame());
  RoiMap rois{{kSource, Roi()}, {kLines, Roi()}, {kRamp, Roi()}};
  fx->regions_of_interest(ctx, ctx.window, rois);
  EXPECT_EQ(rois[kSource], f.frame()) << "the solve needs the whole frame";
  EXPECT_EQ(rois[kLines], f.frame());
  EXPECT_TRUE(rois[kRamp].empty()) << "unconnected";
  EXPECT_EQ(f.inputs.fetches.load(), 0) << "only render may fetch";
}

void concurrent_tiles_give_the_frames_pixels(const Fixture& f) {
  auto reference_fx = make_effect();
  const auto reference = render_all(*reference_fx, f, 1);
  const Image& n = reference.at(kNormalsLayer);
  double tilt = 0;
  for (int y = f.frame().y1; y < f.frame().y2; ++y)
    for (int x = f.frame().x1; x < f.frame().x2; ++x) tilt += 1.0 - n.pixel(x, y)[2];
  EXPECT_GT(tilt, 100.0) << "a surface was solved";

  // A fresh instance, four threads each rendering one quadrant of every
  // layer (in different orders), each render on two threads.
  auto fx = make_effect();
  const Roi fr = f.frame();
  const int mx = (fr.x1 + fr.x2) / 2, my = (fr.y1 + fr.y2) / 2;
  const Roi tiles[4] = {Roi(fr.x1, fr.y1, mx, my), Roi(mx, fr.y1, fr.x2, my), Roi(fr.x1, my, mx, fr.y2),
                        Roi(mx, my, fr.x2, fr.y2)};
  std::vector<std::string> layers;
  for (const OutputLayerDesc& o : f.desc.outputs) layers.push_back(o.name);
  std::atomic<int> mismatches{0}, errors{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (size_t i = 0; i < layers.size(); ++i) {
        const std::string& layer = layers[(i + size_t(t)) % layers.size()];
        Image tile(tiles[t], channels_of(f.desc, layer));
        try {
          fx->render(f.context(tiles[t], 2), layer, tile.view());
        } catch (const std::exception&) {
          ++errors;
          continue;
        }
        if (!same_pixels(tile, reference.at(layer).cview(), tiles[t])) ++mismatches;
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(errors.load(), 0);
  EXPECT_EQ(mismatches.load(), 0) << "tiles on any thread count equal the whole frame on one";
}

TEST(AutoShadeEffect, ConcurrentTilesGiveTheFramesPixels) { concurrent_tiles_give_the_frames_pixels(Fixture()); }

TEST(AutoShadeEffect, ConcurrentTilesGiveTheFramesPixelsWithTheDefaultModel) {
  const Fixture f(true);
  ASSERT_EQ(int(f.params.at(kModel).v[0]), int(kModelDivergenceFree)) << "the node's default model is eq. 4.2";
  concurrent_tiles_give_the_frames_pixels(f);
}

TEST(AutoShadeEffect, AbortThrowsAndLeavesNothingStale) {
  Fixture f;
  auto reference_fx = make_effect();
  Image reference(f.frame(), 4);
  reference_fx->render(f.context(f.frame(), 1), kShadedLayer, reference.view());

  auto fx = make_effect();
  Image img(f.frame(), 4);
  RenderContext ctx = f.context(f.frame(), 1);
  ctx.aborted = [] { return true; };
  try {
    fx->render(ctx, kShadedLayer, img.view());
    FAIL() << "an aborted render must not complete";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), StatusCode::Aborted) << e.what();
  }
  fx->render(f.context(f.frame(), 1), kShadedLayer, img.view());
  EXPECT_TRUE(same_pixels(img, reference.cview(), f.frame()));
}

TEST(AutoShadeEffect, ChangedInputsAreSolvedAgain) {
  Fixture f;
  auto fx = make_effect();
  Image before(f.frame(), 3), after(f.frame(), 3);
  fx->render(f.context(f.frame(), 1), kNormalsLayer, before.view());
  // Same instance, the disc's outline erased from the Lines.
  auto lines = std::make_shared<Image>(f.frame(), 4);
  f.inputs.clips[kLines] = lines;
  fx->render(f.context(f.frame(), 1), kNormalsLayer, after.view());
  EXPECT_FALSE(same_pixels(before, after.cview(), f.frame()));
  // And a parameter of the geometry.
  Image steeper(f.frame(), 3);
  ParamValues::Value m;
  m.v = {4, 0, 0, 0};
  f.params.set(kMagnitude, m);
  fx->render(f.context(f.frame(), 1), kNormalsLayer, steeper.view());
  EXPECT_FALSE(same_pixels(after, steeper.cview(), f.frame()));
}

TEST(AutoShadeEffect, BadInputNamesTheClip) {
  Fixture f;
  f.inputs.clips[kHair] = std::make_shared<Image>(Roi(0, 0, 8, 8), 4);
  auto fx = make_effect();
  Image img(f.frame(), 4);
  try {
    fx->render(f.context(f.frame(), 1), kShadedLayer, img.view());
    FAIL() << "a Hair clip of another size must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), StatusCode::BadInput);
    EXPECT_NE(std::string(e.what()).find("Hair"), std::string::npos) << e.what();
  }
}

TEST(AutoShadeEffect, ImagesLargerThanAskedAreSeenOverTheFrame) {
  Fixture f;
  auto reference_fx = make_effect();
  Image reference(f.frame(), 4);
  reference_fx->render(f.context(f.frame(), 1), kShadedLayer, reference.view());
  // The host hands over Lines with 8 more pixels on every side (its region
  // of definition is still the frame).
  const Image& lines = *f.inputs.clips[kLines];
  auto padded = std::make_shared<Image>(f.frame().expanded(8), 4);
  for (int y = f.frame().y1; y < f.frame().y2; ++y)
    for (int x = f.frame().x1; x < f.frame().x2; ++x)
      for (int c = 0; c < 4; ++c) padded->pixel(x, y)[c] = lines.pixel(x, y)[c];
  padded->pixel(f.frame().x1 - 4, f.frame().y1 - 4)[3] = 1;  // outside the frame: ignored
  f.inputs.clips[kLines] = padded;
  f.inputs.rods[kLines] = f.frame();
  auto fx = make_effect();
  Image img(f.frame(), 4);
  fx->render(f.context(f.frame(), 1), kShadedLayer, img.view());
  EXPECT_TRUE(same_pixels(img, reference.cview(), f.frame()));
}
