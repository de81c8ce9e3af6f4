// SPDX-License-Identifier: Apache-2.0
#include "core/color/color.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <mutex>
#include <system_error>
#include <thread>
#include <tuple>
#include <utility>

#include <OpenColorIO/OpenColorIO.h>

namespace OCIO = OCIO_NAMESPACE;

#ifndef CELFX_SOURCE_OCIO_CONFIG
#define CELFX_SOURCE_OCIO_CONFIG ""
#endif

namespace celfx {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

// Candidate locations of the shipped config, most specific first. The
// installed copy wins over the source tree so that an installed celfx keeps
// working after its build tree is gone, and a build-tree binary (which has
// no ../share/celfx next to it) still finds the config it was built with.
std::vector<std::string> shipped_config_candidates() {
  std::vector<std::string> out;
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec && !exe.empty())
    out.push_back((exe.parent_path() / ".." / "share" / "celfx" / "ocio" / "config.ocio").lexically_normal().string());
  const std::string source = CELFX_SOURCE_OCIO_CONFIG;
  if (!source.empty()) out.push_back(source);
  return out;
}

bool is_file(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec);
}

// Below this many pixels per thread, starting a thread costs more than the
// conversion it would take over (OCIO runs at tens of ns per pixel).
constexpr int64_t kMinPixelsPerThread = 16384;

int thread_count(int nthreads, const Roi& roi) {
  int n = nthreads > 0 ? nthreads : int(std::thread::hardware_concurrency());
  n = std::max(n, 1);
  n = int(std::min<int64_t>(n, roi.height()));
  n = int(std::min<int64_t>(n, std::max<int64_t>(1, roi.npixels() / kMinPixelsPerThread)));
  return std::max(n, 1);
}

// Runs fn(y_begin, y_end) over the rows of roi on up to `nthreads` threads.
// Each row is processed by exactly one call, and no call depends on
// another, so the split cannot change the result. The first error wins.
template <typename Fn>
Status parallel_rows(const Roi& roi, int nthreads, const Fn& fn) {
  const int n = thread_count(nthreads, roi);
  const int rows = roi.height();
  std::vector<std::string> errors(static_cast<size_t>(n));
  auto run = [&](int i) {
    const int y0 = roi.y1 + int(int64_t(rows) * i / n);
    const int y1 = roi.y1 + int(int64_t(rows) * (i + 1) / n);
    try {
      fn(y0, y1);
    } catch (const std::exception& e) {
      errors[size_t(i)] = e.what();
      if (errors[size_t(i)].empty()) errors[size_t(i)] = "unknown error";
    } catch (...) {
      errors[size_t(i)] = "unknown error";
    }
  };
  std::vector<std::thread> threads;
  threads.reserve(size_t(n - 1));
  for (int i = 1; i < n; ++i) {
    try {
      threads.emplace_back(run, i);
    } catch (const std::system_error&) {
      run(i);  // out of threads: do that share here rather than fail
    }
  }
  run(0);
  for (auto& t : threads) t.join();
  for (const auto& e : errors)
    if (!e.empty()) return Status::error(e);
  return Status::ok();
}

