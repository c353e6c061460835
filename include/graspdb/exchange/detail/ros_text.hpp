#pragma once
/// \file
/// The pieces graspdb's exchange writers share (MoveIt YAML and JSON, viewer pages): numbers
/// that read back exactly, strings quoted so that both a YAML and a JSON reader take them, JSON
/// keys and arrays, and ROS 1 durations.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "graspdb/core/number_text.hpp"

namespace graspdb::detail {

/// Appends `value` in its shortest exact form; a non-finite value as `null` for JSON or as
/// YAML's `.nan`, `.inf`, `-.inf`.
inline void append_ros_number(std::string& out, double value, bool json) {
  if (std::isfinite(value)) {
    append_double(out, value);
  } else if (json) {
    out += "null";
  } else {
    out += std::isnan(value) ? ".nan" : (value > 0.0 ? ".inf" : "-.inf");
  }
}

/// Appends `text` double-quoted with JSON's escapes (`\"`, `\\`, `\n`, `\u` and four hex digits), which YAML's
/// double-quoted scalars share.
inline void append_quoted(std::string& out, std::string_view text) {
  out += '"';
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char code[8];
      std::snprintf(code, sizeof code, "\\u%04x", static_cast<unsigned>(c));
      out += code;
    } else {
      out += c;
    }
  }
  out += '"';
}

/// Appends `"key":`.
inline void json_key(std::string& out, std::string_view key) {
  append_quoted(out, key);
  out += ':';
}

/// Appends `[v0,v1,...]`, a non-finite value as null.
inline void json_numbers(std::string& out, std::span<const double> values) {
  out += '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    append_ros_number(out, values[i], true);
  }
  out += ']';
}

/// Appends `["t0","t1",...]`.
inline void json_texts(std::string& out, std::span<const std::string> values) {
  out += '[';
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out += ',';
    append_quoted(out, values[i]);
  }
  out += ']';
}

/// A duration of `seconds` as ROS 1's `secs` and `nsecs` (0 <= nsecs < 1e9), to the nearest
/// nanosecond.
inline std::pair<std::int64_t, std::int64_t> ros_duration(double seconds) {
  double whole = std::floor(seconds);
  auto nsecs = static_cast<std::int64_t>(std::llround((seconds - whole) * 1e9));
  if (nsecs >= 1000000000) {
    whole += 1.0;
    nsecs -= 1000000000;
  }
  return {static_cast<std::int64_t>(whole), nsecs};
}

}  // namespace graspdb::detail
