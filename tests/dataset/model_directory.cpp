// Specification of a models directory: the flat and PSB layouts read sorted by name, labels
// from .cla files and from the label table (agreeing or refused naming both files), errors
// naming the file; and the generated object set written as one (meshes, class file, manifest)
// that reads back with every model labelled by its family.

#include "graspdb/dataset/model_directory.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

#include "graspdb/dataset/cla.hpp"
#include "graspdb/dataset/label_table.hpp"
#include "graspdb/dataset/object_set.hpp"
#include "graspdb/geometry/io/off.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "support/error_message.hpp"
#include "support/temp_dir.hpp"

namespace graspdb {
namespace {

namespace fs = std::filesystem;
using test::TempDir;
using Labels = std::vector<std::pair<std::string, Label>>;

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ModelDirectory, ReadsFlatAndPsbLayoutsSortedByNameWithLabelsFinestFirst) {
  TempDir dir("layouts");
  write_off(make_box(Vec3(0.05, 0.06, 0.07)), dir.path() / "m2.off");
  fs::create_directories(dir.path() / "db" / "0" / "m10");
  write_off(make_icosphere(0.04, 1), dir.path() / "db" / "0" / "m10" / "m10.off");
  write_off(make_cylinder(0.03, 0.1, 12), dir.path() / "bunny.off");
  write_off(make_box(Vec3(0.05, 0.05, 0.05)), dir.path() / "loose.off");  // no label
  write_text(dir.path() / "notes.txt", "not a mesh");
  write_cla(cla_from_labels(Labels{{"2", {"box", "primitive"}},
                                   {"10", {"sphere", "primitive"}},
                                   {"bunny", {"rabbit", "animal"}}}),
            dir.path() / "test.cla");
  const std::vector<ModelFile> models = read_model_directory(dir.path());
  ASSERT_EQ(models.size(), 4u);
  EXPECT_EQ(models[0].name, "bunny");
  EXPECT_EQ(models[1].name, "loose");
  EXPECT_EQ(models[2].name, "m10");
  EXPECT_EQ(models[3].name, "m2");
  EXPECT_EQ(models[2].relative_path, "db/0/m10/m10.off");
  EXPECT_EQ(models[3].relative_path, "m2.off");
  EXPECT_TRUE(models[2].path.is_absolute());
  EXPECT_EQ(models[0].label, (Label{"rabbit", "animal"}));
  EXPECT_TRUE(models[1].label.empty());
  EXPECT_EQ(models[2].label, (Label{"sphere", "primitive"}));
  EXPECT_EQ(models[3].label, (Label{"box", "primitive"}));
}

TEST(ModelDirectory, RefusesMissingDirectoriesEmptyDirectoriesAndDuplicateNames) {
  EXPECT_NE(test::error_message([] { read_model_directory("/no/such/models/dir"); }).find("/no/such/models/dir"),
            std::string::npos);
  TempDir dir("errors");
  EXPECT_NE(test::error_message([&] { read_model_directory(dir.path()); }).find("no mesh file"),
            std::string::npos);
  write_off(make_box(Vec3(0.05, 0.06, 0.07)), dir.path() / "m1.off");
  fs::create_directories(dir.path() / "sub");
  write_off(make_box(Vec3(0.05, 0.06, 0.07)), dir.path() / "sub" / "m1.off");
  EXPECT_NE(test::error_message([&] { read_model_directory(dir.path()); })
                .find("two mesh files define the model 'm1'"),
            std::string::npos);
}

TEST(ModelDirectory, ClaIdWithoutAMeshIsAnErrorNamingTheClaFile) {
  TempDir dir("cla");
  write_off(make_box(Vec3(0.05, 0.06, 0.07)), dir.path() / "m1.off");
  write_cla(cla_from_labels(Labels{{"1", {"box", "primitive"}}, {"7", {"box", "primitive"}}}),
            dir.path() / "set.cla");
  const std::string message = test::error_message([&] { read_model_directory(dir.path()); });
  EXPECT_NE(message.find("set.cla"), std::string::npos) << message;
  EXPECT_NE(message.find("model 7"), std::string::npos) << message;
}

TEST(ModelDirectory, TheLabelTableLabelsModelsByName) {
  TempDir dir("table");
  write_off(make_box(Vec3(0.05, 0.06, 0.07)), dir.path() / "m1.off");
  write_off(make_icosphere(0.04, 1), dir.path() / "ball.off");
  write_off(make_cylinder(0.03, 0.1, 12), dir.path() / "can.off");
  write_cla(cla_from_labels(Labels{{"1", {"box", "primitive"}}}), dir.path() / "set.cla");
  // m1 is labelled by both, alike; ball by the table only; can by neither.
  write_label_table({{"m1", {"box", "primitive"}}, {"ball", {"sphere", "toy"}}},
                    dir.path() / label_table_file);
  const std::vector<ModelFile> models = read_model_directory(dir.path());
  ASSERT_EQ(models.size(), 3u);
  EXPECT_EQ(models[0].label, (Label{"sphere", "toy"}));
  EXPECT_TRUE(models[1].label.empty());
  EXPECT_EQ(models[2].label, (Label{"box", "primitive"}));
}

TEST(ModelDirectory, TwoDifferentLabelsForOneModelAreAnErrorNamingBothFiles) {
  TempDir dir("conflict");
  write_off(make_box(Vec3(0.05, 0.06, 0.07)), dir.path() / "m1.off");
  write_cla(cla_from_labels(Labels{{"1", {"box", "primitive"}}}), dir.path() / "set.cla");
  write_label_table({{"m1", {"brick", "primitive"}}}, dir.path() / label_table_file);
  const std::string message = test::error_message([&] { read_model_directory(dir.path()); });
  EXPECT_NE(message.find("labels.tsv"), std::string::npos) << message;
  EXPECT_NE(message.find("set.cla"), std::string::npos) << message;
  EXPECT_NE(message.find("primitive/brick"), std::string::npos) << message;
}

TEST(ModelDirectory, ATableNameWithoutAMeshOrAMalformedTableIsAnErrorNamingTheTable) {
  TempDir dir("table_errors");
  write_off(make_box(Vec3(0.05, 0.06, 0.07)), dir.path() / "m1.off");
  write_label_table({{"m2", {"box", "primitive"}}}, dir.path() / label_table_file);
  std::string message = test::error_message([&] { read_model_directory(dir.path()); });
  EXPECT_NE(message.find("labels.tsv"), std::string::npos) << message;
  EXPECT_NE(message.find("model m2"), std::string::npos) << message;
  write_text(dir.path() / label_table_file, "m1 primitive/box\n");
  message = test::error_message([&] { read_model_directory(dir.path()); });
  EXPECT_NE(message.find("labels.tsv"), std::string::npos) << message;
  EXPECT_NE(message.find("line 1"), std::string::npos) << message;
}

TEST(ModelDirectory, TheObjectSetIsWrittenAsADirectoryThatReadsBackLabelled) {
  TempDir dir("object_set");
  const std::vector<std::uint32_t> ids{8, 2, 19};
  std::vector<std::size_t> progress;
  const std::vector<ObjectModel> written =
      write_object_set(dir / "set", ids, 4, [&](std::size_t done, std::size_t total) {
        EXPECT_EQ(total, ids.size());
        progress.push_back(done);
      });
  EXPECT_EQ(progress, (std::vector<std::size_t>{1, 2, 3}));
  ASSERT_EQ(written.size(), ids.size());
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const ObjectModel expected = generate_model(ids[i], 4);
    EXPECT_EQ(written[i].id, ids[i]);
    EXPECT_EQ(written[i].family, expected.family);
    EXPECT_EQ(written[i].label, expected.label);
    EXPECT_EQ(written[i].rescale, expected.rescale);
    EXPECT_EQ(written[i].approximate_radius, expected.approximate_radius);
    EXPECT_TRUE(written[i].mesh.vertices.empty());  // released: it is in the file
    EXPECT_EQ(read_text(dir / "set" / model_file_name(ids[i])), format_off(expected.mesh));
  }
  EXPECT_EQ(read_cla(dir / "set" / object_set_cla_file), object_set_cla(written));

