#pragma once
/// \file
/// Exact Ferrari-Canny epsilon without the whole hull: an expanding polytope in wrench space
/// (the EPA idea of GJK's penetration depth, in 6-D).
///
/// P is the convex hull of some of the wrenches, so P is inside the GWS H. Its facets are
/// kept as a closed simplicial complex (each facet knows the facet across each of its six
/// ridges). With n_F, o_F a facet's outward unit normal and origin-relative offset:
/// - lower bound: every ray from the origin leaves P through some facet F at a distance of at
///   least o_F, so the ball of radius min_F o_F lies in P, hence in H: epsilon >= min o_F;
/// - upper bound: H lies in the half-space {x : n . x <= h(n)} for any unit n, with
///   h(n) = max_i w_i . n its support value, so epsilon <= h(n_F).
/// Each step takes the facet nearest the origin (a heap), queries the support in its normal
/// and stops when the two bounds meet within 1e-12 x scale; otherwise the support point is
/// beyond that facet and is added: the facets it sees (a flood fill over neighbours from the
/// nearest one) are replaced by the cone from the point to their horizon. Facets far from
/// the origin are never refined, so P stays a small part of H. The same loop first grows P
/// around the origin when the start simplex does not contain it (negative offsets come out
/// of the heap first), and stops with "origin outside" as soon as some h(n_F) is at most the
/// closure margin.
///
/// Hyperplanes are solved relative to the centroid c of the start simplex, m . (x - c) = 1,
/// which keeps every solve as well conditioned as the start simplex whatever the distance of
/// the origin (offsets near 0 are the closure boundary, not an ill-conditioned system). A new
/// facet's plane is first interpolated in the pencil of the two planes through its horizon
/// ridge (30 flops), and re-solved from its six vertices when it reaches the top of the heap,
/// so the facet that certifies the answer always has a directly solved plane. Any
/// inconsistency (a walk that does not close, a support point that is already a vertex, a
/// facet that is not convex with its predecessor, a start simplex thinner than 1e-7 x scale
/// around its centroid) returns `failed`, and the caller falls back to Qhull.

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <functional>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/LU>

#include "graspdb/quality/detail/affine_span.hpp"
#include "graspdb/quality/wrench_space.hpp"

namespace graspdb::detail {

enum class PolytopeOutcome { converged, origin_outside, failed };

struct PolytopeResult {
  PolytopeOutcome outcome = PolytopeOutcome::failed;
  /// The certified epsilon when `converged`.
  double epsilon = 0.0;
  /// The unit direction d of the smallest support value found: h(d) is within the tolerance
  /// of epsilon, so d is the outward normal of a facet of H nearest the origin.
  Wrench normal = Wrench::Zero();
  /// Points added to the start simplex.
  int iterations = 0;
  /// Facets created in all.
  int facets = 0;
  /// Points added while the origin was still outside the polytope.
  int outside_iterations = 0;
};

class ExpandingPolytope {
 public:
  /// Certification and visibility tolerance, relative to the wrench scale.
  static constexpr double tolerance = 1e-12;

  /// Runs on `w` (largest norm `scale`) from the simplex of `start` (status `ok`).
  PolytopeResult run(const WrenchColumns& w, double scale, const AffineSpan& start) noexcept {
    PolytopeResult result;
    const Eigen::Index n = w.cols();
    facets_.clear();
    heap_.clear();
    is_vertex_.assign(static_cast<std::size_t>(n), 0);
    center_.setZero();
    for (const Eigen::Index v : start.vertex) center_ += w.col(v);
    center_ /= 7.0;
    shifted_ = w.colwise() - center_;
    tol_ = tolerance * scale;
    const double margin = closure_margin * scale;

    for (int i = 0; i < 7; ++i) {
      Facet f;
      int slot = 0;
      for (int j = 0; j < 7; ++j) {
        if (j == i) continue;
        f.vertex[static_cast<std::size_t>(slot)] =
            static_cast<std::int32_t>(start.vertex[static_cast<std::size_t>(j)]);
        f.neighbour[static_cast<std::size_t>(slot)] = j;
        ++slot;
      }
      // A start simplex this thin would make every plane solve ill-conditioned.
      if (!solve_plane(f) || !(f.norm_inv > 1e-7 * scale)) return result;
      facets_.push_back(f);
      push(i);
      is_vertex_[static_cast<std::size_t>(start.vertex[static_cast<std::size_t>(i)])] = 1;
    }

    double upper = std::numeric_limits<double>::infinity();
    upper_ = upper;
    Wrench upper_normal = Wrench::Zero();
    for (int step = 0; step <= n; ++step) {
      const std::int32_t id = pop();
      if (id < 0) return result;
      Facet& f = facets_[static_cast<std::size_t>(id)];
      if (!f.exact) {
        if (!solve_plane(f)) return result;
        if (!heap_.empty() && f.offset > heap_.front().first + tol_) {
          push(id);
          --step;
          continue;
        }
      }
      const Wrench normal = f.m * f.norm_inv;
      Eigen::Index farthest = 0;
      support_.noalias() = normal.transpose() * w;
      const double support = support_.maxCoeff(&farthest);
      if (support < upper) {
        upper = support;
        upper_normal = normal;
        upper_ = upper;
      }
      if (upper <= margin) {
        result.outcome = PolytopeOutcome::origin_outside;
        return result;
      }
      if (upper - f.offset <= tol_) {
        result.outcome =
            f.offset > margin ? PolytopeOutcome::converged : PolytopeOutcome::origin_outside;
        result.epsilon = f.offset;
        result.normal = upper_normal;
        result.facets = static_cast<int>(facets_.size());
        return result;
      }
      if (is_vertex_[static_cast<std::size_t>(farthest)]) return result;
      if (f.offset <= 0.0) ++result.outside_iterations;
      if (!expand(id, static_cast<std::int32_t>(farthest))) return result;
      is_vertex_[static_cast<std::size_t>(farthest)] = 1;
      ++result.iterations;
    }
    return result;
  }

