#pragma once
/// \file
/// PLY (the Stanford polygon format) in all three encodings: reading and writing.
///
/// Read: `ply`, `format ascii|binary_little_endian|binary_big_endian 1.0`, `comment` and
/// `obj_info` lines, then element and property declarations up to `end_header`. Properties
/// may come in any order and have any of the types char/int8, uchar/uint8, short/int16,
/// ushort/uint16, int/int32, uint/uint32, float/float32, double/float64. The mesh is the
/// `vertex` element's scalar x, y, z and the `face` element's `vertex_indices` (or
/// `vertex_index`) list, with any integer count and index types; faces of n > 3 vertices
/// become the fan (i_1, i_k, i_k+1). Every other property, list and element (edges,
/// materials, normals, colours, ...) is skipped. A file without a face element is a point
/// cloud: vertices and no triangles. The ASCII body is read as values separated by any
/// blanks or line feeds.

#include <filesystem>
#include <span>
#include <string>

#include "graspdb/core/file_bytes.hpp"
#include "graspdb/geometry/io/detail/ascii_mesh_body.hpp"
#include "graspdb/geometry/io/detail/byte_order.hpp"
#include "graspdb/geometry/io/detail/parse_memory.hpp"
#include "graspdb/geometry/io/detail/ply_ascii_body.hpp"
#include "graspdb/geometry/io/detail/ply_binary_body.hpp"
#include "graspdb/geometry/io/detail/ply_counts.hpp"
#include "graspdb/geometry/io/detail/ply_header.hpp"
#include "graspdb/geometry/io/detail/ply_roles.hpp"
#include "graspdb/geometry/io/ply_encoding.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// Parses a PLY file held in memory; `input_name` names it in errors, located by line in
/// the header and the ASCII body, by byte in a binary body. Throws for malformed headers,
/// truncated bodies, data left after the last element, indices out of range, faces of
/// fewer than 3 vertices, NaN or infinite coordinates and element counts too large for the
/// file's size (checked before anything is allocated).
inline TriMesh parse_ply(std::span<const char> bytes, const std::string& input_name) {
  return naming_out_of_memory(input_name, detail::parsing_bytes(bytes), [&] {
    const detail::PlyHeader header = detail::parse_ply_header(bytes, input_name);
    const detail::PlyRoles roles = detail::find_ply_roles(header, bytes, input_name);
    detail::check_ply_counts(header, roles, bytes, input_name);
    TriMesh mesh;
    if (header.encoding == PlyEncoding::ascii) {
      detail::PlyAsciiBody(bytes, header, input_name).read(header, roles, mesh);
    } else {
      detail::PlyBinaryBody(bytes, header, input_name).read(header, roles, mesh);
    }
    return mesh;
  });
}

/// Reads the PLY file at `path`; errors name the path ("cannot open" when it is missing).
inline TriMesh read_ply(const std::filesystem::path& path) {
  return parse_ply(read_file_bytes(path), path.string());
}

/// The PLY file of `mesh` in `encoding`: vertices as `property double x, y, z` (binary: the
/// doubles' own 8 bytes; ASCII: the shortest decimal form that reads back to the same
/// double), faces as `property list uchar uint vertex_indices` of 3 indices. `parse_ply` of
/// it gives `mesh` back exactly in every encoding. Throws `Error` if `mesh` fails `validate`.
inline std::string format_ply(const TriMesh& mesh,
                              PlyEncoding encoding = PlyEncoding::binary_little_endian) {
  validate(mesh, "format_ply");
  std::string out = "ply\nformat ";
  out += ply_format_keyword(encoding);
  out += " 1.0\ncomment written by graspdb\nelement vertex ";
  append_unsigned(out, mesh.vertices.size());
  out += "\nproperty double x\nproperty double y\nproperty double z\nelement face ";
  append_unsigned(out, mesh.triangles.size());
  out += "\nproperty list uchar uint vertex_indices\nend_header\n";
  if (encoding == PlyEncoding::ascii) {
    detail::append_ascii_mesh_body(out, mesh);
    return out;
  }
  const bool big = encoding == PlyEncoding::binary_big_endian;
  out.reserve(out.size() + 24 * mesh.vertices.size() + 13 * mesh.triangles.size());
  for (const Vec3& p : mesh.vertices) {
    for (int k = 0; k < 3; ++k) detail::append_scalar(out, p[k], big);
  }
  for (const Triangle& t : mesh.triangles) {
    detail::append_scalar(out, std::uint8_t{3}, big);
    for (std::uint32_t index : t) detail::append_scalar(out, index, big);
  }
  return out;
}

/// Writes `format_ply(mesh, encoding)` to `path`; errors name the path.
inline void write_ply(const TriMesh& mesh, const std::filesystem::path& path,
                      PlyEncoding encoding = PlyEncoding::binary_little_endian) {
  validate(mesh, path.string());
  write_file_bytes(path, format_ply(mesh, encoding));
}

}  // namespace graspdb
