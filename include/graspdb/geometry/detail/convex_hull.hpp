#pragma once
/// \file
/// The vertex graph of a 3-D convex hull, built by quickhull. A polytope's support query
/// climbs this graph: a vertex no neighbour of which lies further along a direction is the
/// farthest of all (the simplex method's optimality argument), so a query visits a few
/// dozen vertices instead of all of them.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include "graspdb/core/types.hpp"

namespace graspdb::detail {

/// Hull vertices (indices into the input points) and their adjacency in compressed rows:
/// the neighbours of hull vertex k are `neighbours[offsets[k] .. offsets[k + 1])`, given as
/// positions in `vertices`.
struct HullGraph {
  std::vector<std::uint32_t> vertices;
  std::vector<std::uint32_t> offsets;
  std::vector<std::uint32_t> neighbours;
};

struct HullFace {
  std::array<std::uint32_t, 3> v{};
  /// nb[k]: the face across the edge v[k] -> v[(k + 1) % 3].
  std::array<std::int32_t, 3> nb{-1, -1, -1};
  Vec3 normal = Vec3::Zero();
  double offset = 0.0;
  std::vector<std::uint32_t> outside;
  bool alive = true;

  double height(const Vec3& p) const noexcept { return normal.dot(p) - offset; }
};

struct HullHorizonEdge {
  std::uint32_t from;
  std::uint32_t to;
  std::int32_t beyond;  // the non-visible face on the other side
};

inline bool hull_make_face(std::span<const Vec3> p, std::uint32_t a, std::uint32_t b,
                           std::uint32_t c, HullFace& face) {
  const Vec3 n = (p[b] - p[a]).cross(p[c] - p[a]);
  const double length = n.norm();
  if (!(length > 0.0)) return false;
  face.v = {a, b, c};
  face.normal = n / length;
  face.offset = face.normal.dot(p[a]);
  return true;
}

/// The hull's faces by quickhull (those with `alive` set; each wound counter-clockwise seen
/// from outside, its `normal` outward), or nullopt when the points are coplanar within the
/// tolerance (1e-10 of the coordinate scale) or rounding made the construction inconsistent;
/// callers then fall back to scanning every point. Points within the tolerance of the hull's
/// surface are not hull vertices, so a climbed support is short of the true one by at most
/// that tolerance.
inline std::optional<std::vector<HullFace>> hull_faces(std::span<const Vec3> p) {
  const std::size_t n = p.size();
  if (n < 4 || n >= std::numeric_limits<std::int32_t>::max()) return std::nullopt;
  double scale = 0.0;
  for (const Vec3& q : p) scale = std::max(scale, q.cwiseAbs().maxCoeff());
  const double eps = 1e-10 * scale;
  if (!(scale > 0.0) || !std::isfinite(scale)) return std::nullopt;

  // Initial tetrahedron: the farthest pair among the axis extremes, the point farthest from
  // their line, the point farthest from the plane of the three.
  std::array<std::uint32_t, 6> extreme{};
  for (std::uint32_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) {
      if (p[i][k] < p[extreme[2 * k]][k]) extreme[2 * k] = i;
      if (p[i][k] > p[extreme[2 * k + 1]][k]) extreme[2 * k + 1] = i;
    }
  }
  std::uint32_t i0 = 0, i1 = 0;
  double best = -1.0;
  for (std::uint32_t a : extreme) {
    for (std::uint32_t b : extreme) {
      const double d = (p[a] - p[b]).squaredNorm();
      if (d > best) best = d, i0 = a, i1 = b;
    }
  }
  if (std::sqrt(best) <= eps) return std::nullopt;
  const Vec3 axis = (p[i1] - p[i0]).normalized();
  std::uint32_t i2 = 0;
  best = -1.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double d = (p[i] - p[i0]).cross(axis).norm();
    if (d > best) best = d, i2 = i;
  }
  if (best <= eps) return std::nullopt;
  const Vec3 plane = (p[i1] - p[i0]).cross(p[i2] - p[i0]).normalized();
  std::uint32_t i3 = 0;
  best = -1.0;
  for (std::uint32_t i = 0; i < n; ++i) {
    const double d = std::abs(plane.dot(p[i] - p[i0]));
    if (d > best) best = d, i3 = i;
  }
  if (best <= eps) return std::nullopt;

  std::vector<HullFace> faces;
  const std::array<std::uint32_t, 4> tet{i0, i1, i2, i3};
  for (int omit = 0; omit < 4; ++omit) {
    std::array<std::uint32_t, 3> f{};
    for (int k = 0, j = 0; k < 4; ++k) {
      if (k != omit) f[static_cast<std::size_t>(j++)] = tet[static_cast<std::size_t>(k)];
    }
    HullFace face;
    if (!hull_make_face(p, f[0], f[1], f[2], face)) return std::nullopt;
    if (face.height(p[tet[static_cast<std::size_t>(omit)]]) > 0.0) {
      if (!hull_make_face(p, f[0], f[2], f[1], face)) return std::nullopt;
    }
    faces.push_back(std::move(face));
  }
  for (std::size_t f = 0; f < 4; ++f) {
    for (std::size_t k = 0; k < 3; ++k) {
      const std::uint32_t u = faces[f].v[k], w = faces[f].v[(k + 1) % 3];
      for (std::size_t g = 0; g < 4; ++g) {
        for (std::size_t j = 0; j < 3; ++j) {
          if (g != f && faces[g].v[j] == w && faces[g].v[(j + 1) % 3] == u) {
            faces[f].nb[k] = static_cast<std::int32_t>(g);
          }
        }
      }
      if (faces[f].nb[k] < 0) return std::nullopt;
    }
  }

  auto assign = [&](std::uint32_t i, std::span<const std::int32_t> candidates) {
    std::int32_t target = -1;
    double height = eps;
    for (std::int32_t f : candidates) {
      const double h = faces[static_cast<std::size_t>(f)].height(p[i]);
      if (h > height) height = h, target = f;
    }
    if (target >= 0) faces[static_cast<std::size_t>(target)].outside.push_back(i);
  };
  {
    const std::array<std::int32_t, 4> all{0, 1, 2, 3};
    for (std::uint32_t i = 0; i < n; ++i) {
      if (i != i0 && i != i1 && i != i2 && i != i3) assign(i, all);
    }
  }

  std::vector<std::int32_t> work{0, 1, 2, 3};
  std::vector<std::uint32_t> stamp(4, 0);
  std::uint32_t current = 0;
  std::vector<std::int32_t> start_of(n, -1);
  std::vector<std::int32_t> visible, frontier, created;
  std::vector<HullHorizonEdge> horizon;
  std::vector<std::uint32_t> orphans;

  while (!work.empty()) {
    const std::int32_t seed = work.back();
    work.pop_back();
    HullFace& seed_face = faces[static_cast<std::size_t>(seed)];
    if (!seed_face.alive || seed_face.outside.empty()) continue;
    std::uint32_t apex = seed_face.outside.front();
    for (std::uint32_t i : seed_face.outside) {
      if (seed_face.height(p[i]) > seed_face.height(p[apex])) apex = i;
    }

    ++current;
    visible.clear();
    frontier.assign(1, seed);
    stamp[static_cast<std::size_t>(seed)] = current;
    while (!frontier.empty()) {
      const std::int32_t g = frontier.back();
      frontier.pop_back();
      visible.push_back(g);
      for (std::int32_t h : faces[static_cast<std::size_t>(g)].nb) {
        const auto hs = static_cast<std::size_t>(h);
        if (stamp[hs] == current) continue;
        if (faces[hs].height(p[apex]) > eps) {
          stamp[hs] = current;
          frontier.push_back(h);
        }
      }
    }
    horizon.clear();
    for (std::int32_t g : visible) {
      const HullFace& face = faces[static_cast<std::size_t>(g)];
      for (std::size_t k = 0; k < 3; ++k) {
        if (stamp[static_cast<std::size_t>(face.nb[k])] != current) {
          horizon.push_back({face.v[k], face.v[(k + 1) % 3], face.nb[k]});
        }
      }
    }
    // The horizon must be one simple loop; anything else is rounding trouble.
    bool simple = !horizon.empty();
    for (std::size_t e = 0; e < horizon.size() && simple; ++e) {
      if (start_of[horizon[e].from] >= 0) simple = false;
      start_of[horizon[e].from] = static_cast<std::int32_t>(e);
    }
    if (simple) {
      std::size_t steps = 0;
      std::int32_t e = 0;
      do {
        e = start_of[horizon[static_cast<std::size_t>(e)].to];
        ++steps;
      } while (e > 0 && steps <= horizon.size());
      simple = e == 0 && steps == horizon.size();
    }
    if (!simple) return std::nullopt;

    created.clear();
    const auto first_new = static_cast<std::int32_t>(faces.size());
    for (const HullHorizonEdge& edge : horizon) {
      HullFace face;
      if (!hull_make_face(p, edge.from, edge.to, apex, face)) return std::nullopt;
      const auto index = static_cast<std::int32_t>(faces.size());
      face.nb[0] = edge.beyond;
      HullFace& beyond = faces[static_cast<std::size_t>(edge.beyond)];
      bool linked = false;
      for (std::size_t k = 0; k < 3; ++k) {
        if (beyond.v[k] == edge.to && beyond.v[(k + 1) % 3] == edge.from) {
          beyond.nb[k] = index;
          linked = true;
        }
      }
      if (!linked) return std::nullopt;
      faces.push_back(std::move(face));
      stamp.push_back(0);
      created.push_back(index);
    }
    for (std::size_t e = 0; e < horizon.size(); ++e) {
      HullFace& face = faces[static_cast<std::size_t>(created[e])];
      // Edge to -> apex borders the new face of the horizon edge leaving `to`; edge
      // apex -> from borders the new face of the horizon edge arriving at `from`.
      face.nb[1] = first_new + start_of[horizon[e].to];
      faces[static_cast<std::size_t>(face.nb[1])].nb[2] = created[e];
    }
    for (const HullHorizonEdge& edge : horizon) start_of[edge.from] = -1;

    orphans.clear();
    for (std::int32_t g : visible) {
      HullFace& face = faces[static_cast<std::size_t>(g)];
      face.alive = false;
      for (std::uint32_t i : face.outside) {
        if (i != apex) orphans.push_back(i);
      }
      std::vector<std::uint32_t>().swap(face.outside);
    }
    for (std::uint32_t i : orphans) assign(i, created);
    for (std::int32_t f : created) {
      if (!faces[static_cast<std::size_t>(f)].outside.empty()) work.push_back(f);
    }
  }

  return std::optional<std::vector<HullFace>>(std::move(faces));
}

