#pragma once
/// \file
/// The three encodings of a PLY file's body.

namespace graspdb {

/// How a PLY file stores its elements after the text header: `format ascii 1.0`,
/// `format binary_little_endian 1.0` or `format binary_big_endian 1.0`.
enum class PlyEncoding { ascii, binary_little_endian, binary_big_endian };

/// The keyword of `encoding` on the header's `format` line.
constexpr const char* ply_format_keyword(PlyEncoding encoding) noexcept {
  switch (encoding) {
    case PlyEncoding::ascii: return "ascii";
    case PlyEncoding::binary_little_endian: return "binary_little_endian";
    case PlyEncoding::binary_big_endian: return "binary_big_endian";
  }
  return "ascii";
}

}  // namespace graspdb
