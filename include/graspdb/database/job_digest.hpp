#pragma once
/// \file
/// The content digest of a build job: what the SQLite store keeps beside a done job
/// (`build_job_digest`) so that a later change to any stored value of its grasps is found
/// (`graspdb check`, `database/store_check.hpp`).
///
/// Definition (stable across platforms and versions): the job's grasps in increasing grasp
/// id, each as its 16 value columns in schema order (`grasp_pregrasp_joints` ...
/// `grasp_contact_frames`: every stored value except the row's ids), each column's text as
/// stored followed by a tab, each grasp followed by a line feed; a REAL column's text is its
/// double in the shortest round-trip form (`std::to_chars`; zero as `0`, whatever its sign). The digest is FNV-1a (64 bit)
/// of those bytes, written `N:h` with N the number of grasps and h 16 lowercase hex digits.
/// Ids, hands and sources are covered by the schema's constraints instead, so the digest
/// survives a merge that renumbers rows.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "graspdb/core/fnv1a.hpp"
#include "graspdb/core/number_text.hpp"
#include "graspdb/database/detail/field_text.hpp"
#include "graspdb/planner/grasp.hpp"

namespace graspdb {

/// The number of value columns of a grasp row that the digest covers.
inline constexpr std::size_t grasp_value_columns = 16;

/// A job digest built one column at a time (the store feeds it the stored text of its rows;
/// `job_digest` feeds it the text a grasp is stored as).
class JobDigest {
 public:
  /// Adds the next column of the current grasp: its stored text.
  void add_column(std::string_view text) noexcept {
    mix(text);
    mix("\t");
  }
  /// Adds the next column of the current grasp: a REAL value (zero without its sign: SQLite
  /// stores -0.0 in a REAL column as the integer 0).
  void add_column(double value) {
    std::string text;
    append_double(text, value == 0.0 ? 0.0 : value);
    add_column(text);
  }
  /// Adds a whole grasp as the store writes it (its columns, then `end_grasp`).
  void add_grasp(const Grasp& g);
  /// Ends the current grasp.
  void end_grasp() noexcept {
    mix("\n");
    ++grasps_;
  }
  /// The digest, `N:h`.
  std::string text() const {
    return std::to_string(grasps_) + ":" + hex64(hash_);
  }

 private:
  void mix(std::string_view bytes) noexcept { hash_ = fnv1a(bytes, hash_); }

  std::uint64_t hash_ = fnv1a_offset_basis;
  std::size_t grasps_ = 0;
};

namespace detail {

/// The CGDB's leading type codes of the brace arrays: SPACE_COMPLETE for positions,
/// POSE_DOF for joints.
inline constexpr int space_complete_code = 0;
inline constexpr int pose_dof_code = 5;

/// A grasp's contacts as the flat arrays of the `grasp_contacts` (points, the CGDB's column)
/// and graspdb's `grasp_contact_*` columns: normals, friction, links, frames (row-major).
struct ContactColumns {
  std::vector<double> points, normals, mus, links, frames;
};

inline ContactColumns contact_columns(const std::vector<Contact>& contacts) {
  ContactColumns out;
  for (const Contact& c : contacts) {
    out.points.insert(out.points.end(), c.point.data(), c.point.data() + 3);
    out.normals.insert(out.normals.end(), c.normal.data(), c.normal.data() + 3);
    out.mus.push_back(c.mu);
    out.links.push_back(static_cast<double>(c.link));
    const std::vector<double> f = matrix_rows(c.frame);
    out.frames.insert(out.frames.end(), f.begin(), f.end());
  }
  return out;
}

/// The texts of a grasp's TEXT value columns as the store writes them, in schema order with
/// the three REAL columns (epsilon, volume, energy; indices 5 to 7) left empty.
inline std::array<std::string, grasp_value_columns> grasp_column_texts(const Grasp& g) {
  const ContactColumns c = contact_columns(g.contacts);
  return {brace(g.pregrasp_dofs, pose_dof_code),
          brace(pose_position(g.pregrasp_pose), space_complete_code),
          brace(g.grasp_dofs, pose_dof_code),
          brace(pose_position(g.grasp_pose), space_complete_code),
          brace(c.points),
          std::string(),
          std::string(),
          std::string(),
          brace(g.pregrasp_eigen),
          brace(pose_rows(g.pregrasp_pose)),
          brace(pose_rows(g.grasp_pose)),
          brace(g.grasp_joints),
          brace(c.normals),
          brace(c.mus),
          brace(c.links),
          brace(c.frames)};
}

/// Whether value column `i` (0-based, schema order) is a REAL column.
constexpr bool is_real_grasp_column(std::size_t i) noexcept { return i >= 5 && i <= 7; }

}  // namespace detail

inline void JobDigest::add_grasp(const Grasp& g) {
  const auto texts = detail::grasp_column_texts(g);
  const double reals[3] = {g.epsilon, g.volume, g.energy};
  for (std::size_t i = 0; i < grasp_value_columns; ++i) {
    if (detail::is_real_grasp_column(i)) {
      add_column(reals[i - 5]);
    } else {
      add_column(texts[i]);
    }
  }
  end_grasp();
}

/// The digest of a job whose grasps are `grasps`, in the order they are (or will be) stored,
/// as the store writes them (see the file comment). Equal to the digest the store computes
/// from the rows it holds, as long as nobody changed them.
inline std::string job_digest(std::span<const Grasp> grasps) {
  JobDigest digest;
  for (const Grasp& g : grasps) digest.add_grasp(g);
  return digest.text();
}

}  // namespace graspdb
