#pragma once
/// \file
/// The CGDB text import in its stages: every table's lines parsed into records, each checked
/// against `record_problem` and the format's own rule (a CGDB position column agrees with
/// graspdb's transform column); then the rules across rows and tables; then the writes.
/// Nothing is written before every check passed.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/detail/cgdb_text_format.hpp"
#include "graspdb/database/detail/field_text.hpp"
#include "graspdb/database/detail/sqlite_schema.hpp"
#include "graspdb/database/record_checks.hpp"
#include "graspdb/database/records.hpp"
#include "graspdb/database/sqlite_store.hpp"

namespace graspdb::detail {

/// How far a CGDB position may be from the transform beside it: metres for the translation
/// (relative beyond 1 m), quaternion components up to the quaternion's sign.
inline constexpr double position_agreement = 1e-9;

/// A record and the line it came from.
template <class Record>
struct TextRow {
  std::size_t line = 0;
  Record record;
};

/// Every table of one import, parsed and checked row by row.
struct ParsedCgdbText {
  std::vector<TextRow<HandRecord>> hands;
  std::vector<TextRow<GraspSourceRecord>> sources;
  std::vector<TextRow<DistanceFunctionRecord>> functions;
  std::vector<TextRow<AlignmentMethodRecord>> methods;
  std::vector<TextRow<OriginalModelRecord>> models;
  std::vector<TextRow<ScaledModelRecord>> scaled;
  std::vector<TextRow<BuildJobRecord>> jobs;
  std::vector<TextRow<GraspRecord>> grasps;
  std::vector<TextRow<NeighbourRecord>> neighbours;
  std::vector<TextRow<AlignmentRecord>> alignments;
  std::vector<TextRow<std::pair<std::string, std::string>>> meta;
  /// The file name of each table, for the errors of the later stages.
  std::map<std::string, std::string> files;
};

template <class Record>
void check_record(const TextFields& row, const Record& r) {
  if (const auto p = record_problem(r)) row.fail_named(p->column, p->reason, p->value);
}

/// Whether a CGDB position (tx, ty, tz, qw, qx, qy, qz; m) describes `pose`.
inline bool position_matches(std::span<const double> position, const Pose& pose) {
  const std::vector<double> derived = pose_position(pose);
  for (std::size_t i = 0; i < 3; ++i) {
    const double scale = std::max(1.0, std::abs(derived[i]));
    if (!(std::abs(position[i] - derived[i]) <= position_agreement * scale)) return false;
  }
  double same = 0.0, opposite = 0.0;
  for (std::size_t i = 3; i < 7; ++i) {
    same = std::max(same, std::abs(position[i] - derived[i]));
    opposite = std::max(opposite, std::abs(position[i] + derived[i]));
  }
  return std::min(same, opposite) <= position_agreement;
}

inline GraspRecord parse_grasp(const TextFields& row) {
  GraspRecord r;
  r.id = row.id(0);
  r.scaled_model_id = row.id(1);
  r.hand_id = row.id(2);
  r.grasp_source_id = row.id(3);
  Grasp& g = r.grasp;
  g.pregrasp_dofs = row.array(4, pose_dof_code, no_shift);
  const auto pregrasp_position = row.array(5, space_complete_code, position_shift, 7);
  g.grasp_dofs = row.array(6, pose_dof_code, no_shift);
  const auto grasp_position = row.array(7, space_complete_code, position_shift, 7);
  const auto points = row.array(8, mm_shift);
  g.epsilon = row.real(9);
  g.volume = row.real(10);
  g.energy = row.real(11);
  g.pregrasp_eigen = row.array(12);
  g.pregrasp_pose = pose_from_rows(row.array(13, std::nullopt, pose_rows_shift, 12));
  g.grasp_pose = pose_from_rows(row.array(14, std::nullopt, pose_rows_shift, 12));
  g.grasp_joints = row.array(15);
  const auto normals = row.array(16);
  const auto mus = row.array(17);
  const auto links = row.int_array(18);
  const auto frames = row.array(19);
  const std::size_t n = mus.size();
  if (points.size() != 3 * n || normals.size() != 3 * n || links.size() != n ||
      frames.size() != 9 * n) {
    row.fail_line("the contact columns disagree on the number of contacts");
  }
  for (std::size_t i = 0; i < n; ++i) {
    Contact c;
    c.point = Vec3(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
    c.normal = Vec3(normals[3 * i], normals[3 * i + 1], normals[3 * i + 2]);
    c.mu = mus[i];
    c.link = links[i];
    c.frame = matrix_from_rows(std::span<const double>(frames).subspan(9 * i, 9));
    g.contacts.push_back(c);
  }
  check_record(row, r);
  // The CGDB's position columns and graspdb's transform columns say the same thing twice;
  // an edit of one alone is refused rather than silently lost.
  const auto agree = [&](std::size_t position_column, std::span<const double> position,
                         std::size_t transform_column, const Pose& pose) {
    if (const auto p = finite_rule("", position)) row.fail(position_column, p->reason);
    if (position_matches(position, pose)) return;
    row.fail(position_column, row.quoted(position_column) + " disagrees with column " +
                                  std::to_string(transform_column + 1) + " (" +
                                  cgdb_tables()[7].columns[transform_column] + ") " +
                                  row.quoted(transform_column) + ": edit both, or neither");
  };
  agree(5, pregrasp_position, 13, g.pregrasp_pose);
  agree(7, grasp_position, 14, g.grasp_pose);
  return r;
}

/// Parses one row of `table` into `out`.
inline void parse_row(std::string_view table, const TextFields& row, ParsedCgdbText& out) {
  const std::size_t line = row.line();
  if (table == "hand") {
    HandRecord r{row.id(0), row.text(1)};
    check_record(row, r);
    out.hands.push_back({line, r});
  } else if (table == "grasp_source") {
    GraspSourceRecord r{row.id(0), row.text(1), row.text(2)};
    check_record(row, r);
    out.sources.push_back({line, r});
  } else if (table == "distance_function") {
    DistanceFunctionRecord r{row.id(0), row.text(1), row.text(2)};
    check_record(row, r);
    out.functions.push_back({line, r});
  } else if (table == "alignment_method") {
    AlignmentMethodRecord r{row.id(0), row.text(1)};
    check_record(row, r);
    out.methods.push_back({line, r});
  } else if (table == "original_model") {
    OriginalModelRecord r;
    r.id = row.id(0);
    r.name = row.text(1);
    r.geometry_path = row.text(2);
    const auto tags = parse_tags(row.text(3));
    if (!tags) row.fail(3, "malformed tags " + row.quoted(3));
    r.label = *tags;
    r.rescale = row.real(4, -mm_shift);
    r.approximate_radius = row.real(5, -mm_shift);
    const auto com = row.array(6, mm_shift, 3);
    r.center_of_mass = Vec3(com[0], com[1], com[2]);
    r.principal_axes = matrix_from_rows(row.array(7, 0, 9));
    r.descriptor = row.array(8);
    check_record(row, r);
    out.models.push_back({line, r});
  } else if (table == "scaled_model") {
    ScaledModelRecord r{row.id(0), row.id(3), row.text(1), row.real(2), row.real(4, -mm_shift)};
    check_record(row, r);
    out.scaled.push_back({line, r});
  } else if (table == "build_job") {
    BuildJobRecord r;
    r.id = row.id(0);
    r.scaled_model_id = row.id(1);
    r.hand_id = row.id(2);
    const std::string status = row.text(3);
    if (status != "pending" && status != "done") {
      row.fail(3, "status must be pending or done, not " + row.quoted(3));
    }
    r.status = status == "done" ? JobStatus::done : JobStatus::pending;
    r.seed = row.unsigned_integer(4);
    r.seconds = row.real(5);
    r.grasps = row.integer(6);
    r.evaluations = row.integer(7);
    check_record(row, r);
    out.jobs.push_back({line, r});
  } else if (table == "grasp") {
    out.grasps.push_back({line, parse_grasp(row)});
  } else if (table == "neighbor") {
    NeighbourRecord r{row.id(0), row.id(1), row.id(2), row.id(3), row.real(4)};
    check_record(row, r);
    out.neighbours.push_back({line, r});
  } else if (table == "alignment") {
    AlignmentRecord r{row.id(0), row.id(1), row.id(2), row.id(3),
                      pose_from_rows(row.array(4, std::nullopt, pose_rows_shift, 12))};
    check_record(row, r);
    out.alignments.push_back({line, r});
  } else if (table == "graspdb_meta") {
    if (const auto p = meta_problem(row.text(0), row.text(1))) row.fail_named(p->column, p->reason);
    if (row.text(0) == "schema_version") {
      // Every store version so far exports the same text (the store derives the job digests
      // version 2 adds; version 3's hand digests are not in the text, and an imported store
      // records its hands' digests at its next build), so any of them imports.
      const auto version = parse_int64(row.text(1));
      if (!version || *version < 1 || *version > store_schema_version) {
        row.fail(1, "schema version " + row.quoted(1) + "; this graspdb reads versions 1 to " +
                        std::to_string(store_schema_version));
      }
    } else {
      out.meta.push_back({line, {row.text(0), row.text(1)}});
    }
  }
}

/// Parses one table file (`content` of `file`) into `out`: a header line of the table's
/// column names, then one row a line (a final line feed optional, CRLF accepted).
inline std::size_t parse_table(const CgdbTable& table, const std::string& file,
                               std::string_view content, ParsedCgdbText& out) {
  std::string_view rest = content;
  std::size_t line_number = 0;
  std::set<std::string, std::less<>> ids;
  std::size_t rows = 0;
  out.files[table.name] = file;
  while (!rest.empty()) {
    const std::size_t end = rest.find('\n');
    std::string_view line = rest.substr(0, end);
    rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const auto fields = split_tabs(line);
    const TextFields row(file, table, line_number, fields);
    if (line_number == 1) {
      bool same = fields.size() == table.columns.size();
      for (std::size_t i = 0; same && i < fields.size(); ++i) same = fields[i] == table.columns[i];
      if (!same) {
        row.fail_line("header " + quoted_excerpt(line) + " is not the column names of table '" +
                      table.name + "'");
      }
      continue;
    }
    if (line.empty() && rest.empty()) break;
    if (fields.size() != table.columns.size()) {
      row.fail_line(std::to_string(fields.size()) + " columns, expected " +
                    std::to_string(table.columns.size()));
    }
    if (!ids.insert(std::string(fields[0])).second) row.fail(0, "duplicate id " + row.quoted(0));
    parse_row(table.name, row, out);
    ++rows;
  }
  if (line_number == 0) throw Error(file, "line 1", "empty file: no header line");
  return rows;
}

/// The rules across rows and tables (see `import_cgdb_text`), each failure naming the file,
/// the line and the column.
class CgdbCrossCheck {
 public:
  explicit CgdbCrossCheck(const ParsedCgdbText& p) : p_(p) {}

  void run() {
    const auto hands = ids_of("hand", p_.hands);
    const auto sources = ids_of("grasp_source", p_.sources);
    const auto functions = ids_of("distance_function", p_.functions);
    const auto methods = ids_of("alignment_method", p_.methods);
    const auto models = ids_of("original_model", p_.models);
    const auto scaled = ids_of("scaled_model", p_.scaled);
    unique_names("hand", p_.hands, "hand_name");
    unique_names("grasp_source", p_.sources, "grasp_source_name");
    unique_names("distance_function", p_.functions, "distance_function_name");
    unique_names("alignment_method", p_.methods, "alignment_method_name");
    unique_names("original_model", p_.models, "original_model_name");
    unique_names("scaled_model", p_.scaled, "scaled_model_name");
    same_descriptor_lengths();
    std::set<std::pair<std::int64_t, double>> model_scales;
    for (const auto& [line, s] : p_.scaled) {
      refers("scaled_model", line, 4, "original_model_id", models, s.original_model_id);
      if (!model_scales.insert({s.original_model_id, s.scale}).second) {
        fail("scaled_model", line, 3, "scaled_model_scale",
             "a second scaled model of original model " + std::to_string(s.original_model_id) +
                 " at scale " + number_text(s.scale));
      }
    }
    std::map<std::pair<std::int64_t, std::int64_t>, const TextRow<BuildJobRecord>*> jobs;
    for (const auto& job : p_.jobs) {
      refers("build_job", job.line, 2, "scaled_model_id", scaled, job.record.scaled_model_id);
      refers("build_job", job.line, 3, "hand_id", hands, job.record.hand_id);
      if (!jobs.emplace(std::pair{job.record.scaled_model_id, job.record.hand_id}, &job).second) {
        fail("build_job", job.line, 2, "scaled_model_id",
             "a second job of scaled model " + std::to_string(job.record.scaled_model_id) +
                 " and hand " + std::to_string(job.record.hand_id));
      }
    }
    grasps_match_jobs(hands, sources, scaled, jobs);
    std::set<std::tuple<std::int64_t, std::int64_t, std::int64_t>> neighbour_keys;
    for (const auto& [line, n] : p_.neighbours) {
      refers("neighbor", line, 2, "original_model_id", models, n.original_model_id);
      refers("neighbor", line, 3, "neighbor_original_model_id", models, n.neighbour_original_model_id);
      refers("neighbor", line, 4, "distance_function_id", functions, n.distance_function_id);
      if (!neighbour_keys.insert({n.original_model_id, n.distance_function_id, n.neighbour_original_model_id}).second) {
        fail("neighbor", line, 3, "neighbor_original_model_id",
             "the same neighbour twice for one model and distance function");
      }
    }
    std::set<std::tuple<std::int64_t, std::int64_t, std::int64_t>> alignment_keys;
    for (const auto& [line, a] : p_.alignments) {
      refers("alignment", line, 2, "original_model_id", models, a.original_model_id);
      refers("alignment", line, 3, "alignment_original_model_id", models, a.alignment_original_model_id);
      refers("alignment", line, 4, "alignment_method_id", methods, a.alignment_method_id);
      if (!alignment_keys.insert({a.original_model_id, a.alignment_original_model_id, a.alignment_method_id}).second) {
        fail("alignment", line, 3, "alignment_original_model_id",
             "a second alignment of the same two models by the same method");
      }
    }
  }

 private:
  using Ids = std::map<std::int64_t, std::size_t>;   // id -> line

  [[noreturn]] void fail(const char* table, std::size_t line, std::size_t column_number,
                         const char* column, const std::string& reason) const {
    throw Error(p_.files.at(table),
                "line " + std::to_string(line) + ", column " + std::to_string(column_number) +
                    " (" + column + ")",
                reason);
  }

  template <class Record>
  static Ids ids_of(const char*, const std::vector<TextRow<Record>>& rows) {
    Ids ids;
    for (const auto& row : rows) ids.emplace(row.record.id, row.line);
    return ids;
  }

  template <class Record>
  void unique_names(const char* table, const std::vector<TextRow<Record>>& rows, const char* column) const {
    std::map<std::string, std::size_t> seen;
    for (const auto& [line, r] : rows) {
      const auto [it, fresh] = seen.emplace(r.name, line);
      if (!fresh) {
        fail(table, line, 2, column,
             quoted_excerpt(r.name) + " is also the name on line " + std::to_string(it->second));
      }
    }
  }

  void refers(const char* table, std::size_t line, std::size_t column_number, const char* column,
              const Ids& ids, std::int64_t id) const {
    if (!ids.count(id)) fail(table, line, column_number, column, "refers to no row: " + std::to_string(id));
  }

  void same_descriptor_lengths() const {
    for (const auto& [line, m] : p_.models) {
      const std::size_t expected = p_.models.front().record.descriptor.size();
      if (m.descriptor.size() != expected) {
        fail("original_model", line, 9, "original_model_descriptor",
             std::to_string(m.descriptor.size()) + " values; the first model's descriptor has " +
                 std::to_string(expected));
      }
    }
  }

  void grasps_match_jobs(
      const Ids& hands, const Ids& sources, const Ids& scaled,
      const std::map<std::pair<std::int64_t, std::int64_t>, const TextRow<BuildJobRecord>*>& jobs) const {
    std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> counts;
    // Per hand: the DOF, eigengrasp and joint counts of its first grasp.
    std::map<std::int64_t, std::tuple<std::size_t, std::size_t, std::size_t, std::size_t>> shapes;
    for (const auto& row : p_.grasps) {
      const std::size_t line = row.line;
      const GraspRecord& g = row.record;
      refers("grasp", line, 2, "scaled_model_id", scaled, g.scaled_model_id);
      refers("grasp", line, 3, "hand_id", hands, g.hand_id);
      refers("grasp", line, 4, "grasp_source_id", sources, g.grasp_source_id);
      const auto job = jobs.find({g.scaled_model_id, g.hand_id});
      if (job != jobs.end() && job->second->record.status != JobStatus::done) {
        fail("grasp", line, 2, "scaled_model_id",
             "its build job (" + p_.files.at("build_job") + " line " +
                 std::to_string(job->second->line) + ") is pending: a pending job has no grasps");
      }
      ++counts[{g.scaled_model_id, g.hand_id}];
      const auto shape = std::tuple{g.grasp.pregrasp_dofs.size(), g.grasp.pregrasp_eigen.size(),
                                    g.grasp.grasp_joints.size(), line};
      const auto [it, fresh] = shapes.emplace(g.hand_id, shape);
      if (fresh) continue;
      const std::size_t first_line = std::get<3>(it->second);
      const auto differ = [&](std::size_t column, const char* name, std::size_t have, std::size_t want) {
        if (have == want) return;
        fail("grasp", line, column, name,
             std::to_string(have) + " values; the first grasp of hand " + std::to_string(g.hand_id) +
                 " (line " + std::to_string(first_line) + ") has " + std::to_string(want));
      };
      differ(5, "grasp_pregrasp_joints", g.grasp.pregrasp_dofs.size(), std::get<0>(it->second));
      differ(13, "grasp_pregrasp_eigen", g.grasp.pregrasp_eigen.size(), std::get<1>(it->second));
      differ(16, "grasp_grasp_joint_angles", g.grasp.grasp_joints.size(), std::get<2>(it->second));
    }
    for (const auto& [key, job] : jobs) {
      if (job->record.status != JobStatus::done) continue;
      const auto it = counts.find(key);
      const std::int64_t stored = it == counts.end() ? 0 : it->second;
      if (stored != job->record.grasps) {
        fail("build_job", job->line, 7, "build_job_grasps",
             "the job is done with " + std::to_string(job->record.grasps) + " grasps but " +
                 p_.files.at("grasp") + " holds " + std::to_string(stored) +
                 " of its scaled model and hand");
      }
    }
  }

  const ParsedCgdbText& p_;
};

/// Writes the checked rows into `store` (inside the caller's transaction), keeping ids.
/// A refusal by the store (not expected after the checks) names the row's file and line.
inline void insert_parsed(const ParsedCgdbText& p, SqliteStore& store) {
  const auto each = [&](const char* table, const auto& rows, const auto& insert) {
    for (const auto& row : rows) {
      try {
        insert(row.record);
      } catch (const Error& e) {
        throw Error(p.files.at(table), "line " + std::to_string(row.line), e.reason());
      }
    }
  };
  each("hand", p.hands, [&](const auto& r) { store.insert_hand(r); });
  each("grasp_source", p.sources, [&](const auto& r) { store.insert_grasp_source(r); });
  each("distance_function", p.functions, [&](const auto& r) { store.insert_distance_function(r); });
  each("alignment_method", p.methods, [&](const auto& r) { store.insert_alignment_method(r); });
  each("original_model", p.models, [&](const auto& r) { store.insert_original_model(r); });
  each("scaled_model", p.scaled, [&](const auto& r) { store.insert_scaled_model(r); });
  each("build_job", p.jobs, [&](const auto& r) { store.insert_job(r); });
  each("grasp", p.grasps, [&](const auto& r) { store.insert_grasp(r); });
  each("neighbor", p.neighbours, [&](const auto& r) { store.insert_neighbour(r); });
  each("alignment", p.alignments, [&](const auto& r) { store.insert_alignment(r); });
  each("graspdb_meta", p.meta, [&](const auto& r) { store.set_meta(r.first, r.second); });
}

}  // namespace graspdb::detail
