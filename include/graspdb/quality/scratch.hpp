#pragma once
/// \file
/// Reusable working memory of the fast quality paths (closure test, expanding polytope), so
/// that evaluating grasp after grasp allocates nothing once the buffers have grown.

#include "graspdb/quality/detail/expanding_polytope.hpp"
#include "graspdb/quality/detail/nnls.hpp"

namespace graspdb {

/// Scratch for `epsilon_quality`, `form_closure` and `grasp_quality`. Not thread-safe
/// itself: give each thread its own (the functions are otherwise free of shared state).
class QualityScratch {
 public:
  struct Buffers {
    detail::WrenchMatrix residual;
    detail::NnlsScratch nnls;
    detail::ExpandingPolytope polytope;
  };
  /// The buffers themselves, for the metric implementations.
  Buffers& buffers() noexcept { return buffers_; }

 private:
  Buffers buffers_;
};

}  // namespace graspdb
