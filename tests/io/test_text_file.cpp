// Whole text files: reading a missing file (or a folder) is an InputError
// naming it; an atomic write leaves the whole text and no <file>.part, and
// replaces an existing file by a new one (a hard link to the old file keeps
// the old text); write_all writes everything to a pipe or a file and names
// the file when the write fails.

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "../input_error_message.hpp"
#include "dcmstress/io/text_file.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using dcmstress::io::read_text_file;
using dcmstress::io::write_all;
using dcmstress::io::write_file_atomically;
using dcmstress::test::input_error_message;

namespace {

fs::path fresh_folder(const char* name) {
  const fs::path dir = fs::temp_directory_path() / "dcmstress_test_text_file" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

/// A text of `size` bytes that is not one byte repeated, with a NUL and line breaks in it.
std::string long_text(std::size_t size) {
  std::string text(size, ' ');
  for (std::size_t i = 0; i < size; ++i) text[i] = static_cast<char>(i % 251);
  return text;
}

std::vector<std::string> names_in(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST_CASE("reading a missing file is an InputError that names it", "[text_file]") {
  const fs::path missing = fresh_folder("missing") / "nothing.csv";
  CHECK_THAT(input_error_message([&] { read_text_file(missing); }), Contains(missing.string()));
}

// std::ifstream opens a directory on Linux and the read fails unnoticed:
// read_text_file checks for a folder first.
TEST_CASE("reading a folder is an InputError that names it", "[text_file]") {
  const fs::path dir = fresh_folder("folder");
  CHECK_THAT(input_error_message([&] { read_text_file(dir); }), Contains(dir.string()));
}

TEST_CASE("an atomic write leaves the whole text and no .part file", "[text_file]") {
  const fs::path dir = fresh_folder("atomic");
  const std::string text = long_text(1 << 20);
  write_file_atomically(dir / "big.bin", text);
  CHECK(read_text_file(dir / "big.bin") == text);
  CHECK(names_in(dir) == std::vector<std::string>{"big.bin"});
  write_file_atomically(dir / "empty.txt", "");
  CHECK(fs::exists(dir / "empty.txt"));
  CHECK(fs::file_size(dir / "empty.txt") == 0);
  CHECK(names_in(dir) == std::vector<std::string>{"big.bin", "empty.txt"});
}

TEST_CASE("an atomic write replaces an existing file by a new one", "[text_file]") {
  const fs::path dir = fresh_folder("replace");
  const fs::path file = dir / "report.md";
  std::ofstream(file) << "the old, longer text of the report\n";
  fs::create_hard_link(file, dir / "old_link");
  std::ofstream(dir / "report.md.part") << "left by a killed writer";
  write_file_atomically(file, "new\n");
  CHECK(read_text_file(file) == "new\n");
  // Renamed over, not rewritten in place: the old file is intact under its other name.
  CHECK(read_text_file(dir / "old_link") == "the old, longer text of the report\n");
  CHECK(names_in(dir) == std::vector<std::string>{"old_link", "report.md"});
}

TEST_CASE("an atomic write into a missing folder throws, naming the file", "[text_file]") {
  const fs::path file = fresh_folder("no_folder") / "missing" / "out.csv";
  try {
    write_file_atomically(file, "a,b\n");
    FAIL("the write into a missing folder succeeded");
  } catch (const std::runtime_error& e) {
    CHECK_THAT(std::string(e.what()), Contains(file.string()));
  }
  CHECK_FALSE(fs::exists(file));
}

TEST_CASE("write_all writes everything to a pipe", "[text_file]") {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const std::string text = long_text(300000);  // more than a pipe holds: the writer must wait for the reader
  std::string received;
  std::thread reader([&] {
    char buffer[8192];
    for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;)
      received.append(buffer, static_cast<std::size_t>(n));
  });
  write_all(fds[1], text, "a pipe");
  ::close(fds[1]);
  reader.join();
  ::close(fds[0]);
  CHECK(received == text);
}

TEST_CASE("write_all appends to a file; a failed write names the file", "[text_file]") {
  const fs::path file = fresh_folder("write_all") / "journal.csv";
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  REQUIRE(fd >= 0);
  write_all(fd, "a,b\n", file);
  write_all(fd, "", file);
  write_all(fd, "1,2\n", file);
  ::close(fd);
  CHECK(read_text_file(file) == "a,b\n1,2\n");

  const int read_only = ::open(file.c_str(), O_RDONLY);
  REQUIRE(read_only >= 0);
  try {
    write_all(read_only, "3,4\n", file);
    FAIL("a write to a read-only descriptor succeeded");
  } catch (const std::system_error& e) {
    CHECK(e.code().value() == EBADF);
    CHECK_THAT(std::string(e.what()), Contains("writing " + file.string()));
  }
  ::close(read_only);
  CHECK(read_text_file(file) == "a,b\n1,2\n");
}

TEST_CASE("an atomic write whose rename fails throws and leaves no .part file", "[text_file]") {
  const fs::path dir = fresh_folder("rename");
  fs::create_directories(dir / "target" / "inside");
  CHECK_THROWS(write_file_atomically(dir / "target", "text"));
  CHECK(names_in(dir) == std::vector<std::string>{"target"});
}
