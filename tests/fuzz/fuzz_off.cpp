// libFuzzer target for parse_off: refuse with graspdb::Error or return a valid mesh that the
// OFF writer round-trips exactly.

#include <string>

#include "fuzz_support.hpp"
#include "graspdb/geometry/io/off.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace graspdb;
  const auto mesh =
      fuzz::parse_or_refuse([&] { return parse_off(fuzz::as_bytes(data, size), "fuzz.off"); });
  if (!mesh) return 0;
  const std::string text = format_off(*mesh);
  fuzz::require_same(parse_off({text.data(), text.size()}, "round trip"), *mesh);
  return 0;
}
