// SPDX-License-Identifier: Apache-2.0
// core/io's file helpers and attribute filtering (exr_detail.h).
#include "core/io/exr_detail.h"

#include <OpenImageIO/strutil.h>

#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>

namespace celfx::exr_detail {

std::string in_quotes(const std::string& s) { return "\"" + s + "\""; }

std::string trimmed(std::string s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.pop_back();
  return s.empty() ? std::string("unknown error") : s;
}

std::string lowered(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

std::string extension_of(const std::string& path) { return lowered(fs::path(path).extension().string()); }

bool is_exr_path(const std::string& path) { return extension_of(path) == ".exr"; }

// Attributes that describe the file's layout rather than its content: they
// are dropped on read and recomputed on write.
bool is_structural(const std::string& name) {
  static const char* const kNames[] = {
      "compression",         "PixelAspectRatio",     "name",
      "type",                "oiio:subimages",       "oiio:subimagename",
      "oiio:BitsPerSample",  "openexr:chunkCount",   "openexr:lineOrder",
      "openexr:levelmode",   "openexr:roundingmode", "openexr:dwaCompressionLevel",
      "textureformat",       "tiff:RowsPerStrip",    "tiff:Compression",
      "tiff:PlanarConfiguration", "planarconfig",    "png:compressionLevel",
      "dataWindow",          "displayWindow",        "channels",
      "tiles",               "chunkCount",           "lineOrder",
  };
  for (const char* n : kNames)
    if (OIIO::Strutil::iequals(name, n)) return true;
  return false;
}

bool same_param(const OIIO::ParamValue& a, const OIIO::ParamValue& b) {
  return a.name() == b.name() && a.type() == b.type() && a.nvalues() == b.nvalues() &&
         a.datasize() == b.datasize() && std::memcmp(a.data(), b.data(), size_t(a.datasize())) == 0;
}

OIIO::ParamValueList content_attributes(const ImageSpec& spec) {
  OIIO::ParamValueList out;
  for (const OIIO::ParamValue& p : spec.extra_attribs)
    if (!is_structural(p.name().string())) out.push_back(p);
  return out;
}

void add_content_attributes(ImageSpec& spec, const OIIO::ParamValueList& md) {
  for (const OIIO::ParamValue& p : md)
    if (!is_structural(p.name().string())) spec.extra_attribs.add_or_replace(p);
}

// OpenImageIO dates an EXR (its capDate) or a TIFF it writes with the
// time of writing unless the image carries a DateTime: the same pixels
// then give different bytes on every run. A frame's own DateTime (its
// input's, kept as metadata) is written as it is; otherwise an empty one
// (an empty capDate in an EXR, no tag in a TIFF), never the clock.
void no_write_time(ImageSpec& spec) {
  if (!spec.find_attribute("DateTime")) spec.attribute("DateTime", "");
}

// Scanlines per OpenEXR chunk; strips are a multiple so no chunk is split.
int exr_chunk_lines(const std::string& compression) {
  const std::string c = lowered(compression.substr(0, compression.find(':')));
  if (c == "zip" || c == "pxr24") return 16;
  if (c == "piz" || c == "b44" || c == "b44a" || c == "dwaa") return 32;
  if (c == "dwab") return 256;
  return 1;
}

int strip_rows(size_t scanline_bytes, int multiple_of, int height) {
  multiple_of = std::max(1, multiple_of);
  int64_t rows = int64_t(kStripBytes / std::max<size_t>(scanline_bytes, 1));
  rows = std::max<int64_t>(rows, multiple_of);
  rows = (rows + multiple_of - 1) / multiple_of * multiple_of;
  return int(std::min<int64_t>(rows, std::max(height, 1)));
}

}  // namespace celfx::exr_detail
