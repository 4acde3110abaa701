// The rules of an output folder: a missing or empty folder is used; one of
// the same input is refused unless resumed; one of another input is refused
// unless replaced, and replacing removes only the result files; a non-empty
// folder without results is never written into; the folder is locked while
// its lock is held (a second prepare names this pid), and a lock file alone
// does not make a folder non-empty.

#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "dcmstress/executor/output_folder.hpp"
#include "dcmstress/input_error.hpp"
#include "dcmstress/io/text_file.hpp"

namespace fs = std::filesystem;
using dcmstress::InputError;
using dcmstress::executor::ExistingResults;
using dcmstress::executor::prepare_output_folder;
using dcmstress::executor::ResultFiles;
using dcmstress::io::read_text_file;

namespace {

const ResultFiles kFiles{{"campaign.toml", "campaign.json", "episodes.csv"}, {"recovery_"}};

struct Scratch {
  fs::path root = fs::temp_directory_path() / "dcmstress_test_output_folder";
  fs::path input = root / "input.toml";
  fs::path out = root / "out";
  Scratch() {
    fs::remove_all(root);
    fs::create_directories(root);
    std::ofstream(input) << "seed = 1\n";
  }
};

std::string error_of(const Scratch& s, const std::string& identity, ExistingResults mode) {
  try {
    const auto lock = prepare_output_folder(s.out, identity, s.input, mode, kFiles);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST_CASE("a missing folder is created with the input and its identity", "[output_folder]") {
  const Scratch s;
  static_cast<void>(prepare_output_folder(s.out, "{\"a\": 1}\n", s.input, ExistingResults::Refuse, kFiles));
  CHECK(read_text_file(s.out / "campaign.toml") == "seed = 1\n");
  CHECK(read_text_file(s.out / "campaign.json") == "{\"a\": 1}\n");
}

TEST_CASE("the same input's results are refused unless resumed", "[output_folder]") {
  const Scratch s;
  static_cast<void>(prepare_output_folder(s.out, "A", s.input, ExistingResults::Refuse, kFiles));
  std::ofstream(s.out / "episodes.csv") << "rows\n";
  CHECK_THAT(error_of(s, "A", ExistingResults::Refuse),
             Catch::Matchers::Contains("holds results of this campaign (--resume"));
  CHECK(error_of(s, "A", ExistingResults::Resume).empty());
  CHECK(read_text_file(s.out / "episodes.csv") == "rows\n");
}

TEST_CASE("another input's results are refused, even on resume, unless replaced", "[output_folder]") {
  const Scratch s;
  static_cast<void>(prepare_output_folder(s.out, "A", s.input, ExistingResults::Refuse, kFiles));
  std::ofstream(s.out / "episodes.csv") << "rows of A\n";
  std::ofstream(s.out / "recovery_ankle.svg") << "<svg/>";
  std::ofstream(s.out / "notes.txt") << "the user's own file\n";
  for (const ExistingResults mode : {ExistingResults::Refuse, ExistingResults::Resume})
    CHECK_THAT(error_of(s, "B", mode), Catch::Matchers::Contains("holds the results of another campaign"));
  CHECK(read_text_file(s.out / "campaign.json") == "A");

  CHECK(error_of(s, "B", ExistingResults::Replace).empty());
  CHECK(read_text_file(s.out / "campaign.json") == "B");
  CHECK_FALSE(fs::exists(s.out / "episodes.csv"));
  CHECK_FALSE(fs::exists(s.out / "recovery_ankle.svg"));
  CHECK(read_text_file(s.out / "notes.txt") == "the user's own file\n");
}

TEST_CASE("a non-empty folder without results, or a file, is never used", "[output_folder]") {
  const Scratch s;
  fs::create_directories(s.out);
  std::ofstream(s.out / "thesis.tex") << "\\begin{document}\n";
  CHECK_THAT(error_of(s, "A", ExistingResults::Resume),
             Catch::Matchers::Contains("is not empty and holds no campaign"));
  CHECK_FALSE(fs::exists(s.out / "campaign.json"));
  fs::remove_all(s.out);
  std::ofstream(s.out) << "a file";
  CHECK_THAT(error_of(s, "A", ExistingResults::Refuse), Catch::Matchers::Contains("exists and is not a folder"));
}

TEST_CASE("the folder is locked while its lock is held, and the lock file alone is an empty folder",
          "[output_folder]") {
  const Scratch s;
  {
    const auto lock = prepare_output_folder(s.out, "A", s.input, ExistingResults::Refuse, kFiles);
    CHECK(fs::exists(s.out / ".dcmstress.lock"));
    CHECK_THAT(error_of(s, "A", ExistingResults::Resume),
               Catch::Matchers::Contains("in use by another dcmstress process (pid " + std::to_string(::getpid())));
  }
  CHECK(!fs::exists(s.out / ".dcmstress.lock"));
  CHECK(error_of(s, "A", ExistingResults::Resume).empty());
  // A failed first write leaves only the lock file of a killed run: the folder counts as empty.
  fs::remove_all(s.out);
  fs::create_directories(s.out);
  std::ofstream(s.out / ".dcmstress.lock") << "12345\n";
  CHECK(error_of(s, "B", ExistingResults::Refuse).empty());
}
