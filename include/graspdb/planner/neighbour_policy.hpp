#pragma once
/// \file
/// Neighbour policies of the database planner (Goldfeder et al., ICRA 2009, section V: the
/// experiment compares Zernike neighbours, neighbours of the same PSB class and random
/// models). A policy picks, from a source's models, the k whose grasps are borrowed for a new
/// model. Policies are small stateless structs modelling the `NeighbourPolicy` concept:
///
/// - `ByZernike`: the k smallest L2 distances between 3D Zernike descriptors
///   (`shape/shape_index.hpp`; ties by id). Models without a descriptor are not candidates.
/// - `ByClass`: models of the query's finest class first, then of its next coarser class, and
///   so on, until k are found (fewer when the classes hold fewer). Within one class level the
///   order is a seeded shuffle (the paper's class neighbours are arbitrary members of the
///   class: ordering them by Zernike distance would mix the two methods the experiment
///   compares). `distance` is the level (0: the finest class).
/// - `Unordered`: seeded random models of a similar scale: first, in shuffled order, the models
///   whose scaled versions span the query's approximate radius (so scale selection finds a
///   version on either side), then the others by how far their range is from it
///   (`distance` = |ln(radius / nearest end)|, 0 inside the range; ties by id).
///
/// Every policy skips the excluded ids (the leave-one-out experiment excludes the query's own
/// model) and depends only on its inputs and the seed: the same call gives the same answer on
/// every platform (shuffles draw from `Rng`, never std:: distributions).

#include <algorithm>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/planner/grasp_source.hpp"
#include "graspdb/shape/shape_index.hpp"

namespace graspdb {

/// What a policy knows of the new model.
struct NeighbourQuery {
  /// Its 3D Zernike descriptor (`ByZernike`).
  ZernikeDescriptor descriptor;
  /// Its label, finest class first (`ByClass`).
  Label label;
  /// Its approximate radius (m; `Unordered`, and scale selection by the planner).
  double approximate_radius = 0.0;
};

/// One neighbour chosen by a policy.
struct Neighbour {
  /// Index into the source's `models()`.
  std::size_t index = 0;
  /// The model's id (`SourceModel::id`).
  std::int64_t id = 0;
  /// The policy's distance (see the file comment); smaller is nearer.
  double distance = 0.0;
  /// Position in the policy's order, 0 first.
  int rank = 0;

  friend bool operator==(const Neighbour&, const Neighbour&) = default;
};

/// A neighbour policy: `select(models, query, k, excluded, seed)` returns at most `k`
/// neighbours, nearest first, none of them with an id in `excluded`; `name` names it
/// ("zernike", "class", "unordered": the CLI's and the experiment's column names).
template <class P>
concept NeighbourPolicy = requires(const P& policy, std::span<const SourceModel> models,
                                   const NeighbourQuery& query, std::size_t k,
                                   std::span<const std::int64_t> excluded, std::uint64_t seed) {
  { policy.select(models, query, k, excluded, seed) } -> std::same_as<std::vector<Neighbour>>;
  { P::name } -> std::convertible_to<std::string_view>;
};

namespace detail {

/// Fisher-Yates shuffle of `items` from `rng` (platform-independent, unlike std::shuffle).
template <class T>
void seeded_shuffle(std::vector<T>& items, Rng& rng) noexcept {
  for (std::size_t i = items.size(); i > 1; --i) {
    const std::size_t j = static_cast<std::size_t>(rng.below(i));
    std::swap(items[i - 1], items[j]);
  }
}

inline void number_neighbours(std::vector<Neighbour>& out) noexcept {
  for (std::size_t r = 0; r < out.size(); ++r) out[r].rank = static_cast<int>(r);
}

}  // namespace detail

/// Nearest Zernike descriptors (L2).
struct ByZernike {
  static constexpr std::string_view name = "zernike";

