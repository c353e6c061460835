// Specification of the MoveIt writers (exchange/moveit_yaml.hpp, moveit_json.hpp): read back,
// by a YAML reader for exactly the message's shape and by the CLI's JSON reader, every field
// of every message is the one written, numbers bit for bit; the YAML is one document per grasp.

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "cli/json_reader.hpp"
#include "exchange/moveit_fields.hpp"
#include "exchange/real_grasp.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/exchange/moveit_grasp.hpp"
#include "graspdb/exchange/moveit_json.hpp"
#include "graspdb/exchange/moveit_yaml.hpp"

namespace graspdb {
namespace {

/// A double-quoted YAML scalar's text (the writer's escapes: \" \\ \n \t \u00XX).
std::string yaml_unquote(std::string_view s) {
  if (s.size() < 2 || s.front() != '"' || s.back() != '"') return std::string(s);
  std::string out;
  for (std::size_t i = 1; i + 1 < s.size(); ++i) {
    if (s[i] != '\\') {
      out += s[i];
      continue;
    }
    const char e = s[++i];
    if (e == 'n') {
      out += '\n';
    } else if (e == 't') {
      out += '\t';
    } else if (e == 'u') {
      out += static_cast<char>(std::stoi(std::string(s.substr(i + 1, 4)), nullptr, 16));
      i += 4;
    } else {
      out += e;
    }
  }
  return out;
}

/// The items of a flow sequence `[a, b, "c"]` (items hold no ", ").
std::vector<std::string> yaml_flow_items(std::string_view s) {
  std::vector<std::string> items;
  s = s.substr(1, s.size() - 2);
  while (!s.empty()) {
    const auto comma = s.find(", ");
    items.push_back(yaml_unquote(s.substr(0, comma)));
    if (comma == std::string_view::npos) break;
    s.remove_prefix(comma + 2);
  }
  return items;
}

/// The documents of a YAML stream in the writer's block style (mappings by two-space indent,
/// `-` items opening a mapping, scalars and flow sequences as values), flattened.
std::vector<test::MessageFields> read_yaml_documents(const std::string& text) {
  std::vector<test::MessageFields> documents(1);
  struct Open {
    std::size_t indent;
    std::string path;
  };
  std::vector<Open> open;
  std::map<std::string, int> items;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    const std::string_view line(text.data() + start, end - start);
    start = end + 1;
    if (line == "---") {
      documents.emplace_back();
      open.clear();
      items.clear();
      continue;
    }
    const std::size_t indent = line.find_first_not_of(' ');
    const std::string_view content = line.substr(indent);
    while (!open.empty() && open.back().indent >= indent) open.pop_back();
    const std::string parent = open.empty() ? "" : open.back().path + ".";
    if (content == "-") {
      const std::string key = open.empty() ? "" : open.back().path;
      open.push_back({indent, parent + std::to_string(items[key]++)});
      continue;
    }
    const auto colon = content.find(':');
    const std::string key(content.substr(0, colon));
    const std::string_view value = content.substr(colon + 1);
    if (value.empty()) {
      open.push_back({indent, parent + key});
    } else if (value.substr(1).starts_with('[')) {
      const auto list = yaml_flow_items(value.substr(1));
      for (std::size_t i = 0; i < list.size(); ++i) documents.back()[parent + key + "." + std::to_string(i)] = list[i];
    } else {
      documents.back()[parent + key] = yaml_unquote(value.substr(1));
    }
  }
  if (documents.back().empty()) documents.pop_back();
  return documents;
}

/// A parsed JSON value flattened the same way: numbers in their shortest exact text.
void flatten_json(const cli::JsonValue& v, const std::string& path, test::MessageFields& out) {
  using Kind = cli::JsonValue::Kind;
  const std::string at = path.empty() ? "" : path + ".";
  if (v.kind == Kind::object) {
    for (const auto& [key, member] : v.members) flatten_json(member, at + key, out);
  } else if (v.kind == Kind::array) {
    for (std::size_t i = 0; i < v.items.size(); ++i) flatten_json(v.items[i], at + std::to_string(i), out);
  } else if (v.kind == Kind::number) {
    char text[32];
    out[path] = std::string(text, std::to_chars(text, text + sizeof text, v.number).ptr);
  } else if (v.kind == Kind::string) {
    out[path] = v.text;
  } else {
    out[path] = v.kind == Kind::null ? "null" : (v.boolean ? "true" : "false");
  }
}

/// Messages with awkward numbers: the real grasp, and grasps at seeded random poses and
/// postures whose values need all 17 digits.
std::vector<MoveItGrasp> sample_messages() {
  const Hand<test::ExchangeHand>& hand = shared_hand<test::ExchangeHand>();
  MoveItOptions options;
  options.frame_id = "table \"top\"";
  options.posture_time = 1.25;
  options.allowed_touch_objects = {"mug", "table"};
  std::vector<MoveItGrasp> out{moveit_grasp(hand, test::exchange_grasp(), "real", options, "test")};
  Rng rng(7);
  for (int i = 0; i < 3; ++i) {
    Grasp g = test::exchange_grasp();
    const Quat q = Quat(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalized();
    g.grasp_pose.linear() = q.toRotationMatrix();
    g.grasp_pose.translation() = Vec3(rng.uniform(-1, 1), rng.uniform(-1e-3, 1e-3), 0.1 + 0.2);
    g.pregrasp_pose = g.grasp_pose;
    g.pregrasp_pose.translation() += Vec3(rng.uniform(), rng.uniform(), rng.uniform()) / 3.0;
    for (double& v : g.grasp_joints) v = rng.uniform(0.0, 2.5);
    for (double& v : g.pregrasp_dofs) v = rng.uniform(0.0, 2.5);
    g.epsilon = rng.uniform() * 1e-7;
    out.push_back(moveit_grasp(hand, g, "grasp_" + std::to_string(i), options, "test"));
  }
  return out;
}

TEST(MoveItYaml, ReadsBackEveryFieldBitForBit) {
  const std::vector<MoveItGrasp> messages = sample_messages();
  const std::vector<test::MessageFields> documents = read_yaml_documents(format_moveit_yaml(messages));
  ASSERT_EQ(documents.size(), messages.size());
  for (std::size_t i = 0; i < messages.size(); ++i) test::expect_message(documents[i], "", messages[i]);
}

TEST(MoveItYaml, WritesOneDocumentPerGraspEachEndedByItsSeparator) {
  const std::vector<MoveItGrasp> messages = sample_messages();
  const std::string yaml = format_moveit_yaml(messages);
  std::size_t separators = 0;
  for (std::size_t at = yaml.find("---\n"); at != std::string::npos; at = yaml.find("---\n", at + 1)) {
    ++separators;
  }
  EXPECT_EQ(separators, messages.size());
  EXPECT_TRUE(yaml.starts_with("id: \"real\"\npre_grasp_posture:\n  header:\n    seq: 0\n"));
  EXPECT_TRUE(yaml.ends_with("allowed_touch_objects: [\"mug\", \"table\"]\n---\n"));
  EXPECT_EQ(format_moveit_yaml({}), "");
}

TEST(MoveItYaml, WritesNonFiniteNumbersAsYamlDoes) {
  MoveItGrasp m = sample_messages().front();
  m.grasp_quality = std::numeric_limits<double>::quiet_NaN();
  m.max_contact_force = -std::numeric_limits<double>::infinity();
  const std::string yaml = format_moveit_yaml(std::vector<MoveItGrasp>{m});
  EXPECT_NE(yaml.find("\ngrasp_quality: .nan\n"), std::string::npos);
  EXPECT_NE(yaml.find("\nmax_contact_force: -.inf\n"), std::string::npos);
}

TEST(MoveItJson, ReadsBackEveryFieldBitForBit) {
  const std::vector<MoveItGrasp> messages = sample_messages();
  const cli::JsonValue root = cli::parse_json(format_moveit_json(messages), "grasps.json");
  ASSERT_EQ(root.kind, cli::JsonValue::Kind::array);
  ASSERT_EQ(root.items.size(), messages.size());
  test::MessageFields fields;
  flatten_json(root, "", fields);
  for (std::size_t i = 0; i < messages.size(); ++i) {
    test::expect_message(fields, std::to_string(i) + ".", messages[i]);
  }
}

TEST(MoveItJson, HoldsTheSameFieldsAsTheYaml) {
  const std::vector<MoveItGrasp> messages = sample_messages();
  test::MessageFields json;
  flatten_json(cli::parse_json(format_moveit_json(messages), "grasps.json"), "", json);
  const auto yaml = read_yaml_documents(format_moveit_yaml(messages));
  for (std::size_t i = 0; i < messages.size(); ++i) {
    for (const auto& [path, value] : yaml[i]) {
      const auto it = json.find(std::to_string(i) + "." + path);
      ASSERT_NE(it, json.end()) << path;
      double a = 0.0, b = 0.0;
      const bool numbers =
          std::from_chars(value.data(), value.data() + value.size(), a).ec == std::errc() &&
          std::from_chars(it->second.data(), it->second.data() + it->second.size(), b).ec == std::errc();
      if (numbers) {
        EXPECT_EQ(a, b) << path;
      } else {
        EXPECT_EQ(it->second, value) << path;
      }
    }
  }
  EXPECT_EQ(format_moveit_json({}), "[]\n");
}

TEST(MoveItJson, WritesNonFiniteNumbersAsNull) {
  MoveItGrasp m = sample_messages().front();
  m.grasp_quality = std::numeric_limits<double>::infinity();
  const cli::JsonValue root = cli::parse_json(format_moveit_json(std::vector<MoveItGrasp>{m}), "grasps.json");
  EXPECT_EQ(root.items[0].find("grasp_quality")->kind, cli::JsonValue::Kind::null);
}

}  // namespace
}  // namespace graspdb
