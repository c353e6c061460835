// The whole database pipeline (issue 6): generate N models of the labelled set, build the
// database for the hands at the scales (database/builder.hpp, the paper's 15 grasps per job),
// and report jobs per hour, grasps per hour, the per-job time per hand (wall and CPU), how
// many jobs hit the time limit, and the extrapolation to the paper's 7,256 scaled models x 3
// hands (Goldfeder et al. 2009: about a month on six computers) on this machine.
//
//   pipeline_database [--models N] [--hands a,b,c] [--scales 0.75,1,1.25,1.5] [--grasps 15]
//                     [--time-limit S] [--threads N] [--seed N] [--out FILE] [--keep DIR]
//
// With --threads 1 (the default) one job runs at a time, so the process CPU time between a
// job's start and end is that job's: the figure load on a shared machine does not dilute.
// The extrapolation to C cores assumes jobs scale linearly across cores (they share nothing
// but the writer, which takes well under 1 % of a job). --keep DIR keeps the models and the
// database there instead of a temporary directory.

#include <time.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "graspdb/database/builder.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/dataset/model_directory.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace {

using namespace graspdb;
namespace fs = std::filesystem;

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

std::vector<std::string> split(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream s(text);
  for (std::string item; std::getline(s, item, ',');) out.push_back(item);
  return out;
}

struct JobRow {
  std::string model, hand;
  double scale = 1.0;
  std::int64_t grasps = 0;
  double seconds = 0.0;
  double cpu = 0.0;
  bool time_limit = false;
};

class Recorder final : public BuildObserver {
 public:
  explicit Recorder(bool attribute_cpu) : attribute_cpu_(attribute_cpu) {}
  void job_started(const BuildJob& job, const BuildProgress&) override { started_[job.job_id] = cpu_seconds(); }
  void job_finished(const BuildJob& job, const JobOutcome& o, const BuildProgress& p) override {
    JobRow r{job.model, job.hand, job.scale, o.grasps, o.seconds,
             attribute_cpu_ ? cpu_seconds() - started_.at(job.job_id) : NAN,
             o.status == PlannerStatus::time_limit};
    rows.push_back(r);
    std::fprintf(stderr, "  %3zu/%zu %-5s x%-4s %-14s %2lld grasps %7.1f s wall %7.1f s cpu%s\n", p.done,
                 p.total, r.model.c_str(), scale_text(r.scale).c_str(), r.hand.c_str(),
                 static_cast<long long>(r.grasps), r.seconds, r.cpu, r.time_limit ? "  (time limit)" : "");
  }
  std::vector<JobRow> rows;

 private:
  bool attribute_cpu_;
  std::map<std::int64_t, double> started_;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

std::string num(double x) {
  if (!std::isfinite(x)) return "null";
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, x);
  return std::string(b, r.ptr);
}

}  // namespace

