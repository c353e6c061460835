#pragma once
/// \file
/// Nearest neighbours among shape descriptors by L2 distance: how the database planner finds
/// the models most similar to a new one (Goldfeder et al., ICRA 2009, section IV: the k
/// models with the smallest L2 distance between Zernike descriptors).
///
/// Brute force: in 121 dimensions a k-d tree prunes almost nothing, and a pass over
/// contiguous memory beats it (about 0.1 ms a query over 7,256 models, 7 ms over 100,000, on
/// a 2-core machine). Descriptors are stored in column blocks
/// of 16 coordinates (block b of every row, then block b + 1), and a row is abandoned as soon
/// as its partial sum, checked after each block, exceeds the current k-th best squared
/// distance. Zernike descriptors carry most of their weight in the low orders, which come
/// first, so most rows stop after the first block and the query streams little more than
/// 16 of the 121 values per model. Abandoning never changes a result: every reported distance
/// is the full sum in one fixed order. Ties are broken by id, so the answer is deterministic.
/// Queries are const and safe from many threads; `add` is not.

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <span>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "graspdb/core/error.hpp"
#include "graspdb/shape/zernike.hpp"

namespace graspdb {

/// One neighbour: the id it was added under and its L2 distance from the query.
struct ShapeMatch {
  std::int64_t id = 0;
  double distance = 0.0;

  friend bool operator==(const ShapeMatch&, const ShapeMatch&) = default;
};

/// Excludes nothing: the default of `ShapeIndex::k_nearest`.
struct ExcludeNone {
  bool operator()(std::int64_t) const noexcept { return false; }
};

/// Excludes a set of ids (e.g. the query model itself, for a leave-one-out experiment).
/// Copies and sorts them once; each test is a binary search.
class ExcludeIds {
 public:
  explicit ExcludeIds(std::span<const std::int64_t> ids) : ids_(ids.begin(), ids.end()) {
    std::sort(ids_.begin(), ids_.end());
  }
  ExcludeIds(std::initializer_list<std::int64_t> ids) : ids_(ids) {
    std::sort(ids_.begin(), ids_.end());
  }
  bool operator()(std::int64_t id) const noexcept {
    return std::binary_search(ids_.begin(), ids_.end(), id);
  }

 private:
  std::vector<std::int64_t> ids_;
};

/// Descriptors of a fixed dimension under unique ids, and brute-force k-nearest queries.
class ShapeIndex {
 public:
  /// An empty index of descriptors of `dimension` values (121: order-20 Zernike).
  explicit ShapeIndex(std::size_t dimension = zernike_descriptor_size()) : dimension_(dimension) {
    if (dimension == 0) throw Error("ShapeIndex", "dimension", "must be positive");
    blocks_.resize((dimension + block_width - 1) / block_width);
  }

  std::size_t dimension() const noexcept { return dimension_; }
  std::size_t size() const noexcept { return ids_.size(); }
  bool empty() const noexcept { return ids_.empty(); }
  void reserve(std::size_t models) {
    for (std::size_t b = 0; b < blocks_.size(); ++b) blocks_[b].reserve(models * width(b));
    ids_.reserve(models);
    rows_.reserve(models);
  }

  /// Adds `descriptor` under `id`. Throws `Error` when its size is not `dimension()`, a value
  /// is NaN or infinite, or `id` is already present.
  void add(std::int64_t id, const Eigen::Ref<const Eigen::VectorXd>& descriptor) {
    const std::string where = "id " + std::to_string(id);
    if (static_cast<std::size_t>(descriptor.size()) != dimension_) {
      throw Error("ShapeIndex::add", where,
                  "descriptor has " + std::to_string(descriptor.size()) + " values, the index " +
                      std::to_string(dimension_));
    }
    if (!descriptor.allFinite()) throw Error("ShapeIndex::add", where, "descriptor is not finite");
    if (rows_.count(id)) throw Error("ShapeIndex::add", where, "is already in the index");
    rows_.emplace(id, ids_.size());
    ids_.push_back(id);
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      const double* first = descriptor.data() + b * block_width;
      blocks_[b].insert(blocks_[b].end(), first, first + width(b));
    }
  }

  bool contains(std::int64_t id) const { return rows_.count(id) != 0; }

  /// The ids in the order they were added.
  std::span<const std::int64_t> ids() const noexcept { return ids_; }

