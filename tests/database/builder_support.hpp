#pragma once
// Fixtures of the builder tests: a small models directory of generated models, fast build
// settings that never reach the time limit, and a snapshot of a store's content by names
// (ids differ between databases; names, values and grasp order within a job do not).

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "graspdb/database/builder.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/dataset/model_directory.hpp"
#include "graspdb/precompiled_hands.hpp"
#include "support/temp_dir.hpp"

namespace graspdb::test {

namespace fs = std::filesystem;

/// Writes generated models `ids` of the set of seed 1 into `dir` as a models directory
/// (`write_object_set`). Ids 2 and 19 are spheres (one class), 8 a mug, 5 a torus.
inline void write_models(const fs::path& dir, const std::vector<std::uint32_t>& ids) {
  write_object_set(dir, ids, 1);
}

/// Build settings for tests: one rubber Barrett, two scales, one grasp per job, a short polish.
inline BuildOptions fast_options(const fs::path& models) {
  BuildOptions o;
  o.models = models;
  o.hands = {"barrett-rubber"};
  o.scales = {1.0, 1.25};
  o.grasps = 1;
  o.time_limit = 300.0;
  o.threads = 2;
  o.seed = 5;
  o.planner.polish_options.max_evaluations = 10;
  return o;
}

/// Counts nothing, stops nothing.
struct QuietObserver : BuildObserver {};

/// Stops before the first job: the build only writes its rows and jobs.
struct StopAtOnce : BuildObserver {
  bool stop_requested() override { return true; }
};

/// One grasp's values, exactly, as a comparable tuple of text.
inline std::string grasp_text(const Grasp& g) {
  std::string s = g.hand;
  const auto num = [&s](double x) { s += ' ' + scale_text(x); };
  const auto pose = [&](const Pose& p) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) num(p.matrix()(r, c));
  };
  pose(g.pregrasp_pose);
  for (double x : g.pregrasp_dofs) num(x);
  s += " |";
  for (double x : g.pregrasp_eigen) num(x);
  s += " |";
  pose(g.grasp_pose);
  for (double x : g.grasp_dofs) num(x);
  s += " |";
  for (double x : g.grasp_joints) num(x);
  s += " |";
  for (const Contact& c : g.contacts) {
    for (int k = 0; k < 3; ++k) num(c.point[k]);
    for (int k = 0; k < 3; ++k) num(c.normal[k]);
    num(c.mu);
    s += ' ' + std::to_string(c.link);
    for (int k = 0; k < 9; ++k) num(c.frame(k / 3, k % 3));
  }
  num(g.epsilon);
  num(g.volume);
  num(g.energy);
  return s;
}

/// A store's content keyed by names: models, scaled models, neighbours, jobs (status, seed,
/// grasp count, evaluations; not the seconds) and each job's grasps in stored order.
struct Content {
  std::map<std::string, std::string> models;
  std::map<std::string, std::string> scaled;
  std::map<std::string, std::vector<std::string>> neighbours;
  std::map<std::string, std::string> jobs;
  std::map<std::string, std::vector<std::string>> grasps;
  std::int64_t grasp_count = 0;

  friend bool operator==(const Content&, const Content&) = default;
};

inline Content content_of(const SqliteStore& store) {
  Content c;
  std::map<std::int64_t, std::string> model_name, function_name, hand_name;
  std::map<std::int64_t, std::string> scaled_key;
  for (const OriginalModelRecord& m : store.original_models()) {
    model_name[m.id] = m.name;
    std::string v = m.geometry_path + " " + scale_text(m.rescale) + " " + scale_text(m.approximate_radius);
    // Appended field by field: GCC 12 warns falsely (-Wrestrict) on `v += " " + t` here.
    const auto field = [&v](const std::string& t) {
      v += ' ';
      v += t;
    };
    for (const std::string& t : m.label) field(t);
    for (int k = 0; k < 3; ++k) field(scale_text(m.center_of_mass[k]));
    for (int k = 0; k < 9; ++k) field(scale_text(m.principal_axes(k / 3, k % 3)));
    for (double d : m.descriptor) field(scale_text(d));
    c.models[m.name] = v;
  }
  for (const ScaledModelRecord& s : store.scaled_models()) {
    const std::string key = model_name.at(s.original_model_id) + "@" + scale_text(s.scale);
    scaled_key[s.id] = key;
    c.scaled[key] = s.name + " " + scale_text(s.approximate_radius);
  }
  for (const DistanceFunctionRecord& f : store.distance_functions()) function_name[f.id] = f.name;
  for (const NeighbourRecord& n : store.all_neighbours()) {
    c.neighbours[model_name.at(n.original_model_id) + " " + function_name.at(n.distance_function_id)]
        .push_back(model_name.at(n.neighbour_original_model_id) + " " + scale_text(n.distance));
  }
  for (const HandRecord& h : store.hands()) hand_name[h.id] = h.name;
  for (const BuildJobRecord& j : store.jobs()) {
    const std::string key = scaled_key.at(j.scaled_model_id) + " " + hand_name.at(j.hand_id);
    c.jobs[key] = std::string(j.status == JobStatus::done ? "done" : "pending") + " " +
                  std::to_string(j.seed) + " " + std::to_string(j.grasps) + " " + std::to_string(j.evaluations);
  }
  for (const GraspRecord& g : store.all_grasps()) {
    c.grasps[scaled_key.at(g.scaled_model_id) + " " + hand_name.at(g.hand_id)].push_back(grasp_text(g.grasp));
    ++c.grasp_count;
  }
  return c;
}

}  // namespace graspdb::test
