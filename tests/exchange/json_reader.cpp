// Specification of the CLI's strict JSON reader (examples/cli/json_reader.hpp), which reads
// results back for `graspdb export-grasps`: what JsonWriter writes reads back to the same
// values, doubles bit for bit; every escape decodes; anything that is not one JSON value is
// refused naming the input, the line and column and what was expected; depth and size are
// capped.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "cli/json.hpp"
#include "cli/json_reader.hpp"
#include "graspdb/core/random.hpp"
#include "support/error_message.hpp"

namespace graspdb {
namespace {

using cli::JsonValue;
using cli::parse_json;

TEST(JsonReader, ReadsWhatJsonWriterWritesBitForBit) {
  Rng rng(3);
  std::vector<double> numbers{0.0, -0.0, 0.1, 1.0 / 3.0, 1e-300, 2.2250738585072014e-308, 1.7976931348623157e308,
                              -2.5e-17, 123456789012345678.0};
  for (int i = 0; i < 500; ++i) numbers.push_back(rng.normal() * std::pow(10.0, rng.uniform(-30, 30)));
  cli::JsonWriter writer;
  writer.begin_object().field("numbers", numbers).field("name", "a \"b\"\n\tc\\").field("flag", true);
  writer.field("count", std::int64_t{-42}).key("empty").begin_array().end_array().end_object();
  const JsonValue root = parse_json(writer.str(), "out.json");
  ASSERT_EQ(root.kind, JsonValue::Kind::object);
  const JsonValue& read = *root.find("numbers");
  ASSERT_EQ(read.items.size(), numbers.size());
  for (std::size_t i = 0; i < numbers.size(); ++i) {
    EXPECT_EQ(read.items[i].number, numbers[i]) << i;
    EXPECT_EQ(std::signbit(read.items[i].number), std::signbit(numbers[i])) << i;
  }
  EXPECT_EQ(root.find("name")->text, "a \"b\"\n\tc\\");
  EXPECT_TRUE(root.find("flag")->boolean);
  EXPECT_EQ(root.find("count")->number, -42.0);
  EXPECT_TRUE(root.find("empty")->items.empty());
  EXPECT_EQ(root.find("absent"), nullptr);
}

TEST(JsonReader, DecodesEveryEscape) {
  const JsonValue v = parse_json(R"("\" \\ \/ \b \f \n \r \t \u00e9 \u20AC \ud83d\ude00")", "s.json");
  EXPECT_EQ(v.text, "\" \\ / \b \f \n \r \t \xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80");
}

TEST(JsonReader, KeepsMembersInOrderWithTheirPositions) {
  const JsonValue v = parse_json("{\n  \"b\": 1,\n  \"a\": [null, false]\n}", "o.json");
  ASSERT_EQ(v.members.size(), 2u);
  EXPECT_EQ(v.members[0].first, "b");
  EXPECT_EQ(v.members[1].first, "a");
  EXPECT_EQ(v.find("a")->line, 3u);
  EXPECT_EQ(v.find("a")->column, 8u);
  EXPECT_EQ(v.find("a")->items[0].kind, JsonValue::Kind::null);
}

std::string json_error(const std::string& text) {
  return test::error_message([&] { parse_json(text, "bad.json"); });
}

TEST(JsonReader, RefusesMalformedInputNamingLineColumnAndWhatWasExpected) {
  EXPECT_EQ(json_error(""), "bad.json: line 1 column 1: expected a value, found the end of the input");
  EXPECT_EQ(json_error("{\"a\": 1,}"), "bad.json: line 1 column 9: expected a string key");
  EXPECT_EQ(json_error("[1 2]"), "bad.json: line 1 column 4: expected ',' or ']' in an array");
  EXPECT_EQ(json_error("{\"a\" 1}"), "bad.json: line 1 column 6: expected ':' after the key \"a\"");
  EXPECT_EQ(json_error("{\n\"a\": 1,\n\"a\": 2}"), "bad.json: line 3 column 4: duplicate key \"a\"");
  EXPECT_EQ(json_error("[1]\n x"), "bad.json: line 2 column 2: expected the end of the input after the JSON value");
  EXPECT_EQ(json_error("[01]"), "bad.json: line 1 column 3: expected no leading zero in a number");
  EXPECT_EQ(json_error("[1.]"), "bad.json: line 1 column 4: expected a digit after the decimal point");
  EXPECT_EQ(json_error("[1e400]"), "bad.json: line 1 column 2: number 1e400 is out of the range of a double");
  EXPECT_EQ(json_error("[NaN]"),
            "bad.json: line 1 column 2: expected a value (object, array, string, number, true, false or null)");
  EXPECT_EQ(json_error("[\"a\nb\"]"),
            "bad.json: line 1 column 4: expected an escape (\\n, \\u00XX) for a control character in a string");
  EXPECT_EQ(json_error("\"\\x\""),
            "bad.json: line 1 column 3: expected an escape (\\\" \\\\ \\/ \\b \\f \\n \\r \\t \\u), got '\\x'");
  EXPECT_EQ(json_error("\"\\ud800\""), "bad.json: line 1 column 8: expected \\u and a low surrogate after a high surrogate");
  EXPECT_EQ(json_error("\"abc"), "bad.json: line 1 column 5: expected '\"' closing the string, found the end of the input");
  EXPECT_EQ(json_error("[tru]"),
            "bad.json: line 1 column 2: expected a value (object, array, string, number, true, false or null)");
  EXPECT_EQ(json_error("{} // comment"), "bad.json: line 1 column 4: expected the end of the input after the JSON value");
}

TEST(JsonReader, CapsDepthAndSize) {
  const std::string deep = std::string(65, '[') + std::string(65, ']');
  EXPECT_EQ(json_error(deep), "bad.json: line 1 column 65: nesting deeper than 64 levels");
  EXPECT_EQ(parse_json(std::string(64, '[') + std::string(64, ']'), "ok.json").kind, JsonValue::Kind::array);
  cli::JsonLimits small;
  small.max_bytes = 8;
  EXPECT_EQ(test::error_message([&] { parse_json("[1, 2, 3, 4]", "big.json", small); }),
            "big.json: is 12 bytes, more than the 8 a JSON input may have");
}

}  // namespace
}  // namespace graspdb
