#pragma once
// Checks shared by the tests of procedural solids (geometry's primitives and solids of
// revolution, the dataset's families): a clean closed solid, and the analytic volume of the
// prism a revolved rectangle approximates.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/trimesh.hpp"
#include "support/self_intersection.hpp"

namespace graspdb::testing {

// Watertight, one piece, Euler characteristic `chi`, no degenerate triangle, positive volume,
// no self-intersection.
inline void expect_solid(const TriMesh& mesh, long chi) {
  const MassProperties p = mass_properties(mesh);
  EXPECT_TRUE(p.watertight);
  EXPECT_TRUE(p.has_volume);
  EXPECT_FALSE(p.inverted);
  EXPECT_EQ(p.topology.components, 1u);
  EXPECT_EQ(p.topology.euler_characteristic, chi);
  EXPECT_EQ(p.topology.degenerate_triangles, 0u);
  EXPECT_EQ(self_intersections(mesh), 0u);
}

// Volume of the prism over a regular n-gon inscribed in a circle of radius r: the revolved
// rectangle of that radius and height h.
inline double polygon_prism_volume(double r, double h, int n) {
  return 0.5 * n * r * r * std::sin(2.0 * std::numbers::pi / n) * h;
}

}  // namespace graspdb::testing
