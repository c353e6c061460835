#pragma once
/// \file
/// Reading a binary PLY body (either byte order) into a TriMesh: vertex x, y, z of any scalar
/// type, face index lists fan-triangulated, every other property, list and element skipped,
/// every read bounds-checked.

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/io/detail/byte_order.hpp"
#include "graspdb/geometry/io/detail/ply_header.hpp"
#include "graspdb/geometry/io/detail/ply_roles.hpp"
#include "graspdb/geometry/io/detail/polygon_fan.hpp"
#include "graspdb/geometry/io/detail/text_cursor.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::detail {

/// The value of a binary scalar of type `type` at `p`, as a double.
inline double load_ply_double(const char* p, PlyScalar type, bool big_endian) noexcept {
  switch (type) {
    case PlyScalar::int8: return load_scalar<std::int8_t>(p, big_endian);
    case PlyScalar::uint8: return load_scalar<std::uint8_t>(p, big_endian);
    case PlyScalar::int16: return load_scalar<std::int16_t>(p, big_endian);
    case PlyScalar::uint16: return load_scalar<std::uint16_t>(p, big_endian);
    case PlyScalar::int32: return load_scalar<std::int32_t>(p, big_endian);
    case PlyScalar::uint32: return load_scalar<std::uint32_t>(p, big_endian);
    case PlyScalar::float32: return load_scalar<float>(p, big_endian);
    case PlyScalar::float64: return load_scalar<double>(p, big_endian);
  }
  return 0.0;
}

/// The value of a binary integer scalar of type `type` at `p`.
inline std::int64_t load_ply_integer(const char* p, PlyScalar type, bool big_endian) noexcept {
  switch (type) {
    case PlyScalar::int8: return load_scalar<std::int8_t>(p, big_endian);
    case PlyScalar::uint8: return load_scalar<std::uint8_t>(p, big_endian);
    case PlyScalar::int16: return load_scalar<std::int16_t>(p, big_endian);
    case PlyScalar::uint16: return load_scalar<std::uint16_t>(p, big_endian);
    case PlyScalar::int32: return load_scalar<std::int32_t>(p, big_endian);
    case PlyScalar::uint32: return load_scalar<std::uint32_t>(p, big_endian);
    case PlyScalar::float32:
    case PlyScalar::float64: return 0;
  }
  return 0;
}

// Reads a binary body; `at` walks it, bounds-checked before every read.
class PlyBinaryBody {
 public:
  PlyBinaryBody(std::span<const char> bytes, const PlyHeader& header, const std::string& input)
      : begin_(bytes.data()),
        at_(bytes.data() + header.body_offset),
        end_(bytes.data() + bytes.size()),
        big_(header.encoding == PlyEncoding::binary_big_endian),
        input_(input) {}

  void read(const PlyHeader& header, const PlyRoles& roles, TriMesh& mesh) {
    const auto vertex_count = header.elements[roles.vertex].count;
    for (std::size_t e = 0; e < header.elements.size(); ++e) {
      const PlyElement& element = header.elements[e];
      if (element.count == 0 || element.properties.empty()) continue;
      if (e == roles.vertex) {
        read_vertices(element, roles, mesh);
      } else if (roles.face == e) {
        read_faces(element, roles.face_indices, vertex_count, mesh);
      } else if (!element.has_lists()) {
        need(element.count * element.fixed_bytes(), element, 0);
        at_ += element.count * element.fixed_bytes();
      } else {
        for (std::uint64_t r = 0; r < element.count; ++r) {
          for (const PlyProperty& property : element.properties) skip(property, element, r);
        }
      }
    }
    for (const char* p = at_; p != end_; ++p) {
      if (!is_space(*p)) {
        throw Error(input_, byte_location(offset()),
                    std::to_string(end_ - at_) +
                        " bytes after the last element: the counts disagree with the data");
      }
    }
  }

 private:
  std::size_t offset() const noexcept { return static_cast<std::size_t>(at_ - begin_); }

  void need(std::uint64_t n, const PlyElement& element, std::uint64_t record) const {
    if (n > static_cast<std::uint64_t>(end_ - at_)) {
      throw Error(input_, byte_location(offset()),
                  "truncated: " + element.name + " " + std::to_string(record) + " of " +
                      std::to_string(element.count) + " runs past the end of the file");
    }
  }

  void check_coordinate(double value, const char* at) const {
    if (!std::isfinite(value)) {
      throw Error(input_, byte_location(static_cast<std::size_t>(at - begin_)),
                  "vertex coordinate is NaN or infinite");
    }
  }

