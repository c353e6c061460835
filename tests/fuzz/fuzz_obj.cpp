// libFuzzer target for parse_obj: refuse with graspdb::Error or return a valid mesh that the
// OBJ writer round-trips exactly.

#include <string>

#include "fuzz_support.hpp"
#include "graspdb/geometry/io/obj.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace graspdb;
  const auto mesh =
      fuzz::parse_or_refuse([&] { return parse_obj(fuzz::as_bytes(data, size), "fuzz.obj"); });
  if (!mesh) return 0;
  const std::string text = format_obj(*mesh);
  fuzz::require_same(parse_obj({text.data(), text.size()}, "round trip"), *mesh);
  return 0;
}
