// Collision kernels on tori of about 1k, 10k and 100k triangles (a 26 cm object), each call
// with a different pose from a precomputed seeded list: tree build, box-link intersection
// (touching poses and near misses within 5 mm), the contact search, shape and point
// distance, ray casts and straight-line approach. Where FCL 0.7 offers the same query
// (BVHModel<OBBRSS>, its default libccd solver) it runs side by side as the reference a
// user would otherwise pick; ratios are FCL time / ours.

#include <benchmark/benchmark.h>

#include "allocation_counter.hpp"

#include <array>
#include <atomic>
#include <cstdlib>
#include <new>
#include <memory>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "graspdb/collision/advance.hpp"
#include "graspdb/collision/closest_point.hpp"
#include "graspdb/collision/contacts.hpp"
#include "graspdb/collision/distance.hpp"
#include "graspdb/collision/intersect.hpp"
#include "graspdb/collision/ray_cast.hpp"
#include "graspdb/collision/shape_set.hpp"
#include "graspdb/geometry/primitives.hpp"

#if GRASPDB_HAVE_FCL
#include <fcl/fcl.h>
#endif


namespace {

using namespace graspdb;

using bench::allocations;
using bench::allocations_per_call;

constexpr std::size_t pose_count = 1024;
constexpr double contact_threshold = 0.003;

// A finger-link-sized box and capsule; FCL takes full edge lengths and lengths.
const Vec3 link_half(0.01, 0.008, 0.025);
constexpr double capsule_radius = 0.008, capsule_half_length = 0.02;

TriMesh torus_of(int triangles) {
  switch (triangles) {
    case 1000: return make_torus(0.1, 0.03, 32, 16);     // 1,024 triangles
    case 10000: return make_torus(0.1, 0.03, 100, 50);   // 10,000
    default: return make_torus(0.1, 0.03, 320, 156);     // 99,840
  }
}

Pose random_pose(std::mt19937_64& rng, const Aabb& region) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Pose p = Pose::Identity();
  p.linear() = Quat(g(rng), g(rng), g(rng), g(rng)).normalized().toRotationMatrix();
  for (int k = 0; k < 3; ++k) p.translation()[k] = region.lo[k] + u(rng) * region.size()[k];
  return p;
}

// The link shapes raced: a box (FCL: Box), a capsule (FCL: Capsule), a 60-point polytope.
enum LinkKind { box_link = 0, capsule_link = 1, polytope_link = 2 };

ConvexPolytope polytope_of_60() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Vec3> points;
  for (int k = 0; k < 60; ++k) {
    points.emplace_back(link_half.x() * u(rng), link_half.y() * u(rng), link_half.z() * u(rng));
  }
  return ConvexPolytope(points);
}

AnyShape link_of(int kind) {
  switch (kind) {
    case box_link: return Box(link_half);
    case capsule_link: return Capsule(capsule_radius, capsule_half_length);
    default: return polytope_of_60();
  }
}

// Everything a benchmark of one mesh size needs, built once.
struct Scene {
  TriMesh mesh;
  AabbTree tree;
  // Per link kind: poses touching the mesh, and near misses (gap under 5 mm).
  std::array<std::vector<Pose>, 3> touching, near_miss;
  std::vector<Pose> any;
  std::vector<Vec3> points, ray_origins, ray_directions;
  std::vector<Pose> approach_starts;

  explicit Scene(int triangles) : mesh(torus_of(triangles)), tree(mesh) {
    std::mt19937_64 rng(20240 + triangles);
    const Aabb region = tree.bounds().inflated(0.03);
    for (std::size_t kind = 0; kind < 3; ++kind) {
      const AnyShape link = link_of(static_cast<int>(kind));
      while (touching[kind].size() < pose_count || near_miss[kind].size() < pose_count) {
        const Pose p = random_pose(rng, region);
        const auto gap = shape_distance(tree, link, p, 0.005);
        if (!gap) continue;
        if (gap->distance < 0.0 && touching[kind].size() < pose_count) touching[kind].push_back(p);
        if (gap->distance > 0.0 && near_miss[kind].size() < pose_count)
          near_miss[kind].push_back(p);
      }
    }
    // Contact and distance poses: half touching, half near misses of the box.
    for (std::size_t i = 0; i < pose_count; ++i) {
      any.push_back(i % 2 ? touching[box_link][i] : near_miss[box_link][i]);
    }
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < pose_count; ++i) {
      points.push_back(random_pose(rng, tree.bounds().inflated(0.05)).translation());
      ray_origins.push_back(random_pose(rng, tree.bounds().inflated(0.1)).translation());
      ray_directions.push_back(random_pose(rng, tree.bounds()).translation() - ray_origins.back());
      // Above the tube at a random angle, 6 cm clear of it, moving 10 cm down.
      const double a = 2 * 3.141592653589793 * u(rng);
      Pose s = random_pose(rng, region);
      s.translation() = Vec3(0.1 * std::cos(a), 0.1 * std::sin(a), 0.03 + 0.06 + 0.03);
      approach_starts.push_back(s);
    }
  }
};