/// A hull's flat faces as polygons: face f has the outward unit normal `normals[f]` and the
/// corners `corners[starts[f] .. starts[f + 1])` (indices into the hull's input points),
/// counter-clockwise seen from outside.
struct HullPolygons {
  std::vector<Vec3> normals;
  std::vector<std::uint32_t> starts{0};
  std::vector<std::uint32_t> corners;
};

/// The flat faces of the hull of `p`: its triangles merged where coplanar (normals within
/// 1e-9, offsets within the hull tolerance). No faces when `hull_faces` gives no hull.
inline HullPolygons hull_polygons(std::span<const Vec3> p) {
  HullPolygons out;
  const std::optional<std::vector<HullFace>> faces = hull_faces(p);
  if (!faces) return out;
  double scale = 0.0;
  for (const Vec3& q : p) scale = std::max(scale, q.cwiseAbs().maxCoeff());
  const double eps = 1e-10 * scale;
  std::vector<bool> taken(faces->size(), false);
  std::vector<std::uint32_t> group;
  for (std::size_t f = 0; f < faces->size(); ++f) {
    const HullFace& face = (*faces)[f];
    if (!face.alive || taken[f]) continue;
    group.clear();
    for (std::size_t g = f; g < faces->size(); ++g) {
      const HullFace& other = (*faces)[g];
      if (!other.alive || taken[g] || other.normal.dot(face.normal) < 1.0 - 1e-9 ||
          std::abs(other.offset - face.offset) > eps) {
        continue;
      }
      taken[g] = true;
      group.insert(group.end(), other.v.begin(), other.v.end());
    }
    std::sort(group.begin(), group.end());
    group.erase(std::unique(group.begin(), group.end()), group.end());
    // Convex polygon: its corners sorted by angle about their centroid are in order.
    Vec3 centre = Vec3::Zero();
    for (const std::uint32_t v : group) centre += p[v];
    centre /= static_cast<double>(group.size());
    const Vec3 u = (p[group[0]] - centre).normalized();
    const Vec3 w = face.normal.cross(u);
    const auto angle = [&](std::uint32_t v) {
      const Vec3 d = p[v] - centre;
      return std::atan2(d.dot(w), d.dot(u));
    };
    std::sort(group.begin(), group.end(),
              [&](std::uint32_t a, std::uint32_t b) { return angle(a) < angle(b); });
    out.normals.push_back(face.normal);
    out.corners.insert(out.corners.end(), group.begin(), group.end());
    out.starts.push_back(static_cast<std::uint32_t>(out.corners.size()));
  }
  return out;
}


