// SPDX-License-Identifier: Apache-2.0
// simulationCache through celfx: a render reading the file gives the very
// pixels of one without it and runs no simulation (celfx -v logs how many
// ran); a file of other parameters is not used and is rewritten; a
// truncated file is a warning, a new simulation and a rewrite; celfx
// --shared-work-only (a farm job's SharedWork step) writes every
// interval's file of the range and no frame.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "core/io/exr_io.h"

using namespace celfx;
namespace fs = std::filesystem;

namespace {

std::string name4(const std::string& prefix, int f, const std::string& ext) {
  char b[16];
  std::snprintf(b, sizeof b, "%04d", f);
  return prefix + "." + b + "." + ext;
}

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
}

// Runs celfx -v with `args`; its exit status, the output in `log`.
int run_celfx(const fs::path& dir, const std::string& args, std::string& log, const std::string& env = "") {
  const fs::path out = dir / "run.log";
  const std::string cmd = env + " " + std::string(CELFX_BIN_DIR) + "/celfx --no-progress -v --plugin-path " + CELFX_BUNDLE_DIR +
                          " " + args + " > '" + out.string() + "' 2>&1";
  const int rc = std::system(cmd.c_str());
  log = slurp(out);
  return rc;
}

// Whether every layer of the two files has the same pixels, bit for bit
// (the files' bytes differ by the EXR capture date).
bool same_pixels(const fs::path& a, const fs::path& b) {
  LayerSet la, lb;
  if (!read_layers(la, a.string()) || !read_layers(lb, b.string()) || la.layers.size() != lb.layers.size()) return false;
  for (const Layer& l : la.layers) {
    const Layer* m = lb.find(l.name);
    if (!m || m->image.bounds() != l.image.bounds() || m->image.nchannels() != l.image.nchannels()) return false;
    const Roi& r = l.image.bounds();
    for (int y = r.y1; y < r.y2; ++y)
      if (std::memcmp(l.image.pixel(r.x1, y), m->image.pixel(r.x1, y),
                      sizeof(float) * size_t(r.width()) * size_t(l.image.nchannels())) != 0)
        return false;
  }
  return true;
}

