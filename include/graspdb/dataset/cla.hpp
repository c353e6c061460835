#pragma once
/// \file
/// Class files in the Princeton Shape Benchmark's `.cla` format (Shilane et al. 2004,
/// documentation/classification_format.html of the PSB), read and written exactly:
///
///     PSB 1
///     numClasses numModels
///
///     className parentClassName numModelsInClass
///     modelId            (numModelsInClass lines)
///
/// repeated per class with a blank line between classes. A parent of `0` puts a class at the
/// root; parents are defined before their children; class names are unique; tokens hold no
/// whitespace and any whitespace separates them; there are no comments. `numModels` is the
/// total number of model ids listed. The PSB's model ids are integers (model 812 is the file
/// `db/8/m812/m812.off`); any whitespace-free token is accepted here, so the bundled real
/// meshes are named by their file stem (`bunny` for `bunny.off`) and the generated set by
/// integers (`m<id>.off`, as the PSB). A model may be listed in one class only.
///
/// Labels: a model's label (`dataset/label.hpp`) is its class and the class's ancestors,
/// `{"mug", "household"}` for a model of the class `mug` whose parent is `household` (the
/// PSB's own "full name" joins them root first with `___`).

#include <charconv>
#include <cstddef>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/file_bytes.hpp"
#include "graspdb/dataset/label.hpp"

namespace graspdb {

/// One class of a `.cla` file.
struct ClaClass {
  /// The class's own name, unique in the file (no whitespace, never "0").
  std::string name;
  /// The parent class's name, or "0" for a class at the root.
  std::string parent = "0";
  /// The model ids listed in this class, in file order.
  std::vector<std::string> models;

  friend bool operator==(const ClaClass&, const ClaClass&) = default;
};

/// The contents of a `.cla` file: its format version (1) and its classes, parents first.
struct ClaFile {
  int version = 1;
  std::vector<ClaClass> classes;

  /// Total number of model ids over all classes (the header's `numModels`).
  std::size_t model_count() const noexcept {
    std::size_t total = 0;
    for (const ClaClass& c : classes) total += c.models.size();
    return total;
  }

  /// The class called `name`, or nullptr.
  const ClaClass* find(std::string_view name) const noexcept {
    for (const ClaClass& c : classes) {
      if (c.name == name) return &c;
    }
    return nullptr;
  }

