// The SQLite store's costs on this machine's disk (files under the system temp directory):
// storing one finished build job (`complete_job`: 15 grasps of 4 contacts + the done mark in
// one WAL transaction), reading one (scaled model, hand)'s 15 grasps (a different pair each
// call, as the database planner asks), and the CGDB text export and import per row.
// Counters: grasps/s or rows/s.

#include <benchmark/benchmark.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <unistd.h>

#include "graspdb/database/cgdb_text.hpp"
#include "graspdb/database/sqlite_store.hpp"

namespace {

using namespace graspdb;

// `prefix` then `i` (GCC 12 warns falsely on `"m" + std::to_string(i)`).
std::string numbered(const char* prefix, long long i) {
  std::string out = prefix;
  out += std::to_string(i);
  return out;
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   numbered("graspdb_bench_store_", ::getpid());
  std::filesystem::create_directories(dir);
  return dir / name;
}

void remove_store(const std::filesystem::path& file) {
  for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(file.string() + suffix);
}

double draw(std::uint64_t& s) {
  s = s * 6364136223846793005ull + 1442695040888963407ull;
  return static_cast<double>(s >> 11) * 0x1.0p-53;
}

Grasp grasp(std::uint64_t& s, const std::string& hand) {
  Grasp g;
  g.hand = hand;
  g.pregrasp_pose.linear() = Quat(draw(s), draw(s), draw(s), draw(s)).normalized().toRotationMatrix();
  g.pregrasp_pose.translation() = Vec3(draw(s), draw(s), draw(s)) * 0.1;
  g.grasp_pose = g.pregrasp_pose;
  g.pregrasp_dofs = {draw(s), draw(s), draw(s), draw(s)};
  g.pregrasp_eigen = {draw(s), draw(s)};
  g.grasp_dofs = g.pregrasp_dofs;
  g.grasp_joints = {draw(s), draw(s), draw(s), draw(s), draw(s), draw(s), draw(s)};
  for (int i = 0; i < 4; ++i) {
    g.contacts.push_back(make_contact(Vec3(draw(s), draw(s), draw(s)) * 0.05,
                                      Vec3(draw(s) - 0.5, draw(s) - 0.5, draw(s) - 0.5), 1.0, i));
  }
  g.epsilon = draw(s) * 0.3;
  g.volume = draw(s) * 0.01;
  g.energy = -30 * g.epsilon - 100 * g.volume;
  return g;
}

// A store of `models` models x 4 scales and hands "a", "b"; `grasps` grasps per job done for
// the first `done` scaled models (all when negative). Returns the pending job ids.
std::vector<std::int64_t> fill(SqliteStore& store, int models, int grasps, int done = -1) {
  std::uint64_t s = 7;
  auto t = store.transaction();
  const auto source = store.ensure_grasp_source("EIGENGRASPS", "");
  const auto a = store.ensure_hand("a");
  const auto b = store.ensure_hand("b");
  std::vector<std::int64_t> pending;
  int scaled_count = 0;
  for (int m = 0; m < models; ++m) {
    OriginalModelRecord r;
    r.name = numbered("m", m);
    r.geometry_path = r.name + ".off";
    r.label = {numbered("c", m % 20)};
    r.approximate_radius = 0.05;
    r.descriptor.assign(121, 0.5);
    const auto id = store.insert_original_model(r);
    for (double scale : {0.75, 1.0, 1.25, 1.5}) {
      const auto sid = store.insert_scaled_model({0, id, r.name + numbered("_", static_cast<long long>(scale * 100)), scale, 0.05 * scale});
      for (auto hand : {a, b}) {
        const auto job = store.insert_job({0, sid, hand, JobStatus::pending, 1, 0, 0, 0});
        if (done >= 0 && scaled_count >= done) {
          pending.push_back(job);
          continue;
        }
        std::vector<GraspRecord> gs;
        for (int g = 0; g < grasps; ++g) gs.push_back({0, 0, 0, source, grasp(s, hand == a ? "a" : "b")});
        store.complete_job(job, 1.0, 100, gs);
      }
      ++scaled_count;
    }
  }
  t.commit();
  return pending;
}

void BM_CompleteJobOf15Grasps(benchmark::State& state) {
  const auto file = scratch("complete.sqlite");
  remove_store(file);
  SqliteStore store = SqliteStore::open(file, OpenMode::create);
  const std::vector<std::int64_t> jobs = fill(store, 1000, 15, 0);
  std::uint64_t s = 11;
  std::vector<GraspRecord> batch;
  for (int g = 0; g < 15; ++g) batch.push_back({0, 0, 0, 1, grasp(s, "")});
  std::size_t next = 0;
  for (auto _ : state) {
    if (next == jobs.size()) {
      state.SkipWithError("out of pending jobs");
      break;
    }
    store.complete_job(jobs[next++], 1.0, 1000, batch);
  }
  state.counters["grasps_per_s"] =
      benchmark::Counter(15.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  remove_store(file);
}
BENCHMARK(BM_CompleteJobOf15Grasps)->Iterations(4000)->Unit(benchmark::kMicrosecond);

void BM_GraspsOfModelAndHand(benchmark::State& state) {
  const auto file = scratch("query.sqlite");
  remove_store(file);
  SqliteStore store = SqliteStore::open(file, OpenMode::create);
  fill(store, static_cast<int>(state.range(0)), 15);
  const auto scaled = store.scaled_models();
  const auto hands = store.hands();
  std::uint64_t s = 3;
  std::size_t grasps = 0;
  for (auto _ : state) {
    const auto& sm = scaled[static_cast<std::size_t>(draw(s) * static_cast<double>(scaled.size()))];
    const auto result = store.grasps(sm.id, hands[static_cast<std::size_t>(draw(s) * 2.0)].id);
    grasps += result.size();
    benchmark::DoNotOptimize(result.data());
  }
  state.counters["grasps_per_s"] =
      benchmark::Counter(static_cast<double>(grasps), benchmark::Counter::kIsRate);
  state.counters["store_grasps"] = static_cast<double>(scaled.size() * 2 * 15);
  remove_store(file);
}
BENCHMARK(BM_GraspsOfModelAndHand)->Arg(100)->Arg(1000)->Unit(benchmark::kMicrosecond);

void BM_ExportCgdbText(benchmark::State& state) {
  const auto file = scratch("export.sqlite");
  remove_store(file);
  SqliteStore store = SqliteStore::open(file, OpenMode::create);
  fill(store, 100, 15);
  std::size_t rows = 0;
  for (auto _ : state) rows += export_cgdb_text(store, scratch("export_text")).total();
  state.counters["rows_per_s"] = benchmark::Counter(static_cast<double>(rows), benchmark::Counter::kIsRate);
  state.counters["rows"] = static_cast<double>(rows / state.iterations());
  remove_store(file);
}
BENCHMARK(BM_ExportCgdbText)->Unit(benchmark::kMillisecond);

void BM_ImportCgdbText(benchmark::State& state) {
  const auto file = scratch("import_source.sqlite");
  remove_store(file);
  {
    SqliteStore store = SqliteStore::open(file, OpenMode::create);
    fill(store, 100, 15);
    export_cgdb_text(store, scratch("import_text"));
  }
  std::size_t rows = 0;
  const auto target = scratch("import.sqlite");
  for (auto _ : state) {
    state.PauseTiming();
    remove_store(target);
    SqliteStore store = SqliteStore::open(target, OpenMode::create);
    state.ResumeTiming();
    rows += import_cgdb_text(scratch("import_text"), store).total();
  }
  state.counters["rows_per_s"] = benchmark::Counter(static_cast<double>(rows), benchmark::Counter::kIsRate);
  state.counters["rows"] = static_cast<double>(rows / state.iterations());
  remove_store(file);
  remove_store(target);
}
BENCHMARK(BM_ImportCgdbText)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
