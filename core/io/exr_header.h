// SPDX-License-Identifier: Apache-2.0
#pragma once
// A check of an OpenEXR file's header structure before OpenEXR reads it.
//
// OpenEXR (3.1, as Debian 12 ships it) allocates the size an attribute
// claims before reading its value, so a 1 KB file whose header claims a
// 1.7 GB attribute makes the reader allocate (and the allocator clear) that
// much, per file; and OpenImageIO 2.4 aborts the process on an undefined
// channel pixel type. read_layers asks this check first. Both found by
// fuzz_image_read.

#include <cstdint>
#include <string>

#include "core/status.h"

namespace celfx {

/// Ok when `bytes` (the file's first bytes; `file_size` the whole file's)
/// does not start with the OpenEXR magic number, or when every header
/// attribute it walks claims a size from 0 to what is left of the file (and
/// a preview no more pixels than that), and every channel has a pixel type
/// OpenEXR defines (OpenImageIO 2.4 aborts on any other). The walk steps over each value as
/// OpenEXR reads it (fixed-size types by their size, channel lists up to
/// their empty name), so it stays in step with OpenEXR on a lying size.
/// Stops (ok) where `bytes` ends: OpenEXR then reports truncation itself.
/// Fails (BadInput) naming the attribute and both sizes; messages start with
/// `context` (the file name).
Status check_exr_header_sizes(const std::string& bytes, uint64_t file_size, const std::string& context);

}  // namespace celfx
