#pragma once
/// \file
/// OFF, the Princeton Shape Benchmark's mesh format: reading and writing.
///
/// Read: an optional header keyword `OFF` or a variant `[ST][C][N]OFF` (whose extra
/// per-vertex texture, colour and normal fields are ignored), possibly on the same line as
/// the counts `vertices faces [edges]`; then one vertex per line (`x y z`, anything after it
/// ignored) and one face per line (`n i_1 ... i_n`, 0-based indices, optional colour fields
/// ignored). `#` starts a comment anywhere and blank lines may appear anywhere. A face of
/// n > 3 vertices becomes the fan (i_1, i_k, i_k+1), k = 2 .. n-1: exact for convex
/// polygons, which is what OFF files hold. 4OFF / nOFF (other dimensions) and binary OFF are
/// refused.

#include <filesystem>
#include <span>
#include <string>

#include "graspdb/core/file_bytes.hpp"
#include "graspdb/geometry/io/detail/ascii_mesh_body.hpp"
#include "graspdb/geometry/io/detail/off_reader.hpp"
#include "graspdb/geometry/io/detail/parse_memory.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// Parses OFF text held in memory; `input_name` names it in errors. Throws `Error` naming
/// the line for malformed text, counts that disagree with the data (either way), indices
/// out of range, faces of fewer than 3 vertices, NaN or infinite coordinates and counts too
/// large for the file's size (checked before anything is allocated).
inline TriMesh parse_off(std::span<const char> bytes, const std::string& input_name) {
  return naming_out_of_memory(input_name, detail::parsing_bytes(bytes),
                              [&] { return detail::parse_off_bytes(bytes, input_name); });
}

/// Reads the OFF file at `path`; errors name the path ("cannot open" when it is missing).
inline TriMesh read_off(const std::filesystem::path& path) {
  return parse_off(read_file_bytes(path), path.string());
}

/// The OFF text of `mesh`: `OFF`, the counts, one vertex per line in the shortest decimal
/// form that reads back to the same double, one triangle per line. `parse_off` of it gives
/// `mesh` back exactly. Throws `Error` if `mesh` fails `validate`.
inline std::string format_off(const TriMesh& mesh) {
  validate(mesh, "format_off");
  std::string out = "OFF\n";
  append_unsigned(out, mesh.vertices.size());
  out += ' ';
  append_unsigned(out, mesh.triangles.size());
  out += " 0\n";
  detail::append_ascii_mesh_body(out, mesh);
  return out;
}

/// Writes `format_off(mesh)` to `path`; errors name the path.
inline void write_off(const TriMesh& mesh, const std::filesystem::path& path) {
  validate(mesh, path.string());
  write_file_bytes(path, format_off(mesh));
}

}  // namespace graspdb