  // The item count of a list property at the cursor, moved past.
  std::uint64_t list_count(const PlyProperty& property, const PlyElement& element,
                           std::uint64_t record) {
    need(scalar_bytes(property.count_type), element, record);
    const std::int64_t count = load_ply_integer(at_, property.count_type, big_);
    if (count < 0)
      throw Error(input_, byte_location(offset()), "negative list count " + std::to_string(count));
    at_ += scalar_bytes(property.count_type);
    return static_cast<std::uint64_t>(count);
  }

  void skip(const PlyProperty& property, const PlyElement& element, std::uint64_t record) {
    if (!property.is_list) {
      need(scalar_bytes(property.type), element, record);
      at_ += scalar_bytes(property.type);
      return;
    }
    const std::uint64_t count = list_count(property, element, record);
    need(count * scalar_bytes(property.type), element, record);  // count < 2^32: no overflow
    at_ += count * scalar_bytes(property.type);
  }

  void read_vertices(const PlyElement& element, const PlyRoles& roles, TriMesh& mesh) {
    mesh.vertices.reserve(element.count);
    if (!element.has_lists()) {
      // Fixed-size records: the common case, read without per-property dispatch on position.
      const std::size_t record_bytes = element.fixed_bytes();
      need(element.count * record_bytes, element, 0);
      std::array<std::size_t, 3> offsets{};
      std::array<PlyScalar, 3> types{};
      for (std::size_t axis = 0; axis < 3; ++axis) {
        for (std::size_t p = 0; p < roles.xyz[axis]; ++p)
          offsets[axis] += scalar_bytes(element.properties[p].type);
        types[axis] = element.properties[roles.xyz[axis]].type;
      }
      for (std::uint64_t r = 0; r < element.count; ++r, at_ += record_bytes) {
        Vec3 p;
        for (std::size_t axis = 0; axis < 3; ++axis) {
          p[static_cast<Eigen::Index>(axis)] =
              load_ply_double(at_ + offsets[axis], types[axis], big_);
          check_coordinate(p[static_cast<Eigen::Index>(axis)], at_ + offsets[axis]);
        }
        mesh.vertices.push_back(p);
      }
      return;
    }
    for (std::uint64_t r = 0; r < element.count; ++r) {
      Vec3 p = Vec3::Zero();
      for (std::size_t i = 0; i < element.properties.size(); ++i) {
        const PlyProperty& property = element.properties[i];
        for (std::size_t axis = 0; axis < 3; ++axis) {
          if (i != roles.xyz[axis]) continue;
          need(scalar_bytes(property.type), element, r);
          p[static_cast<Eigen::Index>(axis)] = load_ply_double(at_, property.type, big_);
          check_coordinate(p[static_cast<Eigen::Index>(axis)], at_);
        }
        skip(property, element, r);
      }
      mesh.vertices.push_back(p);
    }
  }

  void read_faces(const PlyElement& element, std::size_t indices, std::uint64_t vertex_count,
                  TriMesh& mesh) {
    mesh.triangles.reserve(element.count);
    for (std::uint64_t r = 0; r < element.count; ++r) {
      for (std::size_t i = 0; i < element.properties.size(); ++i) {
        const PlyProperty& property = element.properties[i];
        if (i != indices) {
          skip(property, element, r);
          continue;
        }
        const std::size_t count_at = offset();
        const std::uint64_t count = list_count(property, element, r);
        if (count < 3) {
          throw Error(input_, byte_location(count_at),
                      "face " + std::to_string(r) + " has " + std::to_string(count) +
                          " vertices; at least 3 are needed");
        }
        const std::size_t item = scalar_bytes(property.type);
        need(count * item, element, r);
        PolygonFan fan(mesh.triangles);
        for (std::uint64_t k = 0; k < count; ++k, at_ += item) {
          const std::int64_t index = load_ply_integer(at_, property.type, big_);
          if (index < 0 || static_cast<std::uint64_t>(index) >= vertex_count) {
            throw Error(input_, byte_location(offset()),
                        "vertex index " + std::to_string(index) + " out of range (" +
                            std::to_string(vertex_count) + " vertices) in face " +
                            std::to_string(r));
          }
          fan.add(static_cast<std::uint32_t>(index));
        }
      }
    }
  }

  const char* begin_;
  const char* at_;
  const char* end_;
  bool big_;
  const std::string& input_;
};

}  // namespace graspdb::detail
