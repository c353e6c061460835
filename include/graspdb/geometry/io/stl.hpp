#pragma once
/// \file
/// STL, ASCII and binary: reading, and writing binary.
///
/// ASCII: `solid name`, then facets `facet normal nx ny nz / outer loop / vertex x y z` (three
/// times) `/ endloop / endfacet`, then `endsolid [name]`; several solids in one file are
/// read into one mesh. Keywords are case-insensitive. Binary: an 80-byte header, a
/// little-endian uint32 triangle count, then 50 bytes per triangle (normal and three corners
/// as float32, a uint16 attribute); the file size must be exactly 84 + 50 n.
/// Normals are ignored. Corners are welded into shared vertices when their coordinates are
/// exactly equal; degenerate and duplicate triangles are kept as they come.

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "graspdb/core/file_bytes.hpp"
#include "graspdb/geometry/io/detail/byte_order.hpp"
#include "graspdb/geometry/io/detail/parse_memory.hpp"
#include "graspdb/geometry/io/detail/stl_reader.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// Parses ASCII STL text held in memory; `input_name` names it in errors (with the line).
inline TriMesh parse_stl_ascii(std::span<const char> bytes, const std::string& input_name) {
  return naming_out_of_memory(input_name, detail::parsing_bytes(bytes),
                              [&] { return detail::parse_ascii_stl_bytes(bytes, input_name); });
}

/// Parses a binary STL held in memory; `input_name` names it in errors (with the byte).
inline TriMesh parse_stl_binary(std::span<const char> bytes, const std::string& input_name) {
  return naming_out_of_memory(input_name, detail::parsing_bytes(bytes),
                              [&] { return detail::parse_binary_stl_bytes(bytes, input_name); });
}

/// Parses an STL held in memory, ASCII or binary: binary when the size is exactly
/// 84 + 50 n for the count n at byte 80 and the text does not read as ASCII STL (binary
/// headers may start with "solid" too), ASCII when it starts with "solid", binary otherwise.
inline TriMesh parse_stl(std::span<const char> bytes, const std::string& input_name) {
  return detail::stl_is_binary(bytes) ? parse_stl_binary(bytes, input_name)
                                      : parse_stl_ascii(bytes, input_name);
}

/// Reads the STL file at `path`; errors name the path ("cannot open" when it is missing).
inline TriMesh read_stl(const std::filesystem::path& path) {
  return parse_stl(read_file_bytes(path), path.string());
}

/// The binary STL of `mesh` with `header` (at most 80 bytes, zero-padded) as its header:
/// corners rounded to float32, facet normals (b - a) x (c - a) normalised (zero for
/// degenerate triangles), attributes 0. Reading it back gives the float32-rounded vertices,
/// with any coincident vertices welded. Throws `Error` if `mesh` fails `validate`.
inline std::string format_stl(const TriMesh& mesh,
                              std::string_view header = "binary STL written by graspdb") {
  validate(mesh, "format_stl");
  if (mesh.triangles.size() > std::numeric_limits<std::uint32_t>::max()) {
    throw Error("format_stl", "", "more triangles than a binary STL can count");
  }
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (mesh.vertices[i].cwiseAbs().maxCoeff() > std::numeric_limits<float>::max()) {
      throw Error("format_stl", "vertex " + std::to_string(i),
                  "coordinate outside the float32 range");
    }
  }
  std::string out(80, '\0');
  std::memcpy(out.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  out.reserve(detail::stl_header_bytes + detail::stl_record_bytes * mesh.triangles.size());
  detail::append_scalar(out, static_cast<std::uint32_t>(mesh.triangles.size()), false);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto [a, b, c] = mesh.corners(t);
    const Vec3 n = (b - a).cross(c - a);
    const double length = n.norm();
    const Vec3 normal = length > 0.0 ? Vec3(n / length) : Vec3::Zero();
    for (const Vec3* v : {&normal, &a, &b, &c}) {
      for (int k = 0; k < 3; ++k) detail::append_scalar(out, static_cast<float>((*v)[k]), false);
    }
    detail::append_scalar(out, std::uint16_t{0}, false);
  }
  return out;
}

/// Writes `format_stl(mesh)` to `path`; errors name the path.
inline void write_stl(const TriMesh& mesh, const std::filesystem::path& path) {
  validate(mesh, path.string());
  write_file_bytes(path, format_stl(mesh));
}

}  // namespace graspdb
