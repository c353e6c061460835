// Specification of the CGDB text import's rule set (database/record_checks.hpp and
// database/cgdb_text.hpp): each broken rule is refused naming the file, the line, the column
// and why, its neighbours (other columns, other tables, other magnitudes, the valid side of
// each bound) are accepted, and a refused import leaves its target as it was.

#include "graspdb/database/cgdb_text.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

#include "graspdb/database/compare.hpp"
#include "graspdb/database/record_checks.hpp"
#include "store_support.hpp"

namespace graspdb {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

std::string file_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put_file(const fs::path& file, const std::string& text) {
  std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
}

// Byte range of field `column` (0-based) of line `line` (1-based).
std::pair<std::size_t, std::size_t> field_range(const std::string& content, int line, int column) {
  std::size_t start = 0;
  for (int l = 1; l < line; ++l) start = content.find('\n', start) + 1;
  for (int c = 0; c < column; ++c) start = content.find('\t', start) + 1;
  return {start, content.find_first_of("\t\n", start)};
}

std::string field_of(const std::string& content, int line, int column) {
  const auto [start, end] = field_range(content, line, column);
  return content.substr(start, end - start);
}

void set_field(std::string& content, int line, int column, const std::string& value) {
  const auto [start, end] = field_range(content, line, column);
  content.replace(start, end - start, value);
}

// Element `index` of the brace array in field `column` of line `line` set to `value`.
void set_element(std::string& content, int line, int column, int index, const std::string& value) {
  std::string field = field_of(content, line, column);
  std::size_t start = 1;
  for (int i = 0; i < index; ++i) start = field.find(',', start) + 1;
  const std::size_t end = field.find_first_of(",}", start);
  field.replace(start, end - start, value);
  set_field(content, line, column, field);
}

// A small valid dump: 2 models x 2 scales x 2 hands of done jobs with 2 grasps each (grasp.txt
// lines 2-17, two per job in job order), plus a third scale of m100 with a pending job of
// barrett-rubber (build_job.txt line 10, scaled model 5).
class CgdbTextRules : public ::testing::Test {
 protected:
  void SetUp() override {
    SqliteStore store = SqliteStore::open(dir_ / "source.sqlite", OpenMode::create);
    test::fill_store(store, 2, 2, 41);
    const auto extra = store.insert_scaled_model({0, store.original_models().front().id, "m100_150", 1.5, 0.09});
    store.insert_job({0, extra, *store.hand_id("barrett-rubber"), JobStatus::pending, 12, 0, 0, 0});
    export_cgdb_text(store, text_);
  }

  // Applies `edit` to `table`.txt, imports into an absent file and expects an Error naming
  // the file (`in_table`.txt, the edited one unless given), `location` and `reason`; the
  // target stays absent. Restores the file.
  std::string refused(const std::string& table, const std::function<void(std::string&)>& edit,
                      const std::string& location, const std::string& reason,
                      const std::string& in_table = {}) {
    const fs::path file = text_ / (table + ".txt");
    const std::string saved = file_text(file);
    std::string content = saved;
    edit(content);
    put_file(file, content);
    const fs::path target = dir_ / "target.sqlite";
    std::string what;
    try {
      import_cgdb_text(text_, target);
      ADD_FAILURE() << "accepted an edited " << table << " (" << reason << ")";
    } catch (const Error& e) {
      what = e.what();
      EXPECT_EQ(e.input(), (text_ / ((in_table.empty() ? table : in_table) + ".txt")).string()) << what;
      EXPECT_NE(e.location().find(location), std::string::npos) << what;
      EXPECT_NE(e.reason().find(reason), std::string::npos) << what;
    }
    EXPECT_FALSE(fs::exists(target)) << what;
    for (const auto& entry : fs::directory_iterator(dir_.path())) {
      EXPECT_EQ(entry.path().filename().string().find("partial"), std::string::npos) << entry.path();
    }
    put_file(file, saved);
    return what;
  }

  // Applies `edit`, expects the import to succeed, and returns the imported store's content.
  StoreContent accepted(const std::string& table, const std::function<void(std::string&)>& edit) {
    const fs::path file = text_ / (table + ".txt");
    const std::string saved = file_text(file);
    std::string content = saved;
    edit(content);
    put_file(file, content);
    const fs::path target = dir_ / test::numbered("accepted", attempt_++);
    StoreContent imported;
    try {
      import_cgdb_text(text_, target);
      imported = read_content(SqliteStore::open(target, OpenMode::read_only));
    } catch (const Error& e) {
      ADD_FAILURE() << "refused an edited " << table << ": " << e.what();
    }
    put_file(file, saved);
    return imported;
  }

