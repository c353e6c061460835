// The eigengrasp planner end to end (issue 5): for each hand and each object of a small set
// (the bundled meshes and a few primitives, scaled about the centre of mass to an approximate
// radius of 5 cm, graspable size), plan to 15 grasps on one thread and record the time to 15
// grasps, grasps per minute, energy evaluations per second, the epsilon of the n-th best grasp
// (n = 1..15) and the polish gain. Then the child-energy comparison: ChildQuality::graspit
// (Qhull volume + epsilon) against ::epsilon (the hull-free exact epsilon) over several objects
// and seeds, by the n-th best epsilon and the time. Prints tables and writes JSON.
//
//   pipeline_eigengrasp [--quick] [--time-limit S] [--seeds N] [--grasps N] [--hands a,b]
//                       [--out FILE] [--no-comparison] [--no-sweep]
//
// --quick: three objects (sphere, cylinder, bunny) and two comparison seeds. Default time limit
// 60 s per run. Times are wall clock and CPU time of this process (the planner runs on one
// thread here, so CPU time is the figure to trust on a shared machine).

#include <time.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/object.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "graspdb/geometry/transform.hpp"
#include "graspdb/hand/registry.hpp"
#include "graspdb/planner/eigengrasp_planner.hpp"
#include "graspdb/precompiled_hands.hpp"

namespace {

using namespace graspdb;

constexpr double target_radius = 0.05;  // approximate radius of every object (m)

struct Settings {
  bool quick = false;
  double time_limit = 60.0;
  int seeds = 3;
  int grasps = 15;
  std::vector<std::string> hands{"barrett-rubber", "barrett-metal", "human"};
  std::string out = GRASPDB_RESULTS_DIR "/eigengrasp_pipeline.json";
  bool comparison = true;
  bool sweep = true;
};

struct Run {
  std::string hand, object, child_quality;
  std::uint64_t seed = 0;
  int grasps = 0;
  std::string status;
  double seconds = 0.0, cpu_seconds = 0.0, polish_seconds = 0.0;
  std::int64_t evaluations = 0, polish_evaluations = 0;
  int seeds = 0, refinements = 0;
  double epsilon_before_polish = 0.0, epsilon_after_polish = 0.0;
  std::vector<double> epsilons;  // best first

