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
/// Import checks everything before it writes anything, and stops at the first failure with
/// an `Error` naming the file, the line, the column (number and name) and why, quoting the
/// offending text with unprintable bytes as `\xNN`:
/// - the files: each table's file present, no unknown `.txt` table, a header of the
///   table's column names, the table's number of columns on every line;
/// - each field: integers, numbers and brace arrays well formed, with the array lengths of
///   the column (positions 7 values, transforms 12, a centre of mass 3, principal axes 9;
///   the contact columns agree on the number of contacts), ids >= 1 and unique per table;
/// - each row: the rules of `database/record_checks.hpp` (printable text, finite numbers
///   within their domains, proper rotations, a pending job without results, ...);
/// - the CGDB's own position columns and graspdb's transform columns describe the same pose
///   (to 1e-9 m and 1e-9 per quaternion component, sign free): an edit of one alone is
///   refused, never silently overwritten by the other;
/// - across rows: every reference resolves; names are unique per table, and so are a
///   model's scales, a (scaled model, hand)'s job, a model's neighbours under one function
///   and an alignment per (model, model, method); every model's descriptor has the same
///   length, and every grasp of one hand the same numbers of DOFs, eigengrasp amplitudes and
///   joints; a pending job's scaled model and hand have no grasps, and a done job's
///   `build_job_grasps` is the number of grasps of its scaled model and hand (so a resumed
///   build never runs a job twice; grasps without a job, a CGDB's own, are free);
/// - `graspdb_meta`'s `schema_version`, when present, is one this graspdb reads (1 to the
///   store's; the text is the same for all of them).
///
/// The `hand_digest` table (schema version 3) is not part of the text: an imported store has
/// no hand digests, and its next build records those of the hands it builds with.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/detail/cgdb_text_format.hpp"
#include "graspdb/database/detail/cgdb_text_import.hpp"
#include "graspdb/database/detail/field_text.hpp"
#include "graspdb/database/detail/sqlite.hpp"
#include "graspdb/database/detail/sqlite_schema.hpp"
#include "graspdb/database/new_store.hpp"
#include "graspdb/database/records.hpp"
#include "graspdb/database/sqlite_store.hpp"

