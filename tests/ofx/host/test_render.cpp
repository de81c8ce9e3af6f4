// SPDX-License-Identifier: Apache-2.0
// Rendering the C plugin through the host: render scales, image layouts
// (padded and negative rowBytes, offset origins), regions of interest,
// threads, alpha clips, masks, identity, missing frames, abort, errors.
#include <thread>

#include "test_support.h"

namespace celfx::host::test {
namespace {

void apply(Instance& inst, const InvertParams& p) {
  ASSERT_TRUE(inst.set_value("mix", p.mix));
  ASSERT_TRUE(inst.set_value("mode", p.mode));
  ASSERT_TRUE(inst.set_value("shift", p.shift));
  ASSERT_TRUE(inst.set_value("tint", {p.tint[0], p.tint[1], p.tint[2]}));
  ASSERT_TRUE(inst.set_value("clampOutput", p.clamp));
}

/// What the host should produce over `window` at `scale` (1 or 1/2): black
/// outside the RoD (the source bounds moved right by the shift).
celfx::Image expected(const celfx::Image& src_full, const InvertParams& p, int factor, const Roi& window,
                      const celfx::Image* mask_full = nullptr) {
  const celfx::Image src = factor == 1 ? celfx::image_copy(src_full.cview()) : downsample(src_full, factor);
  std::optional<celfx::Image> mask;
  if (mask_full) mask = factor == 1 ? celfx::image_copy(mask_full->cview()) : downsample(*mask_full, factor);
  const int shift_px = int(std::floor(p.shift / double(factor) + 0.5));
  const Roi rod = src.bounds().translated(shift_px, 0);
  celfx::Image out(window, 4);
  for (int y = window.y1; y < window.y2; ++y) {
    for (int x = window.x1; x < window.x2; ++x) {
      if (!rod.contains(x, y)) continue;
      const float m = mask ? mask->cview().sample(x, y, 3) : 1.0f;
      cinvert_pixel(src.cview(), x, y, p, shift_px, m, out.pixel(x, y));
    }
  }
  return out;
}

InvertParams some_params() {
  InvertParams p;
  p.mix = 0.75;
  p.mode = 1;
  p.tint[1] = 0.5;
  p.tint[2] = 0.25;
  return p;
}

TEST(Render, ScaleOne) {
  auto inst = make_instance(kCInvert, "OfxImageEffectContextFilter");
  auto src = pattern(Roi(0, 0, 64, 48), 4);
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(src)));
  const InvertParams p = some_params();
  apply(*inst, p);
  auto rod = inst->region_of_definition(0, 1.0);
  ASSERT_TRUE(rod) << rod.status().message();
  EXPECT_EQ(rod.value(), Roi(0, 0, 64, 48));
  celfx::Image out(rod.value(), 4);
  auto r = inst->render(0, 1.0, rod.value(), out.view());
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_LT(max_diff(out.cview(), expected(*src, p, 1, rod.value()).cview(), rod.value()), 1e-6);
}

TEST(Render, HalfScale) {
  auto inst = make_instance(kCInvert);
  auto src = pattern(Roi(0, 0, 64, 48), 4);
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(src)));
  InvertParams p = some_params();
  p.shift = 6;  // 3 pixels at half scale
  apply(*inst, p);
  auto rod = inst->region_of_definition(0, 0.5);
  ASSERT_TRUE(rod) << rod.status().message();
  EXPECT_EQ(rod.value(), Roi(3, 0, 35, 24));
  auto canonical = inst->region_of_definition_canonical(0, 0.5);
  ASSERT_TRUE(canonical);
  EXPECT_EQ(canonical.value(), (RectD{6, 0, 70, 48}));
  celfx::Image out(rod.value(), 4);
  auto r = inst->render(0, 0.5, rod.value(), out.view());
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_LT(max_diff(out.cview(), expected(*src, p, 2, rod.value()).cview(), rod.value()), 1e-5);
}

