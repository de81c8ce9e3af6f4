// SPDX-License-Identifier: Apache-2.0
#include "core/io/json_text.h"

#include <cstdio>

namespace celfx {

std::string json_escape(std::string_view s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", unsigned(static_cast<unsigned char>(c)));
      o += b;
    } else {
      o += c;
    }
  }
  return o;
}

std::string json_quoted(std::string_view s) { return "\"" + json_escape(s) + "\""; }

}  // namespace celfx
