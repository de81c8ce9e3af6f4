// SPDX-License-Identifier: Apache-2.0
#include "core/io/exr_header.h"

namespace celfx {
namespace {

constexpr uint32_t kExrMagic = 20000630;
constexpr uint32_t kMultiPartFlag = 0x1000;  // version field bit 12

uint32_t le32(const std::string& b, size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + size_t(i)]);
  return v;
}

// OpenEXR reads a value of these types as so many bytes whatever size the
// attribute declares, so the walk steps as it does to stay in step with it.
// -1: the declared size (string, stringvector, unknown types...).
int64_t fixed_value_size(const std::string& type) {
  static const struct {
    const char* type;
    int64_t bytes;
  } kSizes[] = {{"int", 4},       {"float", 4},       {"double", 8},         {"v2i", 8},          {"v2f", 8},
                {"v2d", 16},      {"v3i", 12},        {"v3f", 12},           {"v3d", 24},         {"box2i", 16},
                {"box2f", 16},    {"compression", 1}, {"lineOrder", 1},      {"envmap", 1},       {"deepImageState", 1},
                {"tiledesc", 9},  {"rational", 8},    {"chromaticities", 32}, {"m33f", 36},       {"m33d", 72},
                {"m44f", 64},     {"m44d", 128},      {"keycode", 28},       {"timecode", 8}};
  for (const auto& k : kSizes)
    if (type == k.type) return k.bytes;
  return -1;
}

}  // namespace

Status check_exr_header_sizes(const std::string& bytes, uint64_t file_size, const std::string& context) {
  if (bytes.size() < 8 || le32(bytes, 0) != kExrMagic) return Status::ok();
  const bool multipart = (le32(bytes, 4) & kMultiPartFlag) != 0;
  size_t pos = 8;
  // Headers: attributes (name\0 type\0 int32 size, value) up to an empty
  // name; a multi-part file has headers up to an empty one.
  while (true) {
    bool empty_header = true;
    while (true) {
      const size_t name_end = bytes.find('\0', pos);
      if (name_end == std::string::npos) return Status::ok();
      const std::string name = bytes.substr(pos, name_end - pos);
      pos = name_end + 1;
      if (name.empty()) break;  // end of this header
      empty_header = false;
      const size_t type_end = bytes.find('\0', pos);
      if (type_end == std::string::npos || type_end + 5 > bytes.size()) return Status::ok();
      const std::string type = bytes.substr(pos, type_end - pos);
      pos = type_end + 1;
      const int32_t size = static_cast<int32_t>(le32(bytes, pos));
      pos += 4;
      const uint64_t left = file_size > pos ? file_size - pos : 0;
      auto too_big = [&](uint64_t claimed, const std::string& what) {
        return Status::bad_input(context + ": malformed OpenEXR header: attribute '" + name + "' (" + type +
                                 ") claims " + std::to_string(claimed) + " bytes" + what + ", the file has " +
                                 std::to_string(left) + " left");
      };
      if (size < 0) return too_big(uint32_t(size), " (a negative size)");
      if (uint64_t(size) > left) return too_big(uint64_t(size), "");
      if (type == "chlist") {
        // Channel records (name\0, pixel type, linear, 3 reserved bytes, x
        // and y sampling) up to an empty name. OpenImageIO 2.4 aborts the
        // process on a pixel type OpenEXR does not define, so that is
        // refused here too.
        while (true) {
          const size_t end = bytes.find('\0', pos);
          if (end == std::string::npos) return Status::ok();
          if (end == pos) {
            pos = end + 1;
            break;
          }
          const std::string channel = bytes.substr(pos, end - pos);
          pos = end + 1;
          if (pos + 4 > bytes.size()) return Status::ok();
          const uint32_t pixel_type = le32(bytes, pos);
          if (pixel_type > 2)
            return Status::bad_input(context + ": malformed OpenEXR header: channel '" + channel +
                                     "' has pixel type " + std::to_string(pixel_type) +
                                     " (OpenEXR has 0 = uint, 1 = half, 2 = float)");
          pos += 16;
          if (pos > bytes.size()) return Status::ok();
        }
      } else if (type == "preview") {
        // Width and height, then width * height RGBA bytes (allocated first).
        if (pos + 8 > bytes.size()) return Status::ok();
        const uint64_t pixels = uint64_t(le32(bytes, pos)) * le32(bytes, pos + 4) * 4;
        if (pixels > left) return too_big(pixels, " of preview pixels");
        pos += 8 + size_t(pixels);
      } else {
        const int64_t fixed = fixed_value_size(type);
        pos += size_t(fixed >= 0 ? fixed : size);
      }
      if (pos > bytes.size()) return Status::ok();
    }
    if (!multipart || empty_header) return Status::ok();
  }
}

}  // namespace celfx
