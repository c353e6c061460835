#pragma once
/// \file
/// The labelled object set: models of the procedural families (`dataset/families.hpp`) with
/// random proportions and variants, standing in for the Princeton Shape Benchmark (which
/// cannot be installed here) so that class, Zernike and unordered neighbours can be compared
/// as in the paper. Models come at graspable size (`dataset/graspable_size.hpp`) with their
/// rescale factor recorded, centred on their centre of mass, labelled by their family
/// (`household/mug`) and named by integer ids as the PSB's (`m<id>.off`).
///
/// Deterministic: a model depends only on the seed and its id (its generator is
/// `Rng::derived(seed, id)`), so the first n models of a set are the same whatever the count,
/// on every platform whose libm gives the same sin, cos and pow.

#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/core/random.hpp"
#include "graspdb/dataset/cla.hpp"
#include "graspdb/dataset/families.hpp"
#include "graspdb/dataset/graspable_size.hpp"
#include "graspdb/dataset/label.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// A generated model of the object set, in memory: what the generator made and why.
struct ObjectModel {
  /// Integer id, as the PSB's: the model's file is `m<id>.off`, its line in the `.cla` `<id>`.
  std::uint32_t id = 0;
  /// The family's name ("mug").
  std::string family;
  /// The family's label (`{"mug", "household"}`).
  Label label;
  /// The mesh at graspable size (scale 1.0), centre of mass at the origin (m).
  TriMesh mesh;
  /// The factor that took the generated mesh to graspable size (1 when it already was).
  double rescale = 1.0;
  /// Approximate radius of `mesh` (m).
  double approximate_radius = 0.0;
};

/// The file name of model `id`: "m<id>.off".
inline std::string model_file_name(std::uint32_t id) { return "m" + std::to_string(id) + ".off"; }

/// Model `id` of the set of `seed`: family `object_families[id % 17]`, drawn from
/// `Rng::derived(seed, id)`, rescaled into `range` about its centre of mass and moved so that
/// the centre of mass is the origin.
inline ObjectModel generate_model(std::uint32_t id, std::uint64_t seed,
                                  const GraspableRange& range = {}) {
  const ObjectFamily& family = object_families[id % object_families.size()];
  Rng rng = Rng::derived(seed, id);
  TriMesh mesh = generate_object(family, rng);
  const MassProperties natural = mass_properties(mesh);
  ObjectModel model;
  model.id = id;
  model.family = family.name;
  model.label = parse_label(family.label, "object family " + std::string(family.name));
  model.rescale = graspable_rescale_factor(natural.approximate_radius, range);
  for (Vec3& v : mesh.vertices) v = model.rescale * (v - natural.center_of_mass);
  model.approximate_radius = mass_properties(mesh).approximate_radius;
  model.mesh = std::move(mesh);
  return model;
}

/// Models 0 .. count - 1 of the set of `seed` (see `generate_model`): the families in turn, so
/// every family gets count / 17 or one more.
inline std::vector<ObjectModel> generate_object_set(std::size_t count, std::uint64_t seed,
                                                    const GraspableRange& range = {}) {
  if (count > UINT32_MAX) throw Error("object set", "count", "must be below 2^32");
  std::vector<ObjectModel> models;
  models.reserve(count);
  for (std::size_t id = 0; id < count; ++id) {
    models.push_back(generate_model(static_cast<std::uint32_t>(id), seed, range));
  }
  return models;
}

/// The `.cla` contents labelling `models`: their labels' classes, each model listed by its
/// integer id in its label's finest class (`cla_from_labels`).
inline ClaFile object_set_cla(std::span<const ObjectModel> models) {
  std::vector<std::pair<std::string, Label>> entries;
  entries.reserve(models.size());
  for (const ObjectModel& m : models) entries.emplace_back(std::to_string(m.id), m.label);
  return cla_from_labels(entries);
}

}  // namespace graspdb
