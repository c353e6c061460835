// STL reading (ASCII and binary) and binary writing: welding by exact coordinates, several
// solids, the ASCII/binary choice, every broken case located by line (ASCII) or byte
// (binary), round trips of float-representable meshes.

#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "graspdb/geometry/io/off.hpp"
#include "graspdb/geometry/io/stl.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "io_support.hpp"

namespace graspdb {
namespace {

using test::bytes_of;
using test::throws_error;

TriMesh stl(std::string_view text) {
  return parse_stl(bytes_of(text), "mem.stl");
}

std::string facet(const char* a, const char* b, const char* c) {
  return std::string("  facet normal 0 0 1\n    outer loop\n      vertex ") + a +
         "\n      vertex " + b + "\n      vertex " + c + "\n    endloop\n  endfacet\n";
}

// A binary STL of `corners` (3 per triangle, float32) with `header` and a stated count.
std::string binary_stl(std::string_view header, const std::vector<std::array<float, 3>>& corners,
                       std::uint32_t count) {
  std::string out(80, '\0');
  std::memcpy(out.data(), header.data(), std::min<std::size_t>(header.size(), 80));
  out.append(reinterpret_cast<const char*>(&count), 4);
  for (std::size_t i = 0; i < corners.size(); ++i) {
    if (i % 3 == 0) out.append(12, '\0');  // normal
    out.append(reinterpret_cast<const char*>(corners[i].data()), 12);
    if (i % 3 == 2) out.append(2, '\0');  // attribute
  }
  return out;
}

TEST(StlAscii, SingleFacetGivesOneTriangle) {
  const TriMesh mesh = stl("solid t\n" + facet("1 1 0", "-1 1 0", "0 -1 0") + "endsolid t\n");
  ASSERT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.vertices[1], Vec3(-1, 1, 0));
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
}

TEST(StlAscii, SharedCornersWeldIntoOneVertex) {
  // Two triangles sharing the edge (1,0,0)-(0,1,0): 6 corners, 4 distinct points.
  const TriMesh mesh = stl("solid q\n" + facet("0 0 0", "1 0 0", "0 1 0") +
                           facet("1.0 0 0", "1 1 0", "0 1.0 0") + "endsolid q\n");
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(mesh.triangles[1], (Triangle{1, 3, 2}));
}

TEST(StlAscii, NegativeAndPositiveZeroWeld) {
  const TriMesh mesh = stl("solid z\n" + facet("0 0 0", "1 0 0", "0 1 0") +
                           facet("-0 -0 -0", "0 1 0", "1 0 0") + "endsolid z\n");
  EXPECT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.triangles[1], (Triangle{0, 2, 1}));
}

TEST(StlAscii, DegenerateAndDuplicateTrianglesAreKept) {
  const std::string f = facet("0 0 0", "1 0 0", "0 1 0");
  const TriMesh mesh = stl("solid d\n" + f + f + facet("0 0 0", "0 0 0", "1 0 0") + "endsolid\n");
  ASSERT_EQ(mesh.triangles.size(), 3u);
  EXPECT_EQ(mesh.triangles[0], mesh.triangles[1]);
  EXPECT_EQ(mesh.triangles[2], (Triangle{0, 0, 1}));
}

TEST(StlAscii, AssimpTwoSolidsAreReadIntoOneMesh) {
  const TriMesh mesh = read_stl(test::mesh_file("assimp_two_solids.stl"));
  ASSERT_EQ(mesh.vertices.size(), 6u);
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.vertices[3], Vec3(3, 3, 0));
  EXPECT_EQ(mesh.triangles[1], (Triangle{3, 4, 5}));
}

TEST(StlAscii, EmptySolidGivesAnEmptyMesh) {
  const TriMesh mesh = stl("solid OpenSCAD_Model\nendsolid OpenSCAD_Model\n");
  EXPECT_TRUE(mesh.vertices.empty());
  EXPECT_TRUE(mesh.triangles.empty());
}

TEST(StlAscii, KeywordsAreCaseInsensitiveAndLinesMayEndInCrlf) {
  const TriMesh mesh =
      stl("SOLID X\r\nFACET NORMAL 0 0 1\r\nOUTER LOOP\r\nVERTEX 0 0 0\r\nVertex 1 0 0\r\n"
          "VERTEX 0 1 0\r\nENDLOOP\r\nENDFACET\r\nENDSOLID X\r\n");
  EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(StlAscii, NanNormalsAreAcceptedBecauseNormalsAreIgnored) {
  const TriMesh mesh = stl(
      "solid n\nfacet normal nan nan nan\nouter loop\nvertex 0 0 0\nvertex 0 0 0\nvertex 1 0 0\n"
      "endloop\nendfacet\nendsolid n\n");
  EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(StlAscii, ExponentNumbersAsMeshLabWritesThem) {
  const TriMesh mesh =
      stl("solid m\n" + facet("2.000000e+01 2.0e+01 0.000000e+00", "-1.5e-02 0 0", "0 1 0") +
          "endsolid m\n");
  EXPECT_EQ(mesh.vertices[0], Vec3(20, 20, 0));
  EXPECT_EQ(mesh.vertices[1], Vec3(-0.015, 0, 0));
}

TEST(StlBinary, RecordsAreReadAndWelded) {
  const std::string bytes =
      binary_stl("binary", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}}, 2);
  const TriMesh mesh = parse_stl_binary(bytes_of(bytes), "mem.stl");
  ASSERT_EQ(mesh.vertices.size(), 4u);
  EXPECT_EQ(mesh.vertices[3], Vec3(1, 1, 0));
  EXPECT_EQ(mesh.triangles[1], (Triangle{1, 3, 2}));
}

