#pragma once
/// \file
/// Helpers shared by the mesh reader and writer tests (tests/geometry/io_*.cpp).

#include <gtest/gtest.h>

#include <unistd.h>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::test {

/// The bytes of `text`, as the parse_* functions take them.
inline std::span<const char> bytes_of(std::string_view text) {
  return {text.data(), text.size()};
}

/// A file of tests/data/meshes.
inline std::filesystem::path mesh_file(const std::string& name) {
  return std::filesystem::path(GRASPDB_TEST_DATA_DIR) / "meshes" / name;
}

/// A file of examples/data.
inline std::filesystem::path example_file(const std::string& name) {
  return std::filesystem::path(GRASPDB_EXAMPLES_DATA_DIR) / name;
}

/// A path in the temporary directory unique to this process and `name`.
inline std::filesystem::path temp_file(const std::string& name) {
  return std::filesystem::temp_directory_path() /
         ("graspdb_io_" + std::to_string(::getpid()) + "_" + name);
}

/// Success when `action` throws a graspdb::Error whose input and location are exactly
/// `input` and `location` and whose reason contains `reason_part`.
template <class Action>
::testing::AssertionResult throws_error(Action&& action, const std::string& input,
                                        const std::string& location,
                                        const std::string& reason_part) {
  try {
    action();
  } catch (const Error& e) {
    if (e.input() == input && e.location() == location &&
        e.reason().find(reason_part) != std::string::npos) {
      return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure()
           << "threw \"" << e.what() << "\"; expected input '" << input << "', location '"
           << location << "', a reason containing '" << reason_part << "'";
  } catch (const std::exception& e) {
    return ::testing::AssertionFailure() << "threw a foreign exception: " << e.what();
  }
  return ::testing::AssertionFailure() << "threw nothing";
}

/// Success when `a` and `b` have the same vertices (bit for bit, so -0.0 differs from +0.0)
/// and the same triangles.
inline ::testing::AssertionResult same_mesh(const TriMesh& a, const TriMesh& b) {
  if (a.vertices.size() != b.vertices.size() || a.triangles.size() != b.triangles.size()) {
    return ::testing::AssertionFailure()
           << a.vertices.size() << " vertices / " << a.triangles.size() << " triangles vs "
           << b.vertices.size() << " / " << b.triangles.size();
  }
  for (std::size_t i = 0; i < a.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) {
      if (std::bit_cast<std::uint64_t>(a.vertices[i][k]) !=
          std::bit_cast<std::uint64_t>(b.vertices[i][k])) {
        return ::testing::AssertionFailure()
               << "vertex " << i << " differs: (" << a.vertices[i].transpose() << ") vs ("
               << b.vertices[i].transpose() << ")";
      }
    }
  }
  for (std::size_t t = 0; t < a.triangles.size(); ++t) {
    if (a.triangles[t] != b.triangles[t]) {
      return ::testing::AssertionFailure() << "triangle " << t << " differs";
    }
  }
  return ::testing::AssertionSuccess();
}

}  // namespace graspdb::test