  bool complete(int wanted) const { return grasps >= wanted; }
  double grasps_per_minute() const { return seconds > 0.0 ? 60.0 * grasps / seconds : 0.0; }
  double evaluations_per_second() const {
    const double search = seconds - polish_seconds;
    return search > 0.0 ? static_cast<double>(evaluations) / search : 0.0;
  }
  /// Evaluations (search and polish) per second of this process's CPU time: the figure that
  /// load on a shared machine does not dilute.
  double evaluations_per_cpu_second() const {
    return cpu_seconds > 0.0 ? static_cast<double>(evaluations + polish_evaluations) / cpu_seconds
                             : 0.0;
  }
  /// The n-th best epsilon (n from 1), 0 when fewer grasps were found.
  double nth(int n) const {
    return n <= static_cast<int>(epsilons.size()) ? epsilons[static_cast<std::size_t>(n - 1)] : 0.0;
  }
};

double cpu_now() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// `mesh` scaled about its centre of mass to approximate radius `target_radius`.
Object graspable(const TriMesh& mesh, const std::string& name) {
  const Object raw(mesh, name);
  const double factor = target_radius / raw.approximate_radius();
  return Object(scaled_about(mesh, factor, raw.center()), name);
}

std::vector<Object> objects(bool quick) {
  const std::string data = GRASPDB_EXAMPLES_DATA_DIR;
  std::vector<Object> out;
  const auto bundled = [&](const char* stem) {
    out.push_back(graspable(load_mesh(data + "/" + stem + ".off"), stem));
  };
  if (quick) {
    bundled("sphere");
    out.push_back(graspable(make_cylinder(0.03, 0.12, 32), "cylinder"));
    bundled("bunny");
    return out;
  }
  for (const char* stem :
       {"sphere", "ellipsoid", "spool", "pinion_small", "cow", "elephant", "mushroom", "bunny"}) {
    bundled(stem);
  }
  out.push_back(graspable(make_box(Vec3(0.05, 0.07, 0.12)), "box"));
  out.push_back(graspable(make_cylinder(0.03, 0.12, 32), "cylinder"));
  out.push_back(graspable(make_torus(0.04, 0.015, 32, 16), "torus"));
  return out;
}

Run plan(const std::string& hand_name, const Object& object, ChildQuality quality,
         std::uint64_t seed, const Settings& settings) {
  EigengraspPlannerOptions options;
  options.grasps = settings.grasps;
  options.time_limit = settings.time_limit;
  options.seed = seed;
  options.threads = 1;
  options.child_quality = quality;
  const double cpu_start = cpu_now();
  const EigengraspPlannerResult r = with_hand(
      hand_name, [&](const auto& hand) { return plan_eigengrasp(hand, object, options); });
  Run run;
  run.cpu_seconds = cpu_now() - cpu_start;
  run.hand = hand_name;
  run.object = object.name();
  run.child_quality = quality == ChildQuality::epsilon ? "epsilon" : "graspit";
  run.seed = seed;
  run.grasps = static_cast<int>(r.grasps.size());
  run.status = planner_status_name(r.status);
  run.seconds = r.seconds;
  run.polish_seconds = r.polish_seconds;
  run.evaluations = r.evaluations;
  run.polish_evaluations = r.polish_evaluations;
  run.seeds = r.seeds;
  run.refinements = r.refinements;
  run.epsilon_before_polish = r.epsilon_before_polish;
  run.epsilon_after_polish = r.epsilon_after_polish;
  for (const Grasp& g : r.grasps) run.epsilons.push_back(g.epsilon);
  return run;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0.0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

std::string number(double x) {
  if (!std::isfinite(x)) return "null";
  char buffer[32];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, x).ptr;
  return std::string(buffer, end);
}

void print_run(const Run& r, int wanted) {
  std::printf("%-15s %-13s %-8s %4llu %3d %-10s %8.2f %8.2f %9.1f %10.0f %9.4f %9.4f %9.4f %7.2f\n",
              r.hand.c_str(), r.object.c_str(), r.child_quality.c_str(),
              static_cast<unsigned long long>(r.seed), r.grasps, r.status.c_str(), r.seconds,
              r.cpu_seconds, r.grasps_per_minute(), r.evaluations_per_second(), r.nth(1),
              r.nth(std::min(wanted, 5)), r.nth(wanted), r.polish_seconds);
  std::fflush(stdout);
}

void print_header() {
  std::printf("%-15s %-13s %-8s %4s %3s %-10s %8s %8s %9s %10s %9s %9s %9s %7s\n", "hand", "object",
              "child", "seed", "n", "status", "wall s", "cpu s", "grasp/min", "eval/s", "eps#1",
              "eps#5", "eps#N", "pol s");
}

/// Median of the time to `wanted` grasps over runs; runs that stopped short count as infinite
/// (so the median is infinite when fewer than half of them finished).
double median_time(const std::vector<const Run*>& runs, int wanted, bool cpu) {
  std::vector<double> t;
  for (const Run* r : runs) {
    t.push_back(r->complete(wanted) ? (cpu ? r->cpu_seconds : r->seconds)
                                    : std::numeric_limits<double>::infinity());
  }
  return median(t);
}

std::string run_json(const Run& r) {
  std::ostringstream s;
  s << "{\"hand\":\"" << r.hand << "\",\"object\":\"" << r.object << "\",\"child_quality\":\""
    << r.child_quality << "\",\"seed\":" << r.seed << ",\"grasps\":" << r.grasps << ",\"status\":\""
    << r.status << "\",\"seconds\":" << number(r.seconds)
    << ",\"cpu_seconds\":" << number(r.cpu_seconds)
    << ",\"grasps_per_minute\":" << number(r.grasps_per_minute())
    << ",\"evaluations\":" << r.evaluations
    << ",\"evaluations_per_second\":" << number(r.evaluations_per_second())
    << ",\"evaluations_per_cpu_second\":" << number(r.evaluations_per_cpu_second())
    << ",\"seeds\":" << r.seeds << ",\"refinements\":" << r.refinements
    << ",\"polish_evaluations\":" << r.polish_evaluations
    << ",\"polish_seconds\":" << number(r.polish_seconds)
    << ",\"epsilon_before_polish\":" << number(r.epsilon_before_polish)
    << ",\"epsilon_after_polish\":" << number(r.epsilon_after_polish) << ",\"epsilons\":[";
  for (std::size_t i = 0; i < r.epsilons.size(); ++i) s << (i ? "," : "") << number(r.epsilons[i]);
  s << "]}";
  return s.str();
}

[[noreturn]] void usage(const std::string& why) {
  std::fprintf(stderr,
               "pipeline_eigengrasp: %s\nusage: pipeline_eigengrasp [--quick] [--time-limit S] "
               "[--seeds N] [--grasps N] [--hands a,b] [--out FILE] [--no-comparison] "
               "[--no-sweep]\n",
               why.c_str());
  std::exit(2);
}

Settings parse(int argc, char** argv) {
  Settings s;
  bool seeds_given = false;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    const auto next = [&]() -> std::string {
      if (i + 1 >= argc) usage(word + " needs a value");
      return argv[++i];
    };
    const auto positive = [&](const std::string& text) {
      double v = 0.0;
      const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (ec != std::errc() || ptr != text.data() + text.size() || !(v > 0.0) ||
          !std::isfinite(v)) {
        usage(word + " must be a positive number, got '" + text + "'");
      }
      return v;
    };
    if (word == "--quick") {
      s.quick = true;
    } else if (word == "--time-limit") {
      s.time_limit = positive(next());
    } else if (word == "--seeds") {
      s.seeds = static_cast<int>(positive(next()));
      seeds_given = true;
    } else if (word == "--grasps") {
      s.grasps = static_cast<int>(positive(next()));
    } else if (word == "--hands") {
      s.hands.clear();
      std::stringstream list(next());
      for (std::string h; std::getline(list, h, ',');) {
        if (!is_hand_name(h)) usage("unknown hand '" + h + "'");
        s.hands.push_back(h);
      }
    } else if (word == "--out") {
      s.out = next();
    } else if (word == "--no-comparison") {
      s.comparison = false;
    } else if (word == "--no-sweep") {
      s.sweep = false;
    } else {
      usage("unknown option " + word);
    }
  }
  if (s.quick && !seeds_given) s.seeds = 2;
  if (s.seeds < 1 || s.grasps < 1) usage("--seeds and --grasps must be at least 1");
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  const Settings settings = parse(argc, argv);
  const int wanted = settings.grasps;
  const std::vector<Object> set = objects(settings.quick);
  std::printf(
      "eigengrasp pipeline: %zu objects (approximate radius %.0f mm), %d grasps, "
      "time limit %.0f s per run, 1 thread%s\n\n",
      set.size(), 1000.0 * target_radius, wanted, settings.time_limit,
      settings.quick ? ", quick" : "");

