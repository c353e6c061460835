#pragma once
/// \file
/// Wavefront OBJ: reading the geometry, and writing it.
///
/// Read: `v x y z` (an optional w and vertex colours after it are ignored) and
/// `f` with references `v`, `v/vt`, `v//vn` or `v/vt/vn`; indices are 1-based, negative ones
/// count back from the last vertex read. Faces of n > 3 vertices become the fan
/// (v_1, v_k, v_k+1). Every other statement (vt, vn, vp, g, o, s, usemtl, mtllib, l, p and
/// the free-form geometry statements) is skipped; a line that starts with neither a keyword
/// nor `#` is an error. `#` comments, blank lines, CRLF line endings, a UTF-8 byte order
/// mark and `\` line continuations are accepted; UTF-16 is refused.

#include <filesystem>
#include <span>
#include <string>

#include "graspdb/core/file_bytes.hpp"
#include "graspdb/core/number_text.hpp"
#include "graspdb/geometry/io/detail/obj_reader.hpp"
#include "graspdb/geometry/io/detail/parse_memory.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// Parses OBJ text held in memory; `input_name` names it in errors. Throws `Error` naming
/// the line for malformed statements, references to vertices not yet defined, index 0,
/// faces of fewer than 3 vertices and NaN or infinite coordinates.
inline TriMesh parse_obj(std::span<const char> bytes, const std::string& input_name) {
  return naming_out_of_memory(input_name, detail::parsing_bytes(bytes),
                              [&] { return detail::parse_obj_bytes(bytes, input_name); });
}

/// Reads the OBJ file at `path`; errors name the path ("cannot open" when it is missing).
inline TriMesh read_obj(const std::filesystem::path& path) {
  return parse_obj(read_file_bytes(path), path.string());
}

/// The OBJ text of `mesh`: a comment line (so that even an empty mesh is a non-empty file),
/// `v` lines in the shortest decimal form that reads back to the same double, then `f` lines
/// with 1-based indices. `parse_obj` of it gives `mesh` back exactly. Throws `Error` if
/// `mesh` fails `validate`.
inline std::string format_obj(const TriMesh& mesh) {
  validate(mesh, "format_obj");
  std::string out = "# written by graspdb\n";
  for (const Vec3& p : mesh.vertices) {
    out += 'v';
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      append_double(out, p[k]);
    }
    out += '\n';
  }
  for (const Triangle& t : mesh.triangles) {
    out += 'f';
    for (std::uint32_t index : t) {
      out += ' ';
      append_unsigned(out, std::uint64_t{index} + 1);
    }
    out += '\n';
  }
  return out;
}

/// Writes `format_obj(mesh)` to `path`; errors name the path.
inline void write_obj(const TriMesh& mesh, const std::filesystem::path& path) {
  validate(mesh, path.string());
  write_file_bytes(path, format_obj(mesh));
}

}  // namespace graspdb
