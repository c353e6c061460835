#pragma once
/// \file
/// libccd (double precision) behind templates: for every shape type one static support
/// callback and one centre callback are instantiated, so libccd reaches the shape's own
/// `support` through a plain function pointer with no virtual dispatch. Objects are posed
/// in a common frame by a rotation and a translation.

#include <ccd/ccd.h>

#include <cstdint>

#include "graspdb/core/types.hpp"
#include "graspdb/geometry/convex_shapes.hpp"

namespace graspdb::detail {

/// A shape placed by `rotation` and `translation` for libccd.
template <ConvexShape S>
struct CcdPosed {
  const S* shape;
  Mat3 rotation;
  Vec3 translation;
};

/// A shape in its own frame for libccd (the other object is expressed in that frame).
template <ConvexShape S>
struct CcdLocal {
  const S* shape;
};

/// A triangle (a convex shape too) given by its corners in the common frame.
struct CcdTriangle {
  Vec3 a, b, c;
};

inline Vec3 ccd_to_vec(const ccd_vec3_t* v) noexcept { return {v->v[0], v->v[1], v->v[2]}; }

inline void ccd_from_vec(const Vec3& p, ccd_vec3_t* out) noexcept {
  out->v[0] = p.x();
  out->v[1] = p.y();
  out->v[2] = p.z();
}

template <class Object>
struct CcdCallbacks;

template <ConvexShape S>
struct CcdCallbacks<CcdPosed<S>> {
  static void support(const void* object, const ccd_vec3_t* dir, ccd_vec3_t* out) noexcept {
    const auto& o = *static_cast<const CcdPosed<S>*>(object);
    const Vec3 local = o.rotation.transpose() * ccd_to_vec(dir);
    ccd_from_vec(o.rotation * o.shape->support(local) + o.translation, out);
  }
  static void center(const void* object, ccd_vec3_t* out) noexcept {
    const auto& o = *static_cast<const CcdPosed<S>*>(object);
    ccd_from_vec(o.rotation * shape_center(*o.shape) + o.translation, out);
  }
};

template <ConvexShape S>
struct CcdCallbacks<CcdLocal<S>> {
  static void support(const void* object, const ccd_vec3_t* dir, ccd_vec3_t* out) noexcept {
    ccd_from_vec(static_cast<const CcdLocal<S>*>(object)->shape->support(ccd_to_vec(dir)), out);
  }
  static void center(const void* object, ccd_vec3_t* out) noexcept {
    ccd_from_vec(shape_center(*static_cast<const CcdLocal<S>*>(object)->shape), out);
  }
};

template <>
struct CcdCallbacks<CcdTriangle> {
  static void support(const void* object, const ccd_vec3_t* dir, ccd_vec3_t* out) noexcept {
    const auto& t = *static_cast<const CcdTriangle*>(object);
    const Vec3 d = ccd_to_vec(dir);
    const double da = d.dot(t.a), db = d.dot(t.b), dc = d.dot(t.c);
    ccd_from_vec(da >= db ? (da >= dc ? t.a : t.c) : (db >= dc ? t.b : t.c), out);
  }
  static void center(const void* object, ccd_vec3_t* out) noexcept {
    const auto& t = *static_cast<const CcdTriangle*>(object);
    ccd_from_vec((t.a + t.b + t.c) / 3.0, out);
  }
};

/// libccd settings for two objects: the callbacks of their types and tolerances fit for
/// metre-scale geometry (libccd's defaults of 1e-4 would be a tenth of a millimetre).
template <class A, class B>
ccd_t ccd_settings() noexcept {
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = &CcdCallbacks<A>::support;
  ccd.support2 = &CcdCallbacks<B>::support;
  ccd.center1 = &CcdCallbacks<A>::center;
  ccd.center2 = &CcdCallbacks<B>::center;
  ccd.max_iterations = 128;
  ccd.epa_tolerance = 1e-10;
  ccd.mpr_tolerance = 1e-12;
  ccd.dist_tolerance = 1e-12;
  return ccd;
}

/// libccd's GJK intersection test of two objects.
template <class A, class B>
bool ccd_gjk_intersect(const A& a, const B& b) noexcept {
  const ccd_t ccd = ccd_settings<A, B>();
  return ccdGJKIntersect(&a, &b, &ccd) != 0;
}

/// libccd's MPR intersection test of two objects.
template <class A, class B>
bool ccd_mpr_intersect(const A& a, const B& b) noexcept {
  const ccd_t ccd = ccd_settings<A, B>();
  return ccdMPRIntersect(&a, &b, &ccd) != 0;
}

/// MPR penetration of `b` into `a`: moving `b` by `depth * direction` separates them;
/// `position` is a point of the overlap. False when they do not overlap.
template <class A, class B>
bool ccd_mpr_penetration(const A& a, const B& b, double& depth, Vec3& direction,
                         Vec3& position) noexcept {
  const ccd_t ccd = ccd_settings<A, B>();
  ccd_real_t d = 0.0;
  ccd_vec3_t dir, pos;
  if (ccdMPRPenetration(&a, &b, &ccd, &d, &dir, &pos) != 0) return false;
  depth = d;
  direction = ccd_to_vec(&dir);
  position = ccd_to_vec(&pos);
  return true;
}

}  // namespace graspdb::detail
