// SPDX-License-Identifier: Apache-2.0
#include "core/io/sequence.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>

namespace celfx {
namespace {

namespace fs = std::filesystem;

std::string in_quotes(const std::string& s) { return "\"" + s + "\""; }

bool is_digit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

struct Token {
  size_t begin = 0, end = 0;
  int width = 0;
};

// Parses a decimal int (optionally signed) at text[pos]; advances pos.
bool parse_int(const std::string& text, size_t& pos, int& value) {
  size_t p = pos;
  bool neg = false;
  if (p < text.size() && (text[p] == '-' || text[p] == '+')) neg = text[p++] == '-';
  if (p >= text.size() || !is_digit(text[p])) return false;
  long long v = 0;
  while (p < text.size() && is_digit(text[p])) {
    v = v * 10 + (text[p++] - '0');
    if (v > INT_MAX) return false;
  }
  value = int(neg ? -v : v);
  pos = p;
  return true;
}

// The frame number as printf's "%0*d" writes it. Widths stop at 99 (parse
// refuses more), so 99 digits, a sign and the NUL always fit.
std::string frame_number(int frame, int width) {
  char buf[112];
  std::snprintf(buf, sizeof buf, "%0*d", width, frame);
  return buf;
}

constexpr int kMaxWidth = 99;

}  // namespace

Status FramePattern::parse(FramePattern& dst, const std::string& text) {
  std::vector<Token> tokens;
  for (size_t i = 0; i < text.size();) {
    const char c = text[i];
    if (c == '#' || c == '@') {
      size_t j = i;
      while (j < text.size() && (text[j] == '#' || text[j] == '@')) ++j;
      const int n = int(j - i);
      if (n > kMaxWidth)
        return Status::bad_param("frame pattern " + in_quotes(text) + ": a run of " + std::to_string(n) +
                                 " '#'/'@' is too wide (at most " + std::to_string(kMaxWidth) + " digits)");
      tokens.push_back(Token{i, j, n});
      i = j;
    } else if (c == '%') {
      size_t j = i + 1;
      while (j < text.size() && is_digit(text[j])) ++j;
      const bool letter = j < text.size() && std::isalpha(static_cast<unsigned char>(text[j]));
      if (letter && text[j] == 'd') {
        const std::string w = text.substr(i + 1, j - i - 1);
        if (w.size() > 2)
          return Status::bad_param("frame pattern " + in_quotes(text) + ": padding %" + w + "d is too wide");
        tokens.push_back(Token{i, j + 1, w.empty() ? 0 : std::stoi(w)});
        i = j + 1;
      } else if (letter) {
        return Status::bad_param("frame pattern " + in_quotes(text) + ": unsupported conversion " +
                                 in_quotes(text.substr(i, j + 1 - i)) + " (use %d, %4d or %04d)");
      } else {
        ++i;  // a literal '%' ("100%.png")
      }
    } else {
      ++i;
    }
  }
  if (tokens.size() > 1)
    return Status::bad_param("frame pattern " + in_quotes(text) + " has " + std::to_string(tokens.size()) +
                             " frame-number tokens; use exactly one");
  FramePattern p;
  p.pattern_ = text;
  if (tokens.empty()) {
    p.prefix_ = text;
  } else {
    p.prefix_ = text.substr(0, tokens[0].begin);
    p.suffix_ = text.substr(tokens[0].end);
    p.width_ = tokens[0].width;
  }
  dst = std::move(p);
  return Status::ok();
}

std::string FramePattern::path(int frame) const {
  if (!is_sequence()) return pattern_;
  return prefix_ + frame_number(frame, width_) + suffix_;
}

std::vector<int> FramePattern::frames_on_disk() const {
  std::vector<int> frames;
  if (!is_sequence()) return frames;
  // The directory is the part of the prefix up to its last separator.
  const size_t slash = prefix_.find_last_of('/');
  const std::string dir = slash == std::string::npos ? std::string(".") : prefix_.substr(0, slash + 1);
  const std::string name_prefix = slash == std::string::npos ? prefix_ : prefix_.substr(slash + 1);
  if (suffix_.find('/') != std::string::npos) return frames;  // token in a directory name: not scanned

  std::set<int> found;
  std::error_code ec;
  for (fs::directory_iterator it(dir.empty() ? "." : dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.size() <= name_prefix.size() + suffix_.size()) continue;
    if (name.compare(0, name_prefix.size(), name_prefix) != 0) continue;
    if (name.compare(name.size() - suffix_.size(), suffix_.size(), suffix_) != 0) continue;
    const std::string num = name.substr(name_prefix.size(), name.size() - name_prefix.size() - suffix_.size());
    size_t pos = 0;
    int frame = 0;
    if (num.empty() || num[0] == '+' || !parse_int(num, pos, frame) || pos != num.size()) continue;
    // Only names this pattern would write: "0007" matches ####, "7" does not.
    if (num != frame_number(frame, width_)) continue;
    std::error_code fec;
    if (it->is_directory(fec)) continue;
    found.insert(frame);
  }
  frames.assign(found.begin(), found.end());
  return frames;
}

Status parse_frame_range(std::vector<int>& dst, const std::string& text) {
  auto fail = [&](const std::string& why) { return Status::bad_param("frame range " + in_quotes(text) + ": " + why); };
  std::string s;
  for (char c : text)
    if (!std::isspace(static_cast<unsigned char>(c))) s += c;
  if (s.empty()) return fail("empty");

  std::vector<int> frames;
  size_t pos = 0;
  while (true) {
    const size_t item_begin = pos;
    int first = 0, last = 0, step = 1;
    if (!parse_int(s, pos, first)) return fail("expected a frame number at " + in_quotes(s.substr(item_begin)));
    last = first;
    if (pos < s.size() && s[pos] == '-') {
      ++pos;
      if (!parse_int(s, pos, last)) return fail("expected an end frame after " + in_quotes(s.substr(item_begin, pos - item_begin)));
      if (pos < s.size() && (s[pos] == 'x' || s[pos] == 'X')) {
        ++pos;
        if (!parse_int(s, pos, step)) return fail("expected a step after 'x'");
        if (step < 1) return fail("step must be 1 or more, not " + std::to_string(step));
      }
      if (last < first)
        return fail("end frame " + std::to_string(last) + " is before start frame " + std::to_string(first));
    }
    if ((int64_t(last) - first) / step + 1 + int64_t(frames.size()) > 10000000) return fail("more than 10 million frames");
    for (int64_t f = first; f <= last; f += step) frames.push_back(int(f));
    if (pos == s.size()) break;
    if (s[pos] != ',') return fail("unexpected " + in_quotes(s.substr(pos)));
    ++pos;
  }
  dst = std::move(frames);
  return Status::ok();
}

Status frame_path(std::string& out, const std::string& pattern, long frame, const std::string& what) {
  FramePattern p;
  const Status parsed = FramePattern::parse(p, pattern);
  if (!parsed || !p.is_sequence())
    return Status::bad_param(what + ": '" + pattern + "' needs one frame token (#### or %04d), " +
                             (parsed ? std::string("it has none") : parsed.message()));
  out = p.path(int(std::clamp(frame, long(INT_MIN), long(INT_MAX))));
  return Status::ok();
}


}  // namespace celfx
