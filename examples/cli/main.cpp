// graspdb: the command-line front end of the toolkit (DESIGN.md section 5). Exit status 0 on
// success, 2 on bad usage, 1 on bad input, with a one-line reason on stderr.

#include <cstdio>
#include <exception>
#include <string>
#include <string_view>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"
#include "graspdb/core/error.hpp"

namespace {

struct Subcommand {
  std::string_view name;
  std::string_view usage;
  int (*run)(const graspdb::cli::Words&);
};

constexpr Subcommand subcommands[] = {
    {"demo", "demo [--data DIR] [--json]", graspdb::cli::run_demo},
    {"massprops", "massprops MESH [--scale S] [--json]", graspdb::cli::run_massprops},
    {"quality",
     "quality CONTACTS.csv [--contact point|soft] [--edges N] [--center x,y,z] [--radius R] "
     "[--json]",
     graspdb::cli::run_quality},
    {"hand", "hand H [--eigen a1,a2] [--json]", graspdb::cli::run_hand},
    {"grasp",
     "grasp MESH --hand H --pose x,y,z,qw,qx,qy,qz [--eigen a1,a2] [--approach D] [--scale S] "
     "[--json]",
     graspdb::cli::run_grasp},
    {"eigengrasp",
     "eigengrasp MESH --hand H [--grasps N] [--time-limit S] [--seed N] [--threads N] "
     "[--no-polish] [--scale S] [--child-quality epsilon|graspit] [--json]",
     graspdb::cli::run_eigengrasp},
    {"generate", "generate --out DIR [--count N] [--seed N] [--json]", graspdb::cli::run_generate},
    {"descriptor", "descriptor MESH [--resolution N] [--order N] [--json]",
     graspdb::cli::run_descriptor},
    {"stats", "stats --db FILE [--json]", graspdb::cli::run_stats},
    {"export", "export --db FILE --out DIR [--json]", graspdb::cli::run_export},
    {"import", "import DIR --db FILE [--json]", graspdb::cli::run_import},
    {"merge", "merge SHARD... --db FILE [--json]", graspdb::cli::run_merge},
    {"build",
     "build --models DIR --db FILE [--hands H1,H2,...] [--scales 0.75,1,1.25,1.5] [--grasps 15] "
     "[--time-limit S] [--threads N] [--seed N] [--shard I/N] [--json]",
     graspdb::cli::run_build},
    {"plan",
     "plan MESH --db FILE --hand H [--k 5] [--neighbours zernike|class|unordered] [--class C] "
     "[--tau T] [--threads N] [--seed N] [--alignment pca|all|icp] [--max-grasps 15] [--scale S] "
     "[--json]",
     graspdb::cli::run_plan},
    {"experiment",
     "experiment --db FILE --hand H --out DIR [--k 5] [--models N] [--eigengrasp-seconds S] "
     "[--ranks 15] [--seed N] [--threads N] [--alignment pca|all|icp] [--json]",
     graspdb::cli::run_experiment},
};

void print_usage(std::FILE* stream) {
  std::fprintf(stream, "usage: graspdb SUBCOMMAND [ARGS] [--json]\n\nsubcommands:\n");
  for (const Subcommand& s : subcommands) {
    std::fprintf(stream, "  graspdb %.*s\n", static_cast<int>(s.usage.size()), s.usage.data());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string_view name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(stdout);
    return 0;
  }
  const graspdb::cli::Words words(argv + 2, argv + argc);
  for (const Subcommand& s : subcommands) {
    if (s.name != name) continue;
    try {
      return s.run(words);
    } catch (const graspdb::cli::UsageError& e) {
      std::fprintf(stderr, "graspdb %s: %s\nusage: graspdb %.*s\n", argv[1], e.what(),
                   static_cast<int>(s.usage.size()), s.usage.data());
      return 2;
    } catch (const graspdb::Error& e) {
      std::fprintf(stderr, "graspdb %s: %s\n", argv[1], e.what());
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "graspdb %s: %s\n", argv[1], e.what());
      return 1;
    }
  }
  std::fprintf(stderr, "graspdb: unknown subcommand '%s'\n", argv[1]);
  print_usage(stderr);
  return 2;
}