 private:
  struct Facet {
    std::array<std::int32_t, 6> vertex{};
    /// The facet across the ridge opposite vertex[k].
    std::array<std::int32_t, 6> neighbour{};
    /// The hyperplane m . (x - c) = 1.
    Wrench m = Wrench::Zero();
    /// 1 / |m|, the distance from c.
    double norm_inv = 0.0;
    /// n . x <= offset inside, n = m / |m|.
    double offset = 0.0;
    std::uint32_t stamp = 0;
    /// Bit k: neighbour[k] was replaced by a new facet in the current step.
    std::uint8_t horizon = 0;
    bool visible = false;
    bool alive = true;
    bool exact = false;
  };

  bool set_plane(Facet& f, const Wrench& m) const noexcept {
    const double norm = m.norm();
    if (!(norm > 0.0) || !std::isfinite(norm)) return false;
    f.m = m;
    f.norm_inv = 1.0 / norm;
    f.offset = (1.0 + m.dot(center_)) * f.norm_inv;
    return true;
  }

  bool solve_plane(Facet& f) const noexcept {
    Eigen::Matrix<double, 6, 6> a;
    for (int k = 0; k < 6; ++k) a.row(k) = shifted_.col(f.vertex[static_cast<std::size_t>(k)]).transpose();
    const Eigen::PartialPivLU<Eigen::Matrix<double, 6, 6>> lu(a);
    Wrench m = lu.solve(Wrench::Ones());
    m += lu.solve(Wrench::Ones() - a * m);
    f.exact = true;
    return set_plane(f, m);
  }

  void push(std::int32_t id) {
    heap_.emplace_back(facets_[static_cast<std::size_t>(id)].offset, id);
    std::push_heap(heap_.begin(), heap_.end(), std::greater<>());
  }

  std::int32_t pop() noexcept {
    while (!heap_.empty()) {
      std::pop_heap(heap_.begin(), heap_.end(), std::greater<>());
      const std::int32_t id = heap_.back().second;
      heap_.pop_back();
      if (facets_[static_cast<std::size_t>(id)].alive) return id;
    }
    return -1;
  }

  static int slot_of(const std::array<std::int32_t, 6>& list, std::int32_t value) noexcept {
    unsigned mask = 0;
    for (unsigned k = 0; k < 6; ++k) mask |= static_cast<unsigned>(list[k] == value) << k;
    return mask != 0 ? std::countr_zero(mask) : -1;
  }

