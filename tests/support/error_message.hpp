#pragma once
// The message of the graspdb::Error a call throws, for tests that check what an error names.

#include <gtest/gtest.h>

#include <string>

#include "graspdb/core/error.hpp"

namespace graspdb::test {

/// Calls `f`; returns the `Error`'s message, or records a failure and returns "" when `f`
/// throws none.
std::string error_message(const auto& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no Error thrown";
  return {};
}

}  // namespace graspdb::test