  /// Throws `Error` when the query has no (or a non-finite) descriptor, a model's descriptor
  /// has another size, or two models share an id.
  std::vector<Neighbour> select(std::span<const SourceModel> models, const NeighbourQuery& query,
                                std::size_t k, std::span<const std::int64_t> excluded,
                                std::uint64_t /*seed*/) const {
    if (query.descriptor.size() == 0) {
      throw Error("zernike neighbours", "query", "has no Zernike descriptor");
    }
    ShapeIndex index(static_cast<std::size_t>(query.descriptor.size()));
    index.reserve(models.size());
    std::unordered_map<std::int64_t, std::size_t> position;
    for (std::size_t i = 0; i < models.size(); ++i) {
      if (models[i].descriptor.size() == 0) continue;
      index.add(models[i].id, models[i].descriptor);
      position.emplace(models[i].id, i);
    }
    std::vector<Neighbour> out;
    for (const ShapeMatch& m : index.k_nearest(query.descriptor, k, ExcludeIds(excluded))) {
      out.push_back({position.at(m.id), m.id, m.distance, 0});
    }
    detail::number_neighbours(out);
    return out;
  }
};

/// Models of the classes of the query's label, finest class first, shuffled within a class by
/// the seed.
struct ByClass {
  static constexpr std::string_view name = "class";

  /// Throws `Error` when the query has no class.
  std::vector<Neighbour> select(std::span<const SourceModel> models, const NeighbourQuery& query,
                                std::size_t k, std::span<const std::int64_t> excluded,
                                std::uint64_t seed) const {
    if (query.label.empty()) throw Error("class neighbours", "query", "has no class");
    const ExcludeIds skip(excluded);
    const std::size_t levels = query.label.size();
    std::vector<std::vector<Neighbour>> by_level(levels);
    for (std::size_t i = 0; i < models.size(); ++i) {
      if (skip(models[i].id)) continue;
      for (std::size_t l = 0; l < levels; ++l) {
        const Label& label = models[i].label;
        if (std::find(label.begin(), label.end(), query.label[l]) != label.end()) {
          by_level[l].push_back({i, models[i].id, static_cast<double>(l), 0});
          break;
        }
      }
    }
    std::vector<Neighbour> out;
    for (std::size_t l = 0; l < levels && out.size() < k; ++l) {
      auto& level = by_level[l];
      std::sort(level.begin(), level.end(), [](const Neighbour& a, const Neighbour& b) { return a.id < b.id; });
      Rng rng = Rng::derived(seed, l);
      detail::seeded_shuffle(level, rng);
      for (const Neighbour& n : level) {
        if (out.size() == k) break;
        out.push_back(n);
      }
    }
    detail::number_neighbours(out);
    return out;
  }
};

/// Random models of a similar scale.
struct Unordered {
  static constexpr std::string_view name = "unordered";

  /// Throws `Error` when the query's approximate radius is not positive and finite.
  std::vector<Neighbour> select(std::span<const SourceModel> models, const NeighbourQuery& query,
                                std::size_t k, std::span<const std::int64_t> excluded,
                                std::uint64_t seed) const {
    const double r = query.approximate_radius;
    if (!(std::isfinite(r) && r > 0.0)) {
      throw Error("unordered neighbours", "query", "approximate radius must be positive and finite");
    }
    const ExcludeIds skip(excluded);
    std::vector<Neighbour> inside, outside;
    for (std::size_t i = 0; i < models.size(); ++i) {
      const SourceModel& m = models[i];
      if (skip(m.id) || m.scales.empty()) continue;
      double lo = m.scales.front().approximate_radius, hi = lo;
      for (const SourceScale& s : m.scales) {
        lo = std::min(lo, s.approximate_radius);
        hi = std::max(hi, s.approximate_radius);
      }
      if (!(lo > 0.0)) continue;
      if (r >= lo && r <= hi) {
        inside.push_back({i, m.id, 0.0, 0});
      } else {
        outside.push_back({i, m.id, std::abs(std::log(r / (r < lo ? lo : hi))), 0});
      }
    }
    std::sort(inside.begin(), inside.end(), [](const Neighbour& a, const Neighbour& b) { return a.id < b.id; });
    Rng rng = Rng::derived(seed, 0);
    detail::seeded_shuffle(inside, rng);
    std::sort(outside.begin(), outside.end(), [](const Neighbour& a, const Neighbour& b) {
      return a.distance < b.distance || (a.distance == b.distance && a.id < b.id);
    });
    std::vector<Neighbour> out;
    for (const auto* group : {&inside, &outside}) {
      for (const Neighbour& n : *group) {
        if (out.size() == k) break;
        out.push_back(n);
      }
    }
    detail::number_neighbours(out);
    return out;
  }
};

static_assert(NeighbourPolicy<ByZernike> && NeighbourPolicy<ByClass> && NeighbourPolicy<Unordered>);

}  // namespace graspdb
