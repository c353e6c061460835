// Specification of the labelled object set: every category's models are closed, manifold,
// outward, free of self-intersection and of the category's genus; generation is
// deterministic per seed and model id; models come at graspable size with their rescale
// factor, centred on their centre of mass; clones scale their approximate radius linearly;
// the set's class file lists every model in its category's class.

#include "graspdb/database/object_set.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "../geometry/self_intersection.hpp"
#include "graspdb/database/graspable_size.hpp"
#include "graspdb/geometry/io/load_mesh.hpp"
#include "graspdb/geometry/io/off.hpp"
#include "graspdb/geometry/mass_properties.hpp"

namespace graspdb {
namespace {

constexpr std::size_t categories = object_categories.size();

long expected_euler_characteristic(std::string_view category) {
  return category == "torus" || category == "mug" ? 0 : 2;  // genus 1, else a sphere
}

TEST(ObjectSet, HasAtLeastTwelveCategoriesWithUniqueNamesAndPsbStyleClassPaths) {
  EXPECT_GE(categories, 12u);
  std::set<std::string_view> names;
  std::map<std::string, std::string> leaf_parent;
  for (const ObjectCategory& c : object_categories) {
    EXPECT_TRUE(names.insert(c.name).second) << c.name;
    const std::string path(c.class_path);
    const auto slash = path.rfind('/');
    ASSERT_NE(slash, std::string::npos) << path;
    const auto [it, fresh] = leaf_parent.emplace(path.substr(slash + 1), path.substr(0, slash));
    EXPECT_TRUE(fresh || it->second == path.substr(0, slash)) << path;
    EXPECT_FALSE(c.description.empty());
    EXPECT_EQ(&object_category(c.name), &c);
  }
  for (const char* required : {"box", "cylinder", "sphere", "ellipsoid", "cone", "torus", "capsule",
                               "mug", "bottle", "bowl", "hammer", "banana", "superquadric"}) {
    EXPECT_TRUE(names.count(required)) << required;
  }
  EXPECT_THROW(object_category("teapot"), Error);
}

TEST(ObjectSet, EveryCategoryGivesCleanSolidsOfItsGenus) {
  for (const ObjectCategory& c : object_categories) {
    for (std::uint64_t seed = 0; seed < 4; ++seed) {
      Rng rng(seed);
      const TriMesh mesh = generate_object(c, rng);
      const MassProperties p = mass_properties(mesh);
      SCOPED_TRACE(std::string(c.name) + " seed " + std::to_string(seed));
      EXPECT_TRUE(p.watertight);
      EXPECT_TRUE(p.topology.manifold);
      EXPECT_TRUE(p.topology.consistently_oriented);
      EXPECT_TRUE(p.has_volume);
      EXPECT_FALSE(p.inverted);  // wound outward
      EXPECT_EQ(p.topology.components, 1u);
      EXPECT_EQ(p.topology.degenerate_triangles, 0u);
      EXPECT_EQ(p.topology.euler_characteristic, expected_euler_characteristic(c.name));
      EXPECT_EQ(p.topology.vertices, mesh.vertices.size());  // no unused vertex
      EXPECT_EQ(testing::self_intersections(mesh), 0u);
    }
  }
}

TEST(ObjectSet, ModelsAreGraspableCentredAndRecordTheirRescale) {
  const GraspableRange range;
  const std::vector<ObjectModel> models = generate_object_set(3 * categories, 11);
  ASSERT_EQ(models.size(), 3 * categories);
  for (const ObjectModel& m : models) {
    SCOPED_TRACE(m.category + " " + std::to_string(m.id));
    EXPECT_EQ(m.category, object_categories[m.id % categories].name);
    EXPECT_EQ(m.class_path, object_categories[m.id % categories].class_path);
    const MassProperties p = mass_properties(m.mesh);
    EXPECT_NEAR(m.approximate_radius, p.approximate_radius, 1e-15);
    EXPECT_GE(m.approximate_radius, range.min_radius * (1 - 1e-9));
    EXPECT_LE(m.approximate_radius, range.max_radius * (1 + 1e-9));
    EXPECT_LT(p.center_of_mass.norm(), 1e-12);
    // The rescale maps the natural model's approximate radius to the recorded one.
    Rng rng = Rng::derived(11, m.id);
    const double natural = mass_properties(generate_object(m.category, rng)).approximate_radius;
    EXPECT_NEAR(m.approximate_radius, m.rescale * natural, 1e-12);
    EXPECT_DOUBLE_EQ(m.rescale, graspable_rescale_factor(natural, range));
    EXPECT_EQ(model_file_name(m.id), "m" + std::to_string(m.id) + ".off");
  }
}

TEST(ObjectSet, SameSeedGivesByteIdenticalFilesAndOtherSeedsDiffer) {
  const std::vector<ObjectModel> a = generate_object_set(categories, 5);
  const std::vector<ObjectModel> b = generate_object_set(categories, 5);
  const std::vector<ObjectModel> c = generate_object_set(categories, 6);
  for (std::size_t i = 0; i < categories; ++i) {
    EXPECT_EQ(format_off(a[i].mesh), format_off(b[i].mesh)) << a[i].category;
    EXPECT_EQ(a[i].rescale, b[i].rescale);
    EXPECT_NE(format_off(a[i].mesh), format_off(c[i].mesh)) << a[i].category;
  }
}

TEST(ObjectSet, AModelDependsOnlyOnSeedAndIdNotOnTheCount) {
  const std::vector<ObjectModel> few = generate_object_set(5, 21);
  const std::vector<ObjectModel> more = generate_object_set(2 * categories, 21);
  for (std::size_t i = 0; i < few.size(); ++i) {
    EXPECT_EQ(format_off(few[i].mesh), format_off(more[i].mesh));
  }
  EXPECT_EQ(format_off(generate_model(30, 21).mesh), format_off(more[30].mesh));
  // Models of one category differ from each other: proportions are drawn per model.
  EXPECT_NE(format_off(more[0].mesh), format_off(more[categories].mesh));
}

TEST(ObjectSet, ClassFileListsEveryModelInItsCategorysClass) {
  const std::vector<ObjectModel> models = generate_object_set(2 * categories + 3, 2);
  const Classification c = object_set_classification(models);
  EXPECT_EQ(c.model_count(), models.size());
  const auto paths = model_class_paths(parse_cla(format_cla(c), "set.cla"));
  for (const ObjectModel& m : models) EXPECT_EQ(paths.at(std::to_string(m.id)), m.class_path);
  // The categories take turns: the first three get one model more than the rest.
  for (std::size_t k = 0; k < categories; ++k) {
    const std::string leaf = std::string(object_categories[k].class_path).substr(
        object_categories[k].class_path.rfind('/') + 1);
    EXPECT_EQ(c.find(leaf)->models.size(), k < 3 ? 3u : 2u) << leaf;
  }
}

TEST(GraspableSize, RescaleFactorBringsRadiiToTheNearerEndOfTheRange) {
  const GraspableRange range{0.03, 0.08};
  EXPECT_EQ(graspable_rescale_factor(0.05, range), 1.0);
  EXPECT_EQ(graspable_rescale_factor(0.03, range), 1.0);
  EXPECT_DOUBLE_EQ(graspable_rescale_factor(0.01, range), 3.0);
  EXPECT_DOUBLE_EQ(graspable_rescale_factor(0.16, range), 0.5);
  EXPECT_DOUBLE_EQ(graspable_rescale_factor(25.4, range), 0.08 / 25.4);  // inches to toy size
  EXPECT_THROW(graspable_rescale_factor(0.0, range), Error);
  EXPECT_THROW(graspable_rescale_factor(std::nan(""), range), Error);
  EXPECT_THROW(graspable_rescale_factor(0.05, GraspableRange{0.08, 0.03}), Error);
  EXPECT_THROW(graspable_rescale_factor(0.05, GraspableRange{0.0, 0.03}), Error);
}

TEST(GraspableSize, RealMeshesInFileUnitsAreRescaledIntoRange) {
  const std::filesystem::path data = GRASPDB_EXAMPLES_DATA_DIR;
  // The cube of edge 2 (units unknown) and the open mushroom scan.
  for (const char* file : {"cube.off", "bunny.off", "mushroom.off"}) {
    const TriMesh mesh = load_mesh(data / file);
    const double before = mass_properties(mesh).approximate_radius;
    const GraspableMesh g = graspable_rescale(mesh);
    EXPECT_NEAR(g.approximate_radius, g.factor * before, 1e-12 * before) << file;
    EXPECT_GE(g.approximate_radius, 0.03 * (1 - 1e-9)) << file;
    EXPECT_LE(g.approximate_radius, 0.08 * (1 + 1e-9)) << file;
    EXPECT_NEAR((mass_properties(g.mesh).center_of_mass - mass_properties(mesh).center_of_mass).norm(),
                0.0, 1e-9 * before) << file;
  }
}

TEST(GraspableSize, ClonesAtTheFourScalesScaleTheApproximateRadiusLinearly) {
  for (std::uint32_t id : {0u, 8u, 12u}) {  // a box, a mug, a hammer
    const ObjectModel m = generate_model(id, 3);
    const std::vector<ScaledModel> clones = scaled_models(m.mesh);
    ASSERT_EQ(clones.size(), 4u);
    const MassProperties one = mass_properties(m.mesh);
    for (std::size_t i = 0; i < clones.size(); ++i) {
      const ScaledModel& s = clones[i];
      EXPECT_EQ(s.scale, database_scales[i]);
      EXPECT_NEAR(s.approximate_radius, s.scale * m.approximate_radius, 1e-12 * m.approximate_radius);
      const MassProperties p = mass_properties(s.mesh);
      EXPECT_NEAR(p.volume, s.scale * s.scale * s.scale * one.volume, 1e-12 * one.volume);
      EXPECT_LT((p.center_of_mass - one.center_of_mass).norm(), 1e-12);
      EXPECT_EQ(s.mesh.triangles, m.mesh.triangles);
    }
  }
  EXPECT_EQ(database_scales, (std::array<double, 4>{0.75, 1.0, 1.25, 1.5}));
  const std::array<double, 1> bad{-1.0};
  EXPECT_THROW(scaled_models(make_box(Vec3(1, 1, 1)), bad), Error);
}

}  // namespace
}  // namespace graspdb
