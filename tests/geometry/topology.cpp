// Specification of analyze_topology: the primitives are watertight with the Euler
// characteristic of their genus, and each kind of defect (hole, flipped triangle, fin, extra
// piece, zero-area triangle, bad index) is counted. The sorted-key census is checked against a
// brute-force std::map census on random triangle soups.

#include "graspdb/geometry/topology.hpp"

#include <gtest/gtest.h>

#include <map>
#include <random>
#include <set>
#include <utility>

#include "graspdb/geometry/primitives.hpp"

namespace graspdb {
namespace {

void expect_sphere_like(const TriMesh& mesh) {
  const MeshTopology topo = analyze_topology(mesh);
  EXPECT_TRUE(topo.closed);
  EXPECT_TRUE(topo.manifold);
  EXPECT_TRUE(topo.consistently_oriented);
  EXPECT_TRUE(topo.watertight);
  EXPECT_EQ(topo.boundary_edges, 0u);
  EXPECT_EQ(topo.non_manifold_edges, 0u);
  EXPECT_EQ(topo.misoriented_edges, 0u);
  EXPECT_EQ(topo.degenerate_triangles, 0u);
  EXPECT_EQ(topo.components, 1u);
  // Closed triangle mesh: every edge has two triangles, so E = 3F / 2.
  EXPECT_EQ(2 * topo.edges, 3 * topo.triangles);
  EXPECT_EQ(topo.euler_characteristic, 2);
}

TEST(AnalyzeTopology, BoxIsASphere) { expect_sphere_like(make_box(Vec3(1.0, 2.0, 3.0))); }
TEST(AnalyzeTopology, IcosphereIsASphere) { expect_sphere_like(make_icosphere(1.0, 3)); }
TEST(AnalyzeTopology, CylinderIsASphere) { expect_sphere_like(make_cylinder(1.0, 2.0, 17)); }
TEST(AnalyzeTopology, ConeIsASphere) { expect_sphere_like(make_cone(1.0, 2.0, 9)); }
TEST(AnalyzeTopology, CapsuleIsASphere) { expect_sphere_like(make_capsule(1.0, 2.0, 9, 3)); }

TEST(AnalyzeTopology, TorusHasEulerCharacteristicZero) {
  const MeshTopology topo = analyze_topology(make_torus(1.0, 0.3, 12, 7));
  EXPECT_TRUE(topo.watertight);
  EXPECT_EQ(topo.components, 1u);
  // V = MN, E = 3MN, F = 2MN.
  EXPECT_EQ(topo.vertices, 84u);
  EXPECT_EQ(topo.edges, 3u * 84);
  EXPECT_EQ(topo.euler_characteristic, 0);
}

TEST(AnalyzeTopology, RemovedTriangleLeavesAThreeEdgeHole) {
  TriMesh mesh = make_icosphere(1.0, 1);
  mesh.triangles.pop_back();
  const MeshTopology topo = analyze_topology(mesh);
  EXPECT_EQ(topo.boundary_edges, 3u);
  EXPECT_FALSE(topo.closed);
  EXPECT_FALSE(topo.watertight);
  EXPECT_TRUE(topo.manifold);
  EXPECT_TRUE(topo.consistently_oriented);
  // A sphere with one face removed is a disc: chi = 2 - 1.
  EXPECT_EQ(topo.euler_characteristic, 1);
}

TEST(AnalyzeTopology, FlippedTriangleIsNotConsistentlyOriented) {
  TriMesh mesh = make_box(Vec3(1.0, 1.0, 1.0));
  std::swap(mesh.triangles[4][1], mesh.triangles[4][2]);
  const MeshTopology topo = analyze_topology(mesh);
  EXPECT_TRUE(topo.closed);
  EXPECT_TRUE(topo.manifold);
  EXPECT_FALSE(topo.consistently_oriented);
  EXPECT_FALSE(topo.watertight);
  // Each of its three edges is now traversed the same way by it and by its neighbour.
  EXPECT_EQ(topo.misoriented_edges, 3u);
}

TEST(AnalyzeTopology, FullyInvertedMeshIsStillConsistentlyOriented) {
  TriMesh mesh = make_cone(1.0, 1.0, 8);
  for (Triangle& t : mesh.triangles) std::swap(t[1], t[2]);
  EXPECT_TRUE(analyze_topology(mesh).watertight);
}

TEST(AnalyzeTopology, FinOnAnEdgeIsNonManifold) {
  TriMesh mesh = make_box(Vec3(1.0, 1.0, 1.0));
  // A third triangle on the box edge 0-4 (shared by the -x and -y faces), out to a new vertex.
  mesh.vertices.emplace_back(-2.0, -2.0, 0.0);
  mesh.triangles.push_back({0, 4, 8});
  const MeshTopology topo = analyze_topology(mesh);
  EXPECT_EQ(topo.non_manifold_edges, 1u);
  EXPECT_EQ(topo.boundary_edges, 2u);
  EXPECT_FALSE(topo.manifold);
  EXPECT_FALSE(topo.watertight);
}

TEST(AnalyzeTopology, CountsSeparatePieces) {
  TriMesh mesh = make_box(Vec3(1.0, 1.0, 1.0));
  const TriMesh other = make_icosphere(0.5, 1);
  const auto offset = static_cast<std::uint32_t>(mesh.vertices.size());
  for (const Vec3& v : other.vertices) mesh.vertices.push_back(v + Vec3(5.0, 0.0, 0.0));
  for (const Triangle& t : other.triangles) {
    mesh.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
  }
  const MeshTopology topo = analyze_topology(mesh);
  EXPECT_EQ(topo.components, 2u);
  EXPECT_EQ(topo.euler_characteristic, 4);
  EXPECT_TRUE(topo.watertight);
}

TEST(AnalyzeTopology, IgnoresUnreferencedVertices) {
  TriMesh mesh = make_box(Vec3(1.0, 1.0, 1.0));
  mesh.vertices.emplace_back(9.0, 9.0, 9.0);
  const MeshTopology topo = analyze_topology(mesh);
  EXPECT_EQ(topo.vertices, 8u);
  EXPECT_EQ(topo.components, 1u);
  EXPECT_EQ(topo.euler_characteristic, 2);
}

TEST(AnalyzeTopology, CountsZeroAreaTriangles) {
  TriMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(2, 0, 0), Vec3(0, 1, 0)};
  mesh.triangles = {{0, 1, 3}, {0, 1, 2}, {0, 0, 3}};
  const MeshTopology topo = analyze_topology(mesh);
  // Collinear corners and a repeated index; the first triangle has area 1/2.
  EXPECT_EQ(topo.degenerate_triangles, 2u);
}

TEST(AnalyzeTopology, EmptyMeshIsNotWatertight) {
  const MeshTopology topo = analyze_topology(TriMesh{});
  EXPECT_FALSE(topo.closed);
  EXPECT_FALSE(topo.watertight);
  EXPECT_EQ(topo.components, 0u);
}

TEST(AnalyzeTopology, RefusesAnOutOfRangeIndex) {
  TriMesh mesh = make_box(Vec3(1.0, 1.0, 1.0));
  mesh.triangles[5][2] = 8;
  try {
    analyze_topology(mesh);
    FAIL() << "expected an Error";
  } catch (const Error& e) {
    EXPECT_EQ(e.location(), "triangle 5");
  }
}

TEST(AnalyzeTopology, ScratchReuseGivesTheSameAnswer) {
  TopologyScratch scratch;
  const TriMesh big = make_torus(1.0, 0.3, 30, 20);
  TriMesh open = make_box(Vec3(1.0, 1.0, 1.0));
  open.triangles.pop_back();
  analyze_topology(big, scratch);
  const MeshTopology reused = analyze_topology(open, scratch);
  const MeshTopology fresh = analyze_topology(open);
  EXPECT_EQ(reused.boundary_edges, fresh.boundary_edges);
  EXPECT_EQ(reused.vertices, fresh.vertices);
  EXPECT_EQ(reused.components, fresh.components);
  EXPECT_EQ(reused.euler_characteristic, fresh.euler_characteristic);
}

// Brute force with a map from undirected edge to its directed uses and a naive flood fill.
MeshTopology census_by_map(const TriMesh& mesh) {
  MeshTopology topo;
  topo.triangles = mesh.triangles.size();
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<bool>> uses;
  std::set<std::uint32_t> used;
  for (const Triangle& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const std::uint32_t a = t[k];
      const std::uint32_t b = t[(k + 1) % 3];
      used.insert(a);
      if (a != b) uses[{std::min(a, b), std::max(a, b)}].push_back(a < b);
    }
  }
  for (const auto& [edge, dirs] : uses) {
    if (dirs.size() == 1) ++topo.boundary_edges;
    if (dirs.size() == 2 && dirs[0] == dirs[1]) ++topo.misoriented_edges;
    if (dirs.size() > 2) ++topo.non_manifold_edges;
  }
  topo.edges = uses.size();
  topo.vertices = used.size();
  std::map<std::uint32_t, std::uint32_t> label;
  for (std::uint32_t v : used) label[v] = v;
  for (bool changed = true; changed;) {
    changed = false;
    for (const Triangle& t : mesh.triangles) {
      const std::uint32_t low = std::min({label[t[0]], label[t[1]], label[t[2]]});
      for (std::uint32_t v : t) {
        if (label[v] != low) {
          label[v] = low;
          changed = true;
        }
      }
    }
  }
  std::set<std::uint32_t> roots;
  for (const auto& [v, l] : label) roots.insert(l);
  topo.components = roots.size();
  return topo;
}

TEST(AnalyzeTopology, SortedCensusMatchesAMapCensusOnRandomSoups) {
  std::mt19937_64 rng(20240611);
  for (int trial = 0; trial < 50; ++trial) {
    TriMesh mesh;
    const int vertex_count = 5 + trial;
    for (int v = 0; v < vertex_count; ++v) mesh.vertices.emplace_back(v, v * v % 7, v % 3);
    std::uniform_int_distribution<std::uint32_t> index(
        0, static_cast<std::uint32_t>(vertex_count - 1));
    for (int t = 0; t < 3 * vertex_count; ++t)
      mesh.triangles.push_back({index(rng), index(rng), index(rng)});
    const MeshTopology fast = analyze_topology(mesh);
    const MeshTopology slow = census_by_map(mesh);
    EXPECT_EQ(fast.edges, slow.edges);
    EXPECT_EQ(fast.vertices, slow.vertices);
    EXPECT_EQ(fast.boundary_edges, slow.boundary_edges);
    EXPECT_EQ(fast.misoriented_edges, slow.misoriented_edges);
    EXPECT_EQ(fast.non_manifold_edges, slow.non_manifold_edges);
    EXPECT_EQ(fast.components, slow.components);
  }
}

}  // namespace
}  // namespace graspdb
