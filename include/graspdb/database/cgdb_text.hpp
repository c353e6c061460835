#pragma once
/// \file
/// The CGDB flat-text exchange format: one tab-separated file per table (`hand.txt`,
/// `grasp_source.txt`, `distance_function.txt`, `alignment_method.txt`, `original_model.txt`,
/// `scaled_model.txt`, `build_job.txt`, `grasp.txt`, `neighbor.txt`, `alignment.txt`,
/// `graspdb_meta.txt`), each a header line of the SQLite store's column names and one line
/// per row, in id order. Arrays keep the CGDB's brace encodings (`{0,tx,ty,tz,qw,qx,qy,qz}`
/// positions, `{5,q0,...}` joints); values are in GraspIt!'s units: millimetres for every
/// length (positions, translations, contacts, radii, centres of mass, and the grasping
/// rescale, which maps file units to mm), `w x y z` quaternions, radians for joints;
/// everything else (rotations, normals, friction, qualities, descriptors) as stored.
///
/// Exactness: a length x (m) is written as the digits of x's shortest round-trip decimal
/// with the decimal exponent moved by 3 (so the text is exactly 1000 times that decimal),
/// and read by moving the exponent back before one correctly rounded conversion, so
/// export then import reproduces every double bit-exactly (and every id). A reader that
/// parses the mm value and divides by 1000 gets the same value, or one ulp off.
///
/// Import is all or nothing (one transaction) into an empty store; a missing file, an
/// unknown `.txt` table, a wrong header, a wrong column count, a malformed number or array,
/// a duplicate id or a dangling reference is an `Error` naming the file, the line and why.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/detail/field_text.hpp"
#include "graspdb/database/detail/sqlite.hpp"
#include "graspdb/database/detail/sqlite_schema.hpp"
#include "graspdb/database/records.hpp"
#include "graspdb/database/sqlite_store.hpp"

namespace graspdb {

/// Rows written or read per table, in `cgdb_text_tables` order.
struct CgdbTextReport {
  std::vector<std::pair<std::string, std::size_t>> rows;
  std::size_t total() const noexcept {
    std::size_t n = 0;
    for (const auto& r : rows) n += r.second;
    return n;
  }
};

namespace detail {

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
      throw Error(file, "value '" + std::string(value) + "'", "holds a tab or line break");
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
inline int mm(std::size_t) { return mm_shift; }
/// Rows [R | t]: the translation entries (3, 7, 11) are lengths.
inline int pose_rows_shift(std::size_t i) { return i % 4 == 3 ? mm_shift : 0; }
/// A CGDB position tx, ty, tz, qw, qx, qy, qz: the first three are lengths.
inline int position_shift(std::size_t i) { return i < 3 ? mm_shift : 0; }

/// One parsed input line, with the context for its errors.
class TextFields {
 public:
  TextFields(std::string file, std::size_t line, std::vector<std::string_view> fields)
      : file_(std::move(file)), line_(line), fields_(std::move(fields)) {}