Scene& scene(int triangles) {
  static std::array<std::unique_ptr<Scene>, 3> scenes;
  const std::size_t k = triangles == 1000 ? 0 : triangles == 10000 ? 1 : 2;
  if (!scenes[k]) scenes[k] = std::make_unique<Scene>(triangles);
  return *scenes[k];
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Arg(1000)->Arg(10000)->Arg(100000)->ArgName("tris")->Unit(benchmark::kMicrosecond);
}

// --- ours -----------------------------------------------------------------------------

void BM_TreeBuild(benchmark::State& state) {
  const TriMesh& mesh = scene(static_cast<int>(state.range(0))).mesh;
  for (auto _ : state) {
    AabbTree tree(mesh);
    benchmark::DoNotOptimize(tree.nodes().data());
  }
}
BENCHMARK(BM_TreeBuild)->Arg(1000)->Arg(10000)->Arg(100000)->ArgName("tris")->Unit(benchmark::kMillisecond);

constexpr std::array<const char*, 3> link_names{"box", "capsule", "polytope"};

// One case per link kind and narrowphase, named `<kernel>/<link>/<narrowphase>/tris:<size>`.
template <bool touching>
void BM_Intersect(benchmark::State& state, LinkKind kind, Narrowphase method) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  const auto& poses = touching ? s.touching[kind] : s.near_miss[kind];
  const AnyShape link = link_of(kind);
  std::size_t i = 0, hits = 0;
  const std::size_t before = allocations.load();
  std::visit(
      [&](const auto& shape) {
        for (auto _ : state) hits += intersects(s.tree, shape, poses[i++ % pose_count], method);
      },
      link);
  state.counters["allocs"] = allocations_per_call(state, before);
  state.counters["hit_rate"] = double(hits) / double(state.iterations());
}
[[maybe_unused]] const bool intersect_registered = [] {
  constexpr std::array<std::pair<Narrowphase, const char*>, 3> methods{
      {{Narrowphase::gjk, "gjk"}, {Narrowphase::ccd_gjk, "ccd_gjk"}, {Narrowphase::ccd_mpr, "ccd_mpr"}}};
  for (LinkKind kind : {box_link, capsule_link, polytope_link}) {
    for (const auto& [method, method_name] : methods) {
      const std::string suffix = std::string("/") + link_names[kind] + "/" + method_name;
      benchmark::RegisterBenchmark(("BM_Intersect_Touching" + suffix).c_str(), BM_Intersect<true>,
                                   kind, method)->Apply(sizes);
      benchmark::RegisterBenchmark(("BM_Intersect_NearMiss" + suffix).c_str(), BM_Intersect<false>,
                                   kind, method)->Apply(sizes);
    }
  }
  return true;
}();

/// Contacts within the threshold of `link` at a different seeded pose each call.
template <class Link>
void run_contacts(benchmark::State& state, const Link& link) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  std::vector<MeshContact> out;
  std::size_t i = 0, found = 0;
  const std::size_t before = allocations.load();
  for (auto _ : state) {
    find_contacts(s.tree, link, s.any[i++ % pose_count], contact_threshold, out);
    found += out.size();
  }
  state.counters["allocs"] = allocations_per_call(state, before);
  state.counters["contacts"] = double(found) / double(state.iterations());
}

void BM_Contacts_Capsule(benchmark::State& state) {
  run_contacts(state, Capsule(capsule_radius, capsule_half_length));
}
BENCHMARK(BM_Contacts_Capsule)->Apply(sizes);

void BM_Contacts_Box(benchmark::State& state) { run_contacts(state, Box(link_half)); }
BENCHMARK(BM_Contacts_Box)->Apply(sizes);

