// Specification of the labelled object set: every family's models are closed, manifold,
// outward, free of self-intersection and of the family's genus; generation is deterministic
// per seed and model id; models come at graspable size with their rescale factor, centred on
// their centre of mass, labelled by their family; the set's class file lists every model in
// its family's class.

#include "graspdb/dataset/object_set.hpp"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "graspdb/dataset/graspable_size.hpp"
#include "graspdb/geometry/io/off.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "support/self_intersection.hpp"

namespace graspdb {
namespace {

constexpr std::size_t families = object_families.size();

long expected_euler_characteristic(std::string_view family) {
  return family == "torus" || family == "mug" ? 0 : 2;  // genus 1, else a sphere
}

TEST(ObjectSet, HasAtLeastTwelveFamiliesWithUniqueNamesAndTwoLevelPsbStyleLabels) {
  EXPECT_GE(families, 12u);
  std::set<std::string_view> names;
  std::map<std::string, std::string> leaf_parent;
  for (const ObjectFamily& f : object_families) {
    EXPECT_TRUE(names.insert(f.name).second) << f.name;
    const Label label = parse_label(f.label, "family");
    ASSERT_EQ(label.size(), 2u) << f.label;
    const auto [it, fresh] = leaf_parent.emplace(label[0], label[1]);
    EXPECT_TRUE(fresh || it->second == label[1]) << f.label;
    EXPECT_FALSE(f.description.empty());
    EXPECT_EQ(&object_family(f.name), &f);
  }
  for (const char* required : {"box", "cylinder", "sphere", "ellipsoid", "cone", "torus", "capsule",
                               "mug", "bottle", "bowl", "hammer", "banana", "superquadric"}) {
    EXPECT_TRUE(names.count(required)) << required;
  }
  EXPECT_THROW(object_family("teapot"), Error);
}

TEST(ObjectSet, EveryFamilyGivesCleanSolidsOfItsGenus) {
  for (const ObjectFamily& c : object_families) {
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
  const std::vector<ObjectModel> models = generate_object_set(3 * families, 11);
  ASSERT_EQ(models.size(), 3 * families);
  for (const ObjectModel& m : models) {
    SCOPED_TRACE(m.family + " " + std::to_string(m.id));
    EXPECT_EQ(m.family, object_families[m.id % families].name);
    EXPECT_EQ(format_label(m.label), object_families[m.id % families].label);
    const MassProperties p = mass_properties(m.mesh);
    EXPECT_NEAR(m.approximate_radius, p.approximate_radius, 1e-15);
    EXPECT_GE(m.approximate_radius, range.min_radius * (1 - 1e-9));
    EXPECT_LE(m.approximate_radius, range.max_radius * (1 + 1e-9));
    EXPECT_LT(p.center_of_mass.norm(), 1e-12);
    // The rescale maps the natural model's approximate radius to the recorded one.
    Rng rng = Rng::derived(11, m.id);
    const double natural = mass_properties(generate_object(m.family, rng)).approximate_radius;
    EXPECT_NEAR(m.approximate_radius, m.rescale * natural, 1e-12);
    EXPECT_DOUBLE_EQ(m.rescale, graspable_rescale_factor(natural, range));
    EXPECT_EQ(model_file_name(m.id), "m" + std::to_string(m.id) + ".off");
  }
}

TEST(ObjectSet, SameSeedGivesByteIdenticalFilesAndOtherSeedsDiffer) {
  const std::vector<ObjectModel> a = generate_object_set(families, 5);
  const std::vector<ObjectModel> b = generate_object_set(families, 5);
  const std::vector<ObjectModel> c = generate_object_set(families, 6);
  for (std::size_t i = 0; i < families; ++i) {
    EXPECT_EQ(format_off(a[i].mesh), format_off(b[i].mesh)) << a[i].family;
    EXPECT_EQ(a[i].rescale, b[i].rescale);
    EXPECT_NE(format_off(a[i].mesh), format_off(c[i].mesh)) << a[i].family;
  }
}

TEST(ObjectSet, AModelDependsOnlyOnSeedAndIdNotOnTheCount) {
  const std::vector<ObjectModel> few = generate_object_set(5, 21);
  const std::vector<ObjectModel> more = generate_object_set(2 * families, 21);
  for (std::size_t i = 0; i < few.size(); ++i) {
    EXPECT_EQ(format_off(few[i].mesh), format_off(more[i].mesh));
  }
  EXPECT_EQ(format_off(generate_model(30, 21).mesh), format_off(more[30].mesh));
  // Models of one family differ from each other: proportions are drawn per model.
  EXPECT_NE(format_off(more[0].mesh), format_off(more[families].mesh));
}

TEST(ObjectSet, ClassFileListsEveryModelInItsFamilysClass) {
  const std::vector<ObjectModel> models = generate_object_set(2 * families + 3, 2);
  const ClaFile c = object_set_cla(models);
  EXPECT_EQ(c.model_count(), models.size());
  const auto labels = model_labels(parse_cla(format_cla(c), "set.cla"));
  for (const ObjectModel& m : models) EXPECT_EQ(labels.at(std::to_string(m.id)), m.label);
  // The families take turns: the first three get one model more than the rest.
  for (std::size_t k = 0; k < families; ++k) {
    const std::string leaf = parse_label(object_families[k].label, "family").front();
    EXPECT_EQ(c.find(leaf)->models.size(), k < 3 ? 3u : 2u) << leaf;
  }
}

}  // namespace
}  // namespace graspdb
