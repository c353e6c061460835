#pragma once
/// \file
/// The AABB tree's builder: top-down binned SAH (Wald, "On fast construction of SAH-based
/// bounding volume hierarchies", 2007) over the triangles' centroids on all three axes,
/// with a median split where the heuristic finds nothing and a hard depth limit.

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

#include "graspdb/geometry/aabb_tree.hpp"

namespace graspdb {

namespace detail {

struct AabbBuildItem {
  Aabb box;
  Vec3 centroid;
};

class AabbTreeBuilder {
 public:
  AabbTreeBuilder(std::vector<AabbBuildItem> items, const AabbTreeOptions& options,
                  std::vector<AabbTree::Node>& nodes)
      : items_(std::move(items)), options_(options), nodes_(nodes) {
    order_.resize(items_.size());
    std::iota(order_.begin(), order_.end(), std::uint32_t{0});
  }

  /// Builds below the root; returns the depth reached.
  int run() {
    nodes_.clear();
    nodes_.reserve(2 * items_.size());
    nodes_.emplace_back();
    split(0, 0, static_cast<std::uint32_t>(items_.size()), 0);
    return depth_;
  }

  /// Triangle indices in leaf order.
  const std::vector<std::uint32_t>& order() const noexcept { return order_; }

 private:
  static constexpr int max_bins = 64;

  struct Bin {
    Aabb box;
    std::uint32_t count = 0;
  };

  void split(std::size_t node, std::uint32_t begin, std::uint32_t end, int depth) {
    depth_ = std::max(depth_, depth);
    Aabb box, centroids;
    for (std::uint32_t i = begin; i < end; ++i) {
      box.extend(items_[order_[i]].box);
      centroids.extend(items_[order_[i]].centroid);
    }
    nodes_[node].box = box;
    const std::uint32_t count = end - begin;
    if (count <= std::max<std::uint32_t>(options_.max_leaf_size, 1) ||
        depth >= AabbTree::max_depth) {
      make_leaf(node, begin, count);
      return;
    }
    std::uint32_t middle = sah_partition(begin, end, box, centroids);
    if (middle == begin || middle == end) {
      int axis = 0;
      centroids.size().maxCoeff(&axis);
      middle = begin + count / 2;
      std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                       [&](std::uint32_t x, std::uint32_t y) {
                         return items_[x].centroid[axis] < items_[y].centroid[axis];
                       });
    }
    const auto first_child = static_cast<std::uint32_t>(nodes_.size());
    nodes_[node].index = first_child;
    nodes_[node].count = 0;
    nodes_.emplace_back();
    nodes_.emplace_back();
    split(first_child, begin, middle, depth + 1);
    split(first_child + 1, middle, end, depth + 1);
  }

  void make_leaf(std::size_t node, std::uint32_t begin, std::uint32_t count) {
    nodes_[node].index = begin;
    nodes_[node].count = count;
  }

  /// Partitions [begin, end) at the cheapest SAH plane; returns the split position, or
  /// `begin` when keeping a leaf is cheaper or no plane separates the centroids.
  std::uint32_t sah_partition(std::uint32_t begin, std::uint32_t end, const Aabb& box,
                              const Aabb& centroids) {
    const int bins = std::clamp(options_.bins, 2, max_bins);
    const Vec3 extent = centroids.size();
    double best_cost = std::numeric_limits<double>::infinity();
    int best_axis = -1, best_plane = 0;
    for (int axis = 0; axis < 3; ++axis) {
      if (!(extent[axis] > 0.0)) continue;
      std::array<Bin, max_bins> bin{};
      const double scale = bins / extent[axis];
      for (std::uint32_t i = begin; i < end; ++i) {
        const AabbBuildItem& item = items_[order_[i]];
        Bin& b = bin[static_cast<std::size_t>(bin_of(item.centroid[axis], centroids.lo[axis],
                                                     scale, bins))];
        b.box.extend(item.box);
        ++b.count;
      }
      // right_cost[k]: area x count of bins k .. bins-1.
      std::array<double, max_bins> right_cost{};
      Aabb right;
      std::uint32_t right_count = 0;
      for (int k = bins - 1; k > 0; --k) {
        right.extend(bin[static_cast<std::size_t>(k)].box);
        right_count += bin[static_cast<std::size_t>(k)].count;
        right_cost[static_cast<std::size_t>(k)] = right.half_area() * right_count;
      }
      Aabb left;
      std::uint32_t left_count = 0;
      for (int k = 0; k < bins - 1; ++k) {
        left.extend(bin[static_cast<std::size_t>(k)].box);
        left_count += bin[static_cast<std::size_t>(k)].count;
        const double cost =
            left.half_area() * left_count + right_cost[static_cast<std::size_t>(k + 1)];
        if (left_count > 0 && left_count < end - begin && cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_plane = k;
        }
      }
    }
    if (best_axis < 0) return begin;
    // Cost in units of one triangle test, a node visit costing about one as well.
    const double area = box.half_area();
    const double split_cost = 1.0 + (area > 0.0 ? best_cost / area : 0.0);
    if (end - begin <= 4 * options_.max_leaf_size && split_cost >= double(end - begin)) {
      return begin;
    }
    const double scale = bins / extent[best_axis];
    const double lo = centroids.lo[best_axis];
    const auto it = std::partition(order_.begin() + begin, order_.begin() + end,
                                   [&](std::uint32_t t) {
                                     return bin_of(items_[t].centroid[best_axis], lo, scale,
                                                   bins) <= best_plane;
                                   });
    return static_cast<std::uint32_t>(it - order_.begin());
  }

  static int bin_of(double x, double lo, double scale, int bins) noexcept {
    return std::clamp(static_cast<int>((x - lo) * scale), 0, bins - 1);
  }

  std::vector<AabbBuildItem> items_;
  AabbTreeOptions options_;
  std::vector<AabbTree::Node>& nodes_;
  std::vector<std::uint32_t> order_;
  int depth_ = 0;
};

}  // namespace detail

inline AabbTree::AabbTree(const TriMesh& mesh, const std::string& input,
                          const AabbTreeOptions& options) {
  validate(mesh, input);
  if (mesh.triangles.size() >= std::numeric_limits<std::uint32_t>::max()) {
    throw Error(input, "", "more than 2^32 - 1 triangles");
  }
  if (mesh.triangles.empty()) return;
  std::vector<detail::AabbBuildItem> items(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto [a, b, c] = mesh.corners(t);
    items[t].box.extend(a);
    items[t].box.extend(b);
    items[t].box.extend(c);
    items[t].centroid = (a + b + c) / 3.0;
  }
  detail::AabbTreeBuilder builder(std::move(items), options, nodes_);
  depth_ = builder.run();
  triangles_.reserve(mesh.triangles.size());
  for (std::uint32_t t : builder.order()) {
    const auto [a, b, c] = mesh.corners(t);
    const Vec3 n = (b - a).cross(c - a);
    const double longest =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    // Zero area, or so thin that the normal is rounding noise: no normal.
    const bool flat = !(n.norm() > 1e-12 * longest);
    triangles_.push_back({a, b, c, flat ? Vec3::Zero() : Vec3(n.normalized()), t});
  }
}

}  // namespace graspdb
