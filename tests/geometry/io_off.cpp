// OFF reading and writing: the Princeton Shape Benchmark dialect, its variants, every broken
// case located by line, and exact write-read round trips.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "graspdb/geometry/io/off.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "io_support.hpp"

namespace graspdb {
namespace {

using test::bytes_of;
using test::throws_error;

TriMesh off(std::string_view text) {
  return parse_off(bytes_of(text), "mem.off");
}

TEST(OffRead, AssimpCubeQuadsBecomeTwelveFanTriangles) {
  const TriMesh mesh = read_off(test::mesh_file("assimp_cube.off"));
  ASSERT_EQ(mesh.vertices.size(), 8u);
  ASSERT_EQ(mesh.triangles.size(), 12u);
  EXPECT_EQ(mesh.vertices[0], Vec3(-0.5, -0.5, 0.5));
  EXPECT_EQ(mesh.vertices[7], Vec3(0.5, -0.5, -0.5));
  // First face "4 0 1 3 2": the fan from vertex 0 is (0, 1, 3), (0, 3, 2).
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 3}));
  EXPECT_EQ(mesh.triangles[1], (Triangle{0, 3, 2}));
  // Last face "4 6 0 2 4".
  EXPECT_EQ(mesh.triangles[10], (Triangle{6, 0, 2}));
  EXPECT_EQ(mesh.triangles[11], (Triangle{6, 2, 4}));
}

TEST(OffRead, BundledCubeHasEdgeTwoCentredAtTheOrigin) {
  const TriMesh mesh = read_off(test::example_file("cube.off"));
  ASSERT_EQ(mesh.vertices.size(), 8u);
  ASSERT_EQ(mesh.triangles.size(), 12u);
  for (const Vec3& p : mesh.vertices) EXPECT_EQ(p.cwiseAbs(), Vec3(1, 1, 1));
}

TEST(OffRead, BundledBunnyHasItsPublishedCounts) {
  const TriMesh mesh = read_off(test::example_file("bunny.off"));
  EXPECT_EQ(mesh.vertices.size(), 1839u);
  EXPECT_EQ(mesh.triangles.size(), 3674u);
}