// The common body of the image functions: copy src into dst over roi (zero
// where src has no pixels), then run `proc` in place on the RGB of dst.
// Copying first and converting in place is what makes alpha and extra
// channels untouched by construction and in-place calls free: OCIO is only
// ever handed dst's RGB, through a 3-channel descriptor whose pixel stride
// spans the whole pixel, so it cannot write to any other channel.
Status apply_processor(const char* fn_name, ImageView dst, ConstImageView src, const ColorProcessor& proc, Roi roi,
                       int nthreads) {
  const std::string fn = fn_name;
  if (!dst.valid()) return Status::bad_input(fn + ": invalid destination image");
  if (!src.valid()) return Status::bad_input(fn + ": invalid source image");
  if (dst.nchannels() != src.nchannels())
    return Status::bad_input(fn + ": source has " + std::to_string(src.nchannels()) +
                             " channels but destination has " + std::to_string(dst.nchannels()));
  roi = roi.empty() ? dst.bounds() : roi_intersection(roi, dst.bounds());
  if (roi.empty()) return Status::ok();

  const int nch = dst.nchannels();
  const Roi covered = roi_intersection(roi, src.bounds());
  // Fewer than 3 channels is data; an identity processor (data spaces, same
  // space both sides) needs no OCIO call either.
  const bool convert = proc && nch >= 3 && !proc->isNoOp();

  auto rows = [&](int y0, int y1) {
    for (int y = y0; y < y1; ++y) {
      float* drow = dst.pixel(roi.x1, y);
      if (covered.empty() || y < covered.y1 || y >= covered.y2) {
        std::fill(drow, drow + size_t(roi.width()) * size_t(nch), 0.0f);
        continue;
      }
      float* d = dst.pixel(covered.x1, y);
      const float* s = src.pixel(covered.x1, y);
      std::fill(drow, d, 0.0f);
      std::fill(d + size_t(covered.width()) * size_t(nch), drow + size_t(roi.width()) * size_t(nch), 0.0f);
      if (d != s) std::memmove(d, s, size_t(covered.width()) * size_t(nch) * sizeof(float));
      if (!convert) continue;
      // One row per descriptor: rows may be padded or bottom-up (negative
      // row_bytes), which OCIO's image descriptors are not promised to take.
      OCIO::PackedImageDesc desc(d, covered.width(), 1, OCIO::CHANNEL_ORDERING_RGB, OCIO::BIT_DEPTH_F32,
                                 ptrdiff_t(sizeof(float)), ptrdiff_t(sizeof(float)) * nch,
                                 ptrdiff_t(sizeof(float)) * nch * covered.width());
      proc->apply(desc);
    }
  };
  Status s = parallel_rows(roi, nthreads, rows);
  if (!s) return Status::error(fn + ": " + s.message());
  return s;
}

// Resolves the config argument of the free functions.
Status config_or_default(const ColorConfig*& cfg, std::shared_ptr<const ColorConfig>& holder) {
  if (cfg) return Status::ok();
  try {
    holder = ColorConfig::default_config();
  } catch (const std::exception& e) {
    return Status::bad_input(e.what());
  }
  cfg = holder.get();
  return Status::ok();
}

}  // namespace

// ---------------------------------------------------------------------------
// ColorConfig

struct ColorConfig::Impl {
  std::string path;
  OCIO::ConstConfigRcPtr config;

  // The processor cache. Keys hold canonical colour-space names so aliases
  // share entries. Processors are built outside the lock (it can take a
  // while: LUT files, optimisation) and the first one inserted wins, so every
  // caller of a key gets the same object however the threads race.
  mutable std::mutex mutex;
  mutable std::map<std::pair<std::string, std::string>, ColorProcessor> cs_cache;
  mutable std::map<std::tuple<std::string, std::string, std::string>, ColorProcessor> dv_cache;
};

