#pragma once
/// \file
/// The CGDB text format's pieces: its tables and columns, one output line being assembled,
/// one input line split into fields with the context of its errors (file, line, column and
/// the column's name; offending text quoted with `quoted_excerpt`).

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/detail/field_text.hpp"

namespace graspdb::detail {

inline constexpr int mm_shift = 3;

/// The tables of the format, in import order, with their columns.
struct CgdbTable {
  const char* name;
  std::vector<const char*> columns;
};

inline const std::vector<CgdbTable>& cgdb_tables() {
  static const std::vector<CgdbTable> tables{
      {"hand", {"hand_id", "hand_name"}},
      {"grasp_source", {"grasp_source_id", "grasp_source_name", "grasp_source_description"}},
      {"distance_function",
       {"distance_function_id", "distance_function_name", "distance_function_description"}},
      {"alignment_method", {"alignment_method_id", "alignment_method_name"}},
      {"original_model",
       {"original_model_id", "original_model_name", "original_model_geometry_path",
        "original_model_tags", "original_model_grasping_rescale",
        "original_model_approximate_radius", "original_model_center_of_mass",
        "original_model_principal_axes", "original_model_descriptor"}},
      {"scaled_model",
       {"scaled_model_id", "scaled_model_name", "scaled_model_scale", "original_model_id",
        "scaled_model_approximate_radius"}},
      {"build_job",
       {"build_job_id", "scaled_model_id", "hand_id", "build_job_status", "build_job_seed",
        "build_job_seconds", "build_job_grasps", "build_job_evaluations"}},
      {"grasp",
       {"grasp_id", "scaled_model_id", "hand_id", "grasp_source_id", "grasp_pregrasp_joints",
        "grasp_pregrasp_position", "grasp_grasp_joints", "grasp_grasp_position",
        "grasp_contacts", "grasp_epsilon_quality", "grasp_volume_quality", "grasp_energy",
        "grasp_pregrasp_eigen", "grasp_pregrasp_transform", "grasp_grasp_transform",
        "grasp_grasp_joint_angles", "grasp_contact_normals", "grasp_contact_mu",
        "grasp_contact_links", "grasp_contact_frames"}},
      {"neighbor",
       {"neighbor_id", "original_model_id", "neighbor_original_model_id",
        "distance_function_id", "neighbor_distance"}},
      {"alignment",
       {"alignment_id", "original_model_id", "alignment_original_model_id",
        "alignment_method_id", "alignment"}},
      {"graspdb_meta", {"graspdb_meta_key", "graspdb_meta_value"}},
  };
  return tables;
}

/// One output line being assembled.
class TextLine {
 public:
  TextLine& text(std::string_view value, const std::string& file) {
    if (value.find_first_of("\t\n\r") != std::string_view::npos) {
      throw Error(file, "value " + quoted_excerpt(value), "holds a tab or line break");
    }
    sep();
    line_ += value;
    return *this;
  }
  TextLine& integer(std::int64_t v) {
    sep();
    line_ += std::to_string(v);
    return *this;
  }
  TextLine& real(double v, int shift = 0) {
    sep();
    append_shifted(line_, v, shift);
    return *this;
  }
  /// A brace array; `shift_of(i)` gives value i's decimal shift.
  TextLine& array(std::span<const double> values, std::optional<int> code,
                  const std::function<int(std::size_t)>& shift_of) {
    sep();
    line_ += '{';
    bool first = true;
    if (code) {
      line_ += std::to_string(*code);
      first = false;
    }
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!first) line_ += ',';
      append_shifted(line_, values[i], shift_of(i));
      first = false;
    }
    line_ += '}';
    return *this;
  }
  TextLine& array(std::span<const double> values, int shift = 0) {
    return array(values, std::nullopt, [shift](std::size_t) { return shift; });
  }
  std::string& str() { return line_; }

 private:
  void sep() {
    if (started_) line_ += '\t';
    started_ = true;
  }
  std::string line_;
  bool started_ = false;
};

inline int no_shift(std::size_t) { return 0; }
/// Rows [R | t]: the translation entries (3, 7, 11) are lengths.
inline int pose_rows_shift(std::size_t i) { return i % 4 == 3 ? mm_shift : 0; }
/// A CGDB position tx, ty, tz, qw, qx, qy, qz: the first three are lengths.
inline int position_shift(std::size_t i) { return i < 3 ? mm_shift : 0; }

/// One parsed input line of `table`, with the context for its errors.
class TextFields {
 public:
  TextFields(std::string file, const CgdbTable& table, std::size_t line,
             std::vector<std::string_view> fields)
      : file_(std::move(file)), table_(&table), line_(line), fields_(std::move(fields)) {}

