// PLY reading and writing in all three encodings: any property order and scalar type, both
// index-list names, skipped properties, lists and elements, every broken case located by
// line (header, ASCII body) or byte (binary body), exact round trips.

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <string>

#include "graspdb/geometry/io/detail/byte_order.hpp"
#include "graspdb/geometry/io/ply.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "io_support.hpp"

namespace graspdb {
namespace {

using test::bytes_of;
using test::throws_error;

TriMesh ply(std::string_view text) {
  return parse_ply(bytes_of(text), "mem.ply");
}

// Appends binary scalars in the given byte order.
struct Body {
  bool big = false;
  std::string bytes;
  template <class T>
  Body& put(T value) {
    detail::append_scalar(bytes, value, big);
    return *this;
  }
};

const char* format_line(PlyEncoding encoding) {
  switch (encoding) {
    case PlyEncoding::ascii: return "format ascii 1.0\n";
    case PlyEncoding::binary_little_endian: return "format binary_little_endian 1.0\n";
    case PlyEncoding::binary_big_endian: return "format binary_big_endian 1.0\n";
  }
  return "";
}

TEST(PlyRead, AssimpAsciiCubeHasEightVerticesAndTwelveTriangles) {
  const TriMesh mesh = read_ply(test::mesh_file("assimp_cube_ascii.ply"));
  ASSERT_EQ(mesh.vertices.size(), 8u);
  ASSERT_EQ(mesh.triangles.size(), 12u);
  EXPECT_EQ(mesh.vertices[6], Vec3(1, 1, 1));
  // "4 0 1 2 3" is the fan (0, 1, 2), (0, 2, 3).
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
  EXPECT_EQ(mesh.triangles[1], (Triangle{0, 2, 3}));
}

TEST(PlyRead, AssimpBinaryCubeIsAClosedUnitCube) {
  const TriMesh mesh = read_ply(test::mesh_file("assimp_cube_binary.ply"));
  ASSERT_EQ(mesh.vertices.size(), 8u);
  ASSERT_EQ(mesh.triangles.size(), 12u);
  // Every coordinate of a cube's corner is one of two values, and all 8 corners differ.
  for (std::size_t i = 0; i < 8; ++i) {
    for (std::size_t j = i + 1; j < 8; ++j) EXPECT_NE(mesh.vertices[i], mesh.vertices[j]);
  }
  validate(mesh, "cube");
}

TEST(PlyRead, EveryScalarTypeAndBothNamesReadAsCoordinates) {
  // x as char/int8 (-3), y as ushort/uint16 (65535), z as double/float64 (0.1) and the other
  // five types as skipped properties, in every encoding.
  for (PlyEncoding encoding :
       {PlyEncoding::ascii, PlyEncoding::binary_little_endian, PlyEncoding::binary_big_endian}) {
    for (bool new_names : {false, true}) {
      std::string text = std::string("ply\n") + format_line(encoding) + "element vertex 1\n";
      text += new_names ? "property uint8 a\nproperty int8 x\nproperty int16 b\nproperty uint16 y\n"
                          "property int32 c\nproperty uint32 d\nproperty float32 e\n"
                          "property float64 z\n"
                        : "property uchar a\nproperty char x\nproperty short b\nproperty ushort y\n"
                          "property int c\nproperty uint d\nproperty float e\nproperty double z\n";
      text += "end_header\n";
      if (encoding == PlyEncoding::ascii) {
        text += "200 -3 -300 65535 -70000 4000000000 2.5 0.1\n";
      } else {
        Body body{encoding == PlyEncoding::binary_big_endian, {}};
        body.put(std::uint8_t{200}).put(std::int8_t{-3}).put(std::int16_t{-300});
        body.put(std::uint16_t{65535}).put(std::int32_t{-70000}).put(std::uint32_t{4000000000u});
        body.put(2.5f).put(0.1);
        text += body.bytes;
      }
      const TriMesh mesh = ply(text);
      ASSERT_EQ(mesh.vertices.size(), 1u);
      EXPECT_EQ(mesh.vertices[0], Vec3(-3, 65535, 0.1))
          << ply_format_keyword(encoding) << (new_names ? " int8.. names" : " char.. names");
    }
  }
}

TEST(PlyRead, PropertiesMayComeInAnyOrder) {
  const TriMesh mesh =
      ply("ply\nformat ascii 1.0\nelement vertex 2\nproperty float nx\nproperty float z\n"
          "property uchar red\nproperty float y\nproperty float x\nend_header\n"
          "0 3 255 2 1\n0 6 0 5 4\n");
  EXPECT_EQ(mesh.vertices[0], Vec3(1, 2, 3));
  EXPECT_EQ(mesh.vertices[1], Vec3(4, 5, 6));
}

TEST(PlyRead, IndexListsOfAnyIntegerTypesAndBothNames) {
  for (PlyEncoding encoding : {PlyEncoding::binary_little_endian, PlyEncoding::binary_big_endian}) {
    const bool big = encoding == PlyEncoding::binary_big_endian;
    std::string text = std::string("ply\n") + format_line(encoding) +
                       "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                       "element face 2\nproperty list ushort short vertex_index\nend_header\n";
    Body body{big, {}};
    for (int i = 0; i < 4; ++i) body.put(float(i)).put(0.0f).put(0.0f);
    body.put(std::uint16_t{3}).put(std::int16_t{0}).put(std::int16_t{1}).put(std::int16_t{2});
    body.put(std::uint16_t{4}).put(std::int16_t{3}).put(std::int16_t{2}).put(std::int16_t{1});
    body.put(std::int16_t{0});
    const TriMesh mesh = ply(text + body.bytes);
    ASSERT_EQ(mesh.triangles.size(), 3u);
    EXPECT_EQ(mesh.vertices[3], Vec3(3, 0, 0));
    EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
    EXPECT_EQ(mesh.triangles[1], (Triangle{3, 2, 1}));
    EXPECT_EQ(mesh.triangles[2], (Triangle{3, 1, 0}));
  }
}

TEST(PlyRead, OtherElementsListsAndPropertiesAreSkippedInEveryEncoding) {
  // A material element before the vertices, a list inside the vertex element, a texcoord
  // list and a flag in the faces, and an edge element at the end.
  const std::string header =
      "comment exported for a test\nobj_info generated by hand\n"
      "element material 2\nproperty uchar r\nproperty list uchar float coefficients\n"
      "element vertex 3\nproperty list uint8 int32 neighbours\nproperty float x\n"
      "property float y\nproperty float z\nproperty double quality\n"
      "element face 1\nproperty uchar flags\nproperty list uchar float texcoord\n"
      "property list uchar uint vertex_indices\nproperty int id\n"
      "element edge 2\nproperty int vertex1\nproperty int vertex2\nend_header\n";
  for (PlyEncoding encoding :
       {PlyEncoding::ascii, PlyEncoding::binary_little_endian, PlyEncoding::binary_big_endian}) {
    std::string text = std::string("ply\n") + format_line(encoding) + header;
    if (encoding == PlyEncoding::ascii) {
      text +=
          "7 2 0.5 0.25\n8 0\n"
          "2 1 2 0 0 0 9.5\n0 1 0 0 1\n1 0 0 1 0 0.75\n"
          "1 6 0 0 1 0 0 1 3 0 1 2 42\n"
          "0 1\n1 2\n";
    } else {
      Body b{encoding == PlyEncoding::binary_big_endian, {}};
      b.put(std::uint8_t{7}).put(std::uint8_t{2}).put(0.5f).put(0.25f);
      b.put(std::uint8_t{8}).put(std::uint8_t{0});
      b.put(std::uint8_t{2}).put(1).put(2).put(0.0f).put(0.0f).put(0.0f).put(9.5);
      b.put(std::uint8_t{0}).put(1.0f).put(0.0f).put(0.0f).put(1.0);
      b.put(std::uint8_t{1}).put(0).put(0.0f).put(1.0f).put(0.0f).put(0.75);
      b.put(std::uint8_t{1}).put(std::uint8_t{6});
      for (float t : {0.f, 0.f, 1.f, 0.f, 0.f, 1.f}) b.put(t);
      b.put(std::uint8_t{3}).put(0u).put(1u).put(2u).put(42);
      b.put(0).put(1).put(1).put(2);
      text += b.bytes;
    }
    const TriMesh mesh = ply(text);
    ASSERT_EQ(mesh.vertices.size(), 3u) << ply_format_keyword(encoding);
    EXPECT_EQ(mesh.vertices[1], Vec3(1, 0, 0)) << ply_format_keyword(encoding);
    EXPECT_EQ(mesh.vertices[2], Vec3(0, 1, 0)) << ply_format_keyword(encoding);
    ASSERT_EQ(mesh.triangles.size(), 1u) << ply_format_keyword(encoding);
    EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2})) << ply_format_keyword(encoding);
  }
}