namespace graspdb {

/// Rows written or read per table, in the format's table order.
struct CgdbTextReport {
  std::vector<std::pair<std::string, std::size_t>> rows;
  std::size_t total() const noexcept {
    std::size_t n = 0;
    for (const auto& r : rows) n += r.second;
    return n;
  }
};

/// One table's text: `table` (`hand`, `grasp`, ...), the name its errors carry (the file's
/// path, `<table>.txt` in memory) and its content.
struct CgdbTextFile {
  std::string table;
  std::string source;
  std::string content;
};

/// `store` as CGDB text, one file per table in the format's order (`source` is
/// `<table>.txt`). Throws `Error` when a text value holds a tab or line break.
inline std::vector<CgdbTextFile> format_cgdb_text(const SqliteStore& store) {
  using detail::TextLine;
  std::vector<CgdbTextFile> files;
  for (const detail::CgdbTable& table : detail::cgdb_tables()) {
    const std::string f = std::string(table.name) + ".txt";
    std::string out;
    for (std::size_t i = 0; i < table.columns.size(); ++i) {
      out += (i ? "\t" : "");
      out += table.columns[i];
    }
    out += '\n';
    const auto emit = [&](TextLine& line) {
      out += line.str();
      out += '\n';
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
    files.push_back({table.name, f, std::move(out)});
  }
  return files;
}

namespace detail {

inline void require_empty_store(const SqliteStore& store) {
  const SqliteStore::Counts c = store.counts();
  if (c.original_models || c.hands || c.grasps || c.jobs_done || c.jobs_pending ||
      !store.grasp_sources().empty() || !store.distance_functions().empty() ||
      !store.alignment_methods().empty()) {
    throw Error(store.path().string(), "", "import needs an empty store");
  }
}

inline std::size_t text_rows(const std::string& content) {
  std::size_t lines = 0;
  for (const char c : content) lines += c == '\n';
  if (!content.empty() && content.back() != '\n') ++lines;
  return lines == 0 ? 0 : lines - 1;
}

}  // namespace detail

/// Writes `store` as CGDB text files into `dir` (created if missing; existing table files
/// are overwritten). Throws `Error` when a file cannot be written or a text value holds a
/// tab or line break.
inline CgdbTextReport export_cgdb_text(const SqliteStore& store, const std::filesystem::path& dir) {
  std::vector<CgdbTextFile> files;
  try {
    files = format_cgdb_text(store);
  } catch (const Error& e) {
    for (const detail::CgdbTable& t : detail::cgdb_tables()) {
      if (e.input() == std::string(t.name) + ".txt") throw Error((dir / e.input()).string(), e.location(), e.reason());
    }
    throw;
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw Error(dir.string(), "", "cannot create the directory");
  CgdbTextReport report;
  for (const CgdbTextFile& file : files) {
    const std::filesystem::path path = dir / file.source;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << file.content;
    out.close();
    if (!out) throw Error(path.string(), "", "cannot write");
    report.rows.emplace_back(file.table, detail::text_rows(file.content));
  }
  return report;
}

/// The table files of the CGDB text in `dir`. Throws `Error` for a missing directory, a
/// missing or unreadable table file, or a `.txt` file that is no table of the format.
inline std::vector<CgdbTextFile> read_cgdb_text(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw Error(dir.string(), "", "no such directory");
  std::set<std::string> known;
  for (const detail::CgdbTable& t : detail::cgdb_tables()) known.insert(std::string(t.name) + ".txt");
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string file_name = entry.path().filename().string();
    if (entry.path().extension() == ".txt" && !known.count(file_name)) {
      throw Error(entry.path().string(), "",
                  "unknown table " + detail::quoted_excerpt(entry.path().stem().string()));
    }
  }
  std::vector<CgdbTextFile> files;
  for (const detail::CgdbTable& table : detail::cgdb_tables()) {
    const std::filesystem::path file = dir / (std::string(table.name) + ".txt");
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(file.string(), "", "missing or unreadable table file");
    std::ostringstream s;
    s << in.rdbuf();
    files.push_back({table.name, file.string(), s.str()});
  }
  return files;
}

/// Imports CGDB text (every table's file, in any order) into `store`, which must be empty
/// (no models, hands, sources, functions, grasps or jobs), keeping every id. Checks every
/// value and every rule across rows (see the file comment) before it writes anything; all
/// or nothing: on any `Error` the store is left as it was.
inline CgdbTextReport import_cgdb_text(std::span<const CgdbTextFile> files, SqliteStore& store) {
  detail::require_empty_store(store);
  detail::ParsedCgdbText parsed;
  CgdbTextReport report;
  for (const detail::CgdbTable& table : detail::cgdb_tables()) {
    const CgdbTextFile* file = nullptr;
    for (const CgdbTextFile& f : files) {
      if (f.table == table.name) file = &f;
    }
    if (!file) throw Error(std::string(table.name) + ".txt", "", "missing table file");
    report.rows.emplace_back(table.name, detail::parse_table(table, file->source, file->content, parsed));
  }
  detail::CgdbCrossCheck(parsed).run();
  detail::SqliteAtomic atomic(store.connection());
  detail::insert_parsed(parsed, store);
  atomic.commit();
  return report;
}

/// Imports the CGDB text in `dir` into `store` (see the overload on files).
inline CgdbTextReport import_cgdb_text(const std::filesystem::path& dir, SqliteStore& store) {
  const std::vector<CgdbTextFile> files = read_cgdb_text(dir);
  return import_cgdb_text(files, store);
}

/// Imports the CGDB text in `dir` into the store file `db`: into a new store when `db` does
/// not exist (built beside it and moved into place only on success, `create_store_file`),
/// else into the existing store, which must be empty. On any `Error` `db` is left as it
/// was: absent if it was absent.
inline CgdbTextReport import_cgdb_text(const std::filesystem::path& dir,
                                       const std::filesystem::path& db) {
  const std::vector<CgdbTextFile> files = read_cgdb_text(dir);
  CgdbTextReport report;
  if (store_file_exists(db)) {
    // Checked read-only first: a refused target is not even opened for writing.
    detail::require_empty_store(SqliteStore::open(db, OpenMode::read_only));
    SqliteStore store = SqliteStore::open(db, OpenMode::read_write);
    report = import_cgdb_text(files, store);
  } else {
    create_store_file(db, [&](SqliteStore& store) { report = import_cgdb_text(files, store); });
  }
  return report;
}

}  // namespace graspdb
