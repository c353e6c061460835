// Specification of a model's label and its text: finest class first in memory, root first
// joined by '/' as text, the two round-trip, and text that cannot name classes is refused.

#include "graspdb/dataset/label.hpp"

#include <gtest/gtest.h>

#include <string>

namespace graspdb {
namespace {

TEST(Label, TextIsThePathFromTheRoot) {
  EXPECT_EQ(format_label({"mug", "household"}), "household/mug");
  EXPECT_EQ(format_label({"dog", "quadruped", "animal"}), "animal/quadruped/dog");
  EXPECT_EQ(format_label({"aircraft"}), "aircraft");
  EXPECT_EQ(format_label({}), "");
}

TEST(Label, ParsedTextListsTheFinestClassFirstAndRoundTrips) {
  EXPECT_EQ(parse_label("household/mug", "test"), (Label{"mug", "household"}));
  EXPECT_EQ(parse_label("aircraft", "test"), Label{"aircraft"});
  for (const Label& label : {Label{"mug", "household"}, Label{"x"}, Label{"c", "b", "a"}}) {
    EXPECT_EQ(parse_label(format_label(label), "test"), label);
  }
}

TEST(Label, TextWithEmptyBlankOrRootClassesIsRefusedNamingTheInput) {
  for (const char* bad : {"", "/", "household/", "/mug", "household//mug", "house hold/mug",
                          "household/0", "tab\tbed"}) {
    try {
      parse_label(bad, "labels.tsv");
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const Error& e) {
      EXPECT_EQ(e.input(), "labels.tsv");
      EXPECT_EQ(e.location(), bad);
    }
  }
}

TEST(Label, ClassNamesAreWordsWithoutSlashesOtherThanZero) {
  EXPECT_TRUE(valid_class_name("mug"));
  EXPECT_TRUE(valid_class_name("t_handle"));
  EXPECT_FALSE(valid_class_name(""));
  EXPECT_FALSE(valid_class_name("0"));
  EXPECT_FALSE(valid_class_name("a/b"));
  EXPECT_FALSE(valid_class_name("my mug"));
}

}  // namespace
}  // namespace graspdb
