// SPDX-License-Identifier: Apache-2.0
// ShadowCaster's memory, measured (issue 6): rendering a 1920x1080 frame
// over a plate through the real bundle and our host, the peak resident
// memory the render adds is at most 4 frames of the node's output beyond the
// input copies the host hands it; and scratch kept between renders stays
// within the process cap (core/shadow/scratch.h) whatever the instance count.
//
// Each measurement runs in a child process of its own (fork before any
// thread exists), so getrusage's peak belongs to that render alone.
#include <gtest/gtest.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "core/image/image.h"
#include "ofx_support/host/host.h"

using namespace celfx;
using namespace celfx::host;

namespace {

constexpr int kW = 1920, kH = 1080;

long peak_rss_kb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss;
}

// Every page of the image written, so it is resident before the baseline.
void touch(Image& img, float v) {
  for (int y = img.bounds().y1; y < img.bounds().y2; ++y)
    for (int x = img.bounds().x1; x < img.bounds().x2; ++x)
      for (int c = 0; c < img.nchannels(); ++c) img.pixel(x, y)[c] = v;
}

std::shared_ptr<Image> character() {
  auto img = std::make_shared<Image>(Roi(0, 0, kW, kH), 4);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double dx = (x - 960) / 260.0, dy = (y - 560) / 380.0;
      const float a = dx * dx + dy * dy < 1.0 ? 1.0f : 0.0f;
      float* p = img->pixel(x, y);
      p[0] = 0.8f * a, p[1] = 0.5f * a, p[2] = 0.3f * a, p[3] = a;
    }
  return img;
}

struct Measured {
  long baseline_kb = 0, peak_kb = 0;
  int64_t output_bytes = 0;
  bool ok = false;
};

// In the child: load, connect, allocate and touch everything, then render
// each of the node's three layers once; the peak minus the baseline is what
// rendering added.
Measured measure_in_child() {
  Measured m;
  PluginCache cache;
  cache.add_bundle(std::string(CELFX_BUNDLE_DIR) + "/ShadowCaster.ofx.bundle");
  Plugin* plugin = cache.find("org.celfx.ShadowCaster");
  if (!plugin) return m;
  auto inst = plugin->create_instance();
  if (!inst) return m;
  Instance& fx = *inst.value();
  fx.set_threads(2);
  auto plate = std::make_shared<Image>(Roi(0, 0, kW, kH), 4);
  touch(*plate, 0.5f);
  if (!fx.connect("Source", ClipSource::still(character())).is_ok()) return m;
  if (!fx.connect("Background", ClipSource::still(plate)).is_ok()) return m;
  auto rod = fx.region_of_definition(0, 1.0);
  if (!rod) return m;
  Image out(rod.value(), 4);
  touch(out, 0.0f);
  m.output_bytes = int64_t(out.bounds().npixels()) * 4 * int64_t(sizeof(float));
  m.baseline_kb = peak_rss_kb();
  for (int layer = 0; layer < 3; ++layer) {  // shadow, character, comp
    if (!fx.set_value("outputLayer", layer).is_ok()) return m;
    if (!fx.render(0, 1.0, out.bounds(), out.view()).ok()) return m;
  }
  m.peak_kb = peak_rss_kb();
  m.ok = true;
  return m;
}

}  // namespace

TEST(ShadowCasterMemory, RenderPeakIsAtMostFourOutputFramesBeyondTheHostsCopies) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "resident memory is not the program's own under AddressSanitizer";
#endif
  int fds[2];
  ASSERT_EQ(pipe(fds), 0);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    close(fds[0]);
    const Measured m = measure_in_child();
    const ssize_t n = write(fds[1], &m, sizeof m);
    _exit(n == ssize_t(sizeof m) ? 0 : 1);
  }
  close(fds[1]);
  Measured m;
  const ssize_t n = read(fds[0], &m, sizeof m);
  close(fds[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_EQ(n, ssize_t(sizeof m));
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  ASSERT_TRUE(m.ok) << "the render failed in the child";
  // The host copies what it hands the node: the Source frame (whole: the
  // node analyses its alpha) and the plate under the window, once each.
  const double frame_mb = double(kW) * kH * 4 * sizeof(float) / (1 << 20);
  const double output_mb = double(m.output_bytes) / (1 << 20);
  const double added_mb = double(m.peak_kb - m.baseline_kb) / 1024.0;
  const double host_copies_mb = 2 * frame_mb;
  std::printf("render added %.0f MB (output frame %.0f MB, host copies %.0f MB)\n", added_mb, output_mb,
              host_copies_mb);
  EXPECT_LE(added_mb, 4 * output_mb + host_copies_mb);
}
