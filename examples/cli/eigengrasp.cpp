// graspdb eigengrasp MESH --hand H [--grasps N] [--time-limit S] [--seed N] [--threads N]
// [--no-polish] [--scale S] [--child-quality epsilon|graspit] [--any-size] [--json]: scale the
// mesh by S about its centre of mass (default 1), refuse it when it is far outside what the
// hand can hold (object_size.hpp; --any-size warns and goes on), run the eigengrasp planner
// (planner/eigengrasp_planner.hpp) until N form-closure grasps (default 15) or S seconds
// (default 1200, the paper's cap), and print each grasp, best epsilon first: the pre-grasp
// (approach-frame pose in the object frame, metres, w x y z quaternion; DOFs; eigengrasp
// amplitudes), the grasp (pose, DOFs and joint values after approach and autograsp), its
// contacts (inward normals), epsilon, volume; then the run statistics. Running out of time is
// not an error: exit 0, "status":"time_limit".

#include <unistd.h>

#include <charconv>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <system_error>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "grasp_report.hpp"
#include "json.hpp"
#include "object_size.hpp"
#include "scaled_mesh.hpp"
#include "graspdb/core/deadline.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/eigengrasp_planner.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace graspdb::cli {

int run_eigengrasp(const Words& words) {
  const Arguments args(
      words,
      {"--hand", "--grasps", "--time-limit", "--seed", "--threads", "--scale", "--child-quality"},
      {"--no-polish", any_size_flag});
  args.expect_positionals(1);
  const std::string path = args.positional(0, "MESH");
  const auto hand_name = args.value("--hand");
  if (!hand_name) throw UsageError("missing --hand H");

  EigengraspPlannerOptions options;
  options.grasps = static_cast<int>(args.integer<std::int64_t>("--grasps", 15, 0, 100000));
  options.time_limit = args.number("--time-limit", options.time_limit);
  if (!(options.time_limit >= 0.0)) throw UsageError("--time-limit must be non-negative");
  // The limit bounds the whole command: loading and preparing the mesh count against it.
  const Deadline deadline(options.time_limit);
  options.seed = static_cast<std::uint64_t>(
      args.integer<std::int64_t>("--seed", 0, 0, std::numeric_limits<std::int64_t>::max()));
  options.threads = static_cast<int>(args.integer<std::int64_t>("--threads", 1, 1, 256));
  options.polish = !args.has("--no-polish");
  if (const auto q = args.value("--child-quality")) {
    if (*q == "epsilon") {
      options.child_quality = ChildQuality::epsilon;
    } else if (*q == "graspit") {
      options.child_quality = ChildQuality::graspit;
    } else {
      throw UsageError("--child-quality must be epsilon or graspit, got '" + *q + "'");
    }
  }
  const double scale = args.number("--scale", 1.0);
  if (!(scale > 0.0)) throw UsageError("--scale must be positive");

  const Object object(load_scaled_mesh(path, scale), path);

  return with_hand(*hand_name, [&](const auto& hand) {
    check_object_size(hand, object, path, scale, args.has(any_size_flag));
    if (!args.json() && isatty(fileno(stderr)) != 0) {
      std::fprintf(stderr, "planning up to %d grasps for %.1f s at most...\n", options.grasps,
                   options.time_limit);
    }
    const EigengraspPlannerResult result = plan_eigengrasp(hand, object, options, deadline);
    const char* status = planner_status_name(result.status);
    if (args.json()) {
      JsonWriter json;
      json.begin_object();
      json.field("hand", hand.name()).field("mesh", object.name());
      json.key("grasps").begin_array();
      for (const Grasp& g : result.grasps) {
        begin_grasp_json(json, hand, g);
        json.field("energy", g.energy);
        json.end_object();
      }
      json.end_array();
      json.field("evaluations", result.evaluations).field("seconds", result.seconds);
      json.field("status", status).field("seeds", result.seeds);
      json.field("refinements", result.refinements);
      json.field("polish_evaluations", result.polish_evaluations);
      json.field("polish_seconds", result.polish_seconds);
      json.field("epsilon_before_polish", result.epsilon_before_polish);
      json.field("epsilon_after_polish", result.epsilon_after_polish);
      json.field("seed", static_cast<std::int64_t>(options.seed));
      json.field("child_quality",
                 options.child_quality == ChildQuality::epsilon ? "epsilon" : "graspit");
      json.field("polish", options.polish).field("scale", scale);
      json.end_object();
      std::printf("%s\n", json.str().c_str());
      return 0;
    }
    std::printf(
        "%s with %.*s: %zu grasps in %.2f s (%s; %lld evaluations, %d seeds, %d "
        "refinements)\n",
        object.name().c_str(), static_cast<int>(hand.name().size()), hand.name().data(),
        result.grasps.size(), result.seconds, status, static_cast<long long>(result.evaluations),
        result.seeds, result.refinements);
    if (options.polish) {
      std::printf("  polish: mean epsilon %.6g -> %.6g in %.2f s (%lld evaluations)\n",
                  result.epsilon_before_polish, result.epsilon_after_polish, result.polish_seconds,
                  static_cast<long long>(result.polish_evaluations));
    }
    if (result.grasps.empty()) return 0;
    std::printf("  %4s %10s %10s %8s  %-30s  %s\n", "rank", "epsilon", "volume", "contacts",
                "pre-grasp position (m)", "eigen");
    for (std::size_t i = 0; i < result.grasps.size(); ++i) {
      const Grasp& g = result.grasps[i];
      const Vec3 p = g.pregrasp_pose.translation();
      char position[64];
      std::snprintf(position, sizeof position, "%9.5f %9.5f %9.5f", p.x(), p.y(), p.z());
      std::printf("  %4zu %10.6f %10.4g %8zu  %-30s ", i + 1, g.epsilon, g.volume,
                  g.contacts.size(), position);
      for (double a : g.pregrasp_eigen) std::printf(" %.4g", a);
      std::printf("\n");
    }
    return 0;
  });
}

}  // namespace graspdb::cli
