// SPDX-License-Identifier: Apache-2.0
// The plugin-side OFX adapter, driven through the real host (celfx::host)
// on the test bundle CelfxAdapterTest (probe.h describes its effects).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cfloat>
#include <mutex>
#include <thread>

#include "celfx_ofx/celfx_protocol.h"
#include "celfx_ofx/ofx.h"
#include "core/effect/effect.h"
#include "ofx_support/host/host.h"
#include "tests/ofx/adapter/probe.h"

namespace {

using namespace celfx;
using namespace celfx::host;

constexpr const char* kFilter = "OfxImageEffectContextFilter";
constexpr const char* kGeneral = "OfxImageEffectContextGeneral";

class Adapter : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    cache_ = new PluginCache;
    cache_->add_bundle(CELFX_ADAPTER_TEST_BUNDLE);
  }
  static void TearDownTestSuite() {
    delete cache_;
    cache_ = nullptr;
  }

  static Plugin& probe() {
    Plugin* p = cache_->find(probe::kProbeId);
    if (!p) throw std::runtime_error("probe plugin not loaded");
    return *p;
  }
  static const EffectDescriptor& descriptor(const std::string& context = kGeneral) {
    return *probe().describe(context).value();
  }
  static const ParamInfo& param(const std::string& name) {
    const ParamInfo* p = descriptor().find_param(name);
    if (!p) throw std::runtime_error("no parameter " + name);
    return *p;
  }

  /// A probe instance with a 16x12 Source whose pixels encode their position.
  static std::unique_ptr<Instance> instance(const std::string& context = kGeneral, bool connect = true) {
    auto inst = probe().create_instance(context);
    auto fx = std::move(inst.value());
    if (connect) {
      EXPECT_TRUE(fx->connect("Source", ClipSource::still(source_image(), 0, 20)).is_ok());
    }
    return fx;
  }

  static std::shared_ptr<const Image> source_image() {
    auto im = std::make_shared<Image>(Roi(0, 0, 16, 12), 4);
    for (int y = 0; y < 12; ++y)
      for (int x = 0; x < 16; ++x) {
        float* p = im->pixel(x, y);
        p[0] = float(x) / 16.0f;
        p[1] = float(y) / 12.0f;
        p[2] = 0.5f;
        p[3] = 0.75f;
      }
    return im;
  }

  static Image render(Instance& fx, const Roi& window, double time = 0, double scale = 1) {
    Image out(window, 4);
    ActionResult r = fx.render(time, scale, window, out.view());
    EXPECT_TRUE(r.ok()) << r.status().message();
    return out;
  }

  static std::vector<Message> plugin_errors(const Instance& fx) {
    std::vector<Message> errors;
    for (const Message& m : fx.messages())
      if (!m.from_host && m.type == MessageType::Error) errors.push_back(m);
    return errors;
  }

  static PluginCache* cache_;
};

PluginCache* Adapter::cache_ = nullptr;

// --- the bundle and the describe actions -------------------------------------

TEST_F(Adapter, BundlePublishesItsEffectsAndRejectsAnInvalidDescription) {
  EXPECT_NE(cache_->find(probe::kProbeId), nullptr);
  EXPECT_NE(cache_->find(probe::kNoCreateId), nullptr);
  // The invalid description fails kOfxActionDescribe with validate()'s text.
  EXPECT_EQ(cache_->find(probe::kBrokenId), nullptr);
  std::string all;
  for (const auto& d : cache_->diagnostics()) all += d + "\n";
  EXPECT_NE(all.find("declares no output layer"), std::string::npos) << all;
}

TEST_F(Adapter, DescribeSetsTheEffectProperties) {
  const PluginInfo& info = probe().info();
  EXPECT_EQ(info.label, "AdapterProbe");
  EXPECT_EQ(info.group, "celfx/Test");
  EXPECT_EQ(info.description, "Exercises every part of the OFX adapter.");
  EXPECT_EQ(info.version_major, 2u);
  EXPECT_EQ(info.version_minor, 3u);
  EXPECT_EQ(info.contexts, (std::vector<std::string>{kFilter, kGeneral}));

  const EffectDescriptor& d = descriptor();
  EXPECT_EQ(d.pixel_depths, std::vector<std::string>{kOfxBitDepthFloat});
  EXPECT_EQ(d.thread_safety, kOfxImageEffectRenderFullySafe);
  EXPECT_FALSE(d.host_frame_threading);
  EXPECT_FALSE(d.single_instance);
  EXPECT_TRUE(d.supports_tiles);
  EXPECT_TRUE(d.supports_multi_resolution);
  EXPECT_TRUE(d.temporal_clip_access);
  EXPECT_FALSE(d.supports_multiple_clip_depths);
  EXPECT_EQ(d.sequential_render, 2);
  EXPECT_EQ(d.grouping, "celfx/Test");
}

