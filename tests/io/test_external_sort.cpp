// The external sort against std::stable_sort: random lines through a tiny
// buffer (many runs, several merge levels), by a numeric key with ties
// (stable), the in-order fast path (one temporary file) and the in-memory
// path (none); the temporary files are gone after merge() and after a
// throw, whether from emit or from the destructor of an unfinished sort.
// The line reader: lines with and without a last break, a prefix of the
// file, a line longer than the limit named by file and line.

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "../input_error_message.hpp"
#include "dcmstress/io/external_sort.hpp"
#include "dcmstress/io/line_reader.hpp"

namespace fs = std::filesystem;
using dcmstress::io::ExternalSort;
using dcmstress::io::LineReader;
using dcmstress::test::input_error_message;

namespace {

fs::path fresh_folder(const char* name) {
  const fs::path dir = fs::temp_directory_path() / "dcmstress_test_external_sort" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::size_t files_in(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

bool lexicographic(std::string_view a, std::string_view b) { return a < b; }

/// The number before the first comma.
bool by_key(std::string_view a, std::string_view b) {
  return std::stoul(std::string(a.substr(0, a.find(',')))) < std::stoul(std::string(b.substr(0, b.find(','))));
}

std::vector<std::string> sorted(ExternalSort& sort) {
  std::vector<std::string> out;
  sort.merge([&out](std::string_view line) { out.emplace_back(line); });
  return out;
}

std::vector<std::string> random_lines(std::size_t n, unsigned seed) {
  std::mt19937 random(seed);
  std::vector<std::string> lines;
  for (std::size_t k = 0; k < n; ++k) {
    std::string line(random() % 40, 'a');
    for (char& c : line) c = static_cast<char>('a' + random() % 26);
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

TEST_CASE("random lines through a 4 KiB buffer come out as std::sort orders them", "[external_sort]") {
  const fs::path dir = fresh_folder("random");
  const std::vector<std::string> lines = random_lines(20000, 7);
  ExternalSort sort(dir, "run-", 4096, lexicographic);
  for (const std::string& line : lines) sort.add(line);
  CHECK(files_in(dir) > ExternalSort::kMaxFanIn);  // more runs than one merge takes: two levels
  std::vector<std::string> expected = lines;
  std::sort(expected.begin(), expected.end());
  CHECK(sorted(sort) == expected);
  CHECK(sort.files_written() > ExternalSort::kMaxFanIn + 1);
  CHECK(files_in(dir) == 0);
}

TEST_CASE("equal keys keep the order they were added in", "[external_sort]") {
  const fs::path dir = fresh_folder("stable");
  std::mt19937 random(3);
  std::vector<std::string> lines;
  for (std::size_t k = 0; k < 5000; ++k) lines.push_back(std::to_string(random() % 100) + "," + std::to_string(k));
  ExternalSort sort(dir, "run-", 2048, by_key);
  for (const std::string& line : lines) sort.add(line);
  std::vector<std::string> expected = lines;
  std::stable_sort(expected.begin(), expected.end(), by_key);
  CHECK(sorted(sort) == expected);
  CHECK(files_in(dir) == 0);
}

TEST_CASE("input in order is written to one file, and input that fits the buffer to none", "[external_sort]") {
  const fs::path dir = fresh_folder("fast");
  std::vector<std::string> lines;
  for (std::size_t k = 0; k < 3000; ++k) lines.push_back(std::to_string(k) + ",x");
  ExternalSort in_order(dir, "run-", 1024, by_key);
  for (const std::string& line : lines) in_order.add(line);
  CHECK(files_in(dir) == 1);
  CHECK(sorted(in_order) == lines);
  CHECK(in_order.files_written() == 1);

  ExternalSort small(dir, "small-", 1 << 20, by_key);
  for (std::size_t k = lines.size(); k-- > 0;) small.add(lines[k]);
  CHECK(sorted(small) == lines);
  CHECK(small.files_written() == 0);
  CHECK(files_in(dir) == 0);

  // In order, then not: the first runs stay one file, the rest are sorted runs.
  ExternalSort mixed(dir, "mixed-", 1024, by_key);
  for (std::size_t k = 0; k < 2000; ++k) mixed.add(lines[k]);
  for (std::size_t k = lines.size(); k-- > 2000;) mixed.add(lines[k]);
  CHECK(sorted(mixed) == lines);
  CHECK(files_in(dir) == 0);
}

TEST_CASE("the temporary files are removed when emit throws and when an unfinished sort ends", "[external_sort]") {
  const fs::path dir = fresh_folder("throw");
  const std::vector<std::string> lines = random_lines(3000, 11);
  {
    ExternalSort sort(dir, "run-", 1024, lexicographic);
    for (const std::string& line : lines) sort.add(line);
    REQUIRE(files_in(dir) > 1);
    std::size_t emitted = 0;
    CHECK_THROWS_AS(sort.merge([&emitted](std::string_view) {
      if (++emitted == 100) throw std::runtime_error("stop");
    }),
                    std::runtime_error);
  }
  CHECK(files_in(dir) == 0);
  {
    ExternalSort sort(dir, "run-", 1024, lexicographic);
    for (const std::string& line : lines) sort.add(line);
    REQUIRE(files_in(dir) > 1);
  }
  CHECK(files_in(dir) == 0);
}

TEST_CASE("the line reader returns every line, reads a prefix, and refuses a line too long", "[line_reader]") {
  const fs::path dir = fresh_folder("reader");
  const fs::path file = dir / "lines.txt";
  std::string long_line(200000, 'x');
  std::ofstream(file) << "a\n\nbc\n" << long_line << "\nlast";
  {
    LineReader reader(file);
    std::vector<std::string> got;
    while (const auto line = reader.next()) got.emplace_back(*line);
    CHECK(got == std::vector<std::string>{"a", "", "bc", long_line, "last"});
    CHECK(reader.line() == 5);
  }
  {
    LineReader prefix(file, 6);  // "a\n\nbc\n"
    std::vector<std::string> got;
    while (const auto line = prefix.next()) got.emplace_back(*line);
    CHECK(got == std::vector<std::string>{"a", "", "bc"});
  }
  CHECK(dcmstress::io::complete_lines_length(file) == 6 + long_line.size() + 1);
  LineReader limited(file, LineReader::kAll, 1000);
  CHECK(limited.next() == "a");
  CHECK(limited.next() == "");
  CHECK(limited.next() == "bc");
  CHECK(input_error_message([&] { limited.next(); }) ==
        file.string() + ":4: the line has 200000 characters (allowed: at most 1000)");
  CHECK_THAT(input_error_message([&] { LineReader missing(dir / "missing.txt"); }),
             Catch::Matchers::Contains("missing.txt: cannot open this file"));
}
