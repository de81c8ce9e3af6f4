// SPDX-License-Identifier: Apache-2.0
// Reading images into layers (exr_io.h): channels grouped into layers by
// the rules of layers.h, one part at a time, strip by strip.
#include "core/io/exr_io.h"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <utility>

#include "core/io/exr_detail.h"
#include "core/io/exr_header.h"

namespace celfx {
namespace {

using namespace exr_detail;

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

}  // namespace celfx
