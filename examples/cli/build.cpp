// graspdb build --models DIR --db FILE [--hands barrett-metal,barrett-rubber,human]
// [--scales 0.75,1,1.25,1.5] [--grasps 15] [--time-limit S] [--threads N] [--seed N]
// [--shard I/N] [--json]: builds the grasp database of the models in DIR into FILE, or resumes
// the build FILE holds (database/builder.hpp). Progress on stderr: a progress bar with counts,
// rate and ETA when stderr is a terminal, one log line per finished job otherwise.
//
// One build at a time per database: a second build into a file another build is using exits at
// once with status 1 and one line naming the holder ("in use by another build (pid N on HOST
// since TIME)"). A hand or scale listed twice is a usage error (status 2).
//
// Signals: SIGINT or SIGTERM stops taking jobs, lets the running ones finish and commit, closes
// the database and exits with status 130; a second signal exits at once (the running jobs stay
// pending: the database is consistent at every moment). Run the same command again to resume.

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "json.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/database/builder.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace graspdb::cli {

namespace {

volatile std::sig_atomic_t stop_signal = 0;

extern "C" void on_stop_signal(int) {
  if (stop_signal != 0) _exit(130);
  stop_signal = 1;
  static constexpr char message[] =
      "\ngraspdb build: stopping after the running jobs (signal again to quit now)\n";
  const ssize_t ignored = write(STDERR_FILENO, message, sizeof message - 1);
  (void)ignored;
}

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

std::string duration(double seconds) {
  if (!std::isfinite(seconds)) return "--";
  const auto s = static_cast<long long>(std::llround(seconds));
  char buffer[48];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof buffer, "%lldh%02lldm", s / 3600, (s / 60) % 60);
  } else if (s >= 60) {
    std::snprintf(buffer, sizeof buffer, "%lldm%02llds", s / 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof buffer, "%llds", s);
  }
  return buffer;
}

/// Progress on stderr: a bar redrawn in place on a terminal, a line per job otherwise.
class ProgressReport final : public BuildObserver {
 public:
  explicit ProgressReport(bool terminal) : terminal_(terminal) {}

  void prepared(std::size_t models, std::size_t jobs, std::size_t pending) override {
    std::fprintf(stderr, "graspdb build: %zu models, %zu jobs in the database, %zu to run here\n",
                 models, jobs, pending);
  }

  void job_started(const BuildJob&, const BuildProgress& p) override {
    if (terminal_) bar(p);
  }

  void job_finished(const BuildJob& job, const JobOutcome& o, const BuildProgress& p) override {
    if (terminal_) {
      bar(p);
      return;
    }
    std::fprintf(stderr,
                 "job %zu/%zu: %s x%s %s: %lld grasps in %.1f s (%s, best epsilon %.4g); "
                 "%.3g jobs/s, ETA %s\n",
                 p.done, p.total, job.model.c_str(), scale_text(job.scale).c_str(), job.hand.c_str(),
                 static_cast<long long>(o.grasps), o.seconds, planner_status_name(o.status),
                 o.best_epsilon, p.rate, duration(p.eta).c_str());
  }

  bool stop_requested() override { return stop_signal != 0; }

  void finish() {
    if (terminal_ && drawn_) std::fprintf(stderr, "\n");
  }

 private:
  void bar(const BuildProgress& p) {
    constexpr int width = 30;
    const double fraction = p.total == 0 ? 1.0 : static_cast<double>(p.done) / static_cast<double>(p.total);
    const int filled = static_cast<int>(fraction * width);
    std::string cells(static_cast<std::size_t>(filled), '#');
    cells.resize(width, '.');
    std::fprintf(stderr, "\r[%s] %zu/%zu jobs, %zu running, %lld grasps, %.3g jobs/min, ETA %s   ",
                 cells.c_str(), p.done, p.total, p.running, static_cast<long long>(p.grasps),
                 60.0 * p.rate, duration(p.eta).c_str());
    std::fflush(stderr);
    drawn_ = true;
  }

