// SPDX-License-Identifier: Apache-2.0
#pragma once
// Internal to core/io's EXR and image files (exr_read.cpp, exr_write.cpp):
// the helpers both sides use. Not part of the module's interface.

#include <OpenImageIO/imageio.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <new>
#include <string>

#include "core/io/exr_io.h"

namespace celfx::exr_detail {

namespace fs = std::filesystem;
using OIIO::ImageInput;
using OIIO::ImageOutput;
using OIIO::ImageSpec;
using OIIO::TypeDesc;

// Pixels move between files and layers in strips of about this many bytes
// (native file layout): large enough for OpenEXR to compress or decompress
// many chunks in parallel (a 4K frame of 16 half channels: 136 rows, 8 zip
// chunks), small enough to stay out of the way: the strip is held beside the
// frame being written while the next one renders (issue 20: at 64 MB it was
// a whole 1080p 16-channel frame, 2 RGBA float frames of a ShadowCaster
// render's peak).
constexpr size_t kStripBytes = size_t(16) << 20;

std::string in_quotes(const std::string& s);
/// OIIO's error text without its trailing blanks ("unknown error" if none).
std::string trimmed(std::string s);
std::string lowered(std::string s);
std::string extension_of(const std::string& path);
bool is_exr_path(const std::string& path);

// Attributes (exr_attributes.cpp): those that describe the file's layout
// rather than its content are dropped on read and recomputed on write.
bool is_structural(const std::string& name);
bool same_param(const OIIO::ParamValue& a, const OIIO::ParamValue& b);
OIIO::ParamValueList content_attributes(const OIIO::ImageSpec& spec);
void add_content_attributes(OIIO::ImageSpec& spec, const OIIO::ParamValueList& md);
/// No clock time in what is written: a frame's own DateTime, else an empty one.
void no_write_time(OIIO::ImageSpec& spec);

/// Scanlines per OpenEXR chunk; strips are a multiple so no chunk is split.
int exr_chunk_lines(const std::string& compression);
/// Rows per strip of about kStripBytes, a multiple of `multiple_of`.
int strip_rows(size_t scanline_bytes, int multiple_of, int height);

// Pixel conversion (half_convert.cpp): F16C where the CPU has it, values
// identical to Imath's.
/// File channels (type `st`, any layout) to float32 pixels. `uint_by_value`:
/// 32-bit unsigned values convert by value (EXR ids) rather than normalised.
void rows_to_float(int64_t nrows, int width, int nch, const std::byte* src, OIIO::TypeDesc st, bool uint_by_value,
                   std::ptrdiff_t sxs, std::ptrdiff_t sys, float* dst, std::ptrdiff_t dxs, std::ptrdiff_t dys);
/// float32 pixels to half or float file channels.
void rows_from_float(int64_t nrows, int width, int nch, const float* src, std::ptrdiff_t sxs, std::ptrdiff_t sys,
                     std::byte* dst, StorageType dt, std::ptrdiff_t dxs, std::ptrdiff_t dys);

/// `f()`, with out-of-memory and any exception a Status naming `path`.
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

}  // namespace celfx::exr_detail
