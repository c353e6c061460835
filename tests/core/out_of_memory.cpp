#include "graspdb/core/out_of_memory.hpp"

#include <gtest/gtest.h>

#include <new>
#include <stdexcept>
#include <string>

namespace graspdb {
namespace {

TEST(NamingOutOfMemory, ReturnsWhatTheWorkReturns) {
  EXPECT_EQ(naming_out_of_memory("in.off", "parsing", [] { return 42; }), 42);
}

TEST(NamingOutOfMemory, TurnsBadAllocIntoAnErrorNamingTheInputAndTheTask) {
  try {
    naming_out_of_memory("scans/cow.ply", "parsing 12 bytes", []() -> int { throw std::bad_alloc(); });
    ADD_FAILURE() << "no Error thrown";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), "scans/cow.ply");
    EXPECT_EQ(e.location(), "");
    EXPECT_EQ(e.reason(), "out of memory parsing 12 bytes");
  }
}

TEST(NamingOutOfMemory, LetsOtherExceptionsThrough) {
  EXPECT_THROW(naming_out_of_memory("a", "b", []() -> int { throw std::logic_error("x"); }),
               std::logic_error);
  EXPECT_THROW(naming_out_of_memory("a", "b", []() -> int { throw Error("c", "", "d"); }), Error);
}

}  // namespace
}  // namespace graspdb