  const std::vector<ModelFile> models = read_model_directory(dir / "set");
  ASSERT_EQ(models.size(), 3u);  // m19, m2, m8
  EXPECT_EQ(models[0].name, "m19");
  EXPECT_EQ(models[0].label, (Label{"sphere", "primitive"}));
  EXPECT_EQ(models[1].label, (Label{"sphere", "primitive"}));
  EXPECT_EQ(models[2].label, (Label{"mug", "household"}));

  const std::string manifest = read_text(dir / "set" / object_set_manifest_file);
  EXPECT_TRUE(manifest.starts_with(
      "id,file,category,class,rescale,approximate_radius,radius_0.75,radius_1,radius_1.25,"
      "radius_1.5,vertices,triangles\n8,m8.off,mug,household/mug,"))
      << manifest;
  EXPECT_EQ(std::count(manifest.begin(), manifest.end(), '\n'), 4);
}

TEST(ModelDirectory, WritingIntoAFileIsAnErrorNamingIt) {
  TempDir dir("not_a_dir");
  write_text(dir / "taken", "a file");
  const std::vector<std::uint32_t> ids{0};
  const std::string message = test::error_message([&] { write_object_set(dir / "taken", ids, 1); });
  EXPECT_NE(message.find("taken"), std::string::npos) << message;
}

}  // namespace
}  // namespace graspdb
