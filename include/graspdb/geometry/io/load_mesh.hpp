#pragma once
/// \file
/// Reading a mesh file of any supported format, chosen by its content first and its file
/// name's extension second.

#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "graspdb/core/error.hpp"
#include "graspdb/core/file_bytes.hpp"
#include "graspdb/geometry/io/detail/stl_reader.hpp"
#include "graspdb/geometry/io/detail/text_cursor.hpp"
#include "graspdb/geometry/io/obj.hpp"
#include "graspdb/geometry/io/off.hpp"
#include "graspdb/geometry/io/ply.hpp"
#include "graspdb/geometry/io/stl.hpp"
#include "graspdb/geometry/trimesh.hpp"

namespace graspdb {

/// The mesh file formats the toolkit reads.
enum class MeshFormat { off, obj, stl, ply };

/// The format's usual file extension without the dot: "off", "obj", "stl", "ply".
constexpr const char* mesh_format_name(MeshFormat format) noexcept {
  switch (format) {
    case MeshFormat::off: return "off";
    case MeshFormat::obj: return "obj";
    case MeshFormat::stl: return "stl";
    case MeshFormat::ply: return "ply";
  }
  return "off";
}

/// The format `bytes` are in, judged by content alone: the `ply` magic line; an OFF keyword
/// (`OFF`, `COFF`, `NOFF`, `STOFF`, ...) as the first word after comments; ASCII STL's
/// `solid`; a binary STL's size of exactly 84 + 50 n (whose header may start with "solid");
/// an OBJ statement (`v`, `f`, `vn`, `o`, `g`, `mtllib`, ...) as the first word after
/// comments. Empty when none of these fits (a headerless OFF, say).
inline std::optional<MeshFormat> detect_mesh_format(std::span<const char> bytes) {
  if (bytes.empty()) return std::nullopt;
  const std::string_view text(bytes.data(), bytes.size());
  if (text.starts_with("ply\n") || text.starts_with("ply\r\n")) return MeshFormat::ply;
  static const std::string no_name;
  detail::TextCursor c(bytes, no_name, '#');
  c.skip_space_and_comments();
  const std::string_view first = c.peek_word();
  bool extra_dimension = false;
  if (detail::is_off_keyword(first, extra_dimension)) return MeshFormat::off;
  if (detail::binary_stl_size_matches(bytes) || detail::starts_with_solid(bytes))
    return MeshFormat::stl;
  for (const std::string_view keyword :
       {"v", "vt", "vn", "vp", "f", "g", "o", "s", "usemtl", "mtllib", "l", "p"}) {
    if (first == keyword) return MeshFormat::obj;
  }
  return std::nullopt;
}

/// The format named by the extension of `path` (case-insensitive), if any.
inline std::optional<MeshFormat> mesh_format_from_extension(const std::filesystem::path& path) {
  const std::string extension = path.extension().string();
  for (MeshFormat format : {MeshFormat::off, MeshFormat::obj, MeshFormat::stl, MeshFormat::ply}) {
    if (extension.size() == 4 && extension[0] == '.' &&
        detail::equals_ignoring_case(std::string_view(extension).substr(1),
                                     mesh_format_name(format))) {
      return format;
    }
  }
  return std::nullopt;
}

/// Parses `bytes` as `format`; `input_name` names them in errors.
inline TriMesh parse_mesh(std::span<const char> bytes, MeshFormat format,
                          const std::string& input_name) {
  switch (format) {
    case MeshFormat::off: return parse_off(bytes, input_name);
    case MeshFormat::obj: return parse_obj(bytes, input_name);
    case MeshFormat::stl: return parse_stl(bytes, input_name);
    case MeshFormat::ply: return parse_ply(bytes, input_name);
  }
  return parse_off(bytes, input_name);
}

/// Parses a mesh file held in memory in whichever format `detect_mesh_format` finds, else
/// the one `input_name`'s extension names. Throws `Error` naming `input_name` when the file
/// is empty, when neither tells the format, and for any error of the chosen reader.
inline TriMesh parse_mesh(std::span<const char> bytes, const std::string& input_name) {
  if (bytes.empty()) throw Error(input_name, "byte 0", "empty file");
  std::optional<MeshFormat> format = detect_mesh_format(bytes);
  if (!format) format = mesh_format_from_extension(input_name);
  if (!format) {
    throw Error(input_name, "",
                "unrecognised mesh format: neither the content nor the extension says OFF, OBJ, "
                "STL or PLY");
  }
  return parse_mesh(bytes, *format, input_name);
}

/// Reads the mesh file at `path` in any supported format (see `parse_mesh`); errors name the
/// path ("cannot open" when it is missing).
inline TriMesh load_mesh(const std::filesystem::path& path) {
  return parse_mesh(read_file_bytes(path), path.string());
}

}  // namespace graspdb
