// load_mesh / parse_mesh: the format chosen by content first (magic words, STL's size rule),
// by the file name's extension second, and the errors when neither decides.

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "io_support.hpp"

namespace graspdb {
namespace {

using test::bytes_of;
using test::throws_error;

std::optional<MeshFormat> detect(std::string_view text) {
  return detect_mesh_format(bytes_of(text));
}

// An outward-oriented tetrahedron whose vertices are numbered in the order its triangles
// first use them, as STL welding numbers them, so that every format reproduces it exactly.
TriMesh tetrahedron() {
  TriMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(0, 1, 0), Vec3(1, 0, 0), Vec3(0, 0, 1)};
  mesh.triangles = {Triangle{0, 1, 2}, Triangle{0, 2, 3}, Triangle{0, 3, 1}, Triangle{2, 1, 3}};
  return mesh;
}

TEST(DetectMeshFormat, OffKeywordsAfterComments) {
  EXPECT_EQ(detect("OFF\n0 0 0\n"), MeshFormat::off);
  EXPECT_EQ(detect("# made by hand\n\nCOFF\n0 0 0\n"), MeshFormat::off);
  EXPECT_EQ(detect("NOFF 0 0 0\n"), MeshFormat::off);
  EXPECT_EQ(detect("STOFF\n"), MeshFormat::off);
}

TEST(DetectMeshFormat, PlyMagicLine) {
  EXPECT_EQ(detect("ply\nformat ascii 1.0\n"), MeshFormat::ply);
  EXPECT_EQ(detect("ply\r\nformat ascii 1.0\r\n"), MeshFormat::ply);
  EXPECT_EQ(detect("plyfoo\n"), std::nullopt);
}

TEST(DetectMeshFormat, AsciiAndBinaryStl) {
  EXPECT_EQ(detect("solid x\nendsolid x\n"), MeshFormat::stl);
  EXPECT_EQ(detect(format_stl(tetrahedron(), "exported")), MeshFormat::stl);
  EXPECT_EQ(detect(format_stl(tetrahedron(), "solid but binary")), MeshFormat::stl);
}

TEST(DetectMeshFormat, ObjStatementsAfterComments) {
  EXPECT_EQ(detect("# Blender\nmtllib a.mtl\no Cube\nv 0 0 0\n"), MeshFormat::obj);
  EXPECT_EQ(detect("v 0 0 0\n"), MeshFormat::obj);
  EXPECT_EQ(detect("g group\n"), MeshFormat::obj);
}

TEST(DetectMeshFormat, UnknownContentIsUndecided) {
  EXPECT_EQ(detect(""), std::nullopt);
  EXPECT_EQ(detect("3 1 0\n0 0 0\n"), std::nullopt);  // headerless OFF
  EXPECT_EQ(detect("<?xml version='1.0'?>"), std::nullopt);
}

TEST(MeshFormatFromExtension, IsCaseInsensitive) {
  EXPECT_EQ(mesh_format_from_extension("a/b/model.OFF"), MeshFormat::off);
  EXPECT_EQ(mesh_format_from_extension("model.Obj"), MeshFormat::obj);
  EXPECT_EQ(mesh_format_from_extension("model.stl"), MeshFormat::stl);
  EXPECT_EQ(mesh_format_from_extension("model.PLY"), MeshFormat::ply);
  EXPECT_EQ(mesh_format_from_extension("model.off.gz"), std::nullopt);
  EXPECT_EQ(mesh_format_from_extension("off"), std::nullopt);
}

TEST(ParseMesh, EveryWriterOutputIsReadBackByContentAlone) {
  const TriMesh mesh = tetrahedron();
  for (const std::string& bytes :
       {format_off(mesh), format_obj(mesh), format_ply(mesh, PlyEncoding::ascii),
        format_ply(mesh, PlyEncoding::binary_little_endian),
        format_ply(mesh, PlyEncoding::binary_big_endian), format_stl(mesh),
        format_stl(mesh, "solid binary header")}) {
    EXPECT_TRUE(test::same_mesh(parse_mesh(bytes_of(bytes), "no_extension"), mesh));
  }
}

TEST(ParseMesh, ContentBeatsAMisleadingExtension) {
  const std::string off = format_off(tetrahedron());
  EXPECT_TRUE(test::same_mesh(parse_mesh(bytes_of(off), "really_off.stl"), tetrahedron()));
}

TEST(ParseMesh, ExtensionDecidesWhenTheContentCannot) {
  const TriMesh mesh =
      parse_mesh(bytes_of("3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"), "headerless.off");
  EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(ParseMesh, BinaryStlWhoseHeaderStartsWithSolidIsReadAsBinary) {
  const TriMesh mesh = tetrahedron();
  const std::string bytes = format_stl(mesh, "solid tetrahedron exported by a CAD tool");
  ASSERT_EQ(bytes.substr(0, 5), "solid");
  EXPECT_TRUE(test::same_mesh(parse_mesh(bytes_of(bytes), "t.stl"), mesh));
}

TEST(ParseMesh, TruncatedBinaryStlWithSolidHeaderReportsTheAsciiReading) {
  // Not binary-sized, starts with "solid": read as ASCII, whose error names the first line.
  std::string bytes = format_stl(tetrahedron(), "solid x");
  bytes.resize(bytes.size() - 10);
  EXPECT_TRUE(throws_error([&] { parse_mesh(bytes_of(bytes), "t.stl"); }, "t.stl", "line 1",
                           "truncated: 'endsolid' is missing"));
}

TEST(ParseMesh, UndecidableInputIsRefused) {
  EXPECT_TRUE(throws_error([] { parse_mesh(bytes_of("hello"), "notes.txt"); }, "notes.txt", "",
                           "unrecognised mesh format"));
}

TEST(ParseMesh, EmptyInputIsRefused) {
  EXPECT_TRUE(
      throws_error([] { parse_mesh(bytes_of(""), "x.ply"); }, "x.ply", "byte 0", "empty file"));
}

TEST(LoadMesh, ReadsEveryBundledFormatFile) {
  EXPECT_EQ(load_mesh(test::mesh_file("assimp_cube.off")).triangles.size(), 12u);
  EXPECT_EQ(load_mesh(test::mesh_file("assimp_box.obj")).triangles.size(), 12u);
  EXPECT_EQ(load_mesh(test::mesh_file("assimp_cube_binary.ply")).triangles.size(), 12u);
  EXPECT_EQ(load_mesh(test::mesh_file("assimp_cube_ascii.ply")).triangles.size(), 12u);
  EXPECT_EQ(load_mesh(test::mesh_file("assimp_two_solids.stl")).triangles.size(), 2u);
  EXPECT_EQ(load_mesh(test::mesh_file("assimp_spider_binary.stl")).triangles.size(), 1368u);
  EXPECT_EQ(load_mesh(test::example_file("sphere.stl")).triangles.size(), 320u);
}

TEST(LoadMesh, FileWrittenInEachFormatLoadsBack) {
  const TriMesh mesh = make_torus(1.0, 0.25, 8, 6);
  const auto off = test::temp_file("load.off");
  const auto ply = test::temp_file("load.ply");
  write_off(mesh, off);
  write_ply(mesh, ply, PlyEncoding::binary_big_endian);
  EXPECT_TRUE(test::same_mesh(load_mesh(off), mesh));
  EXPECT_TRUE(test::same_mesh(load_mesh(ply), mesh));
  std::filesystem::remove(off);
  std::filesystem::remove(ply);
}

TEST(LoadMesh, MissingFileAndDirectoryCannotBeOpened) {
  const auto missing = test::mesh_file("missing.ply");
  EXPECT_TRUE(throws_error([&] { load_mesh(missing); }, missing.string(), "", "cannot open"));
  const auto directory = test::mesh_file("");
  EXPECT_TRUE(throws_error([&] { load_mesh(directory); }, directory.string(), "",
                           "cannot open: is a directory"));
}

TEST(LoadMesh, ErrorsOfTheChosenReaderNameThePath) {
  const auto path = test::mesh_file("assimp_malformed.obj");
  EXPECT_TRUE(throws_error([&] { load_mesh(path); }, path.string(), "line 23", "vertex index 12"));
}

}  // namespace
}  // namespace graspdb