TEST(OffRead, CountsMayShareTheHeaderLine) {
  const TriMesh mesh = off("OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
}

TEST(OffRead, EdgeCountIsOptional) {
  const TriMesh mesh = off("OFF\n3 1\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(OffRead, CommentsAndBlankLinesMayAppearAnywhere) {
  const TriMesh mesh =
      off("# made by hand\n\nOFF # keyword\n# counts next\n3 1 0 # counts\n\n"
          "0 0 0 # first\n# between\n1 0 0\n\n0 1 0\n# faces\n3 0 1 2 # last\n# end\n\n");
  EXPECT_EQ(mesh.vertices[1], Vec3(1, 0, 0));
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
}

TEST(OffRead, CrlfLineEndingsReadLikeLf) {
  const TriMesh mesh = off("OFF\r\n3 1 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n");
  EXPECT_EQ(mesh.vertices[2], Vec3(0, 1, 0));
  EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(OffRead, PerVertexAndPerFaceColoursAreIgnored) {
  const TriMesh mesh =
      off("COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n"
          "3 0 1 2 0.5 0.5 0.5 1\n");
  EXPECT_EQ(mesh.vertices[1], Vec3(1, 0, 0));
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
}

TEST(OffRead, NormalAndTextureVariantsAreRead) {
  for (const char* keyword : {"NOFF", "STOFF", "CNOFF", "STCNOFF"}) {
    const std::string text = std::string(keyword) +
                             "\n3 1 0\n0 0 0 0 0 1 0.1 0.2\n1 0 0 0 0 1 0.3 0.4\n"
                             "0 1 0 0 0 1 0.5 0.6\n3 2 1 0\n";
    const TriMesh mesh = off(text);
    EXPECT_EQ(mesh.vertices[2], Vec3(0, 1, 0)) << keyword;
    EXPECT_EQ(mesh.triangles[0], (Triangle{2, 1, 0})) << keyword;
  }
}

TEST(OffRead, HeaderKeywordMayBeOmitted) {
  const TriMesh mesh = off("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(OffRead, PolygonsBecomeFansFromTheirFirstVertex) {
  // A pentagon (n = 5) gives n - 2 = 3 triangles, all sharing vertex 4.
  const TriMesh mesh =
      off("OFF\n5 1 0\n1 0 0\n0.3 0.9 0\n-0.8 0.6 0\n-0.8 -0.6 0\n0.3 -0.9 0\n"
          "5 4 0 1 2 3\n");
  ASSERT_EQ(mesh.triangles.size(), 3u);
  EXPECT_EQ(mesh.triangles[0], (Triangle{4, 0, 1}));
  EXPECT_EQ(mesh.triangles[1], (Triangle{4, 1, 2}));
  EXPECT_EQ(mesh.triangles[2], (Triangle{4, 2, 3}));
}

TEST(OffRead, NumbersAcceptSignsExponentsAndBareDecimalPoints) {
  const TriMesh mesh = off("OFF\n3 1 0\n+1.5e-3 -.5 5.\n1E2 -0 +0.25\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(mesh.vertices[0], Vec3(1.5e-3, -0.5, 5.0));
  EXPECT_EQ(mesh.vertices[1], Vec3(100.0, 0.0, 0.25));
}

TEST(OffRead, ZeroFacesGiveAPointSet) {
  const TriMesh mesh = off("OFF\n2 0 0\n0 0 0\n1 1 1\n");
  EXPECT_EQ(mesh.vertices.size(), 2u);
  EXPECT_TRUE(mesh.triangles.empty());
}

TEST(OffErrors, EmptyFileNamesThePath) {
  const auto path = test::mesh_file("empty.off");
  EXPECT_TRUE(throws_error([&] { read_off(path); }, path.string(), "byte 0", "empty file"));
}

TEST(OffErrors, OnlyCommentsIsNoData) {
  EXPECT_TRUE(throws_error([] { off("# nothing\n\n  \n"); }, "mem.off", "line 4", "no data"));
}

TEST(OffErrors, MissingFileCannotBeOpened) {
  const auto path = test::mesh_file("no_such_file.off");
  EXPECT_TRUE(throws_error([&] { read_off(path); }, path.string(), "", "cannot open"));
}

TEST(OffErrors, WrongKeywordIsNotOff) {
  EXPECT_TRUE(throws_error([] { off("PLY\n3 1 0\n"); }, "mem.off", "line 1", "not an OFF file"));
}

TEST(OffErrors, OtherDimensionsAndBinaryOffAreRefused) {
  EXPECT_TRUE(
      throws_error([] { off("4OFF\n1 0 0\n0 0 0 0\n"); }, "mem.off", "line 1", "dimension"));
  EXPECT_TRUE(throws_error([] { off("OFF BINARY\n"); }, "mem.off", "line 1", "binary OFF"));
}

TEST(OffErrors, MissingFaceCountIsLocated) {
  EXPECT_TRUE(throws_error([] { off("OFF\n3\n0 0 0\n"); }, "mem.off", "line 2", "face count"));
}

TEST(OffErrors, TruncatedVerticesAreLocatedAtTheEnd) {
  // The size check passes (3 * 6 + 0 * 8 = 18 <= 19 bytes) but the third vertex is missing.
  EXPECT_TRUE(throws_error([] { off("OFF\n3 0 0\n0 0 0\n1 0 0\n  # x\n\n\n"); }, "mem.off",
                           "line 8", "truncated: the header claims 3 vertices, the file holds 2"));
}

TEST(OffErrors, TruncatedFacesAreLocatedAtTheEnd) {
  EXPECT_TRUE(throws_error([] { off("OFF\n3 2 0\n0.000 0 0\n1.000 0 0\n0.000 1 0\n3 0 1 2\n"); },
                           "mem.off", "line 7",
                           "truncated: the header claims 2 faces, the file holds 1"));
}

TEST(OffErrors, FacesBeyondTheCountDisagreeWithTheHeader) {
  // As in CGAL's prim.off: a stray face after the header's last one.
  EXPECT_TRUE(throws_error([] { off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 2 1 0\n"); },
                           "mem.off", "line 7", "counts disagree"));
}

TEST(OffErrors, IndexOutOfRangeNamesTheIndexAndLine) {
  EXPECT_TRUE(throws_error([] { off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"); }, "mem.off",
                           "line 6", "vertex index 3 out of range (3 vertices)"));
  EXPECT_TRUE(throws_error([] { off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"); }, "mem.off",
                           "line 6", "vertex index -1 out of range"));
}

TEST(OffErrors, FacesNeedThreeVertices) {
  EXPECT_TRUE(throws_error([] { off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1 \n"); }, "mem.off",
                           "line 6", "face has 2 vertices"));
}

TEST(OffErrors, FaceShorterThanItsCountIsLocated) {
  EXPECT_TRUE(throws_error([] { off("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n4 0 1 2\n"); }, "mem.off",
                           "line 6", "expected vertex index 4 of 4, found end of line"));
}

TEST(OffErrors, AssimpInvalidOffClaimsMoreThanItHolds) {
  // 3 vertices and 4 faces need at least 3 * 6 + 4 * 8 = 50 bytes; 45 follow the counts.
  const auto path = test::mesh_file("assimp_invalid.off");
  EXPECT_TRUE(throws_error([&] { read_off(path); }, path.string(), "line 2",
                           "claims 3 vertices and 4 faces"));
}

TEST(OffErrors, NanAndInfiniteCoordinatesAreRefused) {
  EXPECT_TRUE(throws_error([] { off("OFF\n3 0 0\n0 0 0\n1 nan 0\n0 1 0\n"); }, "mem.off", "line 4",
                           "NaN or infinite"));
  EXPECT_TRUE(throws_error([] { off("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 -inf\n"); }, "mem.off", "line 5",
                           "NaN or infinite"));
  EXPECT_TRUE(throws_error([] { off("OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 1e999\n"); }, "mem.off",
                           "line 5", "out of range"));
}

TEST(OffErrors, MalformedNumbersAreQuoted) {
  EXPECT_TRUE(throws_error([] { off("OFF\n3 0 0\n0 0 0\n1 0.0.1 0\n0 1 0\n"); }, "mem.off",
                           "line 4", "expected a vertex coordinate, found '0.0.1'"));
  EXPECT_TRUE(throws_error([] { off("OFF\n3 0 0\n0.0 0.0 0.0\n1 0\n0 1 0\n"); }, "mem.off",
                           "line 4", "expected 3 vertex coordinates, found end of line"));
}

TEST(OffErrors, VertexCountBeyondThirtyTwoBitIndicesIsRefused) {
  const auto path = test::mesh_file("assimp_out_of_memory.off");
  EXPECT_TRUE(throws_error([&] { read_off(path); }, path.string(), "line 2",
                           "exceeds the 32-bit index range"));
}

TEST(OffErrors, BillionsOfElementsAreRefusedBeforeReading) {
  EXPECT_TRUE(throws_error([] { off("OFF\n3000000000 0 0\n0 0 0\n"); }, "mem.off", "line 2",
                           "more than the 6 bytes after it can hold"));
  EXPECT_TRUE(throws_error([] { off("OFF\n3 9000000000000000000 0\n0 0 0\n"); }, "mem.off",
                           "line 2", "claims 3 vertices and 9000000000000000000 faces"));
}

TEST(OffErrors, NegativeCountsAreRefused) {
  EXPECT_TRUE(throws_error([] { off("OFF\n-3 1 0\n"); }, "mem.off", "line 2", "negative"));
}

TEST(OffWrite, RoundTripReproducesEveryDoubleExactly) {
  TriMesh mesh = make_torus(0.08, 0.025, 24, 12);
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
  for (Vec3& p : mesh.vertices) p += Vec3(noise(rng), noise(rng), noise(rng));
  mesh.vertices[0] = Vec3(-0.0, 5e-324, std::numeric_limits<double>::max());
  mesh.vertices[1] = Vec3(1e-300, -1e300, 0.1);
  EXPECT_TRUE(test::same_mesh(off(format_off(mesh)), mesh));
}

TEST(OffWrite, FileRoundTripReproducesTheMesh) {
  const TriMesh mesh = make_torus(2.0, 0.5, 16, 8);
  const auto path = test::temp_file("round_trip.off");
  write_off(mesh, path);
  EXPECT_TRUE(test::same_mesh(read_off(path), mesh));
  std::filesystem::remove(path);
}

TEST(OffWrite, FormatIsTheDocumentedText) {
  TriMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 0.1, 0)};
  mesh.triangles = {Triangle{0, 1, 2}};
  EXPECT_EQ(format_off(mesh), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 0.1 0\n3 0 1 2\n");
}

TEST(OffWrite, InvalidMeshesAreRefused) {
  TriMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0)};
  mesh.triangles = {Triangle{0, 0, 1}};
  EXPECT_TRUE(throws_error([&] { format_off(mesh); }, "format_off", "triangle 0", "out of range"));
}

TEST(OffWrite, UnwritablePathIsNamed) {
  const std::filesystem::path path = "/nonexistent-dir/x.off";
  EXPECT_TRUE(throws_error([&] { write_off(TriMesh{}, path); }, path.string(), "",
                           "cannot open for writing"));
}

}  // namespace
}  // namespace graspdb