TEST(StlBinary, HeaderStartingWithSolidIsStillBinary) {
  const std::string bytes = binary_stl("solid but binary", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 1);
  const TriMesh mesh = stl(bytes);
  ASSERT_EQ(mesh.triangles.size(), 1u);
  EXPECT_EQ(mesh.vertices[2], Vec3(0, 1, 0));
}

TEST(StlBinary, AssimpSpiderMatchesItsRecordsCornerByCorner) {
  const auto path = test::mesh_file("assimp_spider_binary.stl");
  const std::vector<char> raw = read_file_bytes(path);
  const TriMesh mesh = read_stl(path);
  ASSERT_EQ(mesh.triangles.size(), 1368u);
  EXPECT_EQ(mesh.vertices.size(), 722u);
  // Brute force: every corner equals the float32 triple stored in its record.
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    for (std::size_t k = 0; k < 3; ++k) {
      float stored[3];
      std::memcpy(stored, raw.data() + 84 + 50 * t + 12 + 12 * k, sizeof stored);
      ASSERT_EQ(mesh.vertices[mesh.triangles[t][k]], Vec3(stored[0], stored[1], stored[2]));
    }
  }
}

TEST(StlBinary, ZeroTrianglesIsAnEmptyMesh) {
  const TriMesh mesh = stl(binary_stl("empty", {}, 0));
  EXPECT_TRUE(mesh.triangles.empty());
}

TEST(StlErrors, EmptyFileNamesThePath) {
  const auto path = test::mesh_file("empty.stl");
  EXPECT_TRUE(throws_error([&] { read_stl(path); }, path.string(), "byte 0", "empty file"));
}

TEST(StlErrors, MissingFileCannotBeOpened) {
  const auto path = test::mesh_file("no_such_file.stl");
  EXPECT_TRUE(throws_error([&] { read_stl(path); }, path.string(), "", "cannot open"));
}

TEST(StlErrors, InvalidVertexCoordinateIsQuoted) {
  // openscad-testing-data's invalidvertex.stl case.
  EXPECT_TRUE(
      throws_error([] { stl("solid x\n" + facet("0 0 0", "0 0 blah", "0 0 10") + "endsolid x\n"); },
                   "mem.stl", "line 5", "expected a vertex coordinate, found 'blah'"));
}

TEST(StlErrors, LoopWithFourVerticesIsRefused) {
  // openscad-testing-data's toomanyvertices.stl case.
  EXPECT_TRUE(throws_error(
      [] {
        stl("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\n"
            "vertex 1 1 0\nendloop\nendfacet\nendsolid x\n");
      },
      "mem.stl", "line 2", "facet has more than 3 vertices"));
}

TEST(StlErrors, LoopWithTwoVerticesIsRefused) {
  EXPECT_TRUE(throws_error(
      [] {
        stl("solid x\n\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nendloop\n"
            "endfacet\nendsolid x\n");
      },
      "mem.stl", "line 3", "facet has 2 vertices"));
}

TEST(StlErrors, ControlBytesInsideANumberAreRefused) {
  // openscad-testing-data's unparseable.stl case: a number broken by binary bytes.
  EXPECT_TRUE(throws_error(
      [] { stl("solid m\nfacet normal 0 1 0\nouter loop\nvertex 2.0e+0\x10\x01 20 20\n"); },
      "mem.stl", "line 4", "expected a vertex coordinate"));
}

TEST(StlErrors, MissingEndsolidIsTruncation) {
  EXPECT_TRUE(throws_error([] { stl("solid x\n" + facet("0 0 0", "1 0 0", "0 1 0")); }, "mem.stl",
                           "line 9", "truncated: 'endsolid' is missing"));
}

TEST(StlErrors, TruncatedFacetIsLocated) {
  EXPECT_TRUE(throws_error([] { stl("solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0"); },
                           "mem.stl", "line 4", "expected a vertex coordinate, found end of file"));
}

