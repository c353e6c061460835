// Specification of the Princeton Shape Benchmark's .cla class files: the PSB's own example
// parses to its hierarchy and its models' labels, write-read round trips are exact, any
// whitespace separates tokens, and every malformed file is refused with its name, the line and
// the reason.

#include "graspdb/dataset/cla.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "support/temp_dir.hpp"

namespace graspdb {
namespace {

// The example of the PSB's classification_format.html.
constexpr const char* psb_example =
    "PSB 1\n5 17\n\naircraft 0 4\n1119\n1121\n1123\n1125\n\nanimal 0 0\n\n"
    "quadruped animal 0\n\ndog quadruped 7\n86\n87\n88\n89\n90\n91\n92\n\n"
    "horse quadruped 6\n103\n104\n105\n106\n107\n108\n";

Error parse_error(const std::string& text) {
  try {
    parse_cla(text, "bad.cla");
  } catch (const Error& e) {
    return e;
  }
  ADD_FAILURE() << "accepted:\n" << text;
  return Error("", "", "");
}

TEST(Cla, ParsesThePsbExampleIntoItsHierarchy) {
  const ClaFile c = parse_cla(psb_example, "example.cla");
  EXPECT_EQ(c.version, 1);
  ASSERT_EQ(c.classes.size(), 5u);
  EXPECT_EQ(c.model_count(), 17u);
  EXPECT_EQ(c.classes[0].name, "aircraft");
  EXPECT_EQ(c.classes[0].parent, "0");
  EXPECT_EQ(c.classes[0].models, (std::vector<std::string>{"1119", "1121", "1123", "1125"}));
  EXPECT_EQ(c.classes[3].name, "dog");
  EXPECT_EQ(c.classes[3].parent, "quadruped");
  EXPECT_EQ(c.classes[3].models.size(), 7u);
  EXPECT_EQ(class_label(c, "dog"), (Label{"dog", "quadruped", "animal"}));
  EXPECT_EQ(class_label(c, "aircraft"), Label{"aircraft"});
  const auto labels = model_labels(c);
  EXPECT_EQ(labels.size(), 17u);
  EXPECT_EQ(labels.at("105"), (Label{"horse", "quadruped", "animal"}));
  EXPECT_THROW(class_label(c, "cat"), Error);
}

TEST(Cla, FormatIsThePsbLayoutAndRoundTripsExactly) {
  const ClaFile c = parse_cla(psb_example, "example.cla");
  const std::string text = format_cla(c);
  EXPECT_EQ(text, std::string(psb_example) + "\n");  // each class followed by a blank line
  EXPECT_EQ(parse_cla(text, "again.cla"), c);
  EXPECT_EQ(format_cla(parse_cla(text, "again.cla")), text);
}

TEST(Cla, AnyWhitespaceSeparatesTokens) {
  const ClaFile c = parse_cla(psb_example, "example.cla");
  const std::string packed =
      "PSB 1 5 17 aircraft 0 4 1119 1121 1123 1125 animal 0 0\tquadruped animal 0\r\n"
      "dog quadruped 7 86 87 88 89 90 91 92   horse quadruped 6\r\n103\r\n104 105 106 107 108";
  EXPECT_EQ(parse_cla(packed, "packed.cla"), c);
}

TEST(Cla, LabelsWrittenThenReadGiveTheSameFileAndLabels) {
  const std::vector<std::pair<std::string, Label>> models{
      {"0", {"mug", "household"}}, {"1", {"hammer", "tool"}}, {"2", {"mug", "household"}},
      {"3", {"bowl", "household"}}, {"bunny", {"quadruped", "animal"}}};
  const ClaFile c = cla_from_labels(models);
  const test::TempDir dir("cla");
  const auto path = dir / "round_trip.cla";
  write_cla(c, path);
  const ClaFile back = read_cla(path);
  EXPECT_EQ(back, c);
  ASSERT_EQ(c.classes.size(), 7u);  // household, mug, tool, hammer, bowl, animal, quadruped
  EXPECT_EQ(c.find("mug")->models, (std::vector<std::string>{"0", "2"}));
  EXPECT_EQ(c.find("bowl")->parent, "household");
  const auto labels = model_labels(back);
  for (const auto& [model, label] : models) EXPECT_EQ(labels.at(model), label) << model;
}

TEST(Cla, LabelsThatNoClaFileCanHoldAreRefused) {
  using Entries = std::vector<std::pair<std::string, Label>>;
  // PSB class names are unique in a file, so "mug" cannot sit under two parents.
  EXPECT_THROW(cla_from_labels(Entries{{"1", {"mug", "household"}}, {"2", {"mug", "toy"}}}), Error);
  EXPECT_THROW(cla_from_labels(Entries{{"1", {"mug", "household"}}, {"1", {"bowl", "household"}}}),
               Error);
  EXPECT_THROW(cla_from_labels(Entries{{"1", {"mug", "", "household"}}}), Error);
  EXPECT_THROW(cla_from_labels(Entries{{"1", {}}}), Error);
  EXPECT_THROW(cla_from_labels(Entries{{"1", {"mug", "has space"}}}), Error);
  EXPECT_THROW(cla_from_labels(Entries{{"1", {"mug", "0"}}}), Error);
  EXPECT_THROW(cla_from_labels(Entries{{"1", {"a/b"}}}), Error);
  EXPECT_THROW(cla_from_labels(Entries{{"with space", {"mug", "household"}}}), Error);
}

TEST(Cla, AClassNameWithASlashHasNoLabel) {
  // The format allows it; a label's text could not tell it from two classes.
  const ClaFile c = parse_cla("PSB 1\n1 1\n\na/b 0 1\n7\n", "slash.cla");
  EXPECT_THROW(class_label(c, "a/b"), Error);
  EXPECT_THROW(model_labels(c), Error);
}

TEST(Cla, MalformedFilesNameTheFileTheLineAndTheReason) {
  struct Case {
    std::string text;
    std::string location;
    std::string reason;
  };
  const std::vector<Case> cases{
      {"", "line 1", "unexpected end of file: expected the header 'PSB 1'"},
      {"PBS 1\n0 0\n", "line 1", "expected the header 'PSB 1', got 'PBS'"},
      {"PSB 2\n0 0\n", "line 1", "unsupported .cla version 2"},
      {"PSB 1\nfive 0\n", "line 2", "expected the number of classes (a non-negative integer), got 'five'"},
      {"PSB 1\n1 -1\n\nmug 0 0\n", "line 2", "expected the number of models (a non-negative integer), got '-1'"},
      {"PSB 1\n1 1\n\nmug household 1\n7\n", "line 4", "parent 'household' of class 'mug' is not defined before it"},
      {"PSB 1\n2 0\n\nmug 0 0\n\nmug 0 0\n", "line 6", "class 'mug' is defined twice"},
      {"PSB 1\n2 2\n\nmug 0 1\n7\n\nbowl 0 1\n7\n", "line 8", "model '7' is already in class 'mug'"},
      {"PSB 1\n1 3\n\nmug 0 3\n1\n2\n", "line 4", "class 'mug' announces 3 models, the file is too short"},
      {"PSB 1\n1 9\n\nmug 0 1\n1\n", "line 2", "9 models announced, the file is too short for them"},
      {"PSB 1\n1 2\n\nmug 0 1\n1\n2\n", "line 6", "unexpected '2' after the last of the 1 classes"},
      {"PSB 1\n1 2\n\nmug 0 1\n1\n", "line 2", "the header announces 2 models, the classes list 1"},
      {"PSB 1\n2 1\n\nmug 0 1\n1\n", "line 2", "2 classes announced, the file is too short for them"},
      {"PSB 1\n1 1\n\nmug 0 x\n1\n", "line 4", "expected the class's number of models (a non-negative integer), got 'x'"},
      {"PSB 1\n1 0\n\n0 0 0\n", "line 4", "a class cannot be named 0"},
      {"PSB 1\n99999999999999999999 0\n", "line 2", "expected the number of classes"},
      {"PSB 1\n1 0\n\nmug 0 1000000000000\n", "line 4", "announces 1000000000000 models, the file is too short"},
  };
  for (const Case& c : cases) {
    const Error e = parse_error(c.text);
    EXPECT_EQ(e.input(), "bad.cla");
    EXPECT_EQ(e.location(), c.location) << c.text;
    EXPECT_NE(e.reason().find(c.reason), std::string::npos) << e.what();
  }
}

TEST(Cla, ReadingAMissingFileNamesIt) {
  try {
    read_cla("/nonexistent/graspdb/classes.cla");
    ADD_FAILURE();
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), "/nonexistent/graspdb/classes.cla");
  }
}

