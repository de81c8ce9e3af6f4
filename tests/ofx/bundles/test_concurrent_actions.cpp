// SPDX-License-Identifier: Apache-2.0
// Every celfx bundle the build made, in a strict host that calls actions
// from several threads at once (issue 7, "what a host tells the node"):
// region of definition, regions of interest, frames needed, identity, clip
// preferences, clip components and render, interleaved over four threads,
// give exactly what one thread calling them in order gets. Strict: images
// only in render, so every other action works from bounds alone.
//
// The bundles are found, not listed: a new node is tested by being built.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <sstream>
#include <thread>
#include <vector>

#include "core/image/image.h"
#include "ofx_support/host/host.h"

namespace fs = std::filesystem;
using namespace celfx;
using namespace celfx::host;

namespace {

constexpr int kFrames = 4;

// An opaque blob on transparency, moving right frame by frame, with flat
// colour regions (AutoShade's flats, a hair lock's key, ShadowCaster's
// character: every node gets something to work on).
std::shared_ptr<const Image> blob(int frame, const Roi& r) {
  auto img = std::make_shared<Image>(r, 4);
  for (int y = r.y1; y < r.y2; ++y)
    for (int x = r.x1; x < r.x2; ++x) {
      const double dx = (x - 40.0 - 3.0 * frame) / 22.0, dy = (y - 36.0) / 24.0;
      const float a = dx * dx + dy * dy < 1.0 ? 1.0f : 0.0f;
      float* p = img->pixel(x, y);
      p[0] = a * (x < 40 + 3 * frame ? 0.9f : 0.3f);
      p[1] = a * (y < 36 ? 0.6f : 0.2f);
      p[2] = a * 0.4f;
      p[3] = a;
    }
  return img;
}

std::vector<std::string> bundle_paths() {
  std::vector<std::string> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(CELFX_BUNDLE_DIR, ec))
    if (e.path().extension() == ".bundle") out.push_back(e.path().string());
  std::sort(out.begin(), out.end());
  return out;
}

template <typename T>
std::string outcome(const Result<T>& r, const std::function<void(std::ostream&, const T&)>& print) {
  std::ostringstream os;
  if (!r) os << "error " << r.ofx_status() << ": " << r.status().message();
  else print(os, r.value());
  return os.str();
}

// Everything the actions of frame `t` answer, as text, and the pixels.
struct FrameOutcome {
  std::string actions;
  std::string render;
  Image pixels;
};

FrameOutcome run_actions(Instance& fx, int t, const Roi& frame) {
  FrameOutcome o;
  std::ostringstream os;
  auto rod = fx.region_of_definition(t, 1.0);
  os << "rod " << outcome<Roi>(rod, [](std::ostream& s, const Roi& r) { s << r; }) << "\n";
  const Roi window = rod ? roi_intersection(rod.value(), frame.expanded(16)) : frame;
  os << "roi " << outcome<RoiMap>(fx.regions_of_interest(t, 1.0, window), [](std::ostream& s, const RoiMap& m) {
    for (const auto& [clip, r] : m) s << clip << "=" << r << " ";
  }) << "\n";
  os << "frames " << outcome<FramesMap>(fx.frames_needed(t), [](std::ostream& s, const FramesMap& m) {
    for (const auto& [clip, ranges] : m)
      for (const auto& [a, b] : ranges) s << clip << "=" << a << ".." << b << " ";
  }) << "\n";
  os << "identity " << outcome<std::optional<Identity>>(fx.is_identity(t, 1.0, window),
                                                        [](std::ostream& s, const std::optional<Identity>& i) {
                                                          s << (i ? i->clip + "@" + std::to_string(i->time) : "no");
                                                        }) << "\n";
  os << "prefs " << outcome<ClipPreferences>(fx.clip_preferences(), [](std::ostream& s, const ClipPreferences& p) {
    for (const auto& [clip, c] : p.clips) s << clip << ":" << c.components << "," << c.depth << " ";
    s << p.output_premultiplication;
  }) << "\n";
  if (fx.descriptor().multi_planar && fx.multiplane()) {
    using Map = std::map<std::string, std::vector<PlaneInfo>, std::less<>>;
    os << "planes " << outcome<Map>(fx.clip_components(t), [](std::ostream& s, const Map& m) {
      for (const auto& [clip, planes] : m)
        for (const auto& p : planes) s << clip << ":" << p.name << "/" << p.channels.size() << " ";
    }) << "\n";
  }
  o.actions = os.str();
  o.pixels = Image(window.empty() ? Roi(0, 0, 1, 1) : window, 4);
  auto r = fx.render(t, 1.0, o.pixels.bounds(), o.pixels.view());
  o.render = r ? "ok" : "error: " + r.status().message();
  return o;
}