TEST_F(Adapter, DescribeInContextDefinesTheClipsSourceFirst) {
  for (const char* context : {kGeneral, kFilter}) {
    const EffectDescriptor& d = descriptor(context);
    ASSERT_EQ(d.clips.size(), 3u) << context;
    EXPECT_EQ(d.clips[0].name, "Source");
    EXPECT_EQ(d.clips[1].name, "Matte");
    EXPECT_EQ(d.clips[2].name, "Output");
    EXPECT_FALSE(d.clips[0].optional);
    EXPECT_TRUE(d.clips[0].temporal);
    EXPECT_EQ(d.clips[0].components, std::vector<std::string>{kOfxImageComponentRGBA});
    EXPECT_TRUE(d.clips[1].optional);
    EXPECT_TRUE(d.clips[1].is_mask);
    EXPECT_FALSE(d.clips[1].temporal);
    EXPECT_EQ(d.clips[1].components, std::vector<std::string>{kOfxImageComponentAlpha});
    EXPECT_EQ(d.clips[2].components, std::vector<std::string>{kOfxImageComponentRGBA});
  }
}

struct ExpectedParam {
  const char* name;
  const char* type;
  std::vector<double> def;
  const char* page;
};

TEST_F(Adapter, EveryParamDescHasItsOfxTypeDefaultAndPage) {
  const std::vector<ExpectedParam> expected = {
      {probe::kGain, kOfxParamTypeDouble, {1}, "Controls"},
      {probe::kCount, kOfxParamTypeInteger, {3}, "Controls"},
      {probe::kInvert, kOfxParamTypeBoolean, {0}, "Controls"},
      {probe::kMode, kOfxParamTypeChoice, {1}, "Controls"},
      {probe::kOffset, kOfxParamTypeDouble2D, {0, 0}, "Controls"},
      {probe::kRadius, kOfxParamTypeDouble, {10}, "Controls"},
      {probe::kVector, kOfxParamTypeDouble3D, {1, 2, 3}, "Controls"},
      {probe::kTint, kOfxParamTypeRGB, {0.5, 0.25, 1}, "Controls"},
      {probe::kColor, kOfxParamTypeRGBA, {0.1, 0.2, 0.3, 0.4}, "Controls"},
      {probe::kText, kOfxParamTypeString, {}, "Controls"},
      {probe::kPath, kOfxParamTypeString, {}, "Controls"},
      {probe::kMargin, kOfxParamTypeInteger, {2}, "Advanced"},
      {probe::kIdentity, kOfxParamTypeBoolean, {0}, "Advanced"},
      {probe::kFail, kOfxParamTypeChoice, {0}, "Advanced"},
      {probe::kExplode, kOfxParamTypeBoolean, {0}, "Advanced"},
  };
  for (const auto& e : expected) {
    SCOPED_TRACE(e.name);
    const ParamInfo& p = param(e.name);
    EXPECT_EQ(p.type, e.type);
    EXPECT_EQ(p.script_name, e.name);
    EXPECT_EQ(p.page, e.page);
    EXPECT_FALSE(p.label.empty());
    for (size_t i = 0; i < e.def.size(); ++i) EXPECT_DOUBLE_EQ(p.default_value[i], e.def[i]) << i;
  }
  EXPECT_EQ(param(probe::kText).default_string, "hello");
  EXPECT_EQ(param(probe::kText).string_mode, kOfxParamStringIsSingleLine);
  EXPECT_EQ(param(probe::kPath).string_mode, kOfxParamStringIsFilePath);
  EXPECT_EQ(param(probe::kMode).options, (std::vector<std::string>{"add", "multiply", "screen"}));
  EXPECT_EQ(param(probe::kGain).hint, "Multiplies the source");
  EXPECT_EQ(param(probe::kGain).label, "Gain");
  EXPECT_TRUE(param(probe::kGain).animates);
  EXPECT_FALSE(param(probe::kFail).animates);
  EXPECT_TRUE(param(probe::kExplode).secret);
  EXPECT_FALSE(param(probe::kGain).secret);
}

