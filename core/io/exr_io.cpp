// SPDX-License-Identifier: Apache-2.0
#include "core/io/exr_io.h"

#include <Imath/half.h>
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <cpuid.h>
#include <immintrin.h>
#endif
#include <OpenImageIO/imageio.h>
#include <OpenImageIO/parallel.h>
#include <OpenImageIO/strutil.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <new>
#include <set>
#include <utility>

#include "core/io/exr_header.h"
#include "core/io/temp_file.h"

namespace celfx {
namespace {

namespace fs = std::filesystem;
using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

// Pixels move between files and layers in strips of about this many bytes
// (native file layout): large enough for OpenEXR to compress or decompress
// many chunks in parallel, small enough to stay out of the way.
constexpr size_t kStripBytes = size_t(64) << 20;

// ---------------------------------------------------------------- helpers --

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

// ------------------------------------------------------ pixel conversion --

// Element types, as tags: how a stored value becomes a float. Integer image
// formats are normalised as code / (2^bits - 1), computed exactly; EXR's
// 32-bit UINT channels (ids) convert by value.
struct HalfElem {
  using Stored = uint16_t;
  static float get(Stored b) { return imath_half_to_float(b); }
};
struct FloatElem {
  using Stored = float;
  static float get(Stored f) { return f; }
};
struct UIntElem {
  using Stored = uint32_t;
  static float get(Stored u) { return float(u); }
};
struct U8Elem {
  using Stored = uint8_t;
  static float get(Stored u) { return float(u) / 255.0f; }
};
struct U16Elem {
  using Stored = uint16_t;
  static float get(Stored u) { return float(u) / 65535.0f; }
};

template <typename T>
inline T load(const std::byte* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // native buffers may hold floats at 2-byte offsets
  return v;
}
template <typename T>
inline void store(std::byte* p, T v) {
  std::memcpy(p, &v, sizeof(T));
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define CELFX_IO_F16C 1
// Half <-> float with the F16C instructions where the CPU has them (checked
// at run time): the bulk of a passthrough's own work. Values are identical
// to Imath's (round to nearest even, NaN and Inf kept).
// F16C is read from CPUID itself: clang (14) does not know "f16c" as a
// __builtin_cpu_supports feature.
bool have_f16c() {
  static const bool yes = [] {
    unsigned a = 0, b = 0, c = 0, d = 0;
    return __builtin_cpu_supports("avx") && __get_cpuid(1, &a, &b, &c, &d) && (c & bit_F16C) != 0;
  }();
  return yes;
}

constexpr int kBlock = 1024;  // values converted per step, on the stack

__attribute__((target("avx,f16c"))) void half_row_to_float_f16c(const std::byte* s, std::ptrdiff_t sxs, std::byte* d,
                                                                 std::ptrdiff_t dxs, int width, int nch) {
  alignas(32) uint16_t h[kBlock];
  alignas(32) float f[kBlock];
  const int per_block = kBlock / nch;
  for (int x0 = 0; x0 < width; x0 += per_block) {
    const int np = std::min(per_block, width - x0);
    const std::byte* sp = s + x0 * sxs;
    int k = 0;
    for (int x = 0; x < np; ++x, sp += sxs)
      for (int c = 0; c < nch; ++c) h[k++] = load<uint16_t>(sp + 2 * c);
    std::byte* dp = d + x0 * dxs;
    const bool contiguous = dxs == std::ptrdiff_t(nch * sizeof(float));
    float* out = contiguous ? reinterpret_cast<float*>(dp) : f;  // layer pixels are float-aligned
    int i = 0;
    for (; i + 8 <= k; i += 8)
      _mm256_storeu_ps(out + i, _mm256_cvtph_ps(_mm_load_si128(reinterpret_cast<const __m128i*>(h + i))));
    for (; i < k; ++i) out[i] = imath_half_to_float(h[i]);
    if (!contiguous)
      for (int x = 0; x < np; ++x, dp += dxs) std::memcpy(dp, f + x * nch, size_t(nch) * sizeof(float));
  }
}

__attribute__((target("avx,f16c"))) void float_row_to_half_f16c(const std::byte* s, std::ptrdiff_t sxs, std::byte* d,
                                                                 std::ptrdiff_t dxs, int width, int nch) {
  alignas(32) float f[kBlock];
  alignas(32) uint16_t h[kBlock];
  const int per_block = kBlock / nch;
  for (int x0 = 0; x0 < width; x0 += per_block) {
    const int np = std::min(per_block, width - x0);
    const std::byte* sp = s + x0 * sxs;
    const int k = np * nch;
    const float* in = f;
    if (sxs == std::ptrdiff_t(nch * sizeof(float)))
      in = reinterpret_cast<const float*>(sp);  // layer pixels are float-aligned
    else
      for (int x = 0; x < np; ++x, sp += sxs) std::memcpy(f + x * nch, sp, size_t(nch) * sizeof(float));
    int i = 0;
    for (; i + 8 <= k; i += 8)
      _mm_store_si128(reinterpret_cast<__m128i*>(h + i), _mm256_cvtps_ph(_mm256_loadu_ps(in + i), _MM_FROUND_TO_NEAREST_INT));
    for (; i < k; ++i) h[i] = imath_float_to_half(in[i]);
    std::byte* dp = d + x0 * dxs;
    int j = 0;
    for (int x = 0; x < np; ++x, dp += dxs)
      for (int c = 0; c < nch; ++c) store<uint16_t>(dp + 2 * c, h[j++]);
  }
}
#endif

// Converts nrows x width pixels of nch channels (any strides, in bytes) from
// Src elements to float32, or float32 to half (ToHalf) or float.
template <typename Src, bool ToHalf>
void convert_rows_t(int64_t nrows, int width, int nch, const std::byte* src, std::ptrdiff_t sxs, std::ptrdiff_t sys,
                    std::byte* dst, std::ptrdiff_t dxs, std::ptrdiff_t dys) {
  using S = typename Src::Stored;
  auto row = [&](int64_t r) {
    const std::byte* s = src + r * sys;
    std::byte* d = dst + r * dys;
#ifdef CELFX_IO_F16C
    if (nch <= kBlock && have_f16c()) {
      if constexpr (std::is_same_v<Src, HalfElem> && !ToHalf) return half_row_to_float_f16c(s, sxs, d, dxs, width, nch);
      if constexpr (std::is_same_v<Src, FloatElem> && ToHalf) return float_row_to_half_f16c(s, sxs, d, dxs, width, nch);
    }
#endif
    for (int x = 0; x < width; ++x, s += sxs, d += dxs)
      for (int c = 0; c < nch; ++c) {
        const float f = Src::get(load<S>(s + c * std::ptrdiff_t(sizeof(S))));
        if constexpr (ToHalf)
          store<uint16_t>(d + c * std::ptrdiff_t(sizeof(uint16_t)), imath_float_to_half(f));
        else
          store<float>(d + c * std::ptrdiff_t(sizeof(float)), f);
      }
  };
  const int64_t values = nrows * int64_t(width) * nch;
  if (values < (int64_t(1) << 16)) {
    for (int64_t r = 0; r < nrows; ++r) row(r);
  } else {
    OIIO::parallel_for(int64_t(0), nrows, row, OIIO::paropt(0, OIIO::paropt::SplitDir::Y, 4));
  }
}

// File channels (type `st`, any layout) to float32 pixels. `uint_by_value`:
// 32-bit unsigned values convert by value (EXR ids) rather than normalised.
void rows_to_float(int64_t nrows, int width, int nch, const std::byte* src, TypeDesc st, bool uint_by_value,
                   std::ptrdiff_t sxs, std::ptrdiff_t sys, float* dst, std::ptrdiff_t dxs, std::ptrdiff_t dys) {
  auto* d = reinterpret_cast<std::byte*>(dst);
  if (st == OIIO::TypeHalf) return convert_rows_t<HalfElem, false>(nrows, width, nch, src, sxs, sys, d, dxs, dys);
  if (st == OIIO::TypeFloat) return convert_rows_t<FloatElem, false>(nrows, width, nch, src, sxs, sys, d, dxs, dys);
  if (st == OIIO::TypeUInt8) return convert_rows_t<U8Elem, false>(nrows, width, nch, src, sxs, sys, d, dxs, dys);
  if (st == OIIO::TypeUInt16) return convert_rows_t<U16Elem, false>(nrows, width, nch, src, sxs, sys, d, dxs, dys);
  if (st == OIIO::TypeUInt && uint_by_value)
    return convert_rows_t<UIntElem, false>(nrows, width, nch, src, sxs, sys, d, dxs, dys);
  // Anything else (signed integers, double, 32-bit integer formats): OIIO's rules.
  OIIO::parallel_convert_image(nch, width, int(nrows), 1, src, st, sxs, sys, OIIO::AutoStride, dst, OIIO::TypeFloat,
                               dxs, dys, OIIO::AutoStride);
}

// float32 pixels to half or float file channels.
void rows_from_float(int64_t nrows, int width, int nch, const float* src, std::ptrdiff_t sxs, std::ptrdiff_t sys,
                     std::byte* dst, StorageType dt, std::ptrdiff_t dxs, std::ptrdiff_t dys) {
  const auto* s = reinterpret_cast<const std::byte*>(src);
  if (dt == StorageType::Half)
    convert_rows_t<FloatElem, true>(nrows, width, nch, s, sxs, sys, dst, dxs, dys);
  else
    convert_rows_t<FloatElem, false>(nrows, width, nch, s, sxs, sys, dst, dxs, dys);
}

// ---------------------------------------------------------------- reading --

// Where one run of consecutive file channels lands: `count` channels of one
// type, starting at byte `offset` of a native pixel, into consecutive channels
// of one layer starting at `slot`.
struct ReadRun {
  size_t layer;
  int slot;
  int count;
  size_t offset;
  TypeDesc type;
};

struct PlanLayer {
  std::string name;
  int part = 0;
  std::vector<int> file_channels;
  std::vector<std::string> short_names;
};

// Groups the channels of one part into layers by the rules in layers.h.
void group_channels(const ImageSpec& spec, int part, bool exr, bool multipart, const std::string& part_name,
                    std::vector<PlanLayer>& out) {
  const size_t first = out.size();
  for (int c = 0; c < spec.nchannels; ++c) {
    const std::string full = c < int(spec.channelnames.size()) ? spec.channelnames[c] : std::string();
    SplitChannelName sc;
    if (!exr) {
      sc.channel = full.empty() ? std::string(1, "RGBA"[std::min(c, 3)]) : full;
      sc.layer = spec.nchannels == 1 ? split_exr_channel_name(sc.channel).layer : std::string(kMainLayer);
    } else {
      sc = split_exr_channel_name(full);
      if (multipart && full.find('.') == std::string::npos) sc.layer = part_name;
    }
    // A channel whose layer already holds one of that name (bare "R" and
    // "rgba.R" in one file) goes to the first of "<layer>_2", "<layer>_3",
    // ... that does not, so every channel is kept and the set can be written
    // back.
    PlanLayer* pl = nullptr;
    for (int n = 1; !pl; ++n) {
      const std::string name = n == 1 ? sc.layer : sc.layer + "_" + std::to_string(n);
      for (size_t i = first; i < out.size() && !pl; ++i)
        if (out[i].name == name) pl = &out[i];
      if (pl && std::find(pl->short_names.begin(), pl->short_names.end(), sc.channel) != pl->short_names.end()) {
        pl = nullptr;
        continue;
      }
      if (!pl) {
        out.push_back(PlanLayer{name, part, {}, {}});
        pl = &out.back();
      }
    }
    pl->file_channels.push_back(c);
    pl->short_names.push_back(sc.channel);
  }
}

// Multi-part: renames layers whose name comes out of several parts after
// their part, then makes any remaining duplicates unique ("_2", "_3", ...).
void resolve_layer_names(std::vector<PlanLayer>& plan, const std::vector<std::string>& part_names) {
  std::map<std::string, std::set<int>> parts_of;
  std::map<int, int> layers_in_part;
  for (const PlanLayer& pl : plan) {
    parts_of[pl.name].insert(pl.part);
    ++layers_in_part[pl.part];
  }
  for (PlanLayer& pl : plan) {
    if (parts_of[pl.name].size() < 2) continue;
    const std::string& pn = part_names[size_t(pl.part)];
    pl.name = layers_in_part[pl.part] == 1 ? pn : pn + "." + pl.name;
  }
  std::set<std::string> used;
  for (PlanLayer& pl : plan) {
    std::string n = pl.name;
    for (int k = 2; used.count(n); ++k) n = pl.name + "_" + std::to_string(k);
    pl.name = n;
    used.insert(n);
  }
}

// Reads one part (subimage) into the layers, strip by strip: one decode of
// the file's native pixels per strip, converted straight into each layer.
Status read_part(ImageInput& in, int sub, const ImageSpec& spec, bool exr, std::vector<Layer>& layers,
                 const std::vector<ReadRun>& runs, int flip_sum, const std::string& where) {
  const size_t pixel_bytes = spec.pixel_bytes(true);
  const size_t scan_bytes = pixel_bytes * size_t(spec.width);
  const bool tiled = spec.tile_width > 0;
  const int align = tiled ? spec.tile_height : exr_chunk_lines(spec.get_string_attribute("compression"));
  const int rows = strip_rows(scan_bytes, align, spec.height);
  std::unique_ptr<std::byte[]> buf(new std::byte[scan_bytes * size_t(rows)]);

  const int yend = spec.y + spec.height;
  for (int y0 = spec.y; y0 < yend; y0 += rows) {
    const int y1 = std::min(y0 + rows, yend);
    const bool ok = tiled ? in.read_tiles(sub, 0, spec.x, spec.x + spec.width, y0, y1, spec.z, spec.z + 1, 0,
                                          spec.nchannels, OIIO::TypeUnknown, buf.get())
                          : in.read_scanlines(sub, 0, y0, y1, spec.z, 0, spec.nchannels, OIIO::TypeUnknown, buf.get());
    if (!ok) return Status::bad_input(where + "cannot read pixels: " + trimmed(in.geterror()));
    for (const ReadRun& run : runs) {
      Image& img = layers[run.layer].image;
      // File row y0 is canonical row flip_sum - y0; later file rows go down.
      float* dst = img.pixel(img.bounds().x1, flip_sum - y0) + run.slot;
      rows_to_float(y1 - y0, spec.width, run.count, buf.get() + run.offset, run.type, exr, std::ptrdiff_t(pixel_bytes),
                    std::ptrdiff_t(scan_bytes), dst, std::ptrdiff_t(img.nchannels() * sizeof(float)),
                    -img.row_bytes());
    }
  }
  return Status::ok();
}

Status read_layers_impl(LayerSet& dst, const std::string& path) {
  const std::string file = in_quotes(path);
  std::error_code ec;
  if (!fs::exists(path, ec)) return Status::bad_input(file + ": no such file");
  if (fs::is_directory(path, ec)) return Status::bad_input(file + ": is a directory, not an image file");
  {
    // What OpenEXR would allocate for the header (exr_header.h): its first
    // 64 KB hold any real header but for a large preview or ICC attribute,
    // whose size is still checked against the file's.
    std::ifstream probe(path, std::ios::binary);
    std::string head(64 * 1024, '\0');
    probe.read(head.data(), std::streamsize(head.size()));
    head.resize(size_t(probe.gcount()));
    const uint64_t size = fs::file_size(path, ec);
    if (Status s = check_exr_header_sizes(head, ec ? head.size() : size, file); !s) return s;
  }

  ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);  // keep straight alpha as stored
  std::unique_ptr<ImageInput> in = ImageInput::open(path, &config);
  if (!in) return Status::bad_input(file + ": cannot open: " + trimmed(OIIO::geterror()));

  const bool exr = std::string(in->format_name()) == "openexr";
  const int nparts = exr ? std::max(1, in->spec().get_int_attribute("oiio:subimages", 1)) : 1;
  const bool multipart = nparts > 1;
  auto part_where = [&](int s, const std::string& pname) {
    return multipart ? file + ": part " + std::to_string(s) + " " + in_quotes(pname) + ": " : file + ": ";
  };

  std::vector<ImageSpec> specs;
  std::vector<std::string> part_names;
  for (int s = 0; s < nparts; ++s) {
    ImageSpec sp = in->spec(s, 0);
    std::string pname = sp.get_string_attribute("oiio:subimagename");
    if (pname.empty()) pname = sp.get_string_attribute("name");
    if (pname.empty()) pname = "part" + std::to_string(s);
    const std::string where = part_where(s, pname);
    if (sp.undefined() || sp.nchannels <= 0)
      return Status::bad_input(where + "cannot read header: " + trimmed(in->geterror()));
    if (sp.deep)
      return Status::bad_input(where +
                               "deep image data is not supported (flatten it first, e.g. "
                               "oiiotool in.exr --flatten -o out.exr)");
    if (sp.depth > 1) return Status::bad_input(where + "volume images are not supported");
    if (sp.width <= 0 || sp.height <= 0 || sp.full_width <= 0 || sp.full_height <= 0)
      return Status::bad_input(where + "empty data or display window");
    // Every part is held as float32 before its pixels are read: a header
    // claiming more than OpenImageIO's own limit for an uncompressed image
    // (its "limits:imagesize_MB") is refused before anything is allocated,
    // as OpenImageIO refuses it in the readers that check it.
    const double mb = double(sp.width) * double(sp.height) * double(sp.nchannels) * 4.0 / (1024.0 * 1024.0);
    const int limit_mb = OIIO::get_int_attribute("limits:imagesize_MB", 32768);
    if (limit_mb > 0 && mb > double(limit_mb))
      return Status::bad_input(where + std::to_string(sp.width) + " x " + std::to_string(sp.height) + " x " +
                               std::to_string(sp.nchannels) + " channels is " + std::to_string(int64_t(mb)) +
                               " MB as float, over the limit of " + std::to_string(limit_mb) +
                               " MB (OpenImageIO's \"limits:imagesize_MB\"); a corrupt file?");
    specs.push_back(std::move(sp));
    part_names.push_back(std::move(pname));
  }

  // Plan the layers.
  std::vector<PlanLayer> plan;
  for (int s = 0; s < nparts; ++s) group_channels(specs[size_t(s)], s, exr, multipart, part_names[size_t(s)], plan);
  if (multipart) resolve_layer_names(plan, part_names);

  // The frame: display window and pixel aspect of the first part.
  LayerSet out;
  const ImageSpec& s0 = specs[0];
  out.display_window = Roi(s0.full_x, s0.full_y, s0.full_x + s0.full_width, s0.full_y + s0.full_height);
  const int flip_sum = s0.full_y + (s0.full_y + s0.full_height - 1);  // dy0 + dy1
  out.pixel_aspect = s0.get_float_attribute("PixelAspectRatio", 1.0f);
  if (!(out.pixel_aspect > 0.0f)) out.pixel_aspect = 1.0f;

  // Metadata: attributes shared by every part to the frame, the rest to the
  // layers of their part.
  std::vector<OIIO::ParamValueList> part_md;
  for (const ImageSpec& sp : specs) part_md.push_back(content_attributes(sp));
  for (const OIIO::ParamValue& p : part_md[0]) {
    bool shared = true;
    for (size_t s = 1; s < part_md.size() && shared; ++s) {
      const OIIO::ParamValue* q = part_md[s].find_pv(p.name().string());
      shared = q && same_param(p, *q);
    }
    if (shared) out.metadata.push_back(p);
  }

  for (const PlanLayer& pl : plan) {
    const ImageSpec& sp = specs[size_t(pl.part)];
    Layer layer;
    layer.name = pl.name;
    layer.channels = pl.short_names;
    layer.storage = StorageType::Half;
    for (int c : pl.file_channels) {
      const TypeDesc t = sp.channelformat(c);
      if (!(t == OIIO::TypeHalf || t.basetype == TypeDesc::UINT8 || t.basetype == TypeDesc::INT8))
        layer.storage = StorageType::Float;
    }
    // Canonical bounds: file row y maps to flip_sum - y.
    const Roi bounds(sp.x, flip_sum - (sp.y + sp.height - 1), sp.x + sp.width, flip_sum - sp.y + 1);
    layer.image = Image(bounds, int(pl.short_names.size()));
    if (multipart)
      for (const OIIO::ParamValue& p : part_md[size_t(pl.part)]) {
        const OIIO::ParamValue* shared = out.metadata.find_pv(p.name().string());
        if (!shared || !same_param(p, *shared)) layer.metadata.push_back(p);
      }
    out.layers.push_back(std::move(layer));
  }

  // Read each part once, scattering its channels into the layers.
  for (int s = 0; s < nparts; ++s) {
    const ImageSpec& sp = specs[size_t(s)];
    std::vector<size_t> chan_offset(size_t(sp.nchannels) + 1, 0);
    for (int c = 0; c < sp.nchannels; ++c)
      chan_offset[size_t(c) + 1] = chan_offset[size_t(c)] + sp.channelformat(c).size();
    std::vector<ReadRun> runs;
    for (size_t li = 0; li < plan.size(); ++li) {
      if (plan[li].part != s) continue;
      const std::vector<int>& fc = plan[li].file_channels;
      for (size_t k = 0; k < fc.size(); ++k) {
        const int c = fc[k];
        const TypeDesc t = sp.channelformat(c);
        const bool extends = !runs.empty() && runs.back().layer == li && runs.back().type == t &&
                             runs.back().slot + runs.back().count == int(k) && k > 0 && fc[k - 1] + 1 == c;
        if (extends)
          ++runs.back().count;
        else
          runs.push_back(ReadRun{li, int(k), 1, chan_offset[size_t(c)], t});
      }
    }
    Status st = read_part(*in, s, sp, exr, out.layers, runs, flip_sum, part_where(s, part_names[size_t(s)]));
    if (!st) return st;
  }
  in->close();
  (void)in->geterror();
  dst = std::move(out);
  return Status::ok();
}

// ---------------------------------------------------------------- writing --

// The float pixels of one layer (or one image) and where its channels go in
// a part.
struct OutRun {
  ConstImageView view;
  int first_channel = 0;
  StorageType storage = StorageType::Half;
};

struct OutPart {
  ImageSpec spec;
  Roi bounds;  // canonical data window
  std::vector<OutRun> runs;
  std::string where;  // "part 2 "shadow"" for messages, or empty
};

Status check_destination(const std::string& path) {
  const fs::path p(path);
  if (p.filename().empty()) return Status::bad_param(in_quotes(path) + ": no file name");
  const fs::path dir = p.parent_path().empty() ? fs::path(".") : p.parent_path();
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    return Status::error(in_quotes(path) + ": cannot write: directory " + in_quotes(dir.string()) + " does not exist");
  if (fs::is_directory(p, ec)) return Status::error(in_quotes(path) + ": cannot write: is a directory");
  return Status::ok();
}

Status check_compression(const std::string& path, const std::string& compression) {
  static const char* const kNames[] = {"none", "rle", "zip", "zips", "piz", "pxr24", "b44", "b44a", "dwaa", "dwab"};
  const size_t colon = compression.find(':');
  const std::string name = lowered(compression.substr(0, colon));
  bool known = false;
  for (const char* n : kNames) known |= name == n;
  bool level_ok = true;
  if (colon != std::string::npos) {
    const std::string level = compression.substr(colon + 1);
    level_ok = !level.empty() && std::all_of(level.begin(), level.end(), [](unsigned char c) { return std::isdigit(c); });
  }
  if (!known || !level_ok)
    return Status::bad_param(in_quotes(path) + ": unknown EXR compression " + in_quotes(compression) +
                             " (none, rle, zip, zips, piz, pxr24, b44, b44a, dwaa, dwab, optionally with :level)");
  return Status::ok();
}

// Writes one part's pixels: per strip, gathers every run into a native
// buffer (zero where no layer covers the data window), then hands it over.
Status write_part_pixels(ImageOutput& out, const OutPart& part, const Roi& disp, const std::string& where) {
  const ImageSpec& spec = part.spec;
  const size_t pixel_bytes = spec.pixel_bytes(true);
  const size_t scan_bytes = pixel_bytes * size_t(spec.width);
  std::vector<size_t> chan_offset(size_t(spec.nchannels) + 1, 0);
  for (int c = 0; c < spec.nchannels; ++c)
    chan_offset[size_t(c) + 1] = chan_offset[size_t(c)] + spec.channelformat(c).size();
  bool padded = false;
  for (const OutRun& r : part.runs) padded |= r.view.bounds() != part.bounds;

  const int flip_sum = disp.y1 + disp.y2 - 1;
  const int rows = strip_rows(scan_bytes, exr_chunk_lines(spec.get_string_attribute("compression")), spec.height);
  std::unique_ptr<std::byte[]> buf(new std::byte[scan_bytes * size_t(rows)]);
  const int yend = spec.y + spec.height;
  for (int y0 = spec.y; y0 < yend; y0 += rows) {
    const int y1 = std::min(y0 + rows, yend);
    if (padded) std::memset(buf.get(), 0, scan_bytes * size_t(y1 - y0));
    for (const OutRun& r : part.runs) {
      const Roi& b = r.view.bounds();
      // File rows of this run: canonical b.y2-1 .. b.y1, i.e. [flip_sum-b.y2+1, flip_sum-b.y1+1).
      const int f0 = std::max(y0, flip_sum - b.y2 + 1);
      const int f1 = std::min(y1, flip_sum - b.y1 + 1);
      if (f0 >= f1) continue;
      const float* src = r.view.pixel(b.x1, flip_sum - f0);
      std::byte* dst = buf.get() + size_t(f0 - y0) * scan_bytes + size_t(b.x1 - part.bounds.x1) * pixel_bytes +
                       chan_offset[size_t(r.first_channel)];
      rows_from_float(f1 - f0, b.width(), r.view.nchannels(), src, std::ptrdiff_t(r.view.nchannels() * sizeof(float)),
                      -r.view.row_bytes(), dst, r.storage, std::ptrdiff_t(pixel_bytes), std::ptrdiff_t(scan_bytes));
    }
    if (!out.write_scanlines(y0, y1, 0, OIIO::TypeUnknown, buf.get()))
      return Status::error(where + "cannot write pixels: " + trimmed(out.geterror()));
  }
  return Status::ok();
}

ImageSpec make_exr_spec(const Roi& b, const Roi& disp, const std::vector<std::string>& names,
                        const std::vector<StorageType>& storage) {
  bool any_half = false, any_float = false;
  for (StorageType s : storage) (s == StorageType::Half ? any_half : any_float) = true;
  ImageSpec spec(b.width(), b.height(), int(names.size()), any_float && !any_half ? OIIO::TypeFloat : OIIO::TypeHalf);
  spec.x = b.x1;
  spec.y = disp.y1 + disp.y2 - b.y2;  // the same involution as on read
  spec.full_x = disp.x1;
  spec.full_y = disp.y1;
  spec.full_width = disp.width();
  spec.full_height = disp.height();
  spec.channelnames = names;
  if (any_half && any_float) {
    spec.channelformats.clear();
    for (StorageType s : storage) spec.channelformats.push_back(s == StorageType::Half ? OIIO::TypeHalf : OIIO::TypeFloat);
  }
  spec.alpha_channel = -1;
  spec.z_channel = -1;
  for (size_t i = 0; i < names.size(); ++i) {
    if (names[i] == "A" && spec.alpha_channel < 0) spec.alpha_channel = int(i);
    if (names[i] == "Z" && spec.z_channel < 0) spec.z_channel = int(i);
  }
  return spec;
}

Status write_exr_parts(const std::string& path, std::vector<OutPart>& parts, const Roi& disp) {
  const std::string file = in_quotes(path);
  std::unique_ptr<ImageOutput> out = ImageOutput::create(path);
  if (!out) return Status::error(file + ": cannot create an EXR writer: " + trimmed(OIIO::geterror()));
  TempFile tmp(path);
  {
    std::vector<ImageSpec> specs;
    for (const OutPart& p : parts) {
      specs.push_back(p.spec);
      no_write_time(specs.back());
    }
    const bool ok = parts.size() == 1 ? out->open(tmp.path(), specs[0], ImageOutput::Create)
                                      : out->open(tmp.path(), int(specs.size()), specs.data());
    if (!ok) return Status::error(file + ": cannot create file: " + trimmed(out->geterror()));
    for (size_t i = 0; i < parts.size(); ++i) {
      if (i > 0 && !out->open(tmp.path(), specs[i], ImageOutput::AppendSubimage))
        return Status::error(file + ": " + parts[i].where + "cannot start part: " + trimmed(out->geterror()));
      Status st = write_part_pixels(*out, parts[i], disp, file + ": " + parts[i].where);
      if (!st) return st;
    }
    if (!out->close()) return Status::error(file + ": cannot finish file: " + trimmed(out->geterror()));
    out.reset();
  }
  return tmp.commit(path);
}

// Non-EXR formats: one image, quantised by OIIO.
Status write_preview(const std::string& path, ConstImageView view, const std::vector<std::string>& names,
                     const Roi& disp_in, const OIIO::ParamValueList* md, const WriteOptions& opt) {
  const std::string file = in_quotes(path);
  const std::string ext = extension_of(path);
  const bool jpeg = ext == ".jpg" || ext == ".jpeg";
  if (opt.bits != 8 && opt.bits != 16)
    return Status::bad_param(file + ": bits must be 8 or 16, not " + std::to_string(opt.bits));
  if (jpeg && opt.bits != 8) return Status::bad_param(file + ": JPEG files are 8 bits per channel only");
  if (jpeg && (opt.jpeg_quality < 1 || opt.jpeg_quality > 100))
    return Status::bad_param(file + ": JPEG quality must be 1..100, not " + std::to_string(opt.jpeg_quality));

  // These formats hold no data window: write exactly the display window.
  const Roi disp = disp_in.empty() ? view.bounds() : disp_in;
  Image padded;
  if (view.bounds() != disp) {
    padded = Image(disp, view.nchannels());
    const Roi common = roi_intersection(disp, view.bounds());
    for (int y = common.y1; y < common.y2; ++y)
      std::memcpy(padded.pixel(common.x1, y), view.pixel(common.x1, y),
                  size_t(common.width()) * size_t(view.nchannels()) * sizeof(float));
    view = padded.view();
  }

  std::unique_ptr<ImageOutput> out = ImageOutput::create(path);
  if (!out) return Status::error(file + ": no image writer for this file type: " + trimmed(OIIO::geterror()));
  ImageSpec spec(disp.width(), disp.height(), view.nchannels(), opt.bits == 16 ? OIIO::TypeUInt16 : OIIO::TypeUInt8);
  spec.channelnames = names;
  spec.alpha_channel = -1;
  for (size_t i = 0; i < names.size(); ++i)
    if (names[i] == "A") spec.alpha_channel = int(i);
  if (md) add_content_attributes(spec, *md);
  no_write_time(spec);
  if (jpeg) spec.attribute("compression", "jpeg:" + std::to_string(opt.jpeg_quality));

  TempFile tmp(path);
  {
    if (!out->open(tmp.path(), spec, ImageOutput::Create))
      return Status::error(file + ": cannot create file: " + trimmed(out->geterror()));
    const ConstImageView& v = view;
    if (!out->write_image(OIIO::TypeFloat, v.pixel(disp.x1, disp.y2 - 1), std::ptrdiff_t(v.nchannels() * sizeof(float)),
                          -v.row_bytes()))
      return Status::error(file + ": cannot write pixels: " + trimmed(out->geterror()));
    if (!out->close()) return Status::error(file + ": cannot finish file: " + trimmed(out->geterror()));
    out.reset();
  }
  return tmp.commit(path);
}

std::string layer_label(const Layer& l, size_t i) {
  return l.name.empty() ? "layer #" + std::to_string(i) : "layer " + in_quotes(l.name);
}

Status write_layers_impl(const std::string& path, const LayerSet& src, const WriteOptions& opt) {
  const std::string file = in_quotes(path);
  if (src.layers.empty()) return Status::bad_param(file + ": no layers to write");
  for (size_t i = 0; i < src.layers.size(); ++i) {
    const Layer& l = src.layers[i];
    // A layer with no name (read from a channel ".R") is written ".R" again;
    // a part needs a name.
    if (l.name.empty() && opt.multipart)
      return Status::bad_param(file + ": layer #" + std::to_string(i) + " has no name (a part needs one)");
    if (l.image.empty()) return Status::bad_param(file + ": " + layer_label(l, i) + " has no pixels");
    if (l.channels.size() != size_t(l.image.nchannels()))
      return Status::bad_param(file + ": " + layer_label(l, i) + " names " + std::to_string(l.channels.size()) +
                               " channels for an image of " + std::to_string(l.image.nchannels()));
    for (const std::string& c : l.channels)
      if (c.empty()) return Status::bad_param(file + ": " + layer_label(l, i) + " has a channel with no name");
  }
  Status st = check_destination(path);
  if (!st) return st;
  const Roi disp = src.display_window.empty() ? src.data_window() : src.display_window;

  if (!is_exr_path(path)) {
    if (src.layers.size() != 1)
      return Status::bad_param(file + ": this format holds one layer, not " + std::to_string(src.layers.size()) +
                               " (write an .exr, or pick the layer to write)");
    return write_preview(path, src.layers[0].image.view(), src.layers[0].channels, disp, &src.metadata, opt);
  }

  st = check_compression(path, opt.compression);
  if (!st) return st;

  auto finish_spec = [&](ImageSpec& spec, const Layer* part_layer) {
    add_content_attributes(spec, src.metadata);
    if (part_layer) {
      add_content_attributes(spec, part_layer->metadata);
      spec.attribute("oiio:subimagename", part_layer->name);
    }
    spec.attribute("compression", opt.compression);
    spec.attribute("PixelAspectRatio", src.pixel_aspect > 0.0f ? src.pixel_aspect : 1.0f);
  };

  std::vector<OutPart> parts;
  if (opt.multipart) {
    std::set<std::string> names;
    for (size_t i = 0; i < src.layers.size(); ++i) {
      const Layer& l = src.layers[i];
      if (!names.insert(l.name).second)
        return Status::bad_param(file + ": two layers are named " + in_quotes(l.name) + " (part names must be unique)");
      std::vector<std::string> chans;
      std::set<std::string> seen;
      for (size_t c = 0; c < l.channels.size(); ++c) {
        chans.push_back(l.exr_channel_name(c));
        if (!seen.insert(chans.back()).second)
          return Status::bad_param(file + ": " + layer_label(l, i) + ": channel " + in_quotes(chans.back()) + " appears twice");
      }
      OutPart p;
      p.bounds = l.image.bounds();
      const StorageType stored_as = opt.storage.value_or(l.storage);
      p.spec = make_exr_spec(p.bounds, disp, chans, std::vector<StorageType>(chans.size(), stored_as));
      finish_spec(p.spec, &l);
      p.runs.push_back(OutRun{l.image.view(), 0, stored_as});
      p.where = "part " + std::to_string(i) + " " + in_quotes(l.name) + ": ";
      parts.push_back(std::move(p));
    }
  } else {
    OutPart p;
    p.bounds = src.data_window();
    std::vector<std::string> chans;
    std::vector<StorageType> storage;
    std::map<std::string, std::string> owner;
    for (size_t i = 0; i < src.layers.size(); ++i) {
      const Layer& l = src.layers[i];
      const StorageType stored_as = opt.storage.value_or(l.storage);
      p.runs.push_back(OutRun{l.image.view(), int(chans.size()), stored_as});
      for (size_t c = 0; c < l.channels.size(); ++c) {
        const std::string full = l.exr_channel_name(c);
        auto [it, fresh] = owner.emplace(full, l.name);
        if (!fresh)
          return Status::bad_param(file + ": channel " + in_quotes(full) + " comes from both layer " + in_quotes(it->second) +
                                   " and layer " + in_quotes(l.name));
        chans.push_back(full);
        storage.push_back(stored_as);
      }
    }
    p.spec = make_exr_spec(p.bounds, disp, chans, storage);
    finish_spec(p.spec, nullptr);
    parts.push_back(std::move(p));
  }
  return write_exr_parts(path, parts, disp);
}

template <typename F>
Status guarded(const std::string& path, F&& f) {
  try {
    return f();
  } catch (const std::bad_alloc&) {
    return Status::error(in_quotes(path) + ": out of memory", StatusCode::OutOfMemory);
  } catch (const std::exception& e) {
    return Status::error(in_quotes(path) + ": " + e.what());
  }
}

}  // namespace

Status read_layers(LayerSet& dst, const std::string& path) {
  return guarded(path, [&] { return read_layers_impl(dst, path); });
}

Status read_layer_headers(std::vector<LayerHeader>& dst, const std::string& path) {
  dst.clear();
  return guarded(path, [&]() -> Status {
    const std::string file = in_quotes(path);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) return Status::bad_input(file + ": no such file");
    ImageSpec config;
    config.attribute("oiio:UnassociatedAlpha", 1);
    std::unique_ptr<ImageInput> in = ImageInput::open(path, &config);
    if (!in) return Status::bad_input(file + ": cannot open: " + trimmed(OIIO::geterror()));
    const bool exr = std::string(in->format_name()) == "openexr";
    const int nparts = exr ? std::max(1, in->spec().get_int_attribute("oiio:subimages", 1)) : 1;
    std::vector<PlanLayer> plan;
    std::vector<std::string> part_names;
    for (int s = 0; s < nparts; ++s) {
      const ImageSpec sp = in->spec(s, 0);
      if (sp.undefined() || sp.nchannels <= 0) return Status::bad_input(file + ": cannot read header");
      std::string pname = sp.get_string_attribute("oiio:subimagename");
      if (pname.empty()) pname = sp.get_string_attribute("name");
      if (pname.empty()) pname = "part" + std::to_string(s);
      group_channels(sp, s, exr, nparts > 1, pname, plan);
      part_names.push_back(std::move(pname));
    }
    if (nparts > 1) resolve_layer_names(plan, part_names);
    in->close();
    (void)in->geterror();
    for (const PlanLayer& pl : plan) dst.push_back({pl.name, pl.short_names});
    return Status::ok();
  });
}

