// The database planner end to end (issue 7): an in-memory grasp database over the generated
// labelled object set (N models, the categories in turn, each at the database scales, with
// the grasps a short eigengrasp run finds on every version), then the leave-one-out
// experiment over it for each alignment mode: planning time per object per policy (k = 5),
// CPU and wall, grasps found, and the n-th best epsilon per method (Fig. 3 of the paper),
// so that pca, pca with all four candidates and pca+icp can be compared on transferred-grasp
// quality. Prints tables and writes JSON.
//
//   pipeline_database_planner [--models N] [--grasps G] [--hands a,b] [--seed S]
//       [--eigengrasp-seconds S] [--threads T] [--scales a,b,..] [--out FILE]
//
// Defaults: 34 models (2 per category), 5 grasps per version found with a 5 s cap, hand
// barrett-rubber, scales 0.75,1,1.25,1.5, eigengrasp baseline 2 s per model, 1 thread.

#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "graspdb/dataset/graspable_size.hpp"
#include "graspdb/dataset/label.hpp"
#include "graspdb/dataset/object_set.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/eigengrasp_planner.hpp"
#include "graspdb/planner/leave_one_out.hpp"
#include "graspdb/precompiled_hands.hpp"
#include "graspdb/shape/zernike.hpp"

namespace {

using namespace graspdb;

struct Settings {
  int models = 34;
  int grasps = 5;
  std::vector<std::string> hands{"barrett-rubber"};
  std::uint64_t seed = 1;
  double eigengrasp_seconds = 2.0;
  int threads = 1;
  std::vector<double> scales{0.75, 1.0, 1.25, 1.5};
  std::string out = GRASPDB_RESULTS_DIR "/database_planner_pipeline.json";
};

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, ',');) out.push_back(part);
  return out;
}

Settings parse(int argc, char** argv) {
  Settings s;
  for (int i = 1; i < argc; ++i) {
    const std::string w = argv[i];
    if (i + 1 >= argc) {
      std::fprintf(stderr, "pipeline_database_planner: %s needs a value\n", w.c_str());
      std::exit(2);
    }
    const std::string v = argv[++i];
    if (w == "--models") s.models = std::atoi(v.c_str());
    else if (w == "--grasps") s.grasps = std::atoi(v.c_str());
    else if (w == "--hands") s.hands = split(v);
    else if (w == "--seed") s.seed = std::strtoull(v.c_str(), nullptr, 10);
    else if (w == "--eigengrasp-seconds") s.eigengrasp_seconds = std::atof(v.c_str());
    else if (w == "--threads") s.threads = std::atoi(v.c_str());
    else if (w == "--out") s.out = v;
    else if (w == "--scales") {
      s.scales.clear();
      for (const std::string& x : split(v)) s.scales.push_back(std::atof(x.c_str()));
    } else {
      std::fprintf(stderr, "pipeline_database_planner: unknown flag %s\n", w.c_str());
      std::exit(2);
    }
  }
  return s;
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

template <HandModel H>
InMemoryGraspSource build_source(const Hand<H>& hand, const Settings& s, double& seconds, int& grasps) {
  const double c0 = cpu_seconds();
  InMemoryGraspSource source;
  std::int64_t scaled_id = 0;
  grasps = 0;
  for (const ObjectModel& om : generate_object_set(static_cast<std::size_t>(s.models), s.seed)) {
    const Object unit(om.mesh, "m" + std::to_string(om.id));
    SourceModel m;
    m.id = om.id;
    m.name = unit.name();
    m.label = om.label;
    m.descriptor = zernike_descriptor(unit);
    m.center_of_mass = unit.center();
    m.principal_axes = principal_axes(om.mesh).rotation;
    std::vector<TriMesh> meshes;
    for (const double scale : s.scales) {
      meshes.push_back(scaled_about(om.mesh, scale, unit.center()));
      m.scales.push_back({++scaled_id, scale, Object(meshes.back()).approximate_radius()});
    }
    source.add_model(m);
    for (std::size_t v = 0; v < meshes.size(); ++v) {
      EigengraspPlannerOptions o;
      o.grasps = s.grasps;
      o.time_limit = 5.0;
      o.seed = Rng::derived(s.seed, static_cast<std::uint64_t>(m.scales[v].scaled_model_id))();
      o.polish_options.max_evaluations = 20;
      for (const Grasp& g : plan_eigengrasp(hand, Object(meshes[v]), o).grasps) {
        source.add_grasp(m.scales[v].scaled_model_id, g);
        ++grasps;
      }
      source.add_mesh(m.scales[v].scaled_model_id, meshes[v]);
    }
    std::fprintf(stderr, "\r  built %s (%s)      ", m.name.c_str(), format_label(om.label).c_str());
  }
  std::fprintf(stderr, "\n");
  seconds = cpu_seconds() - c0;
  return source;
}

}  // namespace