TEST(Render, PaddedRowsAndOffsetOrigins) {
  auto src = pattern(Roi(10, 20, 74, 68), 4, 3);  // bounds do not start at 0,0
  InvertParams p = some_params();
  p.shift = 3;
  const Roi rod(13, 20, 77, 68);
  const std::vector<ImageLayout> layouts = {
      {ImageLayout::Bounds::RoiClipped, 0, 0, false},
      {ImageLayout::Bounds::RoiClipped, 3, 12, true},
      {ImageLayout::Bounds::Whole, 0, 20, false},
      {ImageLayout::Bounds::Whole, 0, 0, true},
  };
  for (const int factor : {1, 2}) {
    const double scale = 1.0 / factor;
    for (const auto& layout : layouts) {
      SCOPED_TRACE("factor " + std::to_string(factor) + " margin " + std::to_string(layout.margin) + " padding " +
                   std::to_string(layout.row_padding) + (layout.top_down ? " top-down" : " bottom-up"));
      auto inst = make_instance(kCInvert);
      inst->set_image_layout(layout);
      ASSERT_TRUE(inst->connect("Source", ClipSource::still(src)));
      apply(*inst, p);
      auto r = inst->region_of_definition(0, scale);
      ASSERT_TRUE(r) << r.status().message();
      if (factor == 1) {
        EXPECT_EQ(r.value(), rod);
      }
      // A window inside the RoD, and an output buffer that is bigger, offset
      // and has padded rows.
      const Roi window = r.value().expanded(-4);
      const Roi obounds = window.expanded(2);
      const int row_floats = obounds.width() * 4 + 10;
      std::vector<float> buffer(size_t(row_floats * obounds.height()), -7.0f);
      celfx::ImageView out(buffer.data(), obounds, 4, std::ptrdiff_t(row_floats * sizeof(float)));
      auto rr = inst->render(0, scale, window, out);
      ASSERT_TRUE(rr) << rr.status().message();
      EXPECT_LT(max_diff(out, expected(*src, p, factor, window).cview(), window), 1e-5);
      // Nothing outside the window was touched, padding included.
      size_t touched = 0;
      for (int y = obounds.y1; y < obounds.y2; ++y) {
        const float* row = out.pixel(obounds.x1, y);
        for (int k = 0; k < row_floats; ++k) {
          const int x = obounds.x1 + k / 4;
          if (k < obounds.width() * 4 && window.contains(x, y)) continue;
          touched += row[k] != -7.0f ? 1 : 0;
        }
      }
      EXPECT_EQ(touched, 0u);
    }
  }
}

TEST(Render, RegionOfInterestSmallerThanTheImage) {
  auto inst = make_instance(kCInvert);
  auto src = pattern(Roi(0, 0, 64, 48), 4, 1);
  int fetches = 0;
  ClipSource s = ClipSource::still(src);
  auto inner = s.fetch;
  s.fetch = [&fetches, inner](double t) {
    ++fetches;
    return inner(t);
  };
  ASSERT_TRUE(inst->connect("Source", s));
  InvertParams p = some_params();
  p.shift = 5;
  apply(*inst, p);
  const Roi window(20, 10, 40, 30);
  auto rois = inst->regions_of_interest(0, 1.0, window);
  ASSERT_TRUE(rois) << rois.status().message();
  EXPECT_EQ(rois->at("Source"), Roi(15, 10, 35, 30));
  EXPECT_EQ(rois->at("Mask"), window);
  celfx::Image out(window, 4);
  fetches = 0;
  auto r = inst->render(0, 1.0, window, out.view());
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_EQ(fetches, 1);
  EXPECT_LT(max_diff(out.cview(), expected(*src, p, 1, window).cview(), window), 1e-6);
}

TEST(Render, WindowBeyondTheRoDIsBlack) {
  auto inst = make_instance(kCInvert);
  auto src = pattern(Roi(0, 0, 32, 24), 4);
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(src)));
  const InvertParams p = some_params();
  apply(*inst, p);
  const Roi window(-10, -10, 50, 40);
  celfx::Image out(window, 4);
  std::fill(out.data(), out.data() + size_t(window.npixels()) * 4, 5.0f);
  auto r = inst->render(0, 1.0, window, out.view());
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_LT(max_diff(out.cview(), expected(*src, p, 1, window).cview(), window), 1e-6);
  EXPECT_EQ(out.pixel(-10, -10)[0], 0.0f);
  EXPECT_EQ(out.pixel(45, 35)[3], 0.0f);
}

