// SPDX-License-Identifier: Apache-2.0
#pragma once
// Small text helpers shared by the runner's parsers and file handling.

#include <algorithm>
#include <cctype>
#include <string>

namespace celfx::runner {

/// ASCII lower case: layer, option and extension names compare without case.
inline std::string to_lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return s;
}

}  // namespace celfx::runner
