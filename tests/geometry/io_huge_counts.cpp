// Headers that claim billions of elements are refused before anything large is allocated.
// This executable replaces the global operator new to record the largest single request
// made while a parser runs.

#include <gtest/gtest.h>

#include <cstdlib>
#include <new>
#include <string>

#include "graspdb/geometry/io/load_mesh.hpp"
#include "io_support.hpp"

namespace {
std::size_t largest_request = 0;
}  // namespace

void* operator new(std::size_t size) {
  if (size > largest_request) largest_request = size;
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

}  // namespace
}  // namespace graspdb