  // Runs are deterministic given (hand, object, child quality, seed) unless the time limit
  // cuts them short, so the comparison reuses the sweep's seed-0 epsilon runs.
  std::map<std::string, Run> cache;
  std::vector<std::string> order;
  const auto get = [&](const std::string& hand, const Object& object, ChildQuality q,
                       std::uint64_t seed) -> const Run& {
    const std::string key = hand + "|" + object.name() + "|" +
                            (q == ChildQuality::epsilon ? "e" : "g") + "|" + std::to_string(seed);
    auto it = cache.find(key);
    if (it == cache.end()) {
      it = cache.emplace(key, plan(hand, object, q, seed, settings)).first;
      order.push_back(key);
      print_run(it->second, wanted);
    }
    return it->second;
  };

  std::vector<std::string> hand_lines;
  if (settings.sweep) {
    std::printf(
        "-- sweep: every hand on every object, child quality epsilon (the default), seed 0\n");
    print_header();
    for (const std::string& hand : settings.hands) {
      std::vector<const Run*> runs;
      for (const Object& object : set) runs.push_back(&get(hand, object, ChildQuality::epsilon, 0));
      std::vector<double> gpm, eps, eps_cpu, before, after, polish;
      std::vector<double> nth_sum(static_cast<std::size_t>(wanted), 0.0);
      for (const Run* r : runs) {
        gpm.push_back(r->grasps_per_minute());
        eps.push_back(r->evaluations_per_second());
        eps_cpu.push_back(r->evaluations_per_cpu_second());
        if (r->grasps > 0) {
          before.push_back(r->epsilon_before_polish);
          after.push_back(r->epsilon_after_polish);
          polish.push_back(r->polish_seconds / r->grasps);
        }
        for (int n = 1; n <= wanted; ++n) nth_sum[static_cast<std::size_t>(n - 1)] += r->nth(n);
      }
      std::ostringstream line;
      char text[512];
      std::snprintf(text, sizeof text,
                    "%-15s median time to %d grasps: wall %.2f s, cpu %.2f s; median %.1f "
                    "grasps/min; median %.0f evaluations/s (%.0f per cpu s); polish mean "
                    "epsilon %.4f -> %.4f (%.3f s a grasp)",
                    hand.c_str(), wanted, median_time(runs, wanted, false),
                    median_time(runs, wanted, true), median(gpm), median(eps), median(eps_cpu),
                    mean(before), mean(after), mean(polish));
      line << text << "\n  n-th best epsilon (mean over objects, 0 where missing):";
      for (int n = 1; n <= wanted; ++n) {
        std::snprintf(text, sizeof text, " %.3f",
                      nth_sum[static_cast<std::size_t>(n - 1)] / static_cast<double>(runs.size()));
        line << text;
      }
      hand_lines.push_back(line.str());
    }
  }

