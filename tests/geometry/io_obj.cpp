// Wavefront OBJ reading and writing: vertices, the four face reference forms, relative
// indices, skipped statements, text quirks, every broken case located by line, round trips.

#include <gtest/gtest.h>

#include <random>
#include <string>

#include "graspdb/geometry/io/obj.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "io_support.hpp"

namespace graspdb {
namespace {

using test::bytes_of;
using test::throws_error;

TriMesh obj(std::string_view text) {
  return parse_obj(bytes_of(text), "mem.obj");
}

constexpr std::string_view triangle_vertices = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

TEST(ObjRead, AssimpBoxQuadsBecomeTwelveFanTriangles) {
  const TriMesh mesh = read_obj(test::mesh_file("assimp_box.obj"));
  ASSERT_EQ(mesh.vertices.size(), 8u);
  ASSERT_EQ(mesh.triangles.size(), 12u);
  EXPECT_EQ(mesh.vertices[0], Vec3(-0.5, -0.5, 0.5));
  EXPECT_EQ(mesh.vertices[7], Vec3(0.5, 0.5, 0.5));
  // "f 4 3 2 1" (1-based) is the fan (3, 2, 1), (3, 1, 0).
  EXPECT_EQ(mesh.triangles[0], (Triangle{3, 2, 1}));
  EXPECT_EQ(mesh.triangles[1], (Triangle{3, 1, 0}));
}

TEST(ObjRead, VertexColoursAfterTheCoordinatesAreIgnored) {
  const TriMesh mesh = read_obj(test::mesh_file("assimp_cube_vertexcolors.obj"));
  ASSERT_EQ(mesh.vertices.size(), 8u);
  EXPECT_EQ(mesh.triangles.size(), 12u);
  EXPECT_EQ(mesh.vertices[1], Vec3(0, 0, 1));
  EXPECT_EQ(mesh.vertices[6], Vec3(1, 1, 0));
}

TEST(ObjRead, OptionalWeightIsIgnored) {
  const TriMesh mesh = obj("v 1 2 3 0.5\nv 4 5 6 1.0\nv 7 8 9\nf 1 2 3\n");
  EXPECT_EQ(mesh.vertices[0], Vec3(1, 2, 3));
  EXPECT_EQ(mesh.vertices[1], Vec3(4, 5, 6));
}

TEST(ObjRead, AllFourReferenceFormsNameTheSameVertices) {
  const std::string body = std::string(triangle_vertices) + "vt 0 0\nvt 1 0\nvt 0 1\nvn 0 0 1\n";
  for (const char* face : {"f 1 2 3\n", "f 1/1 2/2 3/3\n", "f 1//1 2//1 3//1\n",
                           "f 1/1/1 2/2/1 3/3/1\n", "f 1/1/1 2//1 3\n"}) {
    const TriMesh mesh = obj(body + face);
    ASSERT_EQ(mesh.triangles.size(), 1u) << face;
    EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2})) << face;
  }
}

TEST(ObjRead, NegativeIndicesCountBackFromTheLastVertexRead) {
  // At the first face 3 vertices exist: -1 is vertex 3 (0-based 2). At the second, 4 exist.
  const TriMesh mesh =
      obj(std::string(triangle_vertices) + "f -3 -2 -1\nv 1 1 0\nf -1 -3 -2/5/7\n");
  ASSERT_EQ(mesh.triangles.size(), 2u);
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(mesh.triangles[1], (Triangle{3, 1, 2}));
}

TEST(ObjRead, PolygonsBecomeFansFromTheirFirstVertex) {
  const TriMesh mesh = obj(std::string(triangle_vertices) + "v 1 1 0\nv 2 2 0\nf 1 2 4 5 3\n");
  ASSERT_EQ(mesh.triangles.size(), 3u);
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 3}));
  EXPECT_EQ(mesh.triangles[1], (Triangle{0, 3, 4}));
  EXPECT_EQ(mesh.triangles[2], (Triangle{0, 4, 2}));
}