TEST_F(Adapter, RangesAndDisplayRangesAreDeclared) {
  const ParamInfo& gain = param(probe::kGain);
  ASSERT_TRUE(gain.has_range);
  EXPECT_EQ(gain.min[0], 0);
  EXPECT_EQ(gain.max[0], 10);
  EXPECT_EQ(gain.display_min[0], 0);
  EXPECT_EQ(gain.display_max[0], 4);
  const ParamInfo& count = param(probe::kCount);
  EXPECT_EQ(count.min[0], 0);
  EXPECT_EQ(count.max[0], 10);
  const ParamInfo& radius = param(probe::kRadius);
  EXPECT_EQ(radius.min[0], 0);
  EXPECT_EQ(radius.max[0], 1000);
  // Unrestricted: the host's own defaults stay (unbounded for a Double3D).
  EXPECT_EQ(param(probe::kVector).min[0], -DBL_MAX);
  EXPECT_EQ(param(probe::kVector).max[2], DBL_MAX);
}

TEST_F(Adapter, SpatialParamsAreCanonicalCoordinates) {
  EXPECT_EQ(param(probe::kRadius).double_type, kOfxParamDoubleTypeX);
  EXPECT_EQ(param(probe::kOffset).double_type, kOfxParamDoubleTypeXYAbsolute);
  EXPECT_EQ(param(probe::kGain).double_type, kOfxParamDoubleTypePlain);
}

TEST_F(Adapter, OutputLayerChoiceAndSpecStringAreAlwaysThere) {
  const ParamInfo& layer = param(kCelfxParamOutputLayer);
  EXPECT_EQ(layer.type, kOfxParamTypeChoice);
  EXPECT_EQ(layer.options, (std::vector<std::string>{"rgba", "Info", "matte"}));
  EXPECT_EQ(layer.default_value[0], 1);  // EffectDesc::default_output
  EXPECT_EQ(layer.page, "Controls");
  EXPECT_FALSE(layer.secret);

  const ParamInfo& spec = param(kCelfxParamOutputLayers);
  EXPECT_EQ(spec.type, kOfxParamTypeString);
  EXPECT_EQ(spec.default_string, "rgba:R,G,B,A;info:X,Y,Z;matte:A");
  EXPECT_TRUE(spec.secret);
  EXPECT_FALSE(spec.animates);

  // An effect with a single layer gets them too.
  Plugin* one = cache_->find(probe::kNoCreateId);
  ASSERT_NE(one, nullptr);
  const EffectDescriptor& d = *one->describe().value();
  ASSERT_NE(d.find_param(kCelfxParamOutputLayer), nullptr);
  EXPECT_EQ(d.find_param(kCelfxParamOutputLayer)->options, std::vector<std::string>{"rgba"});
  ASSERT_NE(d.find_param(kCelfxParamOutputLayers), nullptr);
  EXPECT_EQ(d.find_param(kCelfxParamOutputLayers)->default_string, "rgba:R,G,B,A");
}

TEST_F(Adapter, OnePageParamPerPageListsItsChildrenInOrder) {
  std::vector<const ParamInfo*> pages;
  for (const auto& p : descriptor().params)
    if (p.type == kOfxParamTypePage) pages.push_back(&p);
  ASSERT_EQ(pages.size(), 2u);
  EXPECT_EQ(pages[0]->name, "Controls");
  EXPECT_EQ(pages[0]->label, "Controls");
  EXPECT_EQ(pages[0]->children,
            (std::vector<std::string>{kCelfxParamOutputLayer, probe::kGain, probe::kCount, probe::kInvert, probe::kMode,
                                      probe::kOffset, probe::kRadius, probe::kVector, probe::kTint, probe::kColor,
                                      probe::kText, probe::kPath, kCelfxParamOutputLayers}));
  EXPECT_EQ(pages[1]->name, "Advanced");
  EXPECT_EQ(pages[1]->children,
            (std::vector<std::string>{probe::kMargin, probe::kIdentity, probe::kFail, probe::kExplode}));
}

