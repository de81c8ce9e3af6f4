// SPDX-License-Identifier: Apache-2.0
#pragma once
// A small strict JSON reader (RFC 8259) for the fixed-schema files of this
// module (torque_file.h): the tree writes JSON by hand (HairInbetween's
// contour export) and links no JSON library, so this reads what those
// writers write. Strict: one value and only whitespace after it, no
// comments, no trailing commas, no NaN / Infinity, duplicate object keys an
// error; numbers as the JSON grammar has them, converted by std::from_chars (correctly
// rounded and locale-independent: a double printed by std::to_chars, the
// shortest form that round-trips, reads back bit for bit).
// Nesting is bounded (kMaxJsonDepth) so a hostile file cannot exhaust the
// stack. Errors name the line and column.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/status.h"

namespace celfx::motion_clone {

inline constexpr int kMaxJsonDepth = 64;

struct JsonValue {
  enum class Type { Null, Bool, Number, String, Array, Object };
  Type type = Type::Null;
  bool boolean = false;
  double number = 0;
  std::string string;
  std::vector<JsonValue> array;
  std::vector<std::pair<std::string, JsonValue>> object;  ///< in file order

  /// The member `key` of an object, or nullptr.
  const JsonValue* find(const std::string& key) const;
};

/// The name of a type, for messages ("number", "array", ...).
const char* json_type_name(JsonValue::Type t);

/// Parses `text`; fails (BadInput) with "line L, column C: what".
Status parse_json(JsonValue& out, std::string_view text);

}  // namespace celfx::motion_clone