TEST(Render, SeveralThreadsOnOneInstanceMatchSerialRenders) {
  auto inst = make_instance(kCInvert);
  std::vector<std::shared_ptr<const celfx::Image>> frames;
  for (int i = 0; i < 8; ++i) frames.push_back(pattern(Roi(0, 0, 96, 64), 4, i));
  ASSERT_TRUE(inst->connect("Source", ClipSource::sequence(frames, 0)));
  ASSERT_TRUE(inst->set_key("mix", 0, 0.2));
  ASSERT_TRUE(inst->set_key("mix", 7, 0.9, Interpolation::Smooth));
  ASSERT_TRUE(inst->set_key("shift", 0, 0));
  ASSERT_TRUE(inst->set_key("shift", 4, 3));
  ASSERT_TRUE(inst->set_value("mode", 1));

  inst->set_threads(1);  // multiThread runs serially: must not deadlock
  std::vector<celfx::Image> serial, parallel;
  for (int t = 0; t < 8; ++t) {
    auto rod = inst->region_of_definition(t, 1.0);
    ASSERT_TRUE(rod) << rod.status().message();
    serial.emplace_back(rod.value(), 4);
    parallel.emplace_back(rod.value(), 4);
    auto r = inst->render(t, 1.0, rod.value(), serial.back().view());
    ASSERT_TRUE(r) << r.status().message();
  }

  inst->set_threads(3);
  for (int round = 0; round < 3; ++round) {
    std::vector<std::string> errors(8);
    std::vector<std::thread> pool;
    for (int k = 0; k < 4; ++k) {
      pool.emplace_back([&, k] {
        for (int t = k; t < 8; t += 4) {
          auto r = inst->render(t, 1.0, parallel[size_t(t)].bounds(), parallel[size_t(t)].view());
          if (!r) errors[size_t(t)] = r.status().message();
        }
      });
    }
    for (auto& t : pool) t.join();
    for (int t = 0; t < 8; ++t) {
      EXPECT_EQ(errors[size_t(t)], "") << "frame " << t;
      EXPECT_EQ(max_diff(serial[size_t(t)].cview(), parallel[size_t(t)].cview(), serial[size_t(t)].bounds()), 0.0)
          << "frame " << t;
    }
  }
  // Frames differ (keys and inputs were really evaluated per frame).
  EXPECT_GT(max_diff(serial[0].cview(), serial[7].cview(), serial[0].bounds().expanded(-4)), 0.01);
}

TEST(Render, AlphaSourceGivesAnAlphaOutput) {
  auto inst = make_instance(kCInvert);
  auto src = pattern(Roi(0, 0, 16, 12), 1, 2);
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(src)));
  InvertParams p;
  p.mix = 1.0;
  p.mode = 1;
  apply(*inst, p);
  auto prefs = inst->clip_preferences();
  ASSERT_TRUE(prefs) << prefs.status().message();
  EXPECT_EQ(prefs->clips.at("Source").components, "OfxImageComponentAlpha");
  EXPECT_EQ(prefs->clips.at("Output").components, "OfxImageComponentAlpha");
  EXPECT_EQ(prefs->clips.at("Mask").components, "OfxImageComponentAlpha");

  celfx::Image alpha(Roi(0, 0, 16, 12), 1);
  auto r = inst->render(0, 1.0, alpha.bounds(), alpha.view());
  ASSERT_TRUE(r) << r.status().message();
  celfx::Image rgba(Roi(0, 0, 16, 12), 4);
  r = inst->render(0, 1.0, rgba.bounds(), rgba.view());
  ASSERT_TRUE(r) << r.status().message();
  for (int y = 0; y < 12; ++y) {
    for (int x = 0; x < 16; ++x) {
      const float a = src->pixel(x, y)[0];
      EXPECT_NEAR(alpha.pixel(x, y)[0], 1.0f - a, 1e-6);
      for (int c = 0; c < 4; ++c) EXPECT_NEAR(rgba.pixel(x, y)[c], 1.0f - a, 1e-6);  // Alpha → RGBA: a in all
    }
  }
}