ColorConfig::ColorConfig(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ColorConfig::~ColorConfig() = default;

std::string ColorConfig::shipped_config_path() {
  for (const auto& p : shipped_config_candidates())
    if (is_file(p)) return p;
  return "";
}

Status ColorConfig::load(std::shared_ptr<const ColorConfig>& dst, const std::string& path) {
  std::string file = path;
  std::string origin;  // how the file was chosen, for error messages
  if (file.empty()) {
    const char* env = std::getenv("OCIO");
    if (env && *env) {
      file = env;
      origin = " (from $OCIO)";
    } else {
      file = shipped_config_path();
      if (file.empty()) {
        std::string where;
        for (const auto& p : shipped_config_candidates()) where += (where.empty() ? "" : " or ") + quote(p);
        return Status::bad_input("no OCIO config: $OCIO is not set and the shipped config is not at " +
                                 (where.empty() ? std::string("any known location") : where));
      }
      origin = " (shipped config)";
    }
  }
  const std::string what = "OCIO config " + quote(file) + origin;
  if (!is_file(file)) return Status::bad_input("cannot load " + what + ": no such file");
  OCIO::ConstConfigRcPtr config;
  try {
    config = OCIO::Config::CreateFromFile(file.c_str());
  } catch (const std::exception& e) {
    return Status::bad_input("cannot parse " + what + ": " + e.what());
  }
  if (!config) return Status::bad_input("cannot parse " + what);
  auto impl = std::make_unique<Impl>();
  impl->path = file;
  impl->config = std::move(config);
  dst = std::shared_ptr<const ColorConfig>(new ColorConfig(std::move(impl)));
  return Status::ok();
}

std::shared_ptr<const ColorConfig> ColorConfig::default_config() {
  static std::mutex mutex;
  static std::shared_ptr<const ColorConfig> cached;
  std::lock_guard<std::mutex> lock(mutex);
  if (!cached) {
    std::shared_ptr<const ColorConfig> cfg;
    Status s = load(cfg, "");
    if (!s) throw Error("celfx: no colour configuration: " + s.message(), s.code());
    cached = std::move(cfg);
  }
  return cached;
}

const std::string& ColorConfig::path() const { return impl_->path; }

std::shared_ptr<const OCIO::Config> ColorConfig::ocio_config() const { return impl_->config; }

Status ColorConfig::validate() const {
  try {
    impl_->config->validate();
  } catch (const std::exception& e) {
    return Status::bad_input("OCIO config " + quote(impl_->path) + " does not validate: " + e.what());
  }
  return Status::ok();
}

std::string ColorConfig::resolve(const std::string& name) const {
  if (name.empty()) return "";
  // getColorSpace takes names, roles and aliases (names first), unlike
  // getCanonicalName it never answers with a named transform.
  OCIO::ConstColorSpaceRcPtr cs = impl_->config->getColorSpace(name.c_str());
  return cs ? std::string(cs->getName()) : std::string();
}

bool ColorConfig::is_data(const std::string& name) const {
  OCIO::ConstColorSpaceRcPtr cs = name.empty() ? nullptr : impl_->config->getColorSpace(name.c_str());
  return cs && cs->isData();
}

std::string ColorConfig::working_space() const {
  std::string ws = resolve(OCIO::ROLE_SCENE_LINEAR);
  return ws.empty() ? resolve(OCIO::ROLE_REFERENCE) : ws;
}

std::vector<std::string> ColorConfig::colorspaces() const {
  std::vector<std::string> out;
  const auto& c = *impl_->config;
  const int n = c.getNumColorSpaces(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ACTIVE);
  for (int i = 0; i < n; ++i)
    out.emplace_back(c.getColorSpaceNameByIndex(OCIO::SEARCH_REFERENCE_SPACE_ALL, OCIO::COLORSPACE_ACTIVE, i));
  return out;
}

std::vector<std::string> ColorConfig::displays() const {
  std::vector<std::string> out;
  const int n = impl_->config->getNumDisplays();
  for (int i = 0; i < n; ++i) out.emplace_back(impl_->config->getDisplay(i));
  return out;
}

std::vector<std::string> ColorConfig::views(const std::string& display) const {
  std::vector<std::string> out;
  const auto ds = displays();
  if (std::find(ds.begin(), ds.end(), display) == ds.end()) return out;
  const int n = impl_->config->getNumViews(display.c_str());
  for (int i = 0; i < n; ++i) out.emplace_back(impl_->config->getView(display.c_str(), i));
  return out;
}

std::string ColorConfig::default_display() const {
  const char* d = impl_->config->getDefaultDisplay();
  return d ? d : "";
}

std::string ColorConfig::default_view(const std::string& display) const {
  const char* v = impl_->config->getDefaultView(display.c_str());
  return v ? v : "";
}

std::string ColorConfig::guess_file_colorspace(const std::string& oiio_colorspace_attr,
                                               const std::string& filename) const {
  // The first of `names` this config knows.
  auto first_of = [this](std::initializer_list<const char*> names) -> std::string {
    for (const char* n : names) {
      std::string r = resolve(n);
      if (!r.empty()) return r;
    }
    return "";
  };
  // Names configs commonly give the sRGB encoding: this config, the ACES
  // studio configs (v2 and v1), Blender.
  auto srgb = [&] { return first_of({"sRGB - Texture", "srgb_tx", "srgb_texture", "Utility - sRGB - Texture", "sRGB"}); };

  const std::string attr = oiio_colorspace_attr;
  if (!attr.empty()) {
    // 1. The config's own name for it.
    std::string r = resolve(attr);
    if (!r.empty()) return r;

    // 2. OIIO's conventional values. OIIO tags every float file it knows
    // nothing about "Linear", which means "the scene-linear of the
    // pipeline", so that maps to the working space, whereas the explicit
    // Rec.709 names keep their primaries when the config can express them.
    const std::string k = lower(attr);
    auto is = [&k](std::initializer_list<const char*> keys) {
      return std::any_of(keys.begin(), keys.end(), [&k](const char* key) { return k == key; });
    };
    if (is({"linear", "scene_linear", "scene-linear", "gamma1", "gamma1.0"})) r = working_space();
    else if (is({"lin_srgb", "lin_rec709", "lin_rec709_scene", "linear rec.709", "linear rec.709 (srgb)"}))
      r = first_of({"lin_rec709", "lin_srgb", "Linear Rec.709 (sRGB)", "Utility - Linear - sRGB"});
    else if (is({"srgb", "srgb_rec709_scene", "srgb_texture", "srgb_tx", "srgb - texture"}))
      r = srgb();
    else if (is({"gamma2.2", "gamma 2.2", "gamma22", "g22_rec709", "g22_rec709_scene"}))
      r = first_of({"Gamma 2.2 Rec.709", "g22_rec709", "Utility - Gamma 2.2 - Rec.709 - Texture"});
    else if (is({"raw", "data", "non-color", "utility - raw"}))
      r = first_of({OCIO::ROLE_DATA, "Raw", "Utility - Raw", "Non-Color"});
    if (!r.empty()) return r;
    // Unknown (e.g. "Rec709", "GammaX.Y" for other gammas): the file name
    // is a better guide than nothing.
  }

  if (!filename.empty()) {
    // 3. The config's file rules, when the config author wrote one that
    // matches (the Default rule alone says nothing about this file).
    try {
      if (!impl_->config->filepathOnlyMatchesDefaultRule(filename.c_str())) {
        std::string r = resolve(impl_->config->getColorSpaceFromFilepath(filename.c_str()));
        if (!r.empty()) return r;
      }
    } catch (const std::exception&) {
      // A broken rule in a user config must not stop a read; fall through.
    }

    // 4. Conventions by file type.
    const std::string name = std::filesystem::path(filename).filename().string();
    const size_t dot = name.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : lower(name.substr(dot + 1));
    auto ext_is = [&ext](std::initializer_list<const char*> exts) {
      return std::any_of(exts.begin(), exts.end(), [&ext](const char* e) { return ext == e; });
    };
    if (ext_is({"exr", "sxr", "mxr", "hdr", "rgbe", "pfm"})) {
      std::string r = working_space();
      if (!r.empty()) return r;
    } else if (ext_is({"png", "jpg", "jpeg", "jpe", "jfif", "gif", "bmp", "tga", "webp", "ppm", "pgm", "pnm"})) {
      std::string r = srgb();
      if (!r.empty()) return r;
    }
  }

  // 5. What the config says unknown files are.
  std::string r = resolve(OCIO::ROLE_DEFAULT);
  if (r.empty()) r = working_space();
  if (r.empty()) {
    const auto all = colorspaces();
    if (!all.empty()) r = all.front();
  }
  return r;
}

Status ColorConfig::processor(ColorProcessor& dst, const std::string& from, const std::string& to) const {
  const std::string src = resolve(from);
  if (src.empty())
    return Status::bad_param("unknown colour space " + quote(from) + " in OCIO config " + quote(impl_->path));
  const std::string dstcs = resolve(to);
  if (dstcs.empty())
    return Status::bad_param("unknown colour space " + quote(to) + " in OCIO config " + quote(impl_->path));
  const auto key = std::make_pair(src, dstcs);
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    auto it = impl_->cs_cache.find(key);
    if (it != impl_->cs_cache.end()) {
      dst = it->second;
      return Status::ok();
    }
  }
  ColorProcessor built;
  try {
    // Lossless optimisation: merges and drops ops but keeps exact pow/log
    // (OCIO's default would use fast approximations and LUT-based inverses,
    // whose errors accumulate over a compositing graph's round trips).
    built = impl_->config->getProcessor(src.c_str(), dstcs.c_str())
                ->getOptimizedCPUProcessor(OCIO::BIT_DEPTH_F32, OCIO::BIT_DEPTH_F32, OCIO::OPTIMIZATION_LOSSLESS);
  } catch (const std::exception& e) {
    return Status::error("cannot convert " + quote(src) + " to " + quote(dstcs) + ": " + e.what());
  }
  std::lock_guard<std::mutex> lock(impl_->mutex);
  dst = impl_->cs_cache.emplace(key, std::move(built)).first->second;
  return Status::ok();
}

