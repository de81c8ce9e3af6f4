// SPDX-License-Identifier: Apache-2.0
// Writing layers and images (exr_io.h): EXR parts (one per layer or all in
// one), other formats through OpenImageIO, always through a temporary file
// renamed into place.
#include "core/io/exr_io.h"

#include <OpenImageIO/imageio.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <utility>

#include "core/io/exr_detail.h"
#include "core/io/temp_file.h"

namespace celfx {
namespace {

using namespace exr_detail;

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

}  // namespace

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
