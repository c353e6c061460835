#pragma once
/// \file
/// Loads and stores of fixed-size scalars at unaligned addresses in a chosen byte order, for
/// the binary STL and PLY formats.

#include <algorithm>
#include <bit>
#include <cstring>
#include <string>
#include <type_traits>

namespace graspdb::detail {

/// The scalar of type `T` stored at `p` (any alignment) little-endian, or big-endian when
/// `big_endian` is set.
template <class T>
T load_scalar(const char* p, bool big_endian) noexcept {
  static_assert(std::is_arithmetic_v<T>);
  char bytes[sizeof(T)];
  std::memcpy(bytes, p, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big))
    std::reverse(bytes, bytes + sizeof(T));
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return value;
}

/// Appends `value` to `out` little-endian, or big-endian when `big_endian` is set.
template <class T>
void append_scalar(std::string& out, T value, bool big_endian) {
  static_assert(std::is_arithmetic_v<T>);
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if (big_endian != (std::endian::native == std::endian::big))
    std::reverse(bytes, bytes + sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace graspdb::detail