Status ColorConfig::display_processor(ColorProcessor& dst, const std::string& from, const std::string& display,
                                      const std::string& view) const {
  const std::string src = resolve(from);
  if (src.empty())
    return Status::bad_param("unknown colour space " + quote(from) + " in OCIO config " + quote(impl_->path));
  const std::string d = display.empty() ? default_display() : display;
  const auto ds = displays();
  if (std::find(ds.begin(), ds.end(), d) == ds.end())
    return Status::bad_param("unknown display " + quote(d) + " in OCIO config " + quote(impl_->path));
  const std::string v = view.empty() ? default_view(d) : view;
  const auto vs = views(d);
  if (std::find(vs.begin(), vs.end(), v) == vs.end())
    return Status::bad_param("unknown view " + quote(v) + " of display " + quote(d) + " in OCIO config " +
                             quote(impl_->path));
  const auto key = std::make_tuple(src, d, v);
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    auto it = impl_->dv_cache.find(key);
    if (it != impl_->dv_cache.end()) {
      dst = it->second;
      return Status::ok();
    }
  }
  ColorProcessor built;
  try {
    built = impl_->config->getProcessor(src.c_str(), d.c_str(), v.c_str(), OCIO::TRANSFORM_DIR_FORWARD)
                ->getOptimizedCPUProcessor(OCIO::BIT_DEPTH_F32, OCIO::BIT_DEPTH_F32, OCIO::OPTIMIZATION_LOSSLESS);
  } catch (const std::exception& e) {
    return Status::error("cannot build display " + quote(d) + " view " + quote(v) + " from " + quote(src) + ": " +
                         e.what());
  }
  std::lock_guard<std::mutex> lock(impl_->mutex);
  dst = impl_->dv_cache.emplace(key, std::move(built)).first->second;
  return Status::ok();
}

