// graspdb demo [--data DIR] [--out DIR] [--hands H,...] [--scales S,...] [--grasps N]
// [--eigengrasp-seconds S] [--threads N] [--json]: the main job, end to end, in a few minutes
// on a 2-core machine (the flags shrink it, for the tests).
//   1. the bundled real meshes: mass properties and collision trees;
//   2. a small labelled object set (two models each of box, cylinder, sphere and mug, plus a
//      held-out mug the database never sees), written to OUT/models and OUT/held-out;
//   3. the grasp database of the set for the three hands at the paper's four scales, 5 grasps
//      per job (OUT/demo.db, resumed when it is already there) and its Table I;
//   4. the database-backed planner grasping the held-out mug with each hand (Zernike
//      neighbours), its best grasps;
//   5. the leave-one-out experiment over the database with the first hand (the rubber Barrett
//      hand unless --hands leaves it out), the eigengrasp planner given 3 s per model: the
//      n-th best epsilon per method as CSV and as an SVG plot in OUT/experiment.
// OUT defaults to ./graspdb-demo. The database stays for `graspdb plan`, `stats`, `export`.

#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "experiment_report.hpp"
#include "view_page.hpp"
#include "json.hpp"
#include "mesh_report.hpp"
#include "plan_report.hpp"
#include "stats_report.hpp"
#include "graspdb/core/error.hpp"
#include "graspdb/database/builder.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/database/store_grasp_source.hpp"
#include "graspdb/dataset/label.hpp"
#include "graspdb/dataset/model_directory.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/database_planner.hpp"
#include "graspdb/planner/leave_one_out.hpp"
#include "graspdb/planner/neighbour_policy.hpp"
#include "graspdb/precompiled_hands.hpp"
#include "graspdb/shape/zernike.hpp"

namespace graspdb::cli {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// The database's models: ids 0, 1, 2, 8 of the generated set are a box, a cylinder, a
/// sphere and a mug (a model's category is its id modulo 17), and 17, 18, 19, 25 a second of
/// each; 42 is a third mug, held out.
constexpr std::array<std::uint32_t, 8> demo_model_ids{0, 1, 2, 8, 17, 18, 19, 25};
constexpr std::uint32_t held_out_id = 42;
constexpr std::uint64_t demo_seed = 1;

std::vector<std::filesystem::path> bundled_meshes(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw Error(dir.string(), "", "is not a directory (pass --data DIR)");
  }
  std::vector<std::filesystem::path> meshes;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file() && mesh_format_from_extension(entry.path())) {
      meshes.push_back(entry.path());
    }
  }
  std::sort(meshes.begin(), meshes.end());
  if (meshes.empty()) throw Error(dir.string(), "", "holds no mesh files");
  return meshes;
}

/// The bundled data: the source tree's when it is there, else the installed copy.
std::filesystem::path default_data_dir() {
  const std::filesystem::path source = GRASPDB_EXAMPLES_DATA_DIR;
  return std::filesystem::is_directory(source) ? source
                                               : std::filesystem::path(GRASPDB_INSTALLED_DATA_DIR);
}

/// Stage 1: every bundled mesh's mass properties and collision tree, and the time they took.
void report_bundled_meshes(const std::filesystem::path& data, bool as_json, JsonWriter& json) {
  json.key("meshes").begin_array();
  if (!as_json) {
    std::printf("1. bundled meshes (%s)\n", data.string().c_str());
    std::printf("  %-18s %8s %9s %6s %12s %10s %6s %8s\n", "mesh", "vertices", "triangles",
                "closed", "volume", "approx_r", "depth", "ms");
  }
  for (const auto& path : bundled_meshes(data)) {
    const auto start = Clock::now();
    const Object object = load_object(path);
    const TriMesh& mesh = object.mesh();
    const MassProperties& props = object.properties();
    const double ms = 1e3 * seconds_since(start);
    const std::string name = path.filename().string();
    if (as_json) {
      json.begin_object().field("mesh", name);
      write_mass_properties(json, mesh, props);
      json.field("tree_nodes", object.tree().nodes().size())
          .field("tree_depth", object.tree().depth())
          .field("milliseconds", ms)
          .end_object();
    } else {
      std::printf("  %-18s %8zu %9zu %6s %12.6g %10.6g %6d %8.2f\n", name.c_str(),
                  mesh.vertices.size(), mesh.triangles.size(), props.watertight ? "yes" : "no",
                  props.volume, props.approximate_radius, object.tree().depth(), ms);
    }
  }
  json.end_array();
}

