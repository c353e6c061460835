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
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "svg_plot.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/database/store_grasp_source.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/leave_one_out.hpp"

namespace graspdb::cli {

namespace {

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  if (!out) throw Error(path.string(), "", "cannot be written");
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

}  // namespace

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
  const std::string alignment = args.value("--alignment").value_or("pca");
  if (alignment == "pca") {
    options.planner.alignment = AlignmentMode::pca;
  } else if (alignment == "all") {
    options.planner.alignment = AlignmentMode::pca_all_candidates;
  } else if (alignment == "icp") {
    options.planner.alignment = AlignmentMode::pca_icp;
  } else {
    throw UsageError("--alignment must be pca, all or icp, got '" + alignment + "'");
  }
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

    std::string csv = "n";
    for (const MethodSummary& m : r.methods) csv += "," + m.name;
    csv += "\n";
    for (int n = 0; n < options.ranks; ++n) {
      csv += std::to_string(n + 1);
      for (const MethodSummary& m : r.methods) csv += "," + number(m.mean_epsilon[static_cast<std::size_t>(n)]);
      csv += "\n";
    }
    write_file(dir / "nth_best_epsilon.csv", csv);
    std::string times = "method,mean_seconds,mean_cpu_seconds,mean_grasps\n";
    for (const MethodSummary& m : r.methods) {
      times += m.name + "," + number(m.mean_seconds) + "," + number(m.mean_cpu_seconds) + "," + number(m.mean_grasps) + "\n";
    }
    write_file(dir / "planning_time.csv", times);
    std::string per_model = "model,method,grasps,seconds,best_epsilon\n";
    for (const HeldOutModel& h : r.models) {
      for (std::size_t m = 0; m < r.methods.size(); ++m) {
        per_model += h.name + "," + r.methods[m].name + "," + std::to_string(h.found[m]) + "," +
                     number(h.seconds[m]) + "," + number(h.epsilons[m].empty() ? 0.0 : h.epsilons[m].front()) + "\n";
      }
    }
    write_file(dir / "per_model.csv", per_model);
    std::vector<PlotSeries> series;
    for (const MethodSummary& m : r.methods) series.push_back({m.name, m.mean_epsilon});
    write_file(dir / "nth_best_epsilon.svg",
               line_plot_svg("Leave-one-out, " + std::string(hand.name()) + ", " + std::to_string(r.models.size()) +
                                 " models, k = " + std::to_string(options.planner.k),
                             "n (rank of the grasp)", "mean epsilon of the n-th best grasp", series));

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
    std::printf("  %-11s %9s %9s %8s  %s\n", "method", "wall_s", "cpu_s", "grasps", "mean epsilon of the n-th best, n = 1..");
    for (const MethodSummary& m : r.methods) {
      std::printf("  %-11s %9.3f %9.3f %8.2f ", m.name.c_str(), m.mean_seconds, m.mean_cpu_seconds, m.mean_grasps);
      for (std::size_t n = 0; n < m.mean_epsilon.size() && n < 10; ++n) std::printf(" %.3f", m.mean_epsilon[n]);
      std::printf("\n");
    }
    return 0;
  });
}

}  // namespace graspdb::cli
