// The database subcommands over a store file:
//   graspdb stats --db FILE [--json]          the paper's Table I and the build's progress, every
//                                             hand of the store with its recorded digest (marked
//                                             when this graspdb does not know it or it changed)
//                                             (exit 1 with a warning when SQLite finds damage)
//   graspdb export --db FILE --out DIR        CGDB flat text (millimetres, w x y z)
//   graspdb import DIR --db FILE              CGDB flat text into a new (empty) store, all or nothing
//   graspdb merge SHARD... --db FILE          combine shard stores, refusing conflicting rows

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "stats_report.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/database/cgdb_text.hpp"
#include "graspdb/database/merge.hpp"
#include "graspdb/database/sqlite_store.hpp"

namespace graspdb::cli {

namespace {

std::filesystem::path db_argument(const Arguments& args) {
  const auto db = args.value("--db");
  if (!db) throw UsageError("missing --db FILE");
  return *db;
}

}  // namespace

int run_stats(const Words& words) {
  const Arguments args(words, {"--db"}, {});
  args.expect_positionals(0);
  const std::filesystem::path db = db_argument(args);
  const SqliteStore store = SqliteStore::open(db, OpenMode::read_only);
  // SQLite reads every page (quick_check): opening alone reads only the header and schema.
  const std::vector<std::string> damage = store.damage();
  const std::string damaged = damage.empty() ? std::string()
                                             : db.string() + " is damaged: " + damage.front() +
                                                   " (" + std::to_string(damage.size()) +
                                                   " finding(s) of SQLite's quick_check; graspdb check --db " +
                                                   db.string() + " lists every problem)";
  SqliteStore::Counts c;
  std::vector<StoredHand> hands;
  try {
    c = store.counts();
    hands = stored_hands(store, c);
  } catch (const Error&) {
    if (damage.empty()) throw;
    throw Error(db.string(), "", "damaged: " + damage.front() + "; graspdb check --db " +
                                     db.string() + " lists every problem");
  }
  if (args.json()) {
    JsonWriter json;
    json.begin_object();
    json.field("db", db.string()).field("damaged", !damage.empty());
    json.key("damage").begin_array();
    for (const std::string& line : damage) json.value(line);
    json.end_array();
    counts_json(json, c);
    stored_hands_json(json, hands);
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    print_counts(c, db.string(), hands);
  }
  if (damage.empty()) return 0;
  std::fprintf(stderr, "graspdb stats: warning: %s\n", damaged.c_str());
  return 1;
}

int run_export(const Words& words) {
  const Arguments args(words, {"--db", "--out"}, {});
  args.expect_positionals(0);
  const std::filesystem::path db = db_argument(args);
  const auto out = args.value("--out");
  if (!out) throw UsageError("missing --out DIR");
  const SqliteStore store = SqliteStore::open(db, OpenMode::read_only);
  const CgdbTextReport report = export_cgdb_text(store, *out);
  if (args.json()) {
    JsonWriter json;
    json.begin_object();
    json.field("db", db.string()).field("out", *out).field("rows", report.total());
    json.key("tables").begin_object();
    for (const auto& [table, n] : report.rows) json.field(table, n);
    json.end_object();
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("exported %zu rows of %s to %s (CGDB text, millimetres)\n", report.total(),
                db.string().c_str(), out->c_str());
    for (const auto& [table, n] : report.rows) std::printf("  %-20s %zu\n", table.c_str(), n);
  }
  return 0;
}

int run_import(const Words& words) {
  const Arguments args(words, {"--db"}, {});
  args.expect_positionals(1);
  const std::filesystem::path dir = args.positional(0, "DIR");
  const std::filesystem::path db = db_argument(args);
  // A new --db appears only when the whole import succeeded; an existing one must be empty.
  const CgdbTextReport report = import_cgdb_text(dir, db);
  if (args.json()) {
    JsonWriter json;
    json.begin_object();
    json.field("db", db.string()).field("rows", report.total());
    json.key("tables").begin_object();
    for (const auto& [table, n] : report.rows) json.field(table, n);
    json.end_object();
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("imported %zu rows from %s into %s\n", report.total(), dir.string().c_str(),
                db.string().c_str());
  }
  return 0;
}

int run_merge(const Words& words) {
  const Arguments args(words, {"--db"}, {});
  const std::filesystem::path db = db_argument(args);
  if (args.positionals().empty()) throw UsageError("missing SHARD");
  const std::vector<std::filesystem::path> shards(args.positionals().begin(), args.positionals().end());
  // A new --db appears only when the whole merge succeeded; an existing one is rewritten in
  // one transaction or not at all.
  const MergeReport report = merge_stores(shards, db);
  if (args.json()) {
    JsonWriter json;
    json.begin_object();
    json.field("db", db.string()).field("inputs", report.inputs);
    counts_json(json, report.counts);
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("merged %zu shard(s) into ", report.inputs);
    print_counts(report.counts, db.string());
  }
  return 0;
}

}  // namespace graspdb::cli
