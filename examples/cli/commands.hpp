#pragma once
// The `graspdb` subcommands. Each takes the words after its name and returns the exit status;
// it throws UsageError (exit 2) or graspdb::Error (exit 1), which main() reports.

#include <string>
#include <vector>

namespace graspdb::cli {

using Words = std::vector<std::string>;

int run_demo(const Words& words);
int run_massprops(const Words& words);
int run_quality(const Words& words);
int run_hand(const Words& words);
int run_grasp(const Words& words);
int run_eigengrasp(const Words& words);
int run_generate(const Words& words);
int run_descriptor(const Words& words);
int run_stats(const Words& words);
int run_check(const Words& words);
int run_export(const Words& words);
int run_import(const Words& words);
int run_merge(const Words& words);
int run_build(const Words& words);
int run_plan(const Words& words);
int run_experiment(const Words& words);
int run_export_grasps(const Words& words);
int run_view(const Words& words);
int run_render(const Words& words);
int run_hand_policy(const Words& words);

}  // namespace graspdb::cli
