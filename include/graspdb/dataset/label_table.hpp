#pragma once
/// \file
/// Label tables: a plain text file that labels models by name, for model sets whose classes
/// come as a list rather than a PSB `.cla` tree (a spreadsheet export, the YCB objects' two
/// levels). One model a line, its name, a tab and its label's text (`dataset/label.hpp`):
///
///     bunny	animal/quadruped
///     m8	household/mug
///
/// Lines end in `\n` (a `\r` before it is dropped, the last line may lack it); empty lines
/// are skipped; there are no comments and no header. A name is a model's name as the models
/// directory knows it (its file stem) and holds no whitespace; each name appears once.

#include <algorithm>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/file_bytes.hpp"
#include "graspdb/dataset/label.hpp"

namespace graspdb {

/// Model name -> label, sorted by name.
using LabelTable = std::map<std::string, Label>;

/// Parses label-table text; `input_name` names it in errors. Throws `Error(input_name,
/// "line N", reason)` for a line without exactly one tab, a name that is empty or has
/// whitespace, a label `parse_label` refuses, and a name given twice.
inline LabelTable parse_label_table(std::string_view text, const std::string& input_name) {
  LabelTable table;
  std::size_t line_number = 0;
  for (std::size_t start = 0; start < text.size();) {
    ++line_number;
    const std::size_t end = std::min(text.find('\n', start), text.size());
    std::string_view line = text.substr(start, end - start);
    start = end + 1;
    if (line.ends_with('\r')) line.remove_suffix(1);
    if (line.empty()) continue;
    const std::string where = "line " + std::to_string(line_number);
    const std::size_t tab = line.find('\t');
    if (tab == std::string_view::npos || line.find('\t', tab + 1) != std::string_view::npos) {
      throw Error(input_name, where, "expected 'name<TAB>label', one tab");
    }
    const std::string name(line.substr(0, tab));
    if (!detail::is_plain_token(name)) {
      throw Error(input_name, where, "model name '" + name + "' is empty or has whitespace");
    }
    Label label;
    try {
      label = parse_label(line.substr(tab + 1), input_name);
    } catch (const Error& e) {
      throw Error(input_name, where, "label '" + e.location() + "': " + e.reason());
    }
    if (!table.emplace(name, std::move(label)).second) {
      throw Error(input_name, where, "model '" + name + "' is labelled twice");
    }
  }
  return table;
}

/// Reads the label table at `path`; errors name the path.
inline LabelTable read_label_table(const std::filesystem::path& path) {
  const std::vector<char> bytes = read_file_bytes(path);
  return parse_label_table(std::string_view(bytes.data(), bytes.size()), path.string());
}

/// The text of `table`: one `name<TAB>label` line per model, by name. `parse_label_table` of it
/// gives `table` back. Throws `Error` for a name or a label the format cannot hold (see
/// `parse_label_table`; also an empty label).
inline std::string format_label_table(const LabelTable& table) {
  std::string out;
  for (const auto& [name, label] : table) {
    if (!detail::is_plain_token(name)) {
      throw Error("format_label_table", name, "the model name is empty or has whitespace");
    }
    for (const std::string& c : label) {
      if (!valid_class_name(c)) {
        throw Error("format_label_table", name,
                    "class name '" + c + "' cannot be written in a label");
      }
    }
    if (label.empty()) throw Error("format_label_table", name, "the label is empty");
    out += name + '\t' + format_label(label) + '\n';
  }
  return out;
}

/// Writes `format_label_table(table)` to `path`; errors name the path.
inline void write_label_table(const LabelTable& table, const std::filesystem::path& path) {
  write_file_bytes(path, format_label_table(table));
}

}  // namespace graspdb
