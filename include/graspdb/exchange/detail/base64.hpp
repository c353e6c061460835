#pragma once
/// \file
/// Binary arrays as RFC 4648 base64 text (with `=` padding): how viewer pages carry meshes and
/// poses. Numbers are written little-endian whatever the host's byte order, as JavaScript's
/// `DataView` reads them.

#include <bit>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace graspdb::detail {

/// Appends the base64 form of `bytes`.
inline void append_base64(std::string& out, std::span<const std::uint8_t> bytes) {
  static constexpr char alphabet[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  out.reserve(out.size() + 4 * ((bytes.size() + 2) / 3));
  std::size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const std::uint32_t v = (std::uint32_t{bytes[i]} << 16) | (std::uint32_t{bytes[i + 1]} << 8) | bytes[i + 2];
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += alphabet[(v >> 6) & 63];
    out += alphabet[v & 63];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const std::uint32_t v = (std::uint32_t{bytes[i]} << 16) | (two ? std::uint32_t{bytes[i + 1]} << 8 : 0u);
    out += alphabet[(v >> 18) & 63];
    out += alphabet[(v >> 12) & 63];
    out += two ? alphabet[(v >> 6) & 63] : '=';
    out += '=';
  }
}

/// The little-endian bytes of 32-bit words, four per word.
inline void append_le32(std::vector<std::uint8_t>& out, std::uint32_t word) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(word >> (8 * k)));
}

/// `values` rounded to float32, as little-endian bytes.
inline void append_float32s(std::vector<std::uint8_t>& out, std::span<const double> values) {
  for (const double v : values) append_le32(out, std::bit_cast<std::uint32_t>(static_cast<float>(v)));
}

}  // namespace graspdb::detail
