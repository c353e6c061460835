#pragma once
/// \file
/// A store's content keyed by names instead of ids (`StoreContent`), and the comparison of
/// two stores by it: the test that a merge of shard builds equals a single build, and the
/// basis of `merge_stores`. Models are keyed by name, scaled models by (model name, scale),
/// hands (and their digests), sources, distance functions and methods by name, jobs by (model, scale, hand),
/// grasps by (model, scale, hand, source) as a list in id order, neighbours by (model,
/// function) as a list in distance order, alignments by (model, aligned model, method).
/// Reads the whole store into memory.

#include <algorithm>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/number_text.hpp"
#include "graspdb/database/detail/field_text.hpp"
#include "graspdb/database/records.hpp"
#include "graspdb/database/sqlite_store.hpp"

namespace graspdb {

/// A store's rows keyed by names (ids in the records are zeroed; see the file comment).
struct StoreContent {
  using ScaledKey = std::pair<std::string, double>;                               // model, scale
  using JobKey = std::tuple<std::string, double, std::string>;                    // + hand
  using GraspKey = std::tuple<std::string, double, std::string, std::string>;     // + source
  using NeighbourKey = std::pair<std::string, std::string>;                       // model, function
  using AlignmentKey = std::tuple<std::string, std::string, std::string>;         // model, aligned, method

  std::map<std::string, OriginalModelRecord> models;
  std::map<ScaledKey, ScaledModelRecord> scaled_models;
  std::set<std::string> hands;
  std::map<std::string, HandDigestRecord> hand_digests;   // hand name -> its recorded digest
  std::map<std::string, std::string> grasp_sources;       // name -> description
  std::map<std::string, std::string> distance_functions;  // name -> description
  std::set<std::string> alignment_methods;
  std::map<JobKey, BuildJobRecord> jobs;
  std::map<GraspKey, std::vector<Grasp>> grasps;
  std::map<NeighbourKey, std::vector<std::pair<std::string, double>>> neighbours;
  std::map<AlignmentKey, Pose> alignments;
  std::map<std::string, std::string> meta;
};

/// What `content_difference` ignores.
struct CompareOptions {
  /// Compare the jobs' wall times (off: they differ between any two runs).
  bool job_seconds = false;
  /// Meta keys left out of the comparison.
  std::set<std::string> ignore_meta;
};

/// Reads `store` into a `StoreContent`.
inline StoreContent read_content(const SqliteStore& store) {
  StoreContent c;
  std::map<std::int64_t, std::string> model_names, hand_names, source_names, function_names,
      method_names;
  std::map<std::int64_t, StoreContent::ScaledKey> scaled_keys;
  for (OriginalModelRecord m : store.original_models()) {
    model_names[m.id] = m.name;
    m.id = 0;
    c.models.emplace(m.name, m);
  }
  for (ScaledModelRecord s : store.scaled_models()) {
    const StoreContent::ScaledKey key{model_names.at(s.original_model_id), s.scale};
    scaled_keys[s.id] = key;
    s.id = 0;
    s.original_model_id = 0;
    c.scaled_models.emplace(key, s);
  }
  for (const HandRecord& h : store.hands()) {
    hand_names[h.id] = h.name;
    c.hands.insert(h.name);
  }
  for (HandDigestRecord d : store.hand_digests()) {
    const std::string name = hand_names.at(d.hand_id);
    d.hand_id = 0;
    c.hand_digests.emplace(name, d);
  }
  for (const GraspSourceRecord& s : store.grasp_sources()) {
    source_names[s.id] = s.name;
    c.grasp_sources.emplace(s.name, s.description);
  }
  for (const DistanceFunctionRecord& f : store.distance_functions()) {
    function_names[f.id] = f.name;
    c.distance_functions.emplace(f.name, f.description);
  }
  for (const AlignmentMethodRecord& m : store.alignment_methods()) {
    method_names[m.id] = m.name;
    c.alignment_methods.insert(m.name);
  }
  for (BuildJobRecord j : store.jobs()) {
    const auto& sk = scaled_keys.at(j.scaled_model_id);
    const StoreContent::JobKey key{sk.first, sk.second, hand_names.at(j.hand_id)};
    j.id = j.scaled_model_id = j.hand_id = 0;
    c.jobs.emplace(key, j);
  }
  for (GraspRecord& g : store.all_grasps()) {
    const auto& sk = scaled_keys.at(g.scaled_model_id);
    c.grasps[{sk.first, sk.second, hand_names.at(g.hand_id), source_names.at(g.grasp_source_id)}]
        .push_back(std::move(g.grasp));
  }
  for (const NeighbourRecord& n : store.all_neighbours()) {
    c.neighbours[{model_names.at(n.original_model_id), function_names.at(n.distance_function_id)}]
        .emplace_back(model_names.at(n.neighbour_original_model_id), n.distance);
  }
  for (auto& [key, list] : c.neighbours) {
    std::stable_sort(list.begin(), list.end(), [](const auto& a, const auto& b) {
      return a.second < b.second || (a.second == b.second && a.first < b.first);
    });
  }
  for (const AlignmentRecord& a : store.alignments()) {
    c.alignments.emplace(StoreContent::AlignmentKey{model_names.at(a.original_model_id),
                                                    model_names.at(a.alignment_original_model_id),
                                                    method_names.at(a.alignment_method_id)},
                         a.alignment);
  }
  for (auto& [key, value] : store.meta_entries()) c.meta.emplace(key, value);
  return c;
}

namespace detail {

inline std::string key_text(const std::string& k) { return k; }
inline std::string key_text(double k) {
  std::string s;
  append_double(s, k);
  return s;
}
template <class A, class B>
std::string key_text(const std::pair<A, B>& k) {
  return key_text(k.first) + "/" + key_text(k.second);
}
template <class... T>
std::string key_text(const std::tuple<T...>& k) {
  std::string s;
  std::apply([&](const auto&... parts) { ((s += (s.empty() ? "" : "/") + key_text(parts)), ...); }, k);
  return s;
}

inline bool same_grasps(const std::vector<Grasp>& a, const std::vector<Grasp>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!same_grasp(a[i], b[i])) return false;
  }
  return true;
}