int main(int argc, char** argv) {
  const Settings s = parse(argc, argv);
  std::ostringstream json;
  json << "{\n\"benchmark\":\"pipeline_database_planner\",\"models\":" << s.models
       << ",\"grasps_per_version\":" << s.grasps << ",\"scales\":" << s.scales.size()
       << ",\"k\":5,\"eigengrasp_seconds\":" << s.eigengrasp_seconds << ",\"threads\":" << s.threads
       << ",\"hands\":[";
  bool first_hand = true;
  for (const std::string& hand_name : s.hands) {
    with_hand(hand_name, [&](const auto& hand) {
      double build_seconds = 0.0;
      int grasps = 0;
      std::fprintf(stderr, "%s: building the source\n", hand_name.c_str());
      const InMemoryGraspSource source = build_source(hand, s, build_seconds, grasps);
      std::printf("%s: %d models x %zu scales, %d grasps stored (%.1f s CPU)\n", hand_name.c_str(),
                  s.models, s.scales.size(), grasps, build_seconds);
      json << (first_hand ? "" : ",") << "\n{\"hand\":\"" << hand_name << "\",\"stored_grasps\":" << grasps
           << ",\"build_cpu_seconds\":" << build_seconds << ",\"alignments\":[";
      first_hand = false;
      bool first_mode = true;
      for (const AlignmentMode mode : {AlignmentMode::pca, AlignmentMode::pca_all_candidates, AlignmentMode::pca_icp}) {
        LeaveOneOutOptions o;
        o.planner.k = 5;
        o.planner.threads = s.threads;
        o.planner.alignment = mode;
        o.planner.max_results = 15;
        o.ranks = 15;
        o.seed = s.seed;
        o.eigengrasp_seconds = mode == AlignmentMode::pca ? s.eigengrasp_seconds : 0.0;
        const LeaveOneOutResult r = leave_one_out(hand, source, o, [&](std::size_t i, std::size_t n, const SourceModel& m) {
          std::fprintf(stderr, "\r  %s: %zu/%zu %s      ", alignment_mode_name(mode), i + 1, n, m.name.c_str());
        });
        std::fprintf(stderr, "\n");
        std::printf("  alignment %s\n  %-11s %9s %9s %8s  %s\n", alignment_mode_name(mode), "method",
                    "cpu_s", "wall_s", "grasps", "mean epsilon of the n-th best, n = 1, 2, 3, 5, 10, 15");
        json << (first_mode ? "" : ",") << "\n {\"alignment\":\"" << alignment_mode_name(mode) << "\",\"methods\":[";
        first_mode = false;
        for (std::size_t m = 0; m < r.methods.size(); ++m) {
          const MethodSummary& ms = r.methods[m];
          const auto& e = ms.mean_epsilon;
          std::printf("  %-11s %9.3f %9.3f %8.2f  %.3f %.3f %.3f %.3f %.3f %.3f\n", ms.name.c_str(),
                      ms.mean_cpu_seconds, ms.mean_seconds, ms.mean_grasps, e[0], e[1], e[2], e[4], e[9], e[14]);
          json << (m ? "," : "") << "\n  {\"name\":\"" << ms.name << "\",\"mean_cpu_seconds\":" << ms.mean_cpu_seconds
               << ",\"mean_seconds\":" << ms.mean_seconds << ",\"mean_grasps\":" << ms.mean_grasps
               << ",\"mean_nth_epsilon\":[";
          for (std::size_t n = 0; n < e.size(); ++n) json << (n ? "," : "") << e[n];
          json << "]}";
        }
        json << "]}";
      }
      json << "]}";
    });
  }
  json << "]\n}\n";
  std::ofstream(s.out) << json.str();
  std::printf("wrote %s\n", s.out.c_str());
  return 0;
}
