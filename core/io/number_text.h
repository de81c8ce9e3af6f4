// SPDX-License-Identifier: Apache-2.0
#pragma once
// Numbers in parameter and command-line text, read once for every reader
// (HairInbetween's lists and keySVG, celfx's options and --param values).

#include <optional>
#include <string_view>

namespace celfx {

/// The whole of `text` as a finite number: decimal or exponent notation as
/// C writes it ("12", "-0.5", "+3", "1e-3"), read the same whatever the
/// process's locale (a host may set one whose decimal point is a comma);
/// nullopt for anything else (empty text, blanks, a trailing character,
/// inf, nan).
std::optional<double> parse_number(std::string_view text);

}  // namespace celfx
