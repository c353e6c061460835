#include "svg_plot.hpp"
#include "graspdb/database/store.hpp"
int main() {
  // graspdb::detail::hidden() would be a call into the library's internals.
  cli::svg_detail::axis();
  graspdb::detail::write_file_bytes("out", "");
  using namespace graspdb;
  return detail::answer();
}
