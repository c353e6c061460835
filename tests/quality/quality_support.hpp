#pragma once
// Seeded random grasps and wrench sets for the quality tests: realistic grasps on a sphere and
// the near-degenerate families where a hull algorithm is most likely to go wrong.

#include <cmath>
#include <random>
#include <vector>

#include "graspdb/contact/point_with_friction.hpp"
#include "graspdb/contact/soft_finger.hpp"
#include "graspdb/contact/wrenches.hpp"
#include "graspdb/quality/detail/qhull.hpp"

namespace graspdb::testing {

// Draws in a fixed order (function arguments are evaluated in an unspecified order, which
// would make the sequences differ between compilers).
inline Vec3 gaussian3(std::mt19937_64& rng) {
  std::normal_distribution<double> gauss;
  Vec3 v;
  for (int k = 0; k < 3; ++k) v[k] = gauss(rng);
  return v;
}

inline double uniform(std::mt19937_64& rng, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(rng);
}

/// Contacts on the unit sphere, inward normals tilted by about `tilt` radians at random.
inline std::vector<Contact> sphere_grasp(std::mt19937_64& rng, int contacts, double mu,
                                         double tilt = 0.4) {
  std::vector<Contact> out;
  for (int i = 0; i < contacts; ++i) {
    const Vec3 p = gaussian3(rng).normalized();
    out.push_back(make_contact(p, -p + tilt * gaussian3(rng), mu));
  }
  return out;
}

template <typename Model>
std::vector<Wrench> wrenches(const Model& model, const std::vector<Contact>& contacts,
                             const WrenchFrame& frame = {}) {
  return contact_wrenches(model, std::span<const Contact>(contacts), frame);
}

/// Outward normal and distance of Qhull's facet nearest the origin (origin inside).
struct NearestFacet {
  Wrench normal = Wrench::Zero();
  double distance = 0.0;
  bool found = false;
};

inline NearestFacet qhull_nearest_facet(const std::vector<Wrench>& w) {
  NearestFacet nearest;
  const detail::QhullHull hull(w, false);
  nearest.distance = 1e300;
  hull.for_each_facet([&](const double* normal, double offset) {
    if (-offset < nearest.distance) {
      nearest.distance = -offset;
      for (int k = 0; k < 6; ++k) nearest.normal[k] = normal[k];
      nearest.found = true;
    }
  });
  return nearest;
}

/// The families of random wrench sets the fast-versus-Qhull agreement runs over.
enum class Family {
  point_grasp,      // 3-4 point contacts, 4 or 6 edges, random mu, centre and torque scale
  point_grasp_8,    // 3 point contacts of 8 edges (24 wrenches)
  soft_pair,        // 2 soft fingers (24 wrenches): closure only through torsion
  antipodal_pairs,  // 2 pairs of contacts antipodal within 1e-7
  planar,           // 4 contacts in one plane, in-plane normals, exactly or nearly
  duplicates,       // every wrench twice, some copies jittered by 1e-13
  near_boundary,    // a grasp translated so the origin is 1e-13 .. 1e-3 from a facet
  thin,             // a centred cloud of thickness 1e-9 .. 1e-3 in a random direction
  cloud,            // a Gaussian cloud with a random offset
  scaled,           // a point grasp scaled by 1e-6 .. 1e6
  count
};

inline std::vector<Wrench> random_set(std::mt19937_64& rng, Family family) {
  switch (family) {
    case Family::point_grasp: {
      const int k = rng() % 2 == 0 ? 3 : 4;
      const auto contacts = sphere_grasp(rng, k, uniform(rng, 0.2, 1.2));
      const WrenchFrame frame{0.2 * gaussian3(rng), uniform(rng, 0.5, 2.0)};
      if (rng() % 2 == 0) return wrenches(PointWithFriction<4>{}, contacts, frame);
      return wrenches(PointWithFriction<6>{}, contacts, frame);
    }
    case Family::point_grasp_8:
      return wrenches(PointWithFriction<8>{}, sphere_grasp(rng, 3, uniform(rng, 0.3, 1.0)));
    case Family::soft_pair: {
      const Vec3 p = gaussian3(rng).normalized();
      const Vec3 e = 0.05 * gaussian3(rng);
      const std::vector<Contact> contacts{make_contact(p, -p + e, 0.8),
                                          make_contact(-p, p + e, 0.8)};
      SoftFinger<4> model;
      model.torsion_radius = uniform(rng, 0.02, 0.3);
      return wrenches(model, contacts);
    }
    case Family::antipodal_pairs: {
      std::vector<Contact> contacts;
      for (int i = 0; i < 2; ++i) {
        const Vec3 p = gaussian3(rng).normalized();
        const Vec3 e = 1e-7 * gaussian3(rng);
        contacts.push_back(make_contact(p, -p, uniform(rng, 0.01, 0.3)));
        contacts.push_back(make_contact(-p + e, p + e, uniform(rng, 0.01, 0.3)));
      }
      return wrenches(PointWithFriction<4>{}, contacts);
    }
    case Family::planar: {
      const double lift = rng() % 2 == 0 ? 0.0 : 1e-8;
      std::vector<Contact> contacts;
      for (int i = 0; i < 4; ++i) {
        const double a = uniform(rng, 0.0, 6.283185307179586);
        const Vec3 p(std::cos(a), std::sin(a), lift * uniform(rng, -1.0, 1.0));
        const double tx = 0.3 * uniform(rng, -1.0, 1.0);
        const Vec3 tilt(tx, 0.3 * uniform(rng, -1.0, 1.0), 0.0);
        contacts.push_back(make_contact(p, -p + tilt, uniform(rng, 0.2, 1.0)));
      }
      return wrenches(PointWithFriction<4>{}, contacts);
    }
    case Family::duplicates: {
      auto w = wrenches(PointWithFriction<4>{}, sphere_grasp(rng, 3, uniform(rng, 0.3, 1.0)));
      const std::size_t n = w.size();
      for (std::size_t i = 0; i < n; ++i) {
        Wrench copy = w[i];
        if (i % 3 == 0) copy[static_cast<Eigen::Index>(i % 6)] += 1e-13;
        w.push_back(copy);
      }
      return w;
    }
    case Family::near_boundary: {
      auto w = wrenches(PointWithFriction<4>{}, sphere_grasp(rng, 4, uniform(rng, 0.3, 1.0)));
      const NearestFacet f = qhull_nearest_facet(w);
      if (f.found && f.distance > 0.0) {
        double delta = std::pow(10.0, uniform(rng, -13.0, -3.0));
        if (rng() % 4 == 0) delta = -delta;
        for (Wrench& x : w) x -= (f.distance - delta) * f.normal;
      }
      return w;
    }
    case Family::thin: {
      const int n = 16 + static_cast<int>(rng() % 9);
      const double thickness = std::pow(10.0, uniform(rng, -9.0, -3.0));
      Wrench axis;
      for (int k = 0; k < 6; ++k) axis[k] = uniform(rng, -1.0, 1.0);
      axis.normalize();
      std::vector<Wrench> w(static_cast<std::size_t>(n));
      std::normal_distribution<double> gauss;
      for (Wrench& x : w) {
        for (int k = 0; k < 6; ++k) x[k] = gauss(rng);
        x += (thickness * gauss(rng) - x.dot(axis)) * axis;
      }
      return w;
    }
    case Family::cloud: {
      const int n = 12 + static_cast<int>(rng() % 19);
      Wrench offset;
      std::normal_distribution<double> gauss;
      for (int k = 0; k < 6; ++k) offset[k] = 0.4 * gauss(rng);
      std::vector<Wrench> w(static_cast<std::size_t>(n));
      for (Wrench& x : w) {
        for (int k = 0; k < 6; ++k) x[k] = gauss(rng) + offset[k];
      }
      return w;
    }
    case Family::scaled: {
      auto w = wrenches(PointWithFriction<4>{}, sphere_grasp(rng, 4, uniform(rng, 0.3, 1.0)));
      const double s = std::pow(10.0, uniform(rng, -6.0, 6.0));
      for (Wrench& x : w) x *= s;
      return w;
    }
    case Family::count:
      break;
  }
  return {};
}

inline const char* family_name(Family family) {
  constexpr const char* names[] = {"point_grasp", "point_grasp_8", "soft_pair",
                                   "antipodal_pairs", "planar", "duplicates",
                                   "near_boundary", "thin", "cloud", "scaled"};
  return names[static_cast<int>(family)];
}

}  // namespace graspdb::testing
