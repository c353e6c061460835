#pragma once
/// \file
/// The PLY header: its element and property declarations, parsed from the text before
/// `end_header`.

#include <array>
#include <charconv>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/io/detail/text_cursor.hpp"
#include "graspdb/geometry/io/ply_encoding.hpp"

namespace graspdb::detail {

/// The scalar types of PLY, under either of their two names (char/int8, ..., double/float64).
enum class PlyScalar : std::uint8_t { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

constexpr std::size_t scalar_bytes(PlyScalar type) noexcept {
  switch (type) {
    case PlyScalar::int8:
    case PlyScalar::uint8: return 1;
    case PlyScalar::int16:
    case PlyScalar::uint16: return 2;
    case PlyScalar::int32:
    case PlyScalar::uint32:
    case PlyScalar::float32: return 4;
    case PlyScalar::float64: return 8;
  }
  return 1;
}

constexpr bool is_integral(PlyScalar type) noexcept {
  return type != PlyScalar::float32 && type != PlyScalar::float64;
}

inline std::optional<PlyScalar> ply_scalar_named(std::string_view name) noexcept {
  struct Entry {
    std::string_view name;
    PlyScalar type;
  };
  static constexpr std::array<Entry, 16> names{{
      {"char", PlyScalar::int8},
      {"int8", PlyScalar::int8},
      {"uchar", PlyScalar::uint8},
      {"uint8", PlyScalar::uint8},
      {"short", PlyScalar::int16},
      {"int16", PlyScalar::int16},
      {"ushort", PlyScalar::uint16},
      {"uint16", PlyScalar::uint16},
      {"int", PlyScalar::int32},
      {"int32", PlyScalar::int32},
      {"uint", PlyScalar::uint32},
      {"uint32", PlyScalar::uint32},
      {"float", PlyScalar::float32},
      {"float32", PlyScalar::float32},
      {"double", PlyScalar::float64},
      {"float64", PlyScalar::float64},
  }};
  for (const Entry& entry : names) {
    if (entry.name == name) return entry.type;
  }
  return std::nullopt;
}

/// One property: a scalar, or a list (a count of `count_type`, then that many `type` items).
struct PlyProperty {
  std::string name;
  PlyScalar type = PlyScalar::float32;
  bool is_list = false;
  PlyScalar count_type = PlyScalar::uint8;
};

/// One element declaration and its properties, in file order.
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> properties;
  std::size_t declared_at = 0;  // byte offset of the `element` line, for error locations
  bool has_lists() const noexcept {
    for (const PlyProperty& property : properties) {
      if (property.is_list) return true;
    }
    return false;
  }
  /// The bytes of one binary record when it has no lists.
  std::size_t fixed_bytes() const noexcept {
    std::size_t bytes = 0;
    for (const PlyProperty& property : properties) bytes += scalar_bytes(property.type);
    return bytes;
  }
};

/// The parsed header; the body starts at `body_offset`.
struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::ascii;
  std::vector<PlyElement> elements;
  std::size_t body_offset = 0;
  std::size_t end_header_at = 0;  // byte offset of the `end_header` line
};

// Splits a header line into at most `N` blank-separated words; false if there are more.
template <std::size_t N>
bool split_words(std::string_view line, std::array<std::string_view, N>& words,
                 std::size_t& count) noexcept {
  count = 0;
  std::size_t i = 0;
  for (;;) {
    while (i < line.size() && is_blank(line[i])) ++i;
    if (i == line.size()) return true;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (count == N) return false;
    words[count++] = line.substr(start, i - start);
  }
}

inline PlyHeader parse_ply_header(std::span<const char> bytes, const std::string& input) {
  if (bytes.empty()) throw Error(input, "byte 0", "empty file");
  const std::string_view text(bytes.data(), bytes.size());
  const auto fail = [&](std::size_t at, const std::string& reason) -> void {
    throw Error(input, line_location(bytes, at), reason);
  };
  PlyHeader header;
  bool have_format = false;
  std::size_t pos = 0;
  for (std::size_t line_number = 1;; ++line_number) {
    if (pos >= text.size()) fail(text.size(), "truncated header: 'end_header' is missing");
    const std::size_t line_start = pos;
    std::size_t feed = text.find('\n', pos);
    const bool last_line = feed == std::string_view::npos;
    if (last_line) feed = text.size();
    pos = last_line ? text.size() : feed + 1;
    const std::string_view line = text.substr(line_start, feed - line_start);
    std::array<std::string_view, 6> w{};
    std::size_t n = 0;
    const bool fits = split_words(line, w, n);
    if (line_number == 1) {
      if (!(fits && n == 1 && w[0] == "ply"))
        fail(line_start, "not a PLY file: the first line must be 'ply'");
      continue;
    }
    if (n == 0) continue;
    const std::string_view keyword = w[0];
    if (keyword == "comment" || keyword == "obj_info") continue;
    const bool known = keyword == "format" || keyword == "element" || keyword == "property" ||
                       keyword == "end_header";
    if (!known)
      fail(line_start, "unknown header keyword " +
                           quote_token(keyword.data(), keyword.data() + keyword.size()));
    if (!fits) fail(line_start, "too many words on a header line");
    if (keyword == "format") {
      if (n != 3) fail(line_start, "expected 'format <encoding> 1.0'");
      if (w[1] == "ascii") {
        header.encoding = PlyEncoding::ascii;
      } else if (w[1] == "binary_little_endian") {
        header.encoding = PlyEncoding::binary_little_endian;
      } else if (w[1] == "binary_big_endian") {
        header.encoding = PlyEncoding::binary_big_endian;
      } else {
        fail(line_start, "unknown encoding " + quote_token(w[1].data(), w[1].data() + w[1].size()));
      }
      have_format = true;
    } else if (keyword == "element") {
      if (n != 3) fail(line_start, "expected 'element <name> <count>'");
      PlyElement element;
      element.name = std::string(w[1]);
      element.declared_at = line_start;
      const auto [stop, ec] =
          std::from_chars(w[2].data(), w[2].data() + w[2].size(), element.count);
      if (ec != std::errc() || stop != w[2].data() + w[2].size()) {
        fail(line_start, "element count is not a non-negative integer: " +
                             quote_token(w[2].data(), w[2].data() + w[2].size()));
      }
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) fail(line_start, "property declared before any element");
      PlyProperty property;
      const auto type_named = [&](std::string_view name) {
        const std::optional<PlyScalar> type = ply_scalar_named(name);
        if (!type)
          fail(line_start,
               "unknown property type " + quote_token(name.data(), name.data() + name.size()));
        return *type;
      };
      if (n == 5 && w[1] == "list") {
        property.is_list = true;
        property.count_type = type_named(w[2]);
        property.type = type_named(w[3]);
        property.name = std::string(w[4]);
        if (!is_integral(property.count_type))
          fail(line_start, "a list's count type must be an integer type");
      } else if (n == 3 && w[1] != "list") {
        property.type = type_named(w[1]);
        property.name = std::string(w[2]);
      } else {
        fail(
            line_start,
            "expected 'property <type> <name>' or 'property list <count type> <item type> <name>'");
      }
      header.elements.back().properties.push_back(std::move(property));
    } else {
      if (n != 1) fail(line_start, "unexpected words after 'end_header'");
      if (!have_format) fail(line_start, "the header has no 'format' line");
      header.end_header_at = line_start;
      header.body_offset = pos;
      return header;
    }
  }
}

}  // namespace graspdb::detail