TEST_F(Adapter, TheHostHasNothingToWarnAbout) {
  auto fx = instance();
  (void)render(*fx, Roi(0, 0, 16, 12));
  for (const auto& m : probe().messages()) ADD_FAILURE() << "describe: " << m.text;
  for (const auto& m : fx->messages())
    if (m.type != MessageType::Log) ADD_FAILURE() << "instance: " << m.text;  // logs say what ran
}

// --- render --------------------------------------------------------------------

TEST_F(Adapter, DefaultLayerIsRenderedPackedWithOpaqueAlpha) {
  auto fx = instance();
  Image out = render(*fx, Roi(0, 0, 16, 12));
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) {
      const float* p = out.pixel(x, y);
      ASSERT_EQ(p[0], 10.0f);    // radius
      ASSERT_EQ(p[1], 0.0f);     // offset.x
      ASSERT_EQ(p[2], 1003.0f);  // count 3 + mode 1 * 1000
      ASSERT_EQ(p[3], 1.0f);     // a 3-channel layer shows opaque
    }
}

TEST_F(Adapter, RgbaLayerRendersInPlaceFromTheSource) {
  auto fx = instance();
  ASSERT_TRUE(fx->set_value(kCelfxParamOutputLayer, 0).is_ok());
  ASSERT_TRUE(fx->set_value(probe::kGain, 2.0).is_ok());
  const Roi window(3, 2, 11, 9);
  Image out = render(*fx, window);
  for (int y = window.y1; y < window.y2; ++y)
    for (int x = window.x1; x < window.x2; ++x) {
      const float* p = out.pixel(x, y);
      EXPECT_FLOAT_EQ(p[0], 2.0f * float(x) / 16.0f);
      EXPECT_FLOAT_EQ(p[1], 2.0f * float(y) / 12.0f);
      EXPECT_FLOAT_EQ(p[2], 1.0f);
      EXPECT_FLOAT_EQ(p[3], 0.75f);
    }
}

TEST_F(Adapter, OneChannelLayerGoesToRedWithOpaqueAlpha) {
  auto fx = instance();
  ASSERT_TRUE(fx->set_value(kCelfxParamOutputLayer, 2).is_ok());
  Image out = render(*fx, Roi(0, 0, 4, 4));
  EXPECT_EQ(out.pixel(1, 1)[0], 0.25f);  // no Matte connected
  EXPECT_EQ(out.pixel(1, 1)[1], 0.0f);
  EXPECT_EQ(out.pixel(1, 1)[2], 0.0f);
  EXPECT_EQ(out.pixel(1, 1)[3], 1.0f);

  auto matte = std::make_shared<Image>(Roi(0, 0, 16, 12), 1);
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 16; ++x) matte->pixel(x, y)[0] = float(x + y) / 32.0f;
  ASSERT_TRUE(fx->connect("Matte", ClipSource::still(matte, 0, 20)).is_ok());
  out = render(*fx, Roi(0, 0, 4, 4));
  EXPECT_EQ(out.pixel(3, 2)[0], 5.0f / 32.0f);
  EXPECT_EQ(out.pixel(3, 2)[3], 1.0f);
}

TEST_F(Adapter, SpatialParamsAreScaledByTheRenderScale) {
  auto fx = instance();
  ASSERT_TRUE(fx->set_value(probe::kRadius, 10.0).is_ok());
  ASSERT_TRUE(fx->set_value(probe::kOffset, {8.0, 4.0}).is_ok());
  Image full = render(*fx, Roi(0, 0, 4, 4), 0, 1.0);
  EXPECT_EQ(full.pixel(0, 0)[0], 10.0f);
  EXPECT_EQ(full.pixel(0, 0)[1], 8.0f);
  Image half = render(*fx, Roi(0, 0, 4, 4), 0, 0.5);
  EXPECT_EQ(half.pixel(0, 0)[0], 5.0f);
  EXPECT_EQ(half.pixel(0, 0)[1], 4.0f);
  EXPECT_EQ(half.pixel(0, 0)[2], 1003.0f);  // not spatial: unscaled
}

