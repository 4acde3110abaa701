// The max-push journal: a new file holds the header; appended trials (their
// reasons cleaned of commas, quotes and line breaks) are read back on
// reopening; a torn last line is dropped; another header, a search index out
// of range, a bad impulse or outcome are refused naming file and line.

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>

#include "../input_error_message.hpp"
#include "dcmstress/maxpush/max_push_journal.hpp"
#include "dcmstress/test/cli_runner.hpp"

using namespace dcmstress::maxpush;
using dcmstress::episode::Outcome;
using dcmstress::test::input_error_message;
using dcmstress::test::read_file;
using dcmstress::test::scratch_dir;
namespace fs = std::filesystem;

namespace {

const std::string kHeader = "search,impulse,outcome,reason\n";

fs::path fresh_file(const std::string& name) {
  const fs::path file = scratch_dir() / name;
  fs::remove(file);
  return file;
}

/// The message of opening a journal of 4 searches holding `text`.
std::string refusal(const std::string& name, const std::string& text) {
  const fs::path file = fresh_file(name);
  std::ofstream(file) << text;
  const std::string message = input_error_message([&] { const MaxPushJournal journal(file, 4); });
  CHECK(read_file(file) == text);
  return message;
}

}  // namespace

TEST_CASE("a new max-push journal holds its header, then every appended trial", "[max_push_journal]") {
  const fs::path file = fresh_file("new.csv");
  {
    MaxPushJournal journal(file, 4);
    CHECK(journal.previous().empty());
    CHECK(read_file(file) == kHeader);
    journal.append({0, 1, Outcome::Recovered, "walk_completed"});
    CHECK(read_file(file) == kHeader + "0,1,recovered,walk_completed\n");
    journal.append({3, 0.1 + 0.2, Outcome::Fell, "contact, \"torso\"\nthen floor"});
    journal.append({2, 65, Outcome::Error, ""});
  }
  CHECK(read_file(file) == kHeader +
                               "0,1,recovered,walk_completed\n3,0.30000000000000004,fell,contact   torso  then floor\n"
                               "2,65,error,\n");
  const MaxPushJournal reopened(file, 4);
  REQUIRE(reopened.previous().size() == 3);
  CHECK(reopened.previous()[0].search == 0);
  CHECK(reopened.previous()[0].impulse == 1.0);
  CHECK(reopened.previous()[0].outcome == Outcome::Recovered);
  CHECK(reopened.previous()[0].reason == "walk_completed");
  CHECK(reopened.previous()[1].search == 3);
  CHECK(reopened.previous()[1].impulse == 0.1 + 0.2);  // exactly
  CHECK(reopened.previous()[1].outcome == Outcome::Fell);
  CHECK(reopened.previous()[1].reason == "contact   torso  then floor");
  CHECK(reopened.previous()[2].outcome == Outcome::Error);
  CHECK(reopened.previous()[2].reason.empty());
}

TEST_CASE("a torn last trial is dropped when the journal is opened again", "[max_push_journal]") {
  const fs::path file = fresh_file("torn.csv");
  std::ofstream(file) << kHeader << "1,20,fell,pelvis_low\n2,3";
  {
    MaxPushJournal journal(file, 4);
    REQUIRE(journal.previous().size() == 1);
    CHECK(journal.previous()[0].impulse == 20.0);
    CHECK(read_file(file) == kHeader + "1,20,fell,pelvis_low\n");
    journal.append({2, 36, Outcome::Recovered, "walk_completed"});
  }
  CHECK(read_file(file) == kHeader + "1,20,fell,pelvis_low\n2,36,recovered,walk_completed\n");
}

TEST_CASE("another header or a bad row is refused naming file and line", "[max_push_journal]") {
  const std::string prefix = scratch_dir().string() + "/";
  CHECK(refusal("other.csv", "index,strategy\n0,ankle\n") == prefix + "other.csv:1: not a max-push journal");
  CHECK(refusal("range.csv", kHeader + "3,10,fell,x\n4,10,fell,x\n") ==
        prefix + "range.csv:3: not a row of this max-push search's journal");
  CHECK(refusal("index.csv", kHeader + "-1,10,fell,x\n") ==
        prefix + "index.csv:2: not a row of this max-push search's journal");
  CHECK(refusal("impulse.csv", kHeader + "0,ten,fell,x\n") ==
        prefix + "impulse.csv:2: not a row of this max-push search's journal");
  CHECK(refusal("fields.csv", kHeader + "0,10,fell\n") ==
        prefix + "fields.csv:2: not a row of this max-push search's journal");
  CHECK(refusal("outcome.csv", kHeader + "0,10,fell,x\n1,12,lost,x\n") ==
        prefix + "outcome.csv:3: outcome 'lost' (allowed: recovered, fell, error)");
  CHECK(refusal("empty-outcome.csv", kHeader + "0,10,,x\n") ==
        prefix + "empty-outcome.csv:2: outcome '' (allowed: recovered, fell, error)");
}

TEST_CASE("a row of two fields is not a row of the journal", "[max_push_journal]") {
  CHECK(refusal("two-fields.csv", kHeader + "1,12\n") ==
        scratch_dir().string() + "/two-fields.csv:2: not a row of this max-push search's journal");
}
