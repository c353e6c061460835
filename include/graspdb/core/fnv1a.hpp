#pragma once
/// \file
/// FNV-1a (64 bit), the one byte-stream hash behind graspdb's digests (model files, job
/// contents, hands), and the 16-hex-digit text those digests are written in.

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace graspdb {

/// FNV-1a's 64-bit offset basis: the hash of no bytes.
inline constexpr std::uint64_t fnv1a_offset_basis = 0xcbf29ce484222325ULL;

/// `hash` extended by `bytes`: for each byte, xor it in, then multiply by the FNV prime
/// 2^40 + 2^8 + 0xb3.
inline std::uint64_t fnv1a(std::string_view bytes, std::uint64_t hash = fnv1a_offset_basis) noexcept {
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

/// `x` as 16 lowercase hexadecimal digits, most significant first.
inline std::string hex64(std::uint64_t x) {
  static constexpr char digits[] = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, x >>= 4) s[static_cast<std::size_t>(i)] = digits[x & 15];
  return s;
}

}  // namespace graspdb
