// Specification of the CGDB flat-text format: export then import reproduces every row and
// every double exactly, lengths are written in millimetres with exact decimal rescaling, and
// malformed directories are refused by file, line and reason with nothing imported.

#include "graspdb/database/cgdb_text.hpp"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "store_support.hpp"

namespace graspdb {
namespace {

using test::TempDir;

std::string read(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

void expect_same_rows(const SqliteStore& a, const SqliteStore& b) {
  EXPECT_EQ(a.original_models(), b.original_models());
  EXPECT_EQ(a.scaled_models(), b.scaled_models());
  EXPECT_EQ(a.hands(), b.hands());
  EXPECT_EQ(a.grasp_sources(), b.grasp_sources());
  EXPECT_TRUE(a.all_grasps() == b.all_grasps());
  EXPECT_EQ(a.distance_functions(), b.distance_functions());
  EXPECT_EQ(a.all_neighbours(), b.all_neighbours());
  EXPECT_EQ(a.alignment_methods(), b.alignment_methods());
  EXPECT_TRUE(a.alignments() == b.alignments());
  EXPECT_EQ(a.jobs(), b.jobs());
  EXPECT_EQ(a.meta_entries(), b.meta_entries());
}

TEST(CgdbText, ExportThenImportReproducesEveryRowExactly) {
  TempDir dir("cgdb");
  SqliteStore original = SqliteStore::open(dir / "a.sqlite", OpenMode::create);
  test::fill_store(original, 6, 5, 31);
  const auto extra = original.insert_scaled_model(
      {0, original.original_models().front().id, "extra", 1.5, 0.1});
  original.insert_job({0, extra, original.hands().front().id, JobStatus::pending, ~0ull, 0, 0, 0});
  original.connection().execute("DELETE FROM build_job WHERE build_job_id = 3");   // an id gap
  const CgdbTextReport out = export_cgdb_text(original, dir / "text");
  EXPECT_EQ(out.rows.size(), 11u);
  SqliteStore copy = SqliteStore::open(dir / "b.sqlite", OpenMode::create);
  const CgdbTextReport in = import_cgdb_text(dir / "text", copy);
  EXPECT_EQ(in.total(), out.total());
  expect_same_rows(original, copy);
  // Exporting the copy gives byte-identical files.
  export_cgdb_text(copy, dir / "text2");
  for (const char* t : {"grasp.txt", "original_model.txt", "build_job.txt", "alignment.txt"}) {
    EXPECT_EQ(read(dir / "text" / t), read(dir / "text2" / t)) << t;
  }
}

TEST(CgdbText, MillimetreTextRoundTripsEveryDoubleBitExactly) {
  std::uint64_t state = 77;
  int checked = 0;
  for (int i = 0; i < 200000; ++i) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    double x = std::bit_cast<double>(state);
    if (!std::isfinite(x)) continue;
    if (i % 2) x = test::uniform(state, -1.0, 1.0);   // and ordinary lengths
    std::string text;
    detail::append_shifted(text, x, 3);
    const auto back = detail::parse_shifted(text, -3);
    ASSERT_TRUE(back.has_value()) << text;
    ASSERT_EQ(std::bit_cast<std::uint64_t>(*back), std::bit_cast<std::uint64_t>(x)) << text;
    // The text is the millimetre value: parsing it plainly gives 1000 x to within an ulp.
    if (std::abs(x) < 1e300 && std::abs(x) > 1e-300) {
      const double mm = *detail::parse_double(text);
      ASSERT_LE(std::abs(mm - 1000.0 * x), 2.0 * std::abs(1000.0 * x) * 0x1p-52) << text;
    }
    ++checked;
  }
  EXPECT_GT(checked, 190000);
}

TEST(CgdbText, LengthsAreMillimetresAndPositionsUseTheCgdbBraces) {
  TempDir dir("cgdb");
  SqliteStore store = SqliteStore::open(dir / "a.sqlite", OpenMode::create);
  OriginalModelRecord m;
  m.name = "m1";
  m.geometry_path = "m1.off";
  m.rescale = 0.0254;   // inches to metres: 25.4 file units -> mm
  m.approximate_radius = 0.05;
  const auto id = store.insert_original_model(m);
  const auto sid = store.insert_scaled_model({0, id, "m1_100", 1.0, 0.05});
  const auto hand = store.ensure_hand("human");
  const auto src = store.ensure_grasp_source("HUMAN", "by hand");
  GraspRecord g{0, sid, hand, src, {}};
  g.grasp.pregrasp_pose.translation() = Vec3(0.1, -0.02, 0.0);
  g.grasp.pregrasp_dofs = {0.5, 1.0};
  g.grasp.contacts.push_back(make_contact(Vec3(0.001, 0.0, 0.25), Vec3(0, 0, 1), 1.0, 3));
  store.insert_grasp(g);
  export_cgdb_text(store, dir / "text");
  const std::string grasp = read(dir / "text/grasp.txt");
  EXPECT_EQ(grasp.substr(0, grasp.find('\n')),
            "grasp_id\tscaled_model_id\thand_id\tgrasp_source_id\tgrasp_pregrasp_joints\t"
            "grasp_pregrasp_position\tgrasp_grasp_joints\tgrasp_grasp_position\tgrasp_contacts\t"
            "grasp_epsilon_quality\tgrasp_volume_quality\tgrasp_energy\tgrasp_pregrasp_eigen\t"
            "grasp_pregrasp_transform\tgrasp_grasp_transform\tgrasp_grasp_joint_angles\t"
            "grasp_contact_normals\tgrasp_contact_mu\tgrasp_contact_links\tgrasp_contact_frames");
    EXPECT_NE(grasp.find("\t{5,0.5,1}\t{0,100,-20,0,1,0,0,0}\t{5}\t{0,0,0,0,1,0,0,0}\t{1,0,250}\t"),
            std::string::npos) << grasp;
  EXPECT_NE(grasp.find("\t{1,0,0,100,0,1,0,-20,0,0,1,0}\t"), std::string::npos) << grasp;
  const std::string model = read(dir / "text/original_model.txt");
  EXPECT_NE(model.find("1\tm1\tm1.off\t{}\t25.4\t50\t{0,0,0}\t{1,0,0,0,1,0,0,0,1}\t{}\n"), std::string::npos) << model;
  EXPECT_NE(read(dir / "text/scaled_model.txt").find("1\tm1_100\t1\t1\t50\n"), std::string::npos);
}

class CgdbTextMalformed : public ::testing::Test {
 protected:
  void SetUp() override {
    SqliteStore store = SqliteStore::open(dir_ / "a.sqlite", OpenMode::create);
    test::fill_store(store, 2, 2, 41);
    export_cgdb_text(store, dir_ / "text");
  }