/// One line per finished job on stderr (a progress line when stderr is a terminal).
class DemoBuildLog final : public BuildObserver {
 public:
  explicit DemoBuildLog(bool quiet) : quiet_(quiet), terminal_(isatty(fileno(stderr)) != 0) {}
  void job_finished(const BuildJob& job, const JobOutcome& o, const BuildProgress& p) override {
    if (quiet_) return;
    std::fprintf(stderr, terminal_ ? "\r  job %zu/%zu %-8s x%-5.3g %-15s %2lld grasps %6.1f s   "
                                   : "  job %zu/%zu %s x%.3g %s: %lld grasps in %.1f s\n",
                 p.done, p.total, job.model.c_str(), job.scale, job.hand.c_str(),
                 static_cast<long long>(o.grasps), o.seconds);
    if (terminal_ && p.done == p.total) std::fprintf(stderr, "\n");
  }

 private:
  bool quiet_;
  bool terminal_;
};

/// The demo's settings, from its flags.
struct DemoSettings {
  std::filesystem::path data;
  std::filesystem::path out;
  bool as_json = false;
  /// Database build settings (models in OUT/models).
  BuildOptions build;
  /// Threads of the planners in stages 4 and 5.
  int planning_threads = 2;
  /// The eigengrasp baseline's time per model in the leave-one-out experiment (s).
  double eigengrasp_seconds = 3.0;
};

DemoSettings parse_demo_arguments(const Words& words) {
  const Arguments args(words,
                       {"--data", "--out", "--hands", "--scales", "--grasps",
                        "--eigengrasp-seconds", "--threads"},
                       {});
  args.expect_positionals(0);
  DemoSettings settings;
  settings.data = args.value("--data").value_or(default_data_dir().string());
  settings.out = args.value("--out").value_or("graspdb-demo");
  settings.as_json = args.json();
  const int threads = static_cast<int>(args.integer<std::int64_t>("--threads", 0, 0, 256));
  BuildOptions& build = settings.build;
  build.models = settings.out / "models";
  build.hands = args.list("--hands").value_or(
      std::vector<std::string>{"barrett-rubber", "barrett-metal", "human"});
  if (auto scales = args.number_list("--scales")) build.scales = std::move(*scales);
  build.grasps = static_cast<int>(args.integer<std::int64_t>("--grasps", 5, 1, 1000));
  build.time_limit = 60.0;
  build.threads = threads;
  build.seed = demo_seed;
  settings.planning_threads = threads == 0 ? 2 : threads;
  settings.eigengrasp_seconds = args.number("--eigengrasp-seconds", 3.0);
  if (!(settings.eigengrasp_seconds >= 0.0)) {
    throw UsageError("--eigengrasp-seconds must be non-negative");
  }
  return settings;
}

/// Stage 2: the labelled set in OUT/models and the held-out model in OUT/held-out; returns
/// the held-out model's record.
ObjectModel write_demo_object_sets(const DemoSettings& settings) {
  const std::vector<ObjectModel> set =
      write_object_set(settings.out / "models", demo_model_ids, demo_seed);
  const std::vector<ObjectModel> held =
      write_object_set(settings.out / "held-out", std::array{held_out_id}, demo_seed);
  const ObjectModel& held_model = held.front();
  check_build_options(settings.build);
  if (!settings.as_json) {
    std::printf("\n2. labelled object set: %zu models in %s, held out: %s (%s)\n",
                set.size(), (settings.out / "models").string().c_str(),
                model_file_name(held_model.id).c_str(), format_label(held_model.label).c_str());
  }
  return held_model;
}

