#pragma once
/// \file
/// Reading an ASCII PLY body into a TriMesh: values separated by any blanks and line feeds,
/// vertex x, y, z, face index lists fan-triangulated, everything else skipped.

#include <cmath>
#include <cstdint>
#include <span>
#include <string>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/io/detail/ply_header.hpp"
#include "graspdb/geometry/io/detail/ply_roles.hpp"
#include "graspdb/geometry/io/detail/polygon_fan.hpp"
#include "graspdb/geometry/io/detail/text_cursor.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::detail {

// Reads an ASCII body: values separated by any blanks and line feeds.
class PlyAsciiBody {
 public:
  PlyAsciiBody(std::span<const char> bytes, const PlyHeader& header, const std::string& input)
      : c_(bytes, input) {
    c_.advance(header.body_offset);
  }

  void read(const PlyHeader& header, const PlyRoles& roles, TriMesh& mesh) {
    const auto vertex_count = header.elements[roles.vertex].count;
    for (std::size_t e = 0; e < header.elements.size(); ++e) {
      const PlyElement& element = header.elements[e];
      if (element.count == 0 || element.properties.empty()) continue;
      if (e == roles.vertex) mesh.vertices.reserve(element.count);
      if (roles.face == e) mesh.triangles.reserve(element.count);
      for (std::uint64_t r = 0; r < element.count; ++r) {
        if (e == roles.vertex) {
          read_vertex(element, roles, r, mesh);
        } else if (roles.face == e) {
          read_face(element, roles.face_indices, r, vertex_count, mesh);
        } else {
          for (const PlyProperty& property : element.properties) skip(property, element, r);
        }
      }
    }
    c_.skip_space();
    if (!c_.at_end()) c_.fail("data after the last element: the counts disagree with the data");
  }

 private:
  // Moves to the next value of `property` of record `record`, throwing at the end of file.
  void next_value(const PlyProperty& property, const PlyElement& element, std::uint64_t record) {
    c_.skip_space();
    if (c_.at_end()) {
      c_.fail("truncated: property '" + property.name + "' of " + element.name + " " +
              std::to_string(record) + " of " + std::to_string(element.count) + " is missing");
    }
  }

  std::uint64_t list_count(const PlyProperty& property, const PlyElement& element,
                           std::uint64_t record) {
    next_value(property, element, record);
    const std::int64_t count = c_.parse_integer("a list count");
    if (count < 0) c_.fail("negative list count " + std::to_string(count));
    return static_cast<std::uint64_t>(count);
  }

  void skip(const PlyProperty& property, const PlyElement& element, std::uint64_t record) {
    const std::uint64_t items = property.is_list ? list_count(property, element, record) : 1;
    for (std::uint64_t k = 0; k < items; ++k) {
      next_value(property, element, record);
      c_.word();
    }
  }

  void read_vertex(const PlyElement& element, const PlyRoles& roles, std::uint64_t record,
                   TriMesh& mesh) {
    Vec3 p = Vec3::Zero();
    for (std::size_t i = 0; i < element.properties.size(); ++i) {
      const PlyProperty& property = element.properties[i];
      bool coordinate = false;
      for (std::size_t axis = 0; axis < 3; ++axis) {
        if (i != roles.xyz[axis]) continue;
        next_value(property, element, record);
        const std::size_t at = c_.offset();
        p[static_cast<Eigen::Index>(axis)] = c_.parse_double("a vertex coordinate");
        if (!std::isfinite(p[static_cast<Eigen::Index>(axis)]))
          c_.fail_at(at, "vertex coordinate is NaN or infinite");
        coordinate = true;
      }
      if (!coordinate) skip(property, element, record);
    }
    mesh.vertices.push_back(p);
  }

  void read_face(const PlyElement& element, std::size_t indices, std::uint64_t record,
                 std::uint64_t vertex_count, TriMesh& mesh) {
    for (std::size_t i = 0; i < element.properties.size(); ++i) {
      const PlyProperty& property = element.properties[i];
      if (i != indices) {
        skip(property, element, record);
        continue;
      }
      const std::uint64_t count = list_count(property, element, record);
      if (count < 3) {
        c_.fail("face " + std::to_string(record) + " has " + std::to_string(count) +
                " vertices; at least 3 are needed");
      }
      PolygonFan fan(mesh.triangles);
      for (std::uint64_t k = 0; k < count; ++k) {
        next_value(property, element, record);
        const std::size_t at = c_.offset();
        const std::int64_t index = c_.parse_integer("a vertex index");
        if (index < 0 || static_cast<std::uint64_t>(index) >= vertex_count) {
          c_.fail_at(at, "vertex index " + std::to_string(index) + " out of range (" +
                             std::to_string(vertex_count) + " vertices) in face " +
                             std::to_string(record));
        }
        fan.add(static_cast<std::uint32_t>(index));
      }
    }
  }

  TextCursor c_;
};

}  // namespace graspdb::detail