class EveryBundle : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryBundle, ActionsFromSeveralThreadsAnswerAsFromOne) {
  // Kept loaded for the process's life, as hosts keep plugins: unloading
  // a bundle also unloads the libraries it brought (librsvg's stack), whose
  // load-time allocations then look leaked to LeakSanitizer.
  static auto* caches = new std::map<std::string, std::unique_ptr<PluginCache>>();
  auto& slot = (*caches)[GetParam()];
  if (!slot) slot = std::make_unique<PluginCache>();
  PluginCache& cache = *slot;
  cache.add_bundle(GetParam());
  ASSERT_FALSE(cache.plugins().empty()) << GetParam() << " holds no plugin";
  const Roi frame(0, 0, 96, 72);
  std::vector<std::shared_ptr<const Image>> frames;
  for (int t = 0; t < kFrames; ++t) frames.push_back(blob(t, frame));
  for (const auto& info : cache.plugins()) {
    SCOPED_TRACE(info.id);
    Plugin* plugin = cache.find(info.id);
    ASSERT_NE(plugin, nullptr);
    // The required clips first; a node that renders nothing so (AutoShade
    // without its optional Lines) gets every clip.
    std::unique_ptr<Instance> inst;
    std::vector<FrameOutcome> serial;
    for (bool every_clip : {false, true}) {
      auto made = plugin->create_instance();
      ASSERT_TRUE(made) << made.status().message();
      inst = std::move(made.value());
      inst->set_strict(true);
      inst->set_threads(2);
      for (const ClipInfo& clip : inst->descriptor().clips) {
        if (clip.name == "Output" || (clip.name != "Source" && clip.optional && !every_clip)) continue;
        ASSERT_TRUE(inst->connect(clip.name, ClipSource::sequence(frames, 0)).is_ok()) << clip.name;
      }
      serial.clear();
      for (int t = 0; t < kFrames; ++t) serial.push_back(run_actions(*inst, t, frame));
      int rendered = 0;
      for (int t = 0; t < kFrames; ++t) rendered += serial[size_t(t)].render == "ok";
      if (rendered > 0) break;
      ASSERT_FALSE(every_clip) << "no frame rendered; frame 0: " << serial[0].render << "\n" << serial[0].actions;
    }
    Instance& fx = *inst;
    float brightest = 0;
    for (const FrameOutcome& o : serial)
      for (int y = o.pixels.bounds().y1; y < o.pixels.bounds().y2; ++y)
        for (int x = o.pixels.bounds().x1; x < o.pixels.bounds().x2; ++x)
          brightest = std::max(brightest, o.pixels.cview().sample(x, y, 3));
    EXPECT_GT(brightest, 0.0f) << "every frame rendered transparent black";

    // Four threads, each frame asked by two of them, in different orders.
    std::vector<std::vector<FrameOutcome>> got(4);
    std::vector<std::thread> pool;
    for (int k = 0; k < 4; ++k)
      pool.emplace_back([&, k] {
        for (int j = 0; j < 2 * kFrames; ++j) got[size_t(k)].push_back(run_actions(fx, (j * (k + 1) + k) % kFrames, frame));
      });
    for (auto& th : pool) th.join();
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 2 * kFrames; ++j) {
        const int t = (j * (k + 1) + k) % kFrames;
        const FrameOutcome& a = serial[size_t(t)];
        const FrameOutcome& b = got[size_t(k)][size_t(j)];
        EXPECT_EQ(a.actions, b.actions) << "frame " << t << ", thread " << k;
        EXPECT_EQ(a.render, b.render) << "frame " << t << ", thread " << k;
        ASSERT_EQ(a.pixels.bounds(), b.pixels.bounds());
        double worst = 0;
        const Roi& r = a.pixels.bounds();
        for (int y = r.y1; y < r.y2; ++y)
          for (int x = r.x1; x < r.x2; ++x)
            for (int c = 0; c < 4; ++c)
              worst = std::max(worst, double(std::fabs(a.pixels.cview().sample(x, y, c) - b.pixels.cview().sample(x, y, c))));
        EXPECT_EQ(worst, 0.0) << "frame " << t << ", thread " << k << ": pixels differ";
      }
  }
}

INSTANTIATE_TEST_SUITE_P(Built, EveryBundle, ::testing::ValuesIn(bundle_paths()), [](const auto& p) {
  std::string name = fs::path(p.param).stem().stem().string();  // X.ofx.bundle -> X
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
});

}  // namespace
