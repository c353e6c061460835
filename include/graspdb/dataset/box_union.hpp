#pragma once
/// \file
/// The union of axis-aligned boxes as one closed surface: T-handles, hammers, brackets, steps.
/// The boxes' faces cut space into a grid of cells; a cell is solid when its centre lies in a
/// box, and the surface is the set of cell faces between solid and empty cells, two triangles
/// each, on shared grid-node vertices. So the union has no internal faces and no
/// self-intersection, whatever the overlaps, and the mesh is closed and consistently wound
/// (counter-clockwise seen from outside) by construction.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"
#include "graspdb/geometry/aabb.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

namespace detail {

/// Whether the cells of a 2 x 2 x 2 block whose bit is set in `mask` (bit x + 2y + 4z) are
/// connected through shared faces within the block (true for an empty set).
inline bool face_connected(unsigned mask) noexcept {
  if (mask == 0) return true;
  unsigned seen = mask & (~mask + 1);  // lowest set bit
  for (bool grew = true; grew;) {
    grew = false;
    for (unsigned cell = 0; cell < 8; ++cell) {
      if (!(seen >> cell & 1u)) continue;
      for (unsigned axis = 0; axis < 3; ++axis) {
        const unsigned next = cell ^ (1u << axis);
        if ((mask >> next & 1u) && !(seen >> next & 1u)) {
          seen |= 1u << next;
          grew = true;
        }
      }
    }
  }
  return seen == mask;
}

}  // namespace detail

/// The closed surface of the union of `boxes` (each `Aabb` with lo < hi on every axis, m).
/// Disjoint groups of boxes give several closed shells. Throws `Error` for an empty list, more
/// than 64 boxes, a box with a non-finite or non-increasing extent, and unions whose surface
/// would not be a manifold: solids touching only along an edge or at a corner (the union of
/// the cells around every grid node, and the empty space there, must each be connected
/// through faces).
inline TriMesh make_box_union(std::span<const Aabb> boxes) {
  const char* const name = "make_box_union";
  if (boxes.empty() || boxes.size() > 64) {
    throw Error(name, "boxes", "must hold 1 to 64 boxes, got " + std::to_string(boxes.size()));
  }
  std::array<std::vector<double>, 3> grid;
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    const Aabb& box = boxes[b];
    if (!box.lo.allFinite() || !box.hi.allFinite() || !(box.lo.array() < box.hi.array()).all()) {
      throw Error(name, "box " + std::to_string(b), "needs finite corners with lo < hi on every axis");
    }
    for (int a = 0; a < 3; ++a) {
      grid[a].push_back(box.lo[a]);
      grid[a].push_back(box.hi[a]);
    }
  }
  for (auto& coordinates : grid) {
    std::sort(coordinates.begin(), coordinates.end());
    coordinates.erase(std::unique(coordinates.begin(), coordinates.end()), coordinates.end());
  }
  // Cells (i, j, k) span [grid[0][i], grid[0][i + 1]] x ...; indices outside are empty.
  const std::array<int, 3> cells{static_cast<int>(grid[0].size()) - 1,
                                 static_cast<int>(grid[1].size()) - 1,
                                 static_cast<int>(grid[2].size()) - 1};
  std::vector<std::uint8_t> solid(static_cast<std::size_t>(cells[0]) * cells[1] * cells[2], 0);
  const auto cell_index = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * cells[1] + j) * cells[0] + i;
  };
  for (int k = 0; k < cells[2]; ++k) {
    for (int j = 0; j < cells[1]; ++j) {
      for (int i = 0; i < cells[0]; ++i) {
        const Vec3 centre(0.5 * (grid[0][i] + grid[0][i + 1]), 0.5 * (grid[1][j] + grid[1][j + 1]),
                          0.5 * (grid[2][k] + grid[2][k + 1]));
        for (const Aabb& box : boxes) {
          if ((box.lo.array() < centre.array()).all() && (centre.array() < box.hi.array()).all()) {
            solid[cell_index(i, j, k)] = 1;
            break;
          }
        }
      }
    }
  }
  const auto is_solid = [&](int i, int j, int k) {
    return i >= 0 && j >= 0 && k >= 0 && i < cells[0] && j < cells[1] && k < cells[2] &&
           solid[cell_index(i, j, k)] != 0;
  };
  for (int k = 0; k <= cells[2]; ++k) {
    for (int j = 0; j <= cells[1]; ++j) {
      for (int i = 0; i <= cells[0]; ++i) {
        unsigned mask = 0;
        for (unsigned c = 0; c < 8; ++c) {
          if (is_solid(i - 1 + static_cast<int>(c & 1u), j - 1 + static_cast<int>(c >> 1 & 1u),
                       k - 1 + static_cast<int>(c >> 2 & 1u))) {
            mask |= 1u << c;
          }
        }
        if (!detail::face_connected(mask) || !detail::face_connected(~mask & 0xFFu)) {
          throw Error(name, "boxes",
                      "the union is not a manifold solid: pieces touch only along an edge or at "
                      "a corner near (" +
                          std::to_string(grid[0][i]) + ", " + std::to_string(grid[1][j]) + ", " +
                          std::to_string(grid[2][k]) + ")");
        }
      }
    }
  }

  TriMesh mesh;
  const std::array<std::size_t, 3> nodes{grid[0].size(), grid[1].size(), grid[2].size()};
  std::vector<std::uint32_t> vertex_of(nodes[0] * nodes[1] * nodes[2], UINT32_MAX);
  const auto vertex = [&](const std::array<int, 3>& node) {
    const std::size_t index = (node[2] * nodes[1] + node[1]) * nodes[0] + node[0];
    if (vertex_of[index] == UINT32_MAX) {
      vertex_of[index] = static_cast<std::uint32_t>(mesh.vertices.size());
      mesh.vertices.emplace_back(grid[0][node[0]], grid[1][node[1]], grid[2][node[2]]);
    }
    return vertex_of[index];
  };
  // A face normal to axis a between cells c - e_a and c; the quad runs base, +b, +b+c, +c with
  // (b, c) the next two axes cyclically, so its normal is +a, reversed when the solid is on
  // the + side.
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3;
    const int c = (a + 2) % 3;
    std::array<int, 3> cell{};
    for (cell[2] = 0; cell[2] < cells[2] + (a == 2); ++cell[2]) {
      for (cell[1] = 0; cell[1] < cells[1] + (a == 1); ++cell[1]) {
        for (cell[0] = 0; cell[0] < cells[0] + (a == 0); ++cell[0]) {
          std::array<int, 3> below = cell;
          --below[a];
          const bool lower = is_solid(below[0], below[1], below[2]);
          const bool upper = is_solid(cell[0], cell[1], cell[2]);
          if (lower == upper) continue;
          std::array<int, 3> p1 = cell;
          ++p1[b];
          std::array<int, 3> p2 = p1;
          ++p2[c];
          std::array<int, 3> p3 = cell;
          ++p3[c];
          const std::array<std::uint32_t, 4> q{vertex(cell), vertex(p1), vertex(p2), vertex(p3)};
          if (lower) {
            mesh.triangles.push_back({q[0], q[1], q[2]});
            mesh.triangles.push_back({q[0], q[2], q[3]});
          } else {
            mesh.triangles.push_back({q[0], q[2], q[1]});
            mesh.triangles.push_back({q[0], q[3], q[2]});
          }
        }
      }
    }
  }
  return mesh;
}

}  // namespace graspdb