inline bool same_job(BuildJobRecord a, BuildJobRecord b, bool seconds) {
  if (!seconds) a.seconds = b.seconds = 0.0;
  return a == b;
}

// The first key of `a` or `b` whose values differ (or that only one holds), as text.
template <class Map, class Equal>
std::string map_difference(const char* table, const Map& a, const Map& b, Equal equal) {
  for (const auto& [key, value] : a) {
    const auto it = b.find(key);
    if (it == b.end()) return std::string(table) + " " + key_text(key) + ": only in the first";
    if (!equal(value, it->second)) return std::string(table) + " " + key_text(key) + ": differs";
  }
  for (const auto& [key, value] : b) {
    if (!a.count(key)) return std::string(table) + " " + key_text(key) + ": only in the second";
  }
  return {};
}

}  // namespace detail

/// The first difference between two contents, described ("grasp m101/1.25/human/EIGENGRASPS:
/// differs"); empty when they are equal.
inline std::string content_difference(const StoreContent& a, const StoreContent& b,
                                      const CompareOptions& options = {}) {
  using detail::map_difference;
  const auto eq = [](const auto& x, const auto& y) { return x == y; };
  std::string d;
  if (!(d = map_difference("original_model", a.models, b.models, eq)).empty()) return d;
  if (!(d = map_difference("scaled_model", a.scaled_models, b.scaled_models, eq)).empty()) return d;
  if (a.hands != b.hands) return "hand: the hands differ";
  if (!(d = map_difference("hand_digest", a.hand_digests, b.hand_digests, eq)).empty()) return d;
  if (!(d = map_difference("grasp_source", a.grasp_sources, b.grasp_sources, eq)).empty()) return d;
  if (!(d = map_difference("distance_function", a.distance_functions, b.distance_functions, eq)).empty()) return d;
  if (a.alignment_methods != b.alignment_methods) return "alignment_method: the methods differ";
  const auto job_eq = [&](const BuildJobRecord& x, const BuildJobRecord& y) {
    return detail::same_job(x, y, options.job_seconds);
  };
  if (!(d = map_difference("build_job", a.jobs, b.jobs, job_eq)).empty()) return d;
  if (!(d = map_difference("grasp", a.grasps, b.grasps, detail::same_grasps)).empty()) return d;
  if (!(d = map_difference("neighbor", a.neighbours, b.neighbours, eq)).empty()) return d;
  if (!(d = map_difference("alignment", a.alignments, b.alignments, same_pose)).empty()) return d;
  auto meta_a = a.meta, meta_b = b.meta;
  for (const std::string& k : options.ignore_meta) {
    meta_a.erase(k);
    meta_b.erase(k);
  }
  return map_difference("graspdb_meta", meta_a, meta_b, eq);
}

/// True when two stores hold the same content by names (ids may differ; see the options).
inline bool database_content_equal(const SqliteStore& a, const SqliteStore& b,
                                   const CompareOptions& options = {}) {
  return content_difference(read_content(a), read_content(b), options).empty();
}

}  // namespace graspdb
