// SPDX-License-Identifier: Apache-2.0
// HairInbetween's SVG keys (core/vector/svg_keys.h): the keySVG
// parameter text ("1:a.svg;13:b.svg") and the key drawing itself. The whole
// input is parsed as keySVG text, then written as an SVG file in a temporary
// folder of this process's own (removed at exit) and rasterised over a small
// frame (pugixml lists the locks, librsvg renders each). Accepted keys must
// be whole, distinct frames in order, each naming a file; accepted locks
// must each have a distinct id and pixels inside the frame.
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "fuzz_bytes.h"
#include "core/vector/svg_keys.h"

namespace {

namespace fs = std::filesystem;
namespace hi = celfx::vector;

fs::path temp_dir() { return celfx::fuzz::private_temp_dir("svg"); }

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  (void)temp_dir();  // made now, before any input
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size > 16 * 1024) return 0;
  const std::string text(reinterpret_cast<const char*>(data), size);

  std::vector<std::pair<double, std::string>> keys;
  if (hi::parse_key_svg(keys, text)) {
    for (size_t i = 0; i < keys.size(); ++i) {
      CELFX_FUZZ_CHECK(keys[i].first == std::round(keys[i].first) && !keys[i].second.empty(), text);
      if (i) CELFX_FUZZ_CHECK(keys[i - 1].first < keys[i].first, text);
    }
  }

  if (!hi::svg_supported()) return 0;
  const std::string path = (temp_dir() / "key.svg").string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(text.data(), std::streamsize(text.size()));
  }
  const celfx::Roi frame(0, 0, 24, 16);
  std::vector<hi::KeyLock> locks;
  const celfx::Status s = hi::rasterise_svg_locks(locks, path, frame, 1);
  if (!s) {
    CELFX_FUZZ_CHECK(locks.empty() && s.message().find("key frame 1") != std::string::npos, s.message());
    return 0;
  }
  CELFX_FUZZ_CHECK(!locks.empty(), path);
  std::set<std::string> ids;
  for (const hi::KeyLock& l : locks) {
    CELFX_FUZZ_CHECK(!l.name.empty() && ids.insert(l.name).second, "lock '" + l.name + "'");
    CELFX_FUZZ_CHECK(l.pixel_count > 0 && l.pixels.nchannels() == 4, "lock '" + l.name + "'");
  }
  return 0;
}