TEST_F(Adapter, ParamsAreReadAtTheRenderedTime) {
  auto fx = instance();
  ASSERT_TRUE(fx->set_key(probe::kCount, 0, 1).is_ok());
  ASSERT_TRUE(fx->set_key(probe::kCount, 10, 5).is_ok());
  ASSERT_TRUE(fx->set_value(probe::kInvert, true).is_ok());
  EXPECT_EQ(render(*fx, Roi(0, 0, 2, 2), 0).pixel(0, 0)[2], 1101.0f);
  EXPECT_EQ(render(*fx, Roi(0, 0, 2, 2), 10).pixel(0, 0)[2], 1105.0f);
}

TEST_F(Adapter, HostImageLayoutsAreWrappedWithoutMistakes) {
  std::vector<ImageLayout> layouts(4);
  layouts[1].bounds = ImageLayout::Bounds::Whole;
  layouts[2].margin = 3;
  layouts[2].row_padding = 12;
  layouts[3].top_down = true;
  layouts[3].row_padding = 4;
  for (size_t i = 0; i < layouts.size(); ++i) {
    SCOPED_TRACE("layout " + std::to_string(i));
    auto fx = instance();
    fx->set_image_layout(layouts[i]);
    ASSERT_TRUE(fx->set_value(kCelfxParamOutputLayer, 0).is_ok());
    const Roi window(5, 3, 13, 10);
    Image out = render(*fx, window);
    for (int y = window.y1; y < window.y2; ++y)
      for (int x = window.x1; x < window.x2; ++x) {
        ASSERT_FLOAT_EQ(out.pixel(x, y)[0], float(x) / 16.0f) << x << "," << y;
        ASSERT_FLOAT_EQ(out.pixel(x, y)[1], float(y) / 12.0f) << x << "," << y;
      }
  }
}

TEST_F(Adapter, FilterContextRenders) {
  auto fx = instance(kFilter);
  ASSERT_TRUE(fx->set_value(kCelfxParamOutputLayer, 0).is_ok());
  Image out = render(*fx, Roi(0, 0, 16, 12));
  EXPECT_FLOAT_EQ(out.pixel(8, 6)[0], 0.5f);
}

TEST_F(Adapter, ConcurrentRendersOfOneInstance) {
  auto fx = instance();
  ASSERT_TRUE(fx->set_value(kCelfxParamOutputLayer, 0).is_ok());
  std::atomic<int> bad{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 10; ++i) {
        const Roi window(4 * t, 0, 4 * t + 4, 12);
        Image out(window, 4);
        if (!fx->render(0, 1.0, window, out.view()).ok()) ++bad;
        for (int y = 0; y < 12; ++y)
          for (int x = window.x1; x < window.x2; ++x)
            if (out.pixel(x, y)[0] != float(x) / 16.0f) ++bad;
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(bad.load(), 0);
}

// --- the exception firewall ------------------------------------------------------

struct FailCase {
  probe::Fail mode;
  int status;
  const char* text;  ///< expected in the posted error, nullptr for none
};

TEST_F(Adapter, EveryExceptionBecomesAnOfxStatusAndAMessage) {
  const std::vector<FailCase> cases = {
      {probe::kCelfxError, kOfxStatFailed, probe::kErrorText},
      {probe::kBadInput, kOfxStatFailed, probe::kErrorText},
      {probe::kBadAlloc, kOfxStatErrMemory, "out of memory"},
      {probe::kStdError, kOfxStatFailed, probe::kStdErrorText},
      {probe::kUnknown, kOfxStatFailed, "unknown exception"},
      {probe::kAborted, kOfxStatFailed, nullptr},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE("fail mode " + std::to_string(c.mode));
    auto fx = instance();
    ASSERT_TRUE(fx->set_value(probe::kFail, int(c.mode)).is_ok());
    Image out(Roi(0, 0, 4, 4), 4);
    ActionResult r = fx->render(0, 1.0, out.bounds(), out.view());
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(r.ofx_status(), c.status);
    auto errors = plugin_errors(*fx);
    if (!c.text) {
      EXPECT_TRUE(errors.empty()) << errors.front().text;
      continue;
    }
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_NE(errors[0].text.find(c.text), std::string::npos) << errors[0].text;
    EXPECT_NE(errors[0].text.find("AdapterProbe"), std::string::npos) << errors[0].text;
    // The instance survives: the next render works.
    ASSERT_TRUE(fx->set_value(probe::kFail, int(probe::kNone)).is_ok());
    EXPECT_TRUE(fx->render(0, 1.0, out.bounds(), out.view()).ok());
  }
}

TEST_F(Adapter, AbortIsObservedByTheEffect) {
  auto fx = instance();
  fx->request_abort();
  Image out(Roi(0, 0, 4, 4), 4);
  ActionResult r = fx->render(0, 1.0, out.bounds(), out.view());
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.ofx_status(), kOfxStatFailed);
  EXPECT_TRUE(plugin_errors(*fx).empty());  // an abort is no error
  fx->clear_abort();
  EXPECT_TRUE(fx->render(0, 1.0, out.bounds(), out.view()).ok());
}

