// libFuzzer target for parse_ply: refuse with graspdb::Error or return a valid mesh that the
// PLY writer round-trips exactly in all three encodings.

#include <string>

#include "fuzz_support.hpp"
#include "graspdb/geometry/io/ply.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace graspdb;
  const auto mesh =
      fuzz::parse_or_refuse([&] { return parse_ply(fuzz::as_bytes(data, size), "fuzz.ply"); });
  if (!mesh) return 0;
  for (PlyEncoding encoding :
       {PlyEncoding::ascii, PlyEncoding::binary_little_endian, PlyEncoding::binary_big_endian}) {
    const std::string bytes = format_ply(*mesh, encoding);
    fuzz::require_same(parse_ply({bytes.data(), bytes.size()}, "round trip"), *mesh);
  }
  return 0;
}
