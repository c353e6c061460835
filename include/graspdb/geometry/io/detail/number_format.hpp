#pragma once
/// \file
/// Text output of numbers for the mesh writers: doubles in the shortest form that reads back
/// to the same double (std::to_chars), so text files round-trip exactly.

#include <charconv>
#include <cstdint>
#include <string>

#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::detail {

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

/// Appends the body OFF and ASCII PLY share: one `x y z` line per vertex, then one `3 a b c`
/// line per triangle (0-based indices).
inline void append_ascii_mesh_body(std::string& out, const TriMesh& mesh) {
  for (const Vec3& p : mesh.vertices) {
    for (int k = 0; k < 3; ++k) {
      append_double(out, p[k]);
      out += k < 2 ? ' ' : '\n';
    }
  }
  for (const Triangle& t : mesh.triangles) {
    out += '3';
    for (std::uint32_t index : t) {
      out += ' ';
      append_unsigned(out, index);
    }
    out += '\n';
  }
}

}  // namespace graspdb::detail
