#pragma once
/// \file
/// The resumable batch builder behind `graspdb build` (Goldfeder et al., ICRA 2009, section
/// III: every model at four scales, the eigengrasp planner run for each hand until 15
/// form-closure grasps or a time limit). `build_database(options, store, observer)`:
///
/// - First run on an empty store: prepares every model of the directory
///   (`database/prepared_model.hpp`) before anything is written, so a malformed model aborts the
///   build with an error naming its file; then, in ONE transaction, inserts the original
///   models (rescale, radius, centre, axes, Zernike descriptor), their scaled versions, the
///   hands, the grasp source EIGENGRASPS, the neighbour tables (ZERNIKE: the `neighbours`
///   nearest by descriptor distance; PSB: the other models of the same finest class, nearest
///   by descriptor distance first, at most `neighbours`), the meta values (`model_root`, the
///   absolute models directory, and the build settings under `build.*`) and a pending job for
///   every (scaled model, hand): all jobs, every shard's; a shard only runs its own.
/// - A later run checks that the models directory, its files (names, paths, an FNV-1a digest
///   of their bytes) and the settings that shape the grasps (seed, grasps per job, time
///   limit, planner options, graspable range) are those of the first run, and throws `Error`
///   saying which differs otherwise; likewise each requested hand's digest
///   (`database/hand_digests.hpp`): a hand changed since its digest was recorded is refused,
///   naming the hand and both digests, before anything is written. New hands or scales add
///   their scaled models and jobs; the first run to store jobs for a hand records its digest.
/// - Then it runs the pending jobs of its shard whose hand and scale are requested
///   (`parallel_consume`, `core/parallel.hpp`): `threads` workers plan (`plan_eigengrasp` with
///   one thread each: the parallelism is across jobs; with `threads` 1 the calling thread
///   plans), the calling thread alone writes, in job order, one `SqliteStore::complete_job` per
///   job, which commits the grasps and the done mark in one transaction. A build killed at any
///   moment (SIGKILL included) therefore loses at most the jobs started and not yet committed
///   (running, or finished and waiting for a job before them), which stay pending and run again
///   on the next call; no grasp is lost or stored twice (the schema itself refuses a second
///   copy, `SqliteStore`'s triggers). A pending job that already has grasps (a file written by
///   something else) makes the build refuse, naming the job, before any job runs.
///
/// One build at a time: a call holds an exclusive lock on the store (`flock` on the sidecar
/// file `<store>.lock`, released with the process, so a killed build leaves no stale lock) for
/// its whole run; a second build into the same file throws at once, "in use by another build
/// (pid N on HOST since TIME)", before it reads or writes anything.
///
/// Stopping: when `observer.stop_requested()` turns true, no further job starts; the running
/// jobs finish and are committed, then the call returns with `interrupted` set (a running
/// planner cannot be cut short; a caller that cannot wait may exit the process, which leaves
/// those jobs pending). The CLI maps SIGINT and SIGTERM to this flag, a second signal to an
/// immediate exit, and exits with status 130.
///
/// Determinism: a job's grasps depend on the build seed, the model's name, the scale, the
/// hand and the settings only (`database/build_jobs.hpp`), so a build is the same at any
/// thread count and a merge of its shards equals a single build; ids may differ, contents
/// compared by names do not. The exception is a job cut short by its time limit: what it
/// found by then depends on the machine's speed and load.

#include <chrono>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "graspdb/database/build_options.hpp"
#include "graspdb/database/detail/build_lock.hpp"
#include "graspdb/database/detail/build_preparation.hpp"
#include "graspdb/database/detail/build_run.hpp"
#include "graspdb/database/hand_digests.hpp"
#include "graspdb/database/prepared_model.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/dataset/model_directory.hpp"

namespace graspdb {

/// Builds or resumes the database in `store` (see the file comment). Throws `Error` for
/// invalid options, a store another build is using, a models directory with a problem
/// (`read_model_directory`, `prepare_model`), a store built with other settings, from
/// another directory or with another hand of a requested hand's name, or holding a pending job
/// with grasps, or a job whose planner fails
/// (after the running jobs end; the jobs before it in job order are committed, none after).
inline BuildSummary build_database(const BuildOptions& options, SqliteStore& store,
                                   BuildObserver& observer) {
  const auto start = std::chrono::steady_clock::now();
  check_build_options(options);
  const detail::BuildLock lock(store.path());
  const std::vector<ModelFile> files = read_model_directory(options.models);
  const std::string root = std::filesystem::absolute(options.models).lexically_normal().string();
  const bool first = detail::check_first_run_or_resume(store, options, root);
  detail::check_no_pending_job_has_grasps(store);
  std::map<std::string, HandDigestRecord> hand_digests;
  for (const std::string& h : options.hands) {
    hand_digests[h] = registered_hand_digest(h);
    check_hand_digest(store, h, hand_digests[h]);
  }
  // Descriptors are needed for the neighbour table only, on the first run.
  const std::vector<PreparedModel> models =
      detail::prepare_models(files, options.scales, first, options.range, options.threads);
  const std::string digest = detail::models_digest(models);
  if (!first) detail::check_models_unchanged(store, digest, root);
  {
    auto transaction = store.transaction();
    const auto model_ids = first ? detail::insert_models(store, options, models, root, digest)
                                 : detail::stored_model_ids(store);
    store.ensure_grasp_source(std::string(eigengrasp_source_name),
                              "graspdb's eigengrasp planner (planner/eigengrasp_planner.hpp)");
    for (const std::string& h : options.hands) record_hand_digest(store, h, hand_digests.at(h));
    detail::insert_missing_jobs(store, options, models, model_ids);
    transaction.commit();
  }
  const detail::JobSelection selection = detail::select_jobs(store, options, models);
  observer.prepared(models.size(), selection.jobs_in_database, selection.queue.size());
  BuildSummary summary;
  detail::run_jobs(selection, options, store, observer, summary);
  const SqliteStore::Counts counts = store.counts();
  summary.jobs_done = static_cast<std::size_t>(counts.jobs_done);
  summary.jobs_pending = static_cast<std::size_t>(counts.jobs_pending);
  summary.grasps = counts.grasps;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace graspdb
