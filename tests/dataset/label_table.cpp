// Specification of label tables: one `name<TAB>label` line per model, read and written
// exactly (sorted by name), CRLF and empty lines tolerated, and every malformed line refused
// with the file's name, the line and the reason.

#include "graspdb/dataset/label_table.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "support/temp_dir.hpp"

namespace graspdb {
namespace {

TEST(LabelTable, ParsesOneModelALine) {
  const LabelTable table = parse_label_table("m8\thousehold/mug\nbunny\tanimal/quadruped\n", "t.tsv");
  ASSERT_EQ(table.size(), 2u);
  EXPECT_EQ(table.at("m8"), (Label{"mug", "household"}));
  EXPECT_EQ(table.at("bunny"), (Label{"quadruped", "animal"}));
}

TEST(LabelTable, FormatIsSortedByNameAndRoundTripsThroughAFile) {
  const LabelTable table{{"m8", {"mug", "household"}}, {"bunny", {"quadruped", "animal"}},
                         {"gear", {"mechanical_part"}}};
  EXPECT_EQ(format_label_table(table),
            "bunny\tanimal/quadruped\ngear\tmechanical_part\nm8\thousehold/mug\n");
  const test::TempDir dir("label_table");
  write_label_table(table, dir / "labels.tsv");
  EXPECT_EQ(read_label_table(dir / "labels.tsv"), table);
}

TEST(LabelTable, CrlfEmptyLinesAndAMissingLastNewlineAreAccepted) {
  const LabelTable table = parse_label_table("\r\nm1\tprimitive/box\r\n\nm2\tprimitive/sphere", "t.tsv");
  EXPECT_EQ(table, (LabelTable{{"m1", {"box", "primitive"}}, {"m2", {"sphere", "primitive"}}}));
  EXPECT_TRUE(parse_label_table("", "empty.tsv").empty());
}

TEST(LabelTable, MalformedLinesNameTheFileTheLineAndTheReason) {
  struct Case {
    std::string text;
    std::string location;
    std::string reason;
  };
  const std::vector<Case> cases{
      {"m1 household/mug\n", "line 1", "one tab"},
      {"m1\thousehold\tmug\n", "line 1", "one tab"},
      {"m1\thousehold/mug\n\n\tprimitive/box\n", "line 3", "model name '' is empty"},
      {"m 1\thousehold/mug\n", "line 1", "has whitespace"},
      {"m1\thousehold//mug\n", "line 1", "label 'household//mug'"},
      {"m1\t\n", "line 1", "label ''"},
      {"m1\thousehold/mug\nm1\thousehold/bowl\n", "line 2", "model 'm1' is labelled twice"},
  };
  for (const Case& c : cases) {
    try {
      parse_label_table(c.text, "bad.tsv");
      ADD_FAILURE() << "accepted:\n" << c.text;
    } catch (const Error& e) {
      EXPECT_EQ(e.input(), "bad.tsv");
      EXPECT_EQ(e.location(), c.location) << c.text;
      EXPECT_NE(e.reason().find(c.reason), std::string::npos) << e.what();
    }
  }
}

TEST(LabelTable, FormatRefusesWhatTheFormatCannotHold) {
  EXPECT_THROW(format_label_table({{"my model", {"box"}}}), Error);
  EXPECT_THROW(format_label_table({{"m1", {}}}), Error);
  EXPECT_THROW(format_label_table({{"m1", {"a/b"}}}), Error);
  EXPECT_THROW(format_label_table({{"m1", {"box", ""}}}), Error);
}

TEST(LabelTable, ReadingAMissingFileNamesIt) {
  try {
    read_label_table("/nonexistent/graspdb/labels.tsv");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), "/nonexistent/graspdb/labels.tsv");
  }
}

}  // namespace
}  // namespace graspdb