  TempDir dir_{"cgdb_rules"};
  fs::path text_ = dir_ / "text";
  int attempt_ = 0;
};

TEST_F(CgdbTextRules, TheUneditedDumpImportsAndReExportsByteIdentically) {
  const fs::path target = dir_ / "copy.sqlite";
  const CgdbTextReport report = import_cgdb_text(text_, target);
  EXPECT_EQ(report.rows[7], (std::pair<std::string, std::size_t>("grasp", 16)));
  const SqliteStore copy = SqliteStore::open(target, OpenMode::read_only);
  const SqliteStore source = SqliteStore::open(dir_ / "source.sqlite", OpenMode::read_only);
  EXPECT_EQ(content_difference(read_content(copy), read_content(source), {true, {}}), "");
  const std::vector<CgdbTextFile> again = format_cgdb_text(copy);
  for (const CgdbTextFile& f : again) EXPECT_EQ(f.content, file_text(text_ / f.source)) << f.table;
}

// Issue: a pending job beside its grasps imported, and a resumed build stored them twice.
TEST_F(CgdbTextRules, APendingJobWithGraspsIsRefused) {
  refused("build_job", [](std::string& s) {
    set_field(s, 2, 3, "pending");
    set_field(s, 2, 5, "0");
    set_field(s, 2, 6, "0");
    set_field(s, 2, 7, "0");
  }, "line 2, column 2 (scaled_model_id)", "build_job.txt line 2) is pending", "grasp");
  // The pending job of the dump given a grasp: a copy of grasp 1 on its scaled model.
  refused("grasp", [](std::string& s) {
    std::string line = s.substr(s.find('\n') + 1);
    line = line.substr(0, line.find('\n') + 1);
    set_field(line, 1, 0, "99");
    set_field(line, 1, 1, "5");
    s += line;
  }, "line 18, column 2", "pending job has no grasps");
  // A job marked pending but keeping its results is refused by the row rule.
  refused("build_job", [](std::string& s) { set_field(s, 2, 3, "pending"); }, "line 2, column 4",
          "a pending job has 0 seconds, 0 grasps and 0 evaluations");
}

TEST_F(CgdbTextRules, ADoneJobHoldsExactlyItsCountOfGrasps) {
  for (const char* count : {"3", "1", "0"}) {
    refused("build_job", [&](std::string& s) { set_field(s, 4, 6, count); },
            "line 4, column 7 (build_job_grasps)", std::string("done with ") + count + " grasps but");
  }
  refused("grasp", [](std::string& s) { set_field(s, 3, 1, "2"); }, "line 2, column 7",
          "done with 2 grasps but", "build_job");   // grasp 2 moved from job 1 to job 3
  refused("build_job", [](std::string& s) { set_field(s, 4, 6, "-2"); }, "line 4, column 7", ">= 0");
}

TEST_F(CgdbTextRules, EveryNumberIsFinite) {
  refused("grasp", [](std::string& s) { set_element(s, 2, 5, 2, "nan"); },
          "line 2, column 6 (grasp_pregrasp_position)", "value 2 is not finite (nan)");
  refused("grasp", [](std::string& s) { set_element(s, 3, 7, 5, "inf"); },
          "line 3, column 8 (grasp_grasp_position)", "value 5 is not finite (inf)");
  refused("grasp", [](std::string& s) { set_element(s, 4, 13, 3, "-inf"); },
          "line 4, column 14 (grasp_pregrasp_transform)", "translation is not finite");
  refused("grasp", [](std::string& s) { set_element(s, 4, 14, 1, "nan"); },
          "line 4, column 15 (grasp_grasp_transform)", "not finite");
  refused("grasp", [](std::string& s) { set_element(s, 2, 4, 1, "nan"); },
          "column 5 (grasp_pregrasp_joints)", "not finite");
  refused("grasp", [](std::string& s) { set_element(s, 2, 8, 0, "nan"); },
          "column 9 (grasp_contacts)", "contact 1: point is not finite");
  refused("grasp", [](std::string& s) { set_element(s, 2, 15, 6, "inf"); },
          "column 16 (grasp_grasp_joint_angles)", "value 7 is not finite");
  refused("grasp", [](std::string& s) { set_element(s, 2, 12, 0, "nan"); },
          "column 13 (grasp_pregrasp_eigen)", "not finite");
  refused("original_model", [](std::string& s) { set_element(s, 3, 6, 1, "nan"); },
          "line 3, column 7 (original_model_center_of_mass)", "value 2 is not finite");
  refused("original_model", [](std::string& s) { set_element(s, 2, 8, 120, "inf"); },
          "column 9 (original_model_descriptor)", "value 121 is not finite");
  refused("neighbor", [](std::string& s) { set_field(s, 2, 4, "nan"); }, "column 5 (neighbor_distance)", "not finite");
  refused("alignment", [](std::string& s) { set_element(s, 2, 4, 0, "nan"); }, "column 5 (alignment)", "not finite");
  refused("build_job", [](std::string& s) { set_field(s, 3, 5, "inf"); }, "column 6 (build_job_seconds)", "not finite");
  // Issue: a NaN epsilon was reported as "NOT NULL constraint failed".
  for (int column : {9, 10, 11}) {
    const std::string what = refused("grasp", [&](std::string& s) { set_field(s, 5, column, "nan"); },
                                     "line 5, column " + std::to_string(column + 1), "is not finite (nan)");
    EXPECT_EQ(what.find("NOT NULL"), std::string::npos) << what;
  }
}

TEST_F(CgdbTextRules, RadiiScalesAndRescalesArePositive) {
  for (const char* value : {"-50", "0", "-0", "inf", "nan", "-1e-300"}) {
    const std::string reason = std::string(value) == "inf" || std::string(value) == "nan" ? "not finite" : "must be > 0";
    refused("original_model", [&](std::string& s) { set_field(s, 2, 5, value); },
            "line 2, column 6 (original_model_approximate_radius)", reason);
    refused("original_model", [&](std::string& s) { set_field(s, 3, 4, value); },
            "line 3, column 5 (original_model_grasping_rescale)", reason);
    refused("scaled_model", [&](std::string& s) { set_field(s, 4, 4, value); },
            "line 4, column 5 (scaled_model_approximate_radius)", reason);
    refused("scaled_model", [&](std::string& s) { set_field(s, 4, 2, value); },
            "line 4, column 3 (scaled_model_scale)", reason);
  }
  // The valid side of each bound, at every magnitude.
  for (const char* value : {"1e-300", "4.9e-321", "1e300", "1"}) {
    const StoreContent c = accepted("original_model", [&](std::string& s) {
      set_field(s, 2, 4, value);
      set_field(s, 2, 5, value);
    });
    ASSERT_EQ(c.models.size(), 2u);
    EXPECT_EQ(c.models.at("m100").rescale, *detail::parse_shifted(value, -3));
    EXPECT_GT(c.models.at("m100").approximate_radius, 0.0);
  }
  refused("neighbor", [](std::string& s) { set_field(s, 2, 4, "-0.5"); }, "column 5 (neighbor_distance)", "must be >= 0");
  refused("grasp", [](std::string& s) { set_field(s, 6, 10, "-1e-9"); }, "column 11 (grasp_volume_quality)", "must be >= 0");
  // Epsilon and energy may be negative.
  EXPECT_EQ(accepted("grasp", [](std::string& s) { set_field(s, 6, 9, "-0.5"); }).grasps.size(), 8u);
}

TEST_F(CgdbTextRules, TextIsPrintableUtf8) {
  const std::string nul("barrett\0rubber", 14);
  const std::string what = refused("hand", [&](std::string& s) { set_field(s, 2, 1, nul); },
                                   "line 2, column 2 (hand_name)", "control character U+0000 at byte 7");
  EXPECT_NE(what.find("'barrett\\x00rubber'"), std::string::npos) << what;
  EXPECT_EQ(what.find('\0'), std::string::npos);
  refused("hand", [](std::string& s) { set_field(s, 3, 1, "hu\x7fman"); }, "column 2 (hand_name)", "U+007F");
  refused("hand", [](std::string& s) { set_field(s, 3, 1, "hu\xc2\x85man"); }, "column 2", "U+0085");
  refused("hand", [](std::string& s) { set_field(s, 3, 1, "hu\xffman"); }, "column 2", "invalid UTF-8 at byte 2");
  refused("hand", [](std::string& s) { set_field(s, 3, 1, "hu\xc0\xafman"); }, "column 2", "invalid UTF-8");
  refused("hand", [](std::string& s) { set_field(s, 3, 1, "hu\xed\xa0\x80man"); }, "column 2", "invalid UTF-8");
  refused("hand", [](std::string& s) { set_field(s, 3, 1, "human\xe2\x82"); }, "column 2", "truncated UTF-8");
  refused("hand", [](std::string& s) { set_field(s, 3, 1, ""); }, "column 2 (hand_name)", "is empty");
  refused("grasp_source", [](std::string& s) { set_field(s, 2, 2, "a\x01z"); }, "column 3 (grasp_source_description)", "U+0001");
  refused("original_model", [](std::string& s) { set_field(s, 2, 2, "m\x1b.off"); }, "column 3 (original_model_geometry_path)", "U+001B");
  refused("original_model", [](std::string& s) { set_field(s, 2, 3, "{mug,house hold}"); }, "column 4 (original_model_tags)", "holds a comma");
  refused("graspdb_meta", [](std::string& s) { set_field(s, 2, 1, "x\ry"); }, "column 2 (graspdb_meta_value)", "U+000D");
  // Printable UTF-8 beyond ASCII is accepted, and kept byte for byte.
  const StoreContent c = accepted("hand", [](std::string& s) { set_field(s, 3, 1, "Hand \xc3\xa4 \xe2\x82\xac \xf0\x9f\xa4\x96"); });
  EXPECT_EQ(c.hands.count("Hand \xc3\xa4 \xe2\x82\xac \xf0\x9f\xa4\x96"), 1u);
  EXPECT_EQ(accepted("grasp_source", [](std::string& s) { set_field(s, 2, 2, ""); }).grasp_sources.at("EIGENGRASPS"), "");
}

// Issue: corrupt arrays printed raw binary bytes.
TEST_F(CgdbTextRules, CorruptFieldsAreQuotedWithEscapesAndCut) {
  std::string binary = "{1,\x01\xfe\x7f";
  binary += '\0';
  binary += "2}";
  const std::string what = refused("grasp", [&](std::string& s) { set_field(s, 2, 8, binary); },
                                   "column 9 (grasp_contacts)", "malformed number '\\x01\\xfe\\x7f\\x002' in array");
  for (const char c : what) EXPECT_TRUE(c >= 0x20 && c < 0x7f) << what;
  const std::string junk(5000, '#');
  const std::string long_what = refused("scaled_model", [&](std::string& s) { set_field(s, 2, 2, junk); },
                                        "column 3 (scaled_model_scale)", "not a number: '######");
  EXPECT_NE(long_what.find("... (5000 bytes)"), std::string::npos);
  EXPECT_LT(long_what.size(), 300u) << long_what;
  EXPECT_NE(refused("grasp", [](std::string& s) { set_field(s, 2, 4, "{5,0\\1}"); }, "column 5", "malformed").find("\\x5c"),
            std::string::npos);
}

// Issue: an edited grasp_pregrasp_position was silently replaced from the transform.
TEST_F(CgdbTextRules, APositionThatDisagreesWithItsTransformIsRefusedNamingBothColumns) {
  const std::string what = refused("grasp", [](std::string& s) { set_element(s, 6, 5, 1, "12.5"); },
                                   "line 6, column 6 (grasp_pregrasp_position)",
                                   "disagrees with column 14 (grasp_pregrasp_transform)");
  EXPECT_NE(what.find("edit both, or neither"), std::string::npos);
  refused("grasp", [](std::string& s) { set_element(s, 7, 7, 4, "0.5"); },
          "line 7, column 8 (grasp_grasp_position)", "column 15 (grasp_grasp_transform)");
  // An edit of the transform alone disagrees too.
  refused("grasp", [](std::string& s) { set_element(s, 8, 13, 7, "1"); }, "column 6 (grasp_pregrasp_position)", "disagrees");
  // A nanometre below the agreement bound: the quaternion with its sign flipped is the same pose.
  const StoreContent c = accepted("grasp", [](std::string& s) {
    std::string field = field_of(s, 9, 5);
    std::string flipped = "{0";
    std::size_t start = field.find(',') + 1;
    for (int i = 0; i < 7; ++i) {
      const std::size_t end = field.find_first_of(",}", start);
      std::string v = field.substr(start, end - start);
      if (i >= 3) v = v.front() == '-' ? v.substr(1) : "-" + v;
      flipped += "," + v;
      start = end + 1;
    }
    set_field(s, 9, 5, flipped + "}");
  });
  EXPECT_EQ(c.grasps.size(), 8u);
  // A quaternion of a wrong length is malformed, not a disagreement.
  refused("grasp", [](std::string& s) { set_field(s, 2, 5, "{0,1,2,3,1,0,0}"); }, "column 6", "array of 6 values, expected 7");
}

TEST_F(CgdbTextRules, RotationsNormalsAndContactFieldsAreChecked) {
  refused("original_model", [](std::string& s) { set_field(s, 2, 7, "{2,0,0,0,1,0,0,0,1}"); },
          "column 8 (original_model_principal_axes)", "not a rotation");
  refused("original_model", [](std::string& s) { set_field(s, 2, 7, "{-1,0,0,0,1,0,0,0,1}"); },
          "column 8", "determinant > 0");
  EXPECT_EQ(accepted("original_model", [](std::string& s) { set_field(s, 2, 7, "{0,-1,0,1,0,0,0,0,1}"); }).models.size(), 2u);
  refused("alignment", [](std::string& s) { set_field(s, 2, 4, "{1,0,0,0,0,1,0,0,0,0,2,0}"); }, "column 5 (alignment)", "not a rotation");
  refused("grasp", [](std::string& s) { set_element(s, 2, 16, 0, "2"); }, "column 17 (grasp_contact_normals)", "contact 1: normal is not a unit vector");
  refused("grasp", [](std::string& s) { set_element(s, 2, 17, 0, "-0.25"); }, "column 18 (grasp_contact_mu)", "contact 1: friction");
  refused("grasp", [](std::string& s) { set_element(s, 2, 18, 0, "1.5"); }, "column 19 (grasp_contact_links)", "not an integer: 1.5");
  refused("grasp", [](std::string& s) { set_element(s, 2, 18, 0, "1e10"); }, "column 19", "not an integer");
  refused("grasp", [](std::string& s) { set_element(s, 2, 18, 0, "-2"); }, "column 19", "link below -1");
  refused("grasp", [](std::string& s) { set_element(s, 2, 19, 0, "7"); }, "column 20 (grasp_contact_frames)", "contact 1: is not a rotation");
}

TEST_F(CgdbTextRules, IdsArePositiveAndReferencesResolve) {
  refused("hand", [](std::string& s) { set_field(s, 2, 0, "0"); }, "line 2, column 1 (hand_id)", "an id must be >= 1, not 0");
  refused("original_model", [](std::string& s) { set_field(s, 3, 0, "-4"); }, "column 1 (original_model_id)", ">= 1");
  refused("scaled_model", [](std::string& s) { set_field(s, 2, 3, "99"); }, "line 2, column 4 (original_model_id)", "refers to no row: 99");
  refused("build_job", [](std::string& s) { set_field(s, 3, 2, "3"); }, "line 3, column 3 (hand_id)", "refers to no row: 3");
  refused("grasp", [](std::string& s) { set_field(s, 5, 3, "2"); }, "line 5, column 4 (grasp_source_id)", "refers to no row");
  refused("neighbor", [](std::string& s) { set_field(s, 2, 3, "7"); }, "column 4 (distance_function_id)", "refers to no row");
  refused("alignment", [](std::string& s) { set_field(s, 2, 3, "9"); }, "column 4 (alignment_method_id)", "refers to no row");
  refused("neighbor", [](std::string& s) { set_field(s, 2, 2, field_of(s, 2, 1)); },
          "column 3 (neighbor_original_model_id)", "not its own neighbour");
}

TEST_F(CgdbTextRules, NamesAndKeysAreUnique) {
  refused("hand", [](std::string& s) { set_field(s, 3, 1, "barrett-rubber"); }, "line 3, column 2 (hand_name)",
          "'barrett-rubber' is also the name on line 2");
  refused("original_model", [](std::string& s) { set_field(s, 3, 1, "m100"); }, "line 3, column 2", "also the name");
  refused("scaled_model", [](std::string& s) { set_field(s, 3, 1, field_of(s, 2, 1)); }, "line 3, column 2", "also the name");
  refused("scaled_model", [](std::string& s) { set_field(s, 3, 2, field_of(s, 2, 2)); }, "line 3, column 3 (scaled_model_scale)",
          "a second scaled model");
  refused("build_job", [](std::string& s) { set_field(s, 3, 2, "1"); }, "line 3, column 2", "a second job");   // job 2's hand: job 1's key
  refused("neighbor", [](std::string& s) { set_field(s, 3, 2, field_of(s, 2, 2)); set_field(s, 3, 1, field_of(s, 2, 1)); },
          "line 3, column 3", "the same neighbour twice");
}

TEST_F(CgdbTextRules, ArrayLengthsAgreeAcrossRows) {
  refused("original_model", [](std::string& s) { set_field(s, 3, 8, "{1,2}"); }, "line 3, column 9",
          "2 values; the first model's descriptor has 121");
  refused("grasp", [](std::string& s) { set_field(s, 6, 12, "{1,2,3}"); }, "line 6, column 13 (grasp_pregrasp_eigen)",
          "3 values; the first grasp of hand 1 (line 2) has 2");
  refused("grasp", [](std::string& s) { set_field(s, 6, 4, "{5,1,2,3}"); set_field(s, 6, 6, "{5,1,2,3}"); },
          "line 6, column 5 (grasp_pregrasp_joints)", "3 values");
  refused("grasp", [](std::string& s) { set_field(s, 4, 6, "{5,1,2,3}"); }, "column 7 (grasp_grasp_joints)",
          "3 DOF values, the pre-grasp has 4");
  // Another hand's grasps may have other lengths.
  EXPECT_EQ(accepted("grasp", [](std::string& s) {
              for (int line : {4, 5, 8, 9, 12, 13, 16, 17}) set_field(s, line, 15, "{1,2}");   // every human grasp
            }).grasps.size(), 8u);
}

TEST_F(CgdbTextRules, ARefusedImportLeavesAnExistingTargetAsItWas) {
  const fs::path target = dir_ / "existing.sqlite";
  { SqliteStore::open(target, OpenMode::create); }
  const fs::path grasp = text_ / "grasp.txt";
  const std::string saved = file_text(grasp);
  std::string edited = saved;
  set_field(edited, 17, 9, "nan");
  put_file(grasp, edited);
  EXPECT_THROW(import_cgdb_text(text_, target), Error);
  {
    const SqliteStore store = SqliteStore::open(target, OpenMode::read_only);
    EXPECT_EQ(store.counts().hands, 0);
    EXPECT_EQ(store.counts().original_models, 0);
  }
  put_file(grasp, saved);
  import_cgdb_text(text_, target);   // the empty store takes the import
  const StoreContent before = read_content(SqliteStore::open(target, OpenMode::read_only));
  try {
    import_cgdb_text(text_, target);
    ADD_FAILURE() << "imported into a filled store";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("needs an empty store"), std::string::npos) << e.what();
  }
  EXPECT_EQ(content_difference(read_content(SqliteStore::open(target, OpenMode::read_only)), before, {true, {}}), "");
  // A target that is no store is refused untouched.
  put_file(dir_ / "notes.sqlite", "not a store");
  EXPECT_THROW(import_cgdb_text(text_, dir_ / "notes.sqlite"), Error);
  EXPECT_EQ(file_text(dir_ / "notes.sqlite"), "not a store");
}