TEST_F(Adapter, ProgressGoesThroughTheProgressSuite) {
  auto fx = instance();
  std::mutex m;
  std::vector<double> fractions;
  std::string label;
  fx->set_progress_callback([&](double f, const std::string& l) {
    std::lock_guard<std::mutex> lock(m);
    fractions.push_back(f);
    label = l;
  });
  ASSERT_TRUE(fx->set_value(probe::kFail, int(probe::kProgress)).is_ok());
  (void)render(*fx, Roi(0, 0, 4, 4));
  std::lock_guard<std::mutex> lock(m);
  ASSERT_GE(fractions.size(), 2u);
  EXPECT_NE(std::find(fractions.begin(), fractions.end(), 0.5), fractions.end());
  EXPECT_NE(std::find(fractions.begin(), fractions.end(), 1.0), fractions.end());
  EXPECT_EQ(label, "AdapterProbe");
}

TEST_F(Adapter, CreateInstanceFailureIsReported) {
  Plugin* p = cache_->find(probe::kNoCreateId);
  ASSERT_NE(p, nullptr);
  auto inst = p->create_instance();
  EXPECT_FALSE(inst.ok());
  EXPECT_NE(inst.status().message().find("probe: cannot create"), std::string::npos) << inst.status().message();
}

// --- regions, frames, identity, preferences, sequences, changes -------------------

TEST_F(Adapter, RegionOfDefinitionRoundTripsThroughCanonicalCoordinates) {
  auto fx = instance();
  EXPECT_EQ(fx->region_of_definition(0, 1.0).value(), Roi(-2, -2, 18, 14));
  // At scale 0.5 the Source is 8x6 pixels and the margin 1 pixel.
  EXPECT_EQ(fx->region_of_definition(0, 0.5).value(), Roi(-1, -1, 9, 7));
  EXPECT_EQ(fx->region_of_definition_canonical(0, 0.5).value(), (RectD{-2, -2, 18, 14}));

  auto bare = instance(kGeneral, false);
  EXPECT_EQ(bare->region_of_definition(0, 1.0).value(), Roi(0, 0, 64, 48));
  EXPECT_EQ(bare->region_of_definition_canonical(0, 0.5).value(), (RectD{0, 0, 128, 96}));
}

TEST_F(Adapter, RegionsOfInterestForConnectedClips) {
  auto fx = instance();
  RoiMap rois = fx->regions_of_interest(0, 1.0, Roi(2, 2, 10, 8)).value();
  ASSERT_TRUE(rois.count("Source"));
  EXPECT_EQ(rois["Source"], Roi(0, 0, 12, 10));

  ASSERT_TRUE(fx->connect("Matte", ClipSource::still(std::make_shared<Image>(Roi(0, 0, 16, 12), 1))).is_ok());
  rois = fx->regions_of_interest(0, 0.5, Roi(1, 1, 5, 4)).value();
  EXPECT_EQ(rois["Source"], Roi(0, 0, 6, 5));
  EXPECT_EQ(rois["Matte"], Roi(1, 1, 5, 4));
}

TEST_F(Adapter, FramesNeededAreFlattenedRanges) {
  auto fx = instance();
  ASSERT_TRUE(fx->connect("Matte", ClipSource::still(std::make_shared<Image>(Roi(0, 0, 16, 12), 1), 0, 20)).is_ok());
  FramesMap frames = fx->frames_needed(5).value();
  EXPECT_EQ(frames["Source"], (std::vector<std::pair<double, double>>{{4, 6}}));
  EXPECT_EQ(frames["Matte"], (std::vector<std::pair<double, double>>{{5, 5}, {10, 10}}));
}