TEST(Cla, FormatRefusesWhatTheFormatCannotHold) {
  ClaFile c;
  c.classes.push_back({"mug", "household", {"1"}});
  EXPECT_THROW(format_cla(c), Error);  // parent not defined
  c.classes = {{"my mug", "0", {"1"}}};
  EXPECT_THROW(format_cla(c), Error);  // whitespace in a name
  c.classes = {{"mug", "0", {""}}};
  EXPECT_THROW(format_cla(c), Error);  // empty id
  c.classes = {{"mug", "0", {"1", "1"}}};
  EXPECT_THROW(format_cla(c), Error);  // model twice
  c.version = 2;
  c.classes.clear();
  EXPECT_THROW(format_cla(c), Error);
}

TEST(Cla, BundledRealMeshesAreLabelledAndEveryLabelledFileExists) {
  const std::filesystem::path data = GRASPDB_EXAMPLES_DATA_DIR;
  const ClaFile c = read_cla(data / "real.cla");
  const auto labels = model_labels(c);
  EXPECT_EQ(labels.size(), 14u);  // every bundled mesh but sphere.stl, sphere.off in STL form
  for (const auto& [model, label] : labels) {
    EXPECT_TRUE(std::filesystem::exists(data / (model + ".off"))) << model;
  }
  EXPECT_EQ(labels.at("bunny"), (Label{"quadruped", "animal"}));
  EXPECT_EQ(labels.at("pinion_small"), Label{"mechanical_part"});
  EXPECT_EQ(labels.at("cube"), (Label{"box", "primitive"}));
  EXPECT_EQ(format_cla(c), [&] {
    std::ifstream in(data / "real.cla", std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }());
}

}  // namespace
}  // namespace graspdb
