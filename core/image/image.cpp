// SPDX-License-Identifier: Apache-2.0
#include "core/image/image.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#if defined(__linux__)
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace celfx {

double sample_bilinear(ConstImageView img, int channel, double x, double y) {
  const double fx = x - 0.5, fy = y - 0.5;
  const int x0 = int(std::floor(fx)), y0 = int(std::floor(fy));
  const double ax = fx - x0, ay = fy - y0;
  auto at = [&](int i, int j) {
    const float* v = img.pixel_checked(i, j);
    return v && std::isfinite(v[channel]) ? double(v[channel]) : 0.0;
  };
  return (1 - ay) * ((1 - ax) * at(x0, y0) + ax * at(x0 + 1, y0)) + ay * ((1 - ax) * at(x0, y0 + 1) + ax * at(x0 + 1, y0 + 1));
}

namespace image_detail {

// Under AddressSanitizer every block comes from calloc, which it guards with
// redzones (an mmap block has none, so an overrun of a large image would go
// unseen): the sanitizer build checks the memory, not its footprint.
#if defined(__linux__) && !defined(__SANITIZE_ADDRESS__)
// Blocks this large are mapped fresh (zero pages the system gives on first
// write); calloc would do so only above its mmap threshold, which glibc
// moves up to 32 MB as blocks are freed, and below it writes zeros over
// reused memory.
constexpr size_t kMapBytes = size_t(4) << 20;

void* zeroed_alloc(size_t bytes) {
  if (bytes < kMapBytes) return std::calloc(bytes ? bytes : 1, 1);
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  return p == MAP_FAILED ? nullptr : p;
}

void zeroed_free(void* p, size_t bytes) {
  if (!p) return;
  if (bytes < kMapBytes) std::free(p);
  else munmap(p, bytes);
}

void zeroed_release(void* block, size_t block_bytes, size_t from, size_t to) {
  if (block_bytes < kMapBytes || to <= from) return;
  static const size_t page = size_t(sysconf(_SC_PAGESIZE));
  const std::uintptr_t b = reinterpret_cast<std::uintptr_t>(block);
  const std::uintptr_t a = (b + from + page - 1) / page * page, e = (b + to) / page * page;
  if (e > a) madvise(reinterpret_cast<void*>(a), e - a, MADV_DONTNEED);
}
#else
void* zeroed_alloc(size_t bytes) { return std::calloc(bytes ? bytes : 1, 1); }
void zeroed_free(void* p, size_t) { std::free(p); }
void zeroed_release(void*, size_t, size_t, size_t) {}
#endif

}  // namespace image_detail

Image image_copy(ConstImageView src) {
  Image dst(src.bounds(), src.nchannels());
  const size_t row = size_t(src.width()) * size_t(src.nchannels()) * sizeof(float);
  for (int y = src.bounds().y1; y < src.bounds().y2; ++y)
    std::memcpy(dst.pixel(src.bounds().x1, y), src.pixel(src.bounds().x1, y), row);
  return dst;
}

void Image::crop(const Roi& r) {
  const Roi keep = roi_intersection(bounds_, r);
  if (keep == bounds_) return;
  if (keep.empty()) {
    *this = Image();
    return;
  }
  // Destination row k starts at k * new_row <= the source row's offset, and
  // rows go in increasing order, so each move reads ahead of what it writes.
  // Memory behind what is written and before the next row read is given
  // back as the rows move (in steps of at least kReleaseStep), and what lies
  // past the kept pixels at the end: so cropping an image mostly of zeros
  // (a node's output over its region of definition) costs no more memory
  // than the image did, and leaves what the kept pixels need.
  constexpr size_t kReleaseStep = size_t(2) << 20;
  const size_t row = size_t(keep.width()) * size_t(nchannels_);
  float* const base = pixels_.data();
  const size_t block_bytes = pixels_.capacity() * sizeof(float);
  float* dst = base;
  size_t released = 0;  // bytes of the block before this are given back or kept
  for (int y = keep.y1; y < keep.y2; ++y, dst += row) {
    std::memmove(dst, pixel(keep.x1, y), row * sizeof(float));
    const size_t written = size_t(dst + row - base) * sizeof(float);
    const size_t next_read =
        y + 1 < keep.y2 ? size_t(pixel(keep.x1, y + 1) - base) * sizeof(float) : block_bytes;
    released = std::max(released, written);
    if (next_read >= released + kReleaseStep) {
      image_detail::zeroed_release(base, block_bytes, released, next_read);
      released = next_read;
    }
  }
  image_detail::zeroed_release(base, block_bytes, std::max(released, size_t(dst - base) * sizeof(float)), block_bytes);
  pixels_.resize(size_t(keep.npixels()) * size_t(nchannels_));
  bounds_ = keep;
}

namespace {

// Index of the first pixel in [x0, x1) of row y with a channel != 0, or x1.
int first_nonzero(ConstImageView v, int y, int x0, int x1) {
  const int nc = v.nchannels();
  const float* p = v.pixel(x0, y);
  for (int x = x0; x < x1; ++x, p += nc)
    for (int c = 0; c < nc; ++c)
      if (p[c] != 0.0f) return x;
  return x1;
}

// Index of the last pixel in [x0, x1) of row y with a channel != 0, or x0 - 1.
int last_nonzero(ConstImageView v, int y, int x0, int x1) {
  const int nc = v.nchannels();
  for (int x = x1 - 1; x >= x0; --x) {
    const float* p = v.pixel(x, y);
    for (int c = 0; c < nc; ++c)
      if (p[c] != 0.0f) return x;
  }
  return x0 - 1;
}

}  // namespace

Roi nonzero_bounds(ConstImageView src) {
  if (!src.valid()) return Roi();
  const Roi& b = src.bounds();
  int y1 = b.y1;
  while (y1 < b.y2 && first_nonzero(src, y1, b.x1, b.x2) == b.x2) ++y1;
  if (y1 == b.y2) return Roi();
  int y2 = b.y2;
  while (first_nonzero(src, y2 - 1, b.x1, b.x2) == b.x2) --y2;
  int x1 = b.x2, x2 = b.x1;  // the columns known to hold a value: [x1, x2)
  for (int y = y1; y < y2; ++y) {
    x1 = first_nonzero(src, y, b.x1, x1);     // x1 when none
    x2 = last_nonzero(src, y, x2, b.x2) + 1;  // x2 when none
  }
  return Roi(x1, y1, x2, y2);
}

}  // namespace celfx
