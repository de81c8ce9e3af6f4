// SPDX-License-Identifier: Apache-2.0
#pragma once
// Reading and writing frames (LayerSet, see layers.h) through OpenImageIO.
//
// Rules shared by every function here (each function documents only its
// exceptions):
//  * Destination first; the result is a Status. A failed Status names the file
//    and, where it applies, the part, layer or channel, followed by
//    OpenImageIO's own message. Nothing here throws or aborts on bad files.
//  * On failure the destination is left as it was: a LayerSet is only
//    replaced once the whole file has been read; a file is written to a
//    temporary file in the destination directory (".<name>.celfx-tmp-*") and
//    renamed over `path` only once complete, so a reader never sees a
//    half-written file and a failed write leaves nothing behind.
//  * Coordinates: files are y-down, celfx is y-up (roi.h). With [dy0, dy1] the
//    display window's inclusive y range in the file, file row y and canonical
//    row y' are related by  y' = dy0 + dy1 - y  (both ways: the mapping is its
//    own inverse, so write(read(f)) puts every pixel back where it was). x is
//    unchanged. The display window keeps its numbers (it maps onto itself);
//    each data window maps to a canonical Roi that may lie partly or wholly
//    outside it, as EXR allows.
//  * Pixels are float32 in memory. Values are never colour converted, clamped
//    or (un)premultiplied on read: 8/16-bit files give code / (2^bits - 1);
//    straight (unassociated) alpha stays straight, and the file's colour space
//    and alpha kind are recorded in metadata ("oiio:ColorSpace",
//    "oiio:UnassociatedAlpha" = 1) for the colour module to act on.
//  * Metadata: every attribute of the file is kept in LayerSet::metadata
//    except the structural ones, which are recomputed on write: channel list,
//    data/display windows, "PixelAspectRatio" (LayerSet::pixel_aspect),
//    "compression" and codec levels, tiling, line order, chunk count, part
//    name and count, and OIIO's bits-per-sample. A multi-part file's
//    attributes shared by every part go to LayerSet::metadata, the rest to
//    the Layer::metadata of the layers of their part.

#include <optional>
#include <string>
#include <vector>

#include "core/image/image.h"
#include "core/io/layers.h"
#include "core/status.h"

namespace celfx {

/// Reads every layer of the image file `path` into `dst` (replacing its
/// contents).
///  * EXR: single-part or multi-part (every part), scanline or tiled (first
///    mip level), any compression, half/float/uint channels (uint values are
///    converted to float by value, not normalised, and stored back as float).
///    Layers are formed by the naming rules in layers.h. Deep files are
///    rejected (BadInput).
///  * Other formats OIIO reads (PNG, TIFF, JPEG, ...): the first subimage, as
///    one layer (layers.h).
/// Failure codes: BadInput for missing, unreadable, truncated or unsupported
/// files.
Status read_layers(LayerSet& dst, const std::string& path);

/// One layer as a file's header describes it.
struct LayerHeader {
  std::string name;                   ///< as read_layers names it
  std::vector<std::string> channels;  ///< short names, as read_layers gives them
};

/// The layers read_layers would give for `path`, from its header alone (no
/// pixels are read): what a runner offers of a frame it has not read yet.
Status read_layer_headers(std::vector<LayerHeader>& dst, const std::string& path);

struct WriteOptions {
  /// EXR compression: "none", "rle", "zip", "zips", "piz", "pxr24", "b44",
  /// "b44a", "dwaa", "dwab"; a ":level" suffix ("dwaa:45", "zip:6") sets the
  /// codec level. Ignored for other formats.
  std::string compression = "zip";
  /// EXR: one part per layer (part name = layer name, data window = the
  /// layer's bounds). Otherwise one part whose data window is the union of the
  /// layers' bounds, layers with smaller bounds padded with zeros.
  bool multipart = false;
  /// EXR: every channel stored so, whatever each layer's Layer::storage says.
  std::optional<StorageType> storage;
  /// Non-EXR files: bits per channel, 8 or 16 (JPEG: 8 only).
  int bits = 8;
  /// JPEG quality, 1..100.
  int jpeg_quality = 95;
};

/// Writes `src` to `path`; the format follows the extension.
///  * EXR: every layer, each channel as half or float per Layer::storage,
///    channel names per Layer::exr_channel_name (so R, G, B, A of "rgba" are
///    un-prefixed), channel order within a layer as given (OpenEXR itself
///    stores channels sorted by name; readers, this one included, reorder
///    them), metadata written back.
///  * Other formats (previews): exactly one layer, quantised by OIIO to
///    opt.bits with clamping and rounding, no colour conversion. Straight
///    alpha is assumed only when metadata says "oiio:UnassociatedAlpha" = 1
///    (as read from a PNG); otherwise alpha is taken as premultiplied and
///    formats that store straight alpha (PNG) un-premultiply.
/// Failure codes: BadParam for bad options or an unwritable layer set (no
/// layers, mismatched channel counts, duplicate channel names, several layers
/// for a non-EXR format); Failed when the file cannot be created or written.
Status write_layers(const std::string& path, const LayerSet& src, const WriteOptions& opt = {});

/// Writes one image (previews, diff images): `channel_names` are the full
/// file channel names ("R", "G", "B", "A" or "diff.R"...), one per channel of
/// `view`. EXR files are written as float, zip compressed; other formats as in
/// write_layers (8-bit, alpha taken as premultiplied).
Status write_image(const std::string& path, ConstImageView view, const std::vector<std::string>& channel_names,
                   const Roi& display_window);

}  // namespace celfx