  // Replaces line `line` (1-based) of `table`.txt by `text`, imports, expects the error.
  void expect_refused(const std::string& table, const std::function<void(std::string&)>& edit,
                      const std::string& location, const std::string& reason) {
    const auto file = dir_ / "text" / (table + ".txt");
    std::string content = read(file);
    const std::string saved = content;
    edit(content);
    write(file, content);
    const auto db = dir_ / test::numbered("b", attempt_++);
    SqliteStore target = SqliteStore::open(db, OpenMode::create);
    try {
      import_cgdb_text(dir_ / "text", target);
      ADD_FAILURE() << "accepted an edited " << table;
    } catch (const Error& e) {
      EXPECT_EQ(e.input(), file.string()) << e.what();
      EXPECT_NE(e.location().find(location), std::string::npos) << e.what();
      EXPECT_NE(e.reason().find(reason), std::string::npos) << e.what();
    }
    EXPECT_EQ(target.counts().original_models, 0);   // all or nothing
    EXPECT_EQ(target.counts().hands, 0);
    EXPECT_EQ(target.counts().grasps, 0);
    write(file, saved);
  }

  static void replace_field(std::string& content, int line, int column, const std::string& value) {
    std::size_t start = 0;
    for (int l = 1; l < line; ++l) start = content.find('\n', start) + 1;
    for (int c = 0; c < column; ++c) start = content.find('\t', start) + 1;
    const std::size_t end = content.find_first_of("\t\n", start);
    content.replace(start, end - start, value);
  }

