#pragma once
// HAND.json for `graspdb hand-policy`: the JSON form of graspdb::HandPolicyConfig
// (graspdb/hand/urdf/hand_policy_config.hpp), every key optional:
//
//   {
//     "palm_link": "panda_hand",
//     "approach": [0, 0, 1],
//     "friction": 1.0,
//     "contact": "point" | "soft",
//     "edges": 8,
//     "contact_links": ["panda_leftfinger", "panda_rightfinger"],
//     "eigengrasps": {"vectors": [[...], ...], "origin": [...]},
//     "closing": {"panda_finger_joint1": -0.1}
//   }
//
// An unknown key, a value of the wrong type or out of range is an error naming the file, the
// key and its line and column.

#include <filesystem>
#include <string>
#include <vector>

#include "json_reader.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/hand/urdf/hand_policy_config.hpp"

namespace graspdb::cli {

/// Reads HAND.json's keys into a HandPolicyConfig, naming `file` in its errors.
class HandPolicyConfigReader {
 public:
  explicit HandPolicyConfigReader(std::string file) : file_(std::move(file)) {}

  HandPolicyConfig read(const JsonValue& root) const {
    if (root.kind != JsonValue::Kind::object) fail(root, "the document", "must be an object");
    HandPolicyConfig config;
    for (const auto& [key, value] : root.members) {
      if (key == "palm_link") {
        config.palm_link = text(value, key);
      } else if (key == "approach") {
        const std::vector<double> v = numbers(value, key);
        if (v.size() != 3) fail(value, key, "must be 3 numbers");
        config.approach = Vec3(v[0], v[1], v[2]);
      } else if (key == "friction") {
        config.friction = number(value, key);
      } else if (key == "contact") {
        const std::string kind = text(value, key);
        if (kind != "point" && kind != "soft") fail(value, key, "must be \"point\" or \"soft\"");
        config.contact = kind == "soft" ? ContactKind::soft : ContactKind::point;
      } else if (key == "edges") {
        const double edges = number(value, key);
        if (edges != static_cast<int>(edges) || edges < 3 || edges > 64) fail(value, key, "must be an integer from 3 to 64");
        config.edges = static_cast<int>(edges);
      } else if (key == "contact_links") {
        if (value.kind != JsonValue::Kind::array) fail(value, key, "must be an array of link names");
        std::vector<std::string> links;
        for (const JsonValue& item : value.items) links.push_back(text(item, key));
        config.contact_links = std::move(links);
      } else if (key == "eigengrasps") {
        config.eigengrasps = eigengrasps(value);
      } else if (key == "closing") {
        if (value.kind != JsonValue::Kind::object) fail(value, key, "must be an object of DOF name: velocity");
        for (const auto& [dof, velocity] : value.members) config.closing[dof] = number(velocity, key + "." + dof);
      } else {
        fail(value, key, "unknown key (known: palm_link, approach, friction, contact, edges, "
                         "contact_links, eigengrasps, closing)");
      }
    }
    return config;
  }

 private:
  [[noreturn]] void fail(const JsonValue& at, const std::string& key, const std::string& why) const {
    throw Error(file_, "line " + std::to_string(at.line) + ", column " + std::to_string(at.column) + ": " + key, why);
  }
  double number(const JsonValue& v, const std::string& key) const {
    if (v.kind != JsonValue::Kind::number) fail(v, key, "must be a number");
    return v.number;
  }
  std::string text(const JsonValue& v, const std::string& key) const {
    if (v.kind != JsonValue::Kind::string || v.text.empty()) fail(v, key, "must be a non-empty string");
    return v.text;
  }
  std::vector<double> numbers(const JsonValue& v, const std::string& key) const {
    if (v.kind != JsonValue::Kind::array) fail(v, key, "must be an array of numbers");
    std::vector<double> out;
    for (const JsonValue& item : v.items) out.push_back(number(item, key));
    return out;
  }
  EigengraspTable eigengrasps(const JsonValue& v) const {
    if (v.kind != JsonValue::Kind::object) fail(v, "eigengrasps", "must be an object with \"vectors\" and \"origin\"");
    EigengraspTable table;
    const JsonValue* vectors = v.find("vectors");
    const JsonValue* origin = v.find("origin");
    if (!vectors || !origin) fail(v, "eigengrasps", "needs both \"vectors\" and \"origin\"");
    for (const auto& [key, value] : v.members) {
      if (key != "vectors" && key != "origin") fail(value, "eigengrasps." + key, "unknown key (known: vectors, origin)");
    }
    if (vectors->kind != JsonValue::Kind::array) fail(*vectors, "eigengrasps.vectors", "must be an array of arrays");
    for (const JsonValue& item : vectors->items) table.vectors.push_back(numbers(item, "eigengrasps.vectors"));
    table.origin = numbers(*origin, "eigengrasps.origin");
    return table;
  }

  std::string file_;
};

/// The configuration in the JSON file at `path`.
inline HandPolicyConfig read_hand_policy_config(const std::filesystem::path& path) {
  return HandPolicyConfigReader(path.string()).read(read_json_file(path));
}

}  // namespace graspdb::cli