int main(int argc, char** argv) {
  int model_count = 6;
  BuildOptions options;
  options.threads = 1;
  options.time_limit = 120.0;
  std::string out = GRASPDB_RESULTS_DIR "/database_pipeline.json";
  std::string keep;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "%s needs a value\n", flag.c_str());
      return 2;
    }
    const std::string value = argv[++i];
    if (flag == "--models") model_count = std::atoi(value.c_str());
    else if (flag == "--hands") options.hands = split(value);
    else if (flag == "--scales") {
      options.scales.clear();
      for (const std::string& s : split(value)) options.scales.push_back(std::atof(s.c_str()));
    } else if (flag == "--grasps") options.grasps = std::atoi(value.c_str());
    else if (flag == "--time-limit") options.time_limit = std::atof(value.c_str());
    else if (flag == "--threads") options.threads = std::atoi(value.c_str());
    else if (flag == "--seed") options.seed = std::strtoull(value.c_str(), nullptr, 10);
    else if (flag == "--out") out = value;
    else if (flag == "--keep") keep = value;
    else {
      std::fprintf(stderr, "unknown flag %s\n", flag.c_str());
      return 2;
    }
  }
  if (model_count < 1) {
    std::fprintf(stderr, "--models must be at least 1\n");
    return 2;
  }
  const fs::path dir = keep.empty() ? fs::temp_directory_path() / "graspdb_pipeline_database" : fs::path(keep);
  fs::remove_all(dir);
  std::vector<std::uint32_t> ids(static_cast<std::size_t>(model_count));
  for (std::size_t id = 0; id < ids.size(); ++id) ids[id] = static_cast<std::uint32_t>(id);
  write_object_set(dir / "models", ids, 1);
  options.models = dir / "models";

  std::fprintf(stderr, "pipeline_database: %d models x %zu scales x %zu hands, %d grasps per job, "
               "time limit %g s, %d threads\n", model_count, options.scales.size(), options.hands.size(),
               options.grasps, options.time_limit, options.threads);
  Recorder recorder(options.threads == 1);
  const double cpu0 = cpu_seconds();
  BuildSummary summary;
  {
    auto store = SqliteStore::open(dir / "database.sqlite", OpenMode::create);
    summary = build_database(options, store, recorder);
  }
  const double cpu = cpu_seconds() - cpu0;
  double job_wall = 0.0, job_cpu = 0.0;
  std::int64_t grasps = 0;
  int limited = 0;
  std::map<std::string, std::vector<JobRow>> per_hand;
  for (const JobRow& r : recorder.rows) {
    job_wall += r.seconds;
    job_cpu += r.cpu;
    grasps += r.grasps;
    limited += r.time_limit ? 1 : 0;
    per_hand[r.hand].push_back(r);
  }
  const double jobs = static_cast<double>(recorder.rows.size());
  const double wall_hours = summary.seconds / 3600.0;
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  // Paper: 7,256 scaled models x 3 hands; about a month (30 days) on 6 computers.
  constexpr double paper_jobs = 7256.0 * 3.0;
  constexpr double paper_machine_hours = 30.0 * 24.0 * 6.0;
  // Per job per hand: the mean CPU (or wall, without CPU attribution) time of that hand's jobs;
  // the paper's job mix is one job per hand per scaled model.
  double paper_cpu_seconds = 0.0;
  std::ostringstream hands_json;
  std::printf("%-15s %5s %8s %10s %10s %10s %10s %7s\n", "hand", "jobs", "grasps", "wall mean", "wall med",
              "cpu mean", "cpu med", "limit");
  bool first = true;
  for (const auto& [hand, rows] : per_hand) {
    std::vector<double> wall, cpus;
    std::int64_t g = 0;
    int lim = 0;
    for (const JobRow& r : rows) {
      wall.push_back(r.seconds);
      cpus.push_back(r.cpu);
      g += r.grasps;
      lim += r.time_limit ? 1 : 0;
    }
    const double per_job = std::isfinite(mean(cpus)) ? mean(cpus) : mean(wall);
    paper_cpu_seconds += 7256.0 * per_job;
    std::printf("%-15s %5zu %8lld %9.2fs %9.2fs %9.2fs %9.2fs %7d\n", hand.c_str(), rows.size(),
                static_cast<long long>(g), mean(wall), median(wall), mean(cpus), median(cpus), lim);
    hands_json << (first ? "" : ",") << "\n  \"" << hand << "\":{\"jobs\":" << rows.size() << ",\"grasps\":" << g
               << ",\"wall_mean_s\":" << num(mean(wall)) << ",\"wall_median_s\":" << num(median(wall))
               << ",\"cpu_mean_s\":" << num(mean(cpus)) << ",\"cpu_median_s\":" << num(median(cpus))
               << ",\"time_limit_jobs\":" << lim << "}";
    first = false;
  }
  const double jobs_per_hour = wall_hours > 0.0 ? jobs / wall_hours : 0.0;
  const double grasps_per_hour = wall_hours > 0.0 ? static_cast<double>(grasps) / wall_hours : 0.0;
  const double core_hours = paper_cpu_seconds / 3600.0;
  const double hours_here = core_hours / cores;
  std::printf("\n%zu jobs, %lld grasps in %.1f s wall (%.1f s CPU): %.1f jobs/hour, %.0f grasps/hour wall\n",
              recorder.rows.size(), static_cast<long long>(grasps), summary.seconds, cpu, jobs_per_hour,
              grasps_per_hour);
  std::printf("%d of %zu jobs hit the %g s time limit\n", limited, recorder.rows.size(), options.time_limit);
  std::printf("paper's build (%g jobs): %.0f core-hours at these per-job times = %.1f days on this %d-core "
              "machine (paper: ~%g machine-hours, 30 days on 6 computers)\n",
              paper_jobs, core_hours, hours_here / 24.0, cores, paper_machine_hours);

  std::ostringstream json;
  json << "{\n\"benchmark\":\"pipeline_database\",\n\"models\":" << model_count << ",\"scales\":[";
  for (std::size_t i = 0; i < options.scales.size(); ++i) json << (i ? "," : "") << num(options.scales[i]);
  json << "],\"hands\":[";
  for (std::size_t i = 0; i < options.hands.size(); ++i) json << (i ? "," : "") << "\"" << options.hands[i] << "\"";
  json << "],\"grasps_per_job\":" << options.grasps << ",\"time_limit_s\":" << num(options.time_limit)
       << ",\"threads\":" << options.threads << ",\"seed\":" << options.seed << ",\n\"jobs\":" << recorder.rows.size()
       << ",\"grasps\":" << grasps << ",\"wall_s\":" << num(summary.seconds) << ",\"cpu_s\":" << num(cpu)
       << ",\"job_wall_sum_s\":" << num(job_wall) << ",\"job_cpu_sum_s\":" << num(job_cpu)
       << ",\"time_limit_jobs\":" << limited << ",\n\"jobs_per_hour\":" << num(jobs_per_hour)
       << ",\"grasps_per_hour\":" << num(grasps_per_hour) << ",\n\"per_hand\":{" << hands_json.str()
       << "},\n\"extrapolation\":{\"paper_jobs\":" << paper_jobs << ",\"core_hours\":" << num(core_hours)
       << ",\"cores_here\":" << cores << ",\"days_here\":" << num(hours_here / 24.0)
       << ",\"paper_machine_hours\":" << paper_machine_hours
       << ",\"note\":\"per-job CPU time of each hand times 7,256 scaled models, over this machine's cores; "
          "assumes linear scaling across cores\"}\n}\n";
  std::ofstream(out) << json.str();
  std::printf("wrote %s\n", out.c_str());
  if (keep.empty()) fs::remove_all(dir);
  return 0;
}
