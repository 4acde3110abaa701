// The line journal: a new file gets its header, rows are appended whole, a
// torn last line (a kill -9 in the middle of a write) is cut off on
// reopening, and a file of another header is refused.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "dcmstress/executor/line_journal.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/io/text_file.hpp"

namespace fs = std::filesystem;
using dcmstress::executor::LineJournal;
using dcmstress::executor::split_journal;

namespace {

fs::path fresh_file(const char* name) {
  const fs::path dir = fs::temp_directory_path() / "dcmstress_test_line_journal";
  fs::create_directories(dir);
  const fs::path file = dir / name;
  fs::remove(file);
  return file;
}

}  // namespace

TEST_CASE("a new journal holds its header, then every appended row", "[line_journal]") {
  const fs::path file = fresh_file("new.csv");
  {
    LineJournal journal(file, "a,b\n", "not this journal");
    CHECK(journal.previous().empty());
    journal.append("1,x\n");
    journal.append("2,y\n");
  }
  CHECK(dcmstress::io::read_text_file(file) == "a,b\n1,x\n2,y\n");
  const LineJournal reopened(file, "a,b\n", "not this journal");
  CHECK(reopened.previous() == std::vector<std::string>{"1,x", "2,y"});
  CHECK(reopened.where(1) == file.string() + ":3");
}

TEST_CASE("a torn last line is dropped when the journal is opened again", "[line_journal]") {
  const fs::path file = fresh_file("torn.csv");
  std::ofstream(file) << "a,b\n1,x\n2,y\n3,z-with-no-line-br";
  {
    LineJournal journal(file, "a,b\n", "not this journal");
    CHECK(journal.previous() == std::vector<std::string>{"1,x", "2,y"});
    CHECK(fs::file_size(file) == std::string("a,b\n1,x\n2,y\n").size());
    journal.append("3,z\n");
  }
  CHECK(dcmstress::io::read_text_file(file) == "a,b\n1,x\n2,y\n3,z\n");
}

TEST_CASE("an empty journal file is written anew; another header is refused with the file and line", "[line_journal]") {
  const fs::path empty = fresh_file("empty.csv");
  std::ofstream(empty).flush();
  { const LineJournal journal(empty, "a,b\n", "not this journal"); }
  CHECK(dcmstress::io::read_text_file(empty) == "a,b\n");

  const fs::path other = fresh_file("other.csv");
  std::ofstream(other) << "c,d\n1,x\n";
  try {
    const LineJournal journal(other, "a,b\n", "not this journal");
    FAIL("another header was accepted");
  } catch (const dcmstress::InputError& e) {
    CHECK(std::string(e.what()) == other.string() + ":1: not this journal");
  }
  CHECK(dcmstress::io::read_text_file(other) == "c,d\n1,x\n");
}

TEST_CASE("split_journal returns the complete rows and where they end", "[line_journal]") {
  const auto rows = split_journal("h\nr1\nr2\npartial", "h\n", "f", "bad");
  CHECK(rows.rows == std::vector<std::string>{"r1", "r2"});
  CHECK(rows.complete_length == std::string("h\nr1\nr2\n").size());
  CHECK_THROWS_AS(split_journal("x\n", "h\n", "f", "bad"), dcmstress::InputError);
}
