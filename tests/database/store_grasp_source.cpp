// Specification of StoreGraspSource: the store seen by the database planner agrees with an
// InMemoryGraspSource built from the same records, and a stored model's mesh is rebuilt from
// its file exactly as the builder made it.

#include "graspdb/database/store_grasp_source.hpp"

#include <gtest/gtest.h>

#include <map>
#include <string>

#include "graspdb/geometry/io/off.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "store_support.hpp"

namespace graspdb {
namespace {

using test::TempDir;

InMemoryGraspSource in_memory_copy(const SqliteStore& store) {
  InMemoryGraspSource source;
  std::map<std::int64_t, std::string> hands;
  for (const HandRecord& h : store.hands()) hands[h.id] = h.name;
  for (const OriginalModelRecord& r : store.original_models()) {
    SourceModel m;
    m.id = r.id;
    m.name = r.name;
    m.label = r.label;
    m.descriptor = Eigen::Map<const Eigen::VectorXd>(r.descriptor.data(), static_cast<Eigen::Index>(r.descriptor.size()));
    m.center_of_mass = r.center_of_mass;
    m.principal_axes = r.principal_axes;
    for (const ScaledModelRecord& s : store.scaled_models()) {
      if (s.original_model_id == r.id) m.scales.push_back({s.id, s.scale, s.approximate_radius});
    }
    std::sort(m.scales.begin(), m.scales.end(),
              [](const SourceScale& a, const SourceScale& b) { return a.approximate_radius < b.approximate_radius; });
    source.add_model(m);
  }
  for (const GraspRecord& g : store.all_grasps()) source.add_grasp(g.scaled_model_id, g.grasp);
  return source;
}

TEST(StoreGraspSource, AgreesWithAnInMemorySourceOfTheSameRecords) {
  TempDir dir("source");
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  test::fill_store(store, 5, 3, 21);
  const StoreGraspSource from_store(store);
  const InMemoryGraspSource from_memory = in_memory_copy(store);
  ASSERT_EQ(from_store.models().size(), from_memory.models().size());
  for (std::size_t i = 0; i < from_store.models().size(); ++i) {
    const SourceModel& a = from_store.models()[i];
    const SourceModel& b = from_memory.models()[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.name, b.name);
    EXPECT_EQ(a.label, b.label);
    EXPECT_EQ(a.descriptor, b.descriptor);
    EXPECT_EQ(a.center_of_mass, b.center_of_mass);
    EXPECT_EQ(a.principal_axes, b.principal_axes);
    ASSERT_EQ(a.scales.size(), b.scales.size());
    for (std::size_t k = 0; k < a.scales.size(); ++k) {
      EXPECT_EQ(a.scales[k].scaled_model_id, b.scales[k].scaled_model_id);
      EXPECT_EQ(a.scales[k].scale, b.scales[k].scale);
      EXPECT_EQ(a.scales[k].approximate_radius, b.scales[k].approximate_radius);
      for (const char* hand : {"barrett-rubber", "human", "barrett-metal"}) {
        const auto x = from_store.grasps(a.scales[k].scaled_model_id, hand);
        const auto y = from_memory.grasps(a.scales[k].scaled_model_id, hand);
        ASSERT_EQ(x.size(), y.size()) << hand;
        for (std::size_t g = 0; g < x.size(); ++g) EXPECT_TRUE(same_grasp(x[g], y[g]));
      }
    }
  }
  EXPECT_EQ(from_store.grasps(from_store.models()[0].scales[0].scaled_model_id, "human").size(), 3u);
}

TEST(StoreGraspSource, RebuildsAScaledModelsMeshFromItsFileUnderTheModelRoot) {
  TempDir dir("source");
  std::filesystem::create_directories(dir / "models/db/0");
  const TriMesh file_mesh = make_box(Vec3(0.4, 0.2, 0.1));
  write_off(file_mesh, dir / "models/db/0/box.off");
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  store.set_meta("model_root", (dir / "models").string());
  OriginalModelRecord m;
  m.name = "box";
  m.geometry_path = "db/0/box.off";
  m.rescale = 0.3;
  const auto id = store.insert_original_model(m);
  const auto sid = store.insert_scaled_model({0, id, "box_125", 1.25, 0.05});
  const StoreGraspSource source(store);
  const TriMesh mesh = source.mesh(sid);
  const TriMesh expected = scaled_model_mesh(read_off(dir / "models/db/0/box.off"), 0.3, 1.25);
  EXPECT_EQ(mesh.vertices, expected.vertices);
  EXPECT_EQ(mesh.triangles, expected.triangles);
  EXPECT_THROW(source.mesh(sid + 10), Error);
  // A moved models directory gives an error naming the missing file.
  std::filesystem::rename(dir / "models", dir / "moved");
  try {
    source.mesh(sid);
    ADD_FAILURE() << "loaded a missing file";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("box.off"), std::string::npos) << e.what();
  }
}

TEST(StoreGraspSource, AnUnknownHandHasNoGrasps) {
  TempDir dir("source");
  SqliteStore store = SqliteStore::open(dir / "db.sqlite", OpenMode::create);
  test::fill_store(store, 1, 2, 22);
  const StoreGraspSource source(store);
  EXPECT_TRUE(source.grasps(source.models()[0].scales[0].scaled_model_id, "robotiq").empty());
}

}  // namespace
}  // namespace graspdb