size_t count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST(HairInbetweenCli, SimulationCacheSamePixelsNoSimulationAgain) {
  const fs::path dir = fs::path(CELFX_TEST_OUT) / "hair_simulation_cache";
  fs::remove_all(dir);
  fs::create_directories(dir);
  // Keys at 1, 5 and 9: two intervals.
  const std::string data = std::string(CELFX_TEST_DATA) + "/hair/";
  fs::copy_file(data + "keys.0001.exr", dir / "k.0001.exr");
  fs::copy_file(data + "keys.0013.exr", dir / "k.0005.exr");
  fs::copy_file(data + "keys.0001.exr", dir / "k.0009.exr");
  const std::string in = "'" + (dir / "k.####.exr").string() + "' --frames 1-9 --fx org.celfx.HairInbetween ";
  const std::string cache = " 'simulationCache=" + (dir / "sim.####.hsim").string() + "'";
  auto out = [&](const std::string& p) { return " -o '" + (dir / (p + ".####.exr")).string() + "'"; };
  std::string log;
  ASSERT_EQ(run_celfx(dir, in + out("plain"), log), 0) << log;
  EXPECT_EQ(count(log, "simulationCache:"), 0u) << log;

  // First run with the cache: both intervals simulated and written.
  ASSERT_EQ(run_celfx(dir, in + cache + out("first"), log), 0) << log;
  EXPECT_EQ(count(log, "simulations run, written to"), 2u) << log;
  EXPECT_EQ(count(log, "key frames 1-5: 2 of 2 simulations run"), 1u) << log;
  ASSERT_TRUE(fs::exists(dir / "sim.0001.hsim"));
  ASSERT_TRUE(fs::exists(dir / "sim.0005.hsim"));
  // Second: read, nothing simulated.
  ASSERT_EQ(run_celfx(dir, in + cache + out("read"), log), 0) << log;
  EXPECT_EQ(count(log, ": 0 of 2 simulations run, read from"), 2u) << log;
  EXPECT_EQ(count(log, "written to"), 0u) << log;
  for (int f = 1; f <= 9; ++f) {
    EXPECT_TRUE(same_pixels(dir / name4("first", f, "exr"), dir / name4("plain", f, "exr"))) << f;
    EXPECT_TRUE(same_pixels(dir / name4("read", f, "exr"), dir / name4("plain", f, "exr"))) << f;
  }

  // Other parameters: the file is not used (other pixels), and rewritten.
  ASSERT_EQ(run_celfx(dir, in + cache + " gravity=300" + out("heavy"), log), 0) << log;
  EXPECT_EQ(count(log, "2 of 2 simulations run, written to"), 2u) << log;
  EXPECT_FALSE(same_pixels(dir / name4("heavy", 3, "exr"), dir / name4("plain", 3, "exr")));
  ASSERT_EQ(run_celfx(dir, in + cache + out("back"), log), 0) << log;
  EXPECT_EQ(count(log, "2 of 2 simulations run, written to"), 2u) << log;
  EXPECT_TRUE(same_pixels(dir / name4("back", 3, "exr"), dir / name4("plain", 3, "exr")));

  // A truncated file: a warning naming it, simulated again, rewritten.
  const std::string bytes = slurp(dir / "sim.0001.hsim");
  std::ofstream(dir / "sim.0001.hsim", std::ios::binary | std::ios::trunc) << bytes.substr(0, bytes.size() / 2);
  ASSERT_EQ(run_celfx(dir, in + cache + out("cut"), log), 0) << log;
  EXPECT_EQ(count(log, "simulationCache: '"), 1u) << log;  // the warning
  EXPECT_NE(log.find((dir / "sim.0001.hsim").string() + "': not a simulation cache of this version (checksum mismatch: "
                                                         "truncated or corrupt): simulating again"),
            std::string::npos)
      << log;
  EXPECT_EQ(count(log, "key frames 1-5: 2 of 2 simulations run, written to"), 1u) << log;
  EXPECT_EQ(count(log, "key frames 5-9: 0 of 2 simulations run, read from"), 1u) << log;
  EXPECT_EQ(slurp(dir / "sim.0001.hsim"), bytes);
  for (int f = 1; f <= 9; ++f) EXPECT_TRUE(same_pixels(dir / name4("cut", f, "exr"), dir / name4("plain", f, "exr"))) << f;

  // The farm's SharedWork step: every interval of the range, no frame; in
  // the host's strict mode, which refuses a fetch outside the render action
  // (as Natron cannot take one), so Begin Sequence Render fetches nothing.
  fs::remove(dir / "sim.0001.hsim");
  fs::remove(dir / "sim.0005.hsim");
  const std::string strict = "CELFX_HOST_STRICT=1";
  ASSERT_EQ(run_celfx(dir, "--shared-work-only " + in + cache + out("shared"), log, strict), 0) << log;
  EXPECT_EQ(log.find("only the render action may fetch"), std::string::npos) << log;
  EXPECT_NE(log.find("celfx: shared work of frames 1-9: done"), std::string::npos) << log;
  EXPECT_EQ(count(log, "2 of 2 simulations run, written to"), 2u) << log;
  EXPECT_TRUE(fs::exists(dir / "sim.0001.hsim"));
  EXPECT_TRUE(fs::exists(dir / "sim.0005.hsim"));
  for (int f = 1; f <= 9; ++f) EXPECT_FALSE(fs::exists(dir / name4("shared", f, "exr"))) << f;
  // A chunk of the second interval after it: read, not simulated.
  ASSERT_EQ(run_celfx(dir, "'" + (dir / "k.####.exr").string() + "' --frames 6-8 --fx org.celfx.HairInbetween" + cache +
                           out("chunk"),
                  log, strict),
            0)
      << log;
  EXPECT_EQ(count(log, "simulations run, read from"), 1u) << log;
  EXPECT_EQ(count(log, "written to"), 0u) << log;
  EXPECT_EQ(log.find("only the render action may fetch"), std::string::npos) << log;
  for (int f = 6; f <= 8; ++f) EXPECT_TRUE(same_pixels(dir / name4("chunk", f, "exr"), dir / name4("plain", f, "exr"))) << f;
  // Without simulationCache there is no shared work.
  ASSERT_EQ(run_celfx(dir, "--shared-work-only " + in + out("none"), log), 0) << log;
  EXPECT_NE(log.find("shared work of frames 1-9: none"), std::string::npos) << log;
}
