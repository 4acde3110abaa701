// The progress line on stderr, and the Observer interface that feeds it
// (observer.hpp is a one-function interface, so it is tested here, through
// an observer that counts the results and drives a ProgressLine):
// duration_text's forms; a quiet line prints nothing; off a terminal, a
// line within the first 10 s is printed only at done == total, with the
// counts, the unit and the suffix.

#include <catch2/catch.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "dcmstress/executor/observer.hpp"
#include "dcmstress/executor/progress_line.hpp"
#include "dcmstress/io/text_file.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Matches;
using dcmstress::executor::duration_text;
using dcmstress::executor::Observer;
using dcmstress::executor::ProgressLine;

namespace {

/// While it lives, stderr goes to a fresh file (not a terminal); text() is what was written.
class StderrToFile {
 public:
  explicit StderrToFile(const char* name) : file_(fs::temp_directory_path() / name) {
    std::fflush(stderr);
    const int fd = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    REQUIRE(fd >= 0);
    REQUIRE(::dup2(fd, STDERR_FILENO) == STDERR_FILENO);
    ::close(fd);
  }
  ~StderrToFile() { restore(); }
  StderrToFile(const StderrToFile&) = delete;
  StderrToFile& operator=(const StderrToFile&) = delete;

  /// Restores stderr and returns what was written to it.
  std::string text() {
    restore();
    return dcmstress::io::read_text_file(file_);
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, STDERR_FILENO);
    ::close(saved_);
    saved_ = -1;
  }
  fs::path file_;
  int saved_ = ::dup(STDERR_FILENO);
};

/// An observer that keeps every result and shows the progress.
class CountingObserver : public Observer<int> {
 public:
  explicit CountingObserver(bool quiet) : line_("dcmstress run", "episodes", quiet) {}
  void on_result(const int& result, std::size_t done, std::size_t total) override {
    results.push_back(result);
    line_.finished(done, total, ", " + std::to_string(result) + " last");
  }
  std::vector<int> results;

 private:
  ProgressLine line_;
};

}  // namespace

TEST_CASE("duration_text writes minutes and seconds, or hours and minutes from an hour on", "[progress_line]") {
  CHECK(duration_text(0.0) == "0m00s");
  CHECK(duration_text(0.4) == "0m00s");
  CHECK(duration_text(65.0) == "1m05s");
  CHECK(duration_text(59.6) == "1m00s");
  CHECK(duration_text(3599.0) == "59m59s");
  CHECK(duration_text(3600.0) == "1h00m");
  CHECK(duration_text(2 * 3600.0 + 3 * 60.0 + 20.0) == "2h03m");
  CHECK(duration_text(30 * 3600.0) == "30h00m");
}

TEST_CASE("an observer receives every result with its count, in order", "[progress_line][observer]") {
  CountingObserver counting(true);
  Observer<int>& observer = counting;
  for (std::size_t k = 1; k <= 3; ++k) observer.on_result(static_cast<int>(10 * k), k, 3);
  CHECK(counting.results == std::vector<int>{10, 20, 30});
}

TEST_CASE("a quiet progress line prints nothing, not even when done", "[progress_line]") {
  StderrToFile capture("dcmstress_test_progress_quiet.txt");
  {
    ProgressLine line("dcmstress run", "episodes", true);
    for (std::size_t k = 1; k <= 5; ++k) line.finished(k, 5, ", 1 fell");
  }
  CHECK(capture.text() == "");
}

TEST_CASE("off a terminal, a progress line prints once, at done == total, with the counts and suffix",
          "[progress_line][observer]") {
  StderrToFile capture("dcmstress_test_progress_plain.txt");
  {
    CountingObserver observer(false);
    observer.on_result(7, 41, 44);  // resumed: 40 were done before this run
    observer.on_result(8, 42, 44);
    observer.on_result(9, 43, 44);
    observer.on_result(5, 44, 44);
  }
  const std::string text = capture.text();
  CHECK_THAT(text, Matches(R"(dcmstress run: 44/44 episodes, [0-9]+\.[0-9]{2} episodes/s, ETA 0m00s, 5 last\n)"));
}
