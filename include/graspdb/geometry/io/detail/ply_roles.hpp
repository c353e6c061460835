#pragma once
/// \file
/// The roles the mesh reader gives a PLY header's declarations: which element holds the
/// vertices and which of its properties are x, y, z; which element and list hold the faces.

#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/io/detail/ply_header.hpp"
#include "graspdb/geometry/io/detail/text_cursor.hpp"

namespace graspdb::detail {

/// Which element and properties carry the mesh. `face` is absent for point clouds.
struct PlyRoles {
  std::size_t vertex = 0;
  std::array<std::size_t, 3> xyz{};
  std::optional<std::size_t> face;
  std::size_t face_indices = 0;
};

/// Finds the vertex element with scalar x, y, z and the face element's index list
/// (`vertex_indices` or `vertex_index`, integer items).
inline PlyRoles find_ply_roles(const PlyHeader& header, std::span<const char> bytes,
                               const std::string& input) {
  const auto fail = [&](std::size_t at, const std::string& reason) -> void {
    throw Error(input, line_location(bytes, at), reason);
  };
  PlyRoles roles;
  std::optional<std::size_t> vertex;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    if (element.name == "vertex" && !vertex) {
      vertex = e;
      for (std::size_t axis = 0; axis < 3; ++axis) {
        const std::string_view name = axis == 0 ? "x" : axis == 1 ? "y" : "z";
        bool found = false;
        for (std::size_t p = 0; p < element.properties.size() && !found; ++p) {
          if (element.properties[p].name != name) continue;
          if (element.properties[p].is_list)
            fail(element.declared_at, "vertex property '" + std::string(name) + "' is a list");
          roles.xyz[axis] = p;
          found = true;
        }
        if (!found)
          fail(element.declared_at,
               "the vertex element has no property '" + std::string(name) + "'");
      }
    } else if (element.name == "face" && !roles.face) {
      bool found = false;
      for (std::size_t p = 0; p < element.properties.size() && !found; ++p) {
        const PlyProperty& property = element.properties[p];
        if (property.name != "vertex_indices" && property.name != "vertex_index") continue;
        if (!property.is_list)
          fail(element.declared_at, "face property '" + property.name + "' is not a list");
        if (!is_integral(property.type))
          fail(element.declared_at, "face vertex indices must have an integer type");
        roles.face_indices = p;
        found = true;
      }
      if (!found) fail(element.declared_at, "the face element has no 'vertex_indices' list");
      roles.face = e;
    }
  }
  if (!vertex) fail(header.end_header_at, "the header declares no 'vertex' element");
  roles.vertex = *vertex;
  if (header.elements[*vertex].count > 0xFFFFFFFFull) {
    fail(header.elements[*vertex].declared_at, "more vertices than 32-bit indices can address");
  }
  return roles;
}

}  // namespace graspdb::detail
