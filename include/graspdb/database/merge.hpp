#pragma once
/// \file
/// `merge_stores`: combine shard databases (`graspdb build --shard I/N` over the same models)
/// into one store, as `graspdb merge` does. Rows are matched by names (`database/compare.hpp`):
/// models by name, scaled models by (model, scale), hands, sources, distance functions and
/// methods by name, jobs by (model, scale, hand). A job done in any input is done in the
/// result, with its grasps. The same row in two inputs must agree: a model with another
/// geometry path, rescale or radius, a job done in both with other grasps, a meta value that
/// differs, ... is refused with an `Error` "conflicting rows" naming both files and the row,
/// and nothing is written; so is a hand whose recorded digests differ ("conflicting hands",
/// naming the hand and both digests: two different hands under one name; a hand recorded in
/// one input only keeps that digest). Identical duplicates are fine, so re-merging is
/// idempotent.
///
/// The output's own rows take part like an input's (merging into an existing store), and
/// the result is rewritten in one transaction with ids renumbered deterministically by
/// names, so a merge of shards equals a single build up to ids (`database_content_equal`).
/// The result does not depend on the inputs' order: every id comes from the names, and of
/// one job done in two inputs (equal but for its wall time) the shorter time is kept, so the
/// exports of two merges of the same inputs are byte-identical. An input that is the output
/// itself (the same file, by identity, not by spelling) is refused: a merge into itself
/// would only renumber it.

#include <cstdint>
#include <filesystem>
#include <map>
#include <span>
#include <string>
#include <system_error>
#include <tuple>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/compare.hpp"
#include "graspdb/database/detail/sqlite.hpp"
#include "graspdb/database/new_store.hpp"
#include "graspdb/database/records.hpp"
#include "graspdb/database/sqlite_store.hpp"

namespace graspdb {

/// What a merge produced.
struct MergeReport {
  /// Inputs read (the output's previous content not counted).
  std::size_t inputs = 0;
  SqliteStore::Counts counts;
};

namespace detail {

// Adds `value` under `key` to `into`, remembering which file it came from; an existing
// different value is a conflict naming both files.
template <class Map, class Value, class Equal>
void merge_row(Map& into, std::map<typename Map::key_type, std::string>& origin, const char* table,
               const typename Map::key_type& key, const Value& value, const std::string& file,
               Equal equal) {
  const auto it = into.find(key);
  if (it == into.end()) {
    into.emplace(key, value);
    origin.emplace(key, file);
    return;
  }
  if (!equal(it->second, value)) {
    throw Error(file, std::string(table) + " " + key_text(key),
                "conflicting rows: differs from the same row in " + origin.at(key));
  }
}

// Merges `from` (read from `file`) into `into`.
struct ContentMerger {
  StoreContent into;
  std::map<std::string, std::string> model_origin, digest_origin, source_origin, function_origin, meta_origin;
  std::map<StoreContent::ScaledKey, std::string> scaled_origin;
  std::map<StoreContent::JobKey, std::string> job_origin;
  std::map<StoreContent::GraspKey, std::string> grasp_origin;
  std::map<StoreContent::NeighbourKey, std::string> neighbour_origin;
  std::map<StoreContent::AlignmentKey, std::string> alignment_origin;