/// The vertex graph of the hull of `p` (see `hull_faces` for when it is nullopt).
inline std::optional<HullGraph> hull_graph(std::span<const Vec3> p) {
  const std::optional<std::vector<HullFace>> faces = hull_faces(p);
  if (!faces) return std::nullopt;
  HullGraph graph;
  std::vector<std::int32_t> position(p.size(), -1);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  for (const HullFace& face : *faces) {
    if (!face.alive) continue;
    for (std::size_t k = 0; k < 3; ++k) {
      for (std::uint32_t v : {face.v[k], face.v[(k + 1) % 3]}) {
        if (position[v] < 0) {
          position[v] = static_cast<std::int32_t>(graph.vertices.size());
          graph.vertices.push_back(v);
        }
      }
      const auto a = static_cast<std::uint32_t>(position[face.v[k]]);
      const auto b = static_cast<std::uint32_t>(position[face.v[(k + 1) % 3]]);
      edges.emplace_back(a, b);
      edges.emplace_back(b, a);
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  graph.offsets.assign(graph.vertices.size() + 1, 0);
  for (const auto& [a, b] : edges) ++graph.offsets[a + 1];
  for (std::size_t k = 1; k < graph.offsets.size(); ++k) {
    graph.offsets[k] += graph.offsets[k - 1];
  }
  graph.neighbours.reserve(edges.size());
  for (const auto& [a, b] : edges) graph.neighbours.push_back(b);
  return graph;
}

}  // namespace graspdb::detail