TEST(RecordChecks, EachRecordsRulesByColumn) {
  OriginalModelRecord m;
  m.name = "m";
  m.geometry_path = "m.off";
  m.approximate_radius = 0.05;
  EXPECT_FALSE(record_problem(m));
  m.rescale = -1.0;
  ASSERT_TRUE(record_problem(m));
  EXPECT_EQ(record_problem(m)->column, "original_model_grasping_rescale");
  m.rescale = 1.0;
  m.principal_axes(0, 1) = 1e-7;   // within the tolerance
  EXPECT_FALSE(record_problem(m));
  m.principal_axes(0, 1) = 1e-5;
  EXPECT_EQ(record_problem(m)->column, "original_model_principal_axes");
  BuildJobRecord j;
  EXPECT_FALSE(record_problem(j));
  j.evaluations = 3;
  EXPECT_EQ(record_problem(j)->column, "build_job_status");
  j.status = JobStatus::done;
  EXPECT_FALSE(record_problem(j));
  GraspRecord g;
  g.grasp.contacts.push_back(make_contact(Vec3(0, 0, 0), Vec3(0, 0, 2), 0.5, 1));
  EXPECT_FALSE(record_problem(g));
  g.grasp.contacts[0].frame.col(2) = -g.grasp.contacts[0].frame.col(2);
  g.grasp.contacts[0].frame.col(1) = -g.grasp.contacts[0].frame.col(1);
  EXPECT_EQ(record_problem(g)->reason, "contact 1: the frame's third column is not the normal");
  EXPECT_EQ(detail::printable_utf8_problem("ok \xe2\x9c\x93"), "");
  EXPECT_EQ(detail::quoted_excerpt("a\\b\n"), "'a\\x5cb\\x0a'");
  EXPECT_EQ(detail::quoted_excerpt("abcdef", 3), "'abc'... (6 bytes)");
}

}  // namespace
}  // namespace graspdb