void BM_Distance_Box(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  const Box link(link_half);
  std::size_t i = 0;
  const std::size_t before = allocations.load();
  for (auto _ : state) {
    benchmark::DoNotOptimize(shape_distance(s.tree, link, s.near_miss[box_link][i++ % pose_count]));
  }
  state.counters["allocs"] = allocations_per_call(state, before);
}
BENCHMARK(BM_Distance_Box)->Apply(sizes);

void BM_ClosestPoint(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  std::size_t i = 0;
  const std::size_t before = allocations.load();
  for (auto _ : state) benchmark::DoNotOptimize(closest_point(s.tree, s.points[i++ % pose_count]));
  state.counters["allocs"] = allocations_per_call(state, before);
}
BENCHMARK(BM_ClosestPoint)->Apply(sizes);

void BM_RayCast(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  std::size_t i = 0, hits = 0;
  const std::size_t before = allocations.load();
  for (auto _ : state) {
    const std::size_t k = i++ % pose_count;
    hits += ray_cast(s.tree, s.ray_origins[k], s.ray_directions[k]).has_value();
  }
  state.counters["allocs"] = allocations_per_call(state, before);
  state.counters["hit_rate"] = double(hits) / double(state.iterations());
}
BENCHMARK(BM_RayCast)->Apply(sizes);

// Conservative advancement (collision/advance.hpp) of a box link 0.1 m straight down.
void BM_Approach_Box(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  const Box link(link_half);
  const double speed[] = {0.1};
  AdvanceScratch scratch;
  std::size_t i = 0, contacts = 0;
  const std::size_t before = allocations.load();
  for (auto _ : state) {
    const Pose start = s.approach_starts[i++ % pose_count];
    Pose pose = start;
    const auto place = [&](double t) { pose.translation().z() = start.translation().z() - 0.1 * t; };
    const auto gap = [&](std::size_t, double cap) { return shape_distance_lower_bound(s.tree, link, pose, cap, 1.0); };
    contacts += advance_to_contact(speed, 1.0, 1e-4, place, gap, scratch).contact();
  }
  state.counters["allocs"] = allocations_per_call(state, before);
  state.counters["contact_rate"] = double(contacts) / double(state.iterations());
}
BENCHMARK(BM_Approach_Box)->Apply(sizes);

// A finger link hinged 4 cm above the tube's top, swinging 1.5 rad from near horizontal
// down to hanging straight, when its tip would be 1 cm into the tube: a rotation path.
// Its points lie within |(x, y, 2 z)| of the half extents from the hinge: the speed bound.
void BM_Approach_Rotation(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  Pose offset = Pose::Identity();
  offset.translation() = Vec3(0.0, 0.0, -link_half.z());
  const Box link(link_half);
  const double speed[] = {1.5 * Vec3(link_half.x(), link_half.y(), 2.0 * link_half.z()).norm()};
  AdvanceScratch scratch;
  std::size_t i = 0, contacts = 0;
  const std::size_t before = allocations.load();
  for (auto _ : state) {
    const Pose& base = s.approach_starts[i++ % pose_count];
    const Vec3 hinge(base.translation().x(), base.translation().y(), 0.03 + 0.04);
    const Vec3 axis = base.linear().col(0).cross(Vec3::UnitZ()).normalized();
    Pose pose = Pose::Identity();
    const auto place = [&](double t) {
      Pose p = Pose::Identity();
      p.translation() = hinge;
      p.linear() = Eigen::AngleAxisd(1.5 * (t - 1.0), axis).toRotationMatrix();
      pose = p * offset;
    };
    const auto gap = [&](std::size_t, double cap) { return shape_distance_lower_bound(s.tree, link, pose, cap, 1.0); };
    contacts += advance_to_contact(speed, 1.0, 1e-4, place, gap, scratch).contact();
  }
  state.counters["allocs"] = allocations_per_call(state, before);
  state.counters["contact_rate"] = double(contacts) / double(state.iterations());
}
BENCHMARK(BM_Approach_Rotation)->Apply(sizes);