  std::string verdict;
  std::vector<std::string> comparison_lines;
  if (settings.comparison) {
    const std::string hand = settings.hands.front();
    std::printf(
        "-- child-energy comparison: %s, %zu objects x %d seeds, graspit vs epsilon "
        "(runs the sweep already made are not repeated)\n",
        hand.c_str(), set.size(), settings.seeds);
    print_header();
    struct Side {
      std::vector<double> time, cpu, nth_first, nth_fifth, nth_last, nth_mean, grasps;
      int wins = 0;
    };
    Side side[2];  // 0 graspit, 1 epsilon
    int paired = 0;
    for (const Object& object : set) {
      for (int seed = 0; seed < settings.seeds; ++seed) {
        const Run& g = get(hand, object, ChildQuality::graspit, static_cast<std::uint64_t>(seed));
        const Run& e = get(hand, object, ChildQuality::epsilon, static_cast<std::uint64_t>(seed));
        const Run* both[2] = {&g, &e};
        for (int k = 0; k < 2; ++k) {
          const Run& r = *both[k];
          side[k].time.push_back(r.complete(wanted) ? r.seconds
                                                    : std::numeric_limits<double>::infinity());
          side[k].cpu.push_back(r.cpu_seconds);
          side[k].grasps.push_back(r.grasps);
          side[k].nth_first.push_back(r.nth(1));
          side[k].nth_fifth.push_back(r.nth(std::min(wanted, 5)));
          side[k].nth_last.push_back(r.nth(wanted));
        }
        // Per pair: the better n-th best epsilon summed over n = 1..wanted.
        double sg = 0.0, se = 0.0;
        for (int n = 1; n <= wanted; ++n) {
          sg += g.nth(n);
          se += e.nth(n);
        }
        side[0].nth_mean.push_back(sg / wanted);
        side[1].nth_mean.push_back(se / wanted);
        if (sg > se) ++side[0].wins;
        if (se > sg) ++side[1].wins;
        ++paired;
      }
    }
    const char* names[2] = {"graspit", "epsilon"};
    char text[512];
    for (int k = 0; k < 2; ++k) {
      std::snprintf(text, sizeof text,
                    "%-8s median time to %d grasps %.2f s (cpu median %.2f s), mean grasps %.1f, "
                    "mean epsilon #1 %.4f #5 %.4f #%d %.4f, better in %d of %d pairs",
                    names[k], wanted, median(side[k].time), median(side[k].cpu),
                    mean(side[k].grasps), mean(side[k].nth_first), mean(side[k].nth_fifth), wanted,
                    mean(side[k].nth_last), side[k].wins, paired);
      comparison_lines.push_back(text);
    }
    // Quality: the mean over n = 1..wanted of the n-th best epsilon, averaged over the pairs;
    // within 3 % of each other (or as many pairs won each way) counts as a tie.
    const double tg = median(side[0].cpu), te = median(side[1].cpu);
    const double qg = mean(side[0].nth_mean), qe = mean(side[1].nth_mean);
    const bool tie = std::abs(qg - qe) <= 0.03 * std::max(qg, qe) ||
                     (side[0].wins == side[1].wins && std::abs(qg - qe) <= 0.1 * std::max(qg, qe));
    const char* better = tie ? "neither (a tie)" : (qe > qg ? "epsilon" : "graspit");
    std::snprintf(text, sizeof text,
                  "verdict: better grasps: %s (mean n-th best epsilon, n = 1..%d: graspit %.4f, "
                  "epsilon %.4f; pairs won %d vs %d); faster: %s (median cpu %.2f s vs %.2f s, "
                  "%.1fx)",
                  better, wanted, qg, qe, side[0].wins, side[1].wins,
                  te <= tg ? "epsilon" : "graspit", te <= tg ? te : tg, te <= tg ? tg : te,
                  te <= tg ? tg / te : te / tg);
    verdict = text;
  }

