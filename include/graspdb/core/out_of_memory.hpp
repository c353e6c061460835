#pragma once
/// \file
/// Memory failures as input errors: a `std::bad_alloc` says nothing of what needed the memory,
/// so the boundaries where an input is read or prepared (a file read whole, a mesh parsed, an
/// object's tree built) turn it into an `Error` that names the input and what was being done.

#include <new>
#include <string>
#include <string_view>
#include <utility>

#include "graspdb/core/error.hpp"

namespace graspdb {

/// `work()`, with a `std::bad_alloc` it throws rethrown as `Error(input, "", "out of memory
/// " + doing)`, e.g. doing = "reading 3000000000 bytes".
template <class Work>
decltype(auto) naming_out_of_memory(const std::string& input, std::string_view doing,
                                    Work&& work) {
  try {
    return std::forward<Work>(work)();
  } catch (const std::bad_alloc&) {
    throw Error(input, "", "out of memory " + std::string(doing));
  }
}

}  // namespace graspdb