// A hand-sized set: 16 box links in a 4 x 4 block, tested in one call.
void BM_Intersect_Set16(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  std::vector<PlacedShape> set;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      Pose offset = Pose::Identity();
      offset.translation() = Vec3(0.025 * (a - 1.5), 0.02 * (b - 1.5), 0.0);
      set.push_back({Box(link_half), offset});
    }
  }
  std::size_t i = 0, hits = 0;
  const std::size_t before = allocations.load();
  for (auto _ : state) hits += first_intersecting(s.tree, set, s.any[i++ % pose_count]).has_value();
  state.counters["allocs"] = allocations_per_call(state, before);
  state.counters["hit_rate"] = double(hits) / double(state.iterations());
}
BENCHMARK(BM_Intersect_Set16)->Apply(sizes);

// --- FCL ------------------------------------------------------------------------------

#if GRASPDB_HAVE_FCL

std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> fcl_model(const TriMesh& mesh) {
  auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  std::vector<fcl::Vector3d> vertices(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> triangles;
  for (const Triangle& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  model->beginModel();
  model->addSubModel(vertices, triangles);
  model->endModel();
  return model;
}

struct FclScene {
  std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> model;
  std::unique_ptr<fcl::CollisionObjectd> mesh;
  explicit FclScene(const TriMesh& m)
      : model(fcl_model(m)), mesh(std::make_unique<fcl::CollisionObjectd>(model)) {}
};

FclScene& fcl_scene(int triangles) {
  static std::array<std::unique_ptr<FclScene>, 3> scenes;
  const std::size_t k = triangles == 1000 ? 0 : triangles == 10000 ? 1 : 2;
  if (!scenes[k]) scenes[k] = std::make_unique<FclScene>(scene(triangles).mesh);
  return *scenes[k];
}

fcl::Transform3d to_fcl(const Pose& p) {
  fcl::Transform3d t = fcl::Transform3d::Identity();
  t.linear() = p.linear();
  t.translation() = p.translation();
  return t;
}

void BM_Fcl_TreeBuild(benchmark::State& state) {
  const TriMesh& mesh = scene(static_cast<int>(state.range(0))).mesh;
  for (auto _ : state) benchmark::DoNotOptimize(fcl_model(mesh).get());
}
BENCHMARK(BM_Fcl_TreeBuild)->Arg(1000)->Arg(10000)->Arg(100000)->ArgName("tris")->Unit(benchmark::kMillisecond);

std::shared_ptr<fcl::CollisionGeometryd> fcl_link(int kind) {
  if (kind == box_link) return std::make_shared<fcl::Boxd>(2 * link_half);
  return std::make_shared<fcl::Capsuled>(capsule_radius, 2 * capsule_half_length);
}

// Named `<kernel>/<link>/tris:<size>`, as the toolkit's cases.
template <bool touching>
void BM_Fcl_Intersect(benchmark::State& state, LinkKind kind) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  FclScene& f = fcl_scene(static_cast<int>(state.range(0)));
  const auto& poses = touching ? s.touching[kind] : s.near_miss[kind];
  fcl::CollisionObjectd link(fcl_link(static_cast<int>(kind)));
  const fcl::CollisionRequestd request;
  std::size_t i = 0, hits = 0, disagree = 0;
  const std::size_t before = allocations.load();
  for (auto _ : state) {
    link.setTransform(to_fcl(poses[i++ % pose_count]));
    fcl::CollisionResultd result;
    fcl::collide(f.mesh.get(), &link, request, result);
    hits += result.isCollision();
  }
  state.counters["allocs"] = allocations_per_call(state, before);
  // Off the clock: how often FCL and the toolkit disagree on these poses.
  const AnyShape ours = link_of(static_cast<int>(kind));
  for (std::size_t k = 0; k < pose_count; ++k) {
    link.setTransform(to_fcl(poses[k]));
    fcl::CollisionResultd result;
    fcl::collide(f.mesh.get(), &link, request, result);
    disagree += result.isCollision() != intersects(s.tree, ours, poses[k]);
  }
  state.counters["hit_rate"] = double(hits) / double(state.iterations());
  state.counters["disagree"] = double(disagree) / double(pose_count);
}
[[maybe_unused]] const bool fcl_intersect_registered = [] {
  for (LinkKind kind : {box_link, capsule_link}) {
    const std::string suffix = std::string("/") + link_names[kind];
    benchmark::RegisterBenchmark(("BM_Fcl_Intersect_Touching" + suffix).c_str(),
                                 BM_Fcl_Intersect<true>, kind)->Apply(sizes);
    benchmark::RegisterBenchmark(("BM_Fcl_Intersect_NearMiss" + suffix).c_str(),
                                 BM_Fcl_Intersect<false>, kind)->Apply(sizes);
  }
  return true;
}();

// FCL has no distance-threshold contact query: the equivalent is a collision query, every
// contact enabled, of the capsule grown by the threshold (exact for a capsule).
void BM_Fcl_Contacts_Capsule(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  FclScene& f = fcl_scene(static_cast<int>(state.range(0)));
  fcl::CollisionObjectd link(std::make_shared<fcl::Capsuled>(capsule_radius + contact_threshold,
                                                             2 * capsule_half_length));
  fcl::CollisionRequestd request(100000, true);
  std::size_t i = 0, found = 0;
  const std::size_t before = allocations.load();
  for (auto _ : state) {
    link.setTransform(to_fcl(s.any[i++ % pose_count]));
    fcl::CollisionResultd result;
    fcl::collide(f.mesh.get(), &link, request, result);
    found += result.numContacts();
  }
  state.counters["allocs"] = allocations_per_call(state, before);
  state.counters["contacts"] = double(found) / double(state.iterations());
}
BENCHMARK(BM_Fcl_Contacts_Capsule)->Apply(sizes);

void BM_Fcl_Distance_Box(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  FclScene& f = fcl_scene(static_cast<int>(state.range(0)));
  fcl::CollisionObjectd link(std::make_shared<fcl::Boxd>(2 * link_half));
  fcl::DistanceRequestd request(true);
  std::size_t i = 0;
  const std::size_t before = allocations.load();
  for (auto _ : state) {
    link.setTransform(to_fcl(s.near_miss[box_link][i++ % pose_count]));
    fcl::DistanceResultd result;
    benchmark::DoNotOptimize(fcl::distance(f.mesh.get(), &link, request, result));
  }
  state.counters["allocs"] = allocations_per_call(state, before);
}
BENCHMARK(BM_Fcl_Distance_Box)->Apply(sizes);

// Point-to-mesh distance in FCL: a sphere of negligible radius with nearest points.
void BM_Fcl_ClosestPoint(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  FclScene& f = fcl_scene(static_cast<int>(state.range(0)));
  fcl::CollisionObjectd point(std::make_shared<fcl::Sphered>(1e-9));
  fcl::DistanceRequestd request(true);
  std::size_t i = 0;
  const std::size_t before = allocations.load();
  for (auto _ : state) {
    fcl::Transform3d t = fcl::Transform3d::Identity();
    t.translation() = s.points[i++ % pose_count];
    point.setTransform(t);
    fcl::DistanceResultd result;
    benchmark::DoNotOptimize(fcl::distance(f.mesh.get(), &point, request, result));
  }
  state.counters["allocs"] = allocations_per_call(state, before);
}
BENCHMARK(BM_Fcl_ClosestPoint)->Apply(sizes);

// FCL's motion query at the same tolerance: its conservative advancement (CCDC_CONSERVATIVE_
// ADVANCEMENT) reports no contact at all for mesh-vs-box here (FCL 0.7), so the working
// solver is the sampled one: 1000 discrete tests along the 0.1 m path, 1e-4 m apart.
void BM_Fcl_Approach_Box(benchmark::State& state) {
  Scene& s = scene(static_cast<int>(state.range(0)));
  FclScene& f = fcl_scene(static_cast<int>(state.range(0)));
  const auto box = std::make_shared<fcl::Boxd>(2 * link_half);
  const fcl::ContinuousCollisionRequestd request(1000, 1e-4, fcl::CCDM_TRANS, fcl::GST_LIBCCD,
                                                 fcl::CCDC_NAIVE);
  std::size_t i = 0, contacts = 0;
  for (auto _ : state) {
    const Pose start = s.approach_starts[i++ % pose_count];
    Pose end = start;
    end.translation().z() -= 0.1;
    fcl::ContinuousCollisionResultd result;
    fcl::continuousCollide(f.model.get(), fcl::Transform3d::Identity(),
                           fcl::Transform3d::Identity(), box.get(), to_fcl(start), to_fcl(end),
                           request, result);
    contacts += result.is_collide;
  }
  state.counters["contact_rate"] = double(contacts) / double(state.iterations());
}
BENCHMARK(BM_Fcl_Approach_Box)->Apply(sizes);

#endif  // GRASPDB_HAVE_FCL

}  // namespace

BENCHMARK_MAIN();
