// graspdb experiment --db FILE --hand H [--k 5] --out DIR [--models N]
// [--eigengrasp-seconds S] [--ranks 15] [--seed N] [--threads N] [--alignment pca|all|icp]
// [--json]: the paper's leave-one-out experiment (planner/leave_one_out.hpp, Fig. 3). Each
// model of the database in turn (the first N, by id, with --models) is excluded, all its
// scales, and planned for at its graspable size with Zernike, class and unordered neighbours
// and with the eigengrasp planner for S seconds (default 10; 0 leaves it out). Writes to DIR:
//   nth_best_epsilon.csv  columns n, zernike, class, unordered[, eigengrasp]: the epsilon of
//                         the n-th best grasp averaged over the models; a model with fewer
//                         than n grasps counts 0 at rank n
//   planning_time.csv     method, mean_seconds (wall), mean_cpu_seconds, mean_grasps
//   per_model.csv         model, method, grasps, seconds, best_epsilon
//   nth_best_epsilon.svg  the plot, one line per method
// Deterministic by seed, except the eigengrasp baseline where its time budget cuts it short.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "plan_report.hpp"
#include "experiment_report.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/database/store_grasp_source.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/leave_one_out.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace graspdb::cli {

int run_experiment(const Words& words) {
  const Arguments args(words,
                       {"--db", "--hand", "--k", "--out", "--models", "--eigengrasp-seconds",
                        "--ranks", "--seed", "--threads", "--alignment"},
                       {});
  args.expect_positionals(0);
  const auto db = args.value("--db");
  if (!db) throw UsageError("missing --db FILE");
  const auto hand_name = args.value("--hand");
  if (!hand_name) throw UsageError("missing --hand H");
  const auto out = args.value("--out");
  if (!out) throw UsageError("missing --out DIR");
  LeaveOneOutOptions options;
  options.planner.k = static_cast<int>(args.integer<std::int64_t>("--k", 5, 1, 10000));
  options.planner.threads = static_cast<int>(args.integer<std::int64_t>("--threads", 1, 1, 256));
  options.planner.volume = false;  // the experiment ranks by epsilon alone
  options.ranks = static_cast<int>(args.integer<std::int64_t>("--ranks", 15, 1, 1000));
  options.max_models = static_cast<int>(args.integer<std::int64_t>("--models", 0, 0, 100000000));
  options.seed = static_cast<std::uint64_t>(
      args.integer<std::int64_t>("--seed", 0, 0, std::numeric_limits<std::int64_t>::max()));
  options.eigengrasp_seconds = args.number("--eigengrasp-seconds", 10.0);
  if (!(options.eigengrasp_seconds >= 0.0 && std::isfinite(options.eigengrasp_seconds))) {
    throw UsageError("--eigengrasp-seconds must be non-negative");
  }
  options.eigengrasp.threads = options.planner.threads;
  options.planner.alignment = alignment_argument(args);
  if (!is_hand_name(*hand_name)) with_hand(*hand_name, [](const auto&) { return 0; });  // names the known hands

  const SqliteStore store = SqliteStore::open(*db, OpenMode::read_only);
  const StoreGraspSource source(store);
  const std::filesystem::path dir(*out);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir)) throw Error(dir.string(), "", "cannot create the directory");
  const bool progress = !args.json() && isatty(fileno(stderr)) != 0;

  return with_hand(*hand_name, [&](const auto& hand) {
    const LeaveOneOutResult r = leave_one_out(hand, source, options, [&](std::size_t i, std::size_t n, const SourceModel& m) {
      if (progress) std::fprintf(stderr, "\r  model %zu/%zu %-24s", i + 1, n, m.name.c_str());
    });
    if (progress) std::fprintf(stderr, "\n");

    write_experiment_files(dir, r,
                           "Leave-one-out, " + std::string(hand.name()) + ", " +
                               std::to_string(r.models.size()) + " models, k = " +
                               std::to_string(options.planner.k));

    if (args.json()) {
      JsonWriter json;
      json.begin_object();
      json.field("hand", hand.name()).field("db", *db).field("out", dir.string());
      json.field("models", r.models.size()).field("k", options.planner.k).field("ranks", options.ranks);
      json.field("alignment", alignment_mode_name(options.planner.alignment));
      json.field("eigengrasp_seconds", options.eigengrasp_seconds).field("seed", static_cast<std::int64_t>(options.seed));
      json.key("methods").begin_array();
      for (const MethodSummary& m : r.methods) {
        json.begin_object();
        json.field("name", m.name).field("mean_nth_epsilon", m.mean_epsilon);
        json.field("mean_seconds", m.mean_seconds).field("mean_cpu_seconds", m.mean_cpu_seconds);
        json.field("mean_grasps", m.mean_grasps);
        json.end_object();
      }
      json.end_array();
      json.end_object();
      std::printf("%s\n", json.str().c_str());
      return 0;
    }
    std::printf("leave-one-out over %zu models with %.*s (k = %d): files in %s\n", r.models.size(),
                static_cast<int>(hand.name().size()), hand.name().data(), options.planner.k, dir.string().c_str());
    print_experiment_table(r);
    return 0;
  });
}

}  // namespace graspdb::cli
