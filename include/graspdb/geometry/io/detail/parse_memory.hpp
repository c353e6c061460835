#pragma once
/// \file
/// What the mesh readers say when a parse runs out of memory (`naming_out_of_memory`).

#include <span>
#include <string>

#include "graspdb/core/out_of_memory.hpp"

namespace graspdb::detail {

/// "parsing N bytes", for a parse of `bytes`.
inline std::string parsing_bytes(std::span<const char> bytes) {
  return "parsing " + std::to_string(bytes.size()) + " bytes";
}

}  // namespace graspdb::detail