Status write_layers(const std::string& path, const LayerSet& src, const WriteOptions& opt) {
  return guarded(path, [&] { return write_layers_impl(path, src, opt); });
}

Status write_image(const std::string& path, ConstImageView view, const std::vector<std::string>& channel_names,
                   const Roi& display_window) {
  return guarded(path, [&]() -> Status {
    const std::string file = in_quotes(path);
    if (!view.valid()) return Status::bad_param(file + ": no pixels to write");
    if (channel_names.size() != size_t(view.nchannels()))
      return Status::bad_param(file + ": " + std::to_string(channel_names.size()) + " channel names for an image of " +
                               std::to_string(view.nchannels()) + " channels");
    std::set<std::string> seen;
    for (const std::string& c : channel_names)
      if (c.empty() || !seen.insert(c).second)
        return Status::bad_param(file + ": channel names must be unique and non-empty");
    Status st = check_destination(path);
    if (!st) return st;
    const Roi disp = display_window.empty() ? view.bounds() : display_window;
    if (!is_exr_path(path)) return write_preview(path, view, channel_names, disp, nullptr, WriteOptions{});
    std::vector<OutPart> parts(1);
    parts[0].bounds = view.bounds();
    parts[0].spec = make_exr_spec(view.bounds(), disp, channel_names,
                                  std::vector<StorageType>(channel_names.size(), StorageType::Float));
    parts[0].spec.attribute("compression", "zip");
    parts[0].runs.push_back(OutRun{view, 0, StorageType::Float});
    return write_exr_parts(path, parts, disp);
  });
}

}  // namespace celfx
