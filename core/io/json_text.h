// SPDX-License-Identifier: Apache-2.0
#pragma once
// JSON string text, written once for every file celfx writes as JSON (the
// contour export) or as YAML, whose double-quoted scalars take JSON's
// escapes (the farm's OpenJD bundles): '"' and '\' escaped, control
// characters as \u00XX, everything else (UTF-8 included) as it is.

#include <string>
#include <string_view>

namespace celfx {

/// `s` escaped for the inside of a JSON string.
std::string json_escape(std::string_view s);
/// `s` as a JSON string: escaped and in double quotes.
std::string json_quoted(std::string_view s);

}  // namespace celfx
