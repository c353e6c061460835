// Whole-file reads: a regular file's bytes exactly, pipes and FIFOs read to their end, and
// files without a size (devices, endless pipes) refused by name at `unsized_read_limit`.

#include "graspdb/core/file_bytes.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include "support/temp_dir.hpp"

namespace graspdb {
namespace {

std::string text_of(const std::vector<char>& bytes) { return std::string(bytes.begin(), bytes.end()); }

// Every byte value, `count` bytes in all: a pattern a lost or doubled block would show.
std::string byte_pattern(std::size_t count) {
  std::string bytes(count, '\0');
  for (std::size_t i = 0; i < count; ++i) bytes[i] = static_cast<char>((i * 131 + i / 251) & 0xff);
  return bytes;
}

TEST(ReadFileBytes, ReadsARegularFileExactly) {
  const test::TempDir dir("file_bytes");
  for (const std::size_t size : {std::size_t{0}, std::size_t{1}, std::size_t{70001}}) {
    const std::string bytes = byte_pattern(size);
    const auto path = dir / ("f" + std::to_string(size));
    write_file_bytes(path, bytes);
    EXPECT_EQ(text_of(read_file_bytes(path)), bytes) << size;
  }
}

TEST(ReadFileBytes, ReadsAFifoToItsEnd) {
  const test::TempDir dir("file_bytes");
  const auto fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // More than one growth step of the read buffer (64 KiB, then doubling).
  const std::string bytes = byte_pattern(300000);
  std::thread writer([&] { write_file_bytes(fifo, bytes); });
  const std::vector<char> read = read_file_bytes(fifo);
  writer.join();
  EXPECT_EQ(text_of(read), bytes);
}

TEST(ReadFileBytes, ReadsAPipeToItsEnd) {
  std::FILE* pipe = ::popen("printf 'OFF\\n0 0 0\\n'", "r");
  ASSERT_NE(pipe, nullptr);
  const std::string path = "/dev/fd/" + std::to_string(::fileno(pipe));
  EXPECT_EQ(text_of(read_file_bytes(path)), "OFF\n0 0 0\n");
  ::pclose(pipe);
}

TEST(ReadFileBytes, RefusesADeviceWithoutEndAtTheLimitNamingIt) {
  try {
    read_file_bytes("/dev/zero");
    ADD_FAILURE() << "read /dev/zero to an end";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), "/dev/zero");
    EXPECT_EQ(e.reason(),
              "is not a regular file and gives more than 256 MiB, the most read from a pipe, FIFO "
              "or device: refused");
  }
  EXPECT_EQ(unsized_read_limit, std::size_t{256} << 20);
}

TEST(ReadFileBytes, RefusesMissingFilesAndDirectoriesNamingThem) {
  const test::TempDir dir("file_bytes");
  try {
    read_file_bytes(dir / "absent.off");
    ADD_FAILURE() << "read a missing file";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), (dir / "absent.off").string());
    EXPECT_EQ(e.reason(), "cannot open: No such file or directory");
  }
  try {
    read_file_bytes(dir.path());
    ADD_FAILURE() << "read a directory";
  } catch (const Error& e) {
    EXPECT_EQ(e.input(), dir.path().string());
    EXPECT_EQ(e.reason(), "cannot open: is a directory");
  }
}

}  // namespace
}  // namespace graspdb
