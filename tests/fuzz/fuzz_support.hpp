#pragma once
/// \file
/// What every mesh-reader fuzzer checks: any input either throws graspdb::Error or parses
/// into a mesh that passes `validate`; anything else (a crash, a sanitizer report, a foreign
/// exception, an invalid mesh, a failed round trip) stops the fuzzer.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <optional>
#include <span>

#include "graspdb/core/error.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb::fuzz {

/// The bytes libFuzzer hands over, as the parsers take them.
inline std::span<const char> as_bytes(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// The mesh `parse` returns, checked with `validate`, or nothing when it throws Error.
template <class Parse>
std::optional<TriMesh> parse_or_refuse(Parse&& parse) {
  try {
    TriMesh mesh = parse();
    validate(mesh, "fuzz input");
    return mesh;
  } catch (const Error&) {
    return std::nullopt;
  }
}

/// Aborts (so that libFuzzer keeps the input) unless `a` and `b` are the same mesh.
inline void require_same(const TriMesh& a, const TriMesh& b) {
  if (a.vertices != b.vertices || a.triangles != b.triangles) std::abort();
}

}  // namespace graspdb::fuzz
