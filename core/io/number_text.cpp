// SPDX-License-Identifier: Apache-2.0
#include "core/io/number_text.h"

#include <charconv>
#include <cmath>

namespace celfx {

std::optional<double> parse_number(std::string_view text) {
  // from_chars takes no '+' (strtod does, and users write "+3").
  if (text.size() > 1 && text[0] == '+' && text[1] != '-' && text[1] != '+') text.remove_prefix(1);
  double v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace celfx
