// graspdb check --db FILE [--json]: every promise of a store checked against the file
// (database/store_check.hpp): SQLite's integrity check, the schema, every row and job
// invariant, and each done job's content digest. Exit 0 with an "ok" line when sound; exit 1
// with one line per problem on stdout (check, table, row id, column, what is wrong) and a
// one-line summary on stderr otherwise.

#include <cstdio>
#include <filesystem>
#include <string>

#include "arguments.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/database/store_check.hpp"

namespace graspdb::cli {

int run_check(const Words& words) {
  const Arguments args(words, {"--db"}, {});
  args.expect_positionals(0);
  const auto db_flag = args.value("--db");
  if (!db_flag) throw UsageError("missing --db FILE");
  const std::filesystem::path db = *db_flag;
  const SqliteStore store = SqliteStore::open(db, OpenMode::read_only);
  const StoreCheck check = check_store(store);
  if (args.json()) {
    JsonWriter json;
    json.begin_object();
    json.field("db", db.string()).field("ok", check.sound());
    json.field("schema_version", check.schema_version).field("grasps", check.grasps);
    json.field("jobs", check.jobs).field("digests_checked", check.digests_checked);
    json.key("notes").begin_array();
    for (const std::string& note : check.notes) json.value(note);
    json.end_array();
    json.key("problems").begin_array();
    for (const StoreProblem& p : check.problems) {
      json.begin_object();
      json.field("check", p.check).field("table", p.table).field("row", p.row);
      json.field("column", p.column).field("message", p.message);
      json.end_object();
    }
    json.end_array();
    json.field("truncated", check.truncated);
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else if (check.sound()) {
    std::printf("%s: ok (schema version %d; %lld grasps, %lld jobs, %lld digests checked)\n",
                db.string().c_str(), check.schema_version, static_cast<long long>(check.grasps),
                static_cast<long long>(check.jobs), static_cast<long long>(check.digests_checked));
  } else {
    std::printf("%s: %zu problem(s)%s\n", db.string().c_str(), check.problems.size(),
                check.truncated ? " (more not listed)" : "");
    for (const StoreProblem& p : check.problems) {
      std::string where = p.table.empty() ? std::string("file") : p.table;
      if (p.row != 0) where += " row " + std::to_string(p.row);
      if (!p.column.empty()) where += " " + p.column;
      std::printf("  %s: %s: %s\n", p.check.c_str(), where.c_str(), p.message.c_str());
    }
  }
  if (!args.json()) {
    for (const std::string& note : check.notes) std::printf("  note: %s\n", note.c_str());
  }
  if (check.sound()) return 0;
  std::fprintf(stderr, "graspdb check: %s: %zu problem(s)%s\n", db.string().c_str(),
               check.problems.size(), args.json() ? "" : " (listed on stdout)");
  return 1;
}

}  // namespace graspdb::cli