  [[noreturn]] void fail(std::size_t column, const std::string& reason) const {
    throw Error(file_, "line " + std::to_string(line_) + ", column " + std::to_string(column + 1),
                reason);
  }
  [[noreturn]] void fail_line(const std::string& reason) const {
    throw Error(file_, "line " + std::to_string(line_), reason);
  }
  std::string text(std::size_t i) const { return std::string(fields_[i]); }
  std::int64_t integer(std::size_t i) const {
    const auto v = parse_int64(fields_[i]);
    if (!v) fail(i, "not an integer: '" + text(i) + "'");
    return *v;
  }
  std::uint64_t unsigned_integer(std::size_t i) const {
    const auto v = parse_uint64(fields_[i]);
    if (!v) fail(i, "not an unsigned integer: '" + text(i) + "'");
    return *v;
  }
  double real(std::size_t i, int shift = 0) const {
    const auto v = parse_shifted(fields_[i], shift);
    if (!v) fail(i, "not a number: '" + text(i) + "'");
    return *v;
  }
  std::vector<double> array(std::size_t i, std::optional<int> code,
                            const std::function<int(std::size_t)>& shift_of,
                            std::size_t expected = 0) const {
    const auto elements = brace_elements(fields_[i]);
    std::size_t first = code ? 1 : 0;
    if (!elements || elements->size() < first ||
        (code && parse_int64((*elements)[0]) != std::optional<std::int64_t>(*code))) {
      fail(i, "malformed array '" + text(i) + "'");
    }
    std::vector<double> values;
    for (std::size_t k = first; k < elements->size(); ++k) {
      const auto v = parse_shifted((*elements)[k], -shift_of(k - first));
      if (!v) fail(i, "malformed number '" + std::string((*elements)[k]) + "' in array");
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
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }

 private:
  std::string file_;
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

inline void write_text_file(const std::filesystem::path& file, const std::string& content) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << content;
  out.close();
  if (!out) throw Error(file.string(), "", "cannot write");
}

inline std::string read_text_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw Error(file.string(), "", "missing or unreadable table file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace detail

/// Writes `store` as CGDB text files into `dir` (created if missing; existing table files
/// are overwritten). Throws `Error` when a file cannot be written or a text value holds a
/// tab or line break.
inline CgdbTextReport export_cgdb_text(const SqliteStore& store, const std::filesystem::path& dir) {
  using detail::TextLine;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw Error(dir.string(), "", "cannot create the directory");
  CgdbTextReport report;
  for (const detail::CgdbTable& table : detail::cgdb_tables()) {
    const std::filesystem::path file = dir / (std::string(table.name) + ".txt");
    const std::string f = file.string();
    std::string out;
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
      out += (i ? "\t" : "");
      out += table.columns[i];
    }
    out += '\n';
    std::size_t rows = 0;
    const auto emit = [&](TextLine& line) {
      out += line.str();
      out += '\n';
      ++rows;
    };
    const std::string_view name = table.name;
    if (name == "hand") {
      for (const HandRecord& r : store.hands()) {
        TextLine l;
        emit(l.integer(r.id).text(r.name, f));
      }
    } else if (name == "grasp_source") {
      for (const GraspSourceRecord& r : store.grasp_sources()) {
        TextLine l;
        emit(l.integer(r.id).text(r.name, f).text(r.description, f));
      }
    } else if (name == "distance_function") {
      for (const DistanceFunctionRecord& r : store.distance_functions()) {
        TextLine l;
        emit(l.integer(r.id).text(r.name, f).text(r.description, f));
      }
    } else if (name == "alignment_method") {
      for (const AlignmentMethodRecord& r : store.alignment_methods()) {
        TextLine l;
        emit(l.integer(r.id).text(r.name, f));
      }
    } else if (name == "original_model") {
      for (const OriginalModelRecord& r : store.original_models()) {
        TextLine l;
        l.integer(r.id).text(r.name, f).text(r.geometry_path, f);
        l.text(detail::tags_text(r.label), f);
        l.real(r.rescale, detail::mm_shift).real(r.approximate_radius, detail::mm_shift);
        l.array(std::span<const double>(r.center_of_mass.data(), 3), detail::mm_shift);
        l.array(detail::matrix_rows(r.principal_axes)).array(r.descriptor);
        emit(l);
      }
    } else if (name == "scaled_model") {
      for (const ScaledModelRecord& r : store.scaled_models()) {
        TextLine l;
        l.integer(r.id).text(r.name, f).real(r.scale).integer(r.original_model_id);
        emit(l.real(r.approximate_radius, detail::mm_shift));
      }
    } else if (name == "build_job") {
      for (const BuildJobRecord& r : store.jobs()) {
        TextLine l;
        l.integer(r.id).integer(r.scaled_model_id).integer(r.hand_id);
        l.text(detail::status_text(r.status), f).text(std::to_string(r.seed), f);
        emit(l.real(r.seconds).integer(r.grasps).integer(r.evaluations));
      }
    } else if (name == "grasp") {
      for (const GraspRecord& r : store.all_grasps()) {
        const Grasp& g = r.grasp;
        const detail::ContactColumns c = detail::contact_columns(g.contacts);
        TextLine l;
        l.integer(r.id).integer(r.scaled_model_id).integer(r.hand_id).integer(r.grasp_source_id);
        l.array(g.pregrasp_dofs, detail::pose_dof_code, detail::no_shift);
        l.array(detail::pose_position(g.pregrasp_pose), detail::space_complete_code, detail::position_shift);
        l.array(g.grasp_dofs, detail::pose_dof_code, detail::no_shift);
        l.array(detail::pose_position(g.grasp_pose), detail::space_complete_code, detail::position_shift);
        l.array(c.points, detail::mm_shift);
        l.real(g.epsilon).real(g.volume).real(g.energy);
        l.array(g.pregrasp_eigen);
        l.array(detail::pose_rows(g.pregrasp_pose), std::nullopt, detail::pose_rows_shift);
        l.array(detail::pose_rows(g.grasp_pose), std::nullopt, detail::pose_rows_shift);
        l.array(g.grasp_joints).array(c.normals).array(c.mus).array(c.links).array(c.frames);
        emit(l);
      }
    } else if (name == "neighbor") {
      for (const NeighbourRecord& r : store.all_neighbours()) {
        TextLine l;
        l.integer(r.id).integer(r.original_model_id).integer(r.neighbour_original_model_id);
        emit(l.integer(r.distance_function_id).real(r.distance));
      }
    } else if (name == "alignment") {
      for (const AlignmentRecord& r : store.alignments()) {
        TextLine l;
        l.integer(r.id).integer(r.original_model_id).integer(r.alignment_original_model_id);
        l.integer(r.alignment_method_id);
        emit(l.array(detail::pose_rows(r.alignment), std::nullopt, detail::pose_rows_shift));
      }
    } else if (name == "graspdb_meta") {
      for (const auto& [key, value] : store.meta_entries()) {
        TextLine l;
        emit(l.text(key, f).text(value, f));
      }
    }
    detail::write_text_file(file, out);
    report.rows.emplace_back(table.name, rows);
  }
  return report;
}

/// Reads the CGDB text files in `dir` into `store`, which must be empty (no models, hands,
/// grasps or jobs), keeping every id. All or nothing: on any `Error` (see the file comment)
/// the store is left as it was.
inline CgdbTextReport import_cgdb_text(const std::filesystem::path& dir, SqliteStore& store) {
  if (!std::filesystem::is_directory(dir)) throw Error(dir.string(), "", "no such directory");
  std::set<std::string> known;
  for (const detail::CgdbTable& t : detail::cgdb_tables()) known.insert(std::string(t.name) + ".txt");
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string file_name = entry.path().filename().string();
    if (entry.path().extension() == ".txt" && !known.count(file_name)) {
      throw Error(entry.path().string(), "", "unknown table '" + entry.path().stem().string() + "'");
    }
  }
  {
    const SqliteStore::Counts c = store.counts();
    if (c.original_models || c.hands || c.grasps || c.jobs_done || c.jobs_pending ||
        !store.grasp_sources().empty() || !store.distance_functions().empty()) {
      throw Error(store.path().string(), "", "import needs an empty store");
    }
  }
  CgdbTextReport report;
  detail::SqliteAtomic atomic(store.connection());
  for (const detail::CgdbTable& table : detail::cgdb_tables()) {
    const std::filesystem::path file = dir / (std::string(table.name) + ".txt");
    const std::string f = file.string();
    const std::string content = detail::read_text_file(file);
    std::string_view rest = content;
    std::size_t line_number = 0;
    std::set<std::string> ids;
    std::size_t rows = 0;
    const std::string_view name = table.name;
    while (!rest.empty()) {
      const std::size_t end = rest.find('\n');
      std::string_view line = rest.substr(0, end);
      rest = end == std::string_view::npos ? std::string_view() : rest.substr(end + 1);
      ++line_number;
      if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
      const auto fields = detail::split_tabs(line);
      const detail::TextFields row(f, line_number, fields);
      if (line_number == 1) {
        bool same = fields.size() == table.columns.size();
        for (std::size_t i = 0; same && i < fields.size(); ++i) same = fields[i] == table.columns[i];
        if (!same) row.fail_line("header is not the column names of table '" + std::string(name) + "'");
        continue;
      }
      if (line.empty() && rest.empty()) break;
      if (fields.size() != table.columns.size()) {
        row.fail_line(std::to_string(fields.size()) + " columns, expected " +
                      std::to_string(table.columns.size()));
      }
      if (!ids.insert(std::string(fields[0])).second) row.fail(0, "duplicate id '" + row.text(0) + "'");
      try {
        if (name == "hand") {
          store.insert_hand({row.integer(0), row.text(1)});
        } else if (name == "grasp_source") {
          store.insert_grasp_source({row.integer(0), row.text(1), row.text(2)});
        } else if (name == "distance_function") {
          store.insert_distance_function({row.integer(0), row.text(1), row.text(2)});
        } else if (name == "alignment_method") {
          store.insert_alignment_method({row.integer(0), row.text(1)});
        } else if (name == "original_model") {
          OriginalModelRecord r;
          r.id = row.integer(0);
          r.name = row.text(1);
          r.geometry_path = row.text(2);
          const auto tags = detail::parse_tags(fields[3]);
          if (!tags) row.fail(3, "malformed tags '" + row.text(3) + "'");
          r.label = *tags;
          r.rescale = row.real(4, -detail::mm_shift);
          r.approximate_radius = row.real(5, -detail::mm_shift);
          const auto com = row.array(6, detail::mm_shift, 3);
          r.center_of_mass = Vec3(com[0], com[1], com[2]);
          r.principal_axes = detail::matrix_from_rows(row.array(7, 0, 9));
          r.descriptor = row.array(8);
          store.insert_original_model(r);
        } else if (name == "scaled_model") {
          store.insert_scaled_model({row.integer(0), row.integer(3), row.text(1), row.real(2),
                                     row.real(4, -detail::mm_shift)});
        } else if (name == "build_job") {
          BuildJobRecord r;
          r.id = row.integer(0);
          r.scaled_model_id = row.integer(1);
          r.hand_id = row.integer(2);
          const std::string status = row.text(3);
          if (status != "pending" && status != "done") row.fail(3, "status must be pending or done");
          r.status = status == "done" ? JobStatus::done : JobStatus::pending;
          r.seed = row.unsigned_integer(4);
          r.seconds = row.real(5);
          r.grasps = row.integer(6);
          r.evaluations = row.integer(7);
          store.insert_job(r);
        } else if (name == "grasp") {
          GraspRecord r;
          r.id = row.integer(0);
          r.scaled_model_id = row.integer(1);
          r.hand_id = row.integer(2);
          r.grasp_source_id = row.integer(3);
          Grasp& g = r.grasp;
          g.pregrasp_dofs = row.array(4, detail::pose_dof_code, detail::no_shift);
          row.array(5, detail::space_complete_code, detail::position_shift, 7);
          g.grasp_dofs = row.array(6, detail::pose_dof_code, detail::no_shift);
          row.array(7, detail::space_complete_code, detail::position_shift, 7);
          const auto points = row.array(8, detail::mm_shift);
          g.epsilon = row.real(9);
          g.volume = row.real(10);
          g.energy = row.real(11);
          g.pregrasp_eigen = row.array(12);
          g.pregrasp_pose = detail::pose_from_rows(row.array(13, std::nullopt, detail::pose_rows_shift, 12));
          g.grasp_pose = detail::pose_from_rows(row.array(14, std::nullopt, detail::pose_rows_shift, 12));
          g.grasp_joints = row.array(15);
          const auto normals = row.array(16);
          const auto mus = row.array(17);
          const auto links = row.array(18);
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
            c.link = static_cast<int>(links[i]);
            c.frame = detail::matrix_from_rows(std::span<const double>(frames).subspan(9 * i, 9));
            g.contacts.push_back(c);
          }
          store.insert_grasp(r);
        } else if (name == "neighbor") {
          store.insert_neighbour({row.integer(0), row.integer(1), row.integer(2), row.integer(3), row.real(4)});
        } else if (name == "alignment") {
          store.insert_alignment({row.integer(0), row.integer(1), row.integer(2), row.integer(3),
                                  detail::pose_from_rows(row.array(4, std::nullopt, detail::pose_rows_shift, 12))});
        } else if (name == "graspdb_meta") {
          if (row.text(0) == "schema_version") {
            if (row.text(1) != std::to_string(SqliteStore::schema_version)) {
              row.fail(1, "schema version " + row.text(1) + "; this graspdb reads version " +
                              std::to_string(SqliteStore::schema_version));
            }
          } else {
            store.set_meta(row.text(0), row.text(1));
          }
        }
      } catch (const Error& e) {
        if (e.input() == f) throw;
        row.fail_line(e.reason());
      }
      ++rows;
    }
    if (line_number == 0) detail::TextFields(f, 1, {}).fail_line("empty file: no header line");
    report.rows.emplace_back(table.name, rows);
  }
  atomic.commit();
  return report;
}

}  // namespace graspdb
