#pragma once
/// \file
/// Welds the corner points of a triangle soup (STL) into shared vertices: two corners become
/// one vertex exactly when their coordinates compare equal (so -0.0 and +0.0 weld). An
/// open-addressing hash table over vertex indices; no allocation except when it grows.

#include <bit>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/types.hpp"

namespace graspdb::detail {

class VertexWelder {
 public:
  /// Appends the welded vertices to `vertices` (empty at the start); `expected_vertices`
  /// sizes the table up front, `input` names the file in errors.
  VertexWelder(std::vector<Vec3>& vertices, std::size_t expected_vertices, const std::string& input)
      : vertices_(vertices), input_(input) {
    std::size_t capacity = 64;
    while (capacity < 2 * expected_vertices && capacity < (std::size_t{1} << 31)) capacity *= 2;
    slots_.assign(capacity, 0);
  }

  /// The index of the vertex equal to `p`, added if there is none yet.
  std::uint32_t index_of(const Vec3& p) {
    std::size_t slot = hash(p) & (slots_.size() - 1);
    for (std::uint32_t entry; (entry = slots_[slot]) != 0;
         slot = (slot + 1) & (slots_.size() - 1)) {
      if (vertices_[entry - 1] == p) return entry - 1;
    }
    if (vertices_.size() >= max_vertices) {
      throw Error(input_, "", "more than " + std::to_string(max_vertices) + " distinct vertices");
    }
    vertices_.push_back(p);
    const auto index = static_cast<std::uint32_t>(vertices_.size() - 1);
    slots_[slot] = index + 1;
    if (2 * vertices_.size() > slots_.size()) grow();
    return index;
  }

 private:
  static constexpr std::size_t max_vertices = std::numeric_limits<std::uint32_t>::max() - 1;

  // +0.0 turns -0.0 into +0.0, so that equal coordinates hash equally.
  static std::uint64_t bits(double x) noexcept { return std::bit_cast<std::uint64_t>(x + 0.0); }

  static std::uint64_t mix(std::uint64_t h) noexcept {
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ULL;
    h ^= h >> 33;
    return h;
  }

  static std::size_t hash(const Vec3& p) noexcept {
    return static_cast<std::size_t>(mix(bits(p.x()) * 0x9e3779b97f4a7c15ULL ^
                                        bits(p.y()) * 0xc2b2ae3d27d4eb4fULL ^
                                        bits(p.z()) * 0x165667b19e3779f9ULL));
  }

  void grow() {
    slots_.assign(2 * slots_.size(), 0);
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
      std::size_t slot = hash(vertices_[i]) & mask;
      while (slots_[slot] != 0) slot = (slot + 1) & mask;
      slots_[slot] = static_cast<std::uint32_t>(i + 1);
    }
  }

  std::vector<Vec3>& vertices_;
  const std::string& input_;
  std::vector<std::uint32_t> slots_;
};

}  // namespace graspdb::detail