TEST(Render, MaskClipIsConvertedToAlpha) {
  auto inst = make_instance(kCInvert, "OfxImageEffectContextGeneral");
  auto src = pattern(Roi(0, 0, 40, 30), 4, 4);
  auto mask = pattern(Roi(0, 0, 40, 30), 4, 9);  // RGBA: the plugin asked for Alpha
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(src)));
  ASSERT_TRUE(inst->connect("Mask", ClipSource::still(mask)));
  EXPECT_TRUE(inst->connected("Mask"));
  const InvertParams p = some_params();
  apply(*inst, p);
  for (const int factor : {1, 2}) {
    const Roi rod = inst->region_of_definition(0, 1.0 / factor).value();
    celfx::Image out(rod, 4);
    auto r = inst->render(0, 1.0 / factor, rod, out.view());
    ASSERT_TRUE(r) << r.status().message();
    EXPECT_LT(max_diff(out.cview(), expected(*src, p, factor, rod, mask.get()).cview(), rod), 1e-5);
  }
  ASSERT_TRUE(inst->disconnect("Mask"));
  EXPECT_FALSE(inst->connected("Mask"));
  const Roi rod = inst->region_of_definition(0, 1.0).value();
  celfx::Image out(rod, 4);
  ASSERT_TRUE(inst->render(0, 1.0, rod, out.view()));
  EXPECT_LT(max_diff(out.cview(), expected(*src, p, 1, rod).cview(), rod), 1e-6);
}

TEST(Render, IdentityWhenMixIsZero) {
  auto inst = make_instance(kCInvert);
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(pattern(Roi(0, 0, 8, 8), 4), 0, 10)));
  ASSERT_TRUE(inst->set_value("mix", 0.0));
  auto id = inst->is_identity(3, 1.0, Roi(0, 0, 8, 8));
  ASSERT_TRUE(id) << id.status().message();
  ASSERT_TRUE(id->has_value());
  EXPECT_EQ(id.value()->clip, "Source");
  EXPECT_EQ(id.value()->time, 3.0);
  ASSERT_TRUE(inst->set_value("mix", 0.5));
  id = inst->is_identity(3, 1.0, Roi(0, 0, 8, 8));
  ASSERT_TRUE(id);
  EXPECT_FALSE(id->has_value());
}

TEST(Render, AMissingFrameIsTransparentBlackToThePlugin) {
  auto inst = make_instance(kCInvert);
  auto img = pattern(Roi(0, 0, 8, 8), 4);
  ClipSource s;
  s.first_frame = 0;
  s.last_frame = 2;
  s.fetch = [img](double t) -> std::optional<Frame> {
    if (t == 1.0) return std::nullopt;  // a gap in the sequence
    return Frame{img, true, 1.0};
  };
  s.rod = [](double) { return std::optional<RectD>(RectD{0, 0, 8, 8}); };
  ASSERT_TRUE(inst->connect("Source", s));
  InvertParams p;
  p.tint[0] = 0.5;
  apply(*inst, p);
  celfx::Image out(Roi(0, 0, 8, 8), 4);
  auto r = inst->render(1, 1.0, out.bounds(), out.view());
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_FLOAT_EQ(out.pixel(3, 3)[0], 0.5f);
  EXPECT_FLOAT_EQ(out.pixel(3, 3)[1], 1.0f);
  EXPECT_FLOAT_EQ(out.pixel(3, 3)[3], 0.0f);
  r = inst->render(2, 1.0, out.bounds(), out.view());
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_NE(out.pixel(3, 3)[3], 0.0f);
}

TEST(Render, AbortIsReported) {
  auto inst = make_instance(kCInvert);
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(pattern(Roi(0, 0, 32, 32), 4))));
  celfx::Image out(Roi(0, 0, 32, 32), 4);
  inst->request_abort();
  EXPECT_TRUE(inst->abort_requested());
  auto r = inst->render(0, 1.0, out.bounds(), out.view());
  ASSERT_FALSE(r);
  EXPECT_EQ(r.status().code(), celfx::StatusCode::Aborted);
  inst->clear_abort();
  EXPECT_TRUE(inst->render(0, 1.0, out.bounds(), out.view()));
}