  /// The descriptor stored under `id`. Throws `Error` when there is none.
  Eigen::VectorXd descriptor(std::int64_t id) const {
    const auto it = rows_.find(id);
    if (it == rows_.end()) {
      throw Error("ShapeIndex::descriptor", "id " + std::to_string(id), "is not in the index");
    }
    Eigen::VectorXd out(static_cast<Eigen::Index>(dimension_));
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      const double* first = blocks_[b].data() + it->second * width(b);
      std::copy(first, first + width(b), out.data() + b * block_width);
    }
    return out;
  }

  /// The `k` entries nearest to `query` (fewer if fewer remain), skipping ids for which
  /// `exclude(id)` is true, into `out`: ascending by distance, ties by ascending id. Reuses
  /// `out`'s storage. Throws `Error` when the query's size is not `dimension()` or a value is
  /// NaN or infinite.
  template <std::predicate<std::int64_t> Exclude = ExcludeNone>
  void k_nearest(const Eigen::Ref<const Eigen::VectorXd>& query, std::size_t k,
                 std::vector<ShapeMatch>& out, Exclude exclude = {}) const {
    check_query(query);
    out.clear();
    if (k == 0) return;
    // A max-heap of the best so far by (squared distance, id), its top the worst of them.
    const auto worse = [](const ShapeMatch& a, const ShapeMatch& b) {
      return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
    };
    const double* q = query.data();
    for (std::size_t row = 0; row < ids_.size(); ++row) {
      const std::int64_t id = ids_[row];
      if (exclude(id)) continue;
      const bool full = out.size() == k;
      const double bound = full ? out.front().distance : std::numeric_limits<double>::infinity();
      const double d2 = squared_distance(row, q, bound);
      if (full) {
        const ShapeMatch& top = out.front();
        if (d2 > top.distance || (d2 == top.distance && id > top.id)) continue;
        std::pop_heap(out.begin(), out.end(), worse);
        out.back() = {id, d2};
      } else {
        out.push_back({id, d2});
      }
      std::push_heap(out.begin(), out.end(), worse);
    }
    std::sort_heap(out.begin(), out.end(), worse);
    for (ShapeMatch& m : out) m.distance = std::sqrt(m.distance);
  }

  /// As above, returning a new vector.
  template <std::predicate<std::int64_t> Exclude = ExcludeNone>
  std::vector<ShapeMatch> k_nearest(const Eigen::Ref<const Eigen::VectorXd>& query,
                                    std::size_t k, Exclude exclude = {}) const {
    std::vector<ShapeMatch> out;
    out.reserve(std::min(k, ids_.size()));
    k_nearest(query, k, out, std::move(exclude));
    return out;
  }

 private:
  void check_query(const Eigen::Ref<const Eigen::VectorXd>& query) const {
    if (static_cast<std::size_t>(query.size()) != dimension_) {
      throw Error("ShapeIndex::k_nearest", "query",
                  "has " + std::to_string(query.size()) + " values, the index " +
                      std::to_string(dimension_));
    }
    if (!query.allFinite()) throw Error("ShapeIndex::k_nearest", "query", "is not finite");
  }

  static constexpr std::size_t block_width = 16;

  /// Coordinates in block b: 16, or what remains in the last block.
  std::size_t width(std::size_t b) const noexcept {
    return std::min(block_width, dimension_ - b * block_width);
  }

  /// Squared L2 distance of row `row` from `q`, or a partial sum above `bound` once one
  /// passes it. A fixed order of operations (four accumulators per block): deterministic.
  double squared_distance(std::size_t row, const double* q, double bound) const noexcept {
    double sum = 0.0;
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      const std::size_t w = width(b);
      const double* x = blocks_[b].data() + row * w;
      const double* y = q + b * block_width;
      double acc[4] = {0.0, 0.0, 0.0, 0.0};
      std::size_t j = 0;
      for (; j + 4 <= w; j += 4) {
        for (std::size_t lane = 0; lane < 4; ++lane) {
          const double d = x[j + lane] - y[j + lane];
          acc[lane] += d * d;
        }
      }
      for (; j < w; ++j) {
        const double d = x[j] - y[j];
        acc[0] += d * d;
      }
      sum += (acc[0] + acc[1]) + (acc[2] + acc[3]);
      if (sum > bound) return sum;
    }
    return sum;
  }

  std::size_t dimension_;
  std::vector<std::vector<double>> blocks_;  // block b: width(b) values per row, row-major
  std::vector<std::int64_t> ids_;
  std::unordered_map<std::int64_t, std::size_t> rows_;
};

}  // namespace graspdb
