// graspdb plan MESH --db FILE --hand H [--k 5] [--neighbours zernike|class|unordered]
// [--class C1,C2] [--tau T] [--threads N] [--seed N] [--alignment pca|all|icp]
// [--max-grasps N] [--scale S] [--any-size] [--json]: the database-backed planner (planner/
// database_planner.hpp, Algorithm 1 of the paper) on a mesh, borrowing the grasps the
// database stores for the mesh's k nearest neighbours. Zernike neighbours come from the
// mesh's descriptor; class neighbours need the mesh's label (finest class first): --class, or
// the label of the database model whose geometry file MESH is; unordered neighbours are random
// models of a similar size. A MESH that is a model of the database is planned for at its
// graspable size (its rescale factor, times --scale); any other mesh is taken in metres,
// times --scale; a mesh far outside what the hand can hold is refused before planning, unless
// --any-size (object_size.hpp). Prints the grasps best first (at most --max-grasps, default
// 15; 0: all) with the neighbour each came from, then the statistics.

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "grasp_report.hpp"
#include "json.hpp"
#include "object_size.hpp"
#include "plan_report.hpp"
#include "graspdb/database/sqlite_store.hpp"
#include "graspdb/database/store_grasp_source.hpp"
#include "graspdb/dataset/graspable_size.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/database_planner.hpp"
#include "graspdb/precompiled_hands.hpp"
#include "graspdb/shape/zernike.hpp"

