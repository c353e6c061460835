// Specification of the viewer scene and page (exchange/viewer_scene.hpp, viewer_page.hpp):
// every hand shape posed where the grasp puts it (its contacts on their links' shapes), binary
// arrays that decode back to the scene's values, grasps sorted by epsilon, a page that holds
// its libraries and scene once and cannot be broken out of by a name, and the size budget.

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "cli/json_reader.hpp"
#include "exchange/real_grasp.hpp"
#include "graspdb/exchange/viewer_page.hpp"
#include "graspdb/exchange/viewer_scene.hpp"
#include "graspdb/geometry/primitives.hpp"
#include "support/error_message.hpp"

namespace graspdb {
namespace {

/// RFC 4648 base64 decoding, written the slow, obvious way.
std::vector<std::uint8_t> base64_bytes(const std::string& text) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<std::uint8_t> out;
  std::uint32_t bits = 0;
  int count = 0;
  for (const char c : text) {
    if (c == '=') break;
    bits = (bits << 6) | static_cast<std::uint32_t>(alphabet.find(c));
    count += 6;
    if (count >= 8) {
      count -= 8;
      out.push_back(static_cast<std::uint8_t>(bits >> count));
    }
  }
  return out;
}

std::vector<float> base64_floats(const std::string& text) {
  const std::vector<std::uint8_t> bytes = base64_bytes(text);
  std::vector<float> out;
  for (std::size_t i = 0; i + 4 <= bytes.size(); i += 4) {
    const std::uint32_t word = bytes[i] | (bytes[i + 1] << 8) | (bytes[i + 2] << 16) | (std::uint32_t{bytes[i + 3]} << 24);
    out.push_back(std::bit_cast<float>(word));
  }
  return out;
}

std::string base64_of(const std::string& text) {
  std::string out;
  detail::append_base64(out, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
  return out;
}

ViewerScene one_grasp_scene() {
  const auto& hand = shared_hand<test::ExchangeHand>();
  ViewerScene scene;
  scene.title = "sphere";
  scene.models.push_back({"sphere.off", test::exchange_sphere().mesh(), Vec3::Zero()});
  scene.hands.push_back(viewer_hand(hand));
  scene.sets.push_back({0, 1.0, 0, {viewer_grasp(hand, test::exchange_grasp(), "grasp_000", "test")}});
  return scene;
}

const ViewerAssets test_assets{{"var THREE = {};", "THREE.OrbitControls = 1;"}, "notice -- text", "viewer();", "body{}"};

TEST(Base64, EncodesTheRfc4648TestVectors) {
  EXPECT_EQ(base64_of(""), "");
  EXPECT_EQ(base64_of("f"), "Zg==");
  EXPECT_EQ(base64_of("fo"), "Zm8=");
  EXPECT_EQ(base64_of("foo"), "Zm9v");
  EXPECT_EQ(base64_of("foob"), "Zm9vYg==");
  EXPECT_EQ(base64_of("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64_of("foobar"), "Zm9vYmFy");
}

TEST(Base64, WritesFloat32LittleEndian) {
  std::vector<std::uint8_t> bytes;
  const double values[] = {1.0, -2.5};
  detail::append_float32s(bytes, values);
  EXPECT_EQ(bytes, (std::vector<std::uint8_t>{0x00, 0x00, 0x80, 0x3f, 0x00, 0x00, 0x20, 0xc0}));
}

TEST(ViewerScene, PlacesEveryContactOnAShapeOfItsLinkAtTheGrasp) {
  const auto& hand = shared_hand<test::ExchangeHand>();
  const Grasp g = test::exchange_grasp();
  ASSERT_GE(g.contacts.size(), 3u);
  const ViewerGrasp v = viewer_grasp(hand, g, "grasp_000", "test");
  ASSERT_EQ(v.grasp_shapes.size(), hand.shapes().size());
  for (const Contact& c : g.contacts) {
    double nearest = INFINITY;
    for (std::size_t s = 0; s < hand.shapes().size(); ++s) {
      if (hand.shape_link(static_cast<int>(s)) != c.link) continue;
      // The contact lies on the shape's surface, where its outward normal is the contact's
      // normal (into the object): the shape's support along it reaches the contact.
      const Vec3 outward = v.grasp_shapes[s].linear().transpose() * c.normal;
      const Vec3 local = v.grasp_shapes[s].inverse() * c.point;
      const double support = std::visit([&](const auto& shape) { return shape.support(outward).dot(outward); },
                                        hand.shapes()[s].shape);
      nearest = std::min(nearest, std::abs(support - local.dot(outward)));
    }
    EXPECT_LT(nearest, 2e-3) << "contact on link " << c.link;
  }
}

TEST(ViewerScene, KeepsThePalmWhereThePregraspPutsIt) {
  const auto& hand = shared_hand<test::ExchangeHand>();
  const Grasp g = test::exchange_grasp();
  const ViewerGrasp v = viewer_grasp(hand, g, "grasp_000", "test");
  // Shape 0 is the palm's: the pre-grasp pose places the approach frame, so the palm shape sits
  // at pose * approach^-1 * offset whatever the joints.
  ASSERT_EQ(hand.shape_link(0), 0);
  const Pose expected = g.pregrasp_pose * hand.approach_frame().inverse(Eigen::Isometry) * hand.shapes()[0].offset;
  EXPECT_TRUE(v.pregrasp_shapes[0].isApprox(expected, 1e-12));
  EXPECT_GT((v.pregrasp_shapes[0].translation() - v.grasp_shapes[0].translation()).norm(), 1e-3)
      << "the hand approached between pre-grasp and grasp";
}

TEST(ViewerScene, RefusesAGraspOfAnotherHand) {
  const auto& hand = shared_hand<test::ExchangeHand>();
  Grasp g = test::exchange_grasp();
  g.grasp_joints.pop_back();
  EXPECT_EQ(test::error_message([&] { viewer_grasp(hand, g, "grasp_000", "plan.json grasps.0"); }),
            "plan.json grasps.0: grasp.joint_values: has 7 values, hand 'barrett-rubber' has 8");
}

TEST(ViewerScene, SortsByEpsilonLargestFirstWithNanLast) {
  std::vector<ViewerGrasp> grasps(4);
  const double epsilons[] = {0.1, std::nan(""), 0.3, 0.2};
  for (std::size_t i = 0; i < 4; ++i) {
    grasps[i].epsilon = epsilons[i];
    grasps[i].id = std::to_string(i);
  }
  sort_by_epsilon(grasps);
  EXPECT_EQ(grasps[0].id, "2");
  EXPECT_EQ(grasps[1].id, "3");
  EXPECT_EQ(grasps[2].id, "0");
  EXPECT_EQ(grasps[3].id, "1");
}

TEST(ViewerPage, SceneJsonDecodesBackToTheSceneInFloat32) {
  const ViewerScene scene = one_grasp_scene();
  const cli::JsonValue json = cli::parse_json(viewer_scene_json(scene), "scene");
  EXPECT_EQ(json.find("format")->text, "graspdb-viewer");
  const cli::JsonValue& model = json.find("models")->items.at(0);
  const std::vector<float> vertices = base64_floats(model.find("vertices")->text);
  const TriMesh& mesh = scene.models[0].mesh;
  ASSERT_EQ(vertices.size(), 3 * mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(vertices[3 * i + k], static_cast<float>(mesh.vertices[i][k]));
  }
  const std::vector<std::uint8_t> triangles = base64_bytes(model.find("triangles")->text);
  ASSERT_EQ(triangles.size(), 12 * mesh.triangles.size());
  EXPECT_EQ(triangles[4] | (triangles[5] << 8), static_cast<int>(mesh.triangles[0][1]));

  const cli::JsonValue& set = json.find("sets")->items.at(0);
  const ViewerGrasp& g = scene.sets[0].grasps[0];
  const std::vector<float> poses = base64_floats(set.find("poses")->text);
  const std::size_t shapes = scene.hands[0].shapes.size();
  ASSERT_EQ(poses.size(), 14 * shapes);
  const Pose& last = g.grasp_shapes.back();
  const Quat q(last.linear());
  const float* at = &poses[7 * (2 * shapes - 1)];
  EXPECT_EQ(at[0], static_cast<float>(last.translation().x()));
  EXPECT_EQ(at[2], static_cast<float>(last.translation().z()));
  EXPECT_EQ(at[6], static_cast<float>(q.w()));
  const std::vector<float> contacts = base64_floats(set.find("contacts")->text);
  ASSERT_EQ(contacts.size(), 7 * g.contacts.size());
  EXPECT_EQ(contacts[3], static_cast<float>(g.contacts[0].normal.x()));
  EXPECT_EQ(contacts[6], static_cast<float>(g.contacts[0].mu));
  const cli::JsonValue& row = set.find("grasps")->items.at(0);
  EXPECT_EQ(row.find("contacts")->number, static_cast<double>(g.contacts.size()));
  EXPECT_EQ(row.find("epsilon")->number, g.epsilon);
  EXPECT_EQ(row.find("neighbour")->kind, cli::JsonValue::Kind::null);
}

TEST(ViewerPage, DescribesEveryShapeKindByItsParameters) {
  ViewerScene scene = one_grasp_scene();
  scene.hands[0].shapes = {{"a", Sphere(0.01, 0.002)}, {"b", Box(Vec3(0.01, 0.02, 0.03), 0.001)},
                           {"c", Capsule(0.01, 0.05)}, {"d", Cylinder(0.01, 0.04)},
                           {"e", ConvexPolytope(std::vector<Vec3>{Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()})}};
  scene.sets[0].grasps.clear();
  const cli::JsonValue json = cli::parse_json(viewer_scene_json(scene), "scene");
  const auto& shapes = json.find("hands")->items.at(0).find("shapes")->items;
  ASSERT_EQ(shapes.size(), 5u);
  EXPECT_EQ(shapes[0].find("type")->text, "sphere");
  EXPECT_DOUBLE_EQ(shapes[0].find("radius")->number, 0.012);
  EXPECT_EQ(shapes[1].find("half")->items.at(2).number, 0.03);
  EXPECT_EQ(shapes[1].find("rounding")->number, 0.001);
  EXPECT_EQ(shapes[2].find("half_length")->number, 0.05);
  EXPECT_EQ(shapes[2].find("rounding")->number, 0.01);
  EXPECT_EQ(shapes[3].find("half_height")->number, 0.04);
  EXPECT_EQ(base64_floats(shapes[4].find("points")->text).size(), 12u);
}

TEST(ViewerPage, HoldsItsLibrariesAndSceneOnceWithNoNetworkAllowed) {
  const std::string page = viewer_page_html(one_grasp_scene(), test_assets);
  EXPECT_EQ(page.find("<!doctype html>"), 0u);
  EXPECT_NE(page.find("Content-Security-Policy\" content=\"default-src 'none';"), std::string::npos);
  for (const std::string_view text : {"var THREE = {};", "THREE.OrbitControls = 1;", "viewer();", "body{}"}) {
    const std::size_t at = page.find(text);
    ASSERT_NE(at, std::string::npos) << text;
    EXPECT_EQ(page.find(text, at + 1), std::string::npos) << text;
  }
  EXPECT_NE(page.find("notice - - text"), std::string::npos) << "'--' cannot end the licence's comment";
  EXPECT_NE(page.find("<script type=\"application/json\" id=\"graspdb-scene\">{\"format\":\"graspdb-viewer\""),
            std::string::npos);
}

TEST(ViewerPage, NamesCannotEndTheSceneElement) {
  ViewerScene scene = one_grasp_scene();
  scene.title = "a</script><script>alert(1)</script>";
  const std::string page = viewer_page_html(scene, test_assets);
  EXPECT_EQ(page.find("alert(1)</script>"), std::string::npos);
  EXPECT_NE(page.find("<title>a&lt;/script&gt;&lt;script&gt;alert(1)&lt;/script&gt;</title>"), std::string::npos);
  const std::size_t start = page.find("id=\"graspdb-scene\">") + 19;
  const std::size_t end = page.find("</script>", start);
  EXPECT_EQ(cli::parse_json(page.substr(start, end - start), "scene").find("title")->text, scene.title);
}

TEST(ViewerPage, RefusesALibraryThatWouldEndItsScript) {
  const ViewerAssets broken{{"var a = '</SCRIPT>';"}, "", "", ""};
  EXPECT_NE(test::error_message([&] { viewer_page_html(one_grasp_scene(), broken); })
                .find("viewer library 0: viewer page: its code holds '</script'"),
            std::string::npos);
}

TEST(ViewerPage, RefusesAnEmptySceneAndAMissingHand) {
  ViewerScene scene = one_grasp_scene();
  scene.sets[0].hand = 3;
  EXPECT_NE(test::error_message([&] { viewer_page_html(scene, test_assets); })
                .find("names a model or hand the scene does not hold"),
            std::string::npos);
  scene.sets.clear();
  EXPECT_NE(test::error_message([&] { viewer_page_html(scene, test_assets); }).find("there is nothing to show"),
            std::string::npos);
}

TEST(ViewerPage, FifteenGraspsOnSixteenThousandTrianglesFitTheBudget) {
  ViewerScene scene = one_grasp_scene();
  scene.models[0].mesh = make_icosphere(0.05, 5);  // 20,480 triangles
  ASSERT_GE(scene.models[0].mesh.triangles.size(), 16000u);
  for (int i = 1; i < 15; ++i) scene.sets[0].grasps.push_back(scene.sets[0].grasps[0]);
  const std::string json = viewer_scene_json(scene);
  // three.js r111 and its three example files are 0.9 MB: the scene leaves the page under 2 MB.
  EXPECT_LT(json.size(), 1'000'000u);
}

}  // namespace
}  // namespace graspdb
