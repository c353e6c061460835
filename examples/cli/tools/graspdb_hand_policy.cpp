// graspdb-hand-policy: `graspdb hand-policy` on its own, the generator CMake's graspdb_add_hand
// runs at build time (it needs none of the hands it generates, so it is built before them).

#include <cstdio>
#include <exception>

#include "../arguments.hpp"
#include "../commands.hpp"

int main(int argc, char** argv) {
  const graspdb::cli::Words words(argv + 1, argv + argc);
  try {
    return graspdb::cli::run_hand_policy(words);
  } catch (const graspdb::cli::UsageError& e) {
    std::fprintf(stderr, "graspdb-hand-policy: %s\nusage: graspdb-hand-policy HAND.urdf --name NAME "
                 "[--config HAND.json] [--package NAME=DIR,...] --out HEADER.hpp [--depfile FILE]\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "graspdb-hand-policy: %s\n", e.what());
    return 1;
  }
}
