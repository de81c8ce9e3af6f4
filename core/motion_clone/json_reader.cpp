// SPDX-License-Identifier: Apache-2.0
#include "core/motion_clone/json_reader.h"

#include <charconv>
#include <cmath>
#include <system_error>
#include <string>

namespace celfx::motion_clone {

const JsonValue* JsonValue::find(const std::string& key) const {
  for (const auto& kv : object)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

const char* json_type_name(JsonValue::Type t) {
  switch (t) {
    case JsonValue::Type::Null: return "null";
    case JsonValue::Type::Bool: return "boolean";
    case JsonValue::Type::Number: return "number";
    case JsonValue::Type::String: return "string";
    case JsonValue::Type::Array: return "array";
    case JsonValue::Type::Object: return "object";
  }
  return "?";
}

namespace {

class Parser {
 public:
  explicit Parser(std::string_view s) : s_(s) {}

  Status document(JsonValue& out) {
    ws();
    if (!value(out, 0)) return error();
    ws();
    if (at_ != s_.size()) {
      fail("unexpected text after the JSON value");
      return error();
    }
    return Status::ok();
  }

 private:
  std::string_view s_;
  size_t at_ = 0;
  std::string what_;
  size_t where_ = 0;

  bool fail(const std::string& what) {
    if (what_.empty()) {
      what_ = what;
      where_ = at_;
    }
    return false;
  }
  Status error() const {
    size_t line = 1, col = 1;
    for (size_t i = 0; i < where_ && i < s_.size(); ++i) {
      if (s_[i] == '\n') ++line, col = 1;
      else ++col;
    }
    return Status::bad_input("line " + std::to_string(line) + ", column " + std::to_string(col) + ": " + what_);
  }
  void ws() {
    while (at_ < s_.size() && (s_[at_] == ' ' || s_[at_] == '\t' || s_[at_] == '\n' || s_[at_] == '\r')) ++at_;
  }
  bool literal(std::string_view word) {
    if (s_.substr(at_, word.size()) != word) return fail("invalid literal");
    at_ += word.size();
    return true;
  }

  bool value(JsonValue& v, int depth) {
    if (depth > kMaxJsonDepth) return fail("nesting deeper than " + std::to_string(kMaxJsonDepth));
    if (at_ >= s_.size()) return fail("unexpected end of file, a value expected");
    const char c = s_[at_];
    v = JsonValue{};
    if (c == '{') return object(v, depth);
    if (c == '[') return array(v, depth);
    if (c == '"') {
      v.type = JsonValue::Type::String;
      return string(v.string);
    }
    if (c == 't') {
      v.type = JsonValue::Type::Bool;
      v.boolean = true;
      return literal("true");
    }
    if (c == 'f') {
      v.type = JsonValue::Type::Bool;
      return literal("false");
    }
    if (c == 'n') return literal("null");
    if (c == '-' || (c >= '0' && c <= '9')) {
      v.type = JsonValue::Type::Number;
      return number(v.number);
    }
    return fail(std::string("unexpected character '") + c + "'");
  }

  bool object(JsonValue& v, int depth) {
    v.type = JsonValue::Type::Object;
    ++at_;
    ws();
    if (at_ < s_.size() && s_[at_] == '}') return ++at_, true;
    for (;;) {
      ws();
      if (at_ >= s_.size() || s_[at_] != '"') return fail("an object key (a string) expected");
      std::string key;
      if (!string(key)) return false;
      if (v.find(key)) return fail("duplicate key \"" + key + "\"");
      ws();
      if (at_ >= s_.size() || s_[at_] != ':') return fail("':' expected after the key");
      ++at_;
      ws();
      JsonValue member;
      if (!value(member, depth + 1)) return false;
      v.object.emplace_back(std::move(key), std::move(member));
      ws();
      if (at_ < s_.size() && s_[at_] == ',') {
        ++at_;
        continue;
      }
      if (at_ < s_.size() && s_[at_] == '}') return ++at_, true;
      return fail("',' or '}' expected in an object");
    }
  }

  bool array(JsonValue& v, int depth) {
    v.type = JsonValue::Type::Array;
    ++at_;
    ws();
    if (at_ < s_.size() && s_[at_] == ']') return ++at_, true;
    for (;;) {
      ws();
      JsonValue item;
      if (!value(item, depth + 1)) return false;
      v.array.push_back(std::move(item));
      ws();
      if (at_ < s_.size() && s_[at_] == ',') {
        ++at_;
        continue;
      }
      if (at_ < s_.size() && s_[at_] == ']') return ++at_, true;
      return fail("',' or ']' expected in an array");
    }
  }

  bool hex4(unsigned& u) {
    if (at_ + 4 > s_.size()) return fail("a \\u escape needs four hex digits");
    u = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = s_[at_++];
      u <<= 4;
      if (c >= '0' && c <= '9') u |= unsigned(c - '0');
      else if (c >= 'a' && c <= 'f') u |= unsigned(c - 'a' + 10);
      else if (c >= 'A' && c <= 'F') u |= unsigned(c - 'A' + 10);
      else return fail("a \\u escape needs four hex digits");
    }
    return true;
  }
  static void utf8(std::string& o, unsigned cp) {
    if (cp < 0x80) o += char(cp);
    else if (cp < 0x800) o += char(0xC0 | (cp >> 6)), o += char(0x80 | (cp & 0x3F));
    else if (cp < 0x10000)
      o += char(0xE0 | (cp >> 12)), o += char(0x80 | ((cp >> 6) & 0x3F)), o += char(0x80 | (cp & 0x3F));
    else
      o += char(0xF0 | (cp >> 18)), o += char(0x80 | ((cp >> 12) & 0x3F)), o += char(0x80 | ((cp >> 6) & 0x3F)),
          o += char(0x80 | (cp & 0x3F));
  }

  bool string(std::string& out) {
    ++at_;  // the opening quote
    out.clear();
    for (;;) {
      if (at_ >= s_.size()) return fail("unterminated string");
      const char c = s_[at_++];
      if (c == '"') return true;
      if (static_cast<unsigned char>(c) < 0x20) return fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (at_ >= s_.size()) return fail("unterminated string");
      const char e = s_[at_++];
      switch (e) {
        case '"': out += '"'; break;
        case '\\': out += '\\'; break;
        case '/': out += '/'; break;
        case 'b': out += '\b'; break;
        case 'f': out += '\f'; break;
        case 'n': out += '\n'; break;
        case 'r': out += '\r'; break;
        case 't': out += '\t'; break;
        case 'u': {
          unsigned u = 0;
          if (!hex4(u)) return false;
          if (u >= 0xD800 && u < 0xDC00) {
            unsigned lo = 0;
            if (s_.substr(at_, 2) != "\\u") return fail("unpaired surrogate in a \\u escape");
            at_ += 2;
            if (!hex4(lo)) return false;
            if (lo < 0xDC00 || lo >= 0xE000) return fail("unpaired surrogate in a \\u escape");
            u = 0x10000 + ((u - 0xD800) << 10) + (lo - 0xDC00);
          } else if (u >= 0xDC00 && u < 0xE000) {
            return fail("unpaired surrogate in a \\u escape");
          }
          utf8(out, u);
          break;
        }
        default: return fail(std::string("invalid escape '\\") + e + "'");
      }
    }
  }

  bool number(double& out) {
    const size_t start = at_;
    auto digit = [&] { return at_ < s_.size() && s_[at_] >= '0' && s_[at_] <= '9'; };
    if (s_[at_] == '-') ++at_;
    if (!digit()) return fail("a digit expected in a number");
    if (s_[at_] == '0') ++at_;
    else while (digit()) ++at_;
    if (at_ < s_.size() && s_[at_] == '.') {
      ++at_;
      if (!digit()) return fail("a digit expected after the decimal point");
      while (digit()) ++at_;
    }
    if (at_ < s_.size() && (s_[at_] == 'e' || s_[at_] == 'E')) {
      ++at_;
      if (at_ < s_.size() && (s_[at_] == '+' || s_[at_] == '-')) ++at_;
      if (!digit()) return fail("a digit expected in the exponent");
      while (digit()) ++at_;
    }
    const std::string text(s_.substr(start, at_ - start));
    // from_chars: the correctly rounded double, whatever the C locale's
    // decimal point (an OFX host may set one).
    const std::from_chars_result r = std::from_chars(text.data(), text.data() + text.size(), out);
    if (r.ec != std::errc() || r.ptr != text.data() + text.size() || !std::isfinite(out)) {
      at_ = start;
      return fail("number " + text + " is out of range");
    }
    return true;
  }
};

}  // namespace

Status parse_json(JsonValue& out, std::string_view text) {
  out = JsonValue{};
  Parser p(text);
  Status s = p.document(out);
  if (!s) out = JsonValue{};
  return s;
}

}  // namespace celfx::motion_clone
