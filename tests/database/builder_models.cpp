// Specification of what a build covers: each model's record (rescale, radius, centre, proper
// principal axes, descriptor, scaled radii, digest; a malformed mesh named), the job seeds and
// the shards.

#include "graspdb/database/prepared_model.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <string>
#include <vector>

#include "graspdb/database/build_jobs.hpp"
#include "graspdb/dataset/model_directory.hpp"
#include "graspdb/geometry/io/off.hpp"
#include "graspdb/geometry/mass_properties.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace graspdb {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

TEST(PreparedModel, MalformedMeshIsAnErrorNamingTheFile) {
  TempDir dir("malformed");
  write_text(dir.path() / "m3.off", "OFF\n3 1 0\n0 0 0\n1 0 zero\n0 1 0\n3 0 1 2\n");
  const std::vector<ModelFile> models = read_model_directory(dir.path());
  ASSERT_EQ(models.size(), 1u);
  ZernikeScratch scratch;
  const std::string message = test::error_message([&] { prepare_model(models[0], database_scales, true, scratch); });
  EXPECT_NE(message.find("m3.off"), std::string::npos) << message;
}

TEST(PreparedModel, PreparedRecordIsAtGraspableSizeWithProperAxesAndLinearScaledRadii) {
  TempDir dir("prepare");
  // A 1 m box: far too large, rescaled down to the 8 cm end of the range.
  write_off(make_box(Vec3(1.0, 0.6, 0.3)), dir.path() / "m0.off");
  const std::vector<ModelFile> models = read_model_directory(dir.path());
  ZernikeScratch scratch;
  const PreparedModel m = prepare_model(models[0], database_scales, true, scratch);
  EXPECT_LT(m.rescale, 1.0);
  EXPECT_NEAR(m.approximate_radius, GraspableRange{}.max_radius, 1e-9);
  EXPECT_NEAR(m.center_of_mass.norm(), 0.0, 1e-12);
  EXPECT_NEAR(m.principal_axes.determinant(), 1.0, 1e-12);
  EXPECT_LT((m.principal_axes.transpose() * m.principal_axes - Mat3::Identity()).norm(), 1e-12);
  // The longest axis of the box is x.
  EXPECT_NEAR(std::abs(m.principal_axes(0, 0)), 1.0, 1e-9);
  EXPECT_EQ(static_cast<std::size_t>(m.descriptor.size()), zernike_descriptor_size());
  ASSERT_EQ(m.scaled_radii.size(), 4u);
  for (const auto& [scale, radius] : m.scaled_radii) {
    EXPECT_NEAR(radius, scale * m.approximate_radius, 1e-12) << scale;
  }
  // Without a descriptor the rest is the same.
  const PreparedModel bare = prepare_model(models[0], database_scales, false, scratch);
  EXPECT_EQ(bare.descriptor.size(), 0);
  EXPECT_EQ(bare.rescale, m.rescale);
  EXPECT_EQ(bare.digest, m.digest);
}

TEST(PreparedModel, DigestFollowsTheFileBytes) {
  TempDir dir("digest");
  write_off(make_box(Vec3(0.05, 0.06, 0.07)), dir.path() / "m0.off");
  write_off(make_box(Vec3(0.05, 0.06, 0.071)), dir.path() / "m1.off");
  const std::vector<ModelFile> models = read_model_directory(dir.path());
  ZernikeScratch scratch;
  EXPECT_NE(prepare_model(models[0], database_scales, false, scratch).digest,
            prepare_model(models[1], database_scales, false, scratch).digest);
}

TEST(BuildJobs, ShardParsingAcceptsOnlyOneBasedIndicesUpToTheCount) {
  EXPECT_EQ(parse_shard("1/1"), (Shard{1, 1}));
  EXPECT_EQ(parse_shard("2/3"), (Shard{2, 3}));
  for (const char* bad : {"3/2", "0/2", "1/0", "-1/2", "1", "a/2", "1/2x", "/2", "1/", ""}) {
    const std::string message = test::error_message([&] { parse_shard(bad); });
    EXPECT_NE(message.find(std::string("'") + bad + "'"), std::string::npos) << message;
  }
  EXPECT_THROW(check_shard(Shard{0, 2}), Error);
  EXPECT_THROW(check_shard(Shard{3, 2}), Error);
}

TEST(BuildJobs, ShardsPartitionTheJobs) {
  for (int n = 1; n <= 5; ++n) {
    for (std::size_t position = 0; position < 40; ++position) {
      int owners = 0;
      for (int i = 1; i <= n; ++i) owners += Shard{i, n}.contains(position) ? 1 : 0;
      EXPECT_EQ(owners, 1);
    }
  }
}

TEST(BuildJobs, JobSeedDependsOnSeedModelScaleAndHandOnly) {
  const std::uint64_t s = job_seed(7, "m1", 1.25, "human");
  EXPECT_EQ(s, job_seed(7, "m1", 1.25, "human"));
  std::set<std::uint64_t> seeds{s, job_seed(8, "m1", 1.25, "human"), job_seed(7, "m2", 1.25, "human"),
                                job_seed(7, "m1", 1.5, "human"), job_seed(7, "m1", 1.25, "barrett-metal"),
                                job_seed(7, "m1h", 1.25, "uman")};
  EXPECT_EQ(seeds.size(), 6u);
}

TEST(BuildJobs, SortOrderIsModelThenScaleThenHand) {
  const std::vector<JobKey> keys{{"m2", 1.0, "human"}, {"m1", 1.5, "human"}, {"m1", 0.75, "human"},
                                 {"m1", 0.75, "barrett-metal"}};
  EXPECT_EQ(sort_jobs(keys), (std::vector<std::size_t>{3, 2, 1, 0}));
}

}  // namespace
}  // namespace graspdb
