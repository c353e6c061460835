#include "graspdb/hand/hand_digest.hpp"

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "graspdb/contact/point_with_friction.hpp"
#include "graspdb/hand/barrett.hpp"
#include "graspdb/hand/human.hpp"
#include "graspdb/hand/registry.hpp"
#include "parallel_jaw.hpp"

namespace graspdb {
namespace {

// The smallest hand: a ball palm and one box finger on one DH revolute joint, without
// fingertips() (so its fingertip is the finger frame's origin).
struct TinyHand {
  using contact_model = PointWithFriction<8>;
  static constexpr std::string_view name = "tiny-digest-test";
  static constexpr int dof = 1;
  static constexpr int eigengrasp_dim = 1;
  static constexpr int joint_count = 1;
  static constexpr int chain_count = 1;
  static constexpr int link_count = 2;
  static constexpr std::array<DofSpec, dof> dofs{{{"q", 0.0, 1.5, 1.0, DofKind::rigid}}};
  static constexpr std::array<JointSpec, joint_count> joints{
      {named(JointSpec{0, 0, 1.0, 0.0, 0.0, 0.03, 0.0, 0.0, 1.5}, "j")}};
  static constexpr std::array<ChainSpec, chain_count> chains{{chain_at(Origin{.xyz = {0.01, 0.0, 0.0}})}};
  static std::vector<LinkSpec> links() {
    Pose offset = Pose::Identity();
    offset.translation() = Vec3(0.0, 0.0, 0.02);
    return {{"palm", -1, -1, {PlacedShape{Sphere(0.02), Pose::Identity()}}, LinkContact::point, 0.5, false},
            {"finger", 0, 0, {PlacedShape{Box(Vec3(0.01, 0.005, 0.02), 0.001), offset}}, LinkContact::point,
             0.5, true}};
  }
  static Eigen::Matrix<double, dof, eigengrasp_dim> eigengrasp_basis() {
    return Eigen::Matrix<double, dof, eigengrasp_dim>::Ones();
  }
  static Eigen::Matrix<double, dof, 1> eigengrasp_origin() { return Eigen::Matrix<double, dof, 1>::Zero(); }
  static Pose approach_frame() { return Pose::Identity(); }
};
static_assert(HandModel<TinyHand>);

constexpr double one_ulp_up(double x) {
  return std::bit_cast<double>(std::bit_cast<std::uint64_t>(x) + 1);
}

// The parallel jaw with its DOF's closing velocity one ulp larger, under the same name.
struct ParallelJawOneUlp : test_hands::ParallelJaw {
  static constexpr std::array<DofSpec, dof> dofs{{
      {"grip", 0.0, stroke, one_ulp_up(0.1), DofKind::breakaway},
  }};
};
static_assert(HandModel<ParallelJawOneUlp>);
static_assert(ParallelJawOneUlp::dofs[0].velocity != test_hands::ParallelJaw::dofs[0].velocity);

// The parallel jaw whose right pad is a convex polytope of the same box's corners.
struct ParallelJawPolytopePad : test_hands::ParallelJaw {
  static std::vector<LinkSpec> links() {
    std::vector<LinkSpec> l = test_hands::ParallelJaw::links();
    const Box& box = std::get<Box>(l[right_pad].shapes[0].shape);
    std::vector<Vec3> corners;
    for (int i = 0; i < 8; ++i) {
      corners.push_back(box.half_extents().cwiseProduct(
          Vec3(i & 1 ? 1.0 : -1.0, i & 2 ? 1.0 : -1.0, i & 4 ? 1.0 : -1.0)));
    }
    l[right_pad].shapes[0].shape = ConvexPolytope(corners);
    return l;
  }
};

// The canonical stream, written word by word from the documented format, independently of
// the library's writer.
class Words {
 public:
  Words& integer(std::int64_t v) {
    const auto u = static_cast<std::uint64_t>(v);
    for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<char>((u >> (8 * i)) & 0xff));
    return *this;
  }
  Words& real(double v) { return integer(static_cast<std::int64_t>(std::bit_cast<std::uint64_t>(v))); }
  Words& text(std::string_view s) {
    integer(static_cast<std::int64_t>(s.size()));
    bytes_.insert(bytes_.end(), s.begin(), s.end());
    return *this;
  }
  Words& reals(std::initializer_list<double> values) {
    for (const double v : values) real(v);
    return *this;
  }
  std::string bytes() const { return std::string(bytes_.begin(), bytes_.end()); }