  bool terminal_;
  bool drawn_ = false;
};

}  // namespace

int run_build(const Words& words) {
  const Arguments args(words,
                       {"--models", "--db", "--hands", "--scales", "--grasps", "--time-limit",
                        "--threads", "--seed", "--shard"},
                       {});
  args.expect_positionals(0);
  const auto models = args.value("--models");
  if (!models) throw UsageError("missing --models DIR");
  const auto db = args.value("--db");
  if (!db) throw UsageError("missing --db FILE");

  BuildOptions options;
  options.models = *models;
  if (auto hands = args.list("--hands")) {
    for (std::size_t i = 0; i < hands->size(); ++i) {
      if (std::find(hands->begin(), hands->begin() + static_cast<std::ptrdiff_t>(i), (*hands)[i]) !=
          hands->begin() + static_cast<std::ptrdiff_t>(i)) {
        throw UsageError("--hands lists '" + (*hands)[i] + "' twice");
      }
    }
    options.hands = std::move(*hands);
  }
  if (auto scales = args.number_list("--scales")) {
    for (std::size_t i = 0; i < scales->size(); ++i) {
      const double scale = (*scales)[i];
      if (!(scale > 0.0)) {
        throw UsageError("--scales takes comma-separated positive numbers, got '" +
                         scale_text(scale) + "'");
      }
      if (std::find(scales->begin(), scales->begin() + static_cast<std::ptrdiff_t>(i), scale) !=
          scales->begin() + static_cast<std::ptrdiff_t>(i)) {
        throw UsageError("--scales lists " + scale_text(scale) + " twice");
      }
    }
    options.scales = std::move(*scales);
  }
  options.grasps = args.integer<int>("--grasps", 15, 1, 100000);
  options.time_limit = args.number("--time-limit", 1200.0);
  if (!(options.time_limit > 0.0)) throw UsageError("--time-limit must be positive");
  options.threads = args.integer<int>("--threads", 0, 0, 256);
  options.seed = args.integer<std::uint64_t>("--seed", 1, 0, std::numeric_limits<std::int64_t>::max());
  if (const auto shard = args.value("--shard")) {
    try {
      options.shard = parse_shard(*shard);
    } catch (const Error& e) {
      throw UsageError("--shard: " + e.reason() + ", got '" + *shard + "'");
    }
  }

  check_build_options(options);  // before the database file is created
  install_stop_handlers();
  ProgressReport report(isatty(fileno(stderr)) != 0);
  BuildSummary summary;
  {
    SqliteStore store = SqliteStore::open(*db, OpenMode::create);
    try {
      summary = build_database(options, store, report);
    } catch (...) {
      report.finish();
      throw;
    }
  }
  report.finish();
  if (args.json()) {
    JsonWriter json;
    json.begin_object();
    json.field("db", *db);
    json.field("shard", std::to_string(options.shard.index) + "/" + std::to_string(options.shard.count));
    json.field("jobs_run", summary.jobs_run).field("jobs_done", summary.jobs_done);
    json.field("jobs_pending", summary.jobs_pending).field("grasps", summary.grasps);
    json.field("grasps_run", summary.grasps_run).field("seconds", summary.seconds);
    json.field("interrupted", summary.interrupted);
    json.end_object();
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("%s: ran %zu jobs (%lld grasps) in %.1f s; database: %zu jobs done, %zu pending, "
                "%lld grasps%s\n",
                db->c_str(), summary.jobs_run, static_cast<long long>(summary.grasps_run),
                summary.seconds, summary.jobs_done, summary.jobs_pending,
                static_cast<long long>(summary.grasps),
                summary.interrupted ? " (interrupted: run again to resume)" : "");
  }
  return summary.interrupted ? 130 : 0;
}

}  // namespace graspdb::cli