  void add(const StoreContent& from, const std::string& file) {
    const auto eq = [](const auto& a, const auto& b) { return a == b; };
    for (const auto& [k, v] : from.models) merge_row(into.models, model_origin, "original_model", k, v, file, eq);
    for (const auto& [k, v] : from.scaled_models) merge_row(into.scaled_models, scaled_origin, "scaled_model", k, v, file, eq);
    into.hands.insert(from.hands.begin(), from.hands.end());
    for (const auto& [hand, digest] : from.hand_digests) {
      const auto [it, fresh] = into.hand_digests.emplace(hand, digest);
      if (fresh) {
        digest_origin[hand] = file;
      } else if (!(it->second == digest)) {
        throw Error(file, "hand '" + hand + "'",
                    "conflicting hands: its grasps were planned with hand digest " + digest.digest +
                        ", those in " + digest_origin.at(hand) + " with " + it->second.digest +
                        " (two different hands of one name); merge only stores built with the same hand");
      }
    }
    for (const auto& [k, v] : from.grasp_sources) merge_row(into.grasp_sources, source_origin, "grasp_source", k, v, file, eq);
    for (const auto& [k, v] : from.distance_functions) merge_row(into.distance_functions, function_origin, "distance_function", k, v, file, eq);
    into.alignment_methods.insert(from.alignment_methods.begin(), from.alignment_methods.end());
    for (const auto& [k, v] : from.meta) merge_row(into.meta, meta_origin, "graspdb_meta", k, v, file, eq);
    for (const auto& [k, v] : from.alignments) merge_row(into.alignments, alignment_origin, "alignment", k, v, file, same_pose);
    // Jobs: done beats pending; two done must agree (seconds aside), two pending on the seed.
    for (const auto& [k, v] : from.jobs) {
      const auto it = into.jobs.find(k);
      if (it == into.jobs.end()) {
        into.jobs.emplace(k, v);
        job_origin[k] = file;
        continue;
      }
      BuildJobRecord& held = it->second;
      const bool agree = held.status != v.status ? held.seed == v.seed
                                                 : detail::same_job(held, v, false);
      if (!agree) {
        throw Error(file, "build_job " + key_text(k),
                    "conflicting rows: differs from the same job in " + job_origin.at(k));
      }
      if ((held.status == JobStatus::pending && v.status == JobStatus::done) ||
          (held.status == v.status && v.seconds < held.seconds)) {
        held = v;
        job_origin[k] = file;
      }
    }
    // Grasps and neighbours: lists; an empty list yields to a full one, two full must agree.
    for (const auto& [k, v] : from.grasps) {
      auto& held = into.grasps[k];
      if (held.empty()) {
        held = v;
        grasp_origin[k] = file;
      } else if (!v.empty() && !same_grasps(held, v)) {
        throw Error(file, "grasp " + key_text(k),
                    "conflicting rows: other grasps than the same job in " + grasp_origin.at(k));
      }
    }
    for (const auto& [k, v] : from.neighbours) {
      auto& held = into.neighbours[k];
      if (held.empty()) {
        held = v;
        neighbour_origin[k] = file;
      } else if (!v.empty() && held != v) {
        throw Error(file, "neighbor " + key_text(k),
                    "conflicting rows: other neighbours than in " + neighbour_origin.at(k));
      }
    }
  }
};

// Throws when one of `inputs` is the file `output` (by identity: another spelling, a link).
inline void refuse_merge_into_itself(std::span<const std::filesystem::path> inputs,
                                     const std::filesystem::path& output) {
  for (const std::filesystem::path& file : inputs) {
    std::error_code ec;
    if (std::filesystem::equivalent(file, output, ec)) {
      throw Error(file.string(), "",
                  "is the merge's output " + output.string() + ": a store is not merged into itself");
    }
  }
}

}  // namespace detail

/// Replaces `store`'s content by `content`, in one transaction, with ids numbered from 1 in
/// the content's key order (names). Throws when a row refers to a missing one.
inline void write_content(SqliteStore& store, const StoreContent& content) {
  detail::SqliteAtomic atomic(store.connection());
  store.connection().execute(
      "DELETE FROM grasp; DELETE FROM build_job; DELETE FROM neighbor; DELETE FROM alignment; "
      "DELETE FROM hand_digest; "
      "DELETE FROM original_model_tag; DELETE FROM scaled_model; DELETE FROM alignment_method; "
      "DELETE FROM distance_function; DELETE FROM grasp_source; DELETE FROM hand; "
      "DELETE FROM original_model; DELETE FROM graspdb_meta WHERE graspdb_meta_key <> 'schema_version';");
  const auto missing = [&](const std::string& what) {
    return Error(store.path().string(), what, "refers to a row the merged content lacks");
  };
  std::map<std::string, std::int64_t> models, hands, sources, functions, methods;
  std::map<StoreContent::ScaledKey, std::int64_t> scaled;
  std::int64_t next = 1;
  for (const auto& entry : content.models) {
    OriginalModelRecord m = entry.second;
    m.id = next++;
    models[m.name] = store.insert_original_model(m);
  }
  next = 1;
  for (const auto& [key, value] : content.scaled_models) {
    ScaledModelRecord s = value;
    const auto it = models.find(key.first);
    if (it == models.end()) throw missing("scaled_model " + detail::key_text(key));
    s.id = next++;
    s.original_model_id = it->second;
    scaled[key] = store.insert_scaled_model(s);
  }
  next = 1;
  for (const std::string& h : content.hands) hands[h] = store.insert_hand({next++, h});
  next = 1;
  for (const auto& [name, description] : content.grasp_sources) {
    sources[name] = store.insert_grasp_source({next++, name, description});
  }
  next = 1;
  for (const auto& [name, description] : content.distance_functions) {
    functions[name] = store.insert_distance_function({next++, name, description});
  }
  next = 1;
  for (const std::string& m : content.alignment_methods) {
    methods[m] = store.insert_alignment_method({next++, m});
  }
  const auto id_of = [&](const auto& map, const auto& key, const std::string& row) {
    const auto it = map.find(key);
    if (it == map.end()) throw missing(row);
    return it->second;
  };
  for (const auto& [hand, digest] : content.hand_digests) {
    HandDigestRecord d = digest;
    d.hand_id = id_of(hands, hand, "hand_digest " + hand);
    store.insert_hand_digest(d);
  }
  next = 1;
  for (const auto& [key, value] : content.jobs) {
    BuildJobRecord j = value;
    const std::string row = "build_job " + detail::key_text(key);
    j.id = next++;
    j.scaled_model_id = id_of(scaled, StoreContent::ScaledKey{std::get<0>(key), std::get<1>(key)}, row);
    j.hand_id = id_of(hands, std::get<2>(key), row);
    store.insert_job(j);
  }
  next = 1;
  for (const auto& [key, list] : content.grasps) {
    const std::string row = "grasp " + detail::key_text(key);
    GraspRecord r;
    r.scaled_model_id = id_of(scaled, StoreContent::ScaledKey{std::get<0>(key), std::get<1>(key)}, row);
    r.hand_id = id_of(hands, std::get<2>(key), row);
    r.grasp_source_id = id_of(sources, std::get<3>(key), row);
    for (const Grasp& g : list) {
      r.id = next++;
      r.grasp = g;
      store.insert_grasp(r);
    }
  }
  next = 1;
  for (const auto& [key, list] : content.neighbours) {
    const std::string row = "neighbor " + detail::key_text(key);
    for (const auto& [neighbour, distance] : list) {
      store.insert_neighbour({next++, id_of(models, key.first, row), id_of(models, neighbour, row),
                              id_of(functions, key.second, row), distance});
    }
  }
  next = 1;
  for (const auto& [key, pose] : content.alignments) {
    const std::string row = "alignment " + detail::key_text(key);
    store.insert_alignment({next++, id_of(models, std::get<0>(key), row),
                            id_of(models, std::get<1>(key), row), id_of(methods, std::get<2>(key), row),
                            pose});
  }
  for (const auto& [key, value] : content.meta) {
    if (key != "schema_version") store.set_meta(key, value);
  }
  atomic.commit();
}

/// Merges the stores in `inputs` (opened read-only) and `output`'s own content into
/// `output` (see the file comment). Throws `Error` on an unreadable input, an input that is
/// `output`'s file, or conflicting rows, leaving `output` unchanged.
inline MergeReport merge_stores(std::span<const std::filesystem::path> inputs, SqliteStore& output) {
  detail::refuse_merge_into_itself(inputs, output.path());
  detail::ContentMerger merger;
  merger.add(read_content(output), output.path().string());
  for (const std::filesystem::path& file : inputs) {
    const SqliteStore input = SqliteStore::open(file, OpenMode::read_only);
    merger.add(read_content(input), file.string());
  }
  write_content(output, merger.into);
  MergeReport report;
  report.inputs = inputs.size();
  report.counts = output.counts();
  return report;
}

/// Merges the stores in `inputs` into the store file `db`: an existing store takes part and
/// is rewritten in one transaction; a new one is built beside `db` and moved into place only
/// on success (`create_store_file`). On any `Error` `db` is left as it was: absent if it was
/// absent.
inline MergeReport merge_stores(std::span<const std::filesystem::path> inputs,
                                const std::filesystem::path& db) {
  detail::refuse_merge_into_itself(inputs, db);
  if (store_file_exists(db)) {
    SqliteStore output = SqliteStore::open(db, OpenMode::read_write);
    return merge_stores(inputs, output);
  }
  for (const std::filesystem::path& file : inputs) SqliteStore::open(file, OpenMode::read_only);
  MergeReport report;
  create_store_file(db, [&](SqliteStore& output) { report = merge_stores(inputs, output); });
  return report;
}

}  // namespace graspdb