TEST(PlyRead, FaceElementMayPrecedeTheVertices) {
  const TriMesh mesh =
      ply("ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
          "element vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n"
          "3 2 1 0\n0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_EQ(mesh.triangles[0], (Triangle{2, 1, 0}));
  EXPECT_EQ(mesh.vertices[2], Vec3(0, 1, 0));
}

TEST(PlyRead, WithoutAFaceElementItIsAPointCloud) {
  const TriMesh mesh =
      ply("ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
          "property float z\nproperty uchar red\nend_header\n1 2 3 255\n4 5 6 0\n");
  EXPECT_EQ(mesh.vertices.size(), 2u);
  EXPECT_TRUE(mesh.triangles.empty());
}

TEST(PlyRead, CrlfHeaderAndAsciiBodyReadLikeLf) {
  const TriMesh mesh =
      ply("ply\r\nformat ascii 1.0\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\n"
          "property float z\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\n"
          "end_header\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n3 0 1 2\r\n");
  EXPECT_EQ(mesh.triangles.size(), 1u);
}

TEST(PlyRead, AsciiValuesMaySpreadOverLines) {
  const TriMesh mesh =
      ply("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
          "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
          "0 0 0 1 0\n0 0 1 0\n3\n0 1\n2\n");
  EXPECT_EQ(mesh.vertices[1], Vec3(1, 0, 0));
  EXPECT_EQ(mesh.triangles[0], (Triangle{0, 1, 2}));
}

TEST(PlyRead, TrailingLineFeedAfterBinaryBodyIsTolerated) {
  TriMesh mesh = make_torus(1.0, 0.5, 4, 3);
  const TriMesh back = ply(format_ply(mesh) + "\n");
  EXPECT_TRUE(test::same_mesh(back, mesh));
}

constexpr std::string_view triangle_header =
    "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
    "element face 1\nproperty list uchar int vertex_indices\nend_header\n";

std::string ascii_ply(std::string_view body) {
  return "ply\nformat ascii 1.0\n" + std::string(triangle_header) + std::string(body);
}

std::string binary_triangle_ply(std::uint8_t corners, std::int32_t last_index, float y1 = 0.0f) {
  std::string text = "ply\nformat binary_little_endian 1.0\n" + std::string(triangle_header);
  Body b;
  b.put(0.0f).put(0.0f).put(0.0f).put(1.0f).put(y1).put(0.0f).put(0.0f).put(1.0f).put(0.0f);
  b.put(corners);
  for (std::int32_t i = 0; i + 1 < corners; ++i) b.put(i);
  if (corners > 0) b.put(last_index);
  return text + b.bytes;
}

TEST(PlyErrors, EmptyFileNamesThePath) {
  const auto path = test::mesh_file("empty.ply");
  EXPECT_TRUE(throws_error([&] { read_ply(path); }, path.string(), "byte 0", "empty file"));
}

TEST(PlyErrors, MissingFileCannotBeOpened) {
  const auto path = test::mesh_file("no_such_file.ply");
  EXPECT_TRUE(throws_error([&] { read_ply(path); }, path.string(), "", "cannot open"));
}

TEST(PlyErrors, MagicLineIsRequired) {
  EXPECT_TRUE(throws_error([] { ply("plyx\nformat ascii 1.0\nend_header\n"); }, "mem.ply", "line 1",
                           "not a PLY file"));
}

TEST(PlyErrors, HeaderWithoutEndHeaderIsTruncated) {
  EXPECT_TRUE(throws_error([] { ply("ply\nformat ascii 1.0\nelement vertex 3\n"); }, "mem.ply",
                           "line 4", "'end_header' is missing"));
}

TEST(PlyErrors, MalformedHeaderLinesAreLocated) {
  EXPECT_TRUE(throws_error([] { ply("ply\nformat utf8 1.0\nend_header\n"); }, "mem.ply", "line 2",
                           "unknown encoding 'utf8'"));
  EXPECT_TRUE(
      throws_error([] { ply("ply\nformat ascii 1.0\nelement vertex 1\nproperty half x\n"); },
                   "mem.ply", "line 4", "unknown property type 'half'"));
  EXPECT_TRUE(throws_error([] { ply("ply\nformat ascii 1.0\nproperty float x\nend_header\n"); },
                           "mem.ply", "line 3", "before any element"));
  EXPECT_TRUE(throws_error([] { ply("ply\nformat ascii 1.0\nelement vertex -1\nend_header\n"); },
                           "mem.ply", "line 3", "not a non-negative integer"));
  EXPECT_TRUE(
      throws_error([] { ply("ply\nformat ascii 1.0\nCreated by Blender3D 247\nend_header\n"); },
                   "mem.ply", "line 3", "unknown header keyword 'Created'"));
  EXPECT_TRUE(throws_error([] { ply("ply\nelement vertex 0\nend_header\n"); }, "mem.ply", "line 3",
                           "no 'format' line"));
  EXPECT_TRUE(throws_error(
      [] {
        ply("ply\nformat ascii 1.0\nelement face 0\nproperty list float int vertex_indices\n");
      },
      "mem.ply", "line 4", "count type must be an integer type"));
}

TEST(PlyErrors, MeshRolesMustBePresentAndWellTyped) {
  EXPECT_TRUE(throws_error(
      [] {
        ply("ply\nformat ascii 1.0\nelement face 0\n"
            "property list uchar int vertex_indices\nend_header\n");
      },
      "mem.ply", "line 5", "no 'vertex' element"));
  EXPECT_TRUE(throws_error(
      [] {
        ply("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
            "property float y\nend_header\n");
      },
      "mem.ply", "line 3", "no property 'z'"));
  EXPECT_TRUE(throws_error(
      [] {
        ply("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
            "property float y\nproperty float z\nelement face 0\n"
            "property list uchar float vertex_indices\nend_header\n");
      },
      "mem.ply", "line 7", "integer type"));
  EXPECT_TRUE(throws_error(
      [] {
        ply("ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\n"
            "property float y\nproperty float z\nelement face 0\n"
            "property uchar flags\nend_header\n");
      },
      "mem.ply", "line 7", "no 'vertex_indices' list"));
}

TEST(PlyErrors, TruncatedBodiesAreLocated) {
  // Blank padding keeps the body as long as the smallest face needs, so the reader itself
  // meets the missing index at the end of the file (line 15).
  EXPECT_TRUE(throws_error([] { ply(ascii_ply("0 0 0\n1 0 0\n0 1 0\n3 0 1\n   \n")); }, "mem.ply",
                           "line 15", "truncated: property 'vertex_indices' of face 0 of 1"));
  // The header is 169 bytes, then 36 bytes of vertices: the face's count is at byte 205 and
  // its 4 indices would need 16 bytes from 206; 12 are there.
  std::string binary = binary_triangle_ply(4, 3);
  binary.resize(binary.size() - 4);
  EXPECT_TRUE(throws_error([&] { ply(binary); }, "mem.ply", "byte 206", "truncated: face 0 of 1"));
}

TEST(PlyErrors, DataAfterTheLastElementDisagreesWithTheCounts) {
  EXPECT_TRUE(throws_error([] { ply(ascii_ply("0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n")); },
                           "mem.ply", "line 14", "counts disagree"));
  EXPECT_TRUE(throws_error([] { ply(binary_triangle_ply(3, 2) + "junk"); }, "mem.ply", "byte 218",
                           "4 bytes after the last element"));
}

TEST(PlyErrors, IndicesOutOfRangeAreLocated) {
  EXPECT_TRUE(throws_error([] { ply(ascii_ply("0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n")); }, "mem.ply",
                           "line 13", "vertex index 3 out of range (3 vertices) in face 0"));
  EXPECT_TRUE(throws_error([] { ply(binary_triangle_ply(3, -1)); }, "mem.ply", "byte 214",
                           "vertex index -1 out of range"));
}

TEST(PlyErrors, FacesNeedThreeVertices) {
  // Padding keeps each body as long as the smallest valid face needs.
  EXPECT_TRUE(throws_error([] { ply(ascii_ply("0 0 0\n1 0 0\n0 1 0\n2 0 1\n\n\n")); }, "mem.ply",
                           "line 13", "face 0 has 2 vertices"));
  EXPECT_TRUE(throws_error([] { ply(binary_triangle_ply(0, 0) + std::string(12, '\0')); },
                           "mem.ply", "byte 205", "face 0 has 0 vertices"));
}

TEST(PlyErrors, NanCoordinatesAreLocated) {
  EXPECT_TRUE(throws_error([] { ply(ascii_ply("0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n")); }, "mem.ply",
                           "line 11", "NaN or infinite"));
  const float inf = std::numeric_limits<float>::infinity();
  // The second vertex's y is at 169 + 12 + 4.
  EXPECT_TRUE(throws_error([&] { ply(binary_triangle_ply(3, 2, inf)); }, "mem.ply", "byte 185",
                           "NaN or infinite"));
}

TEST(PlyErrors, NegativeListCountIsRefused) {
  std::string text =
      "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list char int vertex_indices\nend_header\n";
  Body b;
  b.put(std::int8_t{-1});
  for (int i = 0; i < 3; ++i) b.put(0);
  EXPECT_TRUE(
      throws_error([&] { ply(text + b.bytes); }, "mem.ply", "byte 168", "negative list count"));
}

TEST(PlyErrors, BillionsOfElementsAreRefusedBeforeReading) {
  EXPECT_TRUE(throws_error(
      [] {
        ply("ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\nproperty float x\n"
            "property float y\nproperty float z\nend_header\n0123456789");
      },
      "mem.ply", "line 3", "element 'vertex' claims 4000000000 records of at least 12 bytes"));
  EXPECT_TRUE(throws_error(
      [] {
        ply("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nelement face 18446744073709551615\n"
            "property list uchar int vertex_indices\nend_header\n0 0 0 1 0 0 0 1 0 3 0 1 2\n");
      },
      "mem.ply", "line 7", "element 'face' claims 18446744073709551615 records"));
  EXPECT_TRUE(throws_error(
      [] {
        ply("ply\nformat binary_big_endian 1.0\nelement vertex 0\nproperty float x\n"
            "property float y\nproperty float z\nelement edge 3000000000\nproperty int a\n"
            "end_header\n");
      },
      "mem.ply", "line 7", "element 'edge' claims 3000000000"));
}

TEST(PlyErrors, VertexCountBeyondThirtyTwoBitIndicesIsRefused) {
  EXPECT_TRUE(throws_error(
      [] {
        ply("ply\nformat ascii 1.0\nelement vertex 5000000000\nproperty float x\n"
            "property float y\nproperty float z\nend_header\n");
      },
      "mem.ply", "line 3", "32-bit indices"));
}

class PlyRoundTrip : public ::testing::TestWithParam<PlyEncoding> {};

TEST_P(PlyRoundTrip, ReproducesEveryDoubleExactly) {
  TriMesh mesh = make_torus(0.08, 0.025, 24, 12);
  std::mt19937_64 rng(3141592653);
  std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
  for (Vec3& p : mesh.vertices) p += Vec3(noise(rng), noise(rng), noise(rng));
  mesh.vertices[0] = Vec3(-0.0, 5e-324, std::numeric_limits<double>::max());
  mesh.vertices[1] = Vec3(1e-300, -1e300, 0.1);
  EXPECT_TRUE(test::same_mesh(ply(format_ply(mesh, GetParam())), mesh));
}

TEST_P(PlyRoundTrip, FileRoundTripReproducesTheMesh) {
  const TriMesh mesh = make_torus(2.0, 0.5, 16, 8);
  const auto path =
      test::temp_file(std::string("round_trip_") + ply_format_keyword(GetParam()) + ".ply");
  write_ply(mesh, path, GetParam());
  EXPECT_TRUE(test::same_mesh(read_ply(path), mesh));
  std::filesystem::remove(path);
}

INSTANTIATE_TEST_SUITE_P(AllEncodings, PlyRoundTrip,
                         ::testing::Values(PlyEncoding::ascii, PlyEncoding::binary_little_endian,
                                           PlyEncoding::binary_big_endian),
                         [](const auto& info) {
                           return std::string(ply_format_keyword(info.param));
                         });

TEST(PlyWrite, BinaryLayoutIsDoublesThenUcharUintLists) {
  TriMesh mesh;
  mesh.vertices = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0)};
  mesh.triangles = {Triangle{0, 1, 2}};
  const std::string bytes = format_ply(mesh, PlyEncoding::binary_big_endian);
  const std::string header =
      "ply\nformat binary_big_endian 1.0\ncomment written by graspdb\nelement vertex 3\n"
      "property double x\nproperty double y\nproperty double z\nelement face 1\n"
      "property list uchar uint vertex_indices\nend_header\n";
  ASSERT_EQ(bytes.substr(0, header.size()), header);
  // 3 vertices of 3 doubles, then one face: a uchar count and 3 uints.
  EXPECT_EQ(bytes.size(), header.size() + 3 * 24 + 1 + 12);
  EXPECT_EQ(detail::load_scalar<double>(bytes.data() + header.size() + 24, true), 1.0);
  EXPECT_EQ(detail::load_scalar<std::uint32_t>(bytes.data() + header.size() + 73 + 8, true), 2u);
}

}  // namespace
}  // namespace graspdb