namespace graspdb::cli {

namespace {

/// The database model whose geometry file is `mesh`, if any.
std::optional<OriginalModelRecord> model_of_file(const SqliteStore& store, const std::filesystem::path& mesh) {
  for (const OriginalModelRecord& m : store.original_models()) {
    std::error_code ec;
    if (std::filesystem::equivalent(model_geometry_file(store, m), mesh, ec) && !ec) return m;
  }
  return std::nullopt;
}

/// Throws `Error` naming the database's hands when it has no hand `hand` (a registered hand
/// the database was not built for would find no grasps to transfer).
void check_hand_is_stored(const SqliteStore& store, const std::string& hand) {
  if (store.hand_id(hand)) return;
  std::string hands;
  for (const HandRecord& h : store.hands()) hands += (hands.empty() ? "" : ", ") + h.name;
  throw Error(store.path().string(), "--hand " + hand,
              "the database holds no grasps of hand '" + hand + "' (its hands: " +
                  (hands.empty() ? std::string("none") : hands) + ")");
}

/// Throws `Error` listing the database's classes when none of `classes` (a label, finest
/// first) is a class of any of its models: the class policy would find no neighbour.
void check_classes_are_stored(const StoreGraspSource& source, const std::string& db,
                              const std::vector<std::string>& classes) {
  std::set<std::string> known;
  for (const SourceModel& m : source.models()) known.insert(m.label.begin(), m.label.end());
  for (const std::string& c : classes) {
    if (known.count(c)) return;
  }
  std::string listed;
  for (const std::string& c : known) listed += (listed.empty() ? "" : ", ") + c;
  std::string given;
  for (const std::string& c : classes) given += (given.empty() ? "" : ",") + c;
  throw Error(db, "--class " + given,
              "no model of the database has " + std::string(classes.size() > 1 ? "any of these classes" : "this class") +
                  " (its classes: " + (listed.empty() ? std::string("none, the models are unlabelled") : listed) + ")");
}

}  // namespace

int run_plan(const Words& words) {
  const Arguments args(words,
                       {"--db", "--hand", "--k", "--neighbours", "--class", "--tau", "--threads",
                        "--seed", "--alignment", "--max-grasps", "--scale"},
                       {any_size_flag});
  args.expect_positionals(1);
  const std::string path = args.positional(0, "MESH");
  const auto db = args.value("--db");
  if (!db) throw UsageError("missing --db FILE");
  const auto hand_name = args.value("--hand");
  if (!hand_name) throw UsageError("missing --hand H");
  DatabasePlannerOptions options;
  options.k = static_cast<int>(args.integer<std::int64_t>("--k", 5, 1, 10000));
  options.tau = args.number("--tau", 0.0);
  if (!std::isfinite(options.tau)) throw UsageError("--tau must be finite");
  options.threads = static_cast<int>(args.integer<std::int64_t>("--threads", 1, 1, 256));
  options.seed = static_cast<std::uint64_t>(
      args.integer<std::int64_t>("--seed", 0, 0, std::numeric_limits<std::int64_t>::max()));
  options.max_results = static_cast<int>(args.integer<std::int64_t>("--max-grasps", 15, 0, 1000000));
  options.alignment = alignment_argument(args);
  const std::string policy = args.value("--neighbours").value_or("zernike");
  if (policy != "zernike" && policy != "class" && policy != "unordered") {
    throw UsageError("--neighbours must be zernike, class or unordered, got '" + policy + "'");
  }
  const double scale = args.number("--scale", 1.0);
  if (!(scale > 0.0 && std::isfinite(scale))) throw UsageError("--scale must be positive");
  if (!is_hand_name(*hand_name)) with_hand(*hand_name, [](const auto&) { return 0; });  // names the known hands

  const SqliteStore store = SqliteStore::open(*db, OpenMode::read_only);
  check_hand_is_stored(store, *hand_name);
  const StoreGraspSource source(store);
  const std::optional<OriginalModelRecord> known = model_of_file(store, path);
  const TriMesh file_mesh = load_mesh(path);
  const Object object(known ? scaled_model_mesh(file_mesh, known->rescale, scale)
                            : (scale == 1.0 ? file_mesh : scaled_about_center_of_mass(file_mesh, scale)),
                      path);
  with_hand(*hand_name, [&](const auto& hand) {
    check_object_size(hand, object, path, scale, args.has(any_size_flag));
    return 0;
  });
  NeighbourQuery query;
  query.approximate_radius = object.approximate_radius();
  if (auto c = args.list("--class")) {
    check_classes_are_stored(source, *db, *c);
    query.label = std::move(*c);
  } else if (known) {
    query.label = known->label;
  }
  if (policy == "class" && query.label.empty()) {
    throw Error(path, "--neighbours class",
                "needs the mesh's class: give --class C, or a MESH that is a model of the database with tags");
  }
  if (policy == "zernike") query.descriptor = zernike_descriptor(object);

  return with_hand(*hand_name, [&](const auto& hand) {
    DatabasePlanResult r;
    if (policy == "zernike") r = plan_from_database(hand, object, source, query, ByZernike{}, options);
    if (policy == "class") r = plan_from_database(hand, object, source, query, ByClass{}, options);
    if (policy == "unordered") r = plan_from_database(hand, object, source, query, Unordered{}, options);
    const auto models = source.models();
    if (args.json()) {
      JsonWriter json;
      json.begin_object();
      json.field("hand", hand.name()).field("mesh", path).field("db", *db);
      json.field("neighbour_policy", policy).field("alignment", alignment_mode_name(options.alignment));
      if (known) json.field("model", known->name);
      json.key("grasps").begin_array();
      for (const TransferredGrasp& g : r.grasps) {
        begin_grasp_json(json, hand, g.grasp);
        json.key("neighbour").begin_object();
        json.field("name", g.neighbour_name).field("id", g.neighbour_id).field("rank", g.neighbour_rank);
        json.field("scale", g.scale).field("scaled_model_id", g.scaled_model_id);
        json.field("source_epsilon", g.source_epsilon);
        json.end_object();
        json.end_object();
      }
      json.end_array();
      plan_statistics_json(json, r, models);
      json.field("k", options.k).field("tau", options.tau).field("seed", static_cast<std::int64_t>(options.seed));
      // What the mesh was scaled by: a database model's rescale to graspable size (about its
      // centre of mass), then --scale, so an export rebuilds the object the grasps were made on.
      json.field("scale", scale);
      if (known) json.field("rescale", known->rescale);
      json.end_object();
      std::printf("%s\n", json.str().c_str());
      return 0;
    }
    std::printf("%s with %.*s: %zu grasps (%d kept of %d transfers) from %zu %s neighbours in %.3f s\n",
                path.c_str(), static_cast<int>(hand.name().size()), hand.name().data(), r.grasps.size(),
                r.kept, r.transfers, r.neighbours.size(), policy.c_str(), r.seconds);
    print_plan_table(r, models);
    return 0;
  });
}

}  // namespace graspdb::cli
