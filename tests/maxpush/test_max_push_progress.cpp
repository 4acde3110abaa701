// Max-push progress on stderr: quiet prints nothing, not even for the last
// search; otherwise the last search always prints its line.

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

#include "dcmstress/maxpush/max_push_progress.hpp"
#include "dcmstress/test/stderr_capture.hpp"

using Catch::Matchers::EndsWith;
using Catch::Matchers::StartsWith;
using dcmstress::maxpush::MaxPushProgress;
using dcmstress::maxpush::SearchRow;
using dcmstress::test::captured_stderr;

namespace {

void feed(MaxPushProgress& progress) {
  const SearchRow row;
  for (std::size_t done = 1; done <= 3; ++done) progress.on_result(row, done, 3);
}

}  // namespace

TEST_CASE("quiet max-push progress prints nothing to stderr", "[max_push_progress]") {
  const std::string err = captured_stderr([] {
    MaxPushProgress progress(true);
    feed(progress);
  });
  CHECK(err.empty());
}

TEST_CASE("max-push progress prints the last search's line", "[max_push_progress]") {
  // stderr is a file here, not a terminal: plain lines, every 10 s and at the end.
  const std::string err = captured_stderr([] {
    MaxPushProgress progress(false);
    feed(progress);
  });
  CHECK_THAT(err, StartsWith("dcmstress max-push: 3/3 searches, "));
  CHECK_THAT(err, EndsWith(" searches/s, ETA 0m00s\n") || EndsWith(" searches/s, ETA -\n"));
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);
}
