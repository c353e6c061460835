#pragma once
/// \file
/// A model's label: the class it belongs to in a class tree and that class's ancestors, the
/// way the Princeton Shape Benchmark classifies its models (Shilane et al. 2004) and the
/// Columbia Grasp Database stores them (its `original_model_tags`). The database planner's
/// class neighbours match labels from the finest class out (Goldfeder et al., ICRA 2009).
///
/// Why "label": the PSB's `.cla` format calls the nodes of its tree classes (`dataset/cla.hpp`
/// keeps that word for them), a generated model also has a procedural family (`mug`), and
/// `class` is a C++ keyword; "label" names what a model carries, the path to its class, in
/// every struct and function, and nothing else.
///
/// Written as text (label tables, the object set's manifest, the CLI's reports), a label is
/// its path from the root, coarsest class first, joined by '/': `household/mug`.

#include <string>
#include <string_view>
#include <vector>

#include "graspdb/core/error.hpp"

namespace graspdb {

/// A model's label, finest class first: `{"mug", "household"}` for a mug in the class
/// `household`. Empty for a model without a class. The label files (`.cla`, label tables)
/// read and write class names without whitespace or '/', none "0" (a `.cla` file's root
/// marker): `valid_class_name`.
using Label = std::vector<std::string>;

namespace detail {

/// Whether `token` is a word the `.cla` format and label tables can hold: not empty, no
/// whitespace, no NUL.
inline bool is_plain_token(std::string_view token) noexcept {
  if (token.empty()) return false;
  for (const char c : token) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v' || c == '\0') {
      return false;
    }
  }
  return true;
}

}  // namespace detail

/// Whether `name` may name a class of a label: not empty, no whitespace, no '/', not "0".
inline bool valid_class_name(std::string_view name) noexcept {
  return detail::is_plain_token(name) && name != "0" && name.find('/') == std::string_view::npos;
}

/// The text of `label`: its classes from the root, joined by '/' (`{"mug", "household"}` ->
/// `household/mug`); empty for an empty label.
inline std::string format_label(const Label& label) {
  std::string text;
  for (auto it = label.rbegin(); it != label.rend(); ++it) {
    if (!text.empty()) text += '/';
    text += *it;
  }
  return text;
}

/// The label written as `text` (`household/mug` -> `{"mug", "household"}`). Throws
/// `Error(input_name, text, reason)` for an empty text or a class name that `valid_class_name`
/// refuses (an empty segment, whitespace, "0").
inline Label parse_label(std::string_view text, const std::string& input_name) {
  Label label;
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = text.find('/', start);
    const std::size_t length = slash == std::string_view::npos ? slash : slash - start;
    const std::string_view name = text.substr(start, length);
    if (!valid_class_name(name)) {
      throw Error(input_name, std::string(text),
                  "a label's classes are '/'-separated names without whitespace, none empty or 0");
    }
    label.emplace(label.begin(), name);
    if (slash == std::string_view::npos) break;
    start = slash + 1;
  }
  return label;
}

}  // namespace graspdb