  std::printf("\n== summary\n");
  for (const std::string& l : hand_lines) std::printf("%s\n", l.c_str());
  for (const std::string& l : comparison_lines) std::printf("%s\n", l.c_str());
  if (!verdict.empty()) std::printf("%s\n", verdict.c_str());

  std::ostringstream json;
  json << "{\n\"benchmark\":\"pipeline_eigengrasp\",\"quick\":"
       << (settings.quick ? "true" : "false") << ",\"grasps\":" << wanted
       << ",\"time_limit\":" << number(settings.time_limit)
       << ",\"approximate_radius\":" << number(target_radius) << ",\"threads\":1,\n\"summary\":[";
  for (std::size_t i = 0; i < hand_lines.size(); ++i) {
    std::string l = hand_lines[i];
    std::replace(l.begin(), l.end(), '\n', ' ');
    json << (i ? "," : "") << "\n\"" << l << "\"";
  }
  for (const std::string& l : comparison_lines) json << ",\n\"" << l << "\"";
  json << "],\n\"verdict\":\"" << verdict << "\",\n\"runs\":[";
  for (std::size_t i = 0; i < order.size(); ++i)
    json << (i ? ",\n" : "\n") << run_json(cache.at(order[i]));
  json << "\n]}\n";
  std::filesystem::create_directories(std::filesystem::path(settings.out).parent_path());
  std::ofstream(settings.out) << json.str();
  std::printf("wrote %s\n", settings.out.c_str());
  return 0;
}