size_t ColorConfig::processor_cache_size() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->cs_cache.size() + impl_->dv_cache.size();
}

// ---------------------------------------------------------------------------
// Free functions

Status convert_colorspace(ImageView dst, ConstImageView src, const std::string& from, const std::string& to, Roi roi,
                          int nthreads, const ColorConfig* cfg) {
  std::shared_ptr<const ColorConfig> holder;
  Status s = config_or_default(cfg, holder);
  if (!s) return Status::error("convert_colorspace: " + s.message(), s.code());
  ColorProcessor proc;
  // Names are checked even for 1- and 2-channel (data) images, so a typo is
  // caught whatever image happens to come first.
  s = cfg->processor(proc, from, to);
  if (!s) return Status::error("convert_colorspace: " + s.message(), s.code());
  return apply_processor("convert_colorspace", dst, src, proc, roi, nthreads);
}

Status apply_display_view(ImageView dst, ConstImageView src, const std::string& display, const std::string& view,
                          Roi roi, int nthreads, const ColorConfig* cfg) {
  std::shared_ptr<const ColorConfig> holder;
  Status s = config_or_default(cfg, holder);
  if (!s) return Status::error("apply_display_view: " + s.message(), s.code());
  const std::string ws = cfg->working_space();
  if (ws.empty())
    return Status::bad_input("apply_display_view: OCIO config " + quote(cfg->path()) +
                             " has no scene_linear or reference role");
  ColorProcessor proc;
  s = cfg->display_processor(proc, ws, display, view);
  if (!s) return Status::error("apply_display_view: " + s.message(), s.code());
  return apply_processor("apply_display_view", dst, src, proc, roi, nthreads);
}

Status convert_color(float rgb[3], const std::string& from, const std::string& to, const ColorConfig* cfg) {
  std::shared_ptr<const ColorConfig> holder;
  Status s = config_or_default(cfg, holder);
  if (!s) return Status::error("convert_color: " + s.message(), s.code());
  ColorProcessor proc;
  s = cfg->processor(proc, from, to);
  if (!s) return Status::error("convert_color: " + s.message(), s.code());
  try {
    proc->applyRGB(rgb);
  } catch (const std::exception& e) {
    return Status::error(std::string("convert_color: ") + e.what());
  }
  return Status::ok();
}

}  // namespace celfx
