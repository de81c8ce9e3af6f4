// SPDX-License-Identifier: Apache-2.0
#include "core/io/exr_header.h"

#include <cstring>

namespace celfx {
namespace {

constexpr uint32_t kExrMagic = 20000630;
constexpr uint32_t kMultiPartFlag = 0x1000;  // version field bit 12

uint32_t le32(const std::string& b, size_t at) {
  uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + size_t(i)]);
  return v;
}

}  // namespace

Status check_exr_header_sizes(const std::string& bytes, uint64_t file_size, const std::string& context) {
  if (bytes.size() < 8 || le32(bytes, 0) != kExrMagic) return Status::ok();
  const bool multipart = (le32(bytes, 4) & kMultiPartFlag) != 0;
  size_t pos = 8;
  // Headers: attributes (name\0 type\0 int32 size, value) up to an empty
  // name; a multi-part file has headers up to an empty one.
  for (int header = 0;; ++header) {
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
      if (size < 0 || uint64_t(size) > left)
        return Status::bad_input(context + ": malformed OpenEXR header: attribute '" + name + "' (" + type +
                                 ") claims " + std::to_string(size) + " bytes, the file has " +
                                 std::to_string(left) + " left");
      pos += size_t(size);
      if (pos > bytes.size()) return Status::ok();
    }
    if (!multipart || empty_header) return Status::ok();
  }
}

}  // namespace celfx
