// libFuzzer target for the CGDB text import. The input is the text of the format's tables in
// the format's order, separated by form feeds ('\f'; a missing table is an empty file). It is
// refused with graspdb::Error, or it imports; what imports exports to text that imports to the
// same content and exports byte-identically again. The stores are files in a scratch
// directory of this process (a writable store runs in WAL mode, which needs a file).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <string_view>
#include <vector>

#include "graspdb/core/error.hpp"
#include "graspdb/database/cgdb_text.hpp"
#include "graspdb/database/compare.hpp"
#include "graspdb/database/sqlite_store.hpp"

#include <unistd.h>

namespace {

using namespace graspdb;
namespace fs = std::filesystem;

// This process's scratch directory, in memory where the system offers it (/dev/shm: a
// store on disk syncs on every commit), removed at exit.
struct ScratchDirectory {
  ScratchDirectory() {
    const fs::path root = fs::is_directory("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    path = root / ("graspdb_fuzz_cgdb_text_" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~ScratchDirectory() {
    std::error_code ignored;
    fs::remove_all(path, ignored);
  }
  fs::path path;
};

// A new empty store `name` in the scratch directory.
SqliteStore fresh_store(const char* name) {
  static const ScratchDirectory dir;
  const fs::path file = dir.path / name;
  for (const char* suffix : {"", "-wal", "-shm"}) fs::remove(file.string() + suffix);
  return SqliteStore::open(file, OpenMode::create);
}

// The format's tables, in order: the files an export of an empty store writes.
const std::vector<CgdbTextFile>& empty_tables() {
  static const std::vector<CgdbTextFile> tables = format_cgdb_text(fresh_store("empty.sqlite"));
  return tables;
}

std::vector<CgdbTextFile> split_tables(std::string_view input) {
  std::vector<CgdbTextFile> files;
  for (const CgdbTextFile& table : empty_tables()) {
    const std::size_t end = input.find('\f');
    files.push_back({table.table, table.source, std::string(input.substr(0, end))});
    input = end == std::string_view::npos ? std::string_view() : input.substr(end + 1);
  }
  return files;
}

bool same_files(const std::vector<CgdbTextFile>& a, const std::vector<CgdbTextFile>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (a[i].table != b[i].table || a[i].content != b[i].content) return false;
  }
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<CgdbTextFile> files =
      split_tables(std::string_view(reinterpret_cast<const char*>(data), size));
  SqliteStore first = fresh_store("first.sqlite");
  try {
    import_cgdb_text(files, first);
  } catch (const Error&) {
    return 0;
  }
  const std::vector<CgdbTextFile> exported = format_cgdb_text(first);
  SqliteStore second = fresh_store("second.sqlite");
  try {
    import_cgdb_text(exported, second);
  } catch (const Error& e) {
    std::fprintf(stderr, "the export of an import was refused: %s\n", e.what());
    std::abort();
  }
  CompareOptions everything;
  everything.job_seconds = true;
  if (!content_difference(read_content(first), read_content(second), everything).empty() ||
      !same_files(exported, format_cgdb_text(second))) {
    std::abort();
  }
  return 0;
}
