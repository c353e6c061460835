#pragma once
/// \file
/// The OFF parser behind `parse_off` (see off.hpp for the accepted dialect).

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

/// Whether `word` is an OFF header keyword, `[ST][C][N][4][n]OFF`; sets `extra_dimension`
/// for the 4OFF / nOFF variants, which this reader refuses.
inline bool is_off_keyword(std::string_view word, bool& extra_dimension) noexcept {
  if (word.starts_with("ST")) word.remove_prefix(2);
  if (word.starts_with('C')) word.remove_prefix(1);
  if (word.starts_with('N')) word.remove_prefix(1);
  extra_dimension = word.starts_with('4') || word.starts_with('n');
  if (extra_dimension) word.remove_prefix(1);
  return word == "OFF";
}

constexpr bool is_digit(char c) noexcept {
  return c >= '0' && c <= '9';
}

// Reads the optional keyword and the counts line; leaves the cursor at the first vertex line.
inline void read_off_header(TextCursor& c, std::int64_t& vertex_count, std::int64_t& face_count) {
  c.skip_space_and_comments();
  if (c.at_end()) c.fail("no data: the file holds only blanks and comments");
  bool extra_dimension = false;
  const bool keyword_first = is_off_keyword(c.peek_word(), extra_dimension);
  if (keyword_first || (!is_digit(c.peek()) && c.peek() != '+')) {
    const std::size_t start = c.offset();
    const std::string_view keyword = c.word();
    if (!keyword_first) {
      c.fail_at(start, "not an OFF file: expected the keyword 'OFF' or the counts, found " +
                           quote_token(keyword.data(), keyword.data() + keyword.size()));
    }
    if (extra_dimension) {
      c.fail_at(start, "OFF with a vertex dimension other than 3 is not supported");
    }
    c.skip_blanks();
    if (c.peek_word() == "BINARY") c.fail("binary OFF is not supported");
  }
  c.skip_space_and_comments();
  vertex_count = c.parse_integer("the vertex count");
  c.skip_blanks();
  if (c.at_line_end()) c.fail_expected("the face count after the vertex count");
  face_count = c.parse_integer("the face count");
  if (vertex_count < 0 || face_count < 0) c.fail("negative vertex or face count");
  if (vertex_count > std::int64_t{std::numeric_limits<std::uint32_t>::max()}) {
    c.fail("vertex count " + std::to_string(vertex_count) + " exceeds the 32-bit index range");
  }
  const std::size_t counts_at = c.offset();
  c.skip_line();
  // The smallest vertex line is "0 0 0\n" (6 bytes), the smallest face "3 0 1 2\n" (8); the
  // last line may lack its line feed.
  const auto available = static_cast<std::uint64_t>(c.remaining()) + 1;
  const auto nv = static_cast<std::uint64_t>(vertex_count);
  const auto nf = static_cast<std::uint64_t>(face_count);
  if (nv > available || nf > available || 6 * nv + 8 * nf > available) {
    c.fail_at(counts_at, "header claims " + std::to_string(nv) + " vertices and " +
                             std::to_string(nf) + " faces, more than the " +
                             std::to_string(available - 1) + " bytes after it can hold");
  }
}

inline TriMesh parse_off_bytes(std::span<const char> bytes, const std::string& input) {
  if (bytes.empty()) throw Error(input, "byte 0", "empty file");
  TextCursor c(bytes, input, '#');
  std::int64_t vertex_count = 0;
  std::int64_t face_count = 0;
  read_off_header(c, vertex_count, face_count);
  const auto nv = static_cast<std::uint64_t>(vertex_count);
  const auto nf = static_cast<std::uint64_t>(face_count);

  TriMesh mesh;
  mesh.vertices.reserve(nv);
  for (std::uint64_t i = 0; i < nv; ++i) {
    c.skip_space_and_comments();
    if (c.at_end()) {
      c.fail("truncated: the header claims " + std::to_string(nv) + " vertices, the file holds " +
             std::to_string(i));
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
    c.skip_line();
  }

  mesh.triangles.reserve(nf);
  for (std::uint64_t f = 0; f < nf; ++f) {
    c.skip_space_and_comments();
    if (c.at_end()) {
      c.fail("truncated: the header claims " + std::to_string(nf) + " faces, the file holds " +
             std::to_string(f));
    }
    const std::int64_t corners = c.parse_integer("the face's vertex count");
    if (corners < 3)
      c.fail("face has " + std::to_string(corners) + " vertices; at least 3 are needed");
    PolygonFan fan(mesh.triangles);
    for (std::int64_t k = 0; k < corners; ++k) {
      c.skip_blanks();
      if (c.at_line_end()) {
        c.fail_expected("vertex index " + std::to_string(k + 1) + " of " + std::to_string(corners));
      }
      const std::size_t at = c.offset();
      const std::int64_t index = c.parse_integer("a vertex index");
      if (index < 0 || static_cast<std::uint64_t>(index) >= nv) {
        c.fail_at(at, "vertex index " + std::to_string(index) + " out of range (" +
                          std::to_string(nv) + " vertices)");
      }
      fan.add(static_cast<std::uint32_t>(index));
    }
    c.skip_line();
  }

  c.skip_space_and_comments();
  if (!c.at_end()) {
    c.fail("data after the last of the header's " + std::to_string(nf) +
           " faces: the counts disagree with the data");
  }
  return mesh;
}

}  // namespace graspdb::detail
