// SPDX-License-Identifier: Apache-2.0
#pragma once
// Colour management for celfx core, on OpenColorIO 2.
//
// A ColorConfig wraps one OCIO config (the shipped share/ocio/config.ocio, or
// whatever $OCIO names) together with a cache of CPU processors, because
// building an OCIO processor costs far more than applying it and effects ask
// for the same few conversions on every tile of every frame.
//
// Shared rules of the image functions (convert_colorspace, apply_display_view);
// each function documents only where it departs from them:
//
//  * Destination first, then the source, then the parameters, then `roi`,
//    `nthreads` and `cfg`, in the manner of OpenImageIO's ImageBufAlgo.
//  * The result is a celfx::Status. Bad arguments (unknown colour space,
//    display or view, mismatched channel counts, invalid views) are reported
//    before any pixel is written; the message names the offending value.
//  * `roi` is in the canonical pixel frame (core/image/roi.h). Empty means all
//    of dst; otherwise it is clipped to dst's bounds. Pixels outside the roi
//    are never touched. Pixels of the roi that src does not cover are set to 0
//    in every channel without conversion: outside an image there is nothing,
//    not black of some colour space (log spaces would turn 0 into grey).
//  * src and dst have the same number of channels. Channels 0-2 are RGB and
//    are converted; channel 3 (alpha) and any further channels are copied
//    unchanged, bit for bit. Images with fewer than 3 channels are data (a
//    matte, a depth) and are copied unchanged.
//  * dst may be the very same pixels as src (in-place conversion); any other
//    overlap of the two is undefined.
//  * `nthreads` <= 0 means std::thread::hardware_concurrency(). Work is split
//    by rows, and regions too small to be worth a thread use fewer threads.
//    OCIO's CPU path is per pixel, so the result is bitwise identical for any
//    thread count.
//  * `cfg` nullptr means ColorConfig::default_config().
//  * Colour-space names may be names, aliases or roles of the config, looked
//    up case-insensitively as OCIO does ("srgb", "scene_linear", "Raw").
//
// Everything here is thread-safe: a ColorConfig is immutable apart from its
// processor cache, which is guarded by a mutex.

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include <OpenColorIO/OpenColorABI.h>

#include "core/image/image.h"
#include "core/status.h"

// Forward declarations keep OpenColorIO.h (large) out of every includer.
namespace OCIO_NAMESPACE {
class Config;
class CPUProcessor;
}  // namespace OCIO_NAMESPACE

namespace celfx {

/// A CPU processor for float32 RGB(A) pixels; const, so shareable by threads.
using ColorProcessor = std::shared_ptr<const OCIO_NAMESPACE::CPUProcessor>;

class ColorConfig {
 public:
  /// Loads the OCIO config at `path` into `dst`. An empty path means $OCIO
  /// when that is set and non-empty, else the shipped config (see
  /// shipped_config_path). A file that is missing or cannot be parsed gives a
  /// BadInput error naming the file (and saying when it came from $OCIO).
  /// The config is not validated here — configs in the wild often carry
  /// harmless validation errors that OCIO itself tolerates; see validate().
  static Status load(std::shared_ptr<const ColorConfig>& dst, const std::string& path = "");

  /// The config every function uses when given none: load("") on first use,
  /// then cached for the life of the process (later changes to $OCIO are
  /// ignored, so all effects agree on one config). Thread-safe. Throws
  /// celfx::Error when no config loads; a later call tries again.
  static std::shared_ptr<const ColorConfig> default_config();

  /// Where the shipped config is: `<exe dir>/../share/celfx/ocio/config.ocio`
  /// (the installed layout) if that exists, else the copy in the source tree
  /// celfx was built from. Empty when neither exists.
  static std::string shipped_config_path();

  ColorConfig(const ColorConfig&) = delete;
  ColorConfig& operator=(const ColorConfig&) = delete;
  ~ColorConfig();

  /// The file this config was loaded from.
  const std::string& path() const;
  /// OCIO's thorough check of the config (Config::validate), as a Status.
  Status validate() const;
  /// The underlying OCIO config, for what this class does not wrap.
  std::shared_ptr<const OCIO_NAMESPACE::Config> ocio_config() const;