  friend bool operator==(const ClaFile&, const ClaFile&) = default;
};

namespace detail {

struct ClaToken {
  std::string_view text;
  std::size_t line;
};

inline std::vector<ClaToken> cla_tokens(std::string_view text) {
  std::vector<ClaToken> tokens;
  std::size_t line = 1;
  std::size_t i = 0;
  const auto space = [](char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
  };
  while (i < text.size()) {
    if (space(text[i])) {
      if (text[i] == '\n') ++line;
      ++i;
      continue;
    }
    const std::size_t start = i;
    while (i < text.size() && !space(text[i])) ++i;
    tokens.push_back({text.substr(start, i - start), line});
  }
  return tokens;
}

/// Checks the rules of the format on `c` (names, parents before children, unique names and
/// model ids) and throws `Error(input, location, reason)` on the first violation.
inline void check_cla_file(const ClaFile& c, const std::string& input) {
  if (c.version != 1) {
    throw Error(input, "", "unsupported .cla version " + std::to_string(c.version));
  }
  std::unordered_map<std::string_view, std::size_t> classes;
  std::unordered_map<std::string_view, std::string_view> model_class;
  for (std::size_t i = 0; i < c.classes.size(); ++i) {
    const ClaClass& k = c.classes[i];
    const std::string where = "class " + std::to_string(i);
    if (!is_plain_token(k.name) || k.name == "0") {
      throw Error(input, where, "class name '" + k.name + "' is empty, has whitespace or is 0");
    }
    if (!classes.emplace(k.name, i).second) {
      throw Error(input, where, "class '" + k.name + "' is defined twice");
    }
    if (k.parent != "0" && !classes.count(k.parent)) {
      throw Error(input, where,
                  "parent '" + k.parent + "' of class '" + k.name + "' is not defined before it");
    }
    if (k.parent == k.name) throw Error(input, where, "class '" + k.name + "' is its own parent");
    for (const std::string& model : k.models) {
      if (!is_plain_token(model)) {
        throw Error(input, where, "model id '" + model + "' is empty or has whitespace");
      }
      const auto [it, fresh] = model_class.emplace(model, k.name);
      if (!fresh) {
        throw Error(input, where,
                    "model '" + model + "' is already in class '" + std::string(it->second) + "'");
      }
    }
  }
}

inline bool parse_count(std::string_view token, std::size_t& value) {
  const auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
  return ec == std::errc() && ptr == token.data() + token.size();
}

}  // namespace detail

/// Parses `.cla` text; `input_name` names it in errors. Throws `Error(input_name, "line N",
/// reason)` for a missing or wrong `PSB 1` header, counts that are not non-negative integers,
/// fewer classes or model ids than the counts announce, anything after the last class, a
/// parent not defined before its child, a repeated class name or a model listed twice, and
/// `numModels` different from the ids listed.
inline ClaFile parse_cla(std::string_view text, const std::string& input_name) {
  const std::vector<detail::ClaToken> tokens = detail::cla_tokens(text);
  std::size_t at = 0;
  std::size_t last_line = 1;
  if (!tokens.empty()) last_line = tokens.back().line;
  const auto line_of = [](std::size_t line) { return "line " + std::to_string(line); };
  const auto next = [&](const char* what) -> const detail::ClaToken& {
    if (at >= tokens.size()) {
      throw Error(input_name, line_of(last_line), std::string("unexpected end of file: expected ") + what);
    }
    return tokens[at++];
  };
  const auto count = [&](const char* what) {
    const detail::ClaToken& token = next(what);
    std::size_t value = 0;
    if (!detail::parse_count(token.text, value)) {
      throw Error(input_name, line_of(token.line),
                  std::string("expected ") + what + " (a non-negative integer), got '" +
                      std::string(token.text) + "'");
    }
    return std::pair{value, token.line};
  };

  const detail::ClaToken& magic = next("the header 'PSB 1'");
  if (magic.text != "PSB") {
    throw Error(input_name, line_of(magic.line),
                "expected the header 'PSB 1', got '" + std::string(magic.text) + "'");
  }
  const auto [version, version_line] = count("the format version");
  if (version != 1) {
    throw Error(input_name, line_of(version_line),
                "unsupported .cla version " + std::to_string(version) + " (only 1 is defined)");
  }
  ClaFile result;
  const auto [class_count, classes_line] = count("the number of classes");
  const auto [model_count, models_line] = count("the number of models");
  // Every class takes at least three tokens and every model one: refuse counts the text
  // cannot hold before reserving anything.
  const std::size_t remaining = tokens.size() - at;
  if (class_count > remaining / 3) {
    throw Error(input_name, line_of(classes_line),
                std::to_string(class_count) + " classes announced, the file is too short for them");
  }
  if (model_count > remaining) {
    throw Error(input_name, line_of(models_line),
                std::to_string(model_count) + " models announced, the file is too short for them");
  }
  result.classes.reserve(class_count);
  std::unordered_map<std::string_view, std::size_t> defined;
  std::unordered_map<std::string_view, std::string_view> model_class;
  std::size_t listed = 0;
  for (std::size_t i = 0; i < class_count; ++i) {
    const detail::ClaToken& name = next("a class line 'name parent numModels'");
    const detail::ClaToken& parent = next("the class's parent name");
    const auto [members, members_line] = count("the class's number of models");
    const std::string where = line_of(name.line);
    if (name.text == "0") throw Error(input_name, where, "a class cannot be named 0");
    if (defined.count(name.text)) {
      throw Error(input_name, where, "class '" + std::string(name.text) + "' is defined twice");
    }
    if (parent.text != "0" && !defined.count(parent.text)) {
      throw Error(input_name, line_of(parent.line),
                  "parent '" + std::string(parent.text) + "' of class '" + std::string(name.text) +
                      "' is not defined before it");
    }
    if (members > tokens.size() - at) {
      throw Error(input_name, line_of(members_line),
                  "class '" + std::string(name.text) + "' announces " + std::to_string(members) +
                      " models, the file is too short for them");
    }
    defined.emplace(name.text, i);
    ClaClass k{std::string(name.text), std::string(parent.text), {}};
    k.models.reserve(members);
    for (std::size_t m = 0; m < members; ++m) {
      const detail::ClaToken& model = next("a model id");
      const auto [it, fresh] = model_class.emplace(model.text, name.text);
      if (!fresh) {
        throw Error(input_name, line_of(model.line),
                    "model '" + std::string(model.text) + "' is already in class '" +
                        std::string(it->second) + "'");
      }
      k.models.emplace_back(model.text);
    }
    listed += members;
    result.classes.push_back(std::move(k));
  }
  if (at < tokens.size()) {
    throw Error(input_name, line_of(tokens[at].line),
                "unexpected '" + std::string(tokens[at].text) + "' after the last of the " +
                    std::to_string(class_count) + " classes");
  }
  if (listed != model_count) {
    throw Error(input_name, line_of(models_line),
                "the header announces " + std::to_string(model_count) + " models, the classes list " +
                    std::to_string(listed));
  }
  return result;
}

/// Reads the `.cla` file at `path`; errors name the path.
inline ClaFile read_cla(const std::filesystem::path& path) {
  const std::vector<char> bytes = read_file_bytes(path);
  return parse_cla(std::string_view(bytes.data(), bytes.size()), path.string());
}

/// The `.cla` text of `cla`, laid out as the PSB's files: header, counts, a blank line, then
/// each class line and its model ids one per line, each class followed by a blank line.
/// `parse_cla` of it gives `cla` back. Throws `Error` if it breaks a rule of
/// the format (see `parse_cla`; also empty names or ids and names with whitespace).
inline std::string format_cla(const ClaFile& cla) {
  detail::check_cla_file(cla, "format_cla");
  std::string out = "PSB 1\n" + std::to_string(cla.classes.size()) + ' ' +
                    std::to_string(cla.model_count()) + "\n\n";
  for (const ClaClass& k : cla.classes) {
    out += k.name + ' ' + k.parent + ' ' + std::to_string(k.models.size()) + '\n';
    for (const std::string& model : k.models) out += model + '\n';
    out += '\n';
  }
  return out;
}

/// Writes `format_cla(cla)` to `path`; errors name the path.
inline void write_cla(const ClaFile& cla, const std::filesystem::path& path) {
  detail::check_cla_file(cla, path.string());
  write_file_bytes(path, format_cla(cla));
}

/// The label of class `name`: the class, then its ancestors up to the root
/// (`{"dog", "quadruped", "animal"}`). Throws `Error` if no class is called `name`, if the
/// ancestors form a cycle, or if a class name has a '/' (which a label's text cannot hold).
inline Label class_label(const ClaFile& cla, std::string_view name) {
  Label label;
  for (const ClaClass* k = cla.find(name); k != nullptr;
       k = k->parent == "0" ? nullptr : cla.find(k->parent)) {
    if (!valid_class_name(k->name)) {
      throw Error("class_label", k->name, "a class name with '/' cannot be part of a label");
    }
    label.push_back(k->name);
    if (label.size() > cla.classes.size()) {
      throw Error("class_label", std::string(name), "the class's ancestors form a cycle");
    }
  }
  if (label.empty()) throw Error("class_label", std::string(name), "no such class");
  return label;
}

/// Every listed model id with its label (`{"12", {"mug", "household"}}`), sorted by id.
inline std::map<std::string, Label> model_labels(const ClaFile& cla) {
  std::map<std::string, Label> result;
  for (const ClaClass& k : cla.classes) {
    const Label label = class_label(cla, k.name);
    for (const std::string& model : k.models) result.emplace(model, label);
  }
  return result;
}

/// The `.cla` contents that give each model id its label: every class of a label becomes a
/// class whose parent is the next coarser one ("0" for the coarsest), classes in order of
/// first appearance (so parents come first), each model listed in its label's finest class.
/// Throws `Error` for an empty label or class name, a name `valid_class_name` refuses, a
/// class name under two different parents (PSB class names are unique in a file), or a model
/// id given twice.
inline ClaFile cla_from_labels(std::span<const std::pair<std::string, Label>> models) {
  ClaFile result;
  std::unordered_map<std::string, std::size_t> index;
  for (const auto& [model, label] : models) {
    if (label.empty()) throw Error("cla_from_labels", model, "the label is empty");
    std::string parent = "0";
    for (auto name = label.rbegin(); name != label.rend(); ++name) {
      if (!valid_class_name(*name)) {
        throw Error("cla_from_labels", model,
                    "label '" + format_label(label) + "' has an empty, blank or 0 class name");
      }
      const auto found = index.find(*name);
      if (found == index.end()) {
        index.emplace(*name, result.classes.size());
        result.classes.push_back({*name, parent, {}});
      } else if (result.classes[found->second].parent != parent) {
        throw Error("cla_from_labels", model,
                    "class '" + *name + "' appears under two parents ('" +
                        result.classes[found->second].parent + "' and '" + parent + "')");
      }
      parent = *name;
    }
    result.classes[index.at(parent)].models.push_back(model);
  }
  detail::check_cla_file(result, "cla_from_labels");
  return result;
}

}  // namespace graspdb