TEST_F(Adapter, IdentityNamesTheClipAndTime) {
  auto fx = instance();
  auto none = fx->is_identity(3, 1.0, Roi(0, 0, 16, 12));
  ASSERT_TRUE(none.ok()) << none.status().message();
  EXPECT_FALSE(none.value().has_value());
  ASSERT_TRUE(fx->set_value(probe::kIdentity, true).is_ok());
  auto id = fx->is_identity(3, 1.0, Roi(0, 0, 16, 12)).value();
  ASSERT_TRUE(id.has_value());
  EXPECT_EQ(id->clip, "Source");
  EXPECT_EQ(id->time, 5.0);
}

TEST_F(Adapter, ClipPreferencesAskForFloatAndTheDeclaredComponents) {
  auto fx = instance();
  ClipPreferences prefs = fx->clip_preferences().value();
  EXPECT_EQ(prefs.clips["Output"].components, kOfxImageComponentRGBA);
  EXPECT_EQ(prefs.clips["Output"].depth, kOfxBitDepthFloat);
  EXPECT_EQ(prefs.clips["Source"].components, kOfxImageComponentRGBA);
  EXPECT_EQ(prefs.clips["Matte"].components, kOfxImageComponentAlpha);
  EXPECT_EQ(prefs.output_premultiplication, kOfxImagePreMultiplied);
  EXPECT_TRUE(prefs.frame_varying);
}

TEST_F(Adapter, SequenceRenderActionsReachTheEffect) {
  auto fx = instance();
  EXPECT_TRUE(fx->begin_sequence(0, 10).ok());
  EXPECT_TRUE(fx->end_sequence(0, 10).ok());
  ActionResult bad = fx->begin_sequence(5, 1);
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.ofx_status(), kOfxStatFailed);
  EXPECT_NE(bad.status().message().find("probe: bad sequence 5..1"), std::string::npos) << bad.status().message();
}

TEST_F(Adapter, InstanceChangedPassesTheParamNameAndValues) {
  auto fx = instance();
  EXPECT_TRUE(fx->instance_changed(probe::kGain).ok());
  ASSERT_TRUE(fx->set_value(probe::kGain, 3.0).is_ok());
  ActionResult r = fx->instance_changed(probe::kExplode);
  EXPECT_FALSE(r.ok());
  auto errors = plugin_errors(*fx);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].text.find("probe: changed(explode) with gain 3"), std::string::npos) << errors[0].text;
}

}  // namespace

// --- multi-plane (docs/multiplane.md) -------------------------------------------

namespace {

std::shared_ptr<const Image> constant(const Roi& r, int nc, float v) {
  auto im = std::make_shared<Image>(r, nc);
  for (int y = r.y1; y < r.y2; ++y)
    for (int x = r.x1; x < r.x2; ++x)
      for (int c = 0; c < nc; ++c) im->pixel(x, y)[c] = v + 0.01f * float(c);
  return im;
}

// Every pixel of the first n channels equal.
void expect_same(ConstImageView a, ConstImageView b, int n, const std::string& what) {
  ASSERT_EQ(a.bounds(), b.bounds()) << what;
  int bad = 0;
  for (int y = a.bounds().y1; y < a.bounds().y2; ++y)
    for (int x = a.bounds().x1; x < a.bounds().x2; ++x)
      for (int c = 0; c < n; ++c) bad += a.pixel(x, y)[c] != b.pixel(x, y)[c] ? 1 : 0;
  EXPECT_EQ(bad, 0) << what;
}

}  // namespace

TEST_F(Adapter, MultiPlanarDeclaresEveryLayerAsAPlane) {
  auto fx = instance();
  EXPECT_TRUE(descriptor().multi_planar);
  EXPECT_EQ(descriptor().pass_through_components, 1);
  auto comps = fx->clip_components(0);
  ASSERT_TRUE(comps.ok()) << comps.status().message();
  const auto& out = comps.value().at("Output");
  ASSERT_EQ(out.size(), 4u);  // colour, then every layer
  EXPECT_EQ(out[0].name, "");
  EXPECT_EQ(out[1].name, "rgba");
  EXPECT_EQ(out[2].name, "info");
  EXPECT_EQ(out[2].channels, (std::vector<std::string>{"X", "Y", "Z"}));
  EXPECT_EQ(out[3].name, "matte");
  EXPECT_EQ(out[3].channels, (std::vector<std::string>{"A"}));
}

