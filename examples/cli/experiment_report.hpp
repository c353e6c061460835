#pragma once
// The leave-one-out experiment's files and table (`graspdb experiment`, `graspdb demo`):
//   nth_best_epsilon.csv  n, then one column per method: the n-th best epsilon averaged over
//                         the held-out models (a model with fewer than n grasps counts 0)
//   planning_time.csv     method, mean_seconds (wall), mean_cpu_seconds, mean_grasps
//   per_model.csv         model, method, grasps, seconds, best_epsilon
//   nth_best_epsilon.svg  the plot, one line per method (the paper's Fig. 3)

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "svg_plot.hpp"
#include "graspdb/core/file_bytes.hpp"
#include "graspdb/planner/leave_one_out.hpp"

namespace graspdb::cli {

/// Writes the four files of `r` into `dir` (which must exist); `title` heads the plot.
inline void write_experiment_files(const std::filesystem::path& dir, const LeaveOneOutResult& r,
                                   const std::string& title) {
  const auto number = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", v);
    return std::string(buffer);
  };
  const std::size_t ranks = r.methods.empty() ? 0 : r.methods.front().mean_epsilon.size();
  std::string csv = "n";
  // Appended in two steps: GCC 12 warns falsely (-Wrestrict) on `csv += "," + text`.
  const auto cell = [&csv](const std::string& text) {
    csv += ',';
    csv += text;
  };
  for (const MethodSummary& m : r.methods) cell(m.name);
  csv += "\n";
  for (std::size_t n = 0; n < ranks; ++n) {
    csv += std::to_string(n + 1);
    for (const MethodSummary& m : r.methods) cell(number(m.mean_epsilon[n]));
    csv += "\n";
  }
  graspdb::write_file_bytes(dir / "nth_best_epsilon.csv", csv);
  std::string times = "method,mean_seconds,mean_cpu_seconds,mean_grasps\n";
  for (const MethodSummary& m : r.methods) {
    times += m.name + "," + number(m.mean_seconds) + "," + number(m.mean_cpu_seconds) + "," +
             number(m.mean_grasps) + "\n";
  }
  graspdb::write_file_bytes(dir / "planning_time.csv", times);
  std::string per_model = "model,method,grasps,seconds,best_epsilon\n";
  for (const HeldOutModel& h : r.models) {
    for (std::size_t m = 0; m < r.methods.size(); ++m) {
      per_model += h.name + "," + r.methods[m].name + "," + std::to_string(h.found[m]) + "," +
                   number(h.seconds[m]) + "," +
                   number(h.epsilons[m].empty() ? 0.0 : h.epsilons[m].front()) + "\n";
    }
  }
  graspdb::write_file_bytes(dir / "per_model.csv", per_model);
  std::vector<PlotSeries> series;
  for (const MethodSummary& m : r.methods) series.push_back({m.name, m.mean_epsilon});
  graspdb::write_file_bytes(dir / "nth_best_epsilon.svg",
                           line_plot_svg(title, "n (rank of the grasp)",
                                         "mean epsilon of the n-th best grasp", series));
}

/// One line per method: planning time, grasps, and the mean n-th best epsilon for n = 1..10.
inline void print_experiment_table(const LeaveOneOutResult& r) {
  std::printf("  %-11s %9s %9s %8s  %s\n", "method", "wall_s", "cpu_s", "grasps",
              "mean epsilon of the n-th best, n = 1..");
  for (const MethodSummary& m : r.methods) {
    std::printf("  %-11s %9.3f %9.3f %8.2f ", m.name.c_str(), m.mean_seconds, m.mean_cpu_seconds,
                m.mean_grasps);
    for (std::size_t n = 0; n < m.mean_epsilon.size() && n < 10; ++n) {
      std::printf(" %.3f", m.mean_epsilon[n]);
    }
    std::printf("\n");
  }
}

}  // namespace graspdb::cli