  /// "line L, column C (name)".
  std::string location(std::size_t column) const {
    std::string where = "line " + std::to_string(line_) + ", column " + std::to_string(column + 1);
    if (column < table_->columns.size()) where += std::string(" (") + table_->columns[column] + ")";
    return where;
  }
  [[noreturn]] void fail(std::size_t column, const std::string& reason) const {
    throw Error(file_, location(column), reason);
  }
  [[noreturn]] void fail_line(const std::string& reason) const {
    throw Error(file_, "line " + std::to_string(line_), reason);
  }
  /// Fails at the column named `column` (at the line when the table has no such column).
  /// With `value` (a scalar out of its domain), the reason ends with the field's own text,
  /// in the file's units.
  [[noreturn]] void fail_named(std::string_view column, const std::string& reason,
                               const std::string& value = {}) const {
    for (std::size_t i = 0; i < table_->columns.size(); ++i) {
      if (column == table_->columns[i]) {
        const bool scalar = fields_[i].find('{') == std::string_view::npos;
        if (value.empty()) fail(i, reason);
        fail(i, reason + ", not " + (scalar ? std::string(fields_[i]) : value));
      }
    }
    fail_line(std::string(column) + ": " + (value.empty() ? reason : reason + ", not " + value));
  }
  std::string text(std::size_t i) const { return std::string(fields_[i]); }
  std::string quoted(std::size_t i) const { return quoted_excerpt(fields_[i]); }
  std::int64_t integer(std::size_t i) const {
    const auto v = parse_int64(fields_[i]);
    if (!v) fail(i, "not an integer: " + quoted(i));
    return *v;
  }
  /// A row id or a reference to one: an integer >= 1.
  std::int64_t id(std::size_t i) const {
    const std::int64_t v = integer(i);
    if (v < 1) fail(i, "an id must be >= 1, not " + std::to_string(v));
    return v;
  }
  std::uint64_t unsigned_integer(std::size_t i) const {
    const auto v = parse_uint64(fields_[i]);
    if (!v) fail(i, "not an unsigned integer: " + quoted(i));
    return *v;
  }
  double real(std::size_t i, int shift = 0) const {
    const auto v = parse_shifted(fields_[i], shift);
    if (!v) fail(i, "not a number: " + quoted(i));
    return *v;
  }
  std::vector<double> array(std::size_t i, std::optional<int> code,
                            const std::function<int(std::size_t)>& shift_of,
                            std::size_t expected = 0) const {
    const auto elements = brace_elements(fields_[i]);
    std::size_t first = code ? 1 : 0;
    if (!elements || elements->size() < first ||
        (code && parse_int64((*elements)[0]) != std::optional<std::int64_t>(*code))) {
      fail(i, "malformed array " + quoted(i));
    }
    std::vector<double> values;
    for (std::size_t k = first; k < elements->size(); ++k) {
      const auto v = parse_shifted((*elements)[k], -shift_of(k - first));
      if (!v) fail(i, "malformed number " + quoted_excerpt((*elements)[k]) + " in array");
      values.push_back(*v);
    }
    if (expected != 0 && values.size() != expected) {
      fail(i, "array of " + std::to_string(values.size()) + " values, expected " +
                  std::to_string(expected));
    }
    return values;
  }
  std::vector<double> array(std::size_t i, int shift = 0, std::size_t expected = 0) const {
    return array(i, std::nullopt, [shift](std::size_t) { return shift; }, expected);
  }
  /// An array of integers stored as numbers (contact links): each a whole number that fits
  /// an `int`.
  std::vector<int> int_array(std::size_t i) const {
    std::vector<int> out;
    for (const double v : array(i)) {
      if (!(std::isfinite(v) && v == std::floor(v) && v >= std::numeric_limits<int>::min() &&
            v <= std::numeric_limits<int>::max())) {
        std::string text;
        append_double(text, v);
        fail(i, "not an integer: " + text);
      }
      out.push_back(static_cast<int>(v));
    }
    return out;
  }
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }

 private:
  std::string file_;
  const CgdbTable* table_;
  std::size_t line_;
  std::vector<std::string_view> fields_;
};

inline std::vector<std::string_view> split_tabs(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const std::size_t tab = line.find('\t', start);
    out.push_back(line.substr(start, tab - start));
    if (tab == std::string_view::npos) break;
    start = tab + 1;
  }
  return out;
}

}  // namespace graspdb::detail