  TempDir dir_{"cgdb"};
  int attempt_ = 0;
};

TEST_F(CgdbTextMalformed, RefusesBadColumnCountsNumbersAndArrays) {
  expect_refused("scaled_model", [](std::string& s) { replace_field(s, 3, 2, "1\textra"); }, "line 3", "columns");
  expect_refused("scaled_model", [](std::string& s) { replace_field(s, 2, 2, "1.2.5"); }, "line 2, column 3", "not a number");
  expect_refused("grasp", [](std::string& s) { replace_field(s, 4, 9, "1e3x"); }, "line 4, column 10", "not a number");
  expect_refused("grasp", [](std::string& s) { replace_field(s, 2, 4, "{4,1,2}"); }, "line 2, column 5", "malformed array");
  expect_refused("grasp", [](std::string& s) { replace_field(s, 2, 13, "{1,,2}"); }, "line 2, column 14", "malformed array");
  expect_refused("grasp", [](std::string& s) { replace_field(s, 2, 16, "{1}"); }, "line 2", "contact columns");
  expect_refused("build_job", [](std::string& s) { replace_field(s, 2, 3, "running"); }, "line 2, column 4", "pending or done");
  expect_refused("hand", [](std::string& s) { replace_field(s, 1, 1, "name"); }, "line 1", "header");
}

TEST_F(CgdbTextMalformed, RefusesDuplicateIdsAndDanglingReferences) {
  expect_refused("hand", [](std::string& s) { replace_field(s, 3, 0, "1"); }, "line 3, column 1", "duplicate id");
  expect_refused("hand", [](std::string& s) { replace_field(s, 3, 1, "barrett-rubber"); }, "line 3", "also the name on line 2");
  expect_refused("scaled_model", [](std::string& s) { replace_field(s, 2, 3, "99"); }, "line 2", "refers to no row: 99");
  expect_refused("grasp", [](std::string& s) { replace_field(s, 5, 2, "77"); }, "line 5", "refers to no row: 77");
}

TEST_F(CgdbTextMalformed, RefusesMissingFilesUnknownTablesAndNonEmptyStores) {
  std::filesystem::rename(dir_ / "text/neighbor.txt", dir_ / "neighbor.txt");
  {
    SqliteStore target = SqliteStore::open(dir_ / "c.sqlite", OpenMode::create);
    try {
      import_cgdb_text(dir_ / "text", target);
      ADD_FAILURE() << "imported without neighbor.txt";
    } catch (const Error& e) {
      EXPECT_EQ(e.input(), (dir_ / "text/neighbor.txt").string());
      EXPECT_NE(e.reason().find("missing"), std::string::npos);
    }
    EXPECT_EQ(target.counts().hands, 0);
  }
  std::filesystem::rename(dir_ / "neighbor.txt", dir_ / "text/neighbor.txt");
  write(dir_ / "text/grasps_extra.txt", "x\n");
  SqliteStore target = SqliteStore::open(dir_ / "d.sqlite", OpenMode::create);
  EXPECT_THROW(import_cgdb_text(dir_ / "text", target), Error);
  std::filesystem::remove(dir_ / "text/grasps_extra.txt");
  import_cgdb_text(dir_ / "text", target);
  EXPECT_THROW(import_cgdb_text(dir_ / "text", target), Error);   // not empty any more
}

}  // namespace
}  // namespace graspdb