 private:
  std::vector<char> bytes_;
};

// FNV-1a 64 as its specification states it.
std::uint64_t reference_fnv1a(std::string_view bytes) {
  std::uint64_t h = 14695981039346656037ULL;
  for (const unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return h;
}

TEST(HandDigest, ReferenceHashIsFnv1a) {
  // The published FNV-1a 64 test vectors.
  EXPECT_EQ(reference_fnv1a(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(reference_fnv1a("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(reference_fnv1a("foobar"), 0x85944171f73967e8ULL);
}

TEST(HandDigest, StreamOfATinyHandIsTheDocumentedOne) {
  const Hand<TinyHand> hand;
  Words w;
  w.text("graspdb hand digest 1");
  w.integer(1).integer(1).integer(1).integer(2).integer(1);
  // DOF: name, lower, upper, velocity, kind.
  w.text("q").reals({0.0, 1.5, 1.0}).integer(0);
  // Joint: chain, dof, ratio, offset, d, a, alpha, lower, upper, kind, name, origin, axis.
  w.integer(0).integer(0).reals({1.0, 0.0, 0.0, 0.03, 0.0, 0.0, 1.5}).integer(0).text("j");
  w.reals({0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0});
  // Chain: translation, rotation, rpy, axis-angle.
  w.reals({0.01, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0});
  // Palm: counts in a grasp; a sphere of radius 0.02, no margin, at the identity.
  w.text("palm").integer(-1).integer(-1).integer(0).real(0.5).integer(0).integer(1).integer(1);
  w.integer(0).real(0.02).real(0.0).reals({1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0});
  // Finger: a box with a 1 mm margin, 20 mm up.
  w.text("finger").integer(0).integer(0).integer(0).real(0.5).integer(1).integer(1).integer(1);
  w.integer(1).reals({0.01, 0.005, 0.02}).real(0.001);
  w.reals({1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.02});
  // Basis, origin, the amplitude range (the reach over the DOF's [0, 1.5]), approach frame.
  w.real(1.0).real(0.0).reals({0.0, 1.5}).reals({1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0});
  // Contact model, no soft model, the fingertip.
  w.text("point").integer(8).integer(0).reals({0.0, 0.0, 0.0});

  EXPECT_EQ(detail::hand_digest_stream(hand), w.bytes());
  EXPECT_EQ(hand_digest(hand), reference_fnv1a(w.bytes()));
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(reference_fnv1a(w.bytes())));
  EXPECT_EQ(hand_digest_text(hand), hex);
}

TEST(HandDigest, IsTheSameForTwoBuildsOfOneHand) {
  const Hand<Human> a;
  const Hand<Human> b;
  EXPECT_EQ(hand_digest(a), hand_digest(b));
  EXPECT_EQ(hand_digest(a), hand_digest(shared_hand<Human>()));
  EXPECT_EQ(hand_digest_text(a).size(), 16u);
}

TEST(HandDigest, DiffersWithTheFriction) {
  EXPECT_NE(hand_digest(Hand<Barrett<Metal>>()), hand_digest(Hand<Barrett<Rubber>>()));
}

TEST(HandDigest, DiffersWithOneUlpOfOneNumber) {
  EXPECT_NE(hand_digest(Hand<test_hands::ParallelJaw>()), hand_digest(Hand<ParallelJawOneUlp>()));
}

TEST(HandDigest, DiffersWithTheShapeKindOfTheSameBox) {
  EXPECT_NE(hand_digest(Hand<test_hands::ParallelJaw>()), hand_digest(Hand<ParallelJawPolytopePad>()));
}

TEST(HandDigest, DiffersBetweenEveryTwoRegisteredHands) {
  std::vector<std::uint64_t> digests;
  for (const std::string_view name : hand_names) {
    digests.push_back(with_hand(name, [](const auto& hand) { return hand_digest(hand); }));
  }
  for (std::size_t i = 0; i < digests.size(); ++i) {
    for (std::size_t j = i + 1; j < digests.size(); ++j) {
      EXPECT_NE(digests[i], digests[j]) << hand_names[i] << " and " << hand_names[j];
    }
  }
}

}  // namespace
}  // namespace graspdb
