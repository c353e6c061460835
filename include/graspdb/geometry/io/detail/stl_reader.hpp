#pragma once
/// \file
/// The STL parsers behind `parse_stl` (see stl.hpp): ASCII, binary, and the choice between
/// them.

#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/io/detail/byte_order.hpp"
#include "graspdb/geometry/io/detail/text_cursor.hpp"
#include "graspdb/geometry/io/detail/vertex_welder.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::detail {

inline constexpr std::size_t stl_header_bytes = 84;  // 80-byte header + uint32 triangle count
inline constexpr std::size_t stl_record_bytes = 50;  // normal, 3 corners (float32), uint16

/// Whether the file's size is exactly that of a binary STL with the triangle count at byte 80.
inline bool binary_stl_size_matches(std::span<const char> bytes) noexcept {
  if (bytes.size() < stl_header_bytes) return false;
  const std::uint64_t count = load_scalar<std::uint32_t>(bytes.data() + 80, false);
  return stl_header_bytes + stl_record_bytes * count == bytes.size();
}

/// Whether the file starts (after blanks) with the word "solid", as ASCII STL files do and
/// some binary STL headers do too.
inline bool starts_with_solid(std::span<const char> bytes) {
  static const std::string no_name;
  TextCursor c(bytes, no_name);
  c.skip_space();
  return equals_ignoring_case(c.word(), "solid");
}

/// Whether the file reads as ASCII STL: "solid" with its name on the first line, followed by
/// "facet" or "endsolid". A binary header that starts with "solid" is followed by binary
/// records instead.
inline bool looks_like_ascii_stl(std::span<const char> bytes) {
  if (!starts_with_solid(bytes)) return false;
  static const std::string no_name;
  TextCursor c(bytes, no_name);
  c.skip_space();
  c.word();
  c.skip_line();
  c.skip_space();
  const std::string_view next = c.word();
  return equals_ignoring_case(next, "facet") || equals_ignoring_case(next, "endsolid");
}

// Reads the next word and throws unless it is `keyword` (case-insensitive).
inline void expect_stl_keyword(TextCursor& c, std::string_view keyword, std::string_view context) {
  c.skip_space();
  const std::size_t at = c.offset();
  const std::string_view word = c.word();
  if (!equals_ignoring_case(word, keyword)) {
    const std::string found = word.empty() ? std::string("end of file")
                                           : quote_token(word.data(), word.data() + word.size());
    c.fail_at(
        at, "expected '" + std::string(keyword) + "' " + std::string(context) + ", found " + found);
  }
}

// One "facet normal ... outer loop vertex x3 endloop endfacet" after the word "facet".
inline Triangle read_ascii_stl_facet(TextCursor& c, VertexWelder& welder, std::size_t facet_at) {
  expect_stl_keyword(c, "normal", "after 'facet'");
  for (int k = 0; k < 3; ++k) {
    c.skip_space();
    c.parse_double("a normal component");  // any value, NaN included: normals are recomputed
  }
  expect_stl_keyword(c, "outer", "after the facet normal");
  expect_stl_keyword(c, "loop", "after 'outer'");
  Triangle triangle{};
  for (int corner = 0; corner < 3; ++corner) {
    c.skip_space();
    const std::size_t at = c.offset();
    const std::string_view word = c.word();
    if (equals_ignoring_case(word, "endloop")) {
      c.fail_at(facet_at,
                "facet has " + std::to_string(corner) + " vertices; exactly 3 are needed");
    }
    if (!equals_ignoring_case(word, "vertex")) {
      c.fail_at(at, "expected 'vertex', found " +
                        (word.empty() ? std::string("end of file")
                                      : quote_token(word.data(), word.data() + word.size())));
    }
    Vec3 p;
    for (int k = 0; k < 3; ++k) {
      c.skip_space();
      const std::size_t coordinate_at = c.offset();
      p[k] = c.parse_double("a vertex coordinate");
      if (!std::isfinite(p[k])) c.fail_at(coordinate_at, "vertex coordinate is NaN or infinite");
    }
    triangle[static_cast<std::size_t>(corner)] = welder.index_of(p);
  }
  c.skip_space();
  if (equals_ignoring_case(c.peek_word(), "vertex")) {
    c.fail_at(facet_at, "facet has more than 3 vertices; exactly 3 are needed");
  }
  expect_stl_keyword(c, "endloop", "after the facet's 3 vertices");
  expect_stl_keyword(c, "endfacet", "after 'endloop'");
  return triangle;
}

