// libFuzzer target for parse_stl (ASCII and binary): refuse with graspdb::Error or return a
// valid mesh whose binary STL, read back, has the same corners rounded to float32.

#include <string>

#include "fuzz_support.hpp"
#include "graspdb/geometry/io/stl.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace graspdb;
  const auto mesh =
      fuzz::parse_or_refuse([&] { return parse_stl(fuzz::as_bytes(data, size), "fuzz.stl"); });
  if (!mesh) return 0;
  std::string bytes;
  try {
    bytes = format_stl(*mesh);
  } catch (const Error&) {
    return 0;  // ASCII coordinates beyond the float32 range
  }
  const TriMesh back = parse_stl({bytes.data(), bytes.size()}, "round trip");
  if (back.triangles.size() != mesh->triangles.size()) std::abort();
  for (std::size_t t = 0; t < back.triangles.size(); ++t) {
    const auto original = mesh->corners(t);
    const auto read = back.corners(t);
    for (std::size_t k = 0; k < 3; ++k) {
      if (read[k] != original[k].cast<float>().cast<double>()) std::abort();
    }
  }
  return 0;
}
