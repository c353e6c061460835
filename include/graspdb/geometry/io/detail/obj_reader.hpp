#pragma once
/// \file
/// The Wavefront OBJ parser behind `parse_obj` (see obj.hpp for the accepted subset).

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/io/detail/polygon_fan.hpp"
#include "graspdb/geometry/io/detail/text_cursor.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::detail {

// A statement keyword this reader skips: letters, digits and '_', starting with a letter
// (vt, vn, vp, g, o, s, usemtl, mtllib, l, p, curv, c_interp, ...).
inline bool is_obj_keyword(std::string_view word) noexcept {
  if (word.empty()) return false;
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); };
  if (!letter(word.front())) return false;
  for (char c : word) {
    if (!letter(c) && !(c >= '0' && c <= '9') && c != '_') return false;
  }
  return true;
}

// The 0-based vertex an OBJ reference names: 1-based when positive, relative to the vertices
// read so far when negative.
inline std::uint32_t resolve_obj_index(const TextCursor& c, std::size_t at, std::int64_t index,
                                       std::size_t vertex_count) {
  const auto n = static_cast<std::int64_t>(vertex_count);
  if (index > 0 && index <= n) return static_cast<std::uint32_t>(index - 1);
  if (index < 0 && -index <= n) return static_cast<std::uint32_t>(n + index);
  if (index == 0) c.fail_at(at, "vertex index 0: OBJ indices start at 1");
  c.fail_at(at, "vertex index " + std::to_string(index) + " refers to no vertex (" +
                    std::to_string(n) + " defined so far)");
}

inline void read_obj_vertex(TextCursor& c, TriMesh& mesh) {
  if (mesh.vertices.size() >= std::numeric_limits<std::uint32_t>::max()) {
    c.fail("more vertices than 32-bit indices can address");
  }
  Vec3 p;
  for (int k = 0; k < 3; ++k) {
    c.skip_blanks();
    if (c.at_line_end()) c.fail_expected("3 vertex coordinates");
    const std::size_t at = c.offset();
    p[k] = c.parse_double("a vertex coordinate");
    if (!std::isfinite(p[k])) c.fail_at(at, "vertex coordinate is NaN or infinite");
  }
  mesh.vertices.push_back(p);
}

inline void read_obj_face(TextCursor& c, TriMesh& mesh, std::size_t statement_at) {
  PolygonFan fan(mesh.triangles);
  for (;;) {
    c.skip_blanks();
    if (c.at_line_end()) break;
    const std::size_t at = c.offset();
    const std::int64_t index = c.parse_integer("a vertex reference v, v/vt, v//vn or v/vt/vn", '/');
    if (c.peek() == '/') {
      c.advance(1);
      if (c.peek() != '/') c.parse_integer("a texture coordinate index", '/');
      if (c.peek() == '/') {
        c.advance(1);
        c.parse_integer("a normal index");
      }
    }
    fan.add(resolve_obj_index(c, at, index, mesh.vertices.size()));
  }
  if (fan.size() < 3) {
    c.fail_at(statement_at,
              "face has " + std::to_string(fan.size()) + " vertices; at least 3 are needed");
  }
}

inline TriMesh parse_obj_bytes(std::span<const char> bytes, const std::string& input) {
  if (bytes.empty()) throw Error(input, "byte 0", "empty file");
  if (bytes.size() >= 2) {
    const auto b0 = static_cast<unsigned char>(bytes[0]);
    const auto b1 = static_cast<unsigned char>(bytes[1]);
    if ((b0 == 0xFE && b1 == 0xFF) || (b0 == 0xFF && b1 == 0xFE)) {
      throw Error(input, "line 1", "UTF-16 text is not supported; convert the file to UTF-8");
    }
  }
  TextCursor c(bytes, input, '#', true);
  TriMesh mesh;
  for (;;) {
    c.skip_space_and_comments();
    if (c.at_end()) break;
    const std::size_t at = c.offset();
    const std::string_view keyword = c.word();
    if (keyword == "v") {
      read_obj_vertex(c, mesh);
    } else if (keyword == "f") {
      read_obj_face(c, mesh, at);
    } else if (!is_obj_keyword(keyword)) {
      c.fail_at(at, "not an OBJ statement: " +
                        quote_token(keyword.data(), keyword.data() + keyword.size()));
    }
    c.skip_line();
  }
  return mesh;
}

}  // namespace graspdb::detail