/// Stage 3: builds (or resumes) OUT/demo.db and reports its Table I; returns its path.
std::filesystem::path build_demo_database(const DemoSettings& settings, JsonWriter& json) {
  const BuildOptions& build = settings.build;
  const std::filesystem::path db = settings.out / "demo.db";
  if (!settings.as_json) {
    std::printf("\n3. grasp database %s: %zu hands x %zu scales, %d grasps per job\n",
                db.string().c_str(), build.hands.size(), build.scales.size(), build.grasps);
  }
  std::fflush(stdout);
  const auto build_start = Clock::now();
  BuildSummary summary;
  {
    SqliteStore store = SqliteStore::open(db, OpenMode::create);
    DemoBuildLog log(settings.as_json);
    summary = build_database(build, store, log);
  }
  const double build_seconds = seconds_since(build_start);
  const SqliteStore store = SqliteStore::open(db, OpenMode::read_only);
  const SqliteStore::Counts counts = store.counts();
  // Viewer pages need three.js (Debian's libjs-three) in the build; without it the demo says so.
  const std::optional<ViewerAssets> assets = built_viewer_assets();
  const std::filesystem::path pages = settings.out / "pages";
  const std::filesystem::path page = pages / "database.html";
  if (assets) {
    std::error_code ec;
    std::filesystem::create_directories(pages, ec);
    if (!std::filesystem::is_directory(pages)) throw Error(pages.string(), "", "cannot create the directory");
    write_view_page(page.string(), viewer_page_html(database_scene(db.string(), std::nullopt, std::nullopt), *assets));
  }
  json.key("database").begin_object().field("file", db.string());
  counts_json(json, counts);
  json.field("jobs_run", summary.jobs_run).field("build_seconds", build_seconds);
  if (assets) json.field("page", page.string());
  json.end_object();
  if (!settings.as_json) {
    std::printf("  %zu jobs run in %.1f s; Table I:\n", summary.jobs_run, build_seconds);
    print_counts(counts, db.string());
    std::printf(assets ? "  page: %s\n" : "  no viewer pages: %s was built without three.js (Debian's libjs-three)\n",
                assets ? page.string().c_str() : "graspdb");
  }
  return db;
}

/// Stage 4: the database planner on the held-out model with each hand, Zernike neighbours.
void plan_held_out_model(const DemoSettings& settings, const StoreGraspSource& source,
                         const ObjectModel& held_model, JsonWriter& json) {
  const Object held_object(
      load_mesh(settings.out / "held-out" / model_file_name(held_model.id)),
      model_file_name(held_model.id));
  NeighbourQuery query;
  query.approximate_radius = held_object.approximate_radius();
  query.descriptor = zernike_descriptor(held_object);
  DatabasePlannerOptions planning;
  planning.threads = settings.planning_threads;
  planning.max_results = 15;
  if (!settings.as_json) {
    std::printf("\n4. database planner on the held-out %s (Zernike neighbours, k = %d)\n",
                held_model.family.c_str(), planning.k);
  }
  std::fflush(stdout);
  json.key("plans").begin_array();
  for (const std::string& hand_name : settings.build.hands) {
    with_hand(hand_name, [&](const auto& hand) {
      const DatabasePlanResult r =
          plan_from_database(hand, held_object, source, query, ByZernike{}, planning);
      json.begin_object().field("hand", hand_name);
      plan_statistics_json(json, r, source.models());
      json.field("best_epsilon", r.grasps.empty() ? 0.0 : r.grasps.front().grasp.epsilon);
      const std::filesystem::path page = settings.out / "pages" / ("plan_" + hand_name + ".html");
      const std::optional<ViewerAssets> assets = built_viewer_assets();
      if (assets && !r.grasps.empty()) {
        const std::string title = "held-out " + held_model.family + ", " + hand_name;
        write_view_page(page.string(), viewer_page_html(database_plan_scene(hand, title, held_object.name(),
                                                                            held_object.mesh(), r),
                                                        *assets));
        json.field("page", page.string());
      }
      json.end_object();
      if (!settings.as_json) {
        std::printf("  %s: %zu grasps (%d kept of %d transfers) in %.3f s\n", hand_name.c_str(),
                    r.grasps.size(), r.kept, r.transfers, r.seconds);
        print_plan_table(r, source.models(), 3);
        if (assets && !r.grasps.empty()) std::printf("  page: %s\n", page.string().c_str());
      }
      return 0;
    });
  }
  json.end_array();
}

