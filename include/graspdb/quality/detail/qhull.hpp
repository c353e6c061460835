#pragma once
/// \file
/// One convex hull (6-D wrench spaces, 3-D force spaces) through Qhull's reentrant C library (libqhull_r, Debian libqhull-dev),
/// owned by an RAII object: one `qhT` context per hull, so hulls may be built from many
/// threads at once without the global lock GraspIt! needs for the non-reentrant library.
///
/// Options: `qhull Qt` builds the exact hull without joggle (`QJ` would perturb epsilon by up
/// to about 1e-4); Qhull's defaults in 6-D add exact pre-merges (`Qx`) and `C-0`, merging only
/// facets that are coplanar within round-off, and `Qt` triangulates the merged facets (the
/// triangles keep their facet's hyperplane). `FA` is added when the volume is wanted: Qhull
/// then computes the total area and volume (`qh->totvol`) before returning. Qhull's messages
/// go to a small in-memory stream and are never printed; its errors (a `longjmp` inside
/// `qh_new_qhull`) come back as a non-zero exit code.
///
/// Including this header brings in libqhull_r.h and with it Qhull's macros (`True`,
/// `False`, `FORALLfacets`, `qh_ALL`, ...).

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <span>
#include <vector>

#include <libqhull_r/libqhull_r.h>

#include "graspdb/core/types.hpp"

namespace graspdb::detail {

class QhullHull {
 public:
  /// Builds the hull of `points`; `with_volume` also computes its 6-D volume.
  QhullHull(std::span<const Wrench> points, bool with_volume) noexcept {
    build(points.empty() ? nullptr : points.front().data(), 6, points.size(), with_volume);
  }

  /// Builds the hull of `count` points of dimension `dim` stored contiguously at `data`.
  QhullHull(const double* data, int dim, std::size_t count, bool with_volume) noexcept {
    build(data, dim, count, with_volume);
  }

  ~QhullHull() {
    if (started_) {
      qh_freeqhull(qh_, !qh_ALL);
      int unfreed_long = 0, unfreed_total = 0;
      qh_memfreeshort(qh_, &unfreed_long, &unfreed_total);
    }
    std::free(qh_);
    std::free(coordinates_);
    if (sink_ != nullptr) std::fclose(sink_);
  }

  QhullHull(const QhullHull&) = delete;
  QhullHull& operator=(const QhullHull&) = delete;

  /// True when the hull was built.
  bool ok() const noexcept { return started_ && exit_code_ == 0; }
  /// The hull needed Q12 (wide merges): its volume is sound to the merge width, its facets
  /// are not exact enough for epsilon.
  bool wide() const noexcept { return wide_; }
  /// The 6-D volume (requires `with_volume`).
  double volume() const noexcept { return volume_; }

  /// Calls `f(normal, offset)` for every facet: the outward unit normal (dim doubles) and the
  /// offset with normal . x + offset <= 0 inside the hull.
  template <typename F>
  void for_each_facet(F&& f) const {
    if (!ok()) return;
    for (facetT* facet = qh_->facet_list; facet != nullptr && facet->next != nullptr;
         facet = facet->next) {
      f(static_cast<const double*>(facet->normal), static_cast<double>(facet->offset));
    }
  }

 private:
  void build(const double* data, int dim, std::size_t count, bool with_volume) noexcept {
    qh_ = static_cast<qhT*>(std::calloc(1, sizeof(qhT)));
    sink_ = fmemopen(message_, sizeof message_ - 1, "w");
    if (qh_ == nullptr || sink_ == nullptr || count == 0) return;
    const std::size_t n = count * static_cast<std::size_t>(dim);
    coordinates_ = static_cast<coordT*>(std::malloc(n * sizeof(coordT)));
    if (coordinates_ == nullptr) return;
    for (std::size_t i = 0; i < n; ++i) coordinates_[i] = data[i];
    // A near-coplanar set (many contacts on one flat face) can make Qhull's merges "wide"
    // (qh_ERRwide); Q12 accepts those merges, so such a set is retried with it, and the
    // result is marked `wide`: good for the volume, not for epsilon.
    for (const bool wide : {false, true}) {
      char options[24] = "qhull Qt";
      if (with_volume) std::strcat(options, " FA");
      if (wide) std::strcat(options, " Q12");
      if (started_) {
        qh_freeqhull(qh_, !qh_ALL);
        int unfreed_long = 0, unfreed_total = 0;
        qh_memfreeshort(qh_, &unfreed_long, &unfreed_total);
        for (std::size_t i = 0; i < n; ++i) coordinates_[i] = data[i];
      }
      qh_zero(qh_, sink_);
      exit_code_ = qh_new_qhull(qh_, dim, static_cast<int>(count), coordinates_, False, options,
                                nullptr, sink_);
      started_ = true;
      wide_ = wide;
      if (exit_code_ != qh_ERRwide) break;
    }
    if (exit_code_ == 0) {
      for (facetT* facet = qh_->facet_list; facet != nullptr && facet->next != nullptr;
           facet = facet->next) {
        if (facet->normal == nullptr) exit_code_ = qh_ERRother;
      }
    }
    if (exit_code_ == 0 && with_volume) {
      if (qh_->hasAreaVolume) {
        volume_ = qh_->totvol;
      } else {
        exit_code_ = qh_ERRother;
      }
    }
  }

  qhT* qh_ = nullptr;
  coordT* coordinates_ = nullptr;
  std::FILE* sink_ = nullptr;
  char message_[512] = {};
  int exit_code_ = -1;
  bool started_ = false;
  bool wide_ = false;
  double volume_ = 0.0;
};

}  // namespace graspdb::detail
