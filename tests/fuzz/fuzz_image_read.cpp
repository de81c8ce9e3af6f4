// SPDX-License-Identifier: Apache-2.0
// An image file read through our IO layer (read_layers, exr_io.h): the
// input's first byte picks the extension (OpenImageIO tries the reader the
// extension names first), the rest is the file. The file is written in a
// temporary folder of this process's own, removed at exit. read_layers must
// return a Status, never throw or crash, and what it accepts must be a
// well-formed LayerSet: named layers with one channel name per image
// channel, no two layers of one name, and a non-empty display window.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <string>

#include <OpenImageIO/imageio.h>

#include "core/io/exr_io.h"
#include "fuzz_bytes.h"

namespace {

namespace fs = std::filesystem;

fs::path temp_dir() { return celfx::fuzz::private_temp_dir("image"); }

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  // A few bytes of a compressed format can claim a plausible 12000 x 2500
  // image: reading it is then a fine 400 MB of zeros per input, which only
  // slows the search. OpenImageIO refuses files over this limit (of its own:
  // the default is 32 GB) before they are decoded, as it would any larger
  // corrupt file.
  OIIO::attribute("limits:imagesize_MB", 64);
  (void)temp_dir();  // made now, before any input
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 256 * 1024) return 0;
  static const char* const kExtensions[] = {".exr", ".png", ".jpg", ".tif"};
  const std::string path = (temp_dir() / (std::string("input") + kExtensions[data[0] % 4])).string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
  }
  celfx::LayerSet set;
  const celfx::Status s = celfx::read_layers(set, path);
  if (!s) {
    CELFX_FUZZ_CHECK(!s.message().empty() && set.layers.empty(), path);
    return 0;
  }
  CELFX_FUZZ_CHECK(!set.display_window.empty(), path);
  std::set<std::string> names;
  for (const celfx::Layer& l : set.layers) {
    CELFX_FUZZ_CHECK(names.insert(l.name).second, "two layers named '" + l.name + "'");
    CELFX_FUZZ_CHECK(!l.channels.empty() && size_t(l.image.nchannels()) == l.channels.size(),
                     "layer '" + l.name + "'");
  }
  return 0;
}
