#pragma once
/// \file
/// A forward-only reader over the bytes of a text mesh file (OFF, OBJ, ASCII STL, ASCII PLY):
/// blanks, comments, words and numbers parsed in place with std::from_chars, and errors that
/// name the line. It never allocates except to build an error message.

#include <algorithm>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <system_error>

#include "graspdb/core/error.hpp"

namespace graspdb::detail {

/// Separators within one line: space, tab, vertical tab, form feed and carriage return (so
/// CRLF files read like LF files).
constexpr bool is_blank(char c) noexcept {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

/// Any separator, the line feed included.
constexpr bool is_space(char c) noexcept {
  return is_blank(c) || c == '\n';
}

/// "line N" (1-based) of byte `offset` of `bytes`; counts line feeds only on error paths.
inline std::string line_location(std::span<const char> bytes, std::size_t offset) {
  offset = std::min(offset, bytes.size());
  const auto feeds =
      std::count(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(offset), '\n');
  return "line " + std::to_string(feeds + 1);
}

/// "byte N" (0-based offset), the location of errors in binary data.
inline std::string byte_location(std::size_t offset) {
  return "byte " + std::to_string(offset);
}

/// Up to 24 characters of the text at `p`, up to the next separator, with unprintable bytes
/// shown as '?', for quoting a bad token in an error message.
inline std::string quote_token(const char* p, const char* end) {
  std::string token;
  while (p != end && !is_space(*p) && token.size() < 24) {
    const auto c = static_cast<unsigned char>(*p++);
    token += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (p != end && !is_space(*p)) token += "...";
  return "'" + token + "'";
}

/// Whether `a` equals the lower-case keyword `b`, ignoring the case of `a`'s letters.
inline bool equals_ignoring_case(std::string_view a, std::string_view b) noexcept {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    char c = a[i];
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
    if (c != b[i]) return false;
  }
  return true;
}

/// Reads tokens from a text buffer. `comment` starts a comment running to the end of the line
/// ('\0' for formats without comments); with `line_continuation` a backslash right before a
/// line feed joins the two lines (OBJ).
class TextCursor {
 public:
  TextCursor(std::span<const char> bytes, const std::string& input, char comment = '\0',
             bool line_continuation = false) noexcept
      : begin_(bytes.data()),
        pos_(bytes.data()),
        end_(bytes.data() + bytes.size()),
        input_(input),
        comment_(comment),
        continuation_(line_continuation) {
    skip_utf8_bom();
  }

  bool at_end() const noexcept { return pos_ == end_; }
  std::size_t offset() const noexcept { return static_cast<std::size_t>(pos_ - begin_); }
  std::size_t remaining() const noexcept { return static_cast<std::size_t>(end_ - pos_); }
  /// The current byte, or '\0' at the end.
  char peek() const noexcept { return pos_ == end_ ? '\0' : *pos_; }
  /// Moves past `n` bytes (at most to the end).
  void advance(std::size_t n) noexcept { pos_ += std::min(n, remaining()); }

  /// Skips separators within the current line (and escaped line feeds, if enabled).
  void skip_blanks() noexcept {
    while (pos_ != end_) {
      if (is_blank(*pos_)) {
        ++pos_;
      } else if (continuation_ && *pos_ == '\\' && escapes_line_feed(pos_)) {
        pos_ = std::find(pos_, end_, '\n') + 1;
      } else {
        return;
      }
    }
  }

  /// Skips all separators, across lines. Comments are not skipped.
  void skip_space() noexcept {
    while (pos_ != end_ && is_space(*pos_)) ++pos_;
  }

  /// Skips separators, blank lines and comment lines until the next token or the end.
  void skip_space_and_comments() noexcept {
    for (;;) {
      skip_space();
      if (pos_ == end_ || comment_ == '\0' || *pos_ != comment_) return;
      skip_line();
    }
  }

  /// Moves past the end of the current line (past an escaped line feed too, if enabled).
  void skip_line() noexcept {
    for (;;) {
      const char* feed = std::find(pos_, end_, '\n');
      if (feed == end_) {
        pos_ = end_;
        return;
      }
      const bool escaped = continuation_ && escaped_feed(feed);
      pos_ = feed + 1;
      if (!escaped) return;
    }
  }

  /// After skip_blanks(): whether nothing but a comment is left on this line.
  bool at_line_end() const noexcept {
    return pos_ == end_ || *pos_ == '\n' || (comment_ != '\0' && *pos_ == comment_);
  }

  /// The run of non-separator bytes at the cursor (empty at a separator or the end).
  std::string_view word() noexcept {
    const char* start = pos_;
    while (pos_ != end_ && !is_space(*pos_)) ++pos_;
    return {start, static_cast<std::size_t>(pos_ - start)};
  }

  /// The word at the cursor, without moving past it.
  std::string_view peek_word() const noexcept {
    const char* stop = pos_;
    while (stop != end_ && !is_space(*stop)) ++stop;
    return {pos_, static_cast<std::size_t>(stop - pos_)};
  }

  /// Parses a floating-point number at the cursor; `what` names it in the error message.
  /// It must end at a separator, a comment or the end of the buffer. NaN and infinity are
  /// returned as parsed: callers decide whether they are allowed.
  double parse_double(std::string_view what) {
    const char* start = skip_plus();
    double value = 0.0;
    const auto [stop, ec] = std::from_chars(start, end_, value);
    if (ec == std::errc::result_out_of_range)
      fail("number out of range for " + std::string(what) + ": " + quote_token(pos_, end_));
    if (ec != std::errc() || !ends_token(stop)) fail_expected(what);
    pos_ = stop;
    return value;
  }

  /// Parses a decimal integer at the cursor. It must end at a separator, a comment, the end
  /// of the buffer, or the byte `stop_char` when that is not '\0' (OBJ's '/').
  std::int64_t parse_integer(std::string_view what, char stop_char = '\0') {
    const char* start = skip_plus();
    std::int64_t value = 0;
    const auto [stop, ec] = std::from_chars(start, end_, value);
    if (ec == std::errc::result_out_of_range)
      fail("integer out of range for " + std::string(what) + ": " + quote_token(pos_, end_));
    if (ec != std::errc() ||
        !(ends_token(stop) || (stop_char != '\0' && stop != end_ && *stop == stop_char))) {
      fail_expected(what);
    }
    pos_ = stop;
    return value;
  }

  /// Throws `Error(input, "line N", reason)` for the current line.
  [[noreturn]] void fail(const std::string& reason) const { fail_at(offset(), reason); }

  /// Throws `Error(input, "line N", reason)` for the line holding byte `at`.
  [[noreturn]] void fail_at(std::size_t at, const std::string& reason) const {
    throw Error(input_, line_location({begin_, static_cast<std::size_t>(end_ - begin_)}, at),
                reason);
  }

  /// Throws "expected <what>, found <token>" (or "... found end of line/file").
  [[noreturn]] void fail_expected(std::string_view what) const {
    std::string found;
    if (pos_ == end_) {
      found = "end of file";
    } else if (*pos_ == '\n' || *pos_ == '\r') {
      found = "end of line";
    } else {
      found = quote_token(pos_, end_);
    }
    fail("expected " + std::string(what) + ", found " + found);
  }

  const std::string& input() const noexcept { return input_; }

 private:
  void skip_utf8_bom() noexcept {
    if (remaining() >= 3 && static_cast<unsigned char>(pos_[0]) == 0xEF &&
        static_cast<unsigned char>(pos_[1]) == 0xBB &&
        static_cast<unsigned char>(pos_[2]) == 0xBF) {
      pos_ += 3;
    }
  }

  // from_chars rejects a leading '+'; text formats in the wild write one.
  const char* skip_plus() const noexcept {
    if (pos_ != end_ && *pos_ == '+' && pos_ + 1 != end_ && *(pos_ + 1) != '-' &&
        *(pos_ + 1) != '+') {
      return pos_ + 1;
    }
    return pos_;
  }

  bool ends_token(const char* p) const noexcept {
    return p == end_ || is_space(*p) || (comment_ != '\0' && *p == comment_);
  }

  // Whether the backslash at `p` is followed by an optional CR and a line feed.
  bool escapes_line_feed(const char* p) const noexcept {
    ++p;
    if (p != end_ && *p == '\r') ++p;
    return p != end_ && *p == '\n';
  }

  // Whether the line feed at `feed` is preceded by a backslash (and an optional CR).
  bool escaped_feed(const char* feed) const noexcept {
    const char* p = feed;
    if (p != pos_ && *(p - 1) == '\r') --p;
    return p != pos_ && *(p - 1) == '\\';
  }

  const char* begin_;
  const char* pos_;
  const char* end_;
  const std::string& input_;
  char comment_;
  bool continuation_;
};

}  // namespace graspdb::detail
