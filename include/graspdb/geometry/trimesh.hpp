#pragma once
/// \file
/// A triangle mesh: shared vertices and index triples. Triangles are counter-clockwise seen
/// from outside, so that (b - a) x (c - a) is the outward normal of a consistently oriented
/// closed mesh.

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"

namespace graspdb {

/// Vertex indices of one triangle.
using Triangle = std::array<std::uint32_t, 3>;

/// An indexed triangle mesh in metres (or whatever unit the file used until it is rescaled).
struct TriMesh {
  std::vector<Vec3> vertices;
  std::vector<Triangle> triangles;

  /// The three corners of triangle `t`.
  std::array<Vec3, 3> corners(std::size_t t) const {
    const Triangle& tri = triangles[t];
    return {vertices[tri[0]], vertices[tri[1]], vertices[tri[2]]};
  }

  bool empty() const noexcept { return triangles.empty(); }
};

/// Throws `Error` naming `input` unless every coordinate is finite and every index refers to
/// a vertex. Readers call it; so should code that builds meshes from untrusted data.
inline void validate(const TriMesh& mesh, const std::string& input) {
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    if (!mesh.vertices[i].allFinite()) {
      throw Error(input, "vertex " + std::to_string(i), "coordinate is NaN or infinite");
    }
  }
  const auto n = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::uint32_t index : mesh.triangles[t]) {
      if (index >= n) {
        throw Error(input, "triangle " + std::to_string(t),
                    "vertex index " + std::to_string(index) + " out of range (" +
                        std::to_string(n) + " vertices)");
      }
    }
  }
}

}  // namespace graspdb
