#pragma once
/// \file
/// The text body the OFF and ASCII PLY writers share, numbers in their shortest round-trip
/// form (`core/number_text.hpp`).

#include <cstdint>
#include <string>

#include "graspdb/core/number_text.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::detail {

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
