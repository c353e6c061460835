#pragma once
// A strict JSON reader for the CLI's inputs (the results `--json` writes, read back by
// `graspdb export-grasps`): RFC 8259 objects, arrays, strings with every escape (\u with four hex digits, and
// surrogate pairs into UTF-8), numbers, true, false and null, and nothing else (no comments,
// trailing commas, NaN or leading zeros; a key given twice in one object is refused). Numbers
// are read by std::from_chars, so what JsonWriter writes (the shortest form that reads back)
// reads back to the same double. Errors are graspdb::Error naming the input, the line and
// column, and what was expected there. Input size and nesting depth are capped.

#include <charconv>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/file_bytes.hpp"

namespace graspdb::cli {

/// One JSON value, with where it starts in the input (1-based line and column).
struct JsonValue {
  enum class Kind { null, boolean, number, string, array, object };
  Kind kind = Kind::null;
  bool boolean = false;
  double number = 0.0;
  std::string text;
  std::vector<JsonValue> items;
  /// Members in input order.
  std::vector<std::pair<std::string, JsonValue>> members;
  std::size_t line = 1;
  std::size_t column = 1;

  /// The member `key` of an object, or nullptr (also when this is not an object).
  const JsonValue* find(std::string_view key) const {
    for (const auto& [name, value] : members) {
      if (name == key) return &value;
    }
    return nullptr;
  }

  // Declared here and defaulted below, where JsonValue is complete: clang 14 with libstdc++ 12
  // otherwise instantiates std::pair<std::string, JsonValue> while JsonValue is incomplete.
  JsonValue();
  JsonValue(const JsonValue&);
  JsonValue(JsonValue&&) noexcept;
  JsonValue& operator=(const JsonValue&);
  JsonValue& operator=(JsonValue&&) noexcept;
  ~JsonValue();
};

inline JsonValue::JsonValue() = default;
inline JsonValue::JsonValue(const JsonValue&) = default;
inline JsonValue::JsonValue(JsonValue&&) noexcept = default;
inline JsonValue& JsonValue::operator=(const JsonValue&) = default;
inline JsonValue& JsonValue::operator=(JsonValue&&) noexcept = default;
inline JsonValue::~JsonValue() = default;

/// The caps of `parse_json`: deeper nesting or a longer input is refused.
struct JsonLimits {
  std::size_t max_depth = 64;
  std::size_t max_bytes = std::size_t{64} << 20;
};

namespace json_parsing {

class Parser {
 public:
  Parser(std::string_view text, const std::string& input, const JsonLimits& limits)
      : text_(text), input_(input), limits_(limits) {}

  JsonValue document() {
    if (text_.size() > limits_.max_bytes) {
      throw Error(input_, "", "is " + std::to_string(text_.size()) + " bytes, more than the " +
                                  std::to_string(limits_.max_bytes) + " a JSON input may have");
    }
    skip_space();
    JsonValue v = value(0);
    skip_space();
    if (at_ < text_.size()) fail("expected the end of the input after the JSON value");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(input_, "line " + std::to_string(line_) + " column " +
                            std::to_string(at_ - line_start_ + 1),
                what);
  }

  void skip_space() {
    while (at_ < text_.size()) {
      const char c = text_[at_];
      if (c == '\n') {
        ++at_;
        ++line_;
        line_start_ = at_;
      } else if (c == ' ' || c == '\t' || c == '\r') {
        ++at_;
      } else {
        break;
      }
    }
  }

  bool take(char c) {
    if (at_ < text_.size() && text_[at_] == c) {
      ++at_;
      return true;
    }
    return false;
  }

  JsonValue value(std::size_t depth) {
    if (depth >= limits_.max_depth) {
      fail("nesting deeper than " + std::to_string(limits_.max_depth) + " levels");
    }
    JsonValue v;
    v.line = line_;
    v.column = at_ - line_start_ + 1;
    if (at_ >= text_.size()) fail("expected a value, found the end of the input");
    const char c = text_[at_];
    if (c == '{') {
      v.kind = JsonValue::Kind::object;
      object(v, depth);
    } else if (c == '[') {
      v.kind = JsonValue::Kind::array;
      array(v, depth);
    } else if (c == '"') {
      v.kind = JsonValue::Kind::string;
      v.text = string();
    } else if (c == '-' || (c >= '0' && c <= '9')) {
      v.kind = JsonValue::Kind::number;
      v.number = number();
    } else if (word("true")) {
      v.kind = JsonValue::Kind::boolean;
      v.boolean = true;
    } else if (word("false")) {
      v.kind = JsonValue::Kind::boolean;
    } else if (word("null")) {
      v.kind = JsonValue::Kind::null;
    } else {
      fail("expected a value (object, array, string, number, true, false or null)");
    }
    return v;
  }

  bool word(std::string_view w) {
    if (text_.substr(at_, w.size()) != w) return false;
    at_ += w.size();
    return true;
  }