TEST_F(Adapter, OneRenderActionGivesEveryLayerWithThePixelsOfTheFallback) {
  const Roi w(0, 0, 16, 12);
  auto fx = instance();
  Image rgba(w, 4), info(w, 3), matte(w, 1);
  const uint64_t before = fx->render_count();
  ActionResult r = fx->render_planes(0, 1.0, w, {{"rgba", rgba.view()}, {"info", info.view()}, {"matte", matte.view()}});
  ASSERT_TRUE(r.ok()) << r.status().message();
  EXPECT_EQ(fx->render_count() - before, 1u);

  // Without the extension: the Output Layer choice, one render per layer.
  auto plain = instance();
  plain->set_multiplane(false);
  const std::pair<int, const Image*> layers[] = {{0, &rgba}, {1, &info}, {2, &matte}};
  for (const auto& [index, planes_image] : layers) {
    ASSERT_TRUE(plain->set_value(kCelfxParamOutputLayer, index).is_ok());
    Image one = render(*plain, w);
    expect_same(one.cview(), planes_image->cview(), planes_image->nchannels(), "layer " + std::to_string(index));
  }
  // The colour plane alone is the chosen layer, as without the extension.
  Image colour(w, 4);
  ASSERT_TRUE(fx->render_planes(0, 1.0, w, {{"", colour.view()}}).ok());
  ASSERT_TRUE(plain->set_value(kCelfxParamOutputLayer, 1).is_ok());
  expect_same(colour.cview(), render(*plain, w).cview(), 4, "colour plane");
}

TEST_F(Adapter, AnUndeclaredPlaneIsAClearFailure) {
  const Roi w(0, 0, 16, 12);
  auto fx = instance();
  Image img(w, 4), three(w, 4);
  ActionResult r = fx->render_planes(0, 1.0, w, {{"nope", img.view()}});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("'nope'"), std::string::npos) << r.status().message();
  r = fx->render_planes(0, 1.0, w, {{"info", three.view()}});  // 4 channels for a 3-channel plane
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("3 channels"), std::string::npos) << r.status().message();
  fx->set_multiplane(false);
  EXPECT_FALSE(fx->render_planes(0, 1.0, w, {{"rgba", img.view()}}).ok());
}

TEST_F(Adapter, ANodeReadsANamedLayerOfItsClipElseTheRgba) {
  const Roi w(0, 0, 16, 12);
  for (int nc = 1; nc <= 4; ++nc) {
    auto fx = instance(kGeneral, false);
    ClipSource src = ClipSource::still(source_image(), 0, 20);
    const auto lines = constant(w, nc, 0.25f);
    src.planes = {{"Lines", std::vector<std::string>(size_t(nc), "Y")}};
    src.fetch = [lines, base = source_image()](double) -> std::optional<Frame> {
      Frame f{base, true, 1.0, {}};
      f.planes.push_back({{"Lines", std::vector<std::string>(size_t(lines->nchannels()), "Y")}, lines});
      return f;
    };
    ASSERT_TRUE(fx->connect("Source", src).is_ok());
    auto comps = fx->clip_components(0);
    ASSERT_TRUE(comps.ok());
    ASSERT_EQ(comps.value().at("Source").size(), 2u);  // colour and Lines
    EXPECT_EQ(comps.value().at("Source")[1].name, "Lines");
    Image rgba(w, 4);
    ASSERT_TRUE(fx->render_planes(0, 1.0, w, {{"rgba", rgba.view()}}).ok());
    for (int c = 0; c < 4; ++c)
      EXPECT_FLOAT_EQ(rgba.pixel(3, 4)[c], 0.25f + 0.01f * float(std::min(c, nc - 1))) << nc << " channels, c " << c;
    // Without the extension the node falls back to the RGBA.
    fx->set_multiplane(false);
    ASSERT_TRUE(fx->set_value(kCelfxParamOutputLayer, 0).is_ok());
    Image plain = render(*fx, w);
    EXPECT_FLOAT_EQ(plain.pixel(3, 4)[0], 3.0f / 16.0f);
  }
}