TEST(StlErrors, UnexpectedKeywordIsQuoted) {
  EXPECT_TRUE(throws_error([] { stl("solid x\nfacett normal 0 0 1\n"); }, "mem.stl", "line 2",
                           "expected 'facet' or 'endsolid', found 'facett'"));
  EXPECT_TRUE(throws_error([] { stl("solid x\nendsolid x\ngarbage\n"); }, "mem.stl", "line 3",
                           "expected 'solid' after 'endsolid'"));
}

TEST(StlErrors, NanCoordinatesAreRefusedInBothEncodings) {
  EXPECT_TRUE(
      throws_error([] { stl("solid x\n" + facet("0 0 0", "1 nan 0", "0 1 0") + "endsolid x\n"); },
                   "mem.stl", "line 5", "NaN or infinite"));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const std::string bytes = binary_stl("b", {{0, 0, 0}, {1, nan, 0}, {0, 1, 0}}, 1);
  // Record at 84, its normal 12 bytes, corner 0 12 bytes, then corner 1's y: 84 + 24 + 4.
  EXPECT_TRUE(throws_error([&] { stl(bytes); }, "mem.stl", "byte 112", "NaN or infinite"));
}

TEST(StlErrors, BinaryShorterThanItsHeaderIsTruncated) {
  EXPECT_TRUE(throws_error([] { parse_stl_binary(bytes_of(std::string(40, '\0')), "mem.stl"); },
                           "mem.stl", "byte 40", "truncated"));
}

TEST(StlErrors, BinaryCountThatDisagreesWithTheSizeIsRefused) {
  const std::vector<std::array<float, 3>> one{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_TRUE(
      throws_error([&] { stl(binary_stl("b", one, 2)); }, "mem.stl", "byte 80",
                   "truncated: the header's triangle count 2 needs 184 bytes, the file has 134"));
  EXPECT_TRUE(throws_error([&] { stl(binary_stl("b", one, 0)); }, "mem.stl", "byte 80",
                           "counts disagree with the data"));
}

TEST(StlErrors, BillionsOfTrianglesInAShortFileAreRefusedBeforeReading) {
  EXPECT_TRUE(throws_error([] { stl(binary_stl("b", {}, 0xFFFFFFFFu)); }, "mem.stl", "byte 80",
                           "triangle count 4294967295 needs 214748364834 bytes"));
}

TEST(StlWrite, FloatRepresentableMeshRoundTripsCornerByCorner) {
  // A torus rounded to float32 has distinct float vertices, so reading back welds nothing;
  // welding numbers the vertices in the order the triangles first use them.
  TriMesh mesh = make_torus(0.1, 0.03, 32, 16);
  for (Vec3& p : mesh.vertices) p = p.cast<float>().cast<double>();
  const TriMesh back = stl(format_stl(mesh));
  ASSERT_EQ(back.vertices.size(), mesh.vertices.size());
  ASSERT_EQ(back.triangles.size(), mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    ASSERT_EQ(back.corners(t), mesh.corners(t)) << "triangle " << t;
  }
}

TEST(StlWrite, FileRoundTripAndNormals) {
  TriMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(0, 2, 0)};
  mesh.triangles = {Triangle{0, 1, 2}};
  const auto path = test::temp_file("round_trip.stl");
  write_stl(mesh, path);
  const std::vector<char> raw = read_file_bytes(path);
  ASSERT_EQ(raw.size(), 134u);
  float normal[3];
  std::memcpy(normal, raw.data() + 84, sizeof normal);
  // (b - a) x (c - a) = (2,0,0) x (0,2,0) = (0,0,4), normalised (0,0,1).
  EXPECT_EQ(Vec3(normal[0], normal[1], normal[2]), Vec3(0, 0, 1));
  EXPECT_TRUE(test::same_mesh(read_stl(path), mesh));
  std::filesystem::remove(path);
}

TEST(StlWrite, CoordinatesBeyondFloatRangeAreRefused) {
  TriMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(1e39, 0, 0), Vec3(0, 1, 0)};
  mesh.triangles = {Triangle{0, 1, 2}};
  EXPECT_TRUE(throws_error([&] { format_stl(mesh); }, "format_stl", "vertex 1", "float32"));
}

TEST(StlRead, BundledSphereStlMatchesSphereOffWithinFloatRounding) {
  const TriMesh from_stl = read_stl(test::example_file("sphere.stl"));
  const TriMesh from_off = read_off(test::example_file("sphere.off"));
  ASSERT_EQ(from_stl.vertices.size(), from_off.vertices.size());
  ASSERT_EQ(from_stl.triangles.size(), from_off.triangles.size());
  // Same point set: every STL vertex has an OFF vertex within float32 rounding.
  for (const Vec3& p : from_stl.vertices) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Vec3& q : from_off.vertices) nearest = std::min(nearest, (p - q).norm());
    EXPECT_LT(nearest, 1e-6);
  }
}

}  // namespace
}  // namespace graspdb
