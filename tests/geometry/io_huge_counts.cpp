// Headers that claim billions of elements are refused before anything large is allocated, and
// a read, parse or preparation that runs out of memory names its input. This executable
// replaces the global operator new to record the largest single request made while a parser
// runs, and to refuse large requests as a machine without the memory would.

#include <gtest/gtest.h>

#include <cstdlib>
#include <limits>
#include <new>
#include <string>

#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "io_support.hpp"

namespace {
std::size_t largest_request = 0;
// Requests of more bytes than this throw std::bad_alloc.
std::size_t refused_above = std::numeric_limits<std::size_t>::max();
}  // namespace

void* operator new(std::size_t size) {
  if (size > largest_request) largest_request = size;
  if (size > refused_above) throw std::bad_alloc();
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// GCC cannot see that the replaced operator new above allocates with malloc.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

namespace graspdb {
namespace {

using test::bytes_of;

// The largest allocation `parse` made before it threw Error; fails if it did not throw.
template <class Parse>
std::size_t largest_allocation_before_error(Parse&& parse) {
  largest_request = 0;
  try {
    parse();
    ADD_FAILURE() << "parsed without error";
  } catch (const Error&) {
  }
  return largest_request;
}

// Error messages and the parsers' small tables stay far below this.
constexpr std::size_t small = 64 * 1024;

TEST(HugeCounts, TrackerSeesTheVertexBufferOfARealParse) {
  // The control: 100,000 vertices reserve 100,000 * 24 bytes in one request.
  TriMesh mesh;
  mesh.vertices.assign(100000, Vec3(1, 2, 3));
  const std::string bytes = format_ply(mesh);
  largest_request = 0;
  EXPECT_EQ(parse_ply(bytes_of(bytes), "big.ply").vertices.size(), 100000u);
  EXPECT_GE(largest_request, 100000 * sizeof(Vec3));
}

TEST(HugeCounts, OffHeaderWithBillionsOfVerticesAndFaces) {
  const std::string text = "OFF\n4000000000 4000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_LT(largest_allocation_before_error([&] { parse_off(bytes_of(text), "huge.off"); }), small);
  const std::string faces = "OFF\n3 4000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  EXPECT_LT(largest_allocation_before_error([&] { parse_off(bytes_of(faces), "huge.off"); }),
            small);
}

TEST(HugeCounts, PlyHeaderWithBillionsOfVerticesInEachEncoding) {
  for (const char* format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    const std::string text = std::string("ply\nformat ") + format +
                             " 1.0\nelement vertex 4294967295\nproperty float x\n"
                             "property float y\nproperty float z\nend_header\n0 0 0 1 0 0\n";
    EXPECT_LT(largest_allocation_before_error([&] { parse_ply(bytes_of(text), "huge.ply"); }),
              small)
        << format;
  }
}

TEST(HugeCounts, PlyHeaderWithBillionsOfFacesOrSkippedElements) {
  const std::string faces =
      "ply\nformat binary_little_endian 1.0\nelement vertex 0\nproperty float x\n"
      "property float y\nproperty float z\nelement face 4294967295\n"
      "property list uchar int vertex_indices\nend_header\n0123456789abcdef";
  EXPECT_LT(largest_allocation_before_error([&] { parse_ply(bytes_of(faces), "huge.ply"); }),
            small);
  const std::string edges =
      "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
      "property float z\nelement edge 18446744073709551615\nproperty int a\nend_header\n1 2 3\n";
  EXPECT_LT(largest_allocation_before_error([&] { parse_ply(bytes_of(edges), "huge.ply"); }),
            small);
}

TEST(HugeCounts, BinaryStlWithBillionsOfTriangles) {
  std::string bytes(84, '\0');
  bytes[80] = bytes[81] = bytes[82] = bytes[83] = '\xff';
  bytes += std::string(50, '\0');
  EXPECT_LT(largest_allocation_before_error([&] { parse_stl(bytes_of(bytes), "huge.stl"); }),
            small);
}

TEST(HugeCounts, AssimpOutOfMemoryOffThroughLoadMesh) {
  const auto path = test::mesh_file("assimp_out_of_memory.off");
  EXPECT_LT(largest_allocation_before_error([&] { load_mesh(path); }), small);
}

// While alive, every allocation above `bytes` fails as on a machine without the memory.
class MemoryShortage {
 public:
  explicit MemoryShortage(std::size_t bytes) { refused_above = bytes; }
  ~MemoryShortage() { refused_above = std::numeric_limits<std::size_t>::max(); }
  MemoryShortage(const MemoryShortage&) = delete;
  MemoryShortage& operator=(const MemoryShortage&) = delete;
};

// A mesh whose parse and preparation need single buffers of about 1 MB (40,962 vertices of 24
// bytes, 81,920 triangles of 12): far above the shortage below.
TriMesh mesh_needing_megabytes() { return make_icosphere(1.0, 6); }
constexpr std::size_t shortage_bytes = 256 * 1024;

std::string ascii_stl_of(const TriMesh& mesh) {
  std::string out = "solid ball\n";
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    out += "facet normal 0 0 0\nouter loop\n";
    for (const Vec3& v : mesh.corners(t)) {
      out += "vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
             std::to_string(v.z()) + "\n";
    }
    out += "endloop\nendfacet\n";
  }
  return out + "endsolid ball\n";
}

TEST(OutOfMemory, EveryReaderNamesTheInputItRanOutOfMemoryOn) {
  const TriMesh mesh = mesh_needing_megabytes();
  const std::string off = format_off(mesh), obj = format_obj(mesh);
  const std::string stl = format_stl(mesh), ply = format_ply(mesh, PlyEncoding::ascii);
  const std::string stl_ascii = ascii_stl_of(mesh);
  const auto parsing = [](const std::string& bytes) {
    return "out of memory parsing " + std::to_string(bytes.size()) + " bytes";
  };
  const MemoryShortage shortage(shortage_bytes);
  EXPECT_TRUE(test::throws_error([&] { parse_off(bytes_of(off), "a.off"); }, "a.off", "", parsing(off)));
  EXPECT_TRUE(test::throws_error([&] { parse_obj(bytes_of(obj), "a.obj"); }, "a.obj", "", parsing(obj)));
  EXPECT_TRUE(test::throws_error([&] { parse_stl(bytes_of(stl), "a.stl"); }, "a.stl", "", parsing(stl)));
  EXPECT_TRUE(test::throws_error([&] { parse_stl(bytes_of(stl_ascii), "t.stl"); }, "t.stl", "",
                                 parsing(stl_ascii)));
  EXPECT_TRUE(test::throws_error([&] { parse_ply(bytes_of(ply), "a.ply"); }, "a.ply", "", parsing(ply)));
  EXPECT_TRUE(test::throws_error([&] { parse_mesh(bytes_of(off), "b.off"); }, "b.off", "", parsing(off)));
}

TEST(OutOfMemory, AFileTooLargeForMemoryIsRefusedByPath) {
  const auto path = test::temp_file("out_of_memory.stl");
  const std::string stl = format_stl(mesh_needing_megabytes());
  write_file_bytes(path, stl);
  {
    const MemoryShortage shortage(shortage_bytes);
    EXPECT_TRUE(test::throws_error([&] { load_mesh(path); }, path.string(), "",
                                   "out of memory reading " + std::to_string(stl.size()) + " bytes"));
  }
  std::filesystem::remove(path);
}

TEST(OutOfMemory, PreparingAnObjectNamesIt) {
  TriMesh mesh = mesh_needing_megabytes();
  const std::string doing =
      "out of memory preparing " + std::to_string(mesh.triangles.size()) + " triangles";
  const MemoryShortage shortage(shortage_bytes);
  EXPECT_TRUE(test::throws_error([&] { Object(std::move(mesh), "ball.off"); }, "ball.off", "", doing));
}

}  // namespace
}  // namespace graspdb