TEST(Render, ARefusedParameterValueFailsWithThePluginsMessage) {
  auto inst = make_instance(kCInvert);
  std::vector<std::string> live;
  inst->set_message_callback([&](const std::string& id, const Message& m) { live.push_back(id + "|" + m.text); });
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(pattern(Roi(0, 0, 8, 8), 4), 0, 10)));
  ASSERT_TRUE(inst->set_value("mode", 2));
  celfx::Image out(Roi(0, 0, 8, 8), 4);
  auto r = inst->render(4, 1.0, out.bounds(), out.view());
  ASSERT_FALSE(r);
  const std::string& msg = r.status().message();
  EXPECT_TRUE(contains(msg, kCInvert)) << msg;
  EXPECT_TRUE(contains(msg, "OfxImageEffectActionRender")) << msg;
  EXPECT_TRUE(contains(msg, "at time 4")) << msg;
  EXPECT_TRUE(contains(msg, "kOfxStatFailed")) << msg;
  EXPECT_TRUE(contains(msg, "mode 'Unsupported' is not supported")) << msg;
  EXPECT_EQ(r.ofx_status(), 1);
  EXPECT_THROW(r.value(), HostError);
  const auto msgs = inst->messages();
  ASSERT_FALSE(msgs.empty());
  EXPECT_EQ(msgs.back().type, MessageType::Error);
  EXPECT_FALSE(msgs.back().from_host);
  ASSERT_EQ(live.size(), 1u);
  EXPECT_TRUE(contains(live[0], std::string(kCInvert) + "|org.celfx.test.CInvert: mode")) << live[0];
  // Fixing the value fixes the render.
  ASSERT_TRUE(inst->set_value("mode", 0));
  EXPECT_TRUE(inst->render(4, 1.0, out.bounds(), out.view()));
}

TEST(Render, PluginEditsFromInstanceChanged) {
  auto inst = make_instance(kCInvert);
  ASSERT_TRUE(inst->set_value("mix", 0.3));
  auto r = inst->instance_changed("reset");
  ASSERT_TRUE(r) << r.status().message();
  EXPECT_EQ(inst->value("mix", 0)->v[0], 1.0);
  EXPECT_FALSE(inst->instance_changed("noSuchParam"));
}

TEST(Render, BadRenderRequestsAreRefused) {
  auto inst = make_instance(kCInvert);
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(pattern(Roi(0, 0, 8, 8), 4))));
  celfx::Image out(Roi(0, 0, 8, 8), 4);
  EXPECT_FALSE(inst->render(0, 1.0, Roi(0, 0, 9, 8), out.view()));  // window outside the output
  EXPECT_FALSE(inst->render(0, 0.0, out.bounds(), out.view()));
  celfx::Image two(Roi(0, 0, 8, 8), 2);
  EXPECT_FALSE(inst->render(0, 1.0, out.bounds(), two.view()));
  EXPECT_FALSE(inst->connect("Output", ClipSource::still(pattern(Roi(0, 0, 8, 8), 4))));
  EXPECT_FALSE(inst->connect("Nope", ClipSource::still(pattern(Roi(0, 0, 8, 8), 4))));
}

}  // namespace
}  // namespace celfx::host::test

namespace celfx::host::test {
namespace {

TEST(Render, ActionsThePluginDoesNotTrapGetTheSpecDefaults) {
  auto inst = make_instance(kCInvert, "OfxImageEffectContextGeneral");
  ASSERT_TRUE(inst->connect("Source", ClipSource::still(pattern(Roi(0, 0, 8, 8), 4), 2, 10)));
  auto frames = inst->frames_needed(5);
  ASSERT_TRUE(frames) << frames.status().message();
  EXPECT_EQ(frames->at("Source"), (std::vector<std::pair<double, double>>{{5, 5}}));
  EXPECT_EQ(frames->at("Mask"), (std::vector<std::pair<double, double>>{{5, 5}}));
  EXPECT_EQ(frames->count("Output"), 0u);
  auto domain = inst->time_domain();
  ASSERT_TRUE(domain) << domain.status().message();
  EXPECT_EQ(domain.value(), std::make_pair(2.0, 10.0));
  EXPECT_TRUE(inst->begin_sequence(2, 10, 1, 1.0));
  celfx::Image out(Roi(0, 0, 8, 8), 4);
  EXPECT_TRUE(inst->render(3, 1.0, out.bounds(), out.view()));
  EXPECT_TRUE(inst->end_sequence(2, 10, 1, 1.0));
  EXPECT_TRUE(inst->purge_caches());
  EXPECT_TRUE(inst->sync_private_data());
  auto prefs = inst->clip_preferences();
  ASSERT_TRUE(prefs);
  EXPECT_EQ(prefs->output_premultiplication, "OfxImageAlphaPremultiplied");
  EXPECT_EQ(prefs->clips.at("Output").components, "OfxImageComponentRGBA");
  EXPECT_EQ(prefs->clips.at("Output").depth, "OfxBitDepthFloat");
}

}  // namespace
}  // namespace celfx::host::test
