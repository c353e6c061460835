#pragma once
/// \file
/// Numbers as text for graspdb's writers (meshes, stores, reports): a double in the shortest
/// decimal form that reads back to the same double (`std::to_chars`), so text files
/// round-trip exactly.

#include <charconv>
#include <cstdint>
#include <string>

namespace graspdb {

/// Appends the shortest decimal form of `value` that parses back to exactly `value`.
inline void append_double(std::string& out, double value) {
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

/// Appends the decimal form of `value`.
inline void append_unsigned(std::string& out, std::uint64_t value) {
  char text[24];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

}  // namespace graspdb