  void object(JsonValue& v, std::size_t depth) {
    ++at_;
    skip_space();
    if (take('}')) return;
    while (true) {
      skip_space();
      if (at_ >= text_.size() || text_[at_] != '"') fail("expected a string key");
      std::string key = string();
      if (v.find(key)) fail("duplicate key \"" + key + "\"");
      skip_space();
      if (!take(':')) fail("expected ':' after the key \"" + key + "\"");
      skip_space();
      JsonValue member = value(depth + 1);
      v.members.emplace_back(std::move(key), std::move(member));
      skip_space();
      if (take('}')) return;
      if (!take(',')) fail("expected ',' or '}' in an object");
    }
  }

  void array(JsonValue& v, std::size_t depth) {
    ++at_;
    skip_space();
    if (take(']')) return;
    while (true) {
      skip_space();
      v.items.push_back(value(depth + 1));
      skip_space();
      if (take(']')) return;
      if (!take(',')) fail("expected ',' or ']' in an array");
    }
  }

  unsigned hex4() {
    if (text_.size() - at_ < 4) fail("expected 4 hexadecimal digits after \\u");
    unsigned code = 0;
    for (int i = 0; i < 4; ++i) {
      const char c = text_[at_++];
      code <<= 4;
      if (c >= '0' && c <= '9') {
        code |= static_cast<unsigned>(c - '0');
      } else if (c >= 'a' && c <= 'f') {
        code |= static_cast<unsigned>(c - 'a' + 10);
      } else if (c >= 'A' && c <= 'F') {
        code |= static_cast<unsigned>(c - 'A' + 10);
      } else {
        --at_;
        fail("expected 4 hexadecimal digits after \\u");
      }
    }
    return code;
  }

  static void append_utf8(std::string& out, std::uint32_t code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  std::string string() {
    ++at_;
    std::string out;
    while (true) {
      if (at_ >= text_.size()) fail("expected '\"' closing the string, found the end of the input");
      const char c = text_[at_];
      if (c == '"') {
        ++at_;
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20) fail("expected an escape (\\n, \\u00XX) for a control character in a string");
      ++at_;
      if (c != '\\') {
        out += c;
        continue;
      }
      if (at_ >= text_.size()) fail("expected an escape after '\\', found the end of the input");
      const char e = text_[at_++];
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
          std::uint32_t code = hex4();
          if (code >= 0xD800 && code < 0xDC00) {
            if (!(take('\\') && take('u'))) fail("expected \\u and a low surrogate after a high surrogate");
            const unsigned low = hex4();
            if (low < 0xDC00 || low >= 0xE000) fail("expected a low surrogate (\\uDC00 to \\uDFFF)");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          } else if (code >= 0xDC00 && code < 0xE000) {
            fail("a low surrogate without a high surrogate before it");
          }
          append_utf8(out, code);
          break;
        }
        default:
          --at_;
          fail(std::string("expected an escape (\\\" \\\\ \\/ \\b \\f \\n \\r \\t \\u), got '\\") + e + "'");
      }
    }
  }

  double number() {
    const std::size_t start = at_;
    const auto digits = [&] {
      const std::size_t from = at_;
      while (at_ < text_.size() && text_[at_] >= '0' && text_[at_] <= '9') ++at_;
      return at_ - from;
    };
    take('-');
    if (take('0')) {
      if (at_ < text_.size() && text_[at_] >= '0' && text_[at_] <= '9') fail("expected no leading zero in a number");
    } else if (digits() == 0) {
      fail("expected a digit in a number");
    }
    if (take('.') && digits() == 0) fail("expected a digit after the decimal point");
    if (take('e') || take('E')) {
      if (!take('+')) take('-');
      if (digits() == 0) fail("expected a digit in the exponent");
    }
    double result = 0.0;
    const char* first = text_.data() + start;
    const char* last = text_.data() + at_;
    const auto [ptr, ec] = std::from_chars(first, last, result);
    if (ec == std::errc::result_out_of_range) {
      at_ = start;
      fail("number " + std::string(first, last) + " is out of the range of a double");
    }
    if (ec != std::errc() || ptr != last) {
      at_ = start;
      fail("expected a number");
    }
    return result;
  }

  std::string_view text_;
  const std::string& input_;
  JsonLimits limits_;
  std::size_t at_ = 0;
  std::size_t line_ = 1;
  std::size_t line_start_ = 0;
};

}  // namespace json_parsing

/// The JSON document `text`, read from `input` (named in errors). Throws `graspdb::Error`
/// (input, "line L column C", what was expected) for anything that is not one JSON value.
inline JsonValue parse_json(std::string_view text, const std::string& input, const JsonLimits& limits = {}) {
  return json_parsing::Parser(text, input, limits).document();
}

/// The JSON document in the file at `path`.
inline JsonValue read_json_file(const std::filesystem::path& path, const JsonLimits& limits = {}) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > limits.max_bytes) {
    throw Error(path.string(), "", "is " + std::to_string(size) + " bytes, more than the " +
                                       std::to_string(limits.max_bytes) + " a JSON input may have");
  }
  const std::vector<char> bytes = read_file_bytes(path);
  return parse_json(std::string_view(bytes.data(), bytes.size()), path.string(), limits);
}

}  // namespace graspdb::cli
