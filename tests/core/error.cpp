#include "graspdb/core/error.hpp"

#include <gtest/gtest.h>

namespace graspdb {
namespace {

TEST(Error, MessageNamesInputLocationAndReason) {
  const Error e("meshes/cow.off", "line 12", "vertex index 99 out of range");
  EXPECT_STREQ(e.what(), "meshes/cow.off: line 12: vertex index 99 out of range");
  EXPECT_EQ(e.input(), "meshes/cow.off");
  EXPECT_EQ(e.location(), "line 12");
  EXPECT_EQ(e.reason(), "vertex index 99 out of range");
}

TEST(Error, MessageOmitsEmptyLocation) {
  const Error e("--hand", "", "unknown hand 'shadow'");
  EXPECT_STREQ(e.what(), "--hand: unknown hand 'shadow'");
}

TEST(Error, IsCaughtAsRuntimeError) {
  EXPECT_THROW(throw Error("a", "b", "c"), std::runtime_error);
}

}  // namespace
}  // namespace graspdb
