#pragma once
// Base64 decoding (RFC 4648, the standard alphabet with '=' padding): the DevTools protocol
// sends binary data, such as a screenshot's PNG bytes, as base64 text. (The library writes
// base64 for the viewer pages: exchange/detail/base64.hpp.)

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "graspdb/core/error.hpp"

namespace graspdb::cli::chromium {

/// The bytes that the base64 text `text` encodes; `what` names the text in errors. Refuses
/// anything but the standard alphabet in groups of four, with at most two '=' at the end.
inline std::string decode_base64(std::string_view text, const std::string& what) {
  const auto sextet = [](char c) -> int {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+') return 62;
    if (c == '/') return 63;
    return -1;
  };
  if (text.size() % 4 != 0) {
    throw Error(what, "", "is not base64: its length " + std::to_string(text.size()) +
                              " is not a multiple of 4");
  }
  std::size_t padding = 0;
  if (!text.empty() && text.back() == '=') ++padding;
  if (text.size() >= 2 && text[text.size() - 2] == '=') ++padding;
  std::string bytes;
  bytes.reserve(text.size() / 4 * 3);
  for (std::size_t at = 0; at < text.size(); at += 4) {
    const bool last = at + 4 == text.size();
    std::uint32_t group = 0;
    for (std::size_t i = 0; i < 4; ++i) {
      const char c = text[at + i];
      const bool padded = last && i >= 4 - padding;
      const int value = padded ? 0 : sextet(c);
      if (value < 0) {
        throw Error(what, "byte " + std::to_string(at + i),
                    "is not base64: '" + std::string(1, c) + "' is not in its alphabet");
      }
      group = group << 6 | static_cast<std::uint32_t>(value);
    }
    const std::size_t count = last ? 3 - padding : 3;
    for (std::size_t i = 0; i < count; ++i) bytes += static_cast<char>(group >> (16 - 8 * i) & 0xFF);
  }
  return bytes;
}

}  // namespace graspdb::cli::chromium