  /// Replaces the facets that `point` sees, starting from `seed`, by the cone to their horizon.
  bool expand(std::int32_t seed, std::int32_t point) {
    ++stamp_;
    const Wrench p = shifted_.col(point);
    stack_.clear();
    visible_.clear();
    horizon_.clear();
    {
      Facet& s = facets_[static_cast<std::size_t>(seed)];
      s.stamp = stamp_;
      s.visible = true;
      s.horizon = 0;
      stack_.push_back(seed);
      visible_.push_back(seed);
    }
    while (!stack_.empty()) {
      const std::int32_t g = stack_.back();
      stack_.pop_back();
      for (int k = 0; k < 6; ++k) {
        const std::int32_t nb = facets_[static_cast<std::size_t>(g)].neighbour[static_cast<std::size_t>(k)];
        Facet& other = facets_[static_cast<std::size_t>(nb)];
        if (other.stamp != stamp_) {
          other.stamp = stamp_;
          other.horizon = 0;
          other.visible = (other.m.dot(p) - 1.0) * other.norm_inv > tol_;
          if (other.visible) {
            stack_.push_back(nb);
            visible_.push_back(nb);
            continue;
          }
        } else if (other.visible) {
          continue;
        }
        horizon_.push_back({g, k});
      }
    }

    const std::size_t first_new = facets_.size();
    for (const Ridge& ridge : horizon_) {
      const auto gi = static_cast<std::size_t>(ridge.facet);
      const auto k = static_cast<std::size_t>(ridge.slot);
      const std::int32_t across = facets_[gi].neighbour[k];
      const auto id = static_cast<std::int32_t>(facets_.size());
      Facet x;
      x.vertex = facets_[gi].vertex;
      x.vertex[k] = point;
      x.neighbour.fill(-1);
      x.neighbour[k] = across;
      const Facet& g = facets_[gi];
      const Facet& h = facets_[static_cast<std::size_t>(across)];
      const double ag = g.m.dot(p), ah = h.m.dot(p);
      const double gap = ag - ah;
      bool planed = false;
      if (gap > 1e-3 * ag && ag > 1.0) {
        planed = set_plane(x, g.m + ((ag - 1.0) / gap) * (h.m - g.m));
      }
      if (!planed && !solve_plane(x)) return false;
      // The vertex the new facet replaces must stay inside it.
      const Wrench dropped = shifted_.col(g.vertex[k]);
      if ((x.m.dot(dropped) - 1.0) * x.norm_inv > 1e3 * tol_) return false;
      Facet& hm = facets_[static_cast<std::size_t>(across)];
      const int back = slot_of(hm.neighbour, ridge.facet);
      if (back < 0) return false;
      hm.neighbour[static_cast<std::size_t>(back)] = id;
      facets_.push_back(x);
      Facet& gm = facets_[gi];
      gm.neighbour[k] = id;
      gm.horizon = static_cast<std::uint8_t>(gm.horizon | (1u << k));
    }

    for (std::size_t r = 0; r < horizon_.size(); ++r) {
      const Ridge& ridge = horizon_[r];
      const std::size_t xi = first_new + r;
      for (int j = 0; j < 6; ++j) {
        if (facets_[xi].neighbour[static_cast<std::size_t>(j)] >= 0) continue;
        std::int32_t c = ridge.facet;
        std::int32_t drop = facets_[static_cast<std::size_t>(c)].vertex[static_cast<std::size_t>(j)];
        std::int32_t kept = facets_[static_cast<std::size_t>(c)].vertex[static_cast<std::size_t>(ridge.slot)];
        std::int32_t found = -1;
        for (int walk = 0; walk < 256; ++walk) {
          const Facet& cf = facets_[static_cast<std::size_t>(c)];
          const int t = slot_of(cf.vertex, drop);
          if (t < 0) return false;
          const std::int32_t next = cf.neighbour[static_cast<std::size_t>(t)];
          if (cf.horizon & (1u << t)) {
            found = next;
            break;
          }
          const Facet& df = facets_[static_cast<std::size_t>(next)];
          if (df.stamp != stamp_ || !df.visible) return false;
          const int s = slot_of(df.neighbour, c);
          if (s < 0) return false;
          drop = kept;
          kept = df.vertex[static_cast<std::size_t>(s)];
          c = next;
        }
        if (found < 0) return false;
        // The new facet found copies the layout of c with `drop` replaced by the point, and
        // it shares the ridge opposite `kept` with this one.
        const int back = slot_of(facets_[static_cast<std::size_t>(c)].vertex, kept);
        Facet& y = facets_[static_cast<std::size_t>(found)];
        if (back < 0 || y.neighbour[static_cast<std::size_t>(back)] >= 0) return false;
        y.neighbour[static_cast<std::size_t>(back)] = static_cast<std::int32_t>(xi);
        facets_[xi].neighbour[static_cast<std::size_t>(j)] = found;
      }
    }

    for (const std::int32_t v : visible_) facets_[static_cast<std::size_t>(v)].alive = false;
    // Epsilon is at most the best support value so far, and the loop ends once the heap's
    // smallest offset reaches it: facets beyond it never need to come out of the heap.
    for (std::size_t id = first_new; id < facets_.size(); ++id) {
      if (facets_[id].offset <= upper_ + 1e3 * tol_) push(static_cast<std::int32_t>(id));
    }
    return true;
  }

  struct Ridge {
    std::int32_t facet;
    int slot;
  };

  std::vector<Facet> facets_;
  std::vector<std::pair<double, std::int32_t>> heap_;
  std::vector<std::int32_t> stack_;
  std::vector<std::int32_t> visible_;
  std::vector<Ridge> horizon_;
  std::vector<char> is_vertex_;
  WrenchMatrix shifted_;
  Eigen::RowVectorXd support_;
  Wrench center_ = Wrench::Zero();
  double tol_ = 0.0;
  double upper_ = 0.0;
  std::uint32_t stamp_ = 0;
};

}  // namespace graspdb::detail