/// Stage 5: the leave-one-out experiment with the first hand, files in OUT/experiment.
void run_demo_experiment(const DemoSettings& settings, const StoreGraspSource& source,
                         JsonWriter& json) {
  const std::filesystem::path experiment = settings.out / "experiment";
  std::error_code ec;
  std::filesystem::create_directories(experiment, ec);
  if (!std::filesystem::is_directory(experiment)) {
    throw Error(experiment.string(), "", "cannot create the directory");
  }
  LeaveOneOutOptions loo;
  loo.planner.threads = settings.planning_threads;
  loo.planner.volume = false;
  loo.ranks = 10;
  loo.eigengrasp_seconds = settings.eigengrasp_seconds;
  loo.eigengrasp.threads = settings.planning_threads;
  const std::string& loo_hand = settings.build.hands.front();
  if (!settings.as_json) {
    std::printf("\n5. leave-one-out experiment, %s, %zu models (eigengrasp planner: %.3g s each)\n",
                loo_hand.c_str(), source.models().size(), loo.eigengrasp_seconds);
  }
  std::fflush(stdout);
  with_hand(loo_hand, [&](const auto& hand) {
    const LeaveOneOutResult r = leave_one_out(hand, source, loo);
    write_experiment_files(experiment, r,
                           "Leave-one-out, " + loo_hand + ", " + std::to_string(r.models.size()) +
                               " models, k = " + std::to_string(loo.planner.k));
    json.key("experiment").begin_object().field("hand", loo_hand).field("out", experiment.string());
    json.key("methods").begin_array();
    for (const MethodSummary& m : r.methods) {
      json.begin_object().field("name", m.name).field("mean_nth_epsilon", m.mean_epsilon);
      json.field("mean_seconds", m.mean_seconds).end_object();
    }
    json.end_array().end_object();
    if (!settings.as_json) {
      print_experiment_table(r);
      std::printf("  plot: %s\n", (experiment / "nth_best_epsilon.svg").string().c_str());
    }
    return 0;
  });
}

}  // namespace

int run_demo(const Words& words) {
  const DemoSettings settings = parse_demo_arguments(words);
  const auto start = Clock::now();
  JsonWriter json;
  json.begin_object();
  report_bundled_meshes(settings.data, settings.as_json, json);
  const ObjectModel held_model = write_demo_object_sets(settings);
  const std::filesystem::path db = build_demo_database(settings, json);
  const SqliteStore store = SqliteStore::open(db, OpenMode::read_only);
  const StoreGraspSource source(store);
  plan_held_out_model(settings, source, held_model, json);
  run_demo_experiment(settings, source, json);

  const double total = seconds_since(start);
  json.field("seconds", total).end_object();
  if (settings.as_json) {
    std::printf("%s\n", json.str().c_str());
  } else {
    std::printf("\ndemo finished in %.1f s; files in %s\n", total, settings.out.string().c_str());
  }
  return 0;
}

}  // namespace graspdb::cli
