#pragma once
/// \file
/// Least-significant-digit radix sort of unsigned 64-bit keys, for the edge census: a few
/// linear passes instead of a comparison sort's log n, with the caller's buffer so that
/// repeated calls do not allocate.

#include <algorithm>
#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace graspdb::detail {

/// Sorts `keys` ascending, given that every key is below 2^bits. `buffer` is resized to the
/// key count and its contents are left unspecified; the two vectors may trade storage.
inline void radix_sort(std::vector<std::uint64_t>& keys, std::vector<std::uint64_t>& buffer,
                       int bits) {
  constexpr int digit_bits = 11;
  constexpr std::size_t buckets = std::size_t{1} << digit_bits;
  if (keys.size() < 256) {
    std::sort(keys.begin(), keys.end());
    return;
  }
  buffer.resize(keys.size());
  std::array<std::size_t, buckets> start{};
  for (int shift = 0; shift < bits; shift += digit_bits) {
    start.fill(0);
    for (std::uint64_t key : keys) ++start[(key >> shift) & (buckets - 1)];
    std::size_t offset = 0;
    for (std::size_t& s : start) offset += std::exchange(s, offset);
    for (std::uint64_t key : keys) buffer[start[(key >> shift) & (buckets - 1)]++] = key;
    keys.swap(buffer);
  }
}

}  // namespace graspdb::detail
