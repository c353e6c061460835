#pragma once
/// \file
/// The text encodings of the database's array columns, shared by the SQLite store and the
/// CGDB text format: brace arrays `{a,b,c}` (PostgreSQL's array literal, as the CGDB stores
/// joints and positions), doubles in their shortest round-trip form, and exact decimal
/// rescaling (metres <-> millimetres) by shifting the decimal exponent of that form.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "graspdb/core/number_text.hpp"
#include "graspdb/core/types.hpp"

namespace graspdb::detail {

/// `text` quoted for an error message: at most `max_bytes` bytes of it between single
/// quotes, every byte outside printable ASCII (and the backslash) as `\xNN`, and "..." with
/// the full length when it was cut, so a corrupt field never puts raw binary on a terminal.
inline std::string quoted_excerpt(std::string_view text, std::size_t max_bytes = 48) {
  static constexpr char hex[] = "0123456789abcdef";
  std::string out = "'";
  const std::size_t shown = std::min(text.size(), max_bytes);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += hex[c >> 4];
      out += hex[c & 0xf];
    }
  }
  out += '\'';
  if (shown < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

/// Why `text` is not printable UTF-8, or empty when it is: well-formed UTF-8 (no overlong
/// forms, surrogates or code points past U+10FFFF) without control characters (C0, DEL,
/// C1: U+0000-U+001F, U+007F-U+009F; so no NUL, tab or line break).
inline std::string printable_utf8_problem(std::string_view text) {
  std::size_t i = 0;
  while (i < text.size()) {
    const auto lead = static_cast<unsigned char>(text[i]);
    std::uint32_t code = lead;
    std::size_t length = 1;
    if (lead >= 0xc2 && lead <= 0xdf) {
      length = 2;
      code = lead & 0x1fu;
    } else if (lead >= 0xe0 && lead <= 0xef) {
      length = 3;
      code = lead & 0x0fu;
    } else if (lead >= 0xf0 && lead <= 0xf4) {
      length = 4;
      code = lead & 0x07u;
    } else if (lead >= 0x80) {
      return "invalid UTF-8 at byte " + std::to_string(i);
    }
    if (i + length > text.size()) return "truncated UTF-8 sequence at byte " + std::to_string(i);
    for (std::size_t k = 1; k < length; ++k) {
      const auto c = static_cast<unsigned char>(text[i + k]);
      if ((c & 0xc0u) != 0x80u) return "invalid UTF-8 at byte " + std::to_string(i);
      code = (code << 6) | (c & 0x3fu);
    }
    const bool overlong = (length == 3 && code < 0x800) || (length == 4 && code < 0x10000);
    if (overlong || code > 0x10ffff || (code >= 0xd800 && code <= 0xdfff)) {
      return "invalid UTF-8 at byte " + std::to_string(i);
    }
    if (code < 0x20 || (code >= 0x7f && code <= 0x9f)) {
      static constexpr char hex[] = "0123456789ABCDEF";
      std::string reason = "holds the control character U+00";
      reason += hex[code >> 4];
      reason += hex[code & 0xf];
      return reason + " at byte " + std::to_string(i);
    }
    i += length;
  }
  return {};
}

/// Parses all of `text` as a double (std::from_chars: no leading '+', no spaces).
inline std::optional<double> parse_double(std::string_view text) noexcept {
  double value = 0.0;
  if (text.empty()) return std::nullopt;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

/// Parses all of `text` as a signed 64-bit integer.
inline std::optional<std::int64_t> parse_int64(std::string_view text) noexcept {
  std::int64_t value = 0;
  if (text.empty()) return std::nullopt;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

/// Parses all of `text` as an unsigned 64-bit integer.
inline std::optional<std::uint64_t> parse_uint64(std::string_view text) noexcept {
  std::uint64_t value = 0;
  if (text.empty()) return std::nullopt;
  const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return value;
}

/// Appends the decimal form of `value` times 10^`shift`, exactly: the digits of `value`'s
/// shortest round-trip form with the decimal exponent moved by `shift`. Reading the text
/// back with `parse_shifted(text, -shift)` gives `value` bit-exactly, because it parses the
/// same digits at the original exponent (a correctly rounded conversion of the decimal that
/// already round-tripped). Plain notation for moderate exponents, `1.5e+20` style otherwise.
inline void append_shifted(std::string& out, double value, int shift) {
  if (shift == 0 || value == 0.0 || !std::isfinite(value)) {
    append_double(out, value);
    return;
  }
  char text[40];
  const auto result =
      std::to_chars(text, text + sizeof text, value, std::chars_format::scientific);
  const std::string_view sci(text, static_cast<std::size_t>(result.ptr - text));
  const std::size_t e = sci.find('e');
  std::string_view mantissa = sci.substr(0, e);
  int exponent = 0;
  std::from_chars(sci.data() + e + 1 + (sci[e + 1] == '+' ? 1 : 0), sci.data() + sci.size(),
                  exponent);
  exponent += shift;
  if (mantissa.front() == '-') {
    out += '-';
    mantissa.remove_prefix(1);
  }
  std::string digits;
  for (char c : mantissa) {
    if (c != '.') digits += c;
  }
  // value = 0.d1d2...dn x 10^(exponent + 1): the decimal point sits after `point` digits.
  const int point = exponent + 1;
  if (point > 17 || point < -5) {
    out += digits.front();
    if (digits.size() > 1) {
      out += '.';
      out.append(digits, 1, std::string::npos);
    }
    out += 'e';
    out += exponent < 0 ? '-' : '+';
    append_unsigned(out, static_cast<std::uint64_t>(exponent < 0 ? -exponent : exponent));
  } else if (point <= 0) {
    out += "0.";
    out.append(static_cast<std::size_t>(-point), '0');
    out += digits;
  } else if (static_cast<std::size_t>(point) >= digits.size()) {
    out += digits;
    out.append(static_cast<std::size_t>(point) - digits.size(), '0');
  } else {
    out.append(digits, 0, static_cast<std::size_t>(point));
    out += '.';
    out.append(digits, static_cast<std::size_t>(point), std::string::npos);
  }
}

/// Parses all of `text` as a decimal number and returns it times 10^`shift`, rounded once
/// (the exponent is shifted in the text before the conversion, so no second rounding).
inline std::optional<double> parse_shifted(std::string_view text, int shift) {
  if (shift == 0) return parse_double(text);
  std::string_view mantissa = text;
  long long exponent = 0;
  const std::size_t e = text.find_first_of("eE");
  if (e != std::string_view::npos) {
    mantissa = text.substr(0, e);
    std::string_view exp_text = text.substr(e + 1);
    if (!exp_text.empty() && exp_text.front() == '+') exp_text.remove_prefix(1);
    if (exp_text.empty() || exp_text.size() > 6) return std::nullopt;
    const auto [ptr, ec] =
        std::from_chars(exp_text.data(), exp_text.data() + exp_text.size(), exponent);
    if (ec != std::errc() || ptr != exp_text.data() + exp_text.size()) return std::nullopt;
  }
  // The mantissa alone must be a number (the whole text may exceed a double's range: the
  // millimetre text of a huge length in metres). inf and nan carry no exponent to shift.
  const std::optional<double> plain = parse_double(mantissa);
  if (!plain) return std::nullopt;
  if (!std::isfinite(*plain)) return e == std::string_view::npos ? plain : std::nullopt;
  std::string shifted(mantissa);
  shifted += 'e';
  shifted += std::to_string(exponent + shift);
  return parse_double(shifted);
}

/// Appends `{code,v0,v1,...}` (no code when `code` is empty) with every value times
/// 10^`shift` (see `append_shifted`).
inline void append_brace(std::string& out, std::span<const double> values,
                         std::optional<int> code = std::nullopt, int shift = 0) {
  out += '{';
  bool first = true;
  if (code) {
    append_unsigned(out, static_cast<std::uint64_t>(*code));
    first = false;
  }
  for (double v : values) {
    if (!first) out += ',';
    append_shifted(out, v, shift);
    first = false;
  }
  out += '}';
}

/// `append_brace` into a new string.
inline std::string brace(std::span<const double> values, std::optional<int> code = std::nullopt,
                         int shift = 0) {
  std::string out;
  append_brace(out, values, code, shift);
  return out;
}

/// The elements of a brace array `{a,b,...}` as strings (`{}` is empty). nullopt when the
/// braces are missing or an element is empty.
inline std::optional<std::vector<std::string_view>> brace_elements(std::string_view text) {
  if (text.size() < 2 || text.front() != '{' || text.back() != '}') return std::nullopt;
  text = text.substr(1, text.size() - 2);
  std::vector<std::string_view> elements;
  if (text.empty()) return elements;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string_view element = text.substr(start, comma - start);
    if (element.empty()) return std::nullopt;
    elements.push_back(element);
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return elements;
}

/// The values of a brace array of doubles, each times 10^`shift`; with `code`, the first
/// element must be that integer and is stripped. nullopt on any malformed element.
inline std::optional<std::vector<double>> parse_brace(std::string_view text,
                                                      std::optional<int> code = std::nullopt,
                                                      int shift = 0) {
  const auto elements = brace_elements(text);
  if (!elements) return std::nullopt;
  std::size_t first = 0;
  if (code) {
    if (elements->empty() || parse_int64((*elements)[0]) != std::optional<std::int64_t>(*code)) {
      return std::nullopt;
    }
    first = 1;
  }
  std::vector<double> values;
  values.reserve(elements->size() - first);
  for (std::size_t i = first; i < elements->size(); ++i) {
    const auto v = parse_shifted((*elements)[i], shift);
    if (!v) return std::nullopt;
    values.push_back(*v);
  }
  return values;
}

/// A pose's 3 x 4 matrix [R | t], row by row (12 values; the translation at indices 3, 7,
/// 11 in metres).
inline std::vector<double> pose_rows(const Pose& pose) {
  std::vector<double> v;
  v.reserve(12);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) v.push_back(pose.matrix()(r, c));
  }
  return v;
}

/// The pose of 12 row-major values [R | t] (see `pose_rows`).
inline Pose pose_from_rows(std::span<const double> v) {
  Pose pose = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) pose.matrix()(r, c) = v[static_cast<std::size_t>(4 * r + c)];
  }
  return pose;
}

/// The CGDB position `tx, ty, tz, qw, qx, qy, qz` of a pose (m; the store adds the leading
/// SPACE_COMPLETE code 0).
inline std::vector<double> pose_position(const Pose& pose) {
  const Quat q(pose.linear());
  const Vec3 t = pose.translation();
  return {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()};
}

/// A 3 x 3 matrix row by row.
inline std::vector<double> matrix_rows(const Mat3& m) {
  std::vector<double> v;
  v.reserve(9);
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) v.push_back(m(r, c));
  }
  return v;
}

/// The 3 x 3 matrix of 9 row-major values.
inline Mat3 matrix_from_rows(std::span<const double> v) {
  Mat3 m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) m(r, c) = v[static_cast<std::size_t>(3 * r + c)];
  }
  return m;
}

}  // namespace graspdb::detail