inline TriMesh parse_ascii_stl_bytes(std::span<const char> bytes, const std::string& input) {
  if (bytes.empty()) throw Error(input, "byte 0", "empty file");
  TextCursor c(bytes, input);
  expect_stl_keyword(c, "solid", "at the start of an ASCII STL");
  c.skip_line();
  TriMesh mesh;
  // About 250 bytes per facet in typical files, and half a new vertex per facet.
  VertexWelder welder(mesh.vertices, bytes.size() / 500, input);
  for (;;) {
    c.skip_space();
    if (c.at_end()) c.fail("truncated: 'endsolid' is missing");
    const std::size_t at = c.offset();
    const std::string_view word = c.word();
    if (equals_ignoring_case(word, "facet")) {
      mesh.triangles.push_back(read_ascii_stl_facet(c, welder, at));
    } else if (equals_ignoring_case(word, "endsolid")) {
      c.skip_line();
      c.skip_space();
      if (c.at_end()) break;
      expect_stl_keyword(c, "solid", "after 'endsolid'");
      c.skip_line();
    } else {
      c.fail_at(at, "expected 'facet' or 'endsolid', found " +
                        quote_token(word.data(), word.data() + word.size()));
    }
  }
  return mesh;
}

inline TriMesh parse_binary_stl_bytes(std::span<const char> bytes, const std::string& input) {
  if (bytes.empty()) throw Error(input, "byte 0", "empty file");
  if (bytes.size() < stl_header_bytes) {
    throw Error(input, byte_location(bytes.size()),
                "truncated: a binary STL starts with an 80-byte header and a 4-byte triangle "
                "count, the file has " +
                    std::to_string(bytes.size()) + " bytes");
  }
  const std::uint64_t count = load_scalar<std::uint32_t>(bytes.data() + 80, false);
  const std::uint64_t needed = stl_header_bytes + stl_record_bytes * count;
  if (bytes.size() != needed) {
    const std::string claim = "the header's triangle count " + std::to_string(count) + " needs " +
                              std::to_string(needed) + " bytes, the file has " +
                              std::to_string(bytes.size());
    throw Error(
        input, byte_location(80),
        (bytes.size() < needed ? "truncated: " : "counts disagree with the data: ") + claim);
  }
  TriMesh mesh;
  mesh.triangles.reserve(count);
  VertexWelder welder(mesh.vertices, count / 2, input);
  const char* record = bytes.data() + stl_header_bytes;
  for (std::uint64_t t = 0; t < count; ++t, record += stl_record_bytes) {
    Triangle triangle;
    for (std::size_t corner = 0; corner < 3; ++corner) {
      const char* at = record + 12 + 12 * corner;
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        p[k] = load_scalar<float>(at + 4 * k, false);
        if (!std::isfinite(p[k])) {
          throw Error(input, byte_location(static_cast<std::size_t>(at + 4 * k - bytes.data())),
                      "vertex coordinate is NaN or infinite (triangle " + std::to_string(t) + ")");
        }
      }
      triangle[corner] = welder.index_of(p);
    }
    mesh.triangles.push_back(triangle);
  }
  return mesh;
}

/// Binary when the size matches and the text does not read as ASCII STL; ASCII when it
/// starts with "solid"; binary otherwise (whose size check then explains the problem).
inline bool stl_is_binary(std::span<const char> bytes) {
  if (binary_stl_size_matches(bytes)) return !looks_like_ascii_stl(bytes);
  return !starts_with_solid(bytes);
}

}  // namespace graspdb::detail