  /// The working space: the colour space of the scene_linear role (falling
  /// back to the reference role); empty if the config has neither.
  std::string working_space() const;
  /// Names of the active colour spaces, scene- and display-referred, in
  /// config order.
  std::vector<std::string> colorspaces() const;
  /// Active displays, in config order; views of one display (empty when the
  /// display is unknown).
  std::vector<std::string> displays() const;
  std::vector<std::string> views(const std::string& display) const;
  std::string default_display() const;
  std::string default_view(const std::string& display) const;

  /// The colour-space name that `name` (a colour-space name, an alias or a
  /// role, any case) refers to; empty when it refers to none.
  std::string resolve(const std::string& name) const;
  /// Whether `name` resolves to a data colour space (isdata: true).
  bool is_data(const std::string& name) const;

  /// The colour space of a file's pixels, from OpenImageIO's "oiio:ColorSpace"
  /// attribute (may be empty) and the file name. In order:
  ///  1. the attribute, if it resolves in this config (name, alias, role);
  ///  2. the attribute read as one of OIIO's conventional values — "Linear"
  ///     and "scene_linear" mean the working space, "lin_srgb"/"lin_rec709"
  ///     linear Rec.709, "sRGB" the sRGB encoding, "Gamma2.2" a 2.2 power,
  ///     "Raw"/"data" the data role — looked up under the names common
  ///     configs use for them;
  ///  3. the config's file rules, if a rule other than Default matches;
  ///  4. the extension: float formats (exr, hdr, pfm) are the working space,
  ///     8/16-bit formats (png, jpg, gif, bmp, tga, webp, ppm) sRGB;
  ///  5. the default role, else the working space.
  /// Always a colour space of this config unless the config has no colour
  /// spaces at all.
  std::string guess_file_colorspace(const std::string& oiio_colorspace_attr,
                                    const std::string& filename) const;

  /// The cached processor converting colour space `from` to `to` (float32,
  /// optimised losslessly). Names are resolved first, so an alias and the
  /// name it stands for share one entry. BadParam naming an unknown name.
  Status processor(ColorProcessor& dst, const std::string& from, const std::string& to) const;
  /// The cached processor from colour space `from` to `display`/`view`.
  /// Empty display/view mean the config's defaults. BadParam naming an
  /// unknown display or view.
  Status display_processor(ColorProcessor& dst, const std::string& from, const std::string& display,
                           const std::string& view) const;
  /// Number of processors cached so far (both kinds); for tests and stats.
  /// The cache is never trimmed: a config has few colour spaces, so the
  /// number of distinct pairs stays small.
  size_t processor_cache_size() const;

 private:
  struct Impl;
  explicit ColorConfig(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

/// Converts the RGB of src from colour space `from` to `to` into dst.
Status convert_colorspace(ImageView dst, ConstImageView src, const std::string& from, const std::string& to,
                          Roi roi = {}, int nthreads = 0, const ColorConfig* cfg = nullptr);

/// Display-referred pixels for previews (PNG, screen): src, in the config's
/// working space, through the `display`/`view` transform (empty = the
/// config's default display / its default view).
///
/// Alpha: the transform is applied to the RGB as stored — premultiplied —
/// with no un-premultiply/re-premultiply, and alpha is copied unchanged.
/// For premultiplied layers this is exactly the layer composited over black
/// in scene-linear and then viewed, i.e. what the compositor shows; writing
/// the RGB alone (or with alpha forced to 1) gives a correct over-black
/// preview. Un-premultiplying first would give a*view(c) instead of
/// view(a*c): darker semi-transparent edges over black with a concave
/// display curve, and noise blown up where alpha is tiny. A caller that
/// wants straight-alpha PNGs for display-space compositing must divide the
/// result by alpha itself.
Status apply_display_view(ImageView dst, ConstImageView src, const std::string& display, const std::string& view,
                          Roi roi = {}, int nthreads = 0, const ColorConfig* cfg = nullptr);

/// Converts one colour (an effect's colour parameter) in place.
Status convert_color(float rgb[3], const std::string& from, const std::string& to,
                     const ColorConfig* cfg = nullptr);

}  // namespace celfx
