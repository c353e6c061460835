#pragma once
/// \file
/// The check that a PLY header's element counts fit in the body that follows it, made before
/// anything is allocated: a header claiming billions of records in a small file is refused.

#include <cstdint>
#include <span>
#include <string>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/io/detail/ply_header.hpp"
#include "graspdb/geometry/io/detail/ply_roles.hpp"
#include "graspdb/geometry/io/detail/text_cursor.hpp"

namespace graspdb::detail {

// The fewest body bytes one record of `element` can take: its scalars, its list counts and
// the three indices every face needs. ASCII counts two bytes (a digit and a separator) per
// value.
inline std::uint64_t min_record_bytes(const PlyElement& element, bool ascii, bool is_face,
                                      std::size_t face_indices) {
  std::uint64_t bytes = 0;
  for (std::size_t p = 0; p < element.properties.size(); ++p) {
    const PlyProperty& property = element.properties[p];
    const std::uint64_t item = ascii ? 2 : scalar_bytes(property.type);
    bytes += property.is_list ? (ascii ? 2 : scalar_bytes(property.count_type)) : item;
    if (property.is_list && is_face && p == face_indices) bytes += 3 * item;
  }
  return bytes;
}

/// Throws unless every element's count fits in the body: counts that no file of this size
/// can hold are refused before anything is allocated.
inline void check_ply_counts(const PlyHeader& header, const PlyRoles& roles,
                             std::span<const char> bytes, const std::string& input) {
  const bool ascii = header.encoding == PlyEncoding::ascii;
  // An ASCII body's last value may lack its separator.
  std::uint64_t available = bytes.size() - header.body_offset + (ascii ? 1 : 0);
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    const std::uint64_t min_bytes =
        min_record_bytes(element, ascii, roles.face == e, roles.face_indices);
    if (min_bytes == 0) continue;
    if (element.count > available / min_bytes) {
      throw Error(input, line_location(bytes, element.declared_at),
                  "element '" + element.name + "' claims " + std::to_string(element.count) +
                      " records of at least " + std::to_string(min_bytes) + " bytes, but only " +
                      std::to_string(available) + " bytes of the body are left for them");
    }
    available -= element.count * min_bytes;
  }
}

}  // namespace graspdb::detail