TEST(ObjRead, OtherStatementsAreSkipped) {
  const TriMesh mesh =
      obj("mtllib box.mtl\no box\ng side front\ns off\nusemtl red paint\n" +
          std::string(triangle_vertices) +
          "vt 0.5 0.5\nvn 0 0 1\nvp 0.1 0.2\nl 1 2\np 3\ncstype bezier\ndeg 3\nc_interp on\n"
          "f 1 2 3\ns 1\nend\n");
  EXPECT_EQ(mesh.vertices.size(), 3u);
  EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(ObjRead, CrlfCommentsBlanksAndAMissingFinalLineFeedAreAccepted) {
  const TriMesh mesh =
      obj("# header\r\n\r\n   v  0 0 0 \r\nv\t1 0 0 # inline\r\nv 0 1 0\r\n\r\nf 1  2   3");
  EXPECT_EQ(mesh.vertices[1], Vec3(1, 0, 0));
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
}

TEST(ObjRead, BackslashContinuesAStatementOnTheNextLine) {
  const TriMesh mesh = obj("v 0 0 \\\n 0\nv 1 0 0\nv 0 1 0\nf 1 \\\r\n 2 3\n");
  EXPECT_EQ(mesh.vertices[0], Vec3(0, 0, 0));
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
}

TEST(ObjRead, Utf8ByteOrderMarkIsSkipped) {
  const TriMesh mesh = obj("\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(ObjRead, PointsAndLinesOnlyGiveNoTriangles) {
  const TriMesh mesh = obj(std::string(triangle_vertices) + "l 1 2 3\np 1\n");
  EXPECT_EQ(mesh.vertices.size(), 3u);
  EXPECT_TRUE(mesh.triangles.empty());
}

TEST(ObjErrors, EmptyFileNamesThePath) {
  const auto path = test::mesh_file("empty.obj");
  EXPECT_TRUE(throws_error([&] { read_obj(path); }, path.string(), "byte 0", "empty file"));
}

TEST(ObjErrors, MissingFileCannotBeOpened) {
  const auto path = test::mesh_file("no_such_file.obj");
  EXPECT_TRUE(throws_error([&] { read_obj(path); }, path.string(), "", "cannot open"));
}

TEST(ObjErrors, AssimpMalformedIndexBeyondTheVerticesIsLocated) {
  const auto path = test::mesh_file("assimp_malformed.obj");
  EXPECT_TRUE(throws_error([&] { read_obj(path); }, path.string(), "line 23",
                           "vertex index 12 refers to no vertex (8 defined so far)"));
}

TEST(ObjErrors, AssimpMalformedEmptyFaceIsLocated) {
  const auto path = test::mesh_file("assimp_malformed2.obj");
  EXPECT_TRUE(
      throws_error([&] { read_obj(path); }, path.string(), "line 23", "face has 0 vertices"));
}

TEST(ObjErrors, IndexZeroIsRefused) {
  EXPECT_TRUE(throws_error([] { obj(std::string(triangle_vertices) + "f 0 1 2\n"); }, "mem.obj",
                           "line 4", "vertex index 0"));
}

TEST(ObjErrors, RelativeIndexBeforeTheFirstVertexIsRefused) {
  EXPECT_TRUE(throws_error([] { obj(std::string(triangle_vertices) + "f -4 1 2\n"); }, "mem.obj",
                           "line 4", "vertex index -4 refers to no vertex"));
}

TEST(ObjErrors, ForwardReferencesAreRefused) {
  EXPECT_TRUE(throws_error([] { obj("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n"); }, "mem.obj", "line 3",
                           "vertex index 3 refers to no vertex (2 defined so far)"));
}

TEST(ObjErrors, FacesNeedThreeVertices) {
  EXPECT_TRUE(throws_error([] { obj(std::string(triangle_vertices) + "\nf 1 2\n"); }, "mem.obj",
                           "line 5", "face has 2 vertices"));
}

TEST(ObjErrors, MalformedReferencesAreQuoted) {
  EXPECT_TRUE(throws_error([] { obj(std::string(triangle_vertices) + "f 1 2/x 3\n"); }, "mem.obj",
                           "line 4", "expected a texture coordinate index, found 'x'"));
  EXPECT_TRUE(throws_error([] { obj(std::string(triangle_vertices) + "f 1 2// 3\n"); }, "mem.obj",
                           "line 4", "expected a normal index"));
  EXPECT_TRUE(throws_error([] { obj(std::string(triangle_vertices) + "f 1 2.5 3\n"); }, "mem.obj",
                           "line 4", "found '2.5'"));
}

TEST(ObjErrors, VerticesNeedThreeFiniteCoordinates) {
  EXPECT_TRUE(throws_error([] { obj("v 0 0 0\nv 1 0\n"); }, "mem.obj", "line 2",
                           "expected 3 vertex coordinates, found end of line"));
  EXPECT_TRUE(
      throws_error([] { obj("v 0 0 0\n\nv 1 inf 0\n"); }, "mem.obj", "line 3", "NaN or infinite"));
  EXPECT_TRUE(throws_error([] { obj("v 0 0 NaN\n"); }, "mem.obj", "line 1", "NaN or infinite"));
}

TEST(ObjErrors, MalformedNumberFromAssimpNumberFormatsIsQuoted) {
  // assimp's number_formats.obj writes "3.1+e2", which is no number.
  EXPECT_TRUE(
      throws_error([] { obj("v 1e+2 2.e+1 3.1+e2\n"); }, "mem.obj", "line 1", "found '3.1+e2'"));
}

TEST(ObjErrors, LinesThatAreNoStatementAreRefused) {
  EXPECT_TRUE(throws_error([] { obj("v 0 0 0\n12 13 14\n"); }, "mem.obj", "line 2",
                           "not an OBJ statement: '12'"));
  EXPECT_TRUE(throws_error([] { obj("\x01\x02\x03 binary\n"); }, "mem.obj", "line 1",
                           "not an OBJ statement: '\?\?\?'"));
}

TEST(ObjErrors, Utf16IsRefusedWithAHint) {
  const auto path = test::mesh_file("assimp_box_utf16be.obj");
  EXPECT_TRUE(throws_error([&] { read_obj(path); }, path.string(), "line 1", "UTF-16"));
}

TEST(ObjWrite, RoundTripReproducesEveryDoubleExactly) {
  TriMesh mesh = make_torus(0.3, 0.1, 20, 10);
  std::mt19937_64 rng(77);
  std::uniform_real_distribution<double> scale(-1e6, 1e6);
  for (Vec3& p : mesh.vertices) p *= scale(rng);
  EXPECT_TRUE(test::same_mesh(obj(format_obj(mesh)), mesh));
}

TEST(ObjWrite, FileRoundTripReproducesTheMesh) {
  const TriMesh mesh = make_torus(2.0, 0.5, 12, 6);
  const auto path = test::temp_file("round_trip.obj");
  write_obj(mesh, path);
  EXPECT_TRUE(test::same_mesh(read_obj(path), mesh));
  std::filesystem::remove(path);
}

TEST(ObjWrite, FormatIsTheDocumentedText) {
  TriMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(1.5, 0, 0), Vec3(0, -2, 0)};
  mesh.triangles = {Triangle{0, 1, 2}};
  EXPECT_EQ(format_obj(mesh), "# written by graspdb\nv 0 0 0\nv 1.5 0 0\nv 0 -2 0\nf 1 2 3\n");
}

TEST(ObjWrite, EmptyMeshRoundTripsThroughANonEmptyFile) {
  const std::string text = format_obj(TriMesh{});
  EXPECT_FALSE(text.empty());
  EXPECT_TRUE(test::same_mesh(obj(text), TriMesh{}));
}

}  // namespace
}  // namespace graspdb
